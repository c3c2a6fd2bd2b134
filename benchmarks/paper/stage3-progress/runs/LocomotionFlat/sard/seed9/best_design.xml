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
    <body name="torso" pos="0 0 0.977745">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0 1 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0348035 0.234998" pos="0.13489 0 -0.0674452" quat="0.850651 0 -0.525731 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.0382838 0.234998" pos="0.13489 0 -0.0674452" quat="0.850651 0 -0.525731 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="0.345079 0 -0.172539">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.032646 0.282255" pos="-0.246916 0 -0.123458" quat="0.850651 0 0.525731 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.0359106 0.282255" pos="-0.246916 0 -0.123458" quat="0.850651 0 0.525731 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="-0.499373 0 -0.249686">
            <joint name="joint_0_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.0331761 0.183036" pos="-0.14527 0 -0.0726348" quat="0.850651 0 0.525731 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_0_0_0" size="0.0364937 0.183036" pos="-0.14527 0 -0.0726348" quat="0.850651 0 0.525731 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.307779 -0.951458 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0300519 0.358469" pos="-0.153728 -0.0497281 -0.0807855" quat="0.850651 -0.161809 0.500211 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.0330571 0.358469" pos="-0.153728 -0.0497281 -0.0807855" quat="0.850651 -0.161809 0.500211 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="-0.458789 -0.14841 -0.241098">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.237305 0.971435 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0320341 0.316165" pos="0.158307 0.0386719 -0.0814812" quat="0.850651 0.124759 -0.510714 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.0352375 0.316165" pos="0.158307 0.0386719 -0.0814812" quat="0.850651 0.124759 -0.510714 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="0.433016 0.105779 -0.222875">
            <joint name="joint_1_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.799497 -0.600671 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.0300159 0.191323" pos="-0.047918 -0.0637792 -0.0398871" quat="0.850651 -0.42032 0.315791 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_1_0_0" size="0.0330175 0.191323" pos="-0.047918 -0.0637792 -0.0398871" quat="0.850651 -0.42032 0.315791 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0 1 0" limited="true"/>
        <geom name="limb_geom_2" size="0.0319344 0.36688" pos="0.170935 0 -0.0854676" quat="0.850651 0 -0.525731 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.0351278 0.36688" pos="0.170935 0 -0.0854676" quat="0.850651 0 -0.525731 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_2_0" pos="0.499083 0 -0.249541">
          <joint name="joint_2_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_2_0" size="0.0943581 0.367847" pos="-0.16536 0 -0.08268" quat="0.850651 0 0.525731 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_2_0" size="0.103794 0.367847" pos="-0.16536 0 -0.08268" quat="0.850651 0 0.525731 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_2_0_0" pos="-0.494372 0 -0.247186">
            <joint name="joint_2_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_2_0_0" size="0.0310512 0.326782" pos="-0.207651 0 -0.103826" quat="0.850651 0 0.525731 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_2_0_0" size="0.0341563 0.326782" pos="-0.207651 0 -0.103826" quat="0.850651 0 0.525731 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.307779 -0.951458 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0300519 0.358469" pos="-0.153728 0.0497281 -0.0807855" quat="0.850651 0.161809 0.500211 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.0330571 0.358469" pos="-0.153728 0.0497281 -0.0807855" quat="0.850651 0.161809 0.500211 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_3_0" pos="-0.458789 0.14841 -0.241098">
          <joint name="joint_3_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.237305 0.971435 0" limited="true"/>
          <geom name="limb_geom_3_0" size="0.0320341 0.316165" pos="0.158307 -0.0386719 -0.0814812" quat="0.850651 -0.124759 -0.510714 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_3_0" size="0.0352375 0.316165" pos="0.158307 -0.0386719 -0.0814812" quat="0.850651 -0.124759 -0.510714 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_3_0_0" pos="0.433016 -0.105779 -0.222875">
            <joint name="joint_3_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.799497 -0.600671 0" limited="true"/>
            <geom name="limb_geom_3_0_0" size="0.0300159 0.191323" pos="-0.047918 0.0637792 -0.0398871" quat="0.850651 0.42032 0.315791 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_3_0_0" size="0.0330175 0.191323" pos="-0.047918 0.0637792 -0.0398871" quat="0.850651 0.42032 0.315791 0" type="capsule" rgba="0 0 0 0"/>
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
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="251.94"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="26.1783"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="365.858"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="26.1783"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="201"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="397.226"/>
    <general name="motor_2_0" joint="joint_2_0" ctrlrange="-1 1" ctrllimited="true" gear="399.67"/>
    <general name="motor_3_0" joint="joint_3_0" ctrlrange="-1 1" ctrllimited="true" gear="397.226"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="74.8084"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="153.997"/>
    <general name="motor_2_0_0" joint="joint_2_0_0" ctrlrange="-1 1" ctrllimited="true" gear="172.561"/>
    <general name="motor_3_0_0" joint="joint_3_0_0" ctrlrange="-1 1" ctrllimited="true" gear="153.997"/>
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
