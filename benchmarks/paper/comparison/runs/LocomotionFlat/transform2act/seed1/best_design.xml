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
    <body name="torso" pos="0 0 1.027">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.134184 0.990956 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0946553 0.335957" pos="0.197483 -0.0267409 -0.0996427" quat="0.850651 -0.0705446 -0.520977 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.104121 0.335957" pos="0.197483 -0.0267409 -0.0996427" quat="0.850651 -0.0705446 -0.520977 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="0.495255 -0.0670617 -0.249887">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.202819 -0.979216 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0999136 0.295503" pos="-0.22992 0.0476219 -0.1174" quat="0.850651 0.106628 0.514804 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.109905 0.295503" pos="-0.22992 0.0476219 -0.1174" quat="0.850651 0.106628 0.514804 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="-0.488733 0.101228 -0.249553">
            <joint name="joint_0_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.25427 -0.967133 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.0684486 0.370004" pos="-0.163312 -0.0429366 -0.0844309" quat="0.850651 -0.133678 0.508452 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_0_0_0" size="0.0752935 0.370004" pos="-0.163312 -0.0429366 -0.0844309" quat="0.850651 -0.133678 0.508452 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.986712 0.162476 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0309009 0.375393" pos="0.0261336 -0.158708 -0.0804228" quat="0.850651 -0.518745 -0.0854189 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.033991 0.375393" pos="0.0261336 -0.158708 -0.0804228" quat="0.850651 -0.518745 -0.0854189 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="0.0806869 -0.490008 -0.248303">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.544397 -0.838828 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0405278 0.373821" pos="-0.138512 0.0898943 -0.0825631" quat="0.850651 0.286207 0.440998 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.0445805 0.373821" pos="-0.138512 0.0898943 -0.0825631" quat="0.850651 0.286207 0.440998 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="-0.418979 0.271917 -0.249741">
            <joint name="joint_1_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.0569842 -0.998375 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.0877586 0.322356" pos="-0.193746 0.0110584 -0.0970307" quat="0.850651 0.0299584 0.524877 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_1_0_0" size="0.0965345 0.322356" pos="-0.193746 0.0110584 -0.0970307" quat="0.850651 0.0299584 0.524877 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.61524 0.78834 0" limited="true"/>
        <geom name="limb_geom_2" size="0.0379639 0.316033" pos="0.170776 0.133278 -0.108314" quat="0.850651 0.323451 -0.414455 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.0417603 0.316033" pos="0.170776 0.133278 -0.108314" quat="0.850651 0.323451 -0.414455 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_2_0" pos="0.393615 0.307187 -0.249648">
          <joint name="joint_2_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.582599 -0.81276 0" limited="true"/>
          <geom name="limb_geom_2_0" size="0.0454942 0.362965" pos="-0.139536 -0.100022 -0.085841" quat="0.850651 -0.30629 0.427293 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_2_0" size="0.0500437 0.362965" pos="-0.139536 -0.100022 -0.085841" quat="0.850651 -0.30629 0.427293 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_2_0_0" pos="-0.403395 -0.28916 -0.248164">
            <joint name="joint_2_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.109108 -0.99403 0" limited="true"/>
            <geom name="limb_geom_2_0_0" size="0.0632382 0.306547" pos="-0.22285 -0.0244608 -0.112094" quat="0.850651 -0.0573617 0.522592 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_2_0_0" size="0.069562 0.306547" pos="-0.22285 -0.0244608 -0.112094" quat="0.850651 -0.0573617 0.522592 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.205457 -0.978666 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0348104 0.370712" pos="-0.154938 0.0325271 -0.0791579" quat="0.850651 0.108015 0.514515 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.0382914 0.370712" pos="-0.154938 0.0325271 -0.0791579" quat="0.850651 0.108015 0.514515 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_3_0" pos="-0.479439 0.100652 -0.244945">
          <joint name="joint_3_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.977499 -0.210941 0" limited="true"/>
          <geom name="limb_geom_3_0" size="0.0361459 0.307269" pos="-0.0470229 -0.217904 -0.11146" quat="0.850651 -0.513902 0.110898 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_3_0" size="0.0397605 0.307269" pos="-0.0470229 -0.217904 -0.11146" quat="0.850651 -0.513902 0.110898 0" type="capsule" rgba="0 0 0 0"/>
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
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="366.668"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="160.5"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="292.083"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="363.054"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="398.393"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="388.454"/>
    <general name="motor_2_0" joint="joint_2_0" ctrlrange="-1 1" ctrllimited="true" gear="320.355"/>
    <general name="motor_3_0" joint="joint_3_0" ctrlrange="-1 1" ctrllimited="true" gear="319.629"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="194.417"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="340.514"/>
    <general name="motor_2_0_0" joint="joint_2_0_0" ctrlrange="-1 1" ctrllimited="true" gear="140.724"/>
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
