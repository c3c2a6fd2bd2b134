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
    <body name="torso">
      <joint name="root_x" type="slide" armature="0.1" axis="1 0 0" limited="false"/>
      <joint name="root_z" type="slide" armature="0.1" limited="false"/>
      <joint name="root_y" armature="0.1" axis="0 1 0" limited="false"/>
      <geom name="torso_geom" size="0.08 0.5" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.8 0.6 0.4 1"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0 0 -0.5">
        <joint name="joint_0" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0774484 0.750717" pos="0.369913 0 -0.585029" quat="0.960524 0 -0.278196 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
        <site name="touch_site_0" size="0.0851932 0.750717" pos="0.369913 0 -0.585029" quat="0.960524 0 -0.278196 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="0.771117 0 -1.21955">
          <joint name="joint_0_0" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.167269 0.4811" pos="0.282491 0 0.372995" quat="0.318453 0 -0.947939 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_0_0" size="0.183996 0.4811" pos="0.282491 0 0.372995" quat="0.318453 0 -0.947939 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="0.572954 0 0.756516">
            <joint name="joint_0_0_0" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.0920559 0.664229" pos="0.26453 0 -0.597247" quat="0.978348 0 -0.206967 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_0_0_0" size="0.101262 0.664229" pos="0.26453 0 -0.597247" quat="0.978348 0 -0.206967 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
        <body name="limb_0_1" pos="0.771117 0 -1.21955">
          <joint name="joint_0_1" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_0_1" size="0.159884 0.423894" pos="0.043493 0 0.227155" quat="0.0944483 0 -0.99553 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_0_1" size="0.175873 0.423894" pos="0.043493 0 0.227155" quat="0.0944483 0 -0.99553 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_1_0" pos="0.123207 0 0.643487">
            <joint name="joint_0_1_0" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_0_1_0" size="0.162777 0.588868" pos="-0.0377775 0 -0.43857" quat="0.999077 0 0.0429496 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_0_1_0" size="0.179055 0.588868" pos="-0.0377775 0 -0.43857" quat="0.999077 0 0.0429496 0" type="capsule" rgba="0 0 0 0"/>
          </body>
          <body name="limb_0_1_1" pos="0.123207 0 0.643487">
            <joint name="joint_0_1_1" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_0_1_1" size="0.0703074 0.478155" pos="-0.10336 0 -0.399016" quat="0.99198 0 0.126394 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_0_1_1" size="0.0773381 0.478155" pos="-0.10336 0 -0.399016" quat="0.99198 0 0.126394 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
        <body name="limb_0_2" pos="0.771117 0 -1.21955">
          <joint name="joint_0_2" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_0_2" size="0.163502 0.563004" pos="0.210683 0 0.489247" quat="0.201916 0 -0.979403 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_0_2" size="0.179852 0.563004" pos="0.210683 0 0.489247" quat="0.201916 0 -0.979403 0" type="capsule" rgba="0 0 0 0"/>
        </body>
      </body>
      <body name="limb_1" pos="0 0 0.5">
        <joint name="joint_1" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0774484 0.750717" pos="0.369913 0 0.585029" quat="0.278196 0 -0.960524 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
        <site name="touch_site_1" size="0.0851932 0.750717" pos="0.369913 0 0.585029" quat="0.278196 0 -0.960524 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="0.771117 0 1.21955">
          <joint name="joint_1_0" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.167269 0.4811" pos="0.282491 0 -0.372995" quat="0.947939 0 -0.318453 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_1_0" size="0.183996 0.4811" pos="0.282491 0 -0.372995" quat="0.947939 0 -0.318453 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="0.572954 0 -0.756516">
            <joint name="joint_1_0_0" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.0920559 0.664229" pos="0.26453 0 0.597247" quat="0.206967 0 -0.978348 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_1_0_0" size="0.101262 0.664229" pos="0.26453 0 0.597247" quat="0.206967 0 -0.978348 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
        <body name="limb_1_1" pos="0.771117 0 1.21955">
          <joint name="joint_1_1" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_1_1" size="0.159884 0.423894" pos="0.043493 0 -0.227155" quat="0.99553 0 -0.0944483 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_1_1" size="0.175873 0.423894" pos="0.043493 0 -0.227155" quat="0.99553 0 -0.0944483 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_1_0" pos="0.123207 0 -0.643487">
            <joint name="joint_1_1_0" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_1_1_0" size="0.162777 0.588868" pos="-0.0377775 0 0.43857" quat="0.0429496 0 0.999077 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_1_1_0" size="0.179055 0.588868" pos="-0.0377775 0 0.43857" quat="0.0429496 0 0.999077 0" type="capsule" rgba="0 0 0 0"/>
          </body>
          <body name="limb_1_1_1" pos="0.123207 0 -0.643487">
            <joint name="joint_1_1_1" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_1_1_1" size="0.0703074 0.478155" pos="-0.10336 0 0.399016" quat="0.126394 0 0.99198 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_1_1_1" size="0.0773381 0.478155" pos="-0.10336 0 0.399016" quat="0.126394 0 0.99198 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
        <body name="limb_1_2" pos="0.771117 0 1.21955">
          <joint name="joint_1_2" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_1_2" size="0.163502 0.563004" pos="0.210683 0 -0.489247" quat="0.979403 0 -0.201916 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_1_2" size="0.179852 0.563004" pos="0.210683 0 -0.489247" quat="0.979403 0 -0.201916 0" type="capsule" rgba="0 0 0 0"/>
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
    <exclude body1="limb_1" body2="limb_1_2"/>
    <exclude body1="limb_0_0" body2="limb_0_0_0"/>
    <exclude body1="limb_0_1" body2="limb_0_1_0"/>
    <exclude body1="limb_0_1" body2="limb_0_1_1"/>
    <exclude body1="limb_1_0" body2="limb_1_0_0"/>
    <exclude body1="limb_1_1" body2="limb_1_1_0"/>
    <exclude body1="limb_1_1" body2="limb_1_1_1"/>
  </contact>

  <actuator>
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="292.052"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="292.052"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="263.31"/>
    <general name="motor_0_1" joint="joint_0_1" ctrlrange="-1 1" ctrllimited="true" gear="134.121"/>
    <general name="motor_0_2" joint="joint_0_2" ctrlrange="-1 1" ctrllimited="true" gear="238.018"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="263.31"/>
    <general name="motor_1_1" joint="joint_1_1" ctrlrange="-1 1" ctrllimited="true" gear="134.121"/>
    <general name="motor_1_2" joint="joint_1_2" ctrlrange="-1 1" ctrllimited="true" gear="238.018"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="286.747"/>
    <general name="motor_0_1_0" joint="joint_0_1_0" ctrlrange="-1 1" ctrllimited="true" gear="69.7169"/>
    <general name="motor_0_1_1" joint="joint_0_1_1" ctrlrange="-1 1" ctrllimited="true" gear="129.62"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="286.747"/>
    <general name="motor_1_1_0" joint="joint_1_1_0" ctrlrange="-1 1" ctrllimited="true" gear="69.7169"/>
    <general name="motor_1_1_1" joint="joint_1_1_1" ctrlrange="-1 1" ctrllimited="true" gear="129.62"/>
  </actuator>

  <sensor>
    <touch site="touch_site_0" name="touch_0"/>
    <touch site="touch_site_1" name="touch_1"/>
    <touch site="touch_site_0_0" name="touch_0_0"/>
    <touch site="touch_site_0_1" name="touch_0_1"/>
    <touch site="touch_site_0_2" name="touch_0_2"/>
    <touch site="touch_site_1_0" name="touch_1_0"/>
    <touch site="touch_site_1_1" name="touch_1_1"/>
    <touch site="touch_site_1_2" name="touch_1_2"/>
    <touch site="touch_site_0_0_0" name="touch_0_0_0"/>
    <touch site="touch_site_0_1_0" name="touch_0_1_0"/>
    <touch site="touch_site_0_1_1" name="touch_0_1_1"/>
    <touch site="touch_site_1_0_0" name="touch_1_0_0"/>
    <touch site="touch_site_1_1_0" name="touch_1_1_0"/>
    <touch site="touch_site_1_1_1" name="touch_1_1_1"/>
    <accelerometer site="imu" name="torso_accel"/>
    <gyro site="imu" name="torso_gyro"/>
    <velocimeter site="imu" name="torso_vel"/>
    <subtreeangmom body="torso" name="torso_angmom"/>
  </sensor>
</mujoco>
