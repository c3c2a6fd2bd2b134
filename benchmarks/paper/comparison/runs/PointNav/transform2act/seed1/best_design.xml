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
    <body name="torso" pos="0 0 0.79363">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.272111 0.962266 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0807782 0.320943" pos="0.109683 -0.0310163 -0.056992" quat="0.850651 -0.143057 -0.505893 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.088856 0.320943" pos="0.109683 -0.0310163 -0.056992" quat="0.850651 -0.143057 -0.505893 0" type="capsule" rgba="0 0 0 0"/>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.607573 0.794264 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0498082 0.349936" pos="0.147123 -0.112542 -0.0926158" quat="0.850651 -0.31942 -0.417569 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.054789 0.349936" pos="0.147123 -0.112542 -0.0926158" quat="0.850651 -0.31942 -0.417569 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="0.395721 -0.302707 -0.249112">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.512836 -0.858487 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0964452 0.362367" pos="-0.147689 0.0882255 -0.0860173" quat="0.850651 0.269614 0.451333 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.10609 0.362367" pos="-0.147689 0.0882255 -0.0860173" quat="0.850651 0.269614 0.451333 0" type="capsule" rgba="0 0 0 0"/>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.992516 -0.122116 0" limited="true"/>
        <geom name="limb_geom_2" size="0.0416754 0.322822" pos="-0.0256159 -0.208197 -0.104883" quat="0.850651 -0.521796 0.0642003 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.045843 0.322822" pos="-0.0256159 -0.208197 -0.104883" quat="0.850651 -0.521796 0.0642003 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_2_0" pos="-0.0608758 -0.494776 -0.249254">
          <joint name="joint_2_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.958598 0.284763 0" limited="true"/>
          <geom name="limb_geom_2_0" size="0.0471942 0.350924" pos="0.0450044 0.151498 -0.0790208" quat="0.850651 0.503965 -0.149709 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_2_0" size="0.0519136 0.350924" pos="0.0450044 0.151498 -0.0790208" quat="0.850651 0.503965 -0.149709 0" type="capsule" rgba="0 0 0 0"/>
        </body>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.456556 0.889695 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0867297 0.309089" pos="0.197873 0.10154 -0.111203" quat="0.850651 0.240025 -0.46774 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.0954026 0.309089" pos="0.197873 0.10154 -0.111203" quat="0.850651 0.240025 -0.46774 0" type="capsule" rgba="0 0 0 0"/>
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
  </contact>

  <actuator>
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="341.264"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="322.317"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="362.958"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="304.453"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="388.206"/>
    <general name="motor_2_0" joint="joint_2_0" ctrlrange="-1 1" ctrllimited="true" gear="208.527"/>
  </actuator>

  <sensor>
    <touch site="touch_site_0" name="touch_0"/>
    <touch site="touch_site_1" name="touch_1"/>
    <touch site="touch_site_2" name="touch_2"/>
    <touch site="touch_site_3" name="touch_3"/>
    <touch site="touch_site_1_0" name="touch_1_0"/>
    <touch site="touch_site_2_0" name="touch_2_0"/>
    <accelerometer site="imu" name="torso_accel"/>
    <gyro site="imu" name="torso_gyro"/>
    <velocimeter site="imu" name="torso_vel"/>
    <subtreeangmom body="torso" name="torso_angmom"/>
  </sensor>
</mujoco>
