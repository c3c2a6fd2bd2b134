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
    <body name="torso" pos="0 0 0.857356">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.376733 -0.926322 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0909683 0.330083" pos="-0.160858 0.0654207 -0.0868263" quat="0.850651 0.19806 0.486996 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.100065 0.330083" pos="-0.160858 0.0654207 -0.0868263" quat="0.850651 0.19806 0.486996 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="-0.434341 0.176645 -0.234444">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.0789149 -0.996881 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0360336 0.313107" pos="-0.149772 -0.0118562 -0.0751201" quat="0.850651 -0.041488 0.524092 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.0396369 0.313107" pos="-0.149772 -0.0118562 -0.0751201" quat="0.850651 -0.041488 0.524092 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="-0.42895 -0.0339565 -0.215146">
            <joint name="joint_0_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.926668 0.375881 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.0384372 0.0789821" pos="-0.00240242 -0.00592274 0.00319572" quat="0.850651 0.487178 -0.197612 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_0_0_0" size="0.042281 0.0789821" pos="-0.00240242 -0.00592274 0.00319572" quat="0.850651 0.487178 -0.197612 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.820672 -0.5714 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0939162 0.289757" pos="-0.0861589 -0.123745 -0.0753928" quat="0.850651 -0.431453 0.300403 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.103308 0.289757" pos="-0.0861589 -0.123745 -0.0753928" quat="0.850651 -0.431453 0.300403 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="-0.234247 -0.336437 -0.204976">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.91592 -0.401362 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0318044 0.291903" pos="-0.0676667 -0.154417 -0.0842964" quat="0.850651 -0.481527 0.211008 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.0349848 0.291903" pos="-0.0676667 -0.154417 -0.0842964" quat="0.850651 -0.481527 0.211008 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="-0.172457 -0.393551 -0.214839">
            <joint name="joint_1_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.905313 -0.424745 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.0338207 0.283548" pos="-0.0653374 0.139262 -0.0769136" quat="0.850651 0.475951 0.223302 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_1_0_0" size="0.0372028 0.283548" pos="-0.0653374 0.139262 -0.0769136" quat="0.850651 0.475951 0.223302 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.138813 0.990319 0" limited="true"/>
        <geom name="limb_geom_2" size="0.0939162 0.241591" pos="0.106661 0.0149507 -0.053852" quat="0.850651 0.0729781 -0.520641 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.103308 0.241591" pos="0.106661 0.0149507 -0.053852" quat="0.850651 0.0729781 -0.520641 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_2_0" pos="0.320655 0.044946 -0.161895">
          <joint name="joint_2_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.523649 0.851934 0" limited="true"/>
          <geom name="limb_geom_2_0" size="0.0318044 0.320451" pos="0.165384 0.101655 -0.0970637" quat="0.850651 0.275298 -0.447888 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_2_0" size="0.0349848 0.320451" pos="0.165384 0.101655 -0.0970637" quat="0.850651 0.275298 -0.447888 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_2_0_0" pos="0.409566 0.251743 -0.240374">
            <joint name="joint_2_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.0849345 -0.996387 0" limited="true"/>
            <geom name="limb_geom_2_0_0" size="0.0338207 0.267815" pos="-0.13925 0.0118701 -0.0698777" quat="0.850651 0.0446527 0.523831 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_2_0_0" size="0.0372028 0.267815" pos="-0.13925 0.0118701 -0.0698777" quat="0.850651 0.0446527 0.523831 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.789727 -0.613459 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0909683 0.305081" pos="-0.0928105 0.119478 -0.0756452" quat="0.850651 0.415184 0.322514 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.100065 0.305081" pos="-0.0928105 0.119478 -0.0756452" quat="0.850651 0.415184 0.322514 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_3_0" pos="-0.260207 0.334973 -0.212082">
          <joint name="joint_3_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.919929 -0.392086 0" limited="true"/>
          <geom name="limb_geom_3_0" size="0.0360336 0.306668" pos="-0.0566487 0.132912 -0.0722402" quat="0.850651 0.483635 0.206132 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_3_0" size="0.0396369 0.306668" pos="-0.0566487 0.132912 -0.0722402" quat="0.850651 0.483635 0.206132 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_3_0_0" pos="-0.164195 0.385241 -0.209386">
            <joint name="joint_3_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.299114 0.954217 0" limited="true"/>
            <geom name="limb_geom_3_0_0" size="0.0384372 0.241787" pos="0.132851 0.0416443 -0.0696127" quat="0.850651 0.157254 -0.501662 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_3_0_0" size="0.042281 0.241787" pos="0.132851 0.0416443 -0.0696127" quat="0.850651 0.157254 -0.501662 0" type="capsule" rgba="0 0 0 0"/>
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
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="329.247"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="353.514"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="353.514"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="329.247"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="373.199"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="185.884"/>
    <general name="motor_2_0" joint="joint_2_0" ctrlrange="-1 1" ctrllimited="true" gear="185.884"/>
    <general name="motor_3_0" joint="joint_3_0" ctrlrange="-1 1" ctrllimited="true" gear="373.199"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="362.556"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="364.742"/>
    <general name="motor_2_0_0" joint="joint_2_0_0" ctrlrange="-1 1" ctrllimited="true" gear="364.742"/>
    <general name="motor_3_0_0" joint="joint_3_0_0" ctrlrange="-1 1" ctrllimited="true" gear="362.556"/>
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
