<mujoco model="symdesign_robot">
  <compiler angle="radian"/>

  <option integrator="RK4"/>

  <asset>
    <texture type="2d" colorspace="auto" name="checker" builtin="checker" rgb1="0.25 0.3 0.35" rgb2="0.45 0.5 0.55" width="64" height="64"/>
    <texture type="skybox" colorspace="auto" name="sky" builtin="gradient" rgb1="0.6 0.75 0.9" rgb2="0.1 0.1 0.15" width="64" height="384"/>
    <material name="floor" texture="checker" texuniform="true"/>
  </asset>

  <worldbody>
    <geom name="floor" size="75 75 0.1" type="plane" material="floor"/>
    <light pos="0 0 4" type="directional"/>
    <body name="torso" pos="0 0 1.25">
      <joint name="root_x" type="slide" axis="1 0 0" limited="false"/>
      <joint name="root_z" type="slide" ref="1.25" limited="false"/>
      <joint name="root_y" axis="0 1 0" limited="false"/>
      <geom name="torso_geom" size="0.05 0.2" type="capsule" condim="1" friction="0.9" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.8 0.6 0.4 1"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0 0 -0.2">
        <joint name="joint_0" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0686723 0.263711" pos="0.0115088 0 -0.208863" quat="0.999621 0 -0.0275199 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
        <site name="touch_site_0" size="0.0755395 0.263711" pos="0.0115088 0 -0.208863" quat="0.999621 0 -0.0275199 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="0.0260179 0 -0.472174">
          <joint name="joint_0_0" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0676407 0.309562" pos="-0.0750457 0 -0.0648357" quat="0.909328 0 0.41608 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_0_0" size="0.0744048 0.309562" pos="-0.0750457 0 -0.0648357" quat="0.909328 0 0.41608 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="-0.309293 0 -0.267214">
            <joint name="joint_0_0_0" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.037091 0.274999" pos="0.00399357 0 -0.0676875" quat="0.999566 0 -0.0294617 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_0_0_0" size="0.0408001 0.274999" pos="0.00399357 0 -0.0676875" quat="0.999566 0 -0.0294617 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
        <body name="limb_0_1" pos="0.0260179 0 -0.472174">
          <joint name="joint_0_1" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_0_1" size="0.0367282 0.361275" pos="0.076336 0 -0.0561446" quat="0.45139 0 0.892327 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_0_1" size="0.040401 0.361275" pos="0.076336 0 -0.0561446" quat="0.45139 0 0.892327 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_1_0" pos="-0.214698 0 0.157909">
            <joint name="joint_0_1_0" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_0_1_0" size="0.0578483 0.26211" pos="-0.0118542 0 -0.0117723" quat="0.384284 0 -0.923215 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_0_1_0" size="0.0636331 0.26211" pos="-0.0118542 0 -0.0117723" quat="0.384284 0 -0.923215 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
        <body name="limb_0_2" pos="0.0260179 0 -0.472174">
          <joint name="joint_0_2" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_0_2" size="0.0526255 0.179916" pos="-0.0370525 0 0.0317504" quat="0.908484 0 -0.417919 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_0_2" size="0.0578881 0.179916" pos="-0.0370525 0 0.0317504" quat="0.908484 0 -0.417919 0" type="capsule" rgba="0 0 0 0"/>
        </body>
      </body>
      <body name="limb_1" pos="0 0 0.2">
        <joint name="joint_1" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0321256 0.323101" pos="-0.12682 0 0.108047" quat="0.419213 0 0.907888 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
        <site name="touch_site_1" size="0.0353381 0.323101" pos="-0.12682 0 0.108047" quat="0.419213 0 0.907888 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="-0.372763 0 0.317585">
          <joint name="joint_1_0" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0378025 0.313569" pos="0.0494865 0 0.000153313" quat="0.708201 0 0.706011 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_1_0" size="0.0415828 0.313569" pos="0.0494865 0 0.000153313" quat="0.708201 0 0.706011 0" type="capsule" rgba="0 0 0 0"/>
        </body>
        <body name="limb_1_1" pos="-0.372763 0 0.317585">
          <joint name="joint_1_1" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_1_1" size="0.0576895 0.28125" pos="0.163027 0 -0.00342275" quat="0.714489 0 -0.699646 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_1_1" size="0.0634585 0.28125" pos="0.163027 0 -0.00342275" quat="0.714489 0 -0.699646 0" type="capsule" rgba="0 0 0 0"/>
        </body>
      </body>
    </body>
  </worldbody>

  <contact>
    <exclude body1="torso" body2="limb_0"/>
    <exclude body1="torso" body2="limb_1"/>
    <exclude body1="limb_0" body2="limb_0_0"/>
    <exclude body1="limb_0" body2="limb_0_1"/>
    <exclude body1="limb_0" body2="limb_0_2"/>
    <exclude body1="limb_1" body2="limb_1_0"/>
    <exclude body1="limb_1" body2="limb_1_1"/>
    <exclude body1="limb_0_0" body2="limb_0_0_0"/>
    <exclude body1="limb_0_1" body2="limb_0_1_0"/>
  </contact>

  <actuator>
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="314.731"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="345.387"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="171.297"/>
    <general name="motor_0_1" joint="joint_0_1" ctrlrange="-1 1" ctrllimited="true" gear="267.691"/>
    <general name="motor_0_2" joint="joint_0_2" ctrlrange="-1 1" ctrllimited="true" gear="199.881"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="240.169"/>
    <general name="motor_1_1" joint="joint_1_1" ctrlrange="-1 1" ctrllimited="true" gear="325.106"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="192.118"/>
    <general name="motor_0_1_0" joint="joint_0_1_0" ctrlrange="-1 1" ctrllimited="true" gear="91.8698"/>
  </actuator>

  <sensor>
    <touch site="touch_site_0" name="touch_0"/>
    <touch site="touch_site_1" name="touch_1"/>
    <touch site="touch_site_0_0" name="touch_0_0"/>
    <touch site="touch_site_0_1" name="touch_0_1"/>
    <touch site="touch_site_0_2" name="touch_0_2"/>
    <touch site="touch_site_1_0" name="touch_1_0"/>
    <touch site="touch_site_1_1" name="touch_1_1"/>
    <touch site="touch_site_0_0_0" name="touch_0_0_0"/>
    <touch site="touch_site_0_1_0" name="touch_0_1_0"/>
    <accelerometer site="imu" name="torso_accel"/>
    <gyro site="imu" name="torso_gyro"/>
    <velocimeter site="imu" name="torso_vel"/>
    <subtreeangmom body="torso" name="torso_angmom"/>
  </sensor>
</mujoco>
