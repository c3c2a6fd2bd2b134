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
    <body name="torso" pos="0 0 0.947831">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.159425 -0.98721 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0372625 0.295559" pos="-0.232273 0.0375099 -0.117641" quat="0.850651 0.0838149 0.519007 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.0409888 0.295559" pos="-0.232273 0.0375099 -0.117641" quat="0.850651 0.0838149 0.519007 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="-0.493247 0.079655 -0.249819">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.0410161 0.999158 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0389518 0.369821" pos="0.166802 0.00684731 -0.0834711" quat="0.850651 0.0215634 -0.525289 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.0428469 0.369821" pos="0.166802 0.00684731 -0.0834711" quat="0.850651 0.0215634 -0.525289 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="0.497301 0.0204145 -0.24886">
            <joint name="joint_0_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.410805 0.911723 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.0430605 0.314969" pos="0.11895 0.0535966 -0.0652336" quat="0.850651 0.215973 -0.479321 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_0_0_0" size="0.0473666 0.314969" pos="0.11895 0.0535966 -0.0652336" quat="0.850651 0.215973 -0.479321 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.84649 0.532404 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0628092 0.232805" pos="0.0456722 -0.072616 -0.0428924" quat="0.850651 -0.445026 -0.279902 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.0690902 0.232805" pos="0.0456722 -0.072616 -0.0428924" quat="0.850651 -0.445026 -0.279902 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="0.156533 -0.248879 -0.147006">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.963956 0.266061 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0515464 0.294158" pos="0.02375 0.0860477 -0.0446326" quat="0.850651 0.506782 -0.139877 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.056701 0.294158" pos="0.02375 0.0860477 -0.0446326" quat="0.850651 0.506782 -0.139877 0" type="capsule" rgba="0 0 0 0"/>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.159425 0.98721 0" limited="true"/>
        <geom name="limb_geom_2" size="0.0372625 0.295559" pos="0.232273 -0.0375099 -0.117641" quat="0.850651 -0.0838149 -0.519007 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.0409888 0.295559" pos="0.232273 -0.0375099 -0.117641" quat="0.850651 -0.0838149 -0.519007 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_2_0" pos="0.493247 -0.079655 -0.249819">
          <joint name="joint_2_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.0410161 -0.999158 0" limited="true"/>
          <geom name="limb_geom_2_0" size="0.0389518 0.369821" pos="-0.166802 -0.00684731 -0.0834711" quat="0.850651 -0.0215634 0.525289 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_2_0" size="0.0428469 0.369821" pos="-0.166802 -0.00684731 -0.0834711" quat="0.850651 -0.0215634 0.525289 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_2_0_0" pos="-0.497301 -0.0204145 -0.24886">
            <joint name="joint_2_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.410805 -0.911723 0" limited="true"/>
            <geom name="limb_geom_2_0_0" size="0.0430605 0.314969" pos="-0.11895 -0.0535966 -0.0652336" quat="0.850651 -0.215973 0.479321 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_2_0_0" size="0.0473666 0.314969" pos="-0.11895 -0.0535966 -0.0652336" quat="0.850651 -0.215973 0.479321 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.84649 -0.532404 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0628092 0.232805" pos="-0.0456722 0.072616 -0.0428924" quat="0.850651 0.445026 0.279902 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.0690902 0.232805" pos="-0.0456722 0.072616 -0.0428924" quat="0.850651 0.445026 0.279902 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_3_0" pos="-0.156533 0.248879 -0.147006">
          <joint name="joint_3_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.963956 -0.266061 0" limited="true"/>
          <geom name="limb_geom_3_0" size="0.0515464 0.294158" pos="-0.02375 -0.0860477 -0.0446326" quat="0.850651 -0.506782 0.139877 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_3_0" size="0.056701 0.294158" pos="-0.02375 -0.0860477 -0.0446326" quat="0.850651 -0.506782 0.139877 0" type="capsule" rgba="0 0 0 0"/>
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
    <exclude body1="limb_2_0" body2="limb_2_0_0"/>
  </contact>

  <actuator>
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="398.656"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="144.171"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="398.656"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="144.171"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="397.828"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="378.394"/>
    <general name="motor_2_0" joint="joint_2_0" ctrlrange="-1 1" ctrllimited="true" gear="397.828"/>
    <general name="motor_3_0" joint="joint_3_0" ctrlrange="-1 1" ctrllimited="true" gear="378.394"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="286.732"/>
    <general name="motor_2_0_0" joint="joint_2_0_0" ctrlrange="-1 1" ctrllimited="true" gear="286.732"/>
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
    <touch site="touch_site_2_0_0" name="touch_2_0_0"/>
    <accelerometer site="imu" name="torso_accel"/>
    <gyro site="imu" name="torso_gyro"/>
    <velocimeter site="imu" name="torso_vel"/>
    <subtreeangmom body="torso" name="torso_angmom"/>
  </sensor>
</mujoco>
