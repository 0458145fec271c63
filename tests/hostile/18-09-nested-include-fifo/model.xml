<mujoco model="biped2d">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.0005" gravity="0 0 -9.81"/>

  <visual>
    <global offwidth="1280" offheight="720"/>
    <quality shadowsize="0"/>
  </visual>

  <default>
        <joint armature="0.05" damping="0"/>
        <geom contype="2" conaffinity="1" friction="1 0.005 0.0001" rgba="0.75 0.6 0.45 1"/>
    <motor ctrllimited="true"/>
  </default>

  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.55 0.7 0.9" rgb2="0.95 0.97 1"
             width="64" height="64"/>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.82 0.85 0.88" rgb2="0.68 0.72 0.76"
             width="256" height="256"/>
    <material name="grid" texture="grid" texrepeat="40 4" reflectance="0"/>
  </asset>

  <include file="sub/parts.xml"/>
  <worldbody>
    <light name="sun" pos="0 -3 6" dir="0 0.4 -1" directional="true" castshadow="false"/>
    <geom name="floor" type="plane" size="100 2 0.1" material="grid" contype="1" conaffinity="2"
          rgba="1 1 1 1"/>

    <body name="torso" pos="0 0 0.95">
      <camera name="follow" mode="trackcom" pos="0 -4 0.1" xyaxes="1 0 0 0 0 1"/>
      <joint name="root_x" type="slide" axis="1 0 0" armature="0"/>
      <joint name="root_z" type="slide" axis="0 0 1" armature="0"/>
      <joint name="root_pitch" type="hinge" axis="0 -1 0" armature="0"/>
      <inertial pos="0 0 0.24" mass="70" diaginertia="1.6 1.6 0.4"/>
      <geom name="torso" type="capsule" fromto="0 0 0.08 0 0 0.52" size="0.12" rgba="0.35 0.5 0.7 1"/>

      <body name="thigh_l" pos="0 0.1 0">
        <joint name="hip_l" type="hinge" axis="0 -1 0" range="-1.2 2.2"/>
        <inertial pos="0 0 -0.225" mass="5" diaginertia="0.085 0.085 0.01"/>
        <geom name="thigh_l" type="capsule" fromto="0 0 -0.02 0 0 -0.43" size="0.05"/>
        <body name="shank_l" pos="0 0 -0.45">
          <joint name="knee_l" type="hinge" axis="0 -1 0" range="-2.6 0"/>
          <inertial pos="0 0 -0.225" mass="4" diaginertia="0.068 0.068 0.005"/>
          <geom name="shank_l" type="capsule" fromto="0 0 -0.02 0 0 -0.41" size="0.04"/>
          <body name="foot_l" pos="0 0 -0.45">
            <joint name="ankle_l" type="hinge" axis="0 -1 0" range="-0.9 0.9"/>
            <site name="ankle_l" pos="0 0 0" size="0.02"/>
            <inertial pos="0.05 0 -0.03" mass="1" diaginertia="0.004 0.004 0.004"/>
            <geom name="foot_l" type="box" pos="0.05 0 -0.03" size="0.1 0.05 0.02" rgba="0.3 0.3 0.3 1"/>
          </body>
        </body>
      </body>

      <body name="thigh_r" pos="0 -0.1 0">
        <joint name="hip_r" type="hinge" axis="0 -1 0" range="-1.2 2.2"/>
        <inertial pos="0 0 -0.225" mass="5" diaginertia="0.085 0.085 0.01"/>
        <geom name="thigh_r" type="capsule" fromto="0 0 -0.02 0 0 -0.43" size="0.05"
              rgba="0.85 0.7 0.55 1"/>
        <body name="shank_r" pos="0 0 -0.45">
          <joint name="knee_r" type="hinge" axis="0 -1 0" range="-2.6 0"/>
          <inertial pos="0 0 -0.225" mass="4" diaginertia="0.068 0.068 0.005"/>
          <geom name="shank_r" type="capsule" fromto="0 0 -0.02 0 0 -0.41" size="0.04"
                rgba="0.85 0.7 0.55 1"/>
          <body name="foot_r" pos="0 0 -0.45">
            <joint name="ankle_r" type="hinge" axis="0 -1 0" range="-0.9 0.9"/>
            <site name="ankle_r" pos="0 0 0" size="0.02"/>
            <inertial pos="0.05 0 -0.03" mass="1" diaginertia="0.004 0.004 0.004"/>
            <geom name="foot_r" type="box" pos="0.05 0 -0.03" size="0.1 0.05 0.02" rgba="0.4 0.4 0.4 1"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <motor name="hip_l" joint="hip_l" ctrlrange="-500 500"/>
    <motor name="hip_r" joint="hip_r" ctrlrange="-500 500"/>
    <motor name="knee_l" joint="knee_l" ctrlrange="-500 500"/>
    <motor name="knee_r" joint="knee_r" ctrlrange="-500 500"/>
    <motor name="ankle_l" joint="ankle_l" ctrlrange="-300 300"/>
    <motor name="ankle_r" joint="ankle_r" ctrlrange="-300 300"/>
  </actuator>

  <sensor>
        <contact name="contact_foot_l" body1="foot_l" body2="world" data="found"/>
    <contact name="contact_foot_r" body1="foot_r" body2="world" data="found"/>
    <contact name="contact_torso" body1="torso" body2="world" data="found"/>
    <contact name="contact_thigh_l" body1="thigh_l" body2="world" data="found"/>
    <contact name="contact_thigh_r" body1="thigh_r" body2="world" data="found"/>
    <contact name="contact_shank_l" body1="shank_l" body2="world" data="found"/>
    <contact name="contact_shank_r" body1="shank_r" body2="world" data="found"/>
    <subtreecom name="com" body="torso"/>
    <subtreelinvel name="com_vel" body="torso"/>
    <framepos name="ankle_l" objtype="site" objname="ankle_l"/>
    <framepos name="ankle_r" objtype="site" objname="ankle_r"/>
  </sensor>
</mujoco>
