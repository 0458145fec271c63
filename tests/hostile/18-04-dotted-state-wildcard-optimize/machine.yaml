# yaml-language-server: $schema=../schemas/machine.schema.json
#
# fsmtool's walk: SIMBICON's two-state walk (machines/simbicon_walk.yaml) retuned on biped2d for
# robustness. The numbers come from a CMA-ES search started at the published table, every candidate
# simulated on flat ground, over a 10 cm step down and a 10 degree slope down, under +-600 N torso
# pushes and with the composite's duration ramp (lift 0.3 -> 0.2 s), then retuned towards that table
# (softer knees) so that it also walks from a jostled start pose (scenarios/jostled-start.yaml): see
# docs/authoring.md.
version: 1
name: dotted
description: >-
  A two-state SIMBICON walk, mirrored: a timed lift with the swing knee tucked, then a reach that
  waits for touch-down. About 1.26 m/s on flat ground; rides out +-600 N pushes, 5 cm steps up and
  10 cm down, 5 degree slopes up and 10 degrees down. Shorter lift states make it faster.
model: biped2d
units: radians
symmetric: true        # half a cycle; played again mirrored with the right leg as stance
interpolation: hold    # SIMBICON: hold each key pose for the whole state
gains:
  torso: {kp: 394, kd: 39.4}  # world-frame servo, realised by the stance hip; walking needs no 1000/100
  hip: {kp: 378, kd: 37.8}    # the swing hip (world frame); the stance hip takes the torso torque
  knee: {kp: 338, kd: 33.8}  # near the paper's 300: a stiffer knee (430) fell from slightly jostled starts
  ankle: {kp: 239, kd: 23.9}  # softer than the paper's 300: the foot settles on slopes
states:
  - name: li.ft          # push off and swing the thigh forward, knee tucked to clear the ground
    duration: 0.3       # [s] sets the rhythm; the composite walk_run ramps it 0.3 -> 0.2 s to speed up
    exit: timeout
    stance: left
    balance: {cd: 0.0, cv: 0.261}  # speed feedback on the swing hip: damps speed changes after pushes
    targets:
      torso: 0.0238       # [rad] near upright; leaning forward (< 0) walks faster, back slower
      swing_hip: 0.502    # [rad] world frame: thigh forward
      swing_knee: -1.32  # [rad] tucked: the foot clears the ground (a step up too)
      swing_ankle: 0.211
      stance_knee: -0.118  # [rad] a slight bend absorbs the landing
      stance_ankle: 0.383  # [rad] toe up tilts the stance shin forward: pushes the body on
  - name: reach         # straighten the swing leg and wait for touch-down
    duration: 1.0       # [s] the longest wait; the state normally ends at touch-down
    exit: swing_contact
    stance: left
    balance: {cd: 1.94, cv: 0.0}  # foot placement against the body's lead over the stance ankle
    targets:
      torso: 0.0238
      swing_hip: -0.998   # [rad] aimed back; cd d is added, so the foot lands ahead when the body leads
      swing_knee: -0.0674
      swing_ankle: 0.148
      stance_knee: -0.146
      stance_ankle: 0.165
