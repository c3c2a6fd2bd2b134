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
    <body name="torso" pos="0 0 1.04759">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.735582 -0.677435 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0996328 0.31533" pos="-0.14173 -0.153895 -0.104608" quat="0.850651 -0.386719 0.356149 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.109596 0.31533" pos="-0.14173 -0.153895 -0.104608" quat="0.850651 -0.386719 0.356149 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="-0.332794 -0.361359 -0.245628">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.567127 -0.82363 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0404027 0.296715" pos="-0.192932 -0.132847 -0.117123" quat="0.850651 -0.298156 0.433008 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.044443 0.296715" pos="-0.192932 -0.132847 -0.117123" quat="0.850651 -0.298156 0.433008 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="-0.411515 -0.283357 -0.249818">
            <joint name="joint_0_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.278527 -0.960428 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.033703 0.344428" pos="-0.175465 0.0508852 -0.0913471" quat="0.850651 0.14643 0.504927 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_0_0_0" size="0.0370733 0.344428" pos="-0.175465 0.0508852 -0.0913471" quat="0.850651 0.14643 0.504927 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.378358 0.925659 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0955945 0.339101" pos="0.179567 0.0733973 -0.0969944" quat="0.850651 0.198915 -0.486648 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.105154 0.339101" pos="0.179567 0.0733973 -0.0969944" quat="0.850651 0.198915 -0.486648 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="0.460321 0.188154 -0.248645">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.972305 -0.233716 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0854536 0.369478" pos="-0.039538 0.164486 -0.0845856" quat="0.850651 0.511171 0.122872 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.0939989 0.369478" pos="-0.039538 0.164486 -0.0845856" quat="0.850651 0.511171 0.122872 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="-0.116775 0.485805 -0.249821">
            <joint name="joint_1_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.160957 -0.986961 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.099411 0.367504" pos="-0.168495 0.0274786 -0.0853603" quat="0.850651 0.0846199 0.518876 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_1_0_0" size="0.109352 0.367504" pos="-0.168495 0.0274786 -0.0853603" quat="0.850651 0.0846199 0.518876 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.315391 0.948962 0" limited="true"/>
        <geom name="limb_geom_2" size="0.0890416 0.353514" pos="0.163998 -0.0545054 -0.0864092" quat="0.850651 -0.165811 -0.498899 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.0979457 0.353514" pos="0.163998 -0.0545054 -0.0864092" quat="0.850651 -0.165811 -0.498899 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_2_0" pos="0.464053 -0.15423 -0.244506">
          <joint name="joint_2_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.873662 -0.486533 0" limited="true"/>
          <geom name="limb_geom_2_0" size="0.0303605 0.178779" pos="-0.0258443 0.0464083 -0.0265596" quat="0.850651 0.459311 0.255786 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_2_0" size="0.0333965 0.178779" pos="-0.0258443 0.0464083 -0.0265596" quat="0.850651 0.459311 0.255786 0" type="capsule" rgba="0 0 0 0"/>
        </body>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.72444 0.689338 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0895456 0.369747" pos="0.115944 0.121848 -0.084098" quat="0.850651 0.380861 -0.362406 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.0985001 0.369747" pos="0.115944 0.121848 -0.084098" quat="0.850651 0.380861 -0.362406 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_3_0" pos="0.343916 0.361429 -0.249454">
          <joint name="joint_3_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.257107 -0.966383 0" limited="true"/>
          <geom name="limb_geom_3_0" size="0.0847762 0.294046" pos="-0.222618 -0.0592277 -0.115181" quat="0.850651 -0.135169 0.508058 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_3_0" size="0.0932538 0.294046" pos="-0.222618 -0.0592277 -0.115181" quat="0.850651 -0.135169 0.508058 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_3_0_0" pos="-0.47678 -0.126848 -0.246683">
            <joint name="joint_3_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.341443 -0.939902 0" limited="true"/>
            <geom name="limb_geom_3_0_0" size="0.0789295 0.246241" pos="-0.177727 0.0645637 -0.0945453" quat="0.850651 0.179507 0.494136 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_3_0_0" size="0.0868225 0.246241" pos="-0.177727 0.0645637 -0.0945453" quat="0.850651 0.179507 0.494136 0" type="capsule" rgba="0 0 0 0"/>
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
    <exclude body1="limb_3_0" body2="limb_3_0_0"/>
  </contact>

  <actuator>
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="314.342"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="204.019"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="53.4911"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="399.672"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="392.115"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="169.162"/>
    <general name="motor_2_0" joint="joint_2_0" ctrlrange="-1 1" ctrllimited="true" gear="361.911"/>
    <general name="motor_3_0" joint="joint_3_0" ctrlrange="-1 1" ctrllimited="true" gear="294.522"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="377.818"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="40.3144"/>
    <general name="motor_3_0_0" joint="joint_3_0_0" ctrlrange="-1 1" ctrllimited="true" gear="316.804"/>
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
    <touch site="touch_site_3_0_0" name="touch_3_0_0"/>
    <accelerometer site="imu" name="torso_accel"/>
    <gyro site="imu" name="torso_gyro"/>
    <velocimeter site="imu" name="torso_vel"/>
    <subtreeangmom body="torso" name="torso_angmom"/>
  </sensor>
</mujoco>
