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
    <body name="torso" pos="0 0 0.761556">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.866461 -0.499245 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0979421 0.272875" pos="-0.112429 -0.195125 -0.112599" quat="0.850651 -0.455525 0.262469 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.107736 0.272875" pos="-0.112429 -0.195125 -0.112599" quat="0.850651 -0.455525 0.262469 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="-0.234278 -0.406599 -0.234632">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.329033 -0.944318 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.099154 0.348499" pos="-0.135824 -0.047326 -0.0719167" quat="0.850651 -0.172983 0.496458 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.109069 0.348499" pos="-0.135824 -0.047326 -0.0719167" quat="0.850651 -0.172983 0.496458 0" type="capsule" rgba="0 0 0 0"/>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.748542 0.663087 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0762026 0.352573" pos="0.0982773 -0.110943 -0.0741059" quat="0.850651 -0.393532 -0.348606 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.0838229 0.352573" pos="0.0982773 -0.110943 -0.0741059" quat="0.850651 -0.393532 -0.348606 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="0.307382 -0.346996 -0.231781">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.752308 0.658811 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0542877 0.322832" pos="0.0835313 0.0953858 -0.0633954" quat="0.850651 0.395512 -0.346358 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.0597165 0.322832" pos="0.0835313 0.0953858 -0.0633954" quat="0.850651 0.395512 -0.346358 0" type="capsule" rgba="0 0 0 0"/>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.859954 0.510372 0" limited="true"/>
        <geom name="limb_geom_2" size="0.0715339 0.176244" pos="0.0628495 -0.105899 -0.0615722" quat="0.850651 -0.452104 -0.268319 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.0786873 0.176244" pos="0.0628495 -0.105899 -0.0615722" quat="0.850651 -0.452104 -0.268319 0" type="capsule" rgba="0 0 0 0"/>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.733367 -0.679833 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0388444 0.254549" pos="-0.0882589 -0.095209 -0.0649123" quat="0.850651 -0.385554 0.357409 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.0427288 0.254549" pos="-0.0882589 -0.095209 -0.0649123" quat="0.850651 -0.385554 0.357409 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_3_0" pos="-0.24304 -0.262179 -0.17875">
          <joint name="joint_3_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.661992 0.749511 0" limited="true"/>
          <geom name="limb_geom_3_0" size="0.0997822 0.114426" pos="0.0174371 -0.015401 -0.0116323" quat="0.850651 -0.34803 -0.394041 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_3_0" size="0.10976 0.114426" pos="0.0174371 -0.015401 -0.0116323" quat="0.850651 -0.34803 -0.394041 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_3_0_0" pos="0.0941461 -0.0831529 -0.062805">
            <joint name="joint_3_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.751609 0.659609 0" limited="true"/>
            <geom name="limb_geom_3_0_0" size="0.0364809 0.175081" pos="0.0998638 -0.113793 -0.0756993" quat="0.850651 -0.395144 -0.346777 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_3_0_0" size="0.040129 0.175081" pos="0.0998638 -0.113793 -0.0756993" quat="0.850651 -0.395144 -0.346777 0" type="capsule" rgba="0 0 0 0"/>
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
    <exclude body1="limb_3" body2="limb_3_0"/>
    <exclude body1="limb_3_0" body2="limb_3_0_0"/>
  </contact>

  <actuator>
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="266.766"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="217.031"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="182.43"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="388.762"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="160.367"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="131.396"/>
    <general name="motor_3_0" joint="joint_3_0" ctrlrange="-1 1" ctrllimited="true" gear="145.367"/>
    <general name="motor_3_0_0" joint="joint_3_0_0" ctrlrange="-1 1" ctrllimited="true" gear="231.054"/>
  </actuator>

  <sensor>
    <touch site="touch_site_0" name="touch_0"/>
    <touch site="touch_site_1" name="touch_1"/>
    <touch site="touch_site_2" name="touch_2"/>
    <touch site="touch_site_3" name="touch_3"/>
    <touch site="touch_site_0_0" name="touch_0_0"/>
    <touch site="touch_site_1_0" name="touch_1_0"/>
    <touch site="touch_site_3_0" name="touch_3_0"/>
    <touch site="touch_site_3_0_0" name="touch_3_0_0"/>
    <accelerometer site="imu" name="torso_accel"/>
    <gyro site="imu" name="torso_gyro"/>
    <velocimeter site="imu" name="torso_vel"/>
    <subtreeangmom body="torso" name="torso_angmom"/>
  </sensor>
</mujoco>
