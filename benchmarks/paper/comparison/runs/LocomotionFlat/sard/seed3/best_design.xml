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
    <body name="torso" pos="0 0 0.833983">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0 -1 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0321636 0.362755" pos="-0.152989 0 -0.0764943" quat="0.850651 0 0.525731 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.03538 0.362755" pos="-0.152989 0 -0.0764943" quat="0.850651 0 0.525731 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="-0.477446 0 -0.238723">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0 1 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.059419 0.183325" pos="0.102475 0 -0.0512377" quat="0.850651 0 -0.525731 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.0653609 0.183325" pos="0.102475 0 -0.0512377" quat="0.850651 0 -0.525731 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="0.266447 0 -0.133223">
            <joint name="joint_0_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0 1 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.0372639 0.215041" pos="0.083193 0 -0.0415965" quat="0.850651 0 -0.525731 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_0_0_0" size="0.0409903 0.215041" pos="0.083193 0 -0.0415965" quat="0.850651 0 -0.525731 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.983277 -0.182116 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0353808 0.296209" pos="-0.0363193 -0.196094 -0.0997146" quat="0.850651 -0.516939 0.0957441 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.0389189 0.296209" pos="-0.0363193 -0.196094 -0.0997146" quat="0.850651 -0.516939 0.0957441 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="-0.0845687 -0.456601 -0.232183">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.677569 0.735459 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0321761 0.17465" pos="0.0537461 0.0495156 -0.0365392" quat="0.850651 0.356219 -0.386654 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.0353937 0.17465" pos="0.0537461 0.0495156 -0.0365392" quat="0.850651 0.356219 -0.386654 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="0.168634 0.15536 -0.114645">
            <joint name="joint_1_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.0684513 -0.997654 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.0500018 0.170285" pos="-0.0599322 0.00411208 -0.0300365" quat="0.850651 0.035987 0.524498 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_1_0_0" size="0.055002 0.170285" pos="-0.0599322 0.00411208 -0.0300365" quat="0.850651 0.035987 0.524498 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0 1 0" limited="true"/>
        <geom name="limb_geom_2" size="0.0321636 0.352708" pos="0.144003 0 -0.0720013" quat="0.850651 0 -0.525731 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.03538 0.352708" pos="0.144003 0 -0.0720013" quat="0.850651 0 -0.525731 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_2_0" pos="0.459474 0 -0.229737">
          <joint name="joint_2_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_2_0" size="0.059419 0.313013" pos="-0.218471 0 -0.109236" quat="0.850651 0 0.525731 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_2_0" size="0.0653609 0.313013" pos="-0.218471 0 -0.109236" quat="0.850651 0 0.525731 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_2_0_0" pos="-0.498439 0 -0.249219">
            <joint name="joint_2_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_2_0_0" size="0.0372639 0.192677" pos="-0.06319 0 -0.031595" quat="0.850651 0 0.525731 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_2_0_0" size="0.0409903 0.192677" pos="-0.06319 0 -0.031595" quat="0.850651 0 0.525731 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.983277 -0.182116 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0353808 0.296209" pos="-0.0363193 0.196094 -0.0997146" quat="0.850651 0.516939 0.0957441 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.0389189 0.296209" pos="-0.0363193 0.196094 -0.0997146" quat="0.850651 0.516939 0.0957441 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_3_0" pos="-0.0845687 0.456601 -0.232183">
          <joint name="joint_3_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.677569 0.735459 0" limited="true"/>
          <geom name="limb_geom_3_0" size="0.0321761 0.17465" pos="0.0537461 -0.0495156 -0.0365392" quat="0.850651 -0.356219 -0.386654 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_3_0" size="0.0353937 0.17465" pos="0.0537461 -0.0495156 -0.0365392" quat="0.850651 -0.356219 -0.386654 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_3_0_0" pos="0.168634 -0.15536 -0.114645">
            <joint name="joint_3_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.0684513 -0.997654 0" limited="true"/>
            <geom name="limb_geom_3_0_0" size="0.0500018 0.170285" pos="-0.0599322 -0.00411208 -0.0300365" quat="0.850651 -0.035987 0.524498 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_3_0_0" size="0.055002 0.170285" pos="-0.0599322 -0.00411208 -0.0300365" quat="0.850651 -0.035987 0.524498 0" type="capsule" rgba="0 0 0 0"/>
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
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="396.529"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="25.3852"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="396.529"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="25.3852"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="399.25"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="151.805"/>
    <general name="motor_2_0" joint="joint_2_0" ctrlrange="-1 1" ctrllimited="true" gear="399.25"/>
    <general name="motor_3_0" joint="joint_3_0" ctrlrange="-1 1" ctrllimited="true" gear="151.805"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="144.248"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="211.048"/>
    <general name="motor_2_0_0" joint="joint_2_0_0" ctrlrange="-1 1" ctrllimited="true" gear="144.248"/>
    <general name="motor_3_0_0" joint="joint_3_0_0" ctrlrange="-1 1" ctrllimited="true" gear="211.048"/>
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
