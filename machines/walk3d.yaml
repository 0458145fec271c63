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
  About 0.95 m/s; holds +-150 N x 0.2 s torso pushes every 3 s from the side, from the front and both in
  turn. Tuned by machines/searches/walk3d_robust.yaml (CMA-ES, 193 evaluations) from a hand-written
  cut whose heading damping had been raised by hand (below); the search's tiny 3D targets dropped.
model: biped3d
units: radians
symmetric: true
interpolation: hold
gains:
  torso: {kp: 513, kd: 40.2}
  hip: {kp: 364, kd: 28.3}
  knee: {kp: 306, kd: 36.7}
  ankle: {kp: 196, kd: 28.5}
  torso_roll: {kp: 235, kd: 39.3}  # the lateral lean, through the stance hip's roll (motor +-300 N m)
  # The heading, through the stance hip's rotation. Keep it well damped: at 280/16 the trunk swings in
  # yaw after a push, the hip rotation saturates at its 150 N m, and the walker turns and falls.
  heading: {kp: 287, kd: 56.3}
  hip_roll: {kp: 216, kd: 22.3}
  hip_yaw: {kp: 102, kd: 8.08}
  ankle_roll: {kp: 301, kd: 36.0}
states:
  - name: lift          # push off and swing the thigh forward, knee tucked to clear the ground
    duration: 0.287     # [s]
    exit: timeout
    stance: left
    # cv_lateral is what keeps the walk on its line: without it the body drifts 18 m sideways in 30 s
    balance: {cd: 0.0, cv: 0.205, cd_lateral: -0.167, cv_lateral: 0.302}
    targets:
      torso: 0.0141
      swing_hip: 0.506      # [rad] world frame: thigh forward
      swing_knee: -1.293    # [rad] tucked
      swing_ankle: 0.209
      stance_knee: -0.126
      stance_ankle: 0.388
      swing_hip_roll: 0.058  # [rad] world frame, outward: the swing foot passes clear of the stance foot
  - name: reach         # straighten the swing leg and wait for touch-down
    duration: 1.0       # [s] the longest wait; the state normally ends at touch-down
    exit: swing_contact
    stance: left
    # foot placement in both planes: cd d forward on the swing hip's pitch, cd_lateral d_y on its roll
    balance: {cd: 1.858, cv: 0.0, cd_lateral: 0.472, cv_lateral: 0.0296}
    targets:
      torso: 0.0249
      swing_hip: -0.0688    # [rad] SIMBICON's reach (biped3d's hip extends to -0.5 rad only)
      swing_knee: -0.0804
      swing_ankle: 0.156
      stance_knee: -0.130
      stance_ankle: 0.150
      swing_hip_roll: 0.0341
