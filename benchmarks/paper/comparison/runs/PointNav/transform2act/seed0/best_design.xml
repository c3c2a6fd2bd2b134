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
    <body name="torso" pos="0 0 0.985316">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.955943 -0.293551 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0637019 0.291627" pos="-0.0637899 -0.20773 -0.108652" quat="0.850651 -0.502569 0.154329 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.0700721 0.291627" pos="-0.0637899 -0.20773 -0.108652" quat="0.850651 -0.502569 0.154329 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="-0.140359 -0.457077 -0.239071">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.757501 0.652834 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.048329 0.29745" pos="0.148254 0.172023 -0.113547" quat="0.850651 0.398242 -0.343215 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.0531619 0.29745" pos="0.148254 0.172023 -0.113547" quat="0.850651 0.398242 -0.343215 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="0.321939 0.373555 -0.24657">
            <joint name="joint_0_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.999215 0.0396166 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.0653997 0.335415" pos="0.00667716 0.168412 -0.0842722" quat="0.850651 0.525318 -0.0208277 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_0_0_0" size="0.0719397 0.335415" pos="0.00667716 0.168412 -0.0842722" quat="0.850651 0.525318 -0.0208277 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.956828 0.290653 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0598116 0.318548" pos="0.0623504 -0.205257 -0.107259" quat="0.850651 -0.503034 -0.152805 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.0657927 0.318548" pos="0.0623504 -0.205257 -0.107259" quat="0.850651 -0.503034 -0.152805 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="0.145163 -0.477875 -0.249718">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.857022 -0.515279 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0727311 0.314632" pos="-0.0930533 0.154768 -0.0902941" quat="0.850651 0.450563 0.270898 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.0800042 0.314632" pos="-0.0930533 0.154768 -0.0902941" quat="0.850651 0.450563 0.270898 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="-0.238061 0.395948 -0.231002">
            <joint name="joint_1_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.180624 -0.983552 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.0781028 0.202901" pos="-0.161073 -0.0295801 -0.0818832" quat="0.850651 -0.0949596 0.517084 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_1_0_0" size="0.0859131 0.202901" pos="-0.161073 -0.0295801 -0.0818832" quat="0.850651 -0.0949596 0.517084 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.813115 -0.582104 0" limited="true"/>
        <geom name="limb_geom_2" size="0.0977024 0.319762" pos="-0.0862643 0.120499 -0.074097" quat="0.850651 0.42748 0.30603 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.107473 0.319762" pos="-0.0862643 0.120499 -0.074097" quat="0.850651 0.42748 0.30603 0" type="capsule" rgba="0 0 0 0"/>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.905866 -0.423565 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0567808 0.30404" pos="-0.0962196 -0.205782 -0.113583" quat="0.850651 -0.476242 0.222681 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.0624589 0.30404" pos="-0.0962196 -0.205782 -0.113583" quat="0.850651 -0.476242 0.222681 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_3_0" pos="-0.211404 -0.452124 -0.249554">
          <joint name="joint_3_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.984733 -0.17407 0" limited="true"/>
          <geom name="limb_geom_3_0" size="0.0476082 0.331922" pos="-0.0283459 0.160356 -0.0814211" quat="0.850651 0.517705 0.091514 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_3_0" size="0.0523691 0.331922" pos="-0.0283459 0.160356 -0.0814211" quat="0.850651 0.517705 0.091514 0" type="capsule" rgba="0 0 0 0"/>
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
    <exclude body1="limb_3" body2="limb_3_0"/>
    <exclude body1="limb_0_0" body2="limb_0_0_0"/>
    <exclude body1="limb_1_0" body2="limb_1_0_0"/>
  </contact>

  <actuator>
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="192.201"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="380.824"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="162.788"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="356.408"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="379.912"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="353.406"/>
    <general name="motor_3_0" joint="joint_3_0" ctrlrange="-1 1" ctrllimited="true" gear="143.078"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="294.084"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="212.499"/>
  </actuator>

  <sensor>
    <touch site="touch_site_0" name="touch_0"/>
    <touch site="touch_site_1" name="touch_1"/>
    <touch site="touch_site_2" name="touch_2"/>
    <touch site="touch_site_3" name="touch_3"/>
    <touch site="touch_site_0_0" name="touch_0_0"/>
    <touch site="touch_site_1_0" name="touch_1_0"/>
    <touch site="touch_site_3_0" name="touch_3_0"/>
    <touch site="touch_site_0_0_0" name="touch_0_0_0"/>
    <touch site="touch_site_1_0_0" name="touch_1_0_0"/>
    <accelerometer site="imu" name="torso_accel"/>
    <gyro site="imu" name="torso_gyro"/>
    <velocimeter site="imu" name="torso_vel"/>
    <subtreeangmom body="torso" name="torso_angmom"/>
  </sensor>
</mujoco>
