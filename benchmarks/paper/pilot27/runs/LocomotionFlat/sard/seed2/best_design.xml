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
    <body name="torso" pos="0 0 1.04328">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.997979 0.0635505 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0367893 0.373603" pos="0.010011 0.157209 -0.0787638" quat="0.850651 0.524668 -0.0334105 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.0404683 0.373603" pos="0.010011 0.157209 -0.0787638" quat="0.850651 0.524668 -0.0334105 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="0.0312471 0.490694 -0.245844">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.982547 -0.186015 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0450034 0.367322" pos="-0.0304375 0.160774 -0.0818149" quat="0.850651 0.516556 0.0977936 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.0495038 0.367322" pos="-0.0304375 0.160774 -0.0818149" quat="0.850651 0.516556 0.0977936 0" type="capsule" rgba="0 0 0 0"/>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.896323 0.443401 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0622472 0.358995" pos="0.0779677 -0.15761 -0.0879201" quat="0.850651 -0.471225 -0.23311 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.068472 0.358995" pos="0.0779677 -0.15761 -0.0879201" quat="0.850651 -0.471225 -0.23311 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="0.220342 -0.445415 -0.248468">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.923235 -0.384237 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0998147 0.356151" pos="-0.0576066 0.138416 -0.0749623" quat="0.850651 0.485373 0.202005 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.109796 0.356151" pos="-0.0576066 0.138416 -0.0749623" quat="0.850651 0.485373 0.202005 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="-0.180006 0.432513 -0.234238">
            <joint name="joint_1_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.998317 -0.0579894 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.0999234 0.342857" pos="-0.0104991 0.180748 -0.0905263" quat="0.850651 0.524846 0.0304868 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_1_0_0" size="0.109916 0.342857" pos="-0.0104991 0.180748 -0.0905263" quat="0.850651 0.524846 0.0304868 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.545302 0.83824 0" limited="true"/>
        <geom name="limb_geom_2" size="0.0622472 0.360165" pos="0.148273 -0.0964563 -0.088443" quat="0.850651 -0.286682 -0.440689 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.068472 0.360165" pos="0.148273 -0.0964563 -0.088443" quat="0.850651 -0.286682 -0.440689 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_2_0" pos="0.418304 -0.27212 -0.249514">
          <joint name="joint_2_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.108474 -0.994099 0" limited="true"/>
          <geom name="limb_geom_2_0" size="0.0998147 0.367369" pos="-0.159014 0.0173513 -0.0799791" quat="0.850651 0.057028 0.522629 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_2_0" size="0.109796 0.367369" pos="-0.159014 0.0173513 -0.0799791" quat="0.850651 0.057028 0.522629 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_2_0_0" pos="-0.48566 0.0529941 -0.244271">
            <joint name="joint_2_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.183319 -0.983054 0" limited="true"/>
            <geom name="limb_geom_2_0_0" size="0.0999234 0.349243" pos="-0.183599 -0.0342374 -0.093382" quat="0.850651 -0.0963764 0.516822 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_2_0_0" size="0.109916 0.349243" pos="-0.183599 -0.0342374 -0.093382" quat="0.850651 -0.0963764 0.516822 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.0844576 -0.996427 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0367893 0.377866" pos="-0.160764 -0.0136264 -0.0806701" quat="0.850651 -0.044402 0.523853 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.0404683 0.377866" pos="-0.160764 -0.0136264 -0.0806701" quat="0.850651 -0.044402 0.523853 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_3_0" pos="-0.49753 -0.0421708 -0.249657">
          <joint name="joint_3_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.0112961 -0.999936 0" limited="true"/>
          <geom name="limb_geom_3_0" size="0.0450034 0.36552" pos="-0.162007 -0.00183017 -0.0810088" quat="0.850651 -0.00593871 0.525698 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_3_0" size="0.0495038 0.36552" pos="-0.162007 -0.00183017 -0.0810088" quat="0.850651 -0.00593871 0.525698 0" type="capsule" rgba="0 0 0 0"/>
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
    <exclude body1="limb_1_0" body2="limb_1_0_0"/>
    <exclude body1="limb_2_0" body2="limb_2_0_0"/>
  </contact>

  <actuator>
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="370.137"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="312.779"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="312.779"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="370.137"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="330.467"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="394.967"/>
    <general name="motor_2_0" joint="joint_2_0" ctrlrange="-1 1" ctrllimited="true" gear="394.967"/>
    <general name="motor_3_0" joint="joint_3_0" ctrlrange="-1 1" ctrllimited="true" gear="330.467"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="354.109"/>
    <general name="motor_2_0_0" joint="joint_2_0_0" ctrlrange="-1 1" ctrllimited="true" gear="354.109"/>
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
    <touch site="touch_site_1_0_0" name="touch_1_0_0"/>
    <touch site="touch_site_2_0_0" name="touch_2_0_0"/>
    <accelerometer site="imu" name="torso_accel"/>
    <gyro site="imu" name="torso_gyro"/>
    <velocimeter site="imu" name="torso_vel"/>
    <subtreeangmom body="torso" name="torso_angmom"/>
  </sensor>
</mujoco>
