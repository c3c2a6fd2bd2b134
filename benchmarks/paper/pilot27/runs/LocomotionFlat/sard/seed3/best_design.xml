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
    <body name="torso" pos="0 0 1.02508">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.387533 -0.921856 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0533873 0.330275" pos="-0.120169 -0.0505171 -0.0651779" quat="0.850651 -0.203738 0.484648 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.058726 0.330275" pos="-0.120169 -0.0505171 -0.0651779" quat="0.850651 -0.203738 0.484648 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="-0.392492 -0.164997 -0.212881">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.559508 -0.828825 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0371427 0.373144" pos="-0.136813 -0.0923569 -0.0825341" quat="0.850651 -0.294151 0.435739 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.0408569 0.373144" pos="-0.136813 -0.0923569 -0.0825341" quat="0.850651 -0.294151 0.435739 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="-0.413433 -0.279093 -0.249409">
            <joint name="joint_0_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.811073 -0.584945 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.0305642 0.298975" pos="-0.125134 -0.173509 -0.106962" quat="0.850651 -0.426406 0.307524 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_0_0_0" size="0.0336206 0.298975" pos="-0.125134 -0.173509 -0.106962" quat="0.850651 -0.426406 0.307524 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.121985 0.992532 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0997991 0.370002" pos="0.166964 0.0205204 -0.0841102" quat="0.850651 0.0641315 -0.521805 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.109779 0.370002" pos="0.166964 0.0205204 -0.0841102" quat="0.850651 0.0641315 -0.521805 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="0.495432 0.0608902 -0.24958">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.389794 -0.920902 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.076081 0.313363" pos="-0.20229 -0.085624 -0.109833" quat="0.850651 -0.204927 0.484147 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.0836891 0.313363" pos="-0.20229 -0.085624 -0.109833" quat="0.850651 -0.204927 0.484147 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="-0.460401 -0.194876 -0.249973">
            <joint name="joint_1_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.388675 -0.921375 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.0983744 0.297363" pos="-0.173522 -0.073199 -0.0941649" quat="0.850651 -0.204338 0.484396 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_1_0_0" size="0.108212 0.297363" pos="-0.173522 -0.073199 -0.0941649" quat="0.850651 -0.204338 0.484396 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.85059 0.525829 0" limited="true"/>
        <geom name="limb_geom_2" size="0.0857846 0.297609" pos="0.118429 0.191573 -0.112612" quat="0.850651 0.447182 -0.276445 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.0943631 0.297609" pos="0.118429 0.191573 -0.112612" quat="0.850651 0.447182 -0.276445 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_2_0" pos="0.258399 0.417991 -0.245707">
          <joint name="joint_2_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.262221 -0.965008 0" limited="true"/>
          <geom name="limb_geom_2_0" size="0.0318135 0.316306" pos="-0.200357 -0.054443 -0.103811" quat="0.850651 -0.137858 0.507335 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_2_0" size="0.0349949 0.316306" pos="-0.200357 -0.054443 -0.103811" quat="0.850651 -0.137858 0.507335 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_2_0_0" pos="-0.47337 -0.128629 -0.245268">
            <joint name="joint_2_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.949311 -0.31434 0" limited="true"/>
            <geom name="limb_geom_2_0_0" size="0.0483582 0.143053" pos="-0.00222045 0.0067058 -0.00353193" quat="0.850651 0.499082 0.165258 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_2_0_0" size="0.053194 0.143053" pos="-0.00222045 0.0067058 -0.00353193" quat="0.850651 0.499082 0.165258 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.471322 0.881961 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0791336 0.279557" pos="0.215741 -0.115292 -0.122308" quat="0.850651 -0.247789 -0.463675 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.087047 0.279557" pos="0.215741 -0.115292 -0.122308" quat="0.850651 -0.247789 -0.463675 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_3_0" pos="0.43627 -0.233143 -0.247329">
          <joint name="joint_3_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.771195 0.636599 0" limited="true"/>
          <geom name="limb_geom_3_0" size="0.0619642 0.361118" pos="0.110402 -0.133744 -0.0867125" quat="0.850651 -0.405441 -0.33468 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_3_0" size="0.0681607 0.361118" pos="0.110402 -0.133744 -0.0867125" quat="0.850651 -0.405441 -0.33468 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_3_0_0" pos="0.316019 -0.382835 -0.248209">
            <joint name="joint_3_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.0246897 -0.999695 0" limited="true"/>
            <geom name="limb_geom_3_0_0" size="0.0969304 0.3189" pos="-0.144377 0.00356571 -0.0722103" quat="0.850651 0.0129802 0.525571 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_3_0_0" size="0.106623 0.3189" pos="-0.144377 0.00356571 -0.0722103" quat="0.850651 0.0129802 0.525571 0" type="capsule" rgba="0 0 0 0"/>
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
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="398.524"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="398.336"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="390.977"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="391.018"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="374.653"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="374.358"/>
    <general name="motor_2_0" joint="joint_2_0" ctrlrange="-1 1" ctrllimited="true" gear="248.231"/>
    <general name="motor_3_0" joint="joint_3_0" ctrlrange="-1 1" ctrllimited="true" gear="308.693"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="349.108"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="362.959"/>
    <general name="motor_2_0_0" joint="joint_2_0_0" ctrlrange="-1 1" ctrllimited="true" gear="31.5071"/>
    <general name="motor_3_0_0" joint="joint_3_0_0" ctrlrange="-1 1" ctrllimited="true" gear="90.3565"/>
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
