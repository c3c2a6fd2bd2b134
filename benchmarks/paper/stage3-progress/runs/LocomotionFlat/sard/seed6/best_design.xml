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
    <body name="torso" pos="0 0 1.03821">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.958125 -0.286349 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0998946 0.343626" pos="-0.0520446 0.174141 -0.0908761" quat="0.850651 0.503716 0.150543 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.109884 0.343626" pos="-0.0520446 0.174141 -0.0908761" quat="0.850651 0.503716 0.150543 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="-0.140054 0.46862 -0.24455">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.0898212 -0.995958 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0464913 0.349247" pos="-0.180736 0.0162998 -0.0907348" quat="0.850651 0.0472218 0.523606 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.0511404 0.349247" pos="-0.180736 0.0162998 -0.0907348" quat="0.850651 0.0472218 0.523606 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="-0.491849 0.0443578 -0.246923">
            <joint name="joint_0_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.670709 -0.74172 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.0782007 0.263537" pos="-0.158618 0.143433 -0.106926" quat="0.850651 0.352613 0.389945 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_0_0_0" size="0.0860208 0.263537" pos="-0.158618 0.143433 -0.106926" quat="0.850651 0.352613 0.389945 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.0435196 0.999053 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0716178 0.281196" pos="0.247638 -0.0107873 -0.123936" quat="0.850651 -0.0228796 -0.525233 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.0787796 0.281196" pos="0.247638 -0.0107873 -0.123936" quat="0.850651 -0.0228796 -0.525233 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="0.498909 -0.0217329 -0.249691">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.461245 -0.887273 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.09876 0.363121" pos="-0.148327 0.0771075 -0.0835862" quat="0.850651 0.242491 0.466467 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.108636 0.363121" pos="-0.148327 0.0771075 -0.0835862" quat="0.850651 0.242491 0.466467 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="-0.4365 0.226913 -0.245979">
            <joint name="joint_1_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.764446 -0.644688 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.0488376 0.305566" pos="-0.142666 0.169168 -0.110647" quat="0.850651 0.401893 0.338932 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_1_0_0" size="0.0537213 0.305566" pos="-0.142666 0.169168 -0.110647" quat="0.850651 0.401893 0.338932 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.0121258 0.999926 0" limited="true"/>
        <geom name="limb_geom_2" size="0.0992436 0.280558" pos="0.247101 0.00299651 -0.12356" quat="0.850651 0.00637489 -0.525692 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.109168 0.280558" pos="0.247101 0.00299651 -0.12356" quat="0.850651 0.00637489 -0.525692 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_2_0" pos="0.498021 0.00603933 -0.249029">
          <joint name="joint_2_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.0440499 -0.999029 0" limited="true"/>
          <geom name="limb_geom_2_0" size="0.0846815 0.340905" pos="-0.185634 -0.00818511 -0.0929073" quat="0.850651 -0.0231584 0.525221 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_2_0" size="0.0931497 0.340905" pos="-0.185634 -0.00818511 -0.0929073" quat="0.850651 -0.0231584 0.525221 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_2_0_0" pos="-0.490253 -0.0216166 -0.245365">
            <joint name="joint_2_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.00519594 -0.999987 0" limited="true"/>
            <geom name="limb_geom_2_0_0" size="0.0940009 0.368863" pos="-0.16971 0.000881812 -0.084856" quat="0.850651 0.00273166 0.525724 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_2_0_0" size="0.103401 0.368863" pos="-0.16971 0.000881812 -0.084856" quat="0.850651 0.00273166 0.525724 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.81257 0.582864 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0716178 0.280877" pos="0.14431 -0.201182 -0.123794" quat="0.850651 -0.427193 -0.30643 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.0787796 0.280877" pos="0.14431 -0.201182 -0.123794" quat="0.850651 -0.427193 -0.30643 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_3_0" pos="0.290739 -0.405319 -0.249405">
          <joint name="joint_3_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.146296 -0.989241 0" limited="true"/>
          <geom name="limb_geom_3_0" size="0.09876 0.267122" pos="-0.0804334 0.0118951 -0.0406541" quat="0.850651 0.0769124 0.520075 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_3_0" size="0.108636 0.267122" pos="-0.0804334 0.0118951 -0.0406541" quat="0.850651 0.0769124 0.520075 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_3_0_0" pos="-0.316784 0.0468483 -0.160114">
            <joint name="joint_3_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.871418 -0.490542 0" limited="true"/>
            <geom name="limb_geom_3_0_0" size="0.0488376 0.301121" pos="-0.106604 -0.189376 -0.108659" quat="0.850651 -0.458131 0.257893 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_3_0_0" size="0.0537213 0.301121" pos="-0.106604 -0.189376 -0.108659" quat="0.850651 -0.458131 0.257893 0" type="capsule" rgba="0 0 0 0"/>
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
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="152.891"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="43.1957"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="382.245"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="43.1957"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="329.976"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="360.246"/>
    <general name="motor_2_0" joint="joint_2_0" ctrlrange="-1 1" ctrllimited="true" gear="382.329"/>
    <general name="motor_3_0" joint="joint_3_0" ctrlrange="-1 1" ctrllimited="true" gear="360.246"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="134.368"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="48.9678"/>
    <general name="motor_2_0_0" joint="joint_2_0_0" ctrlrange="-1 1" ctrllimited="true" gear="223.792"/>
    <general name="motor_3_0_0" joint="joint_3_0_0" ctrlrange="-1 1" ctrllimited="true" gear="48.9678"/>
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
