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
        <geom name="limb_geom_0" size="0.070454 0.809346" pos="0.295145 0 0.609744" quat="0.223499 0 -0.974704 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
        <site name="touch_site_0" size="0.0774994 0.809346" pos="0.295145 0 0.609744" quat="0.223499 0 -0.974704 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="0.647769 0 1.33823">
          <joint name="joint_0_0" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.14709 0.78644" pos="0.229661 0 -0.565364" quat="0.981447 0 -0.191733 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_0_0" size="0.161799 0.78644" pos="0.229661 0 -0.565364" quat="0.981447 0 -0.191733 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="0.525638 0 -1.29398">
            <joint name="joint_0_0_0" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.135076 0.436442" pos="-0.263637 0 -0.176293" quat="0.882006 0 0.471238 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_0_0_0" size="0.148584 0.436442" pos="-0.263637 0 -0.176293" quat="0.882006 0 0.471238 0" type="capsule" rgba="0 0 0 0"/>
          </body>
          <body name="limb_0_0_1" pos="0.525638 0 -1.29398">
            <joint name="joint_0_0_1" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_0_0_1" size="0.195857 0.259677" pos="0.027819 0 0.213424" quat="0.0647626 0 -0.997901 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_0_0_1" size="0.215443 0.259677" pos="0.027819 0 0.213424" quat="0.0647626 0 -0.997901 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
        <body name="limb_0_1" pos="0.647769 0 1.33823">
          <joint name="joint_0_1" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_0_1" size="0.188925 0.750005" pos="0.155076 0 -0.666961" quat="0.993483 0 -0.113978 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_0_1" size="0.207818 0.750005" pos="0.155076 0 -0.666961" quat="0.993483 0 -0.113978 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_1_0" pos="0.324929 0 -1.39748">
            <joint name="joint_0_1_0" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_0_1_0" size="0.187744 0.636668" pos="0.194317 0 0.463114" quat="0.197335 0 -0.980336 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_0_1_0" size="0.206519 0.636668" pos="0.194317 0 0.463114" quat="0.197335 0 -0.980336 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
        <body name="limb_0_2" pos="0.647769 0 1.33823">
          <joint name="joint_0_2" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_0_2" size="0.158529 0.448415" pos="0.233806 0 0.147899" quat="0.482394 0 -0.875954 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_0_2" size="0.174382 0.448415" pos="0.233806 0 0.147899" quat="0.482394 0 -0.875954 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_2_0" pos="0.612766 0 0.387618">
            <joint name="joint_0_2_0" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_0_2_0" size="0.0831649 0.420558" pos="-0.224947 0 -0.26275" quat="0.937987 0 0.346671 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_0_2_0" size="0.0914814 0.420558" pos="-0.224947 0 -0.26275" quat="0.937987 0 0.346671 0" type="capsule" rgba="0 0 0 0"/>
          </body>
          <body name="limb_0_2_1" pos="0.612766 0 0.387618">
            <joint name="joint_0_2_1" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_0_2_1" size="0.109178 0.745785" pos="0.262943 0 -0.517406" quat="0.972493 0 -0.232932 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_0_2_1" size="0.120096 0.745785" pos="0.262943 0 -0.517406" quat="0.972493 0 -0.232932 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0 0.5">
        <joint name="joint_1" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
        <geom name="limb_geom_1" size="0.072588 0.728866" pos="0.258004 0 -0.633969" quat="0.981386 0 -0.192048 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
        <site name="touch_site_1" size="0.0798468 0.728866" pos="0.258004 0 -0.633969" quat="0.981386 0 -0.192048 0" type="capsule" rgba="0 0 0 0"/>
      </body>
    </body>
  </worldbody>

  <contact>
    <exclude body1="torso" body2="limb_0"/>
    <exclude body1="torso" body2="limb_1"/>
    <exclude body1="limb_0" body2="limb_0_0"/>
    <exclude body1="limb_0" body2="limb_0_1"/>
    <exclude body1="limb_0" body2="limb_0_2"/>
    <exclude body1="limb_0_0" body2="limb_0_0_0"/>
    <exclude body1="limb_0_0" body2="limb_0_0_1"/>
    <exclude body1="limb_0_1" body2="limb_0_1_0"/>
    <exclude body1="limb_0_2" body2="limb_0_2_0"/>
    <exclude body1="limb_0_2" body2="limb_0_2_1"/>
  </contact>

  <actuator>
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="281.363"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="229.215"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="248.627"/>
    <general name="motor_0_1" joint="joint_0_1" ctrlrange="-1 1" ctrllimited="true" gear="282.09"/>
    <general name="motor_0_2" joint="joint_0_2" ctrlrange="-1 1" ctrllimited="true" gear="115.825"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="217.748"/>
    <general name="motor_0_0_1" joint="joint_0_0_1" ctrlrange="-1 1" ctrllimited="true" gear="264.791"/>
    <general name="motor_0_1_0" joint="joint_0_1_0" ctrlrange="-1 1" ctrllimited="true" gear="243.523"/>
    <general name="motor_0_2_0" joint="joint_0_2_0" ctrlrange="-1 1" ctrllimited="true" gear="122.623"/>
    <general name="motor_0_2_1" joint="joint_0_2_1" ctrlrange="-1 1" ctrllimited="true" gear="59.6745"/>
  </actuator>

  <sensor>
    <touch site="touch_site_0" name="touch_0"/>
    <touch site="touch_site_1" name="touch_1"/>
    <touch site="touch_site_0_0" name="touch_0_0"/>
    <touch site="touch_site_0_1" name="touch_0_1"/>
    <touch site="touch_site_0_2" name="touch_0_2"/>
    <touch site="touch_site_0_0_0" name="touch_0_0_0"/>
    <touch site="touch_site_0_0_1" name="touch_0_0_1"/>
    <touch site="touch_site_0_1_0" name="touch_0_1_0"/>
    <touch site="touch_site_0_2_0" name="touch_0_2_0"/>
    <touch site="touch_site_0_2_1" name="touch_0_2_1"/>
    <accelerometer site="imu" name="torso_accel"/>
    <gyro site="imu" name="torso_gyro"/>
    <velocimeter site="imu" name="torso_vel"/>
    <subtreeangmom body="torso" name="torso_angmom"/>
  </sensor>
</mujoco>
