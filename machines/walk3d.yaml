# yaml-language-server: $schema=../schemas/machine.schema.json
#
# SIMBICON's walk on the 3D biped: the planar walk's two states, mirrored, with the coronal plane added.
version: 1
name: walk3d
description: >-
  A two-state SIMBICON walk on the 3D biped, mirrored: a timed lift with the swing knee tucked, then a
  reach that waits for touch-down; foot placement in both planes.
model: biped3d
units: radians
symmetric: true
interpolation: hold
gains:
  torso: {kp: 400, kd: 40}
  torso_roll: {kp: 400, kd: 40}
  heading: {kp: 200, kd: 20}
  hip: {kp: 380, kd: 38}
  hip_roll: {kp: 300, kd: 30}
  hip_yaw: {kp: 100, kd: 10}
  knee: {kp: 340, kd: 34}
  ankle: {kp: 240, kd: 24}
  ankle_roll: {kp: 300, kd: 30}
states:
  - name: lift
    duration: 0.3
    exit: timeout
    stance: left
    balance: {cd: 0.0, cv: 0.26, cd_lateral: 0.0, cv_lateral: 0.3}
    targets:
      torso: 0.02
      swing_hip: 0.5
      swing_knee: -1.3
      swing_ankle: 0.2
      stance_knee: -0.12
      stance_ankle: 0.38
      swing_hip_roll: 0.05
  - name: reach
    duration: 1.0
    exit: swing_contact
    stance: left
    balance: {cd: 1.9, cv: 0.0, cd_lateral: 0.5, cv_lateral: 0.0}
    targets:
      torso: 0.02
      swing_hip: -0.1
      swing_knee: -0.07
      swing_ankle: 0.15
      stance_knee: -0.15
      stance_ankle: 0.16
      swing_hip_roll: 0.05
