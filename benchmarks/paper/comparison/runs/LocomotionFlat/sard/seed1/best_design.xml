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
    <body name="torso" pos="0 0 0.538428">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.846201 -0.532864 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0886518 0.240054" pos="-0.035358 0.0561493 -0.0331773" quat="0.850651 0.444874 0.280143 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.097517 0.240054" pos="-0.035358 0.0561493 -0.0331773" quat="0.850651 0.444874 0.280143 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="-0.14977 0.237838 -0.140533">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.675245 0.737593 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0396762 0.128115" pos="-0.0136364 0.0124837 0.00924382" quat="0.850651 -0.354998 -0.387776 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.0436438 0.128115" pos="-0.0136364 0.0124837 0.00924382" quat="0.850651 -0.354998 -0.387776 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="0.070884 -0.0648923 -0.0480509">
            <joint name="joint_0_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.70116 0.713003 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.0624915 0.184262" pos="0.00705591 0.00693871 -0.00494802" quat="0.850651 0.368622 -0.374848 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_0_0_0" size="0.0687407 0.184262" pos="0.00705591 0.00693871 -0.00494802" quat="0.850651 0.368622 -0.374848 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.532864 0.846201 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0886518 0.240054" pos="0.0561493 -0.035358 -0.0331773" quat="0.850651 -0.280143 -0.444874 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.097517 0.240054" pos="0.0561493 -0.035358 -0.0331773" quat="0.850651 -0.280143 -0.444874 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="0.237838 -0.14977 -0.140533">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.737593 -0.675245 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0396762 0.128115" pos="0.0124837 -0.0136364 0.00924382" quat="0.850651 0.387776 0.354998 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.0436438 0.128115" pos="0.0124837 -0.0136364 0.00924382" quat="0.850651 0.387776 0.354998 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="-0.0648923 0.070884 -0.0480509">
            <joint name="joint_1_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.713003 0.70116 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.0624915 0.184262" pos="0.00693871 0.00705591 -0.00494802" quat="0.850651 0.374848 -0.368622 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_1_0_0" size="0.0687407 0.184262" pos="0.00693871 0.00705591 -0.00494802" quat="0.850651 0.374848 -0.368622 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.987517 0.157513 0" limited="true"/>
        <geom name="limb_geom_2" size="0.0886518 0.241693" pos="0.0106826 -0.0669739 -0.0339103" quat="0.850651 -0.519168 -0.0828097 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.097517 0.241693" pos="0.0106826 -0.0669739 -0.0339103" quat="0.850651 -0.519168 -0.0828097 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_2_0" pos="0.0447334 -0.280452 -0.141999">
          <joint name="joint_2_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.730131 -0.683307 0" limited="true"/>
          <geom name="limb_geom_2_0" size="0.0396762 0.14545" pos="0.00203811 -0.00217778 0.00149136" quat="0.850651 0.383853 0.359236 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_2_0" size="0.0436438 0.14545" pos="0.00203811 -0.00217778 0.00149136" quat="0.850651 0.383853 0.359236 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_2_0_0" pos="-0.0868563 0.0928081 -0.0635558">
            <joint name="joint_2_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.24684 -0.969056 0" limited="true"/>
            <geom name="limb_geom_2_0_0" size="0.0624915 0.163852" pos="0.00810067 -0.00206342 0.00417967" quat="0.850651 0.129772 0.509463 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_2_0_0" size="0.0687407 0.163852" pos="0.00810067 -0.00206342 0.00417967" quat="0.850651 0.129772 0.509463 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.157513 -0.987517 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0886518 0.241693" pos="-0.0669739 0.0106826 -0.0339103" quat="0.850651 0.0828097 0.519168 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.097517 0.241693" pos="-0.0669739 0.0106826 -0.0339103" quat="0.850651 0.0828097 0.519168 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_3_0" pos="-0.280452 0.0447334 -0.141999">
          <joint name="joint_3_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.683307 0.730131 0" limited="true"/>
          <geom name="limb_geom_3_0" size="0.0396762 0.14545" pos="-0.00217778 0.00203811 0.00149136" quat="0.850651 -0.359236 -0.383853 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_3_0" size="0.0436438 0.14545" pos="-0.00217778 0.00203811 0.00149136" quat="0.850651 -0.359236 -0.383853 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_3_0_0" pos="0.0928081 -0.0868563 -0.0635558">
            <joint name="joint_3_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.969056 0.24684 0" limited="true"/>
            <geom name="limb_geom_3_0_0" size="0.0624915 0.163852" pos="-0.00206342 0.00810067 0.00417967" quat="0.850651 -0.509463 -0.129772 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_3_0_0" size="0.0687407 0.163852" pos="-0.00206342 0.00810067 0.00417967" quat="0.850651 -0.509463 -0.129772 0" type="capsule" rgba="0 0 0 0"/>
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
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="323.05"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="323.05"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="323.05"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="323.05"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="270.609"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="270.609"/>
    <general name="motor_2_0" joint="joint_2_0" ctrlrange="-1 1" ctrllimited="true" gear="270.609"/>
    <general name="motor_3_0" joint="joint_3_0" ctrlrange="-1 1" ctrllimited="true" gear="270.609"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="280.066"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="280.066"/>
    <general name="motor_2_0_0" joint="joint_2_0_0" ctrlrange="-1 1" ctrllimited="true" gear="280.066"/>
    <general name="motor_3_0_0" joint="joint_3_0_0" ctrlrange="-1 1" ctrllimited="true" gear="280.066"/>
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
