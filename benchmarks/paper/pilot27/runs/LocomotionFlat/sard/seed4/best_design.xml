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
    <body name="torso" pos="0 0 1.03856">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.887534 -0.460742 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0946044 0.353878" pos="-0.0843874 0.162557 -0.0915778" quat="0.850651 0.466604 0.242226 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.104065 0.353878" pos="-0.0843874 0.162557 -0.0915778" quat="0.850651 0.466604 0.242226 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="-0.230221 0.443478 -0.249837">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.683897 -0.729579 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0960315 0.32884" pos="-0.149805 0.140425 -0.102665" quat="0.850651 0.359546 0.383562 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.105635 0.32884" pos="-0.149805 0.140425 -0.102665" quat="0.850651 0.359546 0.383562 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="-0.364392 0.341576 -0.249727">
            <joint name="joint_0_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.254324 -0.967119 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.0568329 0.300247" pos="-0.221654 0.0582885 -0.114595" quat="0.850651 0.133706 0.508445 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_0_0_0" size="0.0625162 0.300247" pos="-0.221654 0.0582885 -0.114595" quat="0.850651 0.133706 0.508445 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.53559 -0.844478 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0750972 0.337964" pos="-0.160491 0.101787 -0.0950235" quat="0.850651 0.281576 0.443968 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.0826069 0.337964" pos="-0.160491 0.101787 -0.0950235" quat="0.850651 0.281576 0.443968 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="-0.415763 0.263688 -0.246166">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.785543 0.618807 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0786444 0.270622" pos="0.1336 0.169598 -0.10795" quat="0.850651 0.412984 -0.325326 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.0865088 0.270622" pos="0.1336 0.169598 -0.10795" quat="0.850651 0.412984 -0.325326 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="0.283383 0.35974 -0.228976">
            <joint name="joint_1_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.7172 0.696867 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.0706407 0.279014" pos="0.0618718 0.0636771 -0.0443928" quat="0.850651 0.377054 -0.366365 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_1_0_0" size="0.0777048 0.279014" pos="0.0618718 0.0636771 -0.0443928" quat="0.850651 0.377054 -0.366365 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.87816 0.478366 0" limited="true"/>
        <geom name="limb_geom_2" size="0.0387242 0.368969" pos="0.0769596 -0.141279 -0.08044" quat="0.850651 -0.461676 -0.251492 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.0425967 0.368969" pos="0.0769596 -0.141279 -0.08044" quat="0.850651 -0.461676 -0.251492 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_2_0" pos="0.234828 -0.431085 -0.245448">
          <joint name="joint_2_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.880703 -0.473669 0" limited="true"/>
          <geom name="limb_geom_2_0" size="0.0605356 0.330311" pos="-0.0839519 -0.156093 -0.0886187" quat="0.850651 -0.463013 0.249023 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_2_0" size="0.0665892 0.330311" pos="-0.0839519 -0.156093 -0.0886187" quat="0.850651 -0.463013 0.249023 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_2_0_0" pos="-0.223892 -0.416287 -0.236338">
            <joint name="joint_2_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.706067 -0.708146 0" limited="true"/>
            <geom name="limb_geom_2_0_0" size="0.0839677 0.0802128" pos="-0.0461838 0.0460482 -0.032609" quat="0.850651 0.371201 0.372294 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_2_0_0" size="0.0923644 0.0802128" pos="-0.0461838 0.0460482 -0.032609" quat="0.850651 0.371201 0.372294 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.848628 0.52899 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0356613 0.3705" pos="0.0889641 -0.14272 -0.0840887" quat="0.850651 -0.44615 -0.278106 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.0392274 0.3705" pos="0.0889641 -0.14272 -0.0840887" quat="0.850651 -0.44615 -0.278106 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_3_0" pos="0.264263 -0.423943 -0.249781">
          <joint name="joint_3_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.978088 -0.208193 0" limited="true"/>
          <geom name="limb_geom_3_0" size="0.0878939 0.357427" pos="-0.0373196 -0.175326 -0.0896271" quat="0.850651 -0.514211 0.109454 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_3_0" size="0.0966832 0.357427" pos="-0.0373196 -0.175326 -0.0896271" quat="0.850651 -0.514211 0.109454 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_3_0_0" pos="-0.103877 -0.488014 -0.249474">
            <joint name="joint_3_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.497404 -0.867519 0" limited="true"/>
            <geom name="limb_geom_3_0_0" size="0.092446 0.349461" pos="-0.157146 0.0901017 -0.090572" quat="0.850651 0.261501 0.456082 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_3_0_0" size="0.101691 0.349461" pos="-0.157146 0.0901017 -0.090572" quat="0.850651 0.261501 0.456082 0" type="capsule" rgba="0 0 0 0"/>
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
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="390.766"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="37.8126"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="103.162"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="326.214"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="397.63"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="29.4397"/>
    <general name="motor_2_0" joint="joint_2_0" ctrlrange="-1 1" ctrllimited="true" gear="367.126"/>
    <general name="motor_3_0" joint="joint_3_0" ctrlrange="-1 1" ctrllimited="true" gear="176.349"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="167.296"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="248.398"/>
    <general name="motor_2_0_0" joint="joint_2_0_0" ctrlrange="-1 1" ctrllimited="true" gear="25.9705"/>
    <general name="motor_3_0_0" joint="joint_3_0_0" ctrlrange="-1 1" ctrllimited="true" gear="95.9369"/>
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
