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
        <geom name="limb_geom_0" size="0.0556312 0.352703" pos="-0.00136892 0 0.000708508" quat="0.854298 0 -0.519783 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
        <site name="touch_site_0" size="0.0611943 0.352703" pos="-0.00136892 0 0.000708508" quat="0.854298 0 -0.519783 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="0.311867 0 -0.161412">
          <joint name="joint_0_0" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.073022 0.276305" pos="-0.0312356 0 0.0907045" quat="0.165065 0 0.986283 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_0_0" size="0.0803242 0.276305" pos="-0.0312356 0 0.0907045" quat="0.165065 0 0.986283 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="-0.121201 0 0.351953">
            <joint name="joint_0_0_0" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.0498906 0.353235" pos="-0.0431494 0 0.0281142" quat="0.879177 0 -0.476496 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_0_0_0" size="0.0548796 0.353235" pos="-0.0431494 0 0.0281142" quat="0.879177 0 -0.476496 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
        <body name="limb_0_1" pos="0.311867 0 -0.161412">
          <joint name="joint_0_1" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_0_1" size="0.0601124 0.28242" pos="-0.00552824 0 0.0951674" quat="0.999579 0 -0.0290082 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_0_1" size="0.0661237 0.28242" pos="-0.00552824 0 0.0951674" quat="0.999579 0 -0.0290082 0" type="capsule" rgba="0 0 0 0"/>
        </body>
      </body>
      <body name="limb_1" pos="0 0 0.2">
        <joint name="joint_1" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0433993 0.168905" pos="-0.000110838 0 -0.000112151" quat="0.379963 0 -0.925002 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
        <site name="touch_site_1" size="0.0477392 0.168905" pos="-0.000110838 0 -0.000112151" quat="0.379963 0 -0.925002 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="0.118618 0 0.120022">
          <joint name="joint_1_0" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0612566 0.338751" pos="-0.0173051 0 0.0257975" quat="0.956677 0 -0.291153 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_1_0" size="0.0673823 0.338751" pos="-0.0173051 0 0.0257975" quat="0.956677 0 -0.291153 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="0.171406 0 -0.255522">
            <joint name="joint_1_0_0" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.0402721 0.263705" pos="-0.140391 0 -0.00770067" quat="0.726213 0 0.68747 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_1_0_0" size="0.0442993 0.263705" pos="-0.140391 0 -0.00770067" quat="0.726213 0 0.68747 0" type="capsule" rgba="0 0 0 0"/>
          </body>
          <body name="limb_1_0_1" pos="0.171406 0 -0.255522">
            <joint name="joint_1_0_1" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_1_0_1" size="0.0579596 0.330884" pos="-0.119634 0 -0.0414875" quat="0.579809 0 -0.814753 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_1_0_1" size="0.0637555 0.330884" pos="-0.119634 0 -0.0414875" quat="0.579809 0 -0.814753 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
        <body name="limb_1_1" pos="0.118618 0 0.120022">
          <joint name="joint_1_1" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_1_1" size="0.047923 0.321467" pos="-0.0981834 0 0.0410005" quat="0.832269 0 -0.554372 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_1_1" size="0.0527153 0.321467" pos="-0.0981834 0 0.0410005" quat="0.832269 0 -0.554372 0" type="capsule" rgba="0 0 0 0"/>
        </body>
      </body>
    </body>
  </worldbody>

  <contact>
    <exclude body1="torso" body2="limb_0"/>
    <exclude body1="torso" body2="limb_1"/>
    <exclude body1="limb_0" body2="limb_0_0"/>
    <exclude body1="limb_0" body2="limb_0_1"/>
    <exclude body1="limb_1" body2="limb_1_0"/>
    <exclude body1="limb_1" body2="limb_1_1"/>
    <exclude body1="limb_0_0" body2="limb_0_0_0"/>
    <exclude body1="limb_1_0" body2="limb_1_0_0"/>
    <exclude body1="limb_1_0" body2="limb_1_0_1"/>
  </contact>

  <actuator>
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="205.57"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="138.641"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="281.222"/>
    <general name="motor_0_1" joint="joint_0_1" ctrlrange="-1 1" ctrllimited="true" gear="249.569"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="249.634"/>
    <general name="motor_1_1" joint="joint_1_1" ctrlrange="-1 1" ctrllimited="true" gear="291.829"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="298.484"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="225.026"/>
    <general name="motor_1_0_1" joint="joint_1_0_1" ctrlrange="-1 1" ctrllimited="true" gear="126.186"/>
  </actuator>

  <sensor>
    <touch site="touch_site_0" name="touch_0"/>
    <touch site="touch_site_1" name="touch_1"/>
    <touch site="touch_site_0_0" name="touch_0_0"/>
    <touch site="touch_site_0_1" name="touch_0_1"/>
    <touch site="touch_site_1_0" name="touch_1_0"/>
    <touch site="touch_site_1_1" name="touch_1_1"/>
    <touch site="touch_site_0_0_0" name="touch_0_0_0"/>
    <touch site="touch_site_1_0_0" name="touch_1_0_0"/>
    <touch site="touch_site_1_0_1" name="touch_1_0_1"/>
    <accelerometer site="imu" name="torso_accel"/>
    <gyro site="imu" name="torso_gyro"/>
    <velocimeter site="imu" name="torso_vel"/>
    <subtreeangmom body="torso" name="torso_angmom"/>
  </sensor>
</mujoco>
