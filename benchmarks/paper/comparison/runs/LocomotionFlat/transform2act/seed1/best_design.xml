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
    <body name="torso" pos="0 0 0.961773">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.248611 0.968603 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0902093 0.34185" pos="0.136943 0.0351493 -0.0706912" quat="0.850651 0.130703 -0.509225 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.0992303 0.34185" pos="0.136943 0.0351493 -0.0706912" quat="0.850651 0.130703 -0.509225 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="0.433104 0.111165 -0.223571">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.190293 -0.981727 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0990386 0.28741" pos="-0.233058 -0.0451749 -0.118698" quat="0.850651 -0.100043 0.516125 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.108942 0.28741" pos="-0.233058 -0.0451749 -0.118698" quat="0.850651 -0.100043 0.516125 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="-0.485428 -0.0940931 -0.247231">
            <joint name="joint_0_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.0939176 -0.99558 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.097816 0.230806" pos="-0.179074 -0.0168929 -0.0899345" quat="0.850651 -0.0493754 0.523407 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_0_0_0" size="0.107598 0.230806" pos="-0.179074 -0.0168929 -0.0899345" quat="0.850651 -0.0493754 0.523407 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.961627 -0.274359 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0391055 0.371627" pos="-0.0452162 -0.158483 -0.0824034" quat="0.850651 -0.505557 0.144239 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.0430161 0.371627" pos="-0.0452162 -0.158483 -0.0824034" quat="0.850651 -0.505557 0.144239 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="-0.136411 -0.478121 -0.2486">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.447534 -0.894267 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0864345 0.339172" pos="-0.168585 0.0843679 -0.0942586" quat="0.850651 0.235282 0.470144 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.0950779 0.339172" pos="-0.168585 0.0843679 -0.0942586" quat="0.850651 0.235282 0.470144 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="-0.439873 0.220134 -0.245941">
            <joint name="joint_1_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.866033 -0.499987 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.0590196 0.15467" pos="-0.0215473 0.0373223 -0.0215479" quat="0.850651 0.455301 0.262859 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_1_0_0" size="0.0649216 0.15467" pos="-0.0215473 0.0373223 -0.0215479" quat="0.850651 0.455301 0.262859 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.785732 0.618567 0" limited="true"/>
        <geom name="limb_geom_2" size="0.0355264 0.302019" pos="0.0883622 0.112242 -0.0714248" quat="0.850651 0.413084 -0.3252 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.039079 0.302019" pos="0.0883622 0.112242 -0.0714248" quat="0.850651 0.413084 -0.3252 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_2_0" pos="0.255458 0.324494 -0.206492">
          <joint name="joint_2_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.230267 -0.973128 0" limited="true"/>
          <geom name="limb_geom_2_0" size="0.0549932 0.35872" pos="-0.151369 -0.0358179 -0.0777747" quat="0.850651 -0.121058 0.511603 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_2_0" size="0.0604925 0.35872" pos="-0.151369 -0.0358179 -0.0777747" quat="0.850651 -0.121058 0.511603 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_2_0_0" pos="-0.463596 -0.109699 -0.238199">
            <joint name="joint_2_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.62532 -0.780368 0" limited="true"/>
            <geom name="limb_geom_2_0_0" size="0.0800866 0.29664" pos="-0.125715 0.100737 -0.0805487" quat="0.850651 0.32875 0.410264 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_2_0_0" size="0.0880953 0.29664" pos="-0.125715 0.100737 -0.0805487" quat="0.850651 0.32875 0.410264 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.121554 -0.992585 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0362497 0.315829" pos="-0.15614 0.0191211 -0.078653" quat="0.850651 0.0639045 0.521833 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.0398747 0.315829" pos="-0.15614 0.0191211 -0.078653" quat="0.850651 0.0639045 0.521833 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_3_0" pos="-0.436531 0.0534583 -0.219896">
          <joint name="joint_3_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.705939 -0.708273 0" limited="true"/>
          <geom name="limb_geom_3_0" size="0.040155 0.250098" pos="-0.150319 -0.149824 -0.106117" quat="0.850651 -0.371134 0.372361 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_3_0" size="0.0441705 0.250098" pos="-0.150319 -0.149824 -0.106117" quat="0.850651 -0.371134 0.372361 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_3_0_0" pos="-0.308756 -0.307738 -0.217964">
            <joint name="joint_3_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.530587 0.84763 0" limited="true"/>
            <geom name="limb_geom_3_0_0" size="0.047715 0.175003" pos="0.0600732 0.0376038 -0.035436" quat="0.850651 0.278946 -0.445626 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_3_0_0" size="0.0524865 0.175003" pos="0.0600732 0.0376038 -0.035436" quat="0.850651 0.278946 -0.445626 0" type="capsule" rgba="0 0 0 0"/>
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
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="297.989"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="375.15"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="294.656"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="351.432"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="345.654"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="380.725"/>
    <general name="motor_2_0" joint="joint_2_0" ctrlrange="-1 1" ctrllimited="true" gear="357.581"/>
    <general name="motor_3_0" joint="joint_3_0" ctrlrange="-1 1" ctrllimited="true" gear="398.222"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="223.134"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="367.673"/>
    <general name="motor_2_0_0" joint="joint_2_0_0" ctrlrange="-1 1" ctrllimited="true" gear="159.569"/>
    <general name="motor_3_0_0" joint="joint_3_0_0" ctrlrange="-1 1" ctrllimited="true" gear="137.377"/>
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
