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
    <body name="torso" pos="0 0 0.884713">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.998458 0.0555169 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0770092 0.235642" pos="0.00372042 0.0669108 -0.0335071" quat="0.850651 0.52492 -0.029187 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.0847101 0.235642" pos="0.00372042 0.0669108 -0.0335071" quat="0.850651 0.52492 -0.029187 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="0.0154214 0.27735 -0.138889">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.0485012 -0.998823 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0661955 0.283275" pos="-0.216984 0.0105364 -0.10862" quat="0.850651 0.0254986 0.525112 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.072815 0.283275" pos="-0.216984 0.0105364 -0.10862" quat="0.850651 0.0254986 0.525112 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="-0.470054 0.022825 -0.235304">
            <joint name="joint_0_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.158169 -0.987412 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.0745118 0.328612" pos="-0.175853 0.0281691 -0.0890474" quat="0.850651 0.0831544 0.519113 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_0_0_0" size="0.081963 0.328612" pos="-0.175853 0.0281691 -0.0890474" quat="0.850651 0.0831544 0.519113 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.181293 0.983429 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0494175 0.238533" pos="0.0591678 -0.0109075 -0.0300824" quat="0.850651 -0.0953116 -0.517019 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.0543593 0.238533" pos="0.0591678 -0.0109075 -0.0300824" quat="0.850651 -0.0953116 -0.517019 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="0.268983 -0.0495866 -0.136758">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.00366752 -0.999993 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0585355 0.176227" pos="-0.0683571 -0.000250703 -0.0341788" quat="0.850651 -0.00192813 0.525728 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.0643891 0.176227" pos="-0.0683571 -0.000250703 -0.0341788" quat="0.850651 -0.00192813 0.525728 0" type="capsule" rgba="0 0 0 0"/>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.52872 -0.848796 0" limited="true"/>
        <geom name="limb_geom_2" size="0.0321059 0.296662" pos="-0.185702 -0.115675 -0.109391" quat="0.850651 -0.277965 0.446239 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.0353165 0.296662" pos="-0.185702 -0.115675 -0.109391" quat="0.850651 -0.277965 0.446239 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_2_0" pos="-0.410923 -0.255966 -0.242062">
          <joint name="joint_2_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.792794 -0.60949 0" limited="true"/>
          <geom name="limb_geom_2_0" size="0.0592023 0.197415" pos="-0.0308755 0.0401614 -0.025329" quat="0.850651 0.416796 0.320428 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_2_0" size="0.0651226 0.197415" pos="-0.0308755 0.0401614 -0.025329" quat="0.850651 0.416796 0.320428 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_2_0_0" pos="-0.138495 0.180148 -0.113616">
            <joint name="joint_2_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.825022 0.5651 0" limited="true"/>
            <geom name="limb_geom_2_0_0" size="0.0750605 0.243873" pos="0.0917842 -0.134001 -0.0812105" quat="0.850651 -0.43374 -0.297091 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_2_0_0" size="0.0825665 0.243873" pos="0.0917842 -0.134001 -0.0812105" quat="0.850651 -0.43374 -0.297091 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.999761 0.0218831 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0824068 0.176227" pos="-0.000335247 -0.0153163 0.00765996" quat="0.850651 0.525605 -0.0115046 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.0906475 0.176227" pos="-0.000335247 -0.0153163 0.00765996" quat="0.850651 0.525605 -0.0115046 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_3_0" pos="0.00311402 0.142268 -0.0711513">
          <joint name="joint_3_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.399078 -0.916917 0" limited="true"/>
          <geom name="limb_geom_3_0" size="0.0551167 0.282514" pos="-0.121414 -0.0528441 -0.0662077" quat="0.850651 -0.209808 0.482052 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_3_0" size="0.0606284 0.282514" pos="-0.121414 -0.0528441 -0.0662077" quat="0.850651 -0.209808 0.482052 0" type="capsule" rgba="0 0 0 0"/>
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
    <exclude body1="limb_2_0" body2="limb_2_0_0"/>
  </contact>

  <actuator>
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="328.62"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="321.219"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="350.778"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="362.443"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="340.749"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="269.098"/>
    <general name="motor_2_0" joint="joint_2_0" ctrlrange="-1 1" ctrllimited="true" gear="159.658"/>
    <general name="motor_3_0" joint="joint_3_0" ctrlrange="-1 1" ctrllimited="true" gear="215.055"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="201.112"/>
    <general name="motor_2_0_0" joint="joint_2_0_0" ctrlrange="-1 1" ctrllimited="true" gear="39.7257"/>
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
    <touch site="touch_site_2_0_0" name="touch_2_0_0"/>
    <accelerometer site="imu" name="torso_accel"/>
    <gyro site="imu" name="torso_gyro"/>
    <velocimeter site="imu" name="torso_vel"/>
    <subtreeangmom body="torso" name="torso_angmom"/>
  </sensor>
</mujoco>
