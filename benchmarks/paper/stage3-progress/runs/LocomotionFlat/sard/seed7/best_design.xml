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
    <body name="torso" pos="0 0 1.04651">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.807082 0.59044 0" limited="true"/>
        <geom name="limb_geom_0" size="0.058371 0.318291" pos="0.113657 0.15536 -0.0962479" quat="0.850651 0.424308 -0.310413 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.0642081 0.318291" pos="0.113657 0.15536 -0.0962479" quat="0.850651 0.424308 -0.310413 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="0.281749 0.385127 -0.238592">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.985018 0.17245 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0895232 0.36504" pos="0.0273264 0.156086 -0.07923" quat="0.850651 0.517855 -0.0906622 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.0984755 0.36504" pos="0.0273264 0.156086 -0.07923" quat="0.850651 0.517855 -0.0906622 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="0.0836315 0.477696 -0.242481">
            <joint name="joint_0_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.972492 0.232937 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.0994045 0.277332" pos="0.0510007 0.212924 -0.109473" quat="0.850651 0.511269 -0.122462 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_0_0_0" size="0.109345 0.277332" pos="0.0510007 0.212924 -0.109473" quat="0.850651 0.511269 -0.122462 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.597222 0.802076 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0416002 0.356336" pos="0.136758 -0.101829 -0.0852526" quat="0.850651 -0.313978 -0.421676 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.0457603 0.356336" pos="0.136758 -0.101829 -0.0852526" quat="0.850651 -0.313978 -0.421676 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="0.392393 -0.292174 -0.244611">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.778958 -0.627075 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0996072 0.358091" pos="-0.112016 0.139147 -0.0893162" quat="0.850651 0.409523 0.329673 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.109568 0.358091" pos="-0.112016 0.139147 -0.0893162" quat="0.850651 0.409523 0.329673 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="-0.31286 0.388637 -0.249459">
            <joint name="joint_1_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.890805 -0.454387 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.0995745 0.286999" pos="-0.110189 0.21602 -0.12125" quat="0.850651 0.468324 0.238885 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_1_0_0" size="0.109532 0.286999" pos="-0.110189 0.21602 -0.12125" quat="0.850651 0.468324 0.238885 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.916561 0.399895 0" limited="true"/>
        <geom name="limb_geom_2" size="0.058371 0.312979" pos="0.0750782 -0.17208 -0.0938724" quat="0.850651 -0.481865 -0.210237 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.0642081 0.312979" pos="0.0750782 -0.17208 -0.0938724" quat="0.850651 -0.481865 -0.210237 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_2_0" pos="0.187024 -0.428659 -0.233841">
          <joint name="joint_2_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.987839 -0.155481 0" limited="true"/>
          <geom name="limb_geom_2_0" size="0.0895232 0.371947" pos="-0.0255982 -0.162636 -0.082319" quat="0.850651 -0.519338 0.0817414 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_2_0" size="0.0984755 0.371947" pos="-0.0255982 -0.162636 -0.082319" quat="0.850651 -0.519338 0.0817414 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_2_0_0" pos="-0.0773237 -0.491269 -0.248659">
            <joint name="joint_2_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.260115 -0.965578 0" limited="true"/>
            <geom name="limb_geom_2_0_0" size="0.0994045 0.284905" pos="-0.21795 -0.0587129 -0.11286" quat="0.850651 -0.13675 0.507634 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_2_0_0" size="0.109345 0.284905" pos="-0.21795 -0.0587129 -0.11286" quat="0.850651 -0.13675 0.507634 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.383422 0.923573 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0416002 0.361275" pos="0.161555 -0.0670695 -0.0874617" quat="0.850651 -0.201577 -0.485551 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.0457603 0.361275" pos="0.161555 -0.0670695 -0.0874617" quat="0.850651 -0.201577 -0.485551 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_3_0" pos="0.459993 -0.190967 -0.249029">
          <joint name="joint_3_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.923525 0.383537 0" limited="true"/>
          <geom name="limb_geom_3_0" size="0.0996072 0.357153" pos="0.0681906 -0.164197 -0.088897" quat="0.850651 -0.485526 -0.201638 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_3_0" size="0.109568 0.357153" pos="0.0681906 -0.164197 -0.088897" quat="0.850651 -0.485526 -0.201638 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_3_0_0" pos="0.190711 -0.459215 -0.248621">
            <joint name="joint_3_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.874637 -0.484779 0" limited="true"/>
            <geom name="limb_geom_3_0_0" size="0.0995745 0.28665" pos="-0.117408 -0.211826 -0.121094" quat="0.850651 -0.459824 0.254863 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_3_0_0" size="0.109532 0.28665" pos="-0.117408 -0.211826 -0.121094" quat="0.850651 -0.459824 0.254863 0" type="capsule" rgba="0 0 0 0"/>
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
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="386.019"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="21.7742"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="386.019"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="21.7742"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="392.47"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="395.346"/>
    <general name="motor_2_0" joint="joint_2_0" ctrlrange="-1 1" ctrllimited="true" gear="392.47"/>
    <general name="motor_3_0" joint="joint_3_0" ctrlrange="-1 1" ctrllimited="true" gear="395.346"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="284.324"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="388.082"/>
    <general name="motor_2_0_0" joint="joint_2_0_0" ctrlrange="-1 1" ctrllimited="true" gear="284.324"/>
    <general name="motor_3_0_0" joint="joint_3_0_0" ctrlrange="-1 1" ctrllimited="true" gear="388.082"/>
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
