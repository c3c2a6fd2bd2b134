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
    <body name="torso" pos="0 0 0.964758">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.25" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1" density="500"/>
      <site name="imu" size="0.01"/>
      <body name="limb_0" pos="0.25 0 0">
        <joint name="joint_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.109487 -0.993988 0" limited="true"/>
        <geom name="limb_geom_0" size="0.0917215 0.375263" pos="-0.163086 -0.0179637 -0.0820362" quat="0.850651 -0.0575605 0.522571 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_0" size="0.100894 0.375263" pos="-0.163086 -0.0179637 -0.0820362" quat="0.850651 -0.0575605 0.522571 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_0_0" pos="-0.496713 -0.0547124 -0.249859">
          <joint name="joint_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.307226 -0.951636 0" limited="true"/>
          <geom name="limb_geom_0_0" size="0.0311017 0.289081" pos="-0.224754 -0.0725597 -0.118088" quat="0.850651 -0.161518 0.500305 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_0_0" size="0.0342119 0.289081" pos="-0.224754 -0.0725597 -0.118088" quat="0.850651 -0.161518 0.500305 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_0_0_0" pos="-0.470811 -0.151997 -0.247369">
            <joint name="joint_0_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.997375 -0.0724111 0" limited="true"/>
            <geom name="limb_geom_0_0_0" size="0.0322464 0.284591" pos="-0.0119086 -0.164026 -0.082229" quat="0.850651 -0.524351 0.0380687 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_0_0_0" size="0.035471 0.284591" pos="-0.0119086 -0.164026 -0.082229" quat="0.850651 -0.524351 0.0380687 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_1" pos="0 0.25 0">
        <joint name="joint_1" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.993391 0.114784 0" limited="true"/>
        <geom name="limb_geom_1" size="0.0758347 0.341745" pos="0.0222036 -0.19216 -0.0967191" quat="0.850651 -0.522256 -0.0603454 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_1" size="0.0834182 0.341745" pos="0.0222036 -0.19216 -0.0967191" quat="0.850651 -0.522256 -0.0603454 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_1_0" pos="0.0572891 -0.495806 -0.249552">
          <joint name="joint_1_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.800379 -0.599494 0" limited="true"/>
          <geom name="limb_geom_1_0" size="0.0339006 0.31589" pos="-0.129324 0.172659 -0.107861" quat="0.850651 0.420784 0.315173 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_1_0" size="0.0372907 0.31589" pos="-0.129324 0.172659 -0.107861" quat="0.850651 0.420784 0.315173 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_1_0_0" pos="-0.298705 0.398799 -0.249131">
            <joint name="joint_1_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.901065 -0.433685 0" limited="true"/>
            <geom name="limb_geom_1_0_0" size="0.0372588 0.257602" pos="-0.0985445 0.204745 -0.113613" quat="0.850651 0.473718 0.228002 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_1_0_0" size="0.0409847 0.257602" pos="-0.0985445 0.204745 -0.113613" quat="0.850651 0.473718 0.228002 0" type="capsule" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>
      <body name="limb_2" pos="-0.25 0 0">
        <joint name="joint_2" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="0.757917 -0.652351 0" limited="true"/>
        <geom name="limb_geom_2" size="0.0761177 0.290547" pos="-0.0763018 -0.0886492 -0.0584822" quat="0.850651 -0.39846 0.342961 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_2" size="0.0837295 0.290547" pos="-0.0763018 -0.0886492 -0.0584822" quat="0.850651 -0.39846 0.342961 0" type="capsule" rgba="0 0 0 0"/>
      </body>
      <body name="limb_3" pos="0 -0.25 0">
        <joint name="joint_3" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.975663 0.219277 0" limited="true"/>
        <geom name="limb_geom_3" size="0.0944074 0.303927" pos="0.0296724 0.132026 -0.0676598" quat="0.850651 0.512936 -0.115281 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
        <site name="touch_site_3" size="0.103848 0.303927" pos="0.0296724 0.132026 -0.0676598" quat="0.850651 0.512936 -0.115281 0" type="capsule" rgba="0 0 0 0"/>
        <body name="limb_3_0" pos="0.0892807 0.397251 -0.20358">
          <joint name="joint_3_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.963352 -0.268241 0" limited="true"/>
          <geom name="limb_geom_3_0" size="0.0433347 0.264818" pos="-0.0587613 0.211033 -0.109531" quat="0.850651 0.506464 0.141023 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
          <site name="touch_site_3_0" size="0.0476682 0.264818" pos="-0.0587613 0.211033 -0.109531" quat="0.850651 0.506464 0.141023 0" type="capsule" rgba="0 0 0 0"/>
          <body name="limb_3_0_0" pos="-0.122297 0.439213 -0.227961">
            <joint name="joint_3_0_0" solimplimit="0 0.99 0.01" stiffness="1" range="-1.0472 1.0472" armature="1" damping="1" axis="-0.950032 -0.312152 0" limited="true"/>
            <geom name="limb_geom_3_0_0" size="0.0360733 0.282294" pos="-0.0735386 0.223814 -0.117793" quat="0.850651 0.499461 0.164108 0" type="capsule" conaffinity="0" friction="0.7 0.1 0.1" rgba="0.3 0.55 0.8 1" density="500"/>
            <site name="touch_site_3_0_0" size="0.0396806 0.282294" pos="-0.0735386 0.223814 -0.117793" quat="0.850651 0.499461 0.164108 0" type="capsule" rgba="0 0 0 0"/>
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
    <exclude body1="limb_0_0" body2="limb_0_0_0"/>
    <exclude body1="limb_1_0" body2="limb_1_0_0"/>
    <exclude body1="limb_3_0" body2="limb_3_0_0"/>
  </contact>

  <actuator>
    <general name="motor_0" joint="joint_0" ctrlrange="-1 1" ctrllimited="true" gear="361.315"/>
    <general name="motor_1" joint="joint_1" ctrlrange="-1 1" ctrllimited="true" gear="364.833"/>
    <general name="motor_2" joint="joint_2" ctrlrange="-1 1" ctrllimited="true" gear="352.23"/>
    <general name="motor_3" joint="joint_3" ctrlrange="-1 1" ctrllimited="true" gear="387.502"/>
    <general name="motor_0_0" joint="joint_0_0" ctrlrange="-1 1" ctrllimited="true" gear="388.655"/>
    <general name="motor_1_0" joint="joint_1_0" ctrlrange="-1 1" ctrllimited="true" gear="379.568"/>
    <general name="motor_3_0" joint="joint_3_0" ctrlrange="-1 1" ctrllimited="true" gear="62.6813"/>
    <general name="motor_0_0_0" joint="joint_0_0_0" ctrlrange="-1 1" ctrllimited="true" gear="357.559"/>
    <general name="motor_1_0_0" joint="joint_1_0_0" ctrlrange="-1 1" ctrllimited="true" gear="276.666"/>
    <general name="motor_3_0_0" joint="joint_3_0_0" ctrlrange="-1 1" ctrllimited="true" gear="275.436"/>
  </actuator>

  <sensor>
    <touch site="touch_site_0" name="touch_0"/>
    <touch site="touch_site_1" name="touch_1"/>
    <touch site="touch_site_2" name="touch_2"/>
    <touch site="touch_site_3" name="touch_3"/>
    <touch site="touch_site_0_0" name="touch_0_0"/>
    <touch site="touch_site_1_0" name="touch_1_0"/>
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
