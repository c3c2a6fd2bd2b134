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
        <geom name="limb_geom_0" size="0.0697051 0.815514" pos="0.546719 0 0.401433" quat="0.451747 0 -0.892146 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
        <site name="touch_site_0" size="0.0766756 0.815514" pos="0.546719 0 0.401433" quat="0.451747 0 -0.892146 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="1.20406 0 0.884095">
          <joint name="joint_0_0" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0656251 0.637078" pos="0.117085 0 -0.538189" quat="0.994269 0 -0.106903 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_0_0" size="0.0721876 0.637078" pos="0.117085 0 -0.538189" quat="0.994269 0 -0.106903 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="0.252516 0 -1.16071">
            <joint name="joint_0_0_0" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.136061 0.413432" pos="0.289189 0 0.198552" quat="0.465824 0 -0.884877 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_0_0_0" size="0.149667 0.413432" pos="0.289189 0 0.198552" quat="0.465824 0 -0.884877 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
        <body name="limb_0_1" pos="1.20406 0 0.884095">
          <joint name="joint_0_1" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_0_1" size="0.131407 0.747507" pos="0.476969 0 -0.420256" quat="0.911343 0 -0.411648 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_0_1" size="0.144548 0.747507" pos="0.476969 0 -0.420256" quat="0.911343 0 -0.411648 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_1_0" pos="1.03783 0 -0.914427">
            <joint name="joint_0_1_0" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_0_1_0" size="0.183345 0.116018" pos="0.0582948 0 0.0227576" quat="0.564066 0 -0.82573 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_0_1_0" size="0.201679 0.116018" pos="0.0582948 0 0.0227576" quat="0.564066 0 -0.82573 0" type="capsule" rgba="0 0 0 0"/>
          </body>
          <body name="limb_0_1_1" pos="1.03783 0 -0.914427">
            <joint name="joint_0_1_1" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_0_1_1" size="0.147421 0.639421" pos="0.0234891 0 -0.500489" quat="0.999725 0 -0.0234468 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_0_1_1" size="0.162163 0.639421" pos="0.0234891 0 -0.500489" quat="0.999725 0 -0.0234468 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
        <body name="limb_0_2" pos="1.20406 0 0.884095">
          <joint name="joint_0_2" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_0_2" size="0.0917037 0.49539" pos="0.362781 0 -0.219205" quat="0.870965 0 -0.491346 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_0_2" size="0.100874 0.49539" pos="0.362781 0 -0.219205" quat="0.870965 0 -0.491346 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_2_0" pos="0.78678 0 -0.4754">
            <joint name="joint_0_2_0" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_0_2_0" size="0.155652 0.716659" pos="-0.195252 0 -0.548905" quat="0.985436 0 0.170046 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_0_2_0" size="0.171217 0.716659" pos="-0.195252 0 -0.548905" quat="0.985436 0 0.170046 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0 0.5">
        <joint name="joint_1" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0648618 0.748937" pos="0.728904 0 0.0778459" quat="0.668508 0 -0.743705 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
        <site name="touch_site_1" size="0.071348 0.748937" pos="0.728904 0 0.0778459" quat="0.668508 0 -0.743705 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="1.47361 0 0.157379">
          <joint name="joint_1_0" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.126065 0.5583" pos="-0.218543 0 -0.435624" quat="0.973095 0 0.230406 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_1_0" size="0.138672 0.5583" pos="-0.218543 0 -0.435624" quat="0.973095 0 0.230406 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="-0.468893 0 -0.934647">
            <joint name="joint_1_0_0" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.155722 0.0909836" pos="-0.0359314 0 -0.0132322" quat="0.572025 0 -0.820236 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_1_0_0" size="0.171295 0.0909836" pos="-0.0359314 0 -0.0132322" quat="0.572025 0 -0.820236 0" type="capsule" rgba="0 0 0 0"/>
          </body>
          <body name="limb_1_0_1" pos="-0.468893 0 -0.934647">
            <joint name="joint_1_0_1" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_1_0_1" size="0.132421 0.578325" pos="0.430739 0 -0.278899" quat="0.878495 0 -0.477752 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_1_0_1" size="0.145663 0.578325" pos="0.430739 0 -0.278899" quat="0.878495 0 -0.477752 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
        <body name="limb_1_1" pos="1.47361 0 0.157379">
          <joint name="joint_1_1" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_1_1" size="0.128515 0.778738" pos="-0.435811 0 -0.543351" quat="0.943418 0 0.331605 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_1_1" size="0.141366 0.778738" pos="-0.435811 0 -0.543351" quat="0.943418 0 0.331605 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_1_0" pos="-0.923056 0 -1.15083">
            <joint name="joint_1_1_0" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_1_1_0" size="0.119399 0.756669" pos="-0.618098 0 -0.209225" quat="0.812597 0 0.582826 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_1_1_0" size="0.131339 0.756669" pos="-0.618098 0 -0.209225" quat="0.812597 0 0.582826 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
        <body name="limb_1_2" pos="1.47361 0 0.157379">
          <joint name="joint_1_2" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
          <geom name="limb_geom_1_2" size="0.155889 0.502667" pos="0.315374 0 -0.0550769" quat="0.765518 0 -0.643414 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
          <site name="touch_site_1_2" size="0.171478 0.502667" pos="0.315374 0 -0.0550769" quat="0.765518 0 -0.643414 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_2_0" pos="0.810547 0 -0.141554">
            <joint name="joint_1_2_0" range="-1.74533 1.74533" armature="0.1" axis="0 -1 0" limited="true"/>
            <geom name="limb_geom_1_2_0" size="0.134822 0.773291" pos="-0.676884 0 0.107973" quat="0.649029 0 0.760764 0" type="capsule" conaffinity="0" condim="1" margin="0.001" rgba="0.3 0.55 0.8 1"/>
            <site name="touch_site_1_2_0" size="0.148305 0.773291" pos="-0.676884 0 0.107973" quat="0.649029 0 0.760764 0" type="capsule" rgba="0 0 0 0"/>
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
    <exclude body1="limb_0_1" body2="limb_0_1_0"/>
    <exclude body1="limb_0_1" body2="limb_0_1_1"/>
    <exclude body1="limb_0_2" body2="limb_0_2_0"/>
    <exclude body1="limb_1_0" body2="limb_1_0_0"/>
    <exclude body1="limb_1_0" body2="limb_1_0_1"/>
    <exclude body1="limb_1_1" body2="limb_1_1_0"/>
    <exclude body1="limb_1_2" body2="limb_1_2_0"/>
  </contact>

  <actuator>
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="247.733"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="221.805"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="294.057"/>
    <general name="motor_0_1" joint="joint_0_1" ctrlrange="-1 1" ctrllimited="true" gear="230.899"/>
    <general name="motor_0_2" joint="joint_0_2" ctrlrange="-1 1" ctrllimited="true" gear="104.799"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="268.611"/>
    <general name="motor_1_1" joint="joint_1_1" ctrlrange="-1 1" ctrllimited="true" gear="258.533"/>
    <general name="motor_1_2" joint="joint_1_2" ctrlrange="-1 1" ctrllimited="true" gear="83.3702"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="207.361"/>
    <general name="motor_0_1_0" joint="joint_0_1_0" ctrlrange="-1 1" ctrllimited="true" gear="261.212"/>
    <general name="motor_0_1_1" joint="joint_0_1_1" ctrlrange="-1 1" ctrllimited="true" gear="238.561"/>
    <general name="motor_0_2_0" joint="joint_0_2_0" ctrlrange="-1 1" ctrllimited="true" gear="96.9814"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="231.33"/>
    <general name="motor_1_0_1" joint="joint_1_0_1" ctrlrange="-1 1" ctrllimited="true" gear="266.065"/>
    <general name="motor_1_1_0" joint="joint_1_1_0" ctrlrange="-1 1" ctrllimited="true" gear="245.651"/>
    <general name="motor_1_2_0" joint="joint_1_2_0" ctrlrange="-1 1" ctrllimited="true" gear="268.244"/>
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
    <touch site="touch_site_0_1_0" name="touch_0_1_0"/>
    <touch site="touch_site_0_1_1" name="touch_0_1_1"/>
    <touch site="touch_site_0_2_0" name="touch_0_2_0"/>
    <touch site="touch_site_1_0_0" name="touch_1_0_0"/>
    <touch site="touch_site_1_0_1" name="touch_1_0_1"/>
    <touch site="touch_site_1_1_0" name="touch_1_1_0"/>
    <touch site="touch_site_1_2_0" name="touch_1_2_0"/>
    <accelerometer site="imu" name="torso_accel"/>
    <gyro site="imu" name="torso_gyro"/>
    <velocimeter site="imu" name="torso_vel"/>
    <subtreeangmom body="torso" name="torso_angmom"/>
  </sensor>
</mujoco>
