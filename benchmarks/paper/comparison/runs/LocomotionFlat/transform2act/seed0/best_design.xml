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
    <body name="torso" pos="0 0 1.00742">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.0113517 -0.999936 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0974024 0.373472" pos="-0.16429 0.00186509 -0.0821502" quat="0.850651 0.00596794 0.525697 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.107143 0.373472" pos="-0.16429 0.00186509 -0.0821502" quat="0.850651 0.00596794 0.525697 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="-0.498312 0.00565705 -0.249172">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.0541392 -0.998533 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0317538 0.348984" pos="-0.187289 -0.0101546 -0.0937819" quat="0.850651 -0.0284627 0.52496 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.0349291 0.348984" pos="-0.187289 -0.0101546 -0.0937819" quat="0.850651 -0.0284627 0.52496 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="-0.498971 -0.0270536 -0.249852">
            <joint name="joint_0_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.923639 -0.383262 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.0587251 0.362134" pos="-0.0672394 0.162043 -0.0877198" quat="0.850651 0.485586 0.201493 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_0_0_0" size="0.0645976 0.362134" pos="-0.0672394 0.162043 -0.0877198" quat="0.850651 0.485586 0.201493 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.885501 0.464638 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0734018 0.283224" pos="0.0933946 -0.17799 -0.100502" quat="0.850651 -0.465535 -0.244275 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.080742 0.283224" pos="0.0933946 -0.17799 -0.100502" quat="0.850651 -0.465535 -0.244275 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="0.211098 -0.402308 -0.227164">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.27558 -0.961278 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0801075 0.214081" pos="-0.0521628 -0.0149541 -0.027132" quat="0.850651 -0.144881 0.505374 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.0881183 0.214081" pos="-0.0521628 -0.0149541 -0.027132" quat="0.850651 -0.144881 0.505374 0" type="capsule" rgba="0 0 0 0"/>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.608491 0.793561 0" limited="true"/>
        <geom name="limb_geom_2" size="0.0375412 0.289715" pos="0.187702 -0.143927 -0.118266" quat="0.850651 -0.319903 -0.4172 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.0412953 0.289715" pos="0.187702 -0.143927 -0.118266" quat="0.850651 -0.319903 -0.4172 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_2_0" pos="0.393337 -0.301605 -0.24783">
          <joint name="joint_2_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.782368 -0.622817 0" limited="true"/>
          <geom name="limb_geom_2_0" size="0.0311278 0.308782" pos="-0.0627059 0.0787697 -0.0503406" quat="0.850651 0.411315 0.327434 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_2_0" size="0.0342406 0.308782" pos="-0.0627059 0.0787697 -0.0503406" quat="0.850651 0.411315 0.327434 0" type="capsule" rgba="0 0 0 0"/>
        </body>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.778672 0.627432 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0308246 0.344984" pos="0.120068 0.149009 -0.0956818" quat="0.850651 0.409372 -0.32986 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.0339071 0.344984" pos="0.120068 0.149009 -0.0956818" quat="0.850651 0.409372 -0.32986 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_3_0" pos="0.31367 0.389279 -0.249963">
          <joint name="joint_3_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.988502 -0.151205 0" limited="true"/>
          <geom name="limb_geom_3_0" size="0.0809803 0.349153" pos="-0.0231672 -0.151456 -0.0766087" quat="0.850651 -0.519686 0.0794931 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_3_0" size="0.0890783 0.349153" pos="-0.0231672 -0.151456 -0.0766087" quat="0.850651 -0.519686 0.0794931 0" type="capsule" rgba="0 0 0 0"/>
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
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="323.41"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="385.389"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="385"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="390.89"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="284.315"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="271.532"/>
    <general name="motor_2_0" joint="joint_2_0" ctrlrange="-1 1" ctrllimited="true" gear="287.139"/>
    <general name="motor_3_0" joint="joint_3_0" ctrlrange="-1 1" ctrllimited="true" gear="375.096"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="372.53"/>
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
