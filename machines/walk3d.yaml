# yaml-language-server: $schema=../schemas/machine.schema.json
#
# SIMBICON's walk on the 3D biped: the planar walk's two states, mirrored, with the coronal and
# transverse planes added. Roll and yaw roles are outward-positive for whichever leg plays them, so the
# mirrored half needs no numbers of its own (docs/conventions.md, "In 3D").
version: 1
name: walk3d
description: >-
  A two-state SIMBICON walk on the 3D biped, mirrored: a timed lift with the swing knee tucked, then a
  reach that waits for touch-down; foot placement in both planes, the heading held by the stance hip.
  About 1.0 m/s; holds +-150 N x 0.2 s torso pushes every 3 s from the side, from the front and both in
  turn. Tuned by machines/searches/walk3d_robust.yaml from a first hand-written cut, then the heading's
  damping raised by hand (below).
model: biped3d
units: radians
symmetric: true
interpolation: hold
gains:
  torso: {kp: 476, kd: 41}
  hip: {kp: 291, kd: 37}
  knee: {kp: 325, kd: 27}
  ankle: {kp: 214, kd: 20}
  torso_roll: {kp: 267, kd: 32}  # the lateral lean, through the stance hip's roll (motor +-300 N m)
  # The heading, through the stance hip's rotation. 280/16 (the search's) is underdamped: after a push
  # the trunk swings in yaw, the hip rotation saturates at its 150 N m and the walker turns and falls;
  # 400/60 is about critically damped for the trunk's yaw inertia and holds every push scenario.
  heading: {kp: 400, kd: 60}
  hip_roll: {kp: 223, kd: 25}
  hip_yaw: {kp: 85, kd: 10}
  ankle_roll: {kp: 273, kd: 28}
states:
  - name: lift          # push off and swing the thigh forward, knee tucked to clear the ground
    duration: 0.296     # [s]
    exit: timeout
    stance: left
    # cv_lateral is what keeps the walk on its line: without it the body drifts 18 m sideways in 30 s
    balance: {cd: 0.0, cv: 0.253, cd_lateral: 0.0, cv_lateral: 0.322}
    targets:
      torso: 0.019
      swing_hip: 0.504      # [rad] world frame: thigh forward
      swing_knee: -1.302    # [rad] tucked
      swing_ankle: 0.206
      stance_knee: -0.117
      stance_ankle: 0.389
      swing_hip_roll: 0.059  # [rad] world frame, outward: the swing foot passes clear of the stance foot
  - name: reach         # straighten the swing leg and wait for touch-down
    duration: 1.0       # [s] the longest wait; the state normally ends at touch-down
    exit: swing_contact
    stance: left
    # foot placement in both planes: cd d forward on the swing hip's pitch, cd_lateral d_y on its roll
    balance: {cd: 1.842, cv: 0.0, cd_lateral: 0.49, cv_lateral: 0.148}
    targets:
      torso: 0.019
      swing_hip: -0.091     # [rad] SIMBICON's reach (biped3d's hip extends to -0.5 rad only)
      swing_knee: -0.074
      swing_ankle: 0.155
      stance_knee: -0.146
      stance_ankle: 0.162
      swing_hip_roll: 0.05
