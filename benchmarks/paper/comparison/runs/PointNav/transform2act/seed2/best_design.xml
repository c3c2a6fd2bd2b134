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
    <body name="torso" pos="0 0 0.694289">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.999792 0.0204149 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0835501 0.0978622" pos="-0.000632783 0.0309897 0.0154981" quat="0.850651 -0.525622 -0.0107327 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.0919051 0.0978622" pos="-0.000632783 0.0309897 0.0154981" quat="0.850651 -0.525622 -0.0107327 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="0.00115415 -0.0565227 -0.0282672">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.778717 -0.627375 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0462319 0.240489" pos="-0.0361658 -0.0448901 -0.0288231" quat="0.850651 -0.409396 0.32983 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.050855 0.240489" pos="-0.0361658 -0.0448901 -0.0288231" quat="0.850651 -0.409396 0.32983 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="-0.171114 -0.212392 -0.136373">
            <joint name="joint_0_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.562419 -0.826852 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.0450143 0.104151" pos="-0.0563722 0.038344 -0.0340884" quat="0.850651 0.295681 0.434702 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_0_0_0" size="0.0495157 0.104151" pos="-0.0563722 0.038344 -0.0340884" quat="0.850651 0.295681 0.434702 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.577615 0.816309 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0396814 0.317293" pos="0.144658 -0.102359 -0.088605" quat="0.850651 -0.30367 -0.429159 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.0436496 0.317293" pos="0.144658 -0.102359 -0.088605" quat="0.850651 -0.30367 -0.429159 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="0.376323 -0.266284 -0.230503">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.783134 0.621853 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0834617 0.14428" pos="0.0331576 0.0417573 -0.0266604" quat="0.850651 0.411718 -0.326927 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.0918079 0.14428" pos="0.0331576 0.0417573 -0.0266604" quat="0.850651 0.411718 -0.326927 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="0.113407 0.142819 -0.0911845">
            <joint name="joint_1_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.589544 0.807736 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.0612085 0.17471" pos="0.0537307 0.0392166 -0.0332601" quat="0.850651 0.309942 -0.424652 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_1_0_0" size="0.0673293 0.17471" pos="0.0537307 0.0392166 -0.0332601" quat="0.850651 0.309942 -0.424652 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.687042 -0.726618 0" limited="true"/>
        <geom name="limb_geom_2" size="0.0798651 0.12513" pos="-0.0661314 -0.0625294 -0.0455063" quat="0.850651 -0.361199 0.382006 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.0878516 0.12513" pos="-0.0661314 -0.0625294 -0.0455063" quat="0.850651 -0.361199 0.382006 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_2_0" pos="-0.147454 -0.139423 -0.101466">
          <joint name="joint_2_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.950744 -0.309979 0" limited="true"/>
          <geom name="limb_geom_2_0" size="0.0828523 0.274779" pos="-0.0402515 -0.123456 -0.0649262" quat="0.850651 -0.499835 0.162965 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_2_0" size="0.0911375 0.274779" pos="-0.0402515 -0.123456 -0.0649262" quat="0.850651 -0.499835 0.162965 0" type="capsule" rgba="0 0 0 0"/>
        </body>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.840929 0.541145 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0375841 0.14938" pos="0.00567546 -0.00881957 -0.00524394" quat="0.850651 -0.442103 -0.284497 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.0413425 0.14938" pos="0.00567546 -0.00881957 -0.00524394" quat="0.850651 -0.442103 -0.284497 0" type="capsule" rgba="0 0 0 0"/>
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
    <exclude body1="limb_0_0" body2="limb_0_0_0"/>
    <exclude body1="limb_1_0" body2="limb_1_0_0"/>
  </contact>

  <actuator>
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="309.471"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="387.713"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="78.5464"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="334.921"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="119.206"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="255.346"/>
    <general name="motor_2_0" joint="joint_2_0" ctrlrange="-1 1" ctrllimited="true" gear="348.711"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="194.979"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="33.0427"/>
  </actuator>

  <sensor>
    <touch site="touch_site_0" name="touch_0"/>
    <touch site="touch_site_1" name="touch_1"/>
    <touch site="touch_site_2" name="touch_2"/>
    <touch site="touch_site_3" name="touch_3"/>
    <touch site="touch_site_0_0" name="touch_0_0"/>
    <touch site="touch_site_1_0" name="touch_1_0"/>
    <touch site="touch_site_2_0" name="touch_2_0"/>
    <touch site="touch_site_0_0_0" name="touch_0_0_0"/>
    <touch site="touch_site_1_0_0" name="touch_1_0_0"/>
    <accelerometer site="imu" name="torso_accel"/>
    <gyro site="imu" name="torso_gyro"/>
    <velocimeter site="imu" name="torso_vel"/>
    <subtreeangmom body="torso" name="torso_angmom"/>
  </sensor>
</mujoco>
