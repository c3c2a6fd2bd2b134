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
    <body name="torso" pos="0 0 0.807906">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.453306 -0.891355 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0517127 0.254594" pos="-0.062427 -0.0317478 -0.035018" quat="0.850651 -0.238317 0.468613 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.056884 0.254594" pos="-0.062427 -0.0317478 -0.035018" quat="0.850651 -0.238317 0.468613 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="-0.265402 -0.134972 -0.148876">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.995741 0.0921952 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0667969 0.214739" pos="0.00497559 0.0537381 -0.026984" quat="0.850651 0.523492 -0.0484699 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.0734766 0.214739" pos="0.00497559 0.0537381 -0.026984" quat="0.850651 0.523492 -0.0484699 0" type="capsule" rgba="0 0 0 0"/>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.474885 0.880048 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0798573 0.324801" pos="0.144585 -0.0780196 -0.0821458" quat="0.850651 -0.249662 -0.462669 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.0878431 0.324801" pos="0.144585 -0.0780196 -0.0821458" quat="0.850651 -0.249662 -0.462669 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="0.400248 -0.215979 -0.227401">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.828538 -0.559933 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0803922 0.280572" pos="-0.117849 0.174382 -0.105235" quat="0.850651 0.435588 0.294374 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.0884315 0.280572" pos="-0.117849 0.174382 -0.105235" quat="0.850651 0.435588 0.294374 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="-0.258365 0.382304 -0.23071">
            <joint name="joint_1_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.279575 -0.960124 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.070099 0.163749" pos="-0.0124132 0.00361456 -0.00646438" quat="0.850651 0.146981 0.504767 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_1_0_0" size="0.0771089 0.163749" pos="-0.0124132 0.00361456 -0.00646438" quat="0.850651 0.146981 0.504767 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.809257 0.587455 0" limited="true"/>
        <geom name="limb_geom_2" size="0.0978095 0.196429" pos="0.0206824 -0.0284913 -0.0176034" quat="0.850651 -0.425452 -0.308843 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.10759 0.196429" pos="0.0206824 -0.0284913 -0.0176034" quat="0.850651 -0.425452 -0.308843 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_2_0" pos="0.123893 -0.170671 -0.105449">
          <joint name="joint_2_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.999821 -0.0188942 0" limited="true"/>
          <geom name="limb_geom_2_0" size="0.0877641 0.227887" pos="-0.0021424 0.113369 -0.0566948" quat="0.850651 0.525637 0.00993326 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_2_0" size="0.0965405 0.227887" pos="-0.0021424 0.113369 -0.0566948" quat="0.850651 0.525637 0.00993326 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_2_0_0" pos="-0.00599356 0.317161 -0.158609">
            <joint name="joint_2_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.428467 -0.903557 0" limited="true"/>
            <geom name="limb_geom_2_0_0" size="0.0714664 0.270567" pos="-0.120884 0.0573231 -0.0668932" quat="0.850651 0.225259 0.475028 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_2_0_0" size="0.078613 0.270567" pos="-0.120884 0.0573231 -0.0668932" quat="0.850651 0.225259 0.475028 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.149117 -0.98882 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0785028 0.301225" pos="-0.120709 -0.0182033 -0.0610368" quat="0.850651 -0.0783955 0.519853 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.0863531 0.301225" pos="-0.120709 -0.0182033 -0.0610368" quat="0.850651 -0.0783955 0.519853 0" type="capsule" rgba="0 0 0 0"/>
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
    <exclude body1="limb_1_0" body2="limb_1_0_0"/>
    <exclude body1="limb_2_0" body2="limb_2_0_0"/>
  </contact>

  <actuator>
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="312.719"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="232.322"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="168.143"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="228.21"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="375.89"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="185.33"/>
    <general name="motor_2_0" joint="joint_2_0" ctrlrange="-1 1" ctrllimited="true" gear="378.89"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="358.109"/>
    <general name="motor_2_0_0" joint="joint_2_0_0" ctrlrange="-1 1" ctrllimited="true" gear="180.711"/>
  </actuator>

  <sensor>
    <touch site="touch_site_0" name="touch_0"/>
    <touch site="touch_site_1" name="touch_1"/>
    <touch site="touch_site_2" name="touch_2"/>
    <touch site="touch_site_3" name="touch_3"/>
    <touch site="touch_site_0_0" name="touch_0_0"/>
    <touch site="touch_site_1_0" name="touch_1_0"/>
    <touch site="touch_site_2_0" name="touch_2_0"/>
    <touch site="touch_site_1_0_0" name="touch_1_0_0"/>
    <touch site="touch_site_2_0_0" name="touch_2_0_0"/>
    <accelerometer site="imu" name="torso_accel"/>
    <gyro site="imu" name="torso_gyro"/>
    <velocimeter site="imu" name="torso_vel"/>
    <subtreeangmom body="torso" name="torso_angmom"/>
  </sensor>
</mujoco>
