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
        <geom name="limb_geom_0" size="0.0546115 0.279438" pos="0.0243934 0 -0.116131" quat="0.994647 0 -0.103335 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
        <site name="touch_site_0" size="0.0600727 0.279438" pos="0.0243934 0 -0.116131" quat="0.994647 0 -0.103335 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="0.081836 0 -0.389602">
          <joint name="joint_0_0" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0357262 0.403738" pos="-0.0790508 0 0.00308709" quat="0.693173 0 0.720771 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_0_0" size="0.0392988 0.403738" pos="-0.0790508 0 0.00308709" quat="0.693173 0 0.720771 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="-0.482481 0 0.0188419">
            <joint name="joint_0_0_0" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.0445632 0.364397" pos="-0.0289248 0 -0.0496907" quat="0.965464 0 0.260535 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_0_0_0" size="0.0490195 0.364397" pos="-0.0289248 0 -0.0496907" quat="0.965464 0 0.260535 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
        <body name="limb_0_1" pos="0.081836 0 -0.389602">
          <joint name="joint_0_1" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_0_1" size="0.0456834 0.411772" pos="-0.0173355 0 0.00172633" quat="0.741314 0 -0.671158 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_0_1" size="0.0502517 0.411772" pos="-0.0173355 0 0.00172633" quat="0.741314 0 -0.671158 0" type="capsule" rgba="0 0 0 0"/>
        </body>
      </body>
      <body name="limb_1" pos="0 0 0.2">
        <joint name="joint_1" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0365715 0.325218" pos="0.00924409 0 0.0839255" quat="0.998496 0 0.0548246 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
        <site name="touch_site_1" size="0.0402286 0.325218" pos="0.00924409 0 0.0839255" quat="0.998496 0 0.0548246 0" type="capsule" rgba="0 0 0 0"/>
      </body>
    </body>
  </worldbody>

  <contact>
    <exclude body1="torso" body2="limb_0"/>
    <exclude body1="torso" body2="limb_1"/>
    <exclude body1="limb_0" body2="limb_0_0"/>
    <exclude body1="limb_0" body2="limb_0_1"/>
    <exclude body1="limb_0_0" body2="limb_0_0_0"/>
  </contact>

  <actuator>
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="349.112"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="104.323"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="265.495"/>
    <general name="motor_0_1" joint="joint_0_1" ctrlrange="-1 1" ctrllimited="true" gear="57.1129"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="317.459"/>
  </actuator>

  <sensor>
    <touch site="touch_site_0" name="touch_0"/>
    <touch site="touch_site_1" name="touch_1"/>
    <touch site="touch_site_0_0" name="touch_0_0"/>
    <touch site="touch_site_0_1" name="touch_0_1"/>
    <touch site="touch_site_0_0_0" name="touch_0_0_0"/>
    <accelerometer site="imu" name="torso_accel"/>
    <gyro site="imu" name="torso_gyro"/>
    <velocimeter site="imu" name="torso_vel"/>
    <subtreeangmom body="torso" name="torso_angmom"/>
  </sensor>
</mujoco>
