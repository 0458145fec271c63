# yaml-language-server: $schema=../../../schemas/machine.schema.json
#
# The hand-written start of the natural walk's search chain (docs/authoring.md, "A natural walk"): three
# states per step, key poses read off adult gait curves at the states' boundaries. It falls backwards at
# 1.4 s; machines/searches/natural_walk_1.yaml starts from it.
version: 1
name: natural_walk_start
description: >-
  A planar walk with human timing and joint curves: three states per step (loading with the trailing
  leg's push-off, swing, reach to heel strike), linear blends between key poses read from adult gait data.
model: biped2d
units: degrees
symmetric: true
interpolation: linear
gains:
  torso: {kp: 600, kd: 60}
  hip: {kp: 300, kd: 30}
  knee: {kp: 150, kd: 15}
  ankle: {kp: 200, kd: 20}
  stance_knee: {kp: 400, kd: 40}
  stance_ankle: {kp: 300, kd: 30}
balance: {cd: 0, cv: 0}
states:
  - name: load
    duration: 0.13
    exit: timeout
    stance: left
    targets:
      torso: -3
      swing_hip: -12
      swing_knee: -35
      swing_ankle: -18
      stance_knee: -15
      stance_ankle: -2
  - name: swing
    duration: 0.25
    exit: timeout
    stance: left
    balance: {cd: 30, cv: 10}
    targets:
      torso: -3
      swing_hip: 20
      swing_knee: -60
      swing_ankle: 0
      stance_knee: -6
      stance_ankle: 8
  - name: reach
    duration: 0.2
    exit: swing_contact
    stance: left
    balance: {cd: 30, cv: 10}
    targets:
      torso: -3
      swing_hip: 15
      swing_knee: -5
      swing_ankle: 0
      stance_knee: -8
      stance_ankle: 10
