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
    <body name="torso" pos="0 0 1.0404">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.380124 -0.924936 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0718591 0.377592" pos="-0.14993 0.061617 -0.0810486" quat="0.850651 0.199843 0.486267 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.079045 0.377592" pos="-0.14993 0.061617 -0.0810486" quat="0.850651 0.199843 0.486267 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="-0.462307 0.189996 -0.249913">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.271777 -0.96236 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0426229 0.332546" pos="-0.192626 0.054399 -0.10008" quat="0.850651 0.142882 0.505943 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.0468852 0.332546" pos="-0.192626 0.054399 -0.10008" quat="0.850651 0.142882 0.505943 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="-0.478869 0.135236 -0.248799">
            <joint name="joint_0_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.217236 -0.976119 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.0323015 0.347703" pos="-0.184383 0.0410347 -0.0944472" quat="0.850651 0.114208 0.513176 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_0_0_0" size="0.0355317 0.347703" pos="-0.184383 0.0410347 -0.0944472" quat="0.850651 0.114208 0.513176 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.50084 -0.86554 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0497373 0.337158" pos="-0.127722 -0.0739056 -0.0737817" quat="0.850651 -0.263307 0.455041 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.054711 0.337158" pos="-0.127722 -0.0739056 -0.0737817" quat="0.850651 -0.263307 0.455041 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="-0.388737 -0.22494 -0.224563">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.862945 -0.505298 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0344588 0.371681" pos="-0.0840378 0.143519 -0.0831567" quat="0.850651 0.453677 0.265651 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.0379047 0.371681" pos="-0.0840378 0.143519 -0.0831567" quat="0.850651 0.453677 0.265651 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="-0.25202 0.430398 -0.249378">
            <joint name="joint_1_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.540409 0.841402 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.08281 0.3755" pos="0.133486 0.0857347 -0.0793238" quat="0.850651 0.28411 -0.442351 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_1_0_0" size="0.091091 0.3755" pos="0.133486 0.0857347 -0.0793238" quat="0.850651 0.28411 -0.442351 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.850552 0.525892 0" limited="true"/>
        <geom name="limb_geom_2" size="0.0489502 0.322461" pos="0.0747174 -0.120844 -0.0710388" quat="0.850651 -0.447161 -0.276478 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.0538452 0.322461" pos="0.0747174 -0.120844 -0.0710388" quat="0.850651 -0.447161 -0.276478 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_2_0" pos="0.226394 -0.366158 -0.215248">
          <joint name="joint_2_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.632596 -0.774482 0" limited="true"/>
          <geom name="limb_geom_2_0" size="0.0871243 0.337519" pos="-0.0987532 -0.0806616 -0.0637544" quat="0.850651 -0.332576 0.407169 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_2_0" size="0.0958368 0.337519" pos="-0.0987532 -0.0806616 -0.0637544" quat="0.850651 -0.332576 0.407169 0" type="capsule" rgba="0 0 0 0"/>
        </body>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.19692 0.98042 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0532266 0.352648" pos="0.180332 -0.0362201 -0.0919667" quat="0.850651 -0.103527 -0.515437 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.0585492 0.352648" pos="0.180332 -0.0362201 -0.0919667" quat="0.850651 -0.103527 -0.515437 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_3_0" pos="0.489574 -0.0983322 -0.249676">
          <joint name="joint_3_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.537762 -0.843097 0" limited="true"/>
          <geom name="limb_geom_3_0" size="0.0932057 0.365334" pos="-0.145238 0.0926388 -0.0861336" quat="0.850651 0.282718 0.443242 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_3_0" size="0.102526 0.365334" pos="-0.145238 0.0926388 -0.0861336" quat="0.850651 0.282718 0.443242 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_3_0_0" pos="-0.420732 0.26836 -0.249516">
            <joint name="joint_3_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.447466 -0.894301 0" limited="true"/>
            <geom name="limb_geom_3_0_0" size="0.0933821 0.356491" pos="-0.158112 0.0791118 -0.0883998" quat="0.850651 0.235247 0.470162 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_3_0_0" size="0.10272 0.356491" pos="-0.158112 0.0791118 -0.0883998" quat="0.850651 0.235247 0.470162 0" type="capsule" rgba="0 0 0 0"/>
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
    <exclude body1="limb_3_0" body2="limb_3_0_0"/>
  </contact>

  <actuator>
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="378.543"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="26.0369"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="381.227"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="384.532"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="398.764"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="101.478"/>
    <general name="motor_2_0" joint="joint_2_0" ctrlrange="-1 1" ctrllimited="true" gear="232.6"/>
    <general name="motor_3_0" joint="joint_3_0" ctrlrange="-1 1" ctrllimited="true" gear="387.453"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="382.916"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="82.0392"/>
    <general name="motor_3_0_0" joint="joint_3_0_0" ctrlrange="-1 1" ctrllimited="true" gear="188.047"/>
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
    <touch site="touch_site_3_0_0" name="touch_3_0_0"/>
    <accelerometer site="imu" name="torso_accel"/>
    <gyro site="imu" name="torso_gyro"/>
    <velocimeter site="imu" name="torso_vel"/>
    <subtreeangmom body="torso" name="torso_angmom"/>
  </sensor>
</mujoco>
