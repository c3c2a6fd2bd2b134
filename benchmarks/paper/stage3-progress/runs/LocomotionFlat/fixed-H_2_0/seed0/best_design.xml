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
    <body name="torso" pos="0 0 0.711457">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0 -1 0" limited="true"/>
        <geom name="limb_geom_0" size="0.035906 0.272785" pos="-0.0680327 0 -0.0340164" quat="0.850651 0 0.525731 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.0394966 0.272785" pos="-0.0680327 0 -0.0340164" quat="0.850651 0 0.525731 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="-0.312019 0 -0.156009">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0318504 0.328417" pos="-0.131288 0 -0.0656441" quat="0.850651 0 0.525731 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.0350355 0.328417" pos="-0.131288 0 -0.0656441" quat="0.850651 0 0.525731 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="-0.425033 0 -0.212517">
            <joint name="joint_0_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.0303078 0.191947" pos="-0.0535634 0 -0.0267817" quat="0.850651 0 0.525731 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_0_0_0" size="0.0333386 0.191947" pos="-0.0535634 0 -0.0267817" quat="0.850651 0 0.525731 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="1 0 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0315242 0.370705" pos="0 -0.154645 -0.0773223" quat="0.850651 -0.525731 0 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.0346766 0.370705" pos="0 -0.154645 -0.0773223" quat="0.850651 -0.525731 0 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="0 -0.486213 -0.243107">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="1 0 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0336239 0.194796" pos="0 -0.0891127 -0.0445564" quat="0.850651 -0.525731 0 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.0369863 0.194796" pos="0 -0.0891127 -0.0445564" quat="0.850651 -0.525731 0 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="0 -0.263344 -0.131672">
            <joint name="joint_1_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-1 0 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.0518501 0.10595" pos="0 0.0697628 -0.0348814" quat="0.850651 0.525731 0 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_1_0_0" size="0.0570351 0.10595" pos="0 0.0697628 -0.0348814" quat="0.850651 0.525731 0 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0 1 0" limited="true"/>
        <geom name="limb_geom_2" size="0.035906 0.272785" pos="0.0680327 0 -0.0340164" quat="0.850651 0 -0.525731 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.0394966 0.272785" pos="0.0680327 0 -0.0340164" quat="0.850651 0 -0.525731 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_2_0" pos="0.312019 0 -0.156009">
          <joint name="joint_2_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0 1 0" limited="true"/>
          <geom name="limb_geom_2_0" size="0.0318504 0.328417" pos="0.131288 0 -0.0656441" quat="0.850651 0 -0.525731 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_2_0" size="0.0350355 0.328417" pos="0.131288 0 -0.0656441" quat="0.850651 0 -0.525731 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_2_0_0" pos="0.425033 0 -0.212517">
            <joint name="joint_2_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0 1 0" limited="true"/>
            <geom name="limb_geom_2_0_0" size="0.0303078 0.191947" pos="0.0535634 0 -0.0267817" quat="0.850651 0 -0.525731 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_2_0_0" size="0.0333386 0.191947" pos="0.0535634 0 -0.0267817" quat="0.850651 0 -0.525731 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-1 0 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0315242 0.370705" pos="0 0.154645 -0.0773223" quat="0.850651 0.525731 0 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.0346766 0.370705" pos="0 0.154645 -0.0773223" quat="0.850651 0.525731 0 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_3_0" pos="0 0.486213 -0.243107">
          <joint name="joint_3_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-1 0 0" limited="true"/>
          <geom name="limb_geom_3_0" size="0.0336239 0.194796" pos="0 0.0891127 -0.0445564" quat="0.850651 0.525731 0 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_3_0" size="0.0369863 0.194796" pos="0 0.0891127 -0.0445564" quat="0.850651 0.525731 0 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_3_0_0" pos="0 0.263344 -0.131672">
            <joint name="joint_3_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="1 0 0" limited="true"/>
            <geom name="limb_geom_3_0_0" size="0.0518501 0.10595" pos="0 -0.0697628 -0.0348814" quat="0.850651 -0.525731 0 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_3_0_0" size="0.0570351 0.10595" pos="0 -0.0697628 -0.0348814" quat="0.850651 -0.525731 0 0" type="capsule" rgba="0 0 0 0"/>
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
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="399.081"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="383.572"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="399.081"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="383.572"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="274.1"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="382.613"/>
    <general name="motor_2_0" joint="joint_2_0" ctrlrange="-1 1" ctrllimited="true" gear="274.1"/>
    <general name="motor_3_0" joint="joint_3_0" ctrlrange="-1 1" ctrllimited="true" gear="382.613"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="110.748"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="230.997"/>
    <general name="motor_2_0_0" joint="joint_2_0_0" ctrlrange="-1 1" ctrllimited="true" gear="110.748"/>
    <general name="motor_3_0_0" joint="joint_3_0_0" ctrlrange="-1 1" ctrllimited="true" gear="230.997"/>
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
