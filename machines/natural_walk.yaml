# yaml-language-server: $schema=../schemas/machine.schema.json
#
# A planar walk that looks human (issue 20): a stride of about 1 s, toe-off near 58 % and double support
# near 15 % of the cycle, the thigh and knee following the human reference curves closely (the ankle less). Three states per step,
# played mirrored, targets blended linearly across each state; found from hand-written key poses by four
# CMA-ES stages (machines/searches/natural_walk_1.yaml ... _3.yaml on flat ground for the shape, then
# machines/searches/natural_walk.yaml under pushes and 5 cm steps): docs/authoring.md, "A natural walk".
# The numbers are evaluation 371 (generation 24) of that last search, chosen over its best by training
# cost (evaluation 308, which over 30 s walks 1.46 m/s with toe-off at 56.7 % and double support at
# 13.7 %, outside the bands) and over its other top candidates for holding more of the must-hold figures;
# it crosses 5 cm steps at 11 of 12 points of the stride tried and every push phase tried.
version: 1
name: natural_walk
description: >-
  A human-like planar walk: loading response with the trailing leg's push-off (double support), swing
  with a flexed, softly driven knee, reach to a nearly straight-kneed heel strike; SIMBICON foot
  placement on the swing hip. About 1.34 m/s at 123 steps/min; holds +-300 N x 0.1 s pushes every 4 s and
  5 cm steps up and down.
model: biped2d
units: radians
symmetric: true        # half a cycle (heel strike of the left foot to that of the right), then mirrored
interpolation: linear  # each state's key pose blends into the next one's over the state's duration
feasibility:
  ground_tolerance: 0.08  # [m] in 'load' the trailing ('swing') foot is still on the ground, pushing off
balance: {cd: 0.0, cv: 0.0}  # no foot placement while the trailing foot pushes off; see 'swing', 'reach'
gains:
  torso: {kp: 556.14, kd: 60}
  hip: {kp: 181.33, kd: 30}         # the swing hip (world frame); the stance hip takes the torso's torque
  knee: {kp: 148.07, kd: 15}        # soft: the swing knee flexes and extends nearly passively
  ankle: {kp: 177.14, kd: 20}
  stance_knee: {kp: 564.01, kd: 40}  # stiffer: the stance knee carries the body
  stance_ankle: {kp: 622.36, kd: 30}
states:
  # loading response and pre-swing (0-12 % of the cycle): the leading (stance) leg takes the weight with
  # its knee bending, while the trailing leg, still on the ground, plantarflexes hard (push-off) and
  # its thigh is driven forward: double support
  - name: load
    duration: 0.11501  # [s]
    exit: timeout
    stance: left
    gains:
      swing_ankle: {kp: 388.64, kd: 20}  # the push-off: stiffer than the default ankle
    targets: {torso: -0.16146, swing_hip: 0.10944, swing_knee: -0.11839, swing_ankle: -0.25133,
              stance_knee: -0.5045, stance_ankle: 0.14617}
  # initial and mid swing (12-38 %): the swing thigh forward with the knee flexing to about 60 degrees,
  # the stance leg straightening as the body rolls over its foot
  - name: swing
    duration: 0.28265  # [s]
    exit: timeout
    stance: left
    balance: {cd: 0.87041, cv: 0.4934}  # SIMBICON foot placement: against the lead d [m] and speed v [m/s]
    gains:
      swing_ankle: {kp: 180.07, kd: 20}  # soft: the foot hangs plantarflexed after toe-off
    targets: {torso: -0.16097, swing_hip: 0.79483, swing_knee: -1.5779, swing_ankle: -0.35351,
              stance_knee: -0.089108, stance_ankle: -0.0022793}
  # terminal swing and terminal stance (38-50 %): the swing knee extends and the thigh is aimed at the
  # landing point (the balance terms added), the toe lifts for the heel strike; ends at touch-down,
  # which starts the mirrored 'load'
  - name: reach
    duration: 0.29741  # [s] the longest wait for touch-down
    exit: swing_contact
    stance: left
    balance: {cd: 0.41875, cv: -0.27879}
    targets: {torso: 0.048475, swing_hip: -0.28517, swing_knee: -0.1105, swing_ankle: 0.27888,
              stance_knee: -0.17919, stance_ankle: 0.35393}
