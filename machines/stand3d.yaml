# yaml-language-server: $schema=../schemas/machine.schema.json
#
# A quiet stand of the 3D biped: one double-support pose held forever. As in the planar stand, both legs
# are stance legs, and both hips share the torques that hold the torso: its pitch, its roll (the lateral
# lean) and its heading.
version: 1
name: stand3d
description: >-
  Stand still on both feet, the 3D biped: legs straight, shins tilted slightly forward, torso upright
  sideways and facing +x.
model: biped3d
units: radians
symmetric: false
interpolation: hold
gains:
  torso: {kp: 1000, kd: 100}
  torso_roll: {kp: 1000, kd: 100}
  heading: {kp: 300, kd: 30}
  hip: {kp: 300, kd: 30}
  hip_roll: {kp: 300, kd: 30}
  hip_yaw: {kp: 100, kd: 10}
  knee: {kp: 300, kd: 30}
  ankle: {kp: 600, kd: 60}
  ankle_roll: {kp: 800, kd: 150}
states:
  - name: stand
    exit: never
    stance: both
    targets:
      torso: -0.03
      stance_knee: 0.0
      stance_ankle: 0.02
