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
    <body name="torso" pos="0 0 0.889659">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.404825 -0.914394 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0988749 0.355064" pos="-0.166605 -0.0737599 -0.091101" quat="0.850651 -0.212829 0.480726 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.108762 0.355064" pos="-0.166605 -0.0737599 -0.091101" quat="0.850651 -0.212829 0.480726 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="-0.456997 -0.202324 -0.24989">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.14836 -0.988933 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0407053 0.345302" pos="-0.184254 -0.0276417 -0.0931577" quat="0.850651 -0.0779973 0.519913 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.0447758 0.345302" pos="-0.184254 -0.0276417 -0.0931577" quat="0.850651 -0.0779973 0.519913 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="-0.489684 -0.0734623 -0.247582">
            <joint name="joint_0_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.999299 -0.0374268 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.0485158 0.240306" pos="-0.00270995 0.0723559 -0.0362033" quat="0.850651 0.525363 0.0196764 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_0_0_0" size="0.0533674 0.240306" pos="-0.00270995 0.0723559 -0.0362033" quat="0.850651 0.525363 0.0196764 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.692999 0.720938 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0451769 0.293528" pos="0.0833809 -0.0801496 -0.057828" quat="0.850651 -0.364331 -0.37902 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.0496945 0.293528" pos="0.0833809 -0.0801496 -0.057828" quat="0.850651 -0.364331 -0.37902 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="0.272656 -0.262089 -0.189098">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.835347 -0.549723 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0337546 0.303382" pos="-0.0890246 -0.13528 -0.0809722" quat="0.850651 -0.439168 0.289006 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.0371301 0.303382" pos="-0.0890246 -0.13528 -0.0809722" quat="0.850651 -0.439168 0.289006 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="-0.238194 -0.361954 -0.216649">
            <joint name="joint_1_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.457497 -0.889211 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.0505724 0.195767" pos="-0.0852969 -0.043885 -0.0479621" quat="0.850651 -0.24052 0.467486 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_1_0_0" size="0.0556296 0.195767" pos="-0.0852969 -0.043885 -0.0479621" quat="0.850651 -0.24052 0.467486 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.241823 0.97032 0" limited="true"/>
        <geom name="limb_geom_2" size="0.056183 0.232923" pos="0.184764 -0.0460468 -0.0952075" quat="0.850651 -0.127134 -0.510128 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.0618013 0.232923" pos="0.184764 -0.0460468 -0.0952075" quat="0.850651 -0.127134 -0.510128 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_2_0" pos="0.386913 -0.0964265 -0.199374">
          <joint name="joint_2_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.684701 -0.728824 0" limited="true"/>
          <geom name="limb_geom_2_0" size="0.0643759 0.276721" pos="-0.0657658 0.0617842 -0.0451177" quat="0.850651 0.359968 0.383166 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_2_0" size="0.0708135 0.276721" pos="-0.0657658 0.0617842 -0.0451177" quat="0.850651 0.359968 0.383166 0" type="capsule" rgba="0 0 0 0"/>
        </body>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.981984 -0.188966 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0895015 0.365547" pos="-0.0308877 0.160511 -0.0817281" quat="0.850651 0.516259 0.0993453 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.0984517 0.365547" pos="-0.0308877 0.160511 -0.0817281" quat="0.850651 0.516259 0.0993453 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_3_0" pos="-0.092671 0.481576 -0.245206">
          <joint name="joint_3_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="1 -0.000600316 0" limited="true"/>
          <geom name="limb_geom_3_0" size="0.0529526 0.312381" pos="-6.19801e-05 -0.103246 -0.0516229" quat="0.850651 -0.525731 0.000315605 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_3_0" size="0.0582478 0.312381" pos="-6.19801e-05 -0.103246 -0.0516229" quat="0.850651 -0.525731 0.000315605 0" type="capsule" rgba="0 0 0 0"/>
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
  </contact>

  <actuator>
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="367.16"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="262.92"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="345.99"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="298"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="159.98"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="371.806"/>
    <general name="motor_2_0" joint="joint_2_0" ctrlrange="-1 1" ctrllimited="true" gear="289.633"/>
    <general name="motor_3_0" joint="joint_3_0" ctrlrange="-1 1" ctrllimited="true" gear="336.217"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="381.794"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="202.882"/>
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
    <accelerometer site="imu" name="torso_accel"/>
    <gyro site="imu" name="torso_gyro"/>
    <velocimeter site="imu" name="torso_vel"/>
    <subtreeangmom body="torso" name="torso_angmom"/>
  </sensor>
</mujoco>
