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
    <body name="torso" pos="0 0 0.772694">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.466804 0.884361 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0494361 0.1083" pos="0.0319583 -0.016869 -0.0180686" quat="0.850651 -0.245413 -0.464936 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.0543797 0.1083" pos="0.0319583 -0.016869 -0.0180686" quat="0.850651 -0.245413 -0.464936 0" type="capsule" rgba="0 0 0 0"/>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.619597 0.78492 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0671142 0.352006" pos="0.1402 -0.11067 -0.0893082" quat="0.850651 -0.325741 -0.412657 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.0738256 0.352006" pos="0.1402 -0.11067 -0.0893082" quat="0.850651 -0.325741 -0.412657 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="0.387327 -0.305746 -0.24673">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.766695 -0.642011 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0809143 0.370896" pos="-0.101669 0.121414 -0.0791798" quat="0.850651 0.403075 0.337525 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.0890057 0.370896" pos="-0.101669 0.121414 -0.0791798" quat="0.850651 0.403075 0.337525 0" type="capsule" rgba="0 0 0 0"/>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.95759 -0.288133 0" limited="true"/>
        <geom name="limb_geom_2" size="0.067021 0.374421" pos="-0.0473525 -0.157373 -0.0821712" quat="0.850651 -0.503435 0.151481 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.0737231 0.374421" pos="-0.0473525 -0.157373 -0.0821712" quat="0.850651 -0.503435 0.151481 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_2_0" pos="-0.143846 -0.478062 -0.249617">
          <joint name="joint_2_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.999981 0.00618053 0" limited="true"/>
          <geom name="limb_geom_2_0" size="0.0643306 0.227551" pos="0.00109173 0.176636 -0.0883199" quat="0.850651 0.525721 -0.0032493 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_2_0" size="0.0707636 0.227551" pos="0.00109173 0.176636 -0.0883199" quat="0.850651 0.525721 -0.0032493 0" type="capsule" rgba="0 0 0 0"/>
        </body>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.26729 0.963616 0" limited="true"/>
        <geom name="limb_geom_3" size="0.069059 0.356989" pos="0.170017 0.0471596 -0.088218" quat="0.850651 0.140523 -0.506603 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.075965 0.356989" pos="0.170017 0.0471596 -0.088218" quat="0.850651 0.140523 -0.506603 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_3_0" pos="0.4777 0.132505 -0.247868">
          <joint name="joint_3_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.14419 0.98955 0" limited="true"/>
          <geom name="limb_geom_3_0" size="0.0677064 0.138645" pos="0.0636577 -0.00927572 -0.032165" quat="0.850651 -0.075805 -0.520237 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_3_0" size="0.0744771 0.138645" pos="0.0636577 -0.00927572 -0.032165" quat="0.850651 -0.075805 -0.520237 0" type="capsule" rgba="0 0 0 0"/>
        </body>
      </body>
    </body>
  </worldbody>

  <contact>
    <exclude body1="torso" body2="limb_0"/>
    <exclude body1="torso" body2="limb_1"/>
    <exclude body1="torso" body2="limb_2"/>
    <exclude body1="torso" body2="limb_3"/>
    <exclude body1="limb_1" body2="limb_1_0"/>
    <exclude body1="limb_2" body2="limb_2_0"/>
    <exclude body1="limb_3" body2="limb_3_0"/>
  </contact>

  <actuator>
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="256.231"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="369.427"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="220.527"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="370.802"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="377.237"/>
    <general name="motor_2_0" joint="joint_2_0" ctrlrange="-1 1" ctrllimited="true" gear="245.926"/>
    <general name="motor_3_0" joint="joint_3_0" ctrlrange="-1 1" ctrllimited="true" gear="378.343"/>
  </actuator>

  <sensor>
    <touch site="touch_site_0" name="touch_0"/>
    <touch site="touch_site_1" name="touch_1"/>
    <touch site="touch_site_2" name="touch_2"/>
    <touch site="touch_site_3" name="touch_3"/>
    <touch site="touch_site_1_0" name="touch_1_0"/>
    <touch site="touch_site_2_0" name="touch_2_0"/>
    <touch site="touch_site_3_0" name="touch_3_0"/>
    <accelerometer site="imu" name="torso_accel"/>
    <gyro site="imu" name="torso_gyro"/>
    <velocimeter site="imu" name="torso_vel"/>
    <subtreeangmom body="torso" name="torso_angmom"/>
  </sensor>
</mujoco>
