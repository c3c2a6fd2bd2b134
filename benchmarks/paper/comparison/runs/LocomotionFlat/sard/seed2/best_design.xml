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
    <body name="torso" pos="0 0 0.932998">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.318744 -0.947841 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0323653 0.28496" pos="-0.228065 0.0766945 -0.120308" quat="0.850651 0.167573 0.49831 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.0356018 0.28496" pos="-0.228065 0.0766945 -0.120308" quat="0.850651 0.167573 0.49831 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="-0.469647 0.157935 -0.247746">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.00167474 0.999999 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0403994 0.370966" pos="0.158943 0.00026619 -0.0794717" quat="0.850651 0.000880465 -0.52573 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.0444394 0.370966" pos="0.158943 0.00026619 -0.0794717" quat="0.850651 0.000880465 -0.52573 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="0.490745 0.000821874 -0.245373">
            <joint name="joint_0_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.158468 0.987364 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.0419995 0.288917" pos="0.13561 -0.0217648 -0.0686725" quat="0.850651 -0.0833116 -0.519088 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_0_0_0" size="0.0461994 0.288917" pos="0.13561 -0.0217648 -0.0686725" quat="0.850651 -0.0833116 -0.519088 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.999846 0.0175273 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0323653 0.162546" pos="0.00229826 -0.131104 -0.0655623" quat="0.850651 -0.52565 -0.00921466 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.0356018 0.162546" pos="0.00229826 -0.131104 -0.0655623" quat="0.850651 -0.52565 -0.00921466 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="0.00484648 -0.276468 -0.138255">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.815406 0.57889 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0403994 0.340723" pos="0.0763517 0.107546 -0.0659466" quat="0.850651 0.428684 -0.304341 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.0444394 0.340723" pos="0.0763517 0.107546 -0.0659466" quat="0.850651 0.428684 -0.304341 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="0.25277 0.356043 -0.218323">
            <joint name="joint_1_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.95423 -0.299075 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.0419995 0.259975" pos="-0.0333344 0.106357 -0.0557292" quat="0.850651 0.501668 0.157233 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_1_0_0" size="0.0461994 0.259975" pos="-0.0333344 0.106357 -0.0557292" quat="0.850651 0.501668 0.157233 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.318744 0.947841 0" limited="true"/>
        <geom name="limb_geom_2" size="0.0323653 0.28496" pos="0.228065 -0.0766945 -0.120308" quat="0.850651 -0.167573 -0.49831 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.0356018 0.28496" pos="0.228065 -0.0766945 -0.120308" quat="0.850651 -0.167573 -0.49831 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_2_0" pos="0.469647 -0.157935 -0.247746">
          <joint name="joint_2_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.00167474 -0.999999 0" limited="true"/>
          <geom name="limb_geom_2_0" size="0.0403994 0.370966" pos="-0.158943 -0.00026619 -0.0794717" quat="0.850651 -0.000880465 0.52573 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_2_0" size="0.0444394 0.370966" pos="-0.158943 -0.00026619 -0.0794717" quat="0.850651 -0.000880465 0.52573 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_2_0_0" pos="-0.490745 -0.000821874 -0.245373">
            <joint name="joint_2_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.158468 -0.987364 0" limited="true"/>
            <geom name="limb_geom_2_0_0" size="0.0419995 0.288917" pos="-0.13561 0.0217648 -0.0686725" quat="0.850651 0.0833116 0.519088 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_2_0_0" size="0.0461994 0.288917" pos="-0.13561 0.0217648 -0.0686725" quat="0.850651 0.0833116 0.519088 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.999846 -0.0175273 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0323653 0.162546" pos="-0.00229826 0.131104 -0.0655623" quat="0.850651 0.52565 0.00921466 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.0356018 0.162546" pos="-0.00229826 0.131104 -0.0655623" quat="0.850651 0.52565 0.00921466 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_3_0" pos="-0.00484648 0.276468 -0.138255">
          <joint name="joint_3_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.815406 -0.57889 0" limited="true"/>
          <geom name="limb_geom_3_0" size="0.0403994 0.340723" pos="-0.0763517 -0.107546 -0.0659466" quat="0.850651 -0.428684 0.304341 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_3_0" size="0.0444394 0.340723" pos="-0.0763517 -0.107546 -0.0659466" quat="0.850651 -0.428684 0.304341 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_3_0_0" pos="-0.25277 -0.356043 -0.218323">
            <joint name="joint_3_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.95423 0.299075 0" limited="true"/>
            <geom name="limb_geom_3_0_0" size="0.0419995 0.259975" pos="0.0333344 -0.106357 -0.0557292" quat="0.850651 -0.501668 -0.157233 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_3_0_0" size="0.0461994 0.259975" pos="0.0333344 -0.106357 -0.0557292" quat="0.850651 -0.501668 -0.157233 0" type="capsule" rgba="0 0 0 0"/>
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
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="398.443"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="398.443"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="398.443"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="398.443"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="390.793"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="390.793"/>
    <general name="motor_2_0" joint="joint_2_0" ctrlrange="-1 1" ctrllimited="true" gear="390.793"/>
    <general name="motor_3_0" joint="joint_3_0" ctrlrange="-1 1" ctrllimited="true" gear="390.793"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="207.914"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="207.914"/>
    <general name="motor_2_0_0" joint="joint_2_0_0" ctrlrange="-1 1" ctrllimited="true" gear="207.914"/>
    <general name="motor_3_0_0" joint="joint_3_0_0" ctrlrange="-1 1" ctrllimited="true" gear="207.914"/>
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
