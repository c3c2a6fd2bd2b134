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
    <body name="torso" pos="0 0 0.830761">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.834668 -0.550753 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0412683 0.164085" pos="-0.0244116 -0.036996 -0.0221621" quat="0.850651 -0.438811 0.289548 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.0453951 0.164085" pos="-0.0244116 -0.036996 -0.0221621" quat="0.850651 -0.438811 0.289548 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="-0.105241 -0.159494 -0.0955432">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.236133 -0.971721 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0918496 0.292924" pos="-0.226322 0.0549976 -0.116454" quat="0.850651 0.124143 0.510864 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.101035 0.292924" pos="-0.226322 0.0549976 -0.116454" quat="0.850651 0.124143 0.510864 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="-0.480912 0.116864 -0.247454">
            <joint name="joint_0_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.019462 -0.999811 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.0749272 0.301532" pos="-0.107618 -0.00209485 -0.0538191" quat="0.850651 -0.0102318 0.525632 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_0_0_0" size="0.0824199 0.301532" pos="-0.107618 -0.00209485 -0.0538191" quat="0.850651 -0.0102318 0.525632 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.375219 -0.926936 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0874052 0.242752" pos="-0.160533 -0.0649828 -0.0865931" quat="0.850651 -0.197264 0.487319 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.0961458 0.242752" pos="-0.160533 -0.0649828 -0.0865931" quat="0.850651 -0.197264 0.487319 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="-0.361793 -0.146452 -0.195155">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.490332 -0.871536 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0442559 0.255609" pos="-0.14296 0.0804304 -0.0820162" quat="0.850651 0.257783 0.458193 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.0486815 0.255609" pos="-0.14296 0.0804304 -0.0820162" quat="0.850651 0.257783 0.458193 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="-0.342214 0.192532 -0.196328">
            <joint name="joint_1_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.136426 -0.99065 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.0422241 0.24228" pos="-0.175748 -0.0242029 -0.0887032" quat="0.850651 -0.0717236 0.520816 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_1_0_0" size="0.0464465 0.24228" pos="-0.175748 -0.0242029 -0.0887032" quat="0.850651 -0.0717236 0.520816 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.753615 0.657316 0" limited="true"/>
        <geom name="limb_geom_2" size="0.0806203 0.224956" pos="0.0931598 0.106808 -0.0708637" quat="0.850651 0.396199 -0.345572 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.0886823 0.224956" pos="0.0931598 0.106808 -0.0708637" quat="0.850651 0.396199 -0.345572 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_2_0" pos="0.225416 0.25844 -0.171467">
          <joint name="joint_2_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.0774729 -0.996994 0" limited="true"/>
          <geom name="limb_geom_2_0" size="0.0386616 0.340499" pos="-0.148583 0.0115459 -0.0745157" quat="0.850651 0.0407299 0.524151 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_2_0" size="0.0425278 0.340499" pos="-0.148583 0.0115459 -0.0745157" quat="0.850651 0.0407299 0.524151 0" type="capsule" rgba="0 0 0 0"/>
        </body>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.0705038 -0.997512 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0640786 0.338161" pos="-0.161938 0.0114458 -0.0811712" quat="0.850651 0.037066 0.524423 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.0704865 0.338161" pos="-0.161938 0.0114458 -0.0811712" quat="0.850651 0.037066 0.524423 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_3_0" pos="-0.463646 0.0327704 -0.232401">
          <joint name="joint_3_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.146596 -0.989196 0" limited="true"/>
          <geom name="limb_geom_3_0" size="0.0379968 0.283531" pos="-0.177386 0.0262881 -0.0896615" quat="0.850651 0.0770701 0.520051 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_3_0" size="0.0417965 0.283531" pos="-0.177386 0.0262881 -0.0896615" quat="0.850651 0.0770701 0.520051 0" type="capsule" rgba="0 0 0 0"/>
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
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="222.607"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="298.059"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="337.135"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="194.401"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="232.295"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="210.377"/>
    <general name="motor_2_0" joint="joint_2_0" ctrlrange="-1 1" ctrllimited="true" gear="112.5"/>
    <general name="motor_3_0" joint="joint_3_0" ctrlrange="-1 1" ctrllimited="true" gear="284.704"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="189.573"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="344.117"/>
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
