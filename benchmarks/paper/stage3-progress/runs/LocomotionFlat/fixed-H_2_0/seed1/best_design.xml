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
    <body name="torso" pos="0 0 0.797985">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0 1 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0533518 0.355192" pos="0.17738 0 -0.0886901" quat="0.850651 0 -0.525731 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.058687 0.355192" pos="0.17738 0 -0.0886901" quat="0.850651 0 -0.525731 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="0.495073 0 -0.247537">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0927075 0.0497509" pos="-0.0419851 0 -0.0209925" quat="0.850651 0 0.525731 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.101978 0.0497509" pos="-0.0419851 0 -0.0209925" quat="0.850651 0 0.525731 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="-0.0864836 0 -0.0432418">
            <joint name="joint_0_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0 1 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.054733 0.243386" pos="0.0727673 0 -0.0363837" quat="0.850651 0 -0.525731 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_0_0_0" size="0.0602063 0.243386" pos="0.0727673 0 -0.0363837" quat="0.850651 0 -0.525731 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="1 0 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0422051 0.312163" pos="0 -0.202298 -0.101149" quat="0.850651 -0.525731 0 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.0464256 0.312163" pos="0 -0.202298 -0.101149" quat="0.850651 -0.525731 0 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="0 -0.481505 -0.240753">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="1 0 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0750972 0.260843" pos="0 -0.230989 -0.115494" quat="0.850651 -0.525731 0 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.0826069 0.260843" pos="0 -0.230989 -0.115494" quat="0.850651 -0.525731 0 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="0 -0.464294 -0.232147">
            <joint name="joint_1_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="1 0 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.0992266 0.105719" pos="0 0.0428392 0.0214196" quat="0.850651 -0.525731 0 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_1_0_0" size="0.109149 0.105719" pos="0 0.0428392 0.0214196" quat="0.850651 -0.525731 0 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0 -1 0" limited="true"/>
        <geom name="limb_geom_2" size="0.0533518 0.355192" pos="-0.17738 0 -0.0886901" quat="0.850651 0 0.525731 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.058687 0.355192" pos="-0.17738 0 -0.0886901" quat="0.850651 0 0.525731 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_2_0" pos="-0.495073 0 -0.247537">
          <joint name="joint_2_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0 1 0" limited="true"/>
          <geom name="limb_geom_2_0" size="0.0927075 0.0497509" pos="0.0419851 0 -0.0209925" quat="0.850651 0 -0.525731 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_2_0" size="0.101978 0.0497509" pos="0.0419851 0 -0.0209925" quat="0.850651 0 -0.525731 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_2_0_0" pos="0.0864836 0 -0.0432418">
            <joint name="joint_2_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_2_0_0" size="0.054733 0.243386" pos="-0.0727673 0 -0.0363837" quat="0.850651 0 0.525731 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_2_0_0" size="0.0602063 0.243386" pos="-0.0727673 0 -0.0363837" quat="0.850651 0 0.525731 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-1 0 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0422051 0.312163" pos="0 0.202298 -0.101149" quat="0.850651 0.525731 0 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.0464256 0.312163" pos="0 0.202298 -0.101149" quat="0.850651 0.525731 0 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_3_0" pos="0 0.481505 -0.240753">
          <joint name="joint_3_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-1 0 0" limited="true"/>
          <geom name="limb_geom_3_0" size="0.0750972 0.260843" pos="0 0.230989 -0.115494" quat="0.850651 0.525731 0 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_3_0" size="0.0826069 0.260843" pos="0 0.230989 -0.115494" quat="0.850651 0.525731 0 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_3_0_0" pos="0 0.464294 -0.232147">
            <joint name="joint_3_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-1 0 0" limited="true"/>
            <geom name="limb_geom_3_0_0" size="0.0992266 0.105719" pos="0 -0.0428392 0.0214196" quat="0.850651 0.525731 0 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_3_0_0" size="0.109149 0.105719" pos="0 -0.0428392 0.0214196" quat="0.850651 0.525731 0 0" type="capsule" rgba="0 0 0 0"/>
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
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="391.665"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="399.87"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="391.665"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="399.87"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="65.4359"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="394.054"/>
    <general name="motor_2_0" joint="joint_2_0" ctrlrange="-1 1" ctrllimited="true" gear="65.4359"/>
    <general name="motor_3_0" joint="joint_3_0" ctrlrange="-1 1" ctrllimited="true" gear="394.054"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="145.159"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="385.042"/>
    <general name="motor_2_0_0" joint="joint_2_0_0" ctrlrange="-1 1" ctrllimited="true" gear="145.159"/>
    <general name="motor_3_0_0" joint="joint_3_0_0" ctrlrange="-1 1" ctrllimited="true" gear="385.042"/>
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
