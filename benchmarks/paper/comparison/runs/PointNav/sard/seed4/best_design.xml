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
    <body name="torso" pos="0 0 0.588875">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.368963 0.929444 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0638253 0.230326" pos="0.057131 0.0226794 -0.030734" quat="0.850651 0.193975 -0.488638 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.0702078 0.230326" pos="0.057131 0.0226794 -0.030734" quat="0.850651 0.193975 -0.488638 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="0.248606 0.0986894 -0.133739">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.888731 0.458429 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0856974 0.217374" pos="0.0174958 0.0339182 -0.0190824" quat="0.850651 0.467234 -0.24101 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.0942672 0.217374" pos="0.0174958 0.0339182 -0.0190824" quat="0.850651 0.467234 -0.24101 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="0.106626 0.20671 -0.116295">
            <joint name="joint_0_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.77354 0.633747 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.0504473 0.157088" pos="-0.017002 0.0207523 0.0134138" quat="0.850651 -0.406674 -0.333181 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_0_0_0" size="0.055492 0.157088" pos="-0.017002 0.0207523 0.0134138" quat="0.850651 -0.406674 -0.333181 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.929444 0.368963 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0638253 0.230326" pos="0.0226794 0.0571311 -0.030734" quat="0.850651 0.488638 -0.193975 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.0702078 0.230326" pos="0.0226794 0.0571311 -0.030734" quat="0.850651 0.488638 -0.193975 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="0.0986894 0.248606 -0.133739">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.458429 0.888731 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0856974 0.217374" pos="0.0339182 0.0174958 -0.0190824" quat="0.850651 0.24101 -0.467234 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.0942672 0.217374" pos="0.0339182 0.0174958 -0.0190824" quat="0.850651 0.24101 -0.467234 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="0.20671 0.106626 -0.116295">
            <joint name="joint_1_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.633747 -0.77354 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.0504473 0.157088" pos="0.0207523 -0.017002 0.0134138" quat="0.850651 0.333181 0.406674 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_1_0_0" size="0.055492 0.157088" pos="0.0207523 -0.017002 0.0134138" quat="0.850651 0.333181 0.406674 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.485737 -0.874105 0" limited="true"/>
        <geom name="limb_geom_2" size="0.0638253 0.254766" pos="-0.0728368 -0.0404752 -0.0416637" quat="0.850651 -0.255367 0.459544 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.0702078 0.254766" pos="-0.0728368 -0.0404752 -0.0416637" quat="0.850651 -0.255367 0.459544 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_2_0" pos="-0.272019 -0.15116 -0.155598">
          <joint name="joint_2_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.556294 -0.830986 0" limited="true"/>
          <geom name="limb_geom_2_0" size="0.0856974 0.126123" pos="0.0361084 0.0241723 0.0217262" quat="0.850651 -0.292461 0.436875 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_2_0" size="0.0942672 0.126123" pos="0.0361084 0.0241723 0.0217262" quat="0.850651 -0.292461 0.436875 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_2_0_0" pos="-0.0576333 -0.0385819 -0.0346777">
            <joint name="joint_2_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.0297932 -0.999556 0" limited="true"/>
            <geom name="limb_geom_2_0_0" size="0.0504473 0.259179" pos="-0.0644568 0.00192123 -0.0322427" quat="0.850651 0.0156632 0.525498 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_2_0_0" size="0.055492 0.259179" pos="-0.0644568 0.00192123 -0.0322427" quat="0.850651 0.0156632 0.525498 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.874105 -0.485737 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0638253 0.254766" pos="-0.0404752 -0.0728368 -0.0416637" quat="0.850651 -0.459544 0.255367 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.0702078 0.254766" pos="-0.0404752 -0.0728368 -0.0416637" quat="0.850651 -0.459544 0.255367 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_3_0" pos="-0.15116 -0.272019 -0.155598">
          <joint name="joint_3_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.830986 -0.556294 0" limited="true"/>
          <geom name="limb_geom_3_0" size="0.0856974 0.126123" pos="0.0241723 0.0361084 0.0217262" quat="0.850651 -0.436875 0.292461 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_3_0" size="0.0942672 0.126123" pos="0.0241723 0.0361084 0.0217262" quat="0.850651 -0.436875 0.292461 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_3_0_0" pos="-0.0385819 -0.0576333 -0.0346777">
            <joint name="joint_3_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.999556 0.0297932 0" limited="true"/>
            <geom name="limb_geom_3_0_0" size="0.0504473 0.259179" pos="0.00192123 -0.0644568 -0.0322427" quat="0.850651 -0.525498 -0.0156632 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_3_0_0" size="0.055492 0.259179" pos="0.00192123 -0.0644568 -0.0322427" quat="0.850651 -0.525498 -0.0156632 0" type="capsule" rgba="0 0 0 0"/>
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
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="183.476"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="183.476"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="183.476"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="183.476"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="318.836"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="318.836"/>
    <general name="motor_2_0" joint="joint_2_0" ctrlrange="-1 1" ctrllimited="true" gear="318.836"/>
    <general name="motor_3_0" joint="joint_3_0" ctrlrange="-1 1" ctrllimited="true" gear="318.836"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="235.473"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="235.473"/>
    <general name="motor_2_0_0" joint="joint_2_0_0" ctrlrange="-1 1" ctrllimited="true" gear="235.473"/>
    <general name="motor_3_0_0" joint="joint_3_0_0" ctrlrange="-1 1" ctrllimited="true" gear="235.473"/>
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
