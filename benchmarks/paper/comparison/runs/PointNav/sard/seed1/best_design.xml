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
    <body name="torso" pos="0 0 0.548889">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.135487 0.990779 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0439563 0.200793" pos="0.137299 -0.0187753 -0.0692884" quat="0.850651 -0.0712295 -0.520883 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.048352 0.200793" pos="0.137299 -0.0187753 -0.0692884" quat="0.850651 -0.0712295 -0.520883 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="0.315238 -0.043108 -0.159086">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.663031 0.748592 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0978589 0.0938903" pos="-0.0347012 0.030735 0.0231776" quat="0.850651 -0.348576 -0.393558 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.107645 0.0938903" pos="-0.0347012 0.030735 0.0231776" quat="0.850651 -0.348576 -0.393558 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="0.0281642 -0.0249451 -0.0188114">
            <joint name="joint_0_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.510974 0.859596 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.0421105 0.167788" pos="0.0299803 -0.0178213 -0.0174386" quat="0.850651 -0.268635 -0.451916 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_0_0_0" size="0.0463216 0.167788" pos="0.0299803 -0.0178213 -0.0174386" quat="0.850651 -0.268635 -0.451916 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.95086 0.30962 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0439563 0.22508" pos="0.049632 0.152423 -0.0801498" quat="0.850651 0.499897 -0.162777 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.048352 0.22508" pos="0.049632 0.152423 -0.0801498" quat="0.850651 0.499897 -0.162777 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="0.111964 0.343848 -0.180809">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.317802 -0.948157 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0978589 0.144762" pos="0.000810203 -0.000271563 0.000427252" quat="0.850651 0.167078 0.498476 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.107645 0.144762" pos="0.000810203 -0.000271563 0.000427252" quat="0.850651 0.167078 0.498476 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="-0.121956 0.0408771 -0.0643122">
            <joint name="joint_1_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.902241 -0.431233 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.0421105 0.133332" pos="-0.00175032 -0.00366207 -0.00202943" quat="0.850651 -0.474336 0.226713 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_1_0_0" size="0.0463216 0.133332" pos="-0.00175032 -0.00366207 -0.00202943" quat="0.850651 -0.474336 0.226713 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.135487 -0.990779 0" limited="true"/>
        <geom name="limb_geom_2" size="0.0439563 0.200793" pos="-0.137299 0.0187753 -0.0692884" quat="0.850651 0.0712295 0.520883 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.048352 0.200793" pos="-0.137299 0.0187753 -0.0692884" quat="0.850651 0.0712295 0.520883 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_2_0" pos="-0.315238 0.043108 -0.159086">
          <joint name="joint_2_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.663031 -0.748592 0" limited="true"/>
          <geom name="limb_geom_2_0" size="0.0978589 0.0938903" pos="0.0347012 -0.030735 0.0231776" quat="0.850651 0.348576 0.393558 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_2_0" size="0.107645 0.0938903" pos="0.0347012 -0.030735 0.0231776" quat="0.850651 0.348576 0.393558 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_2_0_0" pos="-0.0281642 0.0249451 -0.0188114">
            <joint name="joint_2_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.510974 -0.859596 0" limited="true"/>
            <geom name="limb_geom_2_0_0" size="0.0421105 0.167788" pos="-0.0299803 0.0178213 -0.0174386" quat="0.850651 0.268635 0.451916 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_2_0_0" size="0.0463216 0.167788" pos="-0.0299803 0.0178213 -0.0174386" quat="0.850651 0.268635 0.451916 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.95086 -0.30962 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0439563 0.22508" pos="-0.049632 -0.152423 -0.0801498" quat="0.850651 -0.499897 0.162777 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.048352 0.22508" pos="-0.049632 -0.152423 -0.0801498" quat="0.850651 -0.499897 0.162777 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_3_0" pos="-0.111964 -0.343848 -0.180809">
          <joint name="joint_3_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.317802 0.948157 0" limited="true"/>
          <geom name="limb_geom_3_0" size="0.0978589 0.144762" pos="-0.000810203 0.000271563 0.000427252" quat="0.850651 -0.167078 -0.498476 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_3_0" size="0.107645 0.144762" pos="-0.000810203 0.000271563 0.000427252" quat="0.850651 -0.167078 -0.498476 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_3_0_0" pos="0.121956 -0.0408771 -0.0643122">
            <joint name="joint_3_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.902241 0.431233 0" limited="true"/>
            <geom name="limb_geom_3_0_0" size="0.0421105 0.133332" pos="0.00175032 0.00366207 -0.00202943" quat="0.850651 0.474336 -0.226713 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_3_0_0" size="0.0463216 0.133332" pos="0.00175032 0.00366207 -0.00202943" quat="0.850651 0.474336 -0.226713 0" type="capsule" rgba="0 0 0 0"/>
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
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="355.666"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="355.666"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="355.666"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="355.666"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="101.645"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="101.645"/>
    <general name="motor_2_0" joint="joint_2_0" ctrlrange="-1 1" ctrllimited="true" gear="101.645"/>
    <general name="motor_3_0" joint="joint_3_0" ctrlrange="-1 1" ctrllimited="true" gear="101.645"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="176.181"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="176.181"/>
    <general name="motor_2_0_0" joint="joint_2_0_0" ctrlrange="-1 1" ctrllimited="true" gear="176.181"/>
    <general name="motor_3_0_0" joint="joint_3_0_0" ctrlrange="-1 1" ctrllimited="true" gear="176.181"/>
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
