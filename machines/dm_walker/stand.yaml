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
  plain joint PD, shins tilted a little forward. Holds 20 s (drift 0.04 m with +-50 N x 0.1 s torso
  shoves every 2 s); rides out single torso shoves from -60 to +60 N (falls at -70 and +70 N).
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
  # the ankle motor gives 20 N m at most (gear 20 on ctrl -1..1), so 0.1 rad of lean saturates it;
  # 100/10 fell under a -20 N shove, 200/20 holds -60 N; kd stays below 30, where the model's 2.5 ms
  # Euler step makes the ankle chatter
  ankle: {kp: 200, kd: 20}
states:
  - name: stand
    exit: never
    stance: both
    targets:
      # The foot reaches 0.21 m ahead of the ankle but only 0.09 m behind it: with every target 0 the
      # centre of mass sits near the foot's back edge and a -20 N shove tips the walker over backwards.
      # Toe up by 0.03 rad tilts the shins forward and a slight forward lean of the torso moves the
      # centre of mass ahead of the ankles (a grid over 0..0.09 rad and 0..-0.1 rad, pushed +-50..80 N)
      torso: -0.03
      stance_knee: 0.0      # straight, resting on the knee's joint limit
      stance_ankle: 0.03
