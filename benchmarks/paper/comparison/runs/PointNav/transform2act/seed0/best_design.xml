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
    <body name="torso" pos="0 0 0.879231">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.643027 0.765843 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0675267 0.296536" pos="0.111506 -0.0936241 -0.0727995" quat="0.850651 -0.338059 -0.402628 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.0742794 0.296536" pos="0.111506 -0.0936241 -0.0727995" quat="0.850651 -0.338059 -0.402628 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="0.314631 -0.264174 -0.205414">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.1825 0.983206 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.03269 0.265321" pos="0.117311 0.0217749 -0.0596574" quat="0.850651 0.0959457 -0.516902 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.035959 0.265321" pos="0.117311 0.0217749 -0.0596574" quat="0.850651 0.0959457 -0.516902 0" type="capsule" rgba="0 0 0 0"/>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.536259 0.844053 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0423786 0.360032" pos="0.147822 -0.0939166 -0.0875664" quat="0.850651 -0.281928 -0.443745 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.0466164 0.360032" pos="0.147822 -0.0939166 -0.0875664" quat="0.850651 -0.281928 -0.443745 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="0.419626 -0.266604 -0.248578">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.408682 -0.912677 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0480251 0.317087" pos="-0.164585 0.0736986 -0.0901661" quat="0.850651 0.214857 0.479822 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.0528276 0.317087" pos="-0.164585 0.0736986 -0.0901661" quat="0.850651 0.214857 0.479822 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="-0.42343 0.189605 -0.231972">
            <joint name="joint_1_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.0315534 0.999502 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.0730384 0.219932" pos="0.0545465 0.00172198 -0.0272868" quat="0.850651 0.0165886 -0.525469 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_1_0_0" size="0.0803423 0.219932" pos="0.0545465 0.00172198 -0.0272868" quat="0.850651 0.0165886 -0.525469 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.904635 -0.426187 0" limited="true"/>
        <geom name="limb_geom_2" size="0.0922813 0.290517" pos="-0.0791702 0.168049 -0.0928821" quat="0.850651 0.475595 0.22406 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.101509 0.290517" pos="-0.0791702 0.168049 -0.0928821" quat="0.850651 0.475595 0.22406 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_2_0" pos="-0.189913 0.403115 -0.222805">
          <joint name="joint_2_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.447944 -0.894062 0" limited="true"/>
          <geom name="limb_geom_2_0" size="0.0927944 0.282764" pos="-0.10144 0.0508237 -0.0567299" quat="0.850651 0.235498 0.470036 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_2_0" size="0.102074 0.282764" pos="-0.10144 0.0508237 -0.0567299" quat="0.850651 0.235498 0.470036 0" type="capsule" rgba="0 0 0 0"/>
        </body>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.997381 0.0723309 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0576291 0.313262" pos="0.00942369 -0.129945 -0.0651429" quat="0.850651 -0.524354 -0.0380266 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.063392 0.313262" pos="0.00942369 -0.129945 -0.0651429" quat="0.850651 -0.524354 -0.0380266 0" type="capsule" rgba="0 0 0 0"/>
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
  </contact>

  <actuator>
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="127.223"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="385.156"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="255.377"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="373.336"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="240.112"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="270.68"/>
    <general name="motor_2_0" joint="joint_2_0" ctrlrange="-1 1" ctrllimited="true" gear="345.729"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="166.813"/>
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
    <accelerometer site="imu" name="torso_accel"/>
    <gyro site="imu" name="torso_gyro"/>
    <velocimeter site="imu" name="torso_vel"/>
    <subtreeangmom body="torso" name="torso_angmom"/>
  </sensor>
</mujoco>
