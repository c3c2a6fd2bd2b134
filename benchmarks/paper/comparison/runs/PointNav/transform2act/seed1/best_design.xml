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
    <body name="torso" pos="0 0 0.838058">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.252759 0.967529 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0759385 0.199751" pos="0.0990271 -0.02587 -0.0511753" quat="0.850651 -0.132883 -0.50866 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.0835323 0.199751" pos="0.0990271 -0.02587 -0.0511753" quat="0.850651 -0.132883 -0.50866 0" type="capsule" rgba="0 0 0 0"/>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.96943 -0.245366 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0812505 0.112576" pos="-0.00665073 -0.0262767 -0.0135527" quat="0.850651 -0.50966 0.128997 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.0893756 0.112576" pos="-0.00665073 -0.0262767 -0.0135527" quat="0.850651 -0.50966 0.128997 0" type="capsule" rgba="0 0 0 0"/>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.623181 -0.782078 0" limited="true"/>
        <geom name="limb_geom_2" size="0.0961068 0.323465" pos="-0.118425 0.094364 -0.0757116" quat="0.850651 0.327625 0.411163 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.105718 0.323465" pos="-0.118425 0.094364 -0.0757116" quat="0.850651 0.327625 0.411163 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_2_0" pos="-0.344692 0.27466 -0.220369">
          <joint name="joint_2_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.729186 0.684316 0" limited="true"/>
          <geom name="limb_geom_2_0" size="0.0773008 0.297071" pos="0.0993204 0.105833 -0.0725692" quat="0.850651 0.383356 -0.359766 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_2_0" size="0.0850309 0.297071" pos="0.0993204 0.105833 -0.0725692" quat="0.850651 0.383356 -0.359766 0" type="capsule" rgba="0 0 0 0"/>
        </body>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.790946 0.611886 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0549298 0.218463" pos="0.108985 0.140878 -0.0890565" quat="0.850651 0.415825 -0.321688 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.0604227 0.218463" pos="0.108985 0.140878 -0.0890565" quat="0.850651 0.415825 -0.321688 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_3_0" pos="0.228547 0.295428 -0.186756">
          <joint name="joint_3_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.0240272 -0.999711 0" limited="true"/>
          <geom name="limb_geom_3_0" size="0.057081 0.284531" pos="-0.154215 0.00370642 -0.0771298" quat="0.850651 0.0126318 0.525579 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_3_0" size="0.0627891 0.284531" pos="-0.154215 0.00370642 -0.0771298" quat="0.850651 0.0126318 0.525579 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_3_0_0" pos="-0.408634 0.00982114 -0.204376">
            <joint name="joint_3_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.734502 0.678607 0" limited="true"/>
            <geom name="limb_geom_3_0_0" size="0.0646226 0.294276" pos="0.0688096 -0.0744773 -0.0506992" quat="0.850651 -0.38615 -0.356765 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_3_0_0" size="0.0710849 0.294276" pos="0.0688096 -0.0744773 -0.0506992" quat="0.850651 -0.38615 -0.356765 0" type="capsule" rgba="0 0 0 0"/>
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
    <exclude body1="limb_2" body2="limb_2_0"/>
    <exclude body1="limb_3" body2="limb_3_0"/>
    <exclude body1="limb_3_0" body2="limb_3_0_0"/>
  </contact>

  <actuator>
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="233.094"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="275.036"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="187.008"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="193.99"/>
    <general name="motor_2_0" joint="joint_2_0" ctrlrange="-1 1" ctrllimited="true" gear="151.094"/>
    <general name="motor_3_0" joint="joint_3_0" ctrlrange="-1 1" ctrllimited="true" gear="227.801"/>
    <general name="motor_3_0_0" joint="joint_3_0_0" ctrlrange="-1 1" ctrllimited="true" gear="374.887"/>
  </actuator>

  <sensor>
    <touch site="touch_site_0" name="touch_0"/>
    <touch site="touch_site_1" name="touch_1"/>
    <touch site="touch_site_2" name="touch_2"/>
    <touch site="touch_site_3" name="touch_3"/>
    <touch site="touch_site_2_0" name="touch_2_0"/>
    <touch site="touch_site_3_0" name="touch_3_0"/>
    <touch site="touch_site_3_0_0" name="touch_3_0_0"/>
    <accelerometer site="imu" name="torso_accel"/>
    <gyro site="imu" name="torso_gyro"/>
    <velocimeter site="imu" name="torso_vel"/>
    <subtreeangmom body="torso" name="torso_angmom"/>
  </sensor>
</mujoco>
