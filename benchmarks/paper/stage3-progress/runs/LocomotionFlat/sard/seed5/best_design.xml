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
    <body name="torso" pos="0 0 1.03672">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.482403 -0.875949 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0791123 0.375917" pos="-0.142972 0.0787375 -0.0816096" quat="0.850651 0.253614 0.460514 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.0870235 0.375917" pos="-0.142972 0.0787375 -0.0816096" quat="0.850651 0.253614 0.460514 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="-0.437492 0.240936 -0.249725">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.87275 0.488167 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0380654 0.267094" pos="0.109872 0.196431 -0.112536" quat="0.850651 0.458832 -0.256645 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.0418719 0.267094" pos="0.109872 0.196431 -0.112536" quat="0.850651 0.458832 -0.256645 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="0.226494 0.404928 -0.231984">
            <joint name="joint_0_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.558225 -0.82969 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.0366438 0.310504" pos="-0.172555 0.116097 -0.103988" quat="0.850651 0.293476 0.436194 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_0_0_0" size="0.0403082 0.310504" pos="-0.172555 0.116097 -0.103988" quat="0.850651 0.293476 0.436194 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.55388 0.832597 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0312621 0.278044" pos="0.203043 0.135073 -0.121934" quat="0.850651 0.291192 -0.437722 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.0343883 0.278044" pos="0.203043 0.135073 -0.121934" quat="0.850651 0.291192 -0.437722 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="0.410102 0.272818 -0.246279">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.9912 0.132371 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0409873 0.2787" pos="0.0313445 0.234709 -0.118396" quat="0.850651 0.521105 -0.0695917 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.045086 0.2787" pos="0.0313445 0.234709 -0.118396" quat="0.850651 0.521105 -0.0695917 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="0.0643416 0.481792 -0.243035">
            <joint name="joint_1_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.680046 -0.733169 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.0980656 0.363689" pos="-0.127118 0.117907 -0.0866906" quat="0.850651 0.357521 0.38545 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_1_0_0" size="0.107872 0.363689" pos="-0.127118 0.117907 -0.0866906" quat="0.850651 0.357521 0.38545 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.414516 0.910042 0" limited="true"/>
        <geom name="limb_geom_2" size="0.0547746 0.315012" pos="0.19854 -0.0904331 -0.109083" quat="0.850651 -0.217924 -0.478437 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.060252 0.315012" pos="0.19854 -0.0904331 -0.109083" quat="0.850651 -0.217924 -0.478437 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_2_0" pos="0.454949 -0.207225 -0.24996">
          <joint name="joint_2_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.486759 -0.873536 0" limited="true"/>
          <geom name="limb_geom_2_0" size="0.0999448 0.375858" pos="-0.141597 0.078902 -0.0810483" quat="0.850651 0.255905 0.459245 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_2_0" size="0.109939 0.375858" pos="-0.141597 0.078902 -0.0810483" quat="0.850651 0.255905 0.459245 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_2_0_0" pos="-0.435261 0.24254 -0.249137">
            <joint name="joint_2_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.0294974 -0.999565 0" limited="true"/>
            <geom name="limb_geom_2_0_0" size="0.0307797 0.36092" pos="-0.174762 0.00515728 -0.087419" quat="0.850651 0.0155077 0.525502 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_2_0_0" size="0.0338577 0.36092" pos="-0.174762 0.00515728 -0.087419" quat="0.850651 0.0155077 0.525502 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.419665 0.907679 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0342711 0.365916" pos="0.153735 -0.0710794 -0.0846859" quat="0.850651 -0.220631 -0.477195 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.0376982 0.365916" pos="0.153735 -0.0710794 -0.0846859" quat="0.850651 -0.220631 -0.477195 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_3_0" pos="0.450805 -0.208429 -0.248328">
          <joint name="joint_3_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.812071 -0.583559 0" limited="true"/>
          <geom name="limb_geom_3_0" size="0.0305186 0.311847" pos="-0.117258 -0.163175 -0.100468" quat="0.850651 -0.426931 0.306795 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_3_0" size="0.0335704 0.311847" pos="-0.117258 -0.163175 -0.100468" quat="0.850651 -0.426931 0.306795 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_3_0_0" pos="-0.280027 -0.389681 -0.23993">
            <joint name="joint_3_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.341303 -0.939953 0" limited="true"/>
            <geom name="limb_geom_3_0_0" size="0.0326889 0.320877" pos="-0.190643 -0.0692236 -0.101411" quat="0.850651 -0.179434 0.494163 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_3_0_0" size="0.0359578 0.320877" pos="-0.190643 -0.0692236 -0.101411" quat="0.850651 -0.179434 0.494163 0" type="capsule" rgba="0 0 0 0"/>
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
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="202.56"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="344.372"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="399.734"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="29.2697"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="373.902"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="391.265"/>
    <general name="motor_2_0" joint="joint_2_0" ctrlrange="-1 1" ctrllimited="true" gear="394.957"/>
    <general name="motor_3_0" joint="joint_3_0" ctrlrange="-1 1" ctrllimited="true" gear="105.639"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="128.14"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="47.8359"/>
    <general name="motor_2_0_0" joint="joint_2_0_0" ctrlrange="-1 1" ctrllimited="true" gear="246.995"/>
    <general name="motor_3_0_0" joint="joint_3_0_0" ctrlrange="-1 1" ctrllimited="true" gear="131.797"/>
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
