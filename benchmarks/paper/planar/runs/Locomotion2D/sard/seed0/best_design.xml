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
        <geom name="limb_geom_0" size="0.0332091 0.202037" pos="0.100204 0 -0.0412155" quat="0.556599 0 0.830781 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
        <site name="touch_site_0" size="0.03653 0.202037" pos="0.100204 0 -0.0412155" quat="0.556599 0 0.830781 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="-0.0866449 0 0.0356384">
          <joint name="joint_0_0" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0583659 0.386501" pos="-0.0241912 0 -0.0834133" quat="0.140668 0 -0.990057 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_0_0" size="0.0642025 0.386501" pos="-0.0241912 0 -0.0834133" quat="0.140668 0 -0.990057 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="0.0834643 0 0.287792">
            <joint name="joint_0_0_0" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.0414406 0.229705" pos="0.0622337 0 -0.104579" quat="0.265188 0 0.964197 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_0_0_0" size="0.0455846 0.229705" pos="0.0622337 0 -0.104579" quat="0.265188 0 0.964197 0" type="capsule" rgba="0 0 0 0"/>
          </body>
          <body name="limb_0_0_1" pos="0.0834643 0 0.287792">
            <joint name="joint_0_0_1" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_0_0_1" size="0.047922 0.285084" pos="-0.0997765 0 -0.0404278" quat="0.55878 0 -0.829316 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_0_0_1" size="0.0527142 0.285084" pos="-0.0997765 0 -0.0404278" quat="0.55878 0 -0.829316 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
        <body name="limb_0_1" pos="-0.0866449 0 0.0356384">
          <joint name="joint_0_1" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_0_1" size="0.0370477 0.366835" pos="-8.73993e-05 0 -0.00540028" quat="0.00809131 0 -0.999967 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_0_1" size="0.0407524 0.366835" pos="-8.73993e-05 0 -0.00540028" quat="0.00809131 0 -0.999967 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_1_0" pos="0.00584876 0 0.361387">
            <joint name="joint_0_1_0" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_0_1_0" size="0.0586651 0.189113" pos="-0.0355867 0 -0.109187" quat="0.987617 0 0.156883 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_0_1_0" size="0.0645316 0.189113" pos="-0.0355867 0 -0.109187" quat="0.987617 0 0.156883 0" type="capsule" rgba="0 0 0 0"/>
          </body>
          <body name="limb_0_1_1" pos="0.00584876 0 0.361387">
            <joint name="joint_0_1_1" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_0_1_1" size="0.0532649 0.188728" pos="0.0515992 0 0.0247428" quat="0.532739 0 -0.84628 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_0_1_1" size="0.0585914 0.188728" pos="0.0515992 0 0.0247428" quat="0.532739 0 -0.84628 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
        <body name="limb_0_2" pos="-0.0866449 0 0.0356384">
          <joint name="joint_0_2" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_0_2" size="0.0403568 0.267739" pos="0.141236 0 -0.102684" quat="0.453845 0 0.891081 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_0_2" size="0.0443924 0.267739" pos="0.141236 0 -0.102684" quat="0.453845 0 0.891081 0" type="capsule" rgba="0 0 0 0"/>
        </body>
      </body>
      <body name="limb_1" pos="0 0 0.2">
        <joint name="joint_1" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0616547 0.280738" pos="0.0231108 0 0.154976" quat="0.997262 0 0.0739493 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
        <site name="touch_site_1" size="0.0678202 0.280738" pos="0.0231108 0 0.154976" quat="0.997262 0 0.0739493 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="-0.0182963 0 -0.122691">
          <joint name="joint_1_0" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0432022 0.221925" pos="-0.0219225 0 0.122448" quat="0.0884637 0 0.996079 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_1_0" size="0.0475225 0.221925" pos="-0.0219225 0 0.122448" quat="0.0884637 0 0.996079 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="-0.0610333 0 0.3409">
            <joint name="joint_1_0_0" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.0330115 0.133226" pos="-0.0414798 0 0.0123776" quat="0.801855 0 -0.597519 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_1_0_0" size="0.0363127 0.133226" pos="-0.0414798 0 0.0123776" quat="0.801855 0 -0.597519 0" type="capsule" rgba="0 0 0 0"/>
          </body>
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
    <exclude body1="limb_0_0" body2="limb_0_0_0"/>
    <exclude body1="limb_0_0" body2="limb_0_0_1"/>
    <exclude body1="limb_0_1" body2="limb_0_1_0"/>
    <exclude body1="limb_0_1" body2="limb_0_1_1"/>
    <exclude body1="limb_1_0" body2="limb_1_0_0"/>
  </contact>

  <actuator>
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="342.441"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="249.38"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="314.129"/>
    <general name="motor_0_1" joint="joint_0_1" ctrlrange="-1 1" ctrllimited="true" gear="215.358"/>
    <general name="motor_0_2" joint="joint_0_2" ctrlrange="-1 1" ctrllimited="true" gear="68.0805"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="202.061"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="112.457"/>
    <general name="motor_0_0_1" joint="joint_0_0_1" ctrlrange="-1 1" ctrllimited="true" gear="227.961"/>
    <general name="motor_0_1_0" joint="joint_0_1_0" ctrlrange="-1 1" ctrllimited="true" gear="72.286"/>
    <general name="motor_0_1_1" joint="joint_0_1_1" ctrlrange="-1 1" ctrllimited="true" gear="226.418"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="317.311"/>
  </actuator>

  <sensor>
    <touch site="touch_site_0" name="touch_0"/>
    <touch site="touch_site_1" name="touch_1"/>
    <touch site="touch_site_0_0" name="touch_0_0"/>
    <touch site="touch_site_0_1" name="touch_0_1"/>
    <touch site="touch_site_0_2" name="touch_0_2"/>
    <touch site="touch_site_1_0" name="touch_1_0"/>
    <touch site="touch_site_0_0_0" name="touch_0_0_0"/>
    <touch site="touch_site_0_0_1" name="touch_0_0_1"/>
    <touch site="touch_site_0_1_0" name="touch_0_1_0"/>
    <touch site="touch_site_0_1_1" name="touch_0_1_1"/>
    <touch site="touch_site_1_0_0" name="touch_1_0_0"/>
    <accelerometer site="imu" name="torso_accel"/>
    <gyro site="imu" name="torso_gyro"/>
    <velocimeter site="imu" name="torso_vel"/>
    <subtreeangmom body="torso" name="torso_angmom"/>
  </sensor>
</mujoco>
