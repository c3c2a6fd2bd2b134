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
    <body name="torso" pos="0 0 0.94061">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.104919 -0.994481 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0359553 0.324774" pos="-0.189128 0.0199533 -0.0950888" quat="0.850651 0.0551593 0.522829 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.0395508 0.324774" pos="-0.189128 0.0199533 -0.0950888" quat="0.850651 0.0551593 0.522829 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="-0.478012 0.0504309 -0.240332">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.044996 0.998987 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0336719 0.324309" pos="0.145098 -0.00653543 -0.0726224" quat="0.850651 -0.0236558 -0.525199 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.0370391 0.324309" pos="0.145098 -0.00653543 -0.0726224" quat="0.850651 -0.0236558 -0.525199 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="0.434875 -0.0195874 -0.217658">
            <joint name="joint_0_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.0724482 -0.997372 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.0696735 0.203125" pos="-0.00952442 0.000691845 -0.00477476" quat="0.850651 0.0380883 0.52435 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_0_0_0" size="0.0766408 0.203125" pos="-0.00952442 0.000691845 -0.00477476" quat="0.850651 0.0380883 0.52435 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="1 0 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0369345 0.321658" pos="0 -0.15874 -0.0793698" quat="0.850651 -0.525731 0 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.0406279 0.321658" pos="0 -0.15874 -0.0793698" quat="0.850651 -0.525731 0 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="0 -0.446439 -0.22322">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-1 0 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0367191 0.343632" pos="0 0.189703 -0.0948513" quat="0.850651 0.525731 0 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.040391 0.343632" pos="0 0.189703 -0.0948513" quat="0.850651 0.525731 0 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="0 0.497056 -0.248528">
            <joint name="joint_1_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="1 0 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.0356924 0.304311" pos="0 -0.120624 -0.0603118" quat="0.850651 -0.525731 0 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_1_0_0" size="0.0392617 0.304311" pos="0 -0.120624 -0.0603118" quat="0.850651 -0.525731 0 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.104919 0.994481 0" limited="true"/>
        <geom name="limb_geom_2" size="0.0359553 0.324774" pos="0.189128 0.0199533 -0.0950888" quat="0.850651 0.0551593 -0.522829 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.0395508 0.324774" pos="0.189128 0.0199533 -0.0950888" quat="0.850651 0.0551593 -0.522829 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_2_0" pos="0.478012 0.0504309 -0.240332">
          <joint name="joint_2_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.044996 -0.998987 0" limited="true"/>
          <geom name="limb_geom_2_0" size="0.0336719 0.324309" pos="-0.145098 -0.00653543 -0.0726224" quat="0.850651 -0.0236558 0.525199 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_2_0" size="0.0370391 0.324309" pos="-0.145098 -0.00653543 -0.0726224" quat="0.850651 -0.0236558 0.525199 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_2_0_0" pos="-0.434875 -0.0195874 -0.217658">
            <joint name="joint_2_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.0724482 0.997372 0" limited="true"/>
            <geom name="limb_geom_2_0_0" size="0.0696735 0.203125" pos="0.00952442 0.000691845 -0.00477476" quat="0.850651 0.0380883 -0.52435 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_2_0_0" size="0.0766408 0.203125" pos="0.00952442 0.000691845 -0.00477476" quat="0.850651 0.0380883 -0.52435 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-1 0 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0369345 0.342349" pos="0 0.177246 -0.0886232" quat="0.850651 0.525731 0 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.0406279 0.342349" pos="0 0.177246 -0.0886232" quat="0.850651 0.525731 0 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_3_0" pos="0 0.483453 -0.241726">
          <joint name="joint_3_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="1 0 0" limited="true"/>
          <geom name="limb_geom_3_0" size="0.0367191 0.339454" pos="0 -0.185966 -0.0929828" quat="0.850651 -0.525731 0 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_3_0" size="0.040391 0.339454" pos="0 -0.185966 -0.0929828" quat="0.850651 -0.525731 0 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_3_0_0" pos="0 -0.489582 -0.244791">
            <joint name="joint_3_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-1 0 0" limited="true"/>
            <geom name="limb_geom_3_0_0" size="0.0356924 0.328904" pos="0 0.14262 -0.0713101" quat="0.850651 0.525731 0 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_3_0_0" size="0.0392617 0.328904" pos="0 0.14262 -0.0713101" quat="0.850651 0.525731 0 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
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
    <exclude body1="limb_2" body2="limb_2_0"/>
    <exclude body1="limb_3" body2="limb_3_0"/>
    <exclude body1="limb_0_0" body2="limb_0_0_0"/>
    <exclude body1="limb_1_0" body2="limb_1_0_0"/>
    <exclude body1="limb_2_0" body2="limb_2_0_0"/>
    <exclude body1="limb_3_0" body2="limb_3_0_0"/>
  </contact>

  <actuator>
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="380.596"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="380.508"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="380.596"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="380.508"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="396.621"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="392.458"/>
    <general name="motor_2_0" joint="joint_2_0" ctrlrange="-1 1" ctrllimited="true" gear="396.621"/>
    <general name="motor_3_0" joint="joint_3_0" ctrlrange="-1 1" ctrllimited="true" gear="392.458"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="329.064"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="374.76"/>
    <general name="motor_2_0_0" joint="joint_2_0_0" ctrlrange="-1 1" ctrllimited="true" gear="329.064"/>
    <general name="motor_3_0_0" joint="joint_3_0_0" ctrlrange="-1 1" ctrllimited="true" gear="374.76"/>
  </actuator>

  <sensor>
    <touch site="touch_site_0" name="touch_0"/>
    <touch site="touch_site_1" name="touch_1"/>
    <touch site="touch_site_2" name="touch_2"/>
    <touch site="touch_site_3" name="touch_3"/>
    <touch site="touch_site_0_0" name="touch_0_0"/>
    <touch site="touch_site_1_0" name="touch_1_0"/>
    <touch site="touch_site_2_0" name="touch_2_0"/>
    <touch site="touch_site_3_0" name="touch_3_0"/>
    <touch site="touch_site_0_0_0" name="touch_0_0_0"/>
    <touch site="touch_site_1_0_0" name="touch_1_0_0"/>
    <touch site="touch_site_2_0_0" name="touch_2_0_0"/>
    <touch site="touch_site_3_0_0" name="touch_3_0_0"/>
    <accelerometer site="imu" name="torso_accel"/>
    <gyro site="imu" name="torso_gyro"/>
    <velocimeter site="imu" name="torso_vel"/>
    <subtreeangmom body="torso" name="torso_angmom"/>
  </sensor>
</mujoco>
