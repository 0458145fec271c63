# yaml-language-server: $schema=../schemas/machine.schema.json
#
# fsmtool's walk: SIMBICON's two-state walk (machines/simbicon_walk.yaml) retuned on biped2d for
# robustness. The numbers come from a CMA-ES search started at the published table, every candidate
# simulated on flat ground, over a 10 cm step down and a 10 degree slope down, under +-600 N torso
# pushes and with the composite's duration ramp (lift 0.3 -> 0.2 s): see docs/authoring.md.
version: 1
name: walk
description: >-
  A two-state SIMBICON walk, mirrored: a timed lift with the swing knee tucked, then a reach that
  waits for touch-down. About 1.3 m/s on flat ground; rides out +-600 N pushes, 5 cm steps up and
  10 cm down, 5 degree slopes up and 10 degrees down. Shorter lift states make it faster.
model: biped2d
units: radians
symmetric: true        # half a cycle; played again mirrored with the right leg as stance
interpolation: hold    # SIMBICON: hold each key pose for the whole state
gains:
  torso: {kp: 440, kd: 44}   # the torso's world-frame servo, realised by the stance hip
  hip: {kp: 390, kd: 39}     # the swing hip (world frame); the stance hip takes the torso torque
  knee: {kp: 400, kd: 40}   # soft knees absorb the landing, e.g. after a step down
  ankle: {kp: 300, kd: 30}  # soft ankles let the foot settle flat on slopes
states:
  - name: lift          # push off and swing the thigh forward, knee tucked to clear the ground
    duration: 0.3       # [s] sets the rhythm; the composite walk_run ramps it 0.3 -> 0.2 s to speed up
    exit: timeout
    stance: left
    balance: {cd: 0.0, cv: 0.233}  # speed feedback on the swing hip: damps speed changes after pushes
    targets:
      torso: 0.009       # [rad] a slight forward lean sets the walking speed
      swing_hip: 0.499    # [rad] world frame: thigh forward
      swing_knee: -1.21  # [rad] tucked: foot clearance
      swing_ankle: 0.208
      stance_knee: -0.138
      stance_ankle: 0.367  # [rad] toe up tilts the stance shin forward: pushes the body on
  - name: reach         # straighten the swing leg and wait for touch-down
    duration: 1.0       # [s] the longest wait; the state normally ends at touch-down
    exit: swing_contact
    stance: left
    balance: {cd: 2.07, cv: 0.0}  # foot placement against the body's lead over the stance ankle
    targets:
      torso: 0.009
      swing_hip: -1.02   # [rad] aimed back; cd d is added, so the foot lands ahead when the body leads
      swing_knee: -0.059
      swing_ankle: 0.11
      stance_knee: -0.148
      stance_ankle: 0.176
