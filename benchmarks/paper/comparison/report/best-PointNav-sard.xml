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
    <body name="torso" pos="0 0 0.762762">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.0115666 0.999933 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0761041 0.235685" pos="0.196031 -0.00226756 -0.0980221" quat="0.850651 -0.0060809 -0.525696 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.0837145 0.235685" pos="0.196031 -0.00226756 -0.0980221" quat="0.850651 -0.0060809 -0.525696 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="0.40682 -0.00470582 -0.203424">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.750495 -0.660877 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0905094 0.219018" pos="-0.0210861 0.0239455 -0.0159531" quat="0.850651 0.394558 0.347443 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.0995603 0.219018" pos="-0.0210861 0.0239455 -0.0159531" quat="0.850651 0.394558 0.347443 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="-0.150549 0.170964 -0.113901">
            <joint name="joint_0_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.35485 -0.934923 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.0494551 0.243094" pos="-0.163177 0.061934 -0.0872678" quat="0.850651 0.186556 0.491518 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_0_0_0" size="0.0544006 0.243094" pos="-0.163177 0.061934 -0.0872678" quat="0.850651 0.186556 0.491518 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.885222 -0.465168 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0761041 0.254348" pos="-0.0989583 0.188319 -0.106368" quat="0.850651 0.465389 0.244553 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.0837145 0.254348" pos="-0.0989583 0.188319 -0.106368" quat="0.850651 0.465389 0.244553 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="-0.204782 0.389704 -0.220116">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.188214 -0.982128 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0905094 0.302666" pos="-0.104816 -0.0200869 -0.0533619" quat="0.850651 -0.09895 0.516335 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.0995603 0.302666" pos="-0.104816 -0.0200869 -0.0533619" quat="0.850651 -0.09895 0.516335 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="-0.370691 -0.0710389 -0.188718">
            <joint name="joint_1_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.898765 0.43843 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.0494551 0.0767084" pos="0.0112744 0.0231121 -0.0128577" quat="0.850651 0.472509 -0.230496 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_1_0_0" size="0.0544006 0.0767084" pos="0.0112744 0.0231121 -0.0128577" quat="0.850651 0.472509 -0.230496 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.0115666 -0.999933 0" limited="true"/>
        <geom name="limb_geom_2" size="0.0761041 0.235685" pos="-0.196031 0.00226756 -0.0980221" quat="0.850651 0.0060809 0.525696 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.0837145 0.235685" pos="-0.196031 0.00226756 -0.0980221" quat="0.850651 0.0060809 0.525696 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_2_0" pos="-0.40682 0.00470582 -0.203424">
          <joint name="joint_2_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.750495 0.660877 0" limited="true"/>
          <geom name="limb_geom_2_0" size="0.0905094 0.219018" pos="0.0210861 -0.0239455 -0.0159531" quat="0.850651 -0.394558 -0.347443 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_2_0" size="0.0995603 0.219018" pos="0.0210861 -0.0239455 -0.0159531" quat="0.850651 -0.394558 -0.347443 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_2_0_0" pos="0.150549 -0.170964 -0.113901">
            <joint name="joint_2_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.35485 0.934923 0" limited="true"/>
            <geom name="limb_geom_2_0_0" size="0.0494551 0.243094" pos="0.163177 -0.061934 -0.0872678" quat="0.850651 -0.186556 -0.491518 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_2_0_0" size="0.0544006 0.243094" pos="0.163177 -0.061934 -0.0872678" quat="0.850651 -0.186556 -0.491518 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.885222 0.465168 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0761041 0.254348" pos="0.0989583 -0.188319 -0.106368" quat="0.850651 -0.465389 -0.244553 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.0837145 0.254348" pos="0.0989583 -0.188319 -0.106368" quat="0.850651 -0.465389 -0.244553 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_3_0" pos="0.204782 -0.389704 -0.220116">
          <joint name="joint_3_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.188214 0.982128 0" limited="true"/>
          <geom name="limb_geom_3_0" size="0.0905094 0.302666" pos="0.104816 0.0200869 -0.0533619" quat="0.850651 0.09895 -0.516335 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_3_0" size="0.0995603 0.302666" pos="0.104816 0.0200869 -0.0533619" quat="0.850651 0.09895 -0.516335 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_3_0_0" pos="0.370691 0.0710389 -0.188718">
            <joint name="joint_3_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.898765 -0.43843 0" limited="true"/>
            <geom name="limb_geom_3_0_0" size="0.0494551 0.0767084" pos="-0.0112744 -0.0231121 -0.0128577" quat="0.850651 -0.472509 0.230496 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_3_0_0" size="0.0544006 0.0767084" pos="-0.0112744 -0.0231121 -0.0128577" quat="0.850651 -0.472509 0.230496 0" type="capsule" rgba="0 0 0 0"/>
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
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="295.148"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="295.148"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="295.148"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="295.148"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="202.436"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="202.436"/>
    <general name="motor_2_0" joint="joint_2_0" ctrlrange="-1 1" ctrllimited="true" gear="202.436"/>
    <general name="motor_3_0" joint="joint_3_0" ctrlrange="-1 1" ctrllimited="true" gear="202.436"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="172.936"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="172.936"/>
    <general name="motor_2_0_0" joint="joint_2_0_0" ctrlrange="-1 1" ctrllimited="true" gear="172.936"/>
    <general name="motor_3_0_0" joint="joint_3_0_0" ctrlrange="-1 1" ctrllimited="true" gear="172.936"/>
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
