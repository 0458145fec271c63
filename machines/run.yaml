# yaml-language-server: $schema=../schemas/machine.schema.json
#
# fsmtool's run, after the course project: two short timed states played mirrored (four phases a
# cycle), a very large swing and a stiff torso. The numbers come from CMA-ES searches started at a
# SIMBICON-style run; every candidate was simulated at state durations of 0.19, 0.23 and 0.28 s (the
# composite walk_run ramps them 0.28 -> 0.18 s), under +-200 N torso pushes and over a 5 cm step up:
# see docs/authoring.md. It runs from rest at every duration from 0.18 to 0.28 s.
version: 1
name: run
description: >-
  A symmetric two-state run with flight phases: throw the swing thigh far forward with the knee
  tucked, then half extend the leg to land while the stance leg pushes off. About 2.7 m/s with both
  feet off the ground a third of the time; rides out +-200 N torso pushes and 5 cm steps up or down.
model: biped2d
units: radians
symmetric: true        # throw, land with the left leg as stance; then both again mirrored
interpolation: hold
gains:
  # At running speed the 70 kg torso sags far forward with 300/30: it needs about 1000/100.
  torso: {kp: 910, kd: 91}
  hip: {kp: 440, kd: 44}
  # The hard tuck of the swing knee asks for the full 500 N m of the knee motor.
  knee: {kp: 540, kd: 54}
  # Soft ankles: the foot lands at speed and must settle flat without bouncing the body.
  ankle: {kp: 190, kd: 19}
# Speed feedback (cv) damps the running speed; the small negative cd places the foot slightly less far
# ahead when the body leads, which keeps the run from braking itself into a walk. A cv much above 0.2
# places the foot so far ahead at 2+ m/s that the run stalls.
balance: {cd: -0.373, cv: 0.138}
states:
  - name: throw         # swing thigh far forward, knee tucked hard; the stance leg carries, straight
    duration: 0.26      # [s] timed, not swing_contact: a contact exit would end the state at the
                        # first touch and work against flight. 0.22-0.24 s runs faster (3 m/s).
    exit: timeout
    stance: left
    targets:
      torso: 0.087      # [rad] slightly back: the violent forward swing pitches the torso forward
      swing_hip: 1.72   # [rad] world frame: far forward; the jump from land's 0.37 drives the body on
      swing_knee: -2.33 # [rad] tucked hard: the shank swings through fast and clears the ground
      swing_ankle: 0.703
      stance_knee: -0.038
      stance_ankle: 0.073
  - name: land          # half extend the swing leg, thigh back near vertical, to land under the body
    duration: 0.26
    exit: timeout
    stance: left
    targets:
      torso: 0.087
      swing_hip: 0.368  # [rad] the landing leg just ahead of the hip
      swing_knee: -1.15 # [rad] still bent: the landing is absorbed by the knee, not the torso
      swing_ankle: 0.741
      stance_knee: 0.0  # [rad] straight: the stance leg pushes off to the end of the state
      stance_ankle: 0.162
