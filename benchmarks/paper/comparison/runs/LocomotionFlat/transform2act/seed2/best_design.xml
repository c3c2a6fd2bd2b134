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
    <body name="torso" pos="0 0 0.85829">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.628588 -0.777738 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0971951 0.327362" pos="-0.158067 -0.127754 -0.10162" quat="0.850651 -0.330468 0.408881 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.106915 0.327362" pos="-0.158067 -0.127754 -0.10162" quat="0.850651 -0.330468 0.408881 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="-0.38579 -0.311806 -0.248021">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.203401 -0.979096 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0521986 0.34533" pos="-0.174709 -0.0362947 -0.0892196" quat="0.850651 -0.106934 0.514741 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.0574184 0.34533" pos="-0.174709 -0.0362947 -0.0892196" quat="0.850651 -0.106934 0.514741 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="-0.477125 -0.0991196 -0.243656">
            <joint name="joint_0_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.121344 -0.99261 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.0733029 0.130423" pos="-0.0694502 0.00849012 -0.0349836" quat="0.850651 0.0637944 0.521846 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_0_0_0" size="0.0806332 0.130423" pos="-0.0694502 0.00849012 -0.0349836" quat="0.850651 0.0637944 0.521846 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.973759 0.227583 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0800066 0.330899" pos="0.040503 0.1733 -0.0889849" quat="0.850651 0.511935 -0.119648 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.0880073 0.330899" pos="0.040503 0.1733 -0.0889849" quat="0.850651 0.511935 -0.119648 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="0.10786 0.461499 -0.236968">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.259112 -0.965847 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0880169 0.27582" pos="-0.142576 0.0382494 -0.0738085" quat="0.850651 0.136223 0.507776 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.0968186 0.27582" pos="-0.142576 0.0382494 -0.0738085" quat="0.850651 0.136223 0.507776 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="-0.380851 0.102173 -0.197159">
            <joint name="joint_1_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.439282 -0.898349 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.0647874 0.227559" pos="-0.0418197 0.0204494 -0.0232759" quat="0.850651 0.230944 0.47229 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_1_0_0" size="0.0712661 0.227559" pos="-0.0418197 0.0204494 -0.0232759" quat="0.850651 0.230944 0.47229 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.612841 0.790206 0" limited="true"/>
        <geom name="limb_geom_2" size="0.0500701 0.215353" pos="0.0844919 -0.0655274 -0.053462" quat="0.850651 -0.32219 -0.415436 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.0550771 0.215353" pos="0.0844919 -0.0655274 -0.053462" quat="0.850651 -0.32219 -0.415436 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_2_0" pos="0.236699 -0.183571 -0.149771">
          <joint name="joint_2_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.672753 -0.739867 0" limited="true"/>
          <geom name="limb_geom_2_0" size="0.0842632 0.231837" pos="-0.0786219 0.07149 -0.0531325" quat="0.850651 0.353687 0.388971 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_2_0" size="0.0926896 0.231837" pos="-0.0786219 0.07149 -0.0531325" quat="0.850651 0.353687 0.388971 0" type="capsule" rgba="0 0 0 0"/>
        </body>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.61279 0.790246 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0644535 0.333121" pos="0.120756 0.0936395 -0.0764042" quat="0.850651 0.322163 -0.415457 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.0708989 0.333121" pos="0.120756 0.0936395 -0.0764042" quat="0.850651 0.322163 -0.415457 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_3_0" pos="0.356212 0.276222 -0.22538">
          <joint name="joint_3_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.171111 -0.985252 0" limited="true"/>
          <geom name="limb_geom_3_0" size="0.0833348 0.240332" pos="-0.162148 -0.0281607 -0.0822876" quat="0.850651 -0.0899586 0.517977 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_3_0" size="0.0916682 0.240332" pos="-0.162148 -0.0281607 -0.0822876" quat="0.850651 -0.0899586 0.517977 0" type="capsule" rgba="0 0 0 0"/>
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
  </contact>

  <actuator>
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="199.474"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="180.954"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="120.837"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="248.424"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="356.48"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="71.1527"/>
    <general name="motor_2_0" joint="joint_2_0" ctrlrange="-1 1" ctrllimited="true" gear="231.443"/>
    <general name="motor_3_0" joint="joint_3_0" ctrlrange="-1 1" ctrllimited="true" gear="350.711"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="348.153"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="93.1677"/>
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
    <accelerometer site="imu" name="torso_accel"/>
    <gyro site="imu" name="torso_gyro"/>
    <velocimeter site="imu" name="torso_vel"/>
    <subtreeangmom body="torso" name="torso_angmom"/>
  </sensor>
</mujoco>
