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
    <body name="torso" pos="0 0 1.00634">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.0563034 0.998414 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0877174 0.283225" pos="0.246206 0.0138842 -0.123298" quat="0.850651 0.0296005 -0.524897 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.0964892 0.283225" pos="0.246206 0.0138842 -0.123298" quat="0.850651 0.0296005 -0.524897 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="0.499127 0.0281472 -0.24996">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.0111125 -0.999938 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0991831 0.310517" pos="-0.221795 0.00246485 -0.110904" quat="0.850651 0.0058422 0.525699 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.109101 0.310517" pos="-0.221795 0.00246485 -0.110904" quat="0.850651 0.0058422 0.525699 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="-0.499512 0.00555118 -0.249771">
            <joint name="joint_0_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.0834694 -0.99651 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.0488699 0.370207" pos="-0.167738 0.01405 -0.0841626" quat="0.850651 0.0438825 0.523896 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_0_0_0" size="0.0537568 0.370207" pos="-0.167738 0.01405 -0.0841626" quat="0.850651 0.0438825 0.523896 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.924288 0.381695 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0421569 0.356818" pos="0.0684402 -0.16573 -0.0896529" quat="0.850651 -0.485927 -0.200669 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.0463726 0.356818" pos="0.0684402 -0.16573 -0.0896529" quat="0.850651 -0.485927 -0.200669 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="0.190258 -0.460715 -0.249227">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.656439 -0.754379 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0546014 0.363936" pos="-0.12987 0.113009 -0.0860777" quat="0.850651 0.34511 0.396601 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.0600615 0.363936" pos="-0.12987 0.113009 -0.0860777" quat="0.850651 0.34511 0.396601 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="-0.375432 0.32669 -0.248835">
            <joint name="joint_1_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.181436 -0.983403 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.0433861 0.332556" pos="-0.186234 0.0343598 -0.0946886" quat="0.850651 0.0953865 0.517005 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_1_0_0" size="0.0477247 0.332556" pos="-0.186234 0.0343598 -0.0946886" quat="0.850651 0.0953865 0.517005 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.804128 0.594457 0" limited="true"/>
        <geom name="limb_geom_2" size="0.0314195 0.345807" pos="0.112271 0.15187 -0.0944314" quat="0.850651 0.422755 -0.312524 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.0345614 0.345807" pos="0.112271 0.15187 -0.0944314" quat="0.850651 0.422755 -0.312524 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_2_0" pos="0.296136 0.400586 -0.249081">
          <joint name="joint_2_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.543435 -0.839451 0" limited="true"/>
          <geom name="limb_geom_2_0" size="0.0712597 0.370816" pos="-0.13831 -0.0895379 -0.0823814" quat="0.850651 -0.285701 0.441325 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_2_0" size="0.0783857 0.370816" pos="-0.13831 -0.0895379 -0.0823814" quat="0.850651 -0.285701 0.441325 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_2_0_0" pos="-0.416729 -0.269778 -0.248215">
            <joint name="joint_2_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.0701036 -0.99754 0" limited="true"/>
            <geom name="limb_geom_2_0_0" size="0.0591482 0.334935" pos="-0.199727 -0.0140361 -0.10011" quat="0.850651 -0.0368556 0.524438 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_2_0_0" size="0.0650631 0.334935" pos="-0.199727 -0.0140361 -0.10011" quat="0.850651 -0.0368556 0.524438 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.426982 -0.90426 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0486799 0.359052" pos="-0.147943 -0.0698574 -0.0818036" quat="0.850651 -0.224478 0.475398 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.0535479 0.359052" pos="-0.147943 -0.0698574 -0.0818036" quat="0.850651 -0.224478 0.475398 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_3_0" pos="-0.438342 -0.206981 -0.242376">
          <joint name="joint_3_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.891808 -0.452415 0" limited="true"/>
          <geom name="limb_geom_3_0" size="0.0703258 0.268644" pos="-0.102464 -0.201979 -0.113242" quat="0.850651 -0.468851 0.237849 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_3_0" size="0.0773584 0.268644" pos="-0.102464 -0.201979 -0.113242" quat="0.850651 -0.468851 0.237849 0" type="capsule" rgba="0 0 0 0"/>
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
  </contact>

  <actuator>
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="256.215"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="64.4531"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="388.64"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="247.752"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="392.994"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="389.596"/>
    <general name="motor_2_0" joint="joint_2_0" ctrlrange="-1 1" ctrllimited="true" gear="369.477"/>
    <general name="motor_3_0" joint="joint_3_0" ctrlrange="-1 1" ctrllimited="true" gear="318.264"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="103.085"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="362.857"/>
    <general name="motor_2_0_0" joint="joint_2_0_0" ctrlrange="-1 1" ctrllimited="true" gear="44.54"/>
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
    <accelerometer site="imu" name="torso_accel"/>
    <gyro site="imu" name="torso_gyro"/>
    <velocimeter site="imu" name="torso_vel"/>
    <subtreeangmom body="torso" name="torso_angmom"/>
  </sensor>
</mujoco>
