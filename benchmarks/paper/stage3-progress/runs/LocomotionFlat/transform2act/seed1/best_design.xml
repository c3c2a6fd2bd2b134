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
    <body name="torso" pos="0 0 0.950143">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.429664 -0.902989 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0830569 0.330731" pos="-0.110781 -0.0527122 -0.0613412" quat="0.850651 -0.225888 0.474729 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.0913625 0.330731" pos="-0.110781 -0.0527122 -0.0613412" quat="0.850651 -0.225888 0.474729 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="-0.377898 -0.179813 -0.209249">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.739195 -0.673492 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0974937 0.359302" pos="-0.120003 0.13171 -0.0890901" quat="0.850651 0.388618 0.354075 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.107243 0.359302" pos="-0.120003 0.13171 -0.0890901" quat="0.850651 0.388618 0.354075 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="-0.336442 0.369264 -0.249775">
            <joint name="joint_0_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.0504758 -0.998725 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.0515325 0.280603" pos="-0.227905 0.0115183 -0.114098" quat="0.850651 0.0265367 0.525061 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_0_0_0" size="0.0566857 0.280603" pos="-0.227905 0.0115183 -0.114098" quat="0.850651 0.0265367 0.525061 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.955065 -0.296398 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0444397 0.331499" pos="-0.0448845 -0.144628 -0.0757166" quat="0.850651 -0.502107 0.155826 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.0488837 0.331499" pos="-0.0448845 -0.144628 -0.0757166" quat="0.850651 -0.502107 0.155826 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="-0.132767 -0.427806 -0.223967">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.304768 -0.952427 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0528454 0.252742" pos="-0.165317 0.0529001 -0.0867875" quat="0.850651 0.160226 0.50072 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.05813 0.252742" pos="-0.165317 0.0529001 -0.0867875" quat="0.850651 0.160226 0.50072 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="-0.380622 0.121796 -0.199817">
            <joint name="joint_1_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.582679 -0.812703 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.0837221 0.277573" pos="-0.149475 -0.107168 -0.0919615" quat="0.850651 -0.306332 0.427263 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_1_0_0" size="0.0920943 0.277573" pos="-0.149475 -0.107168 -0.0919615" quat="0.850651 -0.306332 0.427263 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.615169 0.788395 0" limited="true"/>
        <geom name="limb_geom_2" size="0.0348478 0.280394" pos="0.155032 -0.120969 -0.0983215" quat="0.850651 -0.323414 -0.414484 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.0383326 0.280394" pos="0.155032 -0.120969 -0.0983215" quat="0.850651 -0.323414 -0.414484 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_2_0" pos="0.352755 -0.275248 -0.223717">
          <joint name="joint_2_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.830301 0.557315 0" limited="true"/>
          <geom name="limb_geom_2_0" size="0.0435284 0.221988" pos="0.0700405 0.104348 -0.0628374" quat="0.850651 0.436515 -0.292998 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_2_0" size="0.0478812 0.221988" pos="0.0700405 0.104348 -0.0628374" quat="0.850651 0.436515 -0.292998 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_2_0_0" pos="0.180696 0.269205 -0.162113">
            <joint name="joint_2_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.996455 -0.084127 0" limited="true"/>
            <geom name="limb_geom_2_0_0" size="0.0925021 0.151387" pos="-0.00709511 -0.0840391 -0.0421691" quat="0.850651 -0.523867 0.0442282 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_2_0_0" size="0.101752 0.151387" pos="-0.00709511 -0.0840391 -0.0421691" quat="0.850651 -0.523867 0.0442282 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.680731 -0.732533 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0775248 0.334426" pos="-0.145381 0.1351 -0.0992315" quat="0.850651 0.357881 0.385116 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.0852773 0.334426" pos="-0.145381 0.1351 -0.0992315" quat="0.850651 0.357881 0.385116 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_3_0" pos="-0.364496 0.33872 -0.248791">
          <joint name="joint_3_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.872788 0.488099 0" limited="true"/>
          <geom name="limb_geom_3_0" size="0.0735488 0.362365" pos="0.0783478 0.140097 -0.0802581" quat="0.850651 0.458852 -0.256609 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_3_0" size="0.0809037 0.362365" pos="0.0783478 0.140097 -0.0802581" quat="0.850651 0.458852 -0.256609 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_3_0_0" pos="0.236545 0.422975 -0.242312">
            <joint name="joint_3_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.571242 -0.820781 0" limited="true"/>
            <geom name="limb_geom_3_0_0" size="0.0487324 0.153188" pos="-0.0788382 -0.0548693 -0.0480263" quat="0.850651 -0.30032 0.43151 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_3_0_0" size="0.0536057 0.153188" pos="-0.0788382 -0.0548693 -0.0480263" quat="0.850651 -0.30032 0.43151 0" type="capsule" rgba="0 0 0 0"/>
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
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="395.823"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="372.721"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="348.943"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="257.199"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="380.672"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="257.834"/>
    <general name="motor_2_0" joint="joint_2_0" ctrlrange="-1 1" ctrllimited="true" gear="294.883"/>
    <general name="motor_3_0" joint="joint_3_0" ctrlrange="-1 1" ctrllimited="true" gear="303.188"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="299.938"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="230.036"/>
    <general name="motor_2_0_0" joint="joint_2_0_0" ctrlrange="-1 1" ctrllimited="true" gear="74.3326"/>
    <general name="motor_3_0_0" joint="joint_3_0_0" ctrlrange="-1 1" ctrllimited="true" gear="397.261"/>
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
