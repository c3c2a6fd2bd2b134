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
    <body name="torso" pos="0 0 0.993094">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.34223 -0.939616 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0994715 0.36215" pos="-0.163362 -0.0595003 -0.0869302" quat="0.850651 -0.179921 0.493985 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.109419 0.36215" pos="-0.163362 -0.0595003 -0.0869302" quat="0.850651 -0.179921 0.493985 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="-0.467719 -0.170354 -0.248888">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.209094 -0.977896 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0306257 0.364586" pos="-0.169387 0.0362182 -0.0866077" quat="0.850651 0.109927 0.51411 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.0336882 0.364586" pos="-0.169387 0.0362182 -0.0866077" quat="0.850651 0.109927 0.51411 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="-0.488274 0.104403 -0.249656">
            <joint name="joint_0_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.847919 -0.530126 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.0734193 0.32497" pos="-0.0803664 0.128543 -0.0757993" quat="0.850651 0.445777 0.278704 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_0_0_0" size="0.0807612 0.32497" pos="-0.0803664 0.128543 -0.0757993" quat="0.850651 0.445777 0.278704 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.999899 0.0142284 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0574811 0.256713" pos="0.00180774 -0.127039 -0.0635258" quat="0.850651 -0.525678 -0.00748031 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.0632292 0.256713" pos="0.00180774 -0.127039 -0.0635258" quat="0.850651 -0.525678 -0.00748031 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="0.00507474 -0.356627 -0.178331">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.920303 0.391206 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0670067 0.243896" pos="0.0711583 0.167398 -0.0909473" quat="0.850651 0.483832 -0.205669 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.0737074 0.243896" pos="0.0711583 0.167398 -0.0909473" quat="0.850651 0.483832 -0.205669 0" type="capsule" rgba="0 0 0 0"/>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.697354 0.716726 0" limited="true"/>
        <geom name="limb_geom_2" size="0.0323366 0.278438" pos="0.175872 -0.171119 -0.122691" quat="0.850651 -0.366621 -0.376805 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.0355702 0.278438" pos="0.175872 -0.171119 -0.122691" quat="0.850651 -0.366621 -0.376805 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_2_0" pos="0.354368 -0.34479 -0.247213">
          <joint name="joint_2_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.315935 -0.948781 0" limited="true"/>
          <geom name="limb_geom_2_0" size="0.0406426 0.288819" pos="-0.0798527 0.0265902 -0.0420817" quat="0.850651 0.166097 0.498804 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_2_0" size="0.0447069 0.288819" pos="-0.0798527 0.0265902 -0.0420817" quat="0.850651 0.166097 0.498804 0" type="capsule" rgba="0 0 0 0"/>
        </body>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.805235 0.592955 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0383228 0.364121" pos="0.0999603 0.135746 -0.0842899" quat="0.850651 0.423337 -0.311735 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.0421551 0.364121" pos="0.0999603 0.135746 -0.0842899" quat="0.850651 0.423337 -0.311735 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_3_0" pos="0.293074 0.397995 -0.24713">
          <joint name="joint_3_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.224556 -0.974461 0" limited="true"/>
          <geom name="limb_geom_3_0" size="0.0561179 0.206535" pos="-0.0238682 0.00550022 -0.0122469" quat="0.850651 0.118056 0.512305 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_3_0" size="0.0617297 0.206535" pos="-0.0238682 0.00550022 -0.0122469" quat="0.850651 0.118056 0.512305 0" type="capsule" rgba="0 0 0 0"/>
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
  </contact>

  <actuator>
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="396.965"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="270.843"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="278.334"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="355.36"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="380.403"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="42.0816"/>
    <general name="motor_2_0" joint="joint_2_0" ctrlrange="-1 1" ctrllimited="true" gear="328.034"/>
    <general name="motor_3_0" joint="joint_3_0" ctrlrange="-1 1" ctrllimited="true" gear="370.397"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="384.206"/>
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
    <accelerometer site="imu" name="torso_accel"/>
    <gyro site="imu" name="torso_gyro"/>
    <velocimeter site="imu" name="torso_vel"/>
    <subtreeangmom body="torso" name="torso_angmom"/>
  </sensor>
</mujoco>
