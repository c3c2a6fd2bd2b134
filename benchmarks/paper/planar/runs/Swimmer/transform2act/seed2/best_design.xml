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
    <body name="torso">
      <joint name="root_x" type="slide" armature="0.1" axis="1 0 0" limited="false"/>
      <joint name="root_z" type="slide" armature="0.1" limited="false"/>
      <joint name="root_y" armature="0.1" axis="0 1 0" limited="false"/>
      <geom name="torso_geom" size="0.08 0.5" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.8 0.6 0.4 1"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0 0 -0.5">
        <joint name="joint_0" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0694877 0.724752" pos="0.266449 0 0.632943" quat="0.19791 0 -0.98022 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
        <site name="touch_site_0" size="0.0764365 0.724752" pos="0.266449 0 0.632943" quat="0.19791 0 -0.98022 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="0.547646 0 1.30092">
          <joint name="joint_0_0" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.115647 0.320707" pos="0.148615 0 0.119746" quat="0.431613 0 -0.902059 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_0_0" size="0.127212 0.320707" pos="0.148615 0 0.119746" quat="0.431613 0 -0.902059 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="0.398344 0 0.320964">
            <joint name="joint_0_0_0" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.143261 0.480477" pos="-0.195387 0 -0.326401" quat="0.963851 0 0.266441 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_0_0_0" size="0.157588 0.480477" pos="-0.195387 0 -0.326401" quat="0.963851 0 0.266441 0" type="capsule" rgba="0 0 0 0"/>
          </body>
          <body name="limb_0_0_1" pos="0.398344 0 0.320964">
            <joint name="joint_0_0_1" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_0_0_1" size="0.160465 0.139265" pos="-0.00797366 0 0.0044104" quat="0.50793 0 0.861398 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_0_0_1" size="0.176511 0.139265" pos="-0.00797366 0 0.0044104" quat="0.50793 0 0.861398 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
        <body name="limb_0_1" pos="0.547646 0 1.30092">
          <joint name="joint_0_1" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_0_1" size="0.139081 0.427885" pos="0.169197 0 0.16553" quat="0.387738 0 -0.92177 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_0_1" size="0.15299 0.427885" pos="0.169197 0 0.16553" quat="0.387738 0 -0.92177 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_1_0" pos="0.475053 0 0.464758">
            <joint name="joint_0_1_0" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_0_1_0" size="0.0869418 0.559588" pos="0.461138 0 -0.258949" quat="0.863026 0 -0.505159 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_0_1_0" size="0.095636 0.559588" pos="0.461138 0 -0.258949" quat="0.863026 0 -0.505159 0" type="capsule" rgba="0 0 0 0"/>
          </body>
          <body name="limb_0_1_1" pos="0.475053 0 0.464758">
            <joint name="joint_0_1_1" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_0_1_1" size="0.181771 0.500027" pos="0.180793 0 0.272777" quat="0.288496 0 -0.957481 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_0_1_1" size="0.199948 0.500027" pos="0.180793 0 0.272777" quat="0.288496 0 -0.957481 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
        <body name="limb_0_2" pos="0.547646 0 1.30092">
          <joint name="joint_0_2" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_0_2" size="0.0903659 0.665754" pos="0.395629 0 0.476439" quat="0.339607 0 -0.940567 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_0_2" size="0.0994025 0.665754" pos="0.395629 0 0.476439" quat="0.339607 0 -0.940567 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_2_0" pos="0.820944 0 0.988627">
            <joint name="joint_0_2_0" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_0_2_0" size="0.17268 0.511971" pos="0.39873 0 0.290054" quat="0.453728 0 -0.89114 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_0_2_0" size="0.189948 0.511971" pos="0.39873 0 0.290054" quat="0.453728 0 -0.89114 0" type="capsule" rgba="0 0 0 0"/>
          </body>
          <body name="limb_0_2_1" pos="0.820944 0 0.988627">
            <joint name="joint_0_2_1" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_0_2_1" size="0.0726919 0.335978" pos="-0.219438 0 -0.188544" quat="0.908761 0 0.417316 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_0_2_1" size="0.0799611 0.335978" pos="-0.219438 0 -0.188544" quat="0.908761 0 0.417316 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0 0.5">
        <joint name="joint_1" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0621487 0.713051" pos="0.471484 0 -0.445724" quat="0.918416 0 -0.395616 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
        <site name="touch_site_1" size="0.0683636 0.713051" pos="0.471484 0 -0.445724" quat="0.918416 0 -0.395616 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="0.989643 0 -0.935573">
          <joint name="joint_1_0" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.168236 0.682072" pos="0.33901 0 0.473634" quat="0.305643 0 -0.952146 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_1_0" size="0.18506 0.682072" pos="0.33901 0 0.473634" quat="0.305643 0 -0.952146 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="0.736 0 1.02827">
            <joint name="joint_1_0_0" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.0912893 0.520041" pos="-0.325907 0 0.382932" quat="0.345303 0 0.938491 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_1_0_0" size="0.100418 0.520041" pos="-0.325907 0 0.382932" quat="0.345303 0 0.938491 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
        <body name="limb_1_1" pos="0.989643 0 -0.935573">
          <joint name="joint_1_1" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_1_1" size="0.112285 0.476208" pos="0.126395 0 -0.440426" quat="0.990253 0 -0.139282 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_1_1" size="0.123514 0.476208" pos="0.126395 0 -0.440426" quat="0.990253 0 -0.139282 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_1_0" pos="0.257756 0 -0.898157">
            <joint name="joint_1_1_0" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_1_1_0" size="0.172582 0.783121" pos="0.476248 0 0.408727" quat="0.417574 0 -0.908643 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_1_1_0" size="0.18984 0.783121" pos="0.476248 0 0.408727" quat="0.417574 0 -0.908643 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
        <body name="limb_1_2" pos="0.989643 0 -0.935573">
          <joint name="joint_1_2" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_1_2" size="0.150187 0.469313" pos="0.00557523 0 -0.330477" quat="0.999964 0 -0.00843424 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_1_2" size="0.165205 0.469313" pos="0.00557523 0 -0.330477" quat="0.999964 0 -0.00843424 0" type="capsule" rgba="0 0 0 0"/>
        </body>
      </body>
    </body>
  </worldbody>

  <contact>
    <exclude body1="torso" body2="limb_0"/>
    <exclude body1="torso" body2="limb_1"/>
    <exclude body1="limb_0" body2="limb_0_0"/>
    <exclude body1="limb_0" body2="limb_0_1"/>
    <exclude body1="limb_0" body2="limb_0_2"/>
    <exclude body1="limb_1" body2="limb_1_0"/>
    <exclude body1="limb_1" body2="limb_1_1"/>
    <exclude body1="limb_1" body2="limb_1_2"/>
    <exclude body1="limb_0_0" body2="limb_0_0_0"/>
    <exclude body1="limb_0_0" body2="limb_0_0_1"/>
    <exclude body1="limb_0_1" body2="limb_0_1_0"/>
    <exclude body1="limb_0_1" body2="limb_0_1_1"/>
    <exclude body1="limb_0_2" body2="limb_0_2_0"/>
    <exclude body1="limb_0_2" body2="limb_0_2_1"/>
    <exclude body1="limb_1_0" body2="limb_1_0_0"/>
    <exclude body1="limb_1_1" body2="limb_1_1_0"/>
  </contact>

  <actuator>
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="193.519"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="243.054"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="194.273"/>
    <general name="motor_0_1" joint="joint_0_1" ctrlrange="-1 1" ctrllimited="true" gear="192.615"/>
    <general name="motor_0_2" joint="joint_0_2" ctrlrange="-1 1" ctrllimited="true" gear="283.824"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="269.368"/>
    <general name="motor_1_1" joint="joint_1_1" ctrlrange="-1 1" ctrllimited="true" gear="110.076"/>
    <general name="motor_1_2" joint="joint_1_2" ctrlrange="-1 1" ctrllimited="true" gear="207.42"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="31.323"/>
    <general name="motor_0_0_1" joint="joint_0_0_1" ctrlrange="-1 1" ctrllimited="true" gear="89.4203"/>
    <general name="motor_0_1_0" joint="joint_0_1_0" ctrlrange="-1 1" ctrllimited="true" gear="181.278"/>
    <general name="motor_0_1_1" joint="joint_0_1_1" ctrlrange="-1 1" ctrllimited="true" gear="253.671"/>
    <general name="motor_0_2_0" joint="joint_0_2_0" ctrlrange="-1 1" ctrllimited="true" gear="97.893"/>
    <general name="motor_0_2_1" joint="joint_0_2_1" ctrlrange="-1 1" ctrllimited="true" gear="97.778"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="163.606"/>
    <general name="motor_1_1_0" joint="joint_1_1_0" ctrlrange="-1 1" ctrllimited="true" gear="268.676"/>
  </actuator>

  <sensor>
    <touch site="touch_site_0" name="touch_0"/>
    <touch site="touch_site_1" name="touch_1"/>
    <touch site="touch_site_0_0" name="touch_0_0"/>
    <touch site="touch_site_0_1" name="touch_0_1"/>
    <touch site="touch_site_0_2" name="touch_0_2"/>
    <touch site="touch_site_1_0" name="touch_1_0"/>
    <touch site="touch_site_1_1" name="touch_1_1"/>
    <touch site="touch_site_1_2" name="touch_1_2"/>
    <touch site="touch_site_0_0_0" name="touch_0_0_0"/>
    <touch site="touch_site_0_0_1" name="touch_0_0_1"/>
    <touch site="touch_site_0_1_0" name="touch_0_1_0"/>
    <touch site="touch_site_0_1_1" name="touch_0_1_1"/>
    <touch site="touch_site_0_2_0" name="touch_0_2_0"/>
    <touch site="touch_site_0_2_1" name="touch_0_2_1"/>
    <touch site="touch_site_1_0_0" name="touch_1_0_0"/>
    <touch site="touch_site_1_1_0" name="touch_1_1_0"/>
    <accelerometer site="imu" name="torso_accel"/>
    <gyro site="imu" name="torso_gyro"/>
    <velocimeter site="imu" name="torso_vel"/>
    <subtreeangmom body="torso" name="torso_angmom"/>
  </sensor>
</mujoco>
