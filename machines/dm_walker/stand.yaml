# yaml-language-server: $schema=../../schemas/machine.schema.json
#
# dm_control's planar walker (dm_control/suite/walker.xml, read from the installed package: install
# fsmtool[models]) standing still. The model is bound by name: its root joints rootx/rootz/rooty and
# each leg's hip, knee and ankle. Its leg hinges turn about -y like biped2d's; its root pitch rooty
# turns about +y, so fsmtool reads it with sign -1 (found from the axis; written here to show it).
version: 1
name: dm_walker_stand
description: >-
  Stand still on both feet on dm_control's planar walker (28.5 kg): legs straight, torso upright,
  plain joint PD. Holds 20 s and rides out 50 N torso shoves.
model:
  name: dm_walker
  package: dm_control
  mjcf: suite/walker.xml
  root: {forward: rootx, up: rootz, pitch: {joint: rooty, sign: -1}}
  legs:
    left: {hip: left_hip, knee: left_knee, ankle: left_ankle, foot: left_foot}
    right: {hip: right_hip, knee: right_knee, ankle: right_ankle, foot: right_foot}
units: radians
symmetric: false
interpolation: hold
gains:
  torso: {kp: 300, kd: 30}  # the torso is 10.7 of 28.5 kg: the paper's 300/30 holds it
  hip: {kp: 300, kd: 30}
  knee: {kp: 300, kd: 30}
  ankle: {kp: 100, kd: 10}  # the ankle motor gives 20 N m at most (gear 20 on ctrl -1..1)
states:
  - name: stand
    exit: never
    stance: both
    targets:
      torso: 0.0
      stance_knee: 0.0
      stance_ankle: 0.0
