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
        <geom name="limb_geom_0" size="0.0449233 0.266438" pos="-0.0318477 0 -0.214211" quat="0.997278 0 0.0737297 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
        <site name="touch_site_0" size="0.0494157 0.266438" pos="-0.0318477 0 -0.214211" quat="0.997278 0 0.0737297 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="-0.0710295 0 -0.477752">
          <joint name="joint_0_0" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0427267 0.375149" pos="0.000502 0 0.058966" quat="0.999991 0 0.00425658 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_0_0" size="0.0469994 0.375149" pos="0.000502 0 0.058966" quat="0.999991 0 0.00425658 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="-0.00269168 0 -0.31617">
            <joint name="joint_0_0_0" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.0736679 0.315316" pos="0.00720437 0 -0.0149937" quat="0.222092 0 0.975026 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_0_0_0" size="0.0810347 0.315316" pos="0.00720437 0 -0.0149937" quat="0.222092 0 0.975026 0" type="capsule" rgba="0 0 0 0"/>
          </body>
          <body name="limb_0_0_1" pos="-0.00269168 0 -0.31617">
            <joint name="joint_0_0_1" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_0_0_1" size="0.0594001 0.322394" pos="-0.00176317 0 -0.00501101" quat="0.985726 0 0.168359 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_0_0_1" size="0.0653402 0.322394" pos="-0.00176317 0 -0.00501101" quat="0.985726 0 0.168359 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0 0.2">
        <joint name="joint_1" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0449233 0.266438" pos="0.0318477 0 0.214211" quat="0.0737297 0 -0.997278 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
        <site name="touch_site_1" size="0.0494157 0.266438" pos="0.0318477 0 0.214211" quat="0.0737297 0 -0.997278 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="0.0710295 0 0.477752">
          <joint name="joint_1_0" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0427267 0.375149" pos="-0.000502 0 -0.058966" quat="0.00425658 0 -0.999991 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_1_0" size="0.0469994 0.375149" pos="-0.000502 0 -0.058966" quat="0.00425658 0 -0.999991 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="0.00269168 0 0.31617">
            <joint name="joint_1_0_0" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.0736679 0.315316" pos="-0.00720437 0 0.0149937" quat="0.975026 0 -0.222092 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_1_0_0" size="0.0810347 0.315316" pos="-0.00720437 0 0.0149937" quat="0.975026 0 -0.222092 0" type="capsule" rgba="0 0 0 0"/>
          </body>
          <body name="limb_1_0_1" pos="0.00269168 0 0.31617">
            <joint name="joint_1_0_1" range="-6.28319 6.28319" armature="1" damping="1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_1_0_1" size="0.0594001 0.322394" pos="0.00176317 0 0.00501101" quat="0.168359 0 -0.985726 0" type="capsule" condim="1" friction="2" solimp="0.8 0.8 0.01" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_1_0_1" size="0.0653402 0.322394" pos="0.00176317 0 0.00501101" quat="0.168359 0 -0.985726 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <contact>
    <exclude body1="torso" body2="limb_0"/>
    <exclude body1="torso" body2="limb_1"/>
    <exclude body1="limb_0" body2="limb_0_0"/>
    <exclude body1="limb_1" body2="limb_1_0"/>
    <exclude body1="limb_0_0" body2="limb_0_0_0"/>
    <exclude body1="limb_0_0" body2="limb_0_0_1"/>
    <exclude body1="limb_1_0" body2="limb_1_0_0"/>
    <exclude body1="limb_1_0" body2="limb_1_0_1"/>
  </contact>

  <actuator>
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="390.95"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="390.95"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="330.129"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="330.129"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="167.815"/>
    <general name="motor_0_0_1" joint="joint_0_0_1" ctrlrange="-1 1" ctrllimited="true" gear="297.589"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="167.815"/>
    <general name="motor_1_0_1" joint="joint_1_0_1" ctrlrange="-1 1" ctrllimited="true" gear="297.589"/>
  </actuator>

  <sensor>
    <touch site="touch_site_0" name="touch_0"/>
    <touch site="touch_site_1" name="touch_1"/>
    <touch site="touch_site_0_0" name="touch_0_0"/>
    <touch site="touch_site_1_0" name="touch_1_0"/>
    <touch site="touch_site_0_0_0" name="touch_0_0_0"/>
    <touch site="touch_site_0_0_1" name="touch_0_0_1"/>
    <touch site="touch_site_1_0_0" name="touch_1_0_0"/>
    <touch site="touch_site_1_0_1" name="touch_1_0_1"/>
    <accelerometer site="imu" name="torso_accel"/>
    <gyro site="imu" name="torso_gyro"/>
    <velocimeter site="imu" name="torso_vel"/>
    <subtreeangmom body="torso" name="torso_angmom"/>
  </sensor>
</mujoco>
