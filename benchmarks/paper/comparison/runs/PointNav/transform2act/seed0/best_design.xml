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
    <body name="torso" pos="0 0 0.964275">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.999004 -0.0446145 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0373017 0.212079" pos="-0.00785704 -0.175934 -0.0880548" quat="0.850651 -0.525208 0.0234552 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.0410319 0.212079" pos="-0.00785704 -0.175934 -0.0880548" quat="0.850651 -0.525208 0.0234552 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="-0.0163199 -0.365435 -0.182899">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.884505 0.46653 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0539689 0.293724" pos="0.104336 0.197814 -0.111822" quat="0.850651 0.465012 -0.245269 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.0593658 0.293724" pos="0.104336 0.197814 -0.111822" quat="0.850651 0.465012 -0.245269 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="0.226901 0.430186 -0.243179">
            <joint name="joint_0_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.857663 -0.514213 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.0439202 0.364043" pos="-0.0763116 0.127281 -0.0742024" quat="0.850651 0.4509 0.270338 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_0_0_0" size="0.0483122 0.364043" pos="-0.0763116 0.127281 -0.0742024" quat="0.850651 0.4509 0.270338 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.82967 0.558255 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0788799 0.321632" pos="0.11777 -0.175028 -0.10548" quat="0.850651 -0.436183 -0.293492 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.0867679 0.321632" pos="0.11777 -0.175028 -0.10548" quat="0.850651 -0.436183 -0.293492 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="0.278366 -0.413704 -0.249319">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.876312 -0.481743 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0805755 0.362427" pos="-0.0763509 0.138886 -0.0792443" quat="0.850651 0.460705 0.253267 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.0886331 0.362427" pos="-0.0763509 0.138886 -0.0792443" quat="0.850651 0.460705 0.253267 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="-0.232515 0.422955 -0.241327">
            <joint name="joint_1_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.27473 -0.961521 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.0341455 0.296058" pos="-0.205926 0.058838 -0.107083" quat="0.850651 0.144434 0.505502 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_1_0_0" size="0.03756 0.296058" pos="-0.205926 0.058838 -0.107083" quat="0.850651 0.144434 0.505502 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.483343 -0.875431 0" limited="true"/>
        <geom name="limb_geom_2" size="0.0959397 0.163609" pos="0.0100702 0.00555994 0.00575154" quat="0.850651 -0.254109 0.460241 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.105534 0.163609" pos="0.0100702 0.00555994 0.00575154" quat="0.850651 -0.254109 0.460241 0" type="capsule" rgba="0 0 0 0"/>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.668797 -0.743445 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0385847 0.354383" pos="-0.132794 -0.119461 -0.0893101" quat="0.850651 -0.351607 0.390852 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.0424432 0.354383" pos="-0.132794 -0.119461 -0.0893101" quat="0.850651 -0.351607 0.390852 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_3_0" pos="-0.368444 -0.331449 -0.247795">
          <joint name="joint_3_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.891457 -0.453105 0" limited="true"/>
          <geom name="limb_geom_3_0" size="0.0639636 0.251094" pos="-0.053984 0.10621 -0.0595712" quat="0.850651 0.468667 0.238211 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_3_0" size="0.0703599 0.251094" pos="-0.053984 0.10621 -0.0595712" quat="0.850651 0.468667 0.238211 0" type="capsule" rgba="0 0 0 0"/>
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
    <exclude body1="limb_3" body2="limb_3_0"/>
    <exclude body1="limb_0_0" body2="limb_0_0_0"/>
    <exclude body1="limb_1_0" body2="limb_1_0_0"/>
  </contact>

  <actuator>
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="68.7611"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="385.152"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="274.85"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="384.663"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="369.604"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="385.945"/>
    <general name="motor_3_0" joint="joint_3_0" ctrlrange="-1 1" ctrllimited="true" gear="50.7315"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="231.436"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="327.369"/>
  </actuator>

  <sensor>
    <touch site="touch_site_0" name="touch_0"/>
    <touch site="touch_site_1" name="touch_1"/>
    <touch site="touch_site_2" name="touch_2"/>
    <touch site="touch_site_3" name="touch_3"/>
    <touch site="touch_site_0_0" name="touch_0_0"/>
    <touch site="touch_site_1_0" name="touch_1_0"/>
    <touch site="touch_site_3_0" name="touch_3_0"/>
    <touch site="touch_site_0_0_0" name="touch_0_0_0"/>
    <touch site="touch_site_1_0_0" name="touch_1_0_0"/>
    <accelerometer site="imu" name="torso_accel"/>
    <gyro site="imu" name="torso_gyro"/>
    <velocimeter site="imu" name="torso_vel"/>
    <subtreeangmom body="torso" name="torso_angmom"/>
  </sensor>
</mujoco>
