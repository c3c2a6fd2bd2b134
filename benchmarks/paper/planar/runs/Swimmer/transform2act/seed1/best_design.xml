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
        <geom name="limb_geom_0" size="0.175797 0.739411" pos="0.583475 0 0.436562" quat="0.447726 0 -0.894171 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
        <site name="touch_site_0" size="0.193376 0.739411" pos="0.583475 0 0.436562" quat="0.447726 0 -0.894171 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="1.17551 0 0.87953">
          <joint name="joint_0_0" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.108285 0.82769" pos="0.53484 0 -0.36163" quat="0.883211 0 -0.468975 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_0_0" size="0.119113 0.82769" pos="0.53484 0 -0.36163" quat="0.883211 0 -0.468975 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="1.22051 0 -0.825239">
            <joint name="joint_0_0_0" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.0741271 0.230763" pos="0.0633441 0 -0.150677" quat="0.980268 0 -0.197672 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_0_0_0" size="0.0815398 0.230763" pos="0.0633441 0 -0.150677" quat="0.980268 0 -0.197672 0" type="capsule" rgba="0 0 0 0"/>
          </body>
          <body name="limb_0_0_1" pos="1.22051 0 -0.825239">
            <joint name="joint_0_0_1" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_0_0_1" size="0.138541 0.713639" pos="0.313991 0 -0.575345" quat="0.968966 0 -0.247195 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_0_0_1" size="0.152395 0.713639" pos="0.313991 0 -0.575345" quat="0.968966 0 -0.247195 0" type="capsule" rgba="0 0 0 0"/>
          </body>
          <body name="limb_0_0_2" pos="1.22051 0 -0.825239">
            <joint name="joint_0_0_2" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_0_0_2" size="0.164152 0.536065" pos="0.288777 0 -0.226979" quat="0.899433 0 -0.437058 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_0_0_2" size="0.180567 0.536065" pos="0.288777 0 -0.226979" quat="0.899433 0 -0.437058 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
        <body name="limb_0_1" pos="1.17551 0 0.87953">
          <joint name="joint_0_1" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_0_1" size="0.180939 0.30855" pos="0.195881 0 -0.0289718" quat="0.757071 0 -0.653332 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_0_1" size="0.199033 0.30855" pos="0.195881 0 -0.0289718" quat="0.757071 0 -0.653332 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_1_0" pos="0.501111 0 -0.0741169">
            <joint name="joint_0_1_0" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_0_1_0" size="0.164633 0.262059" pos="0.0855774 0 -0.151964" quat="0.9673 0 -0.253637 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_0_1_0" size="0.181096 0.262059" pos="0.0855774 0 -0.151964" quat="0.9673 0 -0.253637 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
        <body name="limb_0_2" pos="1.17551 0 0.87953">
          <joint name="joint_0_2" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_0_2" size="0.124077 0.670574" pos="0.0921031 0 0.490899" quat="0.0925996 0 -0.995703 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_0_2" size="0.136484 0.670574" pos="0.0921031 0 0.490899" quat="0.0925996 0 -0.995703 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_2_0" pos="0.215759 0 1.14997">
            <joint name="joint_0_2_0" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_0_2_0" size="0.191177 0.484012" pos="-0.330499 0 -0.247076" quat="0.894081 0 0.447906 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_0_2_0" size="0.210295 0.484012" pos="-0.330499 0 -0.247076" quat="0.894081 0 0.447906 0" type="capsule" rgba="0 0 0 0"/>
          </body>
          <body name="limb_0_2_1" pos="0.215759 0 1.14997">
            <joint name="joint_0_2_1" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_0_2_1" size="0.195047 0.544885" pos="-0.124332 0 0.420547" quat="0.143233 0 0.989689 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_0_2_1" size="0.214552 0.544885" pos="-0.124332 0 0.420547" quat="0.143233 0 0.989689 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0 0.5">
        <joint name="joint_1" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
        <geom name="limb_geom_1" size="0.076389 0.788852" pos="0.411886 0 -0.506015" quat="0.942219 0 -0.334998 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
        <site name="touch_site_1" size="0.0840279 0.788852" pos="0.411886 0 -0.506015" quat="0.942219 0 -0.334998 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="0.909875 0 -1.11781">
          <joint name="joint_1_0" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.122573 0.806191" pos="0.677422 0 -0.0897475" quat="0.752109 0 -0.659039 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_1_0" size="0.134831 0.806191" pos="0.677422 0 -0.0897475" quat="0.752109 0 -0.659039 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="1.47663 0 -0.19563">
            <joint name="joint_1_0_0" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.136843 0.746301" pos="0.254715 0 -0.635793" quat="0.981905 0 -0.189372 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_1_0_0" size="0.150527 0.746301" pos="0.254715 0 -0.635793" quat="0.981905 0 -0.189372 0" type="capsule" rgba="0 0 0 0"/>
          </body>
          <body name="limb_1_0_1" pos="1.47663 0 -0.19563">
            <joint name="joint_1_0_1" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_1_0_1" size="0.0961371 0.728845" pos="0.633531 0 0.1169" quat="0.639743 0 -0.768589 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_1_0_1" size="0.105751 0.728845" pos="0.633531 0 0.1169" quat="0.639743 0 -0.768589 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
        <body name="limb_1_1" pos="0.909875 0 -1.11781">
          <joint name="joint_1_1" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_1_1" size="0.17386 0.788658" pos="-0.221329 0 0.660689" quat="0.160921 0 0.986967 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_1_1" size="0.191246 0.788658" pos="-0.221329 0 0.660689" quat="0.160921 0 0.986967 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_1_0" pos="-0.471843 0 1.4085">
            <joint name="joint_1_1_0" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_1_1_0" size="0.138088 0.325589" pos="0.12767 0 0.143754" quat="0.355178 0 -0.934799 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_1_1_0" size="0.151897 0.325589" pos="0.12767 0 0.143754" quat="0.355178 0 -0.934799 0" type="capsule" rgba="0 0 0 0"/>
          </body>
          <body name="limb_1_1_1" pos="-0.471843 0 1.4085">
            <joint name="joint_1_1_1" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_1_1_1" size="0.090775 0.757673" pos="0.639241 0 -0.256881" quat="0.828514 0 -0.559968 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_1_1_1" size="0.0998525 0.757673" pos="0.639241 0 -0.256881" quat="0.828514 0 -0.559968 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
        <body name="limb_1_2" pos="0.909875 0 -1.11781">
          <joint name="joint_1_2" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_1_2" size="0.183947 0.716109" pos="0.346164 0 0.437765" quat="0.328333 0 -0.944562 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_1_2" size="0.202341 0.716109" pos="0.346164 0 0.437765" quat="0.328333 0 -0.944562 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_2_0" pos="0.790339 0 0.999478">
            <joint name="joint_1_2_0" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_1_2_0" size="0.146496 0.529348" pos="-0.138245 0 -0.464689" quat="0.989566 0 0.144078 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_1_2_0" size="0.161145 0.529348" pos="-0.138245 0 -0.464689" quat="0.989566 0 0.144078 0" type="capsule" rgba="0 0 0 0"/>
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
    <exclude body1="limb_0_0" body2="limb_0_0_2"/>
    <exclude body1="limb_0_1" body2="limb_0_1_0"/>
    <exclude body1="limb_0_2" body2="limb_0_2_0"/>
    <exclude body1="limb_0_2" body2="limb_0_2_1"/>
    <exclude body1="limb_1_0" body2="limb_1_0_0"/>
    <exclude body1="limb_1_0" body2="limb_1_0_1"/>
    <exclude body1="limb_1_1" body2="limb_1_1_0"/>
    <exclude body1="limb_1_1" body2="limb_1_1_1"/>
    <exclude body1="limb_1_2" body2="limb_1_2_0"/>
  </contact>

  <actuator>
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="254.35"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="38.1835"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="157.364"/>
    <general name="motor_0_1" joint="joint_0_1" ctrlrange="-1 1" ctrllimited="true" gear="228.803"/>
    <general name="motor_0_2" joint="joint_0_2" ctrlrange="-1 1" ctrllimited="true" gear="259.552"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="298.088"/>
    <general name="motor_1_1" joint="joint_1_1" ctrlrange="-1 1" ctrllimited="true" gear="118.197"/>
    <general name="motor_1_2" joint="joint_1_2" ctrlrange="-1 1" ctrllimited="true" gear="280.046"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="98.1579"/>
    <general name="motor_0_0_1" joint="joint_0_0_1" ctrlrange="-1 1" ctrllimited="true" gear="113.238"/>
    <general name="motor_0_0_2" joint="joint_0_0_2" ctrlrange="-1 1" ctrllimited="true" gear="85.3101"/>
    <general name="motor_0_1_0" joint="joint_0_1_0" ctrlrange="-1 1" ctrllimited="true" gear="169.839"/>
    <general name="motor_0_2_0" joint="joint_0_2_0" ctrlrange="-1 1" ctrllimited="true" gear="230.36"/>
    <general name="motor_0_2_1" joint="joint_0_2_1" ctrlrange="-1 1" ctrllimited="true" gear="106.258"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="246.874"/>
    <general name="motor_1_0_1" joint="joint_1_0_1" ctrlrange="-1 1" ctrllimited="true" gear="85.9694"/>
    <general name="motor_1_1_0" joint="joint_1_1_0" ctrlrange="-1 1" ctrllimited="true" gear="96.5364"/>
    <general name="motor_1_1_1" joint="joint_1_1_1" ctrlrange="-1 1" ctrllimited="true" gear="149.198"/>
    <general name="motor_1_2_0" joint="joint_1_2_0" ctrlrange="-1 1" ctrllimited="true" gear="89.7883"/>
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
    <touch site="touch_site_0_0_2" name="touch_0_0_2"/>
    <touch site="touch_site_0_1_0" name="touch_0_1_0"/>
    <touch site="touch_site_0_2_0" name="touch_0_2_0"/>
    <touch site="touch_site_0_2_1" name="touch_0_2_1"/>
    <touch site="touch_site_1_0_0" name="touch_1_0_0"/>
    <touch site="touch_site_1_0_1" name="touch_1_0_1"/>
    <touch site="touch_site_1_1_0" name="touch_1_1_0"/>
    <touch site="touch_site_1_1_1" name="touch_1_1_1"/>
    <touch site="touch_site_1_2_0" name="touch_1_2_0"/>
    <accelerometer site="imu" name="torso_accel"/>
    <gyro site="imu" name="torso_gyro"/>
    <velocimeter site="imu" name="torso_vel"/>
    <subtreeangmom body="torso" name="torso_angmom"/>
  </sensor>
</mujoco>
