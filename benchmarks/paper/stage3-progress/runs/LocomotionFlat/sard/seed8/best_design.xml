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
    <body name="torso" pos="0 0 1.02823">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.099713 0.995016 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0913124 0.28915" pos="0.239026 -0.0239533 -0.120111" quat="0.850651 -0.0524222 -0.523111 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.100444 0.28915" pos="0.239026 -0.0239533 -0.120111" quat="0.850651 -0.0524222 -0.523111 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="0.496361 -0.0497415 -0.249423">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.138489 -0.990364 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0999266 0.27552" pos="-0.192978 0.0269854 -0.0974279" quat="0.850651 0.0728081 0.520665 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.109919 0.27552" pos="-0.192978 0.0269854 -0.0974279" quat="0.850651 0.0728081 0.520665 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="-0.437036 0.0611137 -0.220644">
            <joint name="joint_0_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.967829 -0.251608 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.0984165 0.358629" pos="-0.0439881 0.169204 -0.0874139" quat="0.850651 0.508818 0.132278 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_0_0_0" size="0.108258 0.358629" pos="-0.0439881 0.169204 -0.0874139" quat="0.850651 0.508818 0.132278 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.790811 0.61206 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0416632 0.326261" pos="0.127289 -0.164464 -0.103984" quat="0.850651 -0.415754 -0.321779 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.0458295 0.326261" pos="0.127289 -0.164464 -0.103984" quat="0.850651 -0.415754 -0.321779 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="0.305899 -0.395236 -0.249893">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.396194 -0.918167 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0407151 0.376854" pos="-0.149 -0.0642942 -0.0811399" quat="0.850651 -0.208291 0.482709 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.0447866 0.376854" pos="-0.149 -0.0642942 -0.0811399" quat="0.850651 -0.208291 0.482709 0" type="capsule" rgba="0 0 0 0"/>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.0947023 0.995506 0" limited="true"/>
        <geom name="limb_geom_2" size="0.0799223 0.299131" pos="0.22915 -0.0217991 -0.115092" quat="0.850651 -0.049788 -0.523368 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.0879145 0.299131" pos="0.22915 -0.0217991 -0.115092" quat="0.850651 -0.049788 -0.523368 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_2_0" pos="0.495499 -0.0471368 -0.248868">
          <joint name="joint_2_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.104252 -0.994551 0" limited="true"/>
          <geom name="limb_geom_2_0" size="0.0839536 0.358224" pos="-0.177978 -0.0186562 -0.0894765" quat="0.850651 -0.0548086 0.522866 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_2_0" size="0.0923489 0.358224" pos="-0.177978 -0.0186562 -0.0894765" quat="0.850651 -0.0548086 0.522866 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_2_0_0" pos="-0.496637 -0.0520592 -0.249679">
            <joint name="joint_2_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.162616 -0.986689 0" limited="true"/>
            <geom name="limb_geom_2_0_0" size="0.0812066 0.366757" pos="-0.166674 -0.0274696 -0.0844615" quat="0.850651 -0.0854924 0.518733 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_2_0_0" size="0.0893273 0.366757" pos="-0.166674 -0.0274696 -0.0844615" quat="0.850651 -0.0854924 0.518733 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.947014 -0.321193 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0481596 0.347213" pos="-0.0599223 -0.176676 -0.0932808" quat="0.850651 -0.497875 0.168861 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.0529756 0.347213" pos="-0.0599223 -0.176676 -0.0932808" quat="0.850651 -0.497875 0.168861 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_3_0" pos="-0.159671 -0.470778 -0.248559">
          <joint name="joint_3_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.800262 -0.59965 0" limited="true"/>
          <geom name="limb_geom_3_0" size="0.0333992 0.359824" pos="-0.102684 0.137037 -0.0856201" quat="0.850651 0.420723 0.315255 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_3_0" size="0.0367391 0.359824" pos="-0.102684 0.137037 -0.0856201" quat="0.850651 0.420723 0.315255 0" type="capsule" rgba="0 0 0 0"/>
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
    <exclude body1="limb_2_0" body2="limb_2_0_0"/>
  </contact>

  <actuator>
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="56.6687"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="194.656"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="396.801"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="49.2553"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="376.818"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="312.143"/>
    <general name="motor_2_0" joint="joint_2_0" ctrlrange="-1 1" ctrllimited="true" gear="387.112"/>
    <general name="motor_3_0" joint="joint_3_0" ctrlrange="-1 1" ctrllimited="true" gear="247.884"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="399.117"/>
    <general name="motor_2_0_0" joint="joint_2_0_0" ctrlrange="-1 1" ctrllimited="true" gear="114.216"/>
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
    <touch site="touch_site_2_0_0" name="touch_2_0_0"/>
    <accelerometer site="imu" name="torso_accel"/>
    <gyro site="imu" name="torso_gyro"/>
    <velocimeter site="imu" name="torso_vel"/>
    <subtreeangmom body="torso" name="torso_angmom"/>
  </sensor>
</mujoco>
