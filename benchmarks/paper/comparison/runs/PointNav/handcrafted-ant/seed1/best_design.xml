<mujoco model="ant">
  <compiler angle="radian"/>

  <option timestep="0.01" integrator="RK4"/>

  <default>
    <joint armature="1" damping="1" limited="true"/>
    <geom conaffinity="0" friction="1 0.5 0.5" margin="0.01" rgba="0.8 0.6 0.4 1" density="5"/>
  </default>

  <asset>
    <texture type="cube" colorspace="auto" name="texgeom" builtin="flat" mark="cross" rgb1="0.8 0.6 0.4" rgb2="0.8 0.6 0.4" markrgb="1 1 1" width="127" height="762"/>
    <texture type="2d" colorspace="auto" name="texplane" builtin="checker" rgb1="0 0 0" rgb2="0.8 0.8 0.8" width="100" height="100"/>
    <texture type="2d" colorspace="auto" name="checker" builtin="checker" rgb1="0.25 0.3 0.35" rgb2="0.45 0.5 0.55" width="64" height="64"/>
    <texture type="skybox" colorspace="auto" name="sky" builtin="gradient" rgb1="0.6 0.75 0.9" rgb2="0.1 0.1 0.15" width="64" height="384"/>
    <material name="MatPlane" texture="texplane" texrepeat="60 60" specular="1" shininess="1" reflectance="0.5"/>
    <material name="geom" texture="texgeom" texuniform="true"/>
    <material name="floor" texture="checker" texuniform="true"/>
  </asset>

  <worldbody>
    <geom name="floor" size="75 75 0.1" type="plane" conaffinity="1" material="floor"/>
    <light pos="0 0 4" type="directional"/>
    <body name="torso" pos="0 0 0.75">
      <joint name="root" type="free" margin="0.01" armature="0" damping="0"/>
      <geom name="torso_geom" size="0.25"/>
      <site name="imu" size="0.01"/>
      <camera name="track" quat="0.707107 0.707107 0 0" pos="0 -3 0.3" mode="trackcom"/>
      <body name="front_left_leg">
        <geom name="aux_1_geom" size="0.08 0.141421" pos="0.1 0.1 0" quat="0.707107 0.5 -0.5 0" type="capsule"/>
        <body name="aux_1" pos="0.2 0.2 0">
          <joint name="hip_1" range="-0.523599 0.523599"/>
          <geom name="left_leg_geom" size="0.08 0.141421" pos="0.1 0.1 0" quat="0.707107 0.5 -0.5 0" type="capsule"/>
          <site name="touch_site_0" size="0.088 0.141421" pos="0.1 0.1 0" quat="0.707107 0.5 -0.5 0" type="capsule" rgba="0 0 0 0"/>
          <body pos="0.2 0.2 0">
            <joint name="ankle_1" range="0.523599 1.22173" axis="-0.707107 0.707107 0"/>
            <geom name="left_ankle_geom" size="0.08 0.282843" pos="0.2 0.2 0" quat="0.707107 0.5 -0.5 0" type="capsule"/>
            <site name="touch_site_4" size="0.088 0.282843" pos="0.2 0.2 0" quat="0.707107 0.5 -0.5 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="front_right_leg">
        <geom name="aux_2_geom" size="0.08 0.141421" pos="-0.1 0.1 0" quat="0.707107 0.5 0.5 0" type="capsule"/>
        <body name="aux_2" pos="-0.2 0.2 0">
          <joint name="hip_2" range="-0.523599 0.523599"/>
          <geom name="right_leg_geom" size="0.08 0.141421" pos="-0.1 0.1 0" quat="0.707107 0.5 0.5 0" type="capsule"/>
          <site name="touch_site_1" size="0.088 0.141421" pos="-0.1 0.1 0" quat="0.707107 0.5 0.5 0" type="capsule" rgba="0 0 0 0"/>
          <body pos="-0.2 0.2 0">
            <joint name="ankle_2" range="-1.22173 -0.523599" axis="0.707107 0.707107 0"/>
            <geom name="right_ankle_geom" size="0.08 0.282843" pos="-0.2 0.2 0" quat="0.707107 0.5 0.5 0" type="capsule"/>
            <site name="touch_site_5" size="0.088 0.282843" pos="-0.2 0.2 0" quat="0.707107 0.5 0.5 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="back_leg">
        <geom name="aux_3_geom" size="0.08 0.141421" pos="-0.1 -0.1 0" quat="0.707107 -0.5 0.5 0" type="capsule"/>
        <body name="aux_3" pos="-0.2 -0.2 0">
          <joint name="hip_3" range="-0.523599 0.523599"/>
          <geom name="back_leg_geom" size="0.08 0.141421" pos="-0.1 -0.1 0" quat="0.707107 -0.5 0.5 0" type="capsule"/>
          <site name="touch_site_2" size="0.088 0.141421" pos="-0.1 -0.1 0" quat="0.707107 -0.5 0.5 0" type="capsule" rgba="0 0 0 0"/>
          <body pos="-0.2 -0.2 0">
            <joint name="ankle_3" range="-1.22173 -0.523599" axis="-0.707107 0.707107 0"/>
            <geom name="third_ankle_geom" size="0.08 0.282843" pos="-0.2 -0.2 0" quat="0.707107 -0.5 0.5 0" type="capsule"/>
            <site name="touch_site_6" size="0.088 0.282843" pos="-0.2 -0.2 0" quat="0.707107 -0.5 0.5 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="right_back_leg">
        <geom name="aux_4_geom" size="0.08 0.141421" pos="0.1 -0.1 0" quat="0.707107 -0.5 -0.5 0" type="capsule"/>
        <body name="aux_4" pos="0.2 -0.2 0">
          <joint name="hip_4" range="-0.523599 0.523599"/>
          <geom name="rightback_leg_geom" size="0.08 0.141421" pos="0.1 -0.1 0" quat="0.707107 -0.5 -0.5 0" type="capsule"/>
          <site name="touch_site_3" size="0.088 0.141421" pos="0.1 -0.1 0" quat="0.707107 -0.5 -0.5 0" type="capsule" rgba="0 0 0 0"/>
          <body pos="0.2 -0.2 0">
            <joint name="ankle_4" range="0.523599 1.22173" axis="0.707107 0.707107 0"/>
            <geom name="fourth_ankle_geom" size="0.08 0.282843" pos="0.2 -0.2 0" quat="0.707107 -0.5 -0.5 0" type="capsule"/>
            <site name="touch_site_7" size="0.088 0.282843" pos="0.2 -0.2 0" quat="0.707107 -0.5 -0.5 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <general name="motor_0" joint="hip_1" ctrlrange="-1 1" ctrllimited="true" gear="150"/>
    <general name="motor_1" joint="hip_2" ctrlrange="-1 1" ctrllimited="true" gear="150"/>
    <general name="motor_2" joint="hip_3" ctrlrange="-1 1" ctrllimited="true" gear="150"/>
    <general name="motor_3" joint="hip_4" ctrlrange="-1 1" ctrllimited="true" gear="150"/>
    <general name="motor_4" joint="ankle_1" ctrlrange="-1 1" ctrllimited="true" gear="150"/>
    <general name="motor_5" joint="ankle_2" ctrlrange="-1 1" ctrllimited="true" gear="150"/>
    <general name="motor_6" joint="ankle_3" ctrlrange="-1 1" ctrllimited="true" gear="150"/>
    <general name="motor_7" joint="ankle_4" ctrlrange="-1 1" ctrllimited="true" gear="150"/>
  </actuator>

  <sensor>
    <touch site="touch_site_0" name="touch_0"/>
    <touch site="touch_site_1" name="touch_1"/>
    <touch site="touch_site_2" name="touch_2"/>
    <touch site="touch_site_3" name="touch_3"/>
    <touch site="touch_site_4" name="touch_4"/>
    <touch site="touch_site_5" name="touch_5"/>
    <touch site="touch_site_6" name="touch_6"/>
    <touch site="touch_site_7" name="touch_7"/>
    <accelerometer site="imu" name="torso_accel"/>
    <gyro site="imu" name="torso_gyro"/>
    <velocimeter site="imu" name="torso_vel"/>
    <subtreeangmom body="torso" name="torso_angmom"/>
  </sensor>

  <custom>
    <numeric name="init_qpos" size="15" data="0 0 0.55 1 0 0 0 0 1 0 -1 0 -1 0 1"/>
  </custom>
</mujoco>
