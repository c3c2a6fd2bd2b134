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
        <geom name="limb_geom_0" size="0.0736186 0.285267" pos="0.0743262 0 -0.197952" quat="0.983916 0 -0.17863 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
        <site name="touch_site_0" size="0.0809804 0.285267" pos="0.0743262 0 -0.197952" quat="0.983916 0 -0.17863 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="0.174601 0 -0.465014">
          <joint name="joint_0_0" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0772988 0.352747" pos="-0.0479152 0 -0.124608" quat="0.983202 0 0.182519 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_0_0" size="0.0850286 0.352747" pos="-0.0479152 0 -0.124608" quat="0.983202 0 0.182519 0" type="capsule" rgba="0 0 0 0"/>
        </body>
        <body name="limb_0_1" pos="0.174601 0 -0.465014">
          <joint name="joint_0_1" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_0_1" size="0.0730196 0.271844" pos="-0.029352 0 0.0285386" quat="0.389164 0 0.921169 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_0_1" size="0.0803215 0.271844" pos="-0.029352 0 0.0285386" quat="0.389164 0 0.921169 0" type="capsule" rgba="0 0 0 0"/>
        </body>
        <body name="limb_0_2" pos="0.174601 0 -0.465014">
          <joint name="joint_0_2" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_0_2" size="0.0612223 0.206873" pos="0.133534 0 -0.106563" quat="0.901041 0 -0.433734 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_0_2" size="0.0673446 0.206873" pos="0.133534 0 -0.106563" quat="0.901041 0 -0.433734 0" type="capsule" rgba="0 0 0 0"/>
        </body>
      </body>
      <body name="limb_1" pos="0 0 0.2">
        <joint name="joint_1" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0627642 0.185388" pos="0.0767308 0 -0.0071967" quat="0.739385 0 -0.673282 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
        <site name="touch_site_1" size="0.0690406 0.185388" pos="0.0767308 0 -0.0071967" quat="0.739385 0 -0.673282 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="0.261308 0 -0.0245085">
          <joint name="joint_1_0" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0524707 0.368453" pos="0.00319032 0 -0.00465462" quat="0.955208 0 -0.295934 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_1_0" size="0.0577178 0.368453" pos="0.00319032 0 -0.00465462" quat="0.955208 0 -0.295934 0" type="capsule" rgba="0 0 0 0"/>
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
  </contact>

  <actuator>
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="120.097"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="335.011"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="95.5939"/>
    <general name="motor_0_1" joint="joint_0_1" ctrlrange="-1 1" ctrllimited="true" gear="210.588"/>
    <general name="motor_0_2" joint="joint_0_2" ctrlrange="-1 1" ctrllimited="true" gear="128.711"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="100.922"/>
  </actuator>

  <sensor>
    <touch site="touch_site_0" name="touch_0"/>
    <touch site="touch_site_1" name="touch_1"/>
    <touch site="touch_site_0_0" name="touch_0_0"/>
    <touch site="touch_site_0_1" name="touch_0_1"/>
    <touch site="touch_site_0_2" name="touch_0_2"/>
    <touch site="touch_site_1_0" name="touch_1_0"/>
    <accelerometer site="imu" name="torso_accel"/>
    <gyro site="imu" name="torso_gyro"/>
    <velocimeter site="imu" name="torso_vel"/>
    <subtreeangmom body="torso" name="torso_angmom"/>
  </sensor>
</mujoco>
