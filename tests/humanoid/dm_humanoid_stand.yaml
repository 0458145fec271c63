# yaml-language-server: $schema=../../schemas/machine.schema.json
#
# dm_control 1.0.52's humanoid (dm_control/suite/humanoid.xml, read from the installed package) standing:
# the binding of a stock humanoid (issue 22) that tests/test_stated_joints.py holds to. Its root is a free
# joint; its 9 abdomen and arm hinges are held (back straight, arms as the model has them); it starts 0.21 m
# in the air at its qpos0, so it is put on the ground. Its pelvis sits 0.008 rad pitched on its torso
# (two quat="1 0 -.002 0"), so the ankles' zero is offset to keep the feet flat; its ankle_x hinges turn
# about (1, 0, 0.5), 0.47 rad from +x, hence the axis tolerance.
version: 1
name: dm_humanoid_stand
description: >-
  Stand still on both feet on dm_control's humanoid (40.8 kg): legs straight, back straight, arms held,
  the shins 0.02 rad back so that the centre of mass sits over the ankles (20 N m ankle motors).
model:
  name: dm_humanoid
  package: dm_control
  mjcf: suite/humanoid.xml
  root: {free: root}
  torso: torso
  axis_tolerance: 0.48
  legs:
    left: {hip: left_hip_y, knee: left_knee, ankle: {joint: left_ankle_y, offset: 0.008},
           hip_roll: left_hip_x, ankle_roll: left_ankle_x, hip_yaw: left_hip_z, foot: left_foot}
    right: {hip: right_hip_y, knee: right_knee, ankle: {joint: right_ankle_y, offset: 0.008},
            hip_roll: right_hip_x, ankle_roll: right_ankle_x, hip_yaw: right_hip_z, foot: right_foot}
  held:
    - {joint: abdomen_z, kp: 200, kd: 20}
    - {joint: abdomen_y, kp: 200, kd: 20}
    - {joint: abdomen_x, kp: 200, kd: 20}
    - {joint: right_shoulder1, kp: 50, kd: 5}
    - {joint: right_shoulder2, kp: 50, kd: 5}
    - {joint: right_elbow, kp: 50, kd: 5}
    - {joint: left_shoulder1, kp: 50, kd: 5}
    - {joint: left_shoulder2, kp: 50, kd: 5}
    - {joint: left_elbow, kp: 50, kd: 5}
  start: {on_ground: true}
units: radians
symmetric: false
interpolation: hold
gains:
  torso: {kp: 300, kd: 30}
  torso_roll: {kp: 300, kd: 30}
  heading: {kp: 100, kd: 10}
  hip: {kp: 200, kd: 20}
  hip_roll: {kp: 200, kd: 20}
  hip_yaw: {kp: 50, kd: 5}
  knee: {kp: 200, kd: 20}
  # an inverted pendulum of m g h = 400 N x 0.85 m = 340 N m/rad needs a stiffer ankle (100 fell in 1.8 s);
  # kd stays below 2 I / dt = 9.8 N m s/rad at the model's 5 ms step
  ankle: {kp: 600, kd: 8}
  ankle_roll: {kp: 300, kd: 5}
states:
  - name: stand
    exit: never
    stance: both
    targets:
      torso: 0.0
      stance_knee: 0.0
      stance_ankle: -0.02
