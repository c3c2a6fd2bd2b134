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
    <body name="torso" pos="0 0 0.734452">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.462966 -0.886376 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0388333 0.274973" pos="-0.209079 0.109205 -0.11794" quat="0.850651 0.243396 0.465995 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.0427167 0.274973" pos="-0.209079 0.109205 -0.11794" quat="0.850651 0.243396 0.465995 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="-0.427077 0.223068 -0.240912">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.767336 0.641246 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0881819 0.315615" pos="0.0823496 -0.0985423 -0.0642107" quat="0.850651 -0.403412 -0.337123 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.097 0.315615" pos="0.0823496 -0.0985423 -0.0642107" quat="0.850651 -0.403412 -0.337123 0" type="capsule" rgba="0 0 0 0"/>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.506925 -0.86199 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0794703 0.364993" pos="-0.146473 -0.0861385 -0.0849619" quat="0.850651 -0.266506 0.453175 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.0874173 0.364993" pos="-0.146473 -0.0861385 -0.0849619" quat="0.850651 -0.266506 0.453175 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="-0.427877 -0.251629 -0.248192">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.43595 -0.899971 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0452861 0.25514" pos="-0.185198 0.0897106 -0.102891" quat="0.850651 0.229192 0.473143 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.0498147 0.25514" pos="-0.185198 0.0897106 -0.102891" quat="0.850651 0.229192 0.473143 0" type="capsule" rgba="0 0 0 0"/>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.764192 0.644988 0" limited="true"/>
        <geom name="limb_geom_2" size="0.0392313 0.287497" pos="0.061219 0.0725333 -0.0474575" quat="0.850651 0.40176 -0.33909 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.0431544 0.287497" pos="0.061219 0.0725333 -0.0474575" quat="0.850651 0.40176 -0.33909 0" type="capsule" rgba="0 0 0 0"/>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.999999 -0.001594 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0498044 0.261368" pos="-0.000344469 -0.216102 -0.108051" quat="0.850651 -0.52573 0.000838018 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.0547849 0.261368" pos="-0.000344469 -0.216102 -0.108051" quat="0.850651 -0.52573 0.000838018 0" type="capsule" rgba="0 0 0 0"/>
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
  </contact>

  <actuator>
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="304.634"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="393.484"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="126.35"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="349.162"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="304.965"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="68.5356"/>
  </actuator>

  <sensor>
    <touch site="touch_site_0" name="touch_0"/>
    <touch site="touch_site_1" name="touch_1"/>
    <touch site="touch_site_2" name="touch_2"/>
    <touch site="touch_site_3" name="touch_3"/>
    <touch site="touch_site_0_0" name="touch_0_0"/>
    <touch site="touch_site_1_0" name="touch_1_0"/>
    <accelerometer site="imu" name="torso_accel"/>
    <gyro site="imu" name="torso_gyro"/>
    <velocimeter site="imu" name="torso_vel"/>
    <subtreeangmom body="torso" name="torso_angmom"/>
  </sensor>
</mujoco>
