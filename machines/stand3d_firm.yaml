# yaml-language-server: $schema=../schemas/machine.schema.json
#
# Issue 24's firm 3D stand: machines/stand3d.yaml with its feet rolled inward (stance_ankle_roll -0.1
# rad), softer but as damped ankle rolls (500/150 against 800/150) and a better damped trunk roll
# (1000/300 against 1000/100), found by hand (a grid of 20 s runs under the pushes below). stand3d's
# legs and pelvis form a parallelogram sideways that only the ankles' roll holds, and the ankle roll
# motors (+-150 N m) saturate: stand3d falls at 4.25 s under +-100 N x 0.1 s side pushes every second.
# With the feet rolled in the legs splay and the frame is no longer a parallelogram. Measured (20 s,
# pushes alternating left and right every 1 s, starting at 0.5, 1.0, 1.3 or 1.7 s): up at 100, 160
# and 180 N x 0.1 s; it falls at 200 N (stand3d.yaml falls at 100 N, and stand3d_firm with stand3d's
# ankle and trunk-roll gains at 180 N when the pushes start at 0.5 s). stand3d.yaml is kept as it was:
# its figures are golden.
version: 1
name: stand3d_firm
description: >-
  Stand still on both feet, the 3D biped, feet rolled inward so the legs splay: holds +-100 N x 0.1 s
  torso pushes from the side alternating every second for 20 s (measured up to 180 N; falls at
  200 N), and stand3d's front and side pushes of 100 N.
model: biped3d
units: radians
symmetric: false
interpolation: hold
gains:
  torso: {kp: 1000, kd: 100}
  torso_roll: {kp: 1000, kd: 300}    # stand3d: 1000/100; better damped against a push every second
  heading: {kp: 300, kd: 30}
  hip: {kp: 300, kd: 30}
  hip_roll: {kp: 300, kd: 30}
  hip_yaw: {kp: 100, kd: 10}
  knee: {kp: 300, kd: 30}
  ankle: {kp: 600, kd: 60}
  ankle_roll: {kp: 500, kd: 150}     # stand3d: 800/150; the motors saturate at +-150 N m either way
states:
  - name: stand
    exit: never
    stance: both
    targets:
      torso: -0.03
      stance_knee: 0.0
      stance_ankle: 0.02
      stance_ankle_roll: -0.1   # [rad] each foot rolled inward (outward is positive): the legs splay
