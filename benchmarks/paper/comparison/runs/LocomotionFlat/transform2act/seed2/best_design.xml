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
    <body name="torso" pos="0 0 0.75643">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.688546 0.725192 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0736597 0.140501" pos="0.0150583 0.0142974 -0.0103823" quat="0.850651 0.36199 -0.381256 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.0810257 0.140501" pos="0.0150583 0.0142974 -0.0103823" quat="0.850651 0.36199 -0.381256 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="0.106192 0.100826 -0.0732163">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.49548 -0.868619 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0440773 0.298866" pos="-0.0923196 -0.0526612 -0.0531416" quat="0.850651 -0.260489 0.45666 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.048485 0.298866" pos="-0.0923196 -0.0526612 -0.0531416" quat="0.850651 -0.260489 0.45666 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="-0.324513 -0.18511 -0.186798">
            <joint name="joint_0_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.724579 0.689192 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.0527045 0.277791" pos="0.0758572 -0.0797522 -0.0550335" quat="0.850651 -0.380934 -0.36233 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_0_0_0" size="0.0579749 0.277791" pos="0.0758572 -0.0797522 -0.0550335" quat="0.850651 -0.380934 -0.36233 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.71885 -0.695165 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0732696 0.226659" pos="-0.069675 -0.0720489 -0.050114" quat="0.850651 -0.377922 0.36547 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.0805965 0.226659" pos="-0.069675 -0.0720489 -0.050114" quat="0.850651 -0.377922 0.36547 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="-0.210606 -0.217781 -0.151479">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.959344 -0.282239 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0487543 0.296452" pos="-0.0511322 0.173801 -0.0905831" quat="0.850651 0.504357 0.148382 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.0536297 0.296452" pos="-0.0511322 0.173801 -0.0905831" quat="0.850651 0.504357 0.148382 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="-0.125969 0.428175 -0.22316">
            <joint name="joint_1_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.87399 -0.485944 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.0419127 0.138982" pos="0.0134233 0.0241424 0.0138116" quat="0.850651 -0.459484 0.255476 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_1_0_0" size="0.046104 0.138982" pos="0.0134233 0.0241424 0.0138116" quat="0.850651 -0.459484 0.255476 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.0425746 -0.999093 0" limited="true"/>
        <geom name="limb_geom_2" size="0.0559902 0.231789" pos="-0.139101 -0.00592753 -0.0696135" quat="0.850651 -0.0223828 0.525254 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.0615892 0.231789" pos="-0.139101 -0.00592753 -0.0696135" quat="0.850651 -0.0223828 0.525254 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_2_0" pos="-0.346231 -0.014754 -0.173273">
          <joint name="joint_2_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.823354 -0.567528 0" limited="true"/>
          <geom name="limb_geom_2_0" size="0.0692492 0.180233" pos="-0.0754108 0.109404 -0.0664379" quat="0.850651 0.432863 0.298367 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_2_0" size="0.0761741 0.180233" pos="-0.0754108 0.109404 -0.0664379" quat="0.850651 0.432863 0.298367 0" type="capsule" rgba="0 0 0 0"/>
        </body>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.0831174 0.99654 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0460692 0.194384" pos="0.0892298 -0.0074423 -0.0447698" quat="0.850651 -0.0436974 -0.523912 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.0506761 0.194384" pos="0.0892298 -0.0074423 -0.0447698" quat="0.850651 -0.0436974 -0.523912 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_3_0" pos="0.26249 -0.0218933 -0.131701">
          <joint name="joint_3_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.329893 -0.944018 0" limited="true"/>
          <geom name="limb_geom_3_0" size="0.0462838 0.2984" pos="-0.122296 -0.0427373 -0.0647744" quat="0.850651 -0.173435 0.4963 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_3_0" size="0.0509122 0.2984" pos="-0.122296 -0.0427373 -0.0647744" quat="0.850651 -0.173435 0.4963 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_3_0_0" pos="-0.374252 -0.130785 -0.198223">
            <joint name="joint_3_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.979456 0.201656 0" limited="true"/>
            <geom name="limb_geom_3_0_0" size="0.0677959 0.265584" pos="0.0161071 0.0782331 -0.039937" quat="0.850651 0.514931 -0.106017 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_3_0_0" size="0.0745755 0.265584" pos="0.0161071 0.0782331 -0.039937" quat="0.850651 0.514931 -0.106017 0" type="capsule" rgba="0 0 0 0"/>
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
    <exclude body1="limb_3_0" body2="limb_3_0_0"/>
  </contact>

  <actuator>
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="147.087"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="334.083"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="235.474"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="177.048"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="196.092"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="252.45"/>
    <general name="motor_2_0" joint="joint_2_0" ctrlrange="-1 1" ctrllimited="true" gear="233.808"/>
    <general name="motor_3_0" joint="joint_3_0" ctrlrange="-1 1" ctrllimited="true" gear="149.611"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="346.438"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="210.449"/>
    <general name="motor_3_0_0" joint="joint_3_0_0" ctrlrange="-1 1" ctrllimited="true" gear="353.23"/>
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
    <touch site="touch_site_3_0_0" name="touch_3_0_0"/>
    <accelerometer site="imu" name="torso_accel"/>
    <gyro site="imu" name="torso_gyro"/>
    <velocimeter site="imu" name="torso_vel"/>
    <subtreeangmom body="torso" name="torso_angmom"/>
  </sensor>
</mujoco>
