# yaml-language-server: $schema=../schemas/machine.schema.json
#
# fsmtool's run, after the course project: two short timed states played mirrored (four phases a
# cycle), a big swing and a stiff torso. The numbers come from a CMA-ES search started at a
# SIMBICON-style run, every candidate simulated at several state durations (the composite walk_run
# ramps them 0.28 -> 0.18 s): see docs/authoring.md.
version: 1
name: run
description: >-
  A symmetric two-state run with flight phases: throw the swing thigh far forward with the knee
  tucked, then half extend it to land while the stance leg pushes off. About 2.7 m/s with both feet
  off the ground 39 % of the time; runs at every state duration from 0.2 to 0.28 s.
model: biped2d
units: radians
symmetric: true        # stance left for a, b; then a, b again mirrored, stance right
interpolation: hold
gains:
  # The 70 kg torso sags forward at running speed with 300/30; it needs about 1000/100 or more.
  torso: {kp: 1140, kd: 114}
  hip: {kp: 490, kd: 49}
  knee: {kp: 550, kd: 55}   # the tucked swing knee asks for up to the 500 N m motor limit
  ankle: {kp: 190, kd: 19}
balance: {cd: -0.498, cv: 0.158}   # small: a large cv places the foot far ahead at 2+ m/s and brakes the run
states:
  - name: throw         # swing thigh far forward, knee tucked hard; the stance leg carries, straight
    duration: 0.26      # [s] timed: a swing_contact exit would end the state at the first touch,
                        # working against flight
    exit: timeout
    stance: left
    targets:
      torso: -0.027      # [rad] forward lean: sets the running speed more than anything else
      swing_hip: 1.69
      swing_knee: -2.5
      swing_ankle: 0.798
      stance_knee: 0.0
      stance_ankle: 0.15
  - name: land          # half extend the swing leg and bring the thigh back to land under the body
    duration: 0.26
    exit: timeout
    stance: left
    targets:
      torso: -0.027
      swing_hip: 0.358   # [rad] near vertical; more forward (0.4-0.6) makes stable backward runs!
      swing_knee: -1.09
      swing_ankle: 0.643
      stance_knee: 0.0
      stance_ankle: 0.262  # [rad] keep >= 0: a toe-down stance ankle (-0.3) also runs backwards
