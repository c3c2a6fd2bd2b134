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
        <geom name="limb_geom_0" size="0.0786833 0.745234" pos="0.3098 0 0.665388" quat="0.216153 0 -0.97636 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
        <site name="touch_site_0" size="0.0865516 0.745234" pos="0.3098 0 0.665388" quat="0.216153 0 -0.97636 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="0.624353 0 1.34098">
          <joint name="joint_0_0" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.170767 0.488188" pos="0.356703 0 -0.301003" quat="0.906894 0 -0.421358 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_0_0" size="0.187843 0.488188" pos="0.356703 0 -0.301003" quat="0.906894 0 -0.421358 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="0.729803 0 -0.615843">
            <joint name="joint_0_0_0" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.187616 0.380871" pos="-0.0729455 0 0.22876" quat="0.153728 0 0.988113 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_0_0_0" size="0.206377 0.380871" pos="-0.0729455 0 0.22876" quat="0.153728 0 0.988113 0" type="capsule" rgba="0 0 0 0"/>
          </body>
          <body name="limb_0_0_1" pos="0.729803 0 -0.615843">
            <joint name="joint_0_0_1" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_0_0_1" size="0.157372 0.643206" pos="-0.00315451 0 0.563972" quat="0.00279666 0 0.999996 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_0_0_1" size="0.173109 0.643206" pos="-0.00315451 0 0.563972" quat="0.00279666 0 0.999996 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
        <body name="limb_0_1" pos="0.624353 0 1.34098">
          <joint name="joint_0_1" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_0_1" size="0.0750538 0.640366" pos="-0.507102 0 0.0895683" quat="0.642676 0 0.766138 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_0_1" size="0.0825591 0.640366" pos="-0.507102 0 0.0895683" quat="0.642676 0 0.766138 0" type="capsule" rgba="0 0 0 0"/>
        </body>
        <body name="limb_0_2" pos="0.624353 0 1.34098">
          <joint name="joint_0_2" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_0_2" size="0.103388 0.66138" pos="0.338774 0 0.367425" quat="0.363875 0 -0.931448 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_0_2" size="0.113726 0.66138" pos="0.338774 0 0.367425" quat="0.363875 0 -0.931448 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_2_0" pos="0.787099 0 0.853664">
            <joint name="joint_0_2_0" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_0_2_0" size="0.142492 0.316756" pos="-0.0862859 0 -0.208316" quat="0.980786 0 0.195087 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_0_2_0" size="0.156742 0.316756" pos="-0.0862859 0 -0.208316" quat="0.980786 0 0.195087 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0 0.5">
        <joint name="joint_1" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0786833 0.744985" pos="0.400778 0 -0.614597" quat="0.958551 0 -0.284922 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
        <site name="touch_site_1" size="0.0865516 0.744985" pos="0.400778 0 -0.614597" quat="0.958551 0 -0.284922 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="0.807707 0 -1.23863">
          <joint name="joint_1_0" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.170767 0.571745" pos="0.0447707 0 0.548465" quat="0.040713 0 -0.999171 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_1_0" size="0.187843 0.571745" pos="0.0447707 0 0.548465" quat="0.040713 0 -0.999171 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="0.091287 0 1.11831">
            <joint name="joint_1_0_0" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.187616 0.356188" pos="0.0801995 0 0.199941" quat="0.18958 0 -0.981865 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_1_0_0" size="0.206377 0.356188" pos="0.0801995 0 0.199941" quat="0.18958 0 -0.981865 0" type="capsule" rgba="0 0 0 0"/>
          </body>
          <body name="limb_1_0_1" pos="0.091287 0 1.11831">
            <joint name="joint_1_0_1" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_1_0_1" size="0.157372 0.536421" pos="-0.446261 0 -0.0993976" quat="0.780194 0 0.625537 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_1_0_1" size="0.173109 0.536421" pos="-0.446261 0 -0.0993976" quat="0.780194 0 0.625537 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
        <body name="limb_1_1" pos="0.807707 0 -1.23863">
          <joint name="joint_1_1" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_1_1" size="0.0750538 0.291452" pos="0.000439561 0 0.166037" quat="0.00132368 0 -0.999999 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_1_1" size="0.0825591 0.291452" pos="0.000439561 0 0.166037" quat="0.00132368 0 -0.999999 0" type="capsule" rgba="0 0 0 0"/>
        </body>
        <body name="limb_1_2" pos="0.807707 0 -1.23863">
          <joint name="joint_1_2" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_1_2" size="0.103388 0.69409" pos="0.524208 0 0.0934862" quat="0.642041 0 -0.766671 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_1_2" size="0.113726 0.69409" pos="0.524208 0 0.0934862" quat="0.642041 0 -0.766671 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_2_0" pos="1.20752 0 0.215346">
            <joint name="joint_1_2_0" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_1_2_0" size="0.142492 0.539255" pos="-0.176709 0 0.411654" quat="0.201354 0 0.979519 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_1_2_0" size="0.156742 0.539255" pos="-0.176709 0 0.411654" quat="0.201354 0 0.979519 0" type="capsule" rgba="0 0 0 0"/>
          </body>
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
    <exclude body1="limb_0_2" body2="limb_0_2_0"/>
    <exclude body1="limb_1_0" body2="limb_1_0_0"/>
    <exclude body1="limb_1_0" body2="limb_1_0_1"/>
    <exclude body1="limb_1_2" body2="limb_1_2_0"/>
  </contact>

  <actuator>
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="222.929"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="222.929"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="174.439"/>
    <general name="motor_0_1" joint="joint_0_1" ctrlrange="-1 1" ctrllimited="true" gear="87.1108"/>
    <general name="motor_0_2" joint="joint_0_2" ctrlrange="-1 1" ctrllimited="true" gear="184.068"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="174.439"/>
    <general name="motor_1_1" joint="joint_1_1" ctrlrange="-1 1" ctrllimited="true" gear="87.1108"/>
    <general name="motor_1_2" joint="joint_1_2" ctrlrange="-1 1" ctrllimited="true" gear="184.068"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="233.059"/>
    <general name="motor_0_0_1" joint="joint_0_0_1" ctrlrange="-1 1" ctrllimited="true" gear="134.597"/>
    <general name="motor_0_2_0" joint="joint_0_2_0" ctrlrange="-1 1" ctrllimited="true" gear="258.399"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="233.059"/>
    <general name="motor_1_0_1" joint="joint_1_0_1" ctrlrange="-1 1" ctrllimited="true" gear="134.597"/>
    <general name="motor_1_2_0" joint="joint_1_2_0" ctrlrange="-1 1" ctrllimited="true" gear="258.399"/>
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
    <touch site="touch_site_0_2_0" name="touch_0_2_0"/>
    <touch site="touch_site_1_0_0" name="touch_1_0_0"/>
    <touch site="touch_site_1_0_1" name="touch_1_0_1"/>
    <touch site="touch_site_1_2_0" name="touch_1_2_0"/>
    <accelerometer site="imu" name="torso_accel"/>
    <gyro site="imu" name="torso_gyro"/>
    <velocimeter site="imu" name="torso_vel"/>
    <subtreeangmom body="torso" name="torso_angmom"/>
  </sensor>
</mujoco>
