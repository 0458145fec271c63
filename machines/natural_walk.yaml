# yaml-language-server: $schema=../schemas/machine.schema.json
#
# A planar walk that looks human (issue 20): a stride of about 1 s, toe-off near 58 % and double support
# near 17 % of the cycle, the thigh, knee and ankle following adult gait curves. Three states per step,
# played mirrored, targets blended linearly across each state; found from hand-written key poses by four
# CMA-ES stages (machines/searches/natural_walk_1.yaml ... _3.yaml on flat ground for the shape, then
# machines/searches/natural_walk.yaml under pushes and 5 cm steps): docs/authoring.md, "A natural walk".
version: 1
name: natural_walk
description: >-
  A human-like planar walk: loading response with the trailing leg's push-off (double support), swing
  with a flexed, softly driven knee, reach to a nearly straight-kneed heel strike; SIMBICON foot
  placement on the swing hip. About 1.3 m/s at 120 steps/min; holds +-300 N x 0.1 s pushes every 4 s and
  5 cm steps up and down.
model: biped2d
units: radians
symmetric: true        # half a cycle (heel strike of the left foot to that of the right), then mirrored
interpolation: linear  # each state's key pose blends into the next one's over the state's duration
feasibility:
  ground_tolerance: 0.08  # [m] in 'load' the trailing ('swing') foot is still on the ground, pushing off
balance: {cd: 0.0, cv: 0.0}  # no foot placement while the trailing foot pushes off; see 'swing', 'reach'
gains:
  torso: {kp: 421.26, kd: 60}
  hip: {kp: 181.55, kd: 30}         # the swing hip (world frame); the stance hip takes the torso's torque
  knee: {kp: 145.8, kd: 15}        # soft: the swing knee flexes and extends nearly passively
  ankle: {kp: 214.25, kd: 20}
  stance_knee: {kp: 446.93, kd: 40}  # stiffer: the stance knee carries the body
  stance_ankle: {kp: 556.12, kd: 30}
states:
  # loading response and pre-swing (0-12 % of the cycle): the leading (stance) leg takes the weight with
  # its knee bending, while the trailing leg, still on the ground, plantarflexes hard (push-off) and
  # its thigh is driven forward: double support
  - name: load
    duration: 0.12283  # [s]
    exit: timeout
    stance: left
    gains:
      swing_ankle: {kp: 376.26, kd: 20}  # the push-off: stiffer than the default ankle
    targets: {torso: -0.21244, swing_hip: 0.13908, swing_knee: -0.00017045, swing_ankle: -0.29541,
              stance_knee: -0.47371, stance_ankle: 0.08963}
  # initial and mid swing (12-38 %): the swing thigh forward with the knee flexing to about 60 degrees,
  # the stance leg straightening as the body rolls over its foot
  - name: swing
    duration: 0.29234  # [s]
    exit: timeout
    stance: left
    balance: {cd: 1.1175, cv: 0.33632}  # SIMBICON foot placement: against the lead d [m] and speed v [m/s]
    gains:
      swing_ankle: {kp: 158.86, kd: 20}  # soft: the foot hangs plantarflexed after toe-off
    targets: {torso: -0.18703, swing_hip: 0.85152, swing_knee: -1.3979, swing_ankle: -0.29813,
              stance_knee: -0.039839, stance_ankle: 0.069156}
  # terminal swing and terminal stance (38-50 %): the swing knee extends and the thigh is aimed at the
  # landing point (the balance terms added), the toe lifts for the heel strike; ends at touch-down,
  # which starts the mirrored 'load'
  - name: reach
    duration: 0.31074  # [s] the longest wait for touch-down
    exit: swing_contact
    stance: left
    balance: {cd: 0.50294, cv: -0.1737}
    targets: {torso: -0.00063288, swing_hip: -0.25714, swing_knee: -0.028232, swing_ankle: 0.26727,
              stance_knee: -0.14932, stance_ankle: 0.35955}
