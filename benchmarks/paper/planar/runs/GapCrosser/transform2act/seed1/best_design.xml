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
        <geom name="limb_geom_0" size="0.0369733 0.302966" pos="-0.0941234 0 -0.163108" quat="0.965954 0 0.258714 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
        <site name="touch_site_0" size="0.0406707 0.302966" pos="-0.0941234 0 -0.163108" quat="0.965954 0 0.258714 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="-0.245549 0 -0.425517">
          <joint name="joint_0_0" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.053993 0.446262" pos="-0.02779 0 0.0280147" quat="0.380823 0 0.924648 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_0_0" size="0.0593923 0.446262" pos="-0.02779 0 0.0280147" quat="0.380823 0 0.924648 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="-0.342072 0 0.344838">
            <joint name="joint_0_0_0" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.0648257 0.226105" pos="0.156679 0 -0.119587" quat="0.896305 0 -0.443438 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_0_0_0" size="0.0713083 0.226105" pos="0.156679 0 -0.119587" quat="0.896305 0 -0.443438 0" type="capsule" rgba="0 0 0 0"/>
          </body>
          <body name="limb_0_0_1" pos="-0.342072 0 0.344838">
            <joint name="joint_0_0_1" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_0_0_1" size="0.0579901 0.367532" pos="0.0253899 0 -0.101647" quat="0.99252 0 -0.122083 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_0_0_1" size="0.0637891 0.367532" pos="0.0253899 0 -0.101647" quat="0.99252 0 -0.122083 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
        <body name="limb_0_1" pos="-0.245549 0 -0.425517">
          <joint name="joint_0_1" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_0_1" size="0.0745667 0.336812" pos="-0.0405595 0 -0.00687899" quat="0.763942 0 0.645285 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_0_1" size="0.0820233 0.336812" pos="-0.0405595 0 -0.00687899" quat="0.763942 0 0.645285 0" type="capsule" rgba="0 0 0 0"/>
        </body>
      </body>
      <body name="limb_1" pos="0 0 0.2">
        <joint name="joint_1" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0348573 0.239995" pos="-0.185547 0 0.00236403" quat="0.702588 0 0.711597 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
        <site name="touch_site_1" size="0.0383431 0.239995" pos="-0.185547 0 0.00236403" quat="0.702588 0 0.711597 0" type="capsule" rgba="0 0 0 0"/>
      </body>
    </body>
  </worldbody>

  <contact>
    <exclude body1="torso" body2="limb_0"/>
    <exclude body1="torso" body2="limb_1"/>
    <exclude body1="limb_0" body2="limb_0_0"/>
    <exclude body1="limb_0" body2="limb_0_1"/>
    <exclude body1="limb_0_0" body2="limb_0_0_0"/>
    <exclude body1="limb_0_0" body2="limb_0_0_1"/>
  </contact>

  <actuator>
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="385.172"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="106.706"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="340.83"/>
    <general name="motor_0_1" joint="joint_0_1" ctrlrange="-1 1" ctrllimited="true" gear="193.655"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="125.107"/>
    <general name="motor_0_0_1" joint="joint_0_0_1" ctrlrange="-1 1" ctrllimited="true" gear="112.398"/>
  </actuator>

  <sensor>
    <touch site="touch_site_0" name="touch_0"/>
    <touch site="touch_site_1" name="touch_1"/>
    <touch site="touch_site_0_0" name="touch_0_0"/>
    <touch site="touch_site_0_1" name="touch_0_1"/>
    <touch site="touch_site_0_0_0" name="touch_0_0_0"/>
    <touch site="touch_site_0_0_1" name="touch_0_0_1"/>
    <accelerometer site="imu" name="torso_accel"/>
    <gyro site="imu" name="torso_gyro"/>
    <velocimeter site="imu" name="torso_vel"/>
    <subtreeangmom body="torso" name="torso_angmom"/>
  </sensor>
</mujoco>
