<mujoco model="symdesign_robot">
  <compiler angle="radian"/>

  <option timestep="0.01" integrator="RK4"/>

  <asset>
    <texture type="2d" colorspace="auto" name="checker" builtin="checker" rgb1="0.25 0.3 0.35" rgb2="0.45 0.5 0.55" width="64" height="64"/>
    <texture type="skybox" colorspace="auto" name="sky" builtin="gradient" rgb1="0.6 0.75 0.9" rgb2="0.1 0.1 0.15" width="64" height="384"/>
    <material name="floor" texture="checker" texuniform="true"/>
  </asset>

  <worldbody>
    <geom name="floor" size="75 75 0.1" type="plane" material="floor"/>
    <light pos="0 0 4" type="directional"/>
    <body name="torso" pos="0 0 0.580589">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.631931 -0.775024 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0694239 0.250947" pos="-0.0707483 0.0576861 -0.0456427" quat="0.850651 0.332226 0.407454 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.0763663 0.250947" pos="-0.0707483 0.0576861 -0.0456427" quat="0.850651 0.332226 0.407454 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="-0.244705 0.199525 -0.157869">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.308903 0.951094 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.059834 0.098333" pos="-0.060238 0.0195645 0.0316677" quat="0.850651 -0.1624 -0.50002 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.0658173 0.098333" pos="-0.060238 0.0195645 0.0316677" quat="0.850651 -0.1624 -0.50002 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="0.0234123 -0.00760402 -0.0123081">
            <joint name="joint_0_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.284275 -0.958743 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.0761092 0.169963" pos="-0.097712 0.0289724 -0.0509584" quat="0.850651 0.149452 0.504041 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_0_0_0" size="0.0837202 0.169963" pos="-0.097712 0.0289724 -0.0509584" quat="0.850651 0.149452 0.504041 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.527495 0.849558 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0694239 0.198659" pos="0.0378204 -0.0234829 -0.0222589" quat="0.850651 -0.27732 -0.446639 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.0763663 0.198659" pos="0.0378204 -0.0234829 -0.0222589" quat="0.850651 -0.27732 -0.446639 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="0.188775 -0.117211 -0.111102">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.719323 -0.694676 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.059834 0.134424" pos="0.0215727 -0.0223381 0.0155272" quat="0.850651 0.37817 0.365213 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.0658173 0.134424" pos="0.0215727 -0.0223381 0.0155272" quat="0.850651 0.37817 0.365213 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="-0.0619502 0.0641482 -0.0445893">
            <joint name="joint_1_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.860008 0.510281 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.0761092 0.194359" pos="0.0631406 -0.106415 -0.0618685" quat="0.850651 -0.452133 -0.268271 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_1_0_0" size="0.0837202 0.194359" pos="0.0631406 -0.106415 -0.0618685" quat="0.850651 -0.452133 -0.268271 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.849558 0.527495 0" limited="true"/>
        <geom name="limb_geom_2" size="0.0694239 0.198659" pos="0.0234829 -0.0378204 -0.0222589" quat="0.850651 -0.446639 -0.27732 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.0763663 0.198659" pos="0.0234829 -0.0378204 -0.0222589" quat="0.850651 -0.446639 -0.27732 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_2_0" pos="0.117211 -0.188775 -0.111102">
          <joint name="joint_2_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.694676 -0.719323 0" limited="true"/>
          <geom name="limb_geom_2_0" size="0.059834 0.134424" pos="0.0223381 -0.0215727 0.0155272" quat="0.850651 0.365213 0.37817 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_2_0" size="0.0658173 0.134424" pos="0.0223381 -0.0215727 0.0155272" quat="0.850651 0.365213 0.37817 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_2_0_0" pos="-0.0641482 0.0619502 -0.0445893">
            <joint name="joint_2_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.510281 0.860008 0" limited="true"/>
            <geom name="limb_geom_2_0_0" size="0.0761092 0.194359" pos="0.106415 -0.0631406 -0.0618685" quat="0.850651 -0.268271 -0.452133 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_2_0_0" size="0.0837202 0.194359" pos="0.106415 -0.0631406 -0.0618685" quat="0.850651 -0.268271 -0.452133 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.775024 -0.631931 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0694239 0.250947" pos="-0.0576861 0.0707483 -0.0456427" quat="0.850651 0.407454 0.332226 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.0763663 0.250947" pos="-0.0576861 0.0707483 -0.0456427" quat="0.850651 0.407454 0.332226 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_3_0" pos="-0.199525 0.244705 -0.157869">
          <joint name="joint_3_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.951094 0.308903 0" limited="true"/>
          <geom name="limb_geom_3_0" size="0.059834 0.098333" pos="-0.0195645 0.060238 0.0316677" quat="0.850651 -0.50002 -0.1624 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_3_0" size="0.0658173 0.098333" pos="-0.0195645 0.060238 0.0316677" quat="0.850651 -0.50002 -0.1624 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_3_0_0" pos="0.00760402 -0.0234123 -0.0123081">
            <joint name="joint_3_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.958743 -0.284275 0" limited="true"/>
            <geom name="limb_geom_3_0_0" size="0.0761092 0.169963" pos="-0.0289724 0.097712 -0.0509584" quat="0.850651 0.504041 0.149452 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_3_0_0" size="0.0837202 0.169963" pos="-0.0289724 0.097712 -0.0509584" quat="0.850651 0.504041 0.149452 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <contact>
    <exclude body1="torso" body2="limb_0"/>
    <exclude body1="torso" body2="limb_1"/>
    <exclude body1="torso" body2="limb_2"/>
    <exclude body1="torso" body2="limb_3"/>
    <exclude body1="limb_0" body2="limb_0_0"/>
    <exclude body1="limb_1" body2="limb_1_0"/>
    <exclude body1="limb_2" body2="limb_2_0"/>
    <exclude body1="limb_3" body2="limb_3_0"/>
    <exclude body1="limb_0_0" body2="limb_0_0_0"/>
    <exclude body1="limb_1_0" body2="limb_1_0_0"/>
    <exclude body1="limb_2_0" body2="limb_2_0_0"/>
    <exclude body1="limb_3_0" body2="limb_3_0_0"/>
  </contact>

  <actuator>
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="354.341"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="354.341"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="354.341"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="354.341"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="234.161"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="234.161"/>
    <general name="motor_2_0" joint="joint_2_0" ctrlrange="-1 1" ctrllimited="true" gear="234.161"/>
    <general name="motor_3_0" joint="joint_3_0" ctrlrange="-1 1" ctrllimited="true" gear="234.161"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="328.509"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="328.509"/>
    <general name="motor_2_0_0" joint="joint_2_0_0" ctrlrange="-1 1" ctrllimited="true" gear="328.509"/>
    <general name="motor_3_0_0" joint="joint_3_0_0" ctrlrange="-1 1" ctrllimited="true" gear="328.509"/>
  </actuator>

  <sensor>
    <touch site="touch_site_0" name="touch_0"/>
    <touch site="touch_site_1" name="touch_1"/>
    <touch site="touch_site_2" name="touch_2"/>
    <touch site="touch_site_3" name="touch_3"/>
    <touch site="touch_site_0_0" name="touch_0_0"/>
    <touch site="touch_site_1_0" name="touch_1_0"/>
    <touch site="touch_site_2_0" name="touch_2_0"/>
    <touch site="touch_site_3_0" name="touch_3_0"/>
    <touch site="touch_site_0_0_0" name="touch_0_0_0"/>
    <touch site="touch_site_1_0_0" name="touch_1_0_0"/>
    <touch site="touch_site_2_0_0" name="touch_2_0_0"/>
    <touch site="touch_site_3_0_0" name="touch_3_0_0"/>
    <accelerometer site="imu" name="torso_accel"/>
    <gyro site="imu" name="torso_gyro"/>
    <velocimeter site="imu" name="torso_vel"/>
    <subtreeangmom body="torso" name="torso_angmom"/>
  </sensor>
</mujoco>
