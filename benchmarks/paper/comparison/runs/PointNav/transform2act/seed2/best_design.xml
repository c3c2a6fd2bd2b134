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
    <body name="torso" pos="0 0 0.675378">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.999086 0.0427369 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0903237 0.165679" pos="0.00240784 0.0562896 -0.0281705" quat="0.850651 0.525251 -0.0224681 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.099356 0.165679" pos="0.00240784 0.0562896 -0.0281705" quat="0.850651 0.525251 -0.0224681 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="0.00874094 0.204342 -0.102265">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.849285 0.527934 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0888925 0.174235" pos="0.0502262 -0.0807987 -0.0475687" quat="0.850651 -0.446496 -0.277551 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.0977817 0.174235" pos="0.0502262 -0.0807987 -0.0475687" quat="0.850651 -0.446496 -0.277551 0" type="capsule" rgba="0 0 0 0"/>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.873198 -0.487366 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0609046 0.205897" pos="-0.0190767 -0.0341792 -0.0195713" quat="0.850651 -0.459067 0.256223 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.066995 0.205897" pos="-0.0190767 -0.0341792 -0.0195713" quat="0.850651 -0.459067 0.256223 0" type="capsule" rgba="0 0 0 0"/>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.740051 -0.672551 0" limited="true"/>
        <geom name="limb_geom_2" size="0.0892256 0.104917" pos="-0.0317867 0.0349769 -0.0236314" quat="0.850651 0.389068 0.353581 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.0981481 0.104917" pos="-0.0317867 0.0349769 -0.0236314" quat="0.850651 0.389068 0.353581 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_2_0" pos="-0.0948991 0.104424 -0.0705516">
          <joint name="joint_2_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.794372 -0.607432 0" limited="true"/>
          <geom name="limb_geom_2_0" size="0.0526264 0.231889" pos="-0.0722349 0.0944656 -0.0594593" quat="0.850651 0.417626 0.319346 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_2_0" size="0.057889 0.231889" pos="-0.0722349 0.0944656 -0.0594593" quat="0.850651 0.417626 0.319346 0" type="capsule" rgba="0 0 0 0"/>
        </body>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.553255 0.833012 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0492161 0.241089" pos="0.0337126 0.0223906 -0.0202353" quat="0.850651 0.290864 -0.43794 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.0541377 0.241089" pos="0.0337126 0.0223906 -0.0202353" quat="0.850651 0.290864 -0.43794 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_3_0" pos="0.213341 0.141693 -0.128054">
          <joint name="joint_3_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.494443 -0.86921 0" limited="true"/>
          <geom name="limb_geom_3_0" size="0.0757349 0.335606" pos="-0.127161 -0.0723345 -0.0731474" quat="0.850651 -0.259944 0.456971 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_3_0" size="0.0833084 0.335606" pos="-0.127161 -0.0723345 -0.0731474" quat="0.850651 -0.259944 0.456971 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_3_0_0" pos="-0.388076 -0.220754 -0.223235">
            <joint name="joint_3_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.806053 -0.591844 0" limited="true"/>
            <geom name="limb_geom_3_0_0" size="0.0576326 0.0822852" pos="-0.035106 0.0478121 -0.0296582" quat="0.850651 0.423767 0.311151 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_3_0_0" size="0.0633958 0.0822852" pos="-0.035106 0.0478121 -0.0296582" quat="0.850651 0.423767 0.311151 0" type="capsule" rgba="0 0 0 0"/>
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
    <exclude body1="limb_2" body2="limb_2_0"/>
    <exclude body1="limb_3" body2="limb_3_0"/>
    <exclude body1="limb_3_0" body2="limb_3_0_0"/>
  </contact>

  <actuator>
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="210.131"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="212.466"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="291.555"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="248.483"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="109.358"/>
    <general name="motor_2_0" joint="joint_2_0" ctrlrange="-1 1" ctrllimited="true" gear="30.7473"/>
    <general name="motor_3_0" joint="joint_3_0" ctrlrange="-1 1" ctrllimited="true" gear="210.271"/>
    <general name="motor_3_0_0" joint="joint_3_0_0" ctrlrange="-1 1" ctrllimited="true" gear="275.995"/>
  </actuator>

  <sensor>
    <touch site="touch_site_0" name="touch_0"/>
    <touch site="touch_site_1" name="touch_1"/>
    <touch site="touch_site_2" name="touch_2"/>
    <touch site="touch_site_3" name="touch_3"/>
    <touch site="touch_site_0_0" name="touch_0_0"/>
    <touch site="touch_site_2_0" name="touch_2_0"/>
    <touch site="touch_site_3_0" name="touch_3_0"/>
    <touch site="touch_site_3_0_0" name="touch_3_0_0"/>
    <accelerometer site="imu" name="torso_accel"/>
    <gyro site="imu" name="torso_gyro"/>
    <velocimeter site="imu" name="torso_vel"/>
    <subtreeangmom body="torso" name="torso_angmom"/>
  </sensor>
</mujoco>
