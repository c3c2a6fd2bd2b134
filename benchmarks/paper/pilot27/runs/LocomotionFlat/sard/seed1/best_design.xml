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
    <body name="torso" pos="0 0 1.03113">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.489963 -0.871743 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0365268 0.37367" pos="-0.140924 -0.0792066 -0.0808291" quat="0.850651 -0.257589 0.458303 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.0401795 0.37367" pos="-0.140924 -0.0792066 -0.0808291" quat="0.850651 -0.257589 0.458303 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="-0.432279 -0.242962 -0.247939">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.115518 -0.993305 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0357301 0.334495" pos="-0.135169 -0.0157197 -0.0680399" quat="0.850651 -0.0607316 0.522212 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.0393031 0.334495" pos="-0.135169 -0.0157197 -0.0680399" quat="0.850651 -0.0607316 0.522212 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="-0.432348 -0.0502807 -0.217631">
            <joint name="joint_0_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.271012 -0.962576 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.0331626 0.318816" pos="-0.1327 -0.0373617 -0.0689298" quat="0.850651 -0.14248 0.506056 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_0_0_0" size="0.0364789 0.318816" pos="-0.1327 -0.0373617 -0.0689298" quat="0.850651 -0.14248 0.506056 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.970503 -0.241087 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0422467 0.324067" pos="-0.0501105 0.201721 -0.103926" quat="0.850651 0.510224 0.126747 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.0464713 0.324067" pos="-0.0501105 0.201721 -0.103926" quat="0.850651 0.510224 0.126747 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="-0.119991 0.483026 -0.248853">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.808713 -0.588204 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0302849 0.357807" pos="-0.103865 0.142802 -0.0882896" quat="0.850651 0.425165 0.309237 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.0333134 0.357807" pos="-0.103865 0.142802 -0.0882896" quat="0.850651 0.425165 0.309237 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="-0.292109 0.401616 -0.248306">
            <joint name="joint_1_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.176915 -0.984226 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.057642 0.299147" pos="-0.201498 0.0362193 -0.102364" quat="0.850651 0.0930096 0.517438 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_1_0_0" size="0.0634062 0.299147" pos="-0.201498 0.0362193 -0.102364" quat="0.850651 0.0930096 0.517438 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.502178 0.864764 0" limited="true"/>
        <geom name="limb_geom_2" size="0.0305447 0.336078" pos="0.172318 0.100067 -0.0996331" quat="0.850651 0.264011 -0.454634 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.0335991 0.336078" pos="0.172318 0.100067 -0.0996331" quat="0.850651 0.264011 -0.454634 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_2_0" pos="0.432264 0.25102 -0.249932">
          <joint name="joint_2_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.0633586 -0.997991 0" limited="true"/>
          <geom name="limb_geom_2_0" size="0.0854019 0.367399" pos="-0.169517 -0.010762 -0.0849289" quat="0.850651 -0.0333096 0.524675 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_2_0" size="0.093942 0.367399" pos="-0.169517 -0.010762 -0.0849289" quat="0.850651 -0.0333096 0.524675 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_2_0_0" pos="-0.497468 -0.0315823 -0.249235">
            <joint name="joint_2_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.0185388 -0.999828 0" limited="true"/>
            <geom name="limb_geom_2_0_0" size="0.0821486 0.375359" pos="-0.163863 -0.00303834 -0.0819456" quat="0.850651 -0.00974642 0.525641 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_2_0_0" size="0.0903634 0.375359" pos="-0.163863 -0.00303834 -0.0819456" quat="0.850651 -0.00974642 0.525641 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.549878 0.835245 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0678813 0.281555" pos="0.205634 -0.135378 -0.123098" quat="0.850651 -0.289088 -0.439114 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.0746694 0.281555" pos="0.205634 -0.135378 -0.123098" quat="0.850651 -0.289088 -0.439114 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_3_0" pos="0.415975 -0.273854 -0.249013">
          <joint name="joint_3_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.977673 0.210131 0" limited="true"/>
          <geom name="limb_geom_3_0" size="0.0996593 0.361343" pos="0.0307983 -0.143295 -0.0732835" quat="0.850651 -0.513993 -0.110473 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_3_0" size="0.109625 0.361343" pos="0.0307983 -0.143295 -0.0732835" quat="0.850651 -0.513993 -0.110473 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_3_0_0" pos="0.0987118 -0.459274 -0.234881">
            <joint name="joint_3_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.981166 -0.193168 0" limited="true"/>
            <geom name="limb_geom_3_0_0" size="0.0578137 0.328155" pos="-0.0379686 -0.192855 -0.0982788" quat="0.850651 -0.515829 0.101554 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_3_0_0" size="0.0635951 0.328155" pos="-0.0379686 -0.192855 -0.0982788" quat="0.850651 -0.515829 0.101554 0" type="capsule" rgba="0 0 0 0"/>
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
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="205.663"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="344.525"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="369.759"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="135.168"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="319.182"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="96.2929"/>
    <general name="motor_2_0" joint="joint_2_0" ctrlrange="-1 1" ctrllimited="true" gear="391.58"/>
    <general name="motor_3_0" joint="joint_3_0" ctrlrange="-1 1" ctrllimited="true" gear="386.496"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="61.5419"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="235.858"/>
    <general name="motor_2_0_0" joint="joint_2_0_0" ctrlrange="-1 1" ctrllimited="true" gear="382.136"/>
    <general name="motor_3_0_0" joint="joint_3_0_0" ctrlrange="-1 1" ctrllimited="true" gear="151.902"/>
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
