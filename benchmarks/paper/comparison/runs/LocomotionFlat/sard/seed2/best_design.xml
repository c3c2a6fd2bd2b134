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
    <body name="torso" pos="0 0 0.622692">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.246648 0.969105 0" limited="true"/>
        <geom name="limb_geom_0" size="0.084952 0.214046" pos="0.127808 -0.0325285 -0.0659411" quat="0.850651 -0.12967 -0.509489 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.0934472 0.214046" pos="0.127808 -0.0325285 -0.0659411" quat="0.850651 -0.12967 -0.509489 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="0.313342 -0.0797489 -0.161665">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.556294 0.830986 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0324437 0.240262" pos="0.0738588 0.049444 -0.0444405" quat="0.850651 0.292461 -0.436875 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.035688 0.240262" pos="0.0738588 0.049444 -0.0444405" quat="0.850651 0.292461 -0.436875 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="0.252435 0.16899 -0.151889">
            <joint name="joint_0_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.765734 -0.643157 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.0461279 0.0885135" pos="-0.0301322 -0.035875 -0.0234252" quat="0.850651 -0.40257 0.338128 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_0_0_0" size="0.0507406 0.0885135" pos="-0.0301322 -0.035875 -0.0234252" quat="0.850651 -0.40257 0.338128 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.646604 -0.762826 0" limited="true"/>
        <geom name="limb_geom_1" size="0.084952 0.217552" pos="-0.102995 0.0873031 -0.0675089" quat="0.850651 0.33994 0.401041 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.0934472 0.217552" pos="-0.102995 0.0873031 -0.0675089" quat="0.850651 0.33994 0.401041 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="-0.251429 0.213122 -0.164801">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.61565 0.78802 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0324437 0.213474" pos="0.051159 0.0399686 -0.0324605" quat="0.850651 0.323666 -0.414286 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.035688 0.213474" pos="0.051159 0.0399686 -0.0324605" quat="0.850651 0.323666 -0.414286 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="0.201621 0.157519 -0.127929">
            <joint name="joint_1_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.253566 -0.967318 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.0461279 0.0899741" pos="-0.0465829 -0.0122109 -0.0240784" quat="0.850651 -0.133308 0.508549 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_1_0_0" size="0.0507406 0.0899741" pos="-0.0465829 -0.0122109 -0.0240784" quat="0.850651 -0.133308 0.508549 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.762826 -0.646604 0" limited="true"/>
        <geom name="limb_geom_2" size="0.084952 0.217552" pos="-0.0873031 0.102995 -0.0675089" quat="0.850651 0.401041 0.33994 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.0934472 0.217552" pos="-0.0873031 0.102995 -0.0675089" quat="0.850651 0.401041 0.33994 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_2_0" pos="-0.213122 0.251429 -0.164801">
          <joint name="joint_2_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.78802 -0.61565 0" limited="true"/>
          <geom name="limb_geom_2_0" size="0.0324437 0.213474" pos="-0.0399686 -0.051159 -0.0324605" quat="0.850651 -0.414286 0.323666 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_2_0" size="0.035688 0.213474" pos="-0.0399686 -0.051159 -0.0324605" quat="0.850651 -0.414286 0.323666 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_2_0_0" pos="-0.157519 -0.201621 -0.127929">
            <joint name="joint_2_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.967318 0.253566 0" limited="true"/>
            <geom name="limb_geom_2_0_0" size="0.0461279 0.0899741" pos="0.0122109 0.0465829 -0.0240784" quat="0.850651 0.508549 -0.133308 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_2_0_0" size="0.0507406 0.0899741" pos="0.0122109 0.0465829 -0.0240784" quat="0.850651 0.508549 -0.133308 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.969105 0.246648 0" limited="true"/>
        <geom name="limb_geom_3" size="0.084952 0.214046" pos="0.0325285 -0.127808 -0.0659411" quat="0.850651 -0.509489 -0.12967 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.0934472 0.214046" pos="0.0325285 -0.127808 -0.0659411" quat="0.850651 -0.509489 -0.12967 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_3_0" pos="0.0797489 -0.313342 -0.161665">
          <joint name="joint_3_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.830986 -0.556294 0" limited="true"/>
          <geom name="limb_geom_3_0" size="0.0324437 0.240262" pos="-0.049444 -0.0738588 -0.0444405" quat="0.850651 -0.436875 0.292461 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_3_0" size="0.035688 0.240262" pos="-0.049444 -0.0738588 -0.0444405" quat="0.850651 -0.436875 0.292461 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_3_0_0" pos="-0.16899 -0.252435 -0.151889">
            <joint name="joint_3_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.643157 0.765734 0" limited="true"/>
            <geom name="limb_geom_3_0_0" size="0.0461279 0.0885135" pos="0.035875 0.0301322 -0.0234252" quat="0.850651 0.338128 -0.40257 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_3_0_0" size="0.0507406 0.0885135" pos="0.035875 0.0301322 -0.0234252" quat="0.850651 0.338128 -0.40257 0" type="capsule" rgba="0 0 0 0"/>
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
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="319.593"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="319.593"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="319.593"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="319.593"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="361.838"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="361.838"/>
    <general name="motor_2_0" joint="joint_2_0" ctrlrange="-1 1" ctrllimited="true" gear="361.838"/>
    <general name="motor_3_0" joint="joint_3_0" ctrlrange="-1 1" ctrllimited="true" gear="361.838"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="330.645"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="330.645"/>
    <general name="motor_2_0_0" joint="joint_2_0_0" ctrlrange="-1 1" ctrllimited="true" gear="330.645"/>
    <general name="motor_3_0_0" joint="joint_3_0_0" ctrlrange="-1 1" ctrllimited="true" gear="330.645"/>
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
