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
    <body name="torso" pos="0 0 0.893498">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0 -1 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0354972 0.372211" pos="-0.163336 0 -0.0816681" quat="0.850651 0 0.525731 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.0390469 0.372211" pos="-0.163336 0 -0.0816681" quat="0.850651 0 0.525731 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="-0.496252 0 -0.248126">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0 1 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0304821 0.358138" pos="0.145244 0 -0.072622" quat="0.850651 0 -0.525731 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.0335303 0.358138" pos="0.145244 0 -0.072622" quat="0.850651 0 -0.525731 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="0.465573 0 -0.232786">
            <joint name="joint_0_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0 1 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.0434726 0.280011" pos="0.0877759 0 -0.0438879" quat="0.850651 0 -0.525731 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_0_0_0" size="0.0478199 0.280011" pos="0.0877759 0 -0.0438879" quat="0.850651 0 -0.525731 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="1 0 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0305284 0.344207" pos="0 -0.140737 -0.0703687" quat="0.850651 -0.525731 0 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.0335812 0.344207" pos="0 -0.140737 -0.0703687" quat="0.850651 -0.525731 0 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="0 -0.448606 -0.224303">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-1 0 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0302049 0.240708" pos="0 0.205858 -0.102929" quat="0.850651 0.525731 0 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.0332254 0.240708" pos="0 0.205858 -0.102929" quat="0.850651 0.525731 0 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="0 0.421153 -0.210577">
            <joint name="joint_1_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="1 0 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.0307362 0.166451" pos="0 -0.0718683 -0.0359341" quat="0.850651 -0.525731 0 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_1_0_0" size="0.0338098 0.166451" pos="0 -0.0718683 -0.0359341" quat="0.850651 -0.525731 0 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0 1 0" limited="true"/>
        <geom name="limb_geom_2" size="0.0354972 0.372211" pos="0.163336 0 -0.0816681" quat="0.850651 0 -0.525731 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.0390469 0.372211" pos="0.163336 0 -0.0816681" quat="0.850651 0 -0.525731 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_2_0" pos="0.496252 0 -0.248126">
          <joint name="joint_2_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_2_0" size="0.0304821 0.358138" pos="-0.145244 0 -0.072622" quat="0.850651 0 0.525731 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_2_0" size="0.0335303 0.358138" pos="-0.145244 0 -0.072622" quat="0.850651 0 0.525731 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_2_0_0" pos="-0.465573 0 -0.232786">
            <joint name="joint_2_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_2_0_0" size="0.0434726 0.280011" pos="-0.0877759 0 -0.0438879" quat="0.850651 0 0.525731 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_2_0_0" size="0.0478199 0.280011" pos="-0.0877759 0 -0.0438879" quat="0.850651 0 0.525731 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-1 0 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0305284 0.344207" pos="0 0.140737 -0.0703687" quat="0.850651 0.525731 0 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.0335812 0.344207" pos="0 0.140737 -0.0703687" quat="0.850651 0.525731 0 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_3_0" pos="0 0.448606 -0.224303">
          <joint name="joint_3_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="1 0 0" limited="true"/>
          <geom name="limb_geom_3_0" size="0.0302049 0.240708" pos="0 -0.205858 -0.102929" quat="0.850651 -0.525731 0 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_3_0" size="0.0332254 0.240708" pos="0 -0.205858 -0.102929" quat="0.850651 -0.525731 0 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_3_0_0" pos="0 -0.421153 -0.210577">
            <joint name="joint_3_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-1 0 0" limited="true"/>
            <geom name="limb_geom_3_0_0" size="0.0307362 0.166451" pos="0 0.0718683 -0.0359341" quat="0.850651 0.525731 0 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_3_0_0" size="0.0338098 0.166451" pos="0 0.0718683 -0.0359341" quat="0.850651 0.525731 0 0" type="capsule" rgba="0 0 0 0"/>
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
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="397.922"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="348.477"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="397.922"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="348.477"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="399.917"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="390.91"/>
    <general name="motor_2_0" joint="joint_2_0" ctrlrange="-1 1" ctrllimited="true" gear="399.917"/>
    <general name="motor_3_0" joint="joint_3_0" ctrlrange="-1 1" ctrllimited="true" gear="390.91"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="98.1293"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="390.962"/>
    <general name="motor_2_0_0" joint="joint_2_0_0" ctrlrange="-1 1" ctrllimited="true" gear="98.1293"/>
    <general name="motor_3_0_0" joint="joint_3_0_0" ctrlrange="-1 1" ctrllimited="true" gear="390.962"/>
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
