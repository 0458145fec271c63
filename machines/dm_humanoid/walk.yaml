# yaml-language-server: $schema=../../schemas/machine.schema.json
#
# A SIMBICON walk on dm_control 1.0.52's humanoid (dm_control/suite/humanoid.xml, read from the installed
# package, not copied), bound like stand.yaml but with the legs parallel at the start (no splay) and the
# tests' stand's held joints (abdomen 200/20, arms 50/5 where the model has them). The structure is
# walk3d.yaml's: a timed lift with the swing knee tucked, then a reach that waits for touch-down, played
# mirrored, with SIMBICON's balance feedback in both planes. The numbers come from a throwaway random
# search (about 3300 candidates over every gain, target, the lift's duration and the balance terms,
# ranges scaled from walk3d to the humanoid's 20-120 N m motors), each run 30 s from rest, scored by not
# falling, then speed (up to 0.9 m/s), lateral and heading drift; this is the best non-faller with a
# lateral drift under 1 m. Issue 22's must-holds it does NOT meet: mean speed >= 0.8 m/s (it walks
# 0.34 m/s) and +-100 N x 0.2 s side pushes every 3 s (it falls at the first, 3.9 s).
version: 1
name: dm_humanoid_walk
description: >-
  A two-state SIMBICON walk, mirrored, on dm_control's humanoid (40.8 kg), arms and back held. Measured
  on the numpy step, from rest on flat ground: 30 s no fall, 10.1 m (0.34 m/s), 95 steps, lateral drift
  0.22 m, heading drift 1.4 deg; 60 s no fall (20.4 m). Falls under +-100 N x 0.2 s torso pushes from the
  side (at the first, 3.9 s): slow and not push-robust, not yet issue 22's walk.
model:
  name: dm_humanoid
  package: dm_control
  mjcf: suite/humanoid.xml
  root: {free: root}
  torso: torso
  axis_tolerance: 0.48
  legs:
    left: {hip: left_hip_y, knee: left_knee, ankle: {joint: left_ankle_y, offset: 0.008},
           hip_roll: left_hip_x, ankle_roll: left_ankle_x, hip_yaw: left_hip_z, foot: left_foot}
    right: {hip: right_hip_y, knee: right_knee, ankle: {joint: right_ankle_y, offset: 0.008},
            hip_roll: right_hip_x, ankle_roll: right_ankle_x, hip_yaw: right_hip_z, foot: right_foot}
  held:
    - {joint: abdomen_z, kp: 200, kd: 20}
    - {joint: abdomen_y, kp: 200, kd: 20}
    - {joint: abdomen_x, kp: 200, kd: 20}
    - {joint: right_shoulder1, kp: 50, kd: 5}
    - {joint: right_shoulder2, kp: 50, kd: 5}
    - {joint: right_elbow, kp: 50, kd: 5}
    - {joint: left_shoulder1, kp: 50, kd: 5}
    - {joint: left_shoulder2, kp: 50, kd: 5}
    - {joint: left_elbow, kp: 50, kd: 5}
  start: {on_ground: true}
units: radians
symmetric: true
interpolation: hold
gains:
  torso: {kp: 703.0, kd: 50.48}
  hip: {kp: 159.9, kd: 23.69}
  knee: {kp: 210.2, kd: 15.5}
  ankle: {kp: 161.5, kd: 8.0}
  torso_roll: {kp: 403.3, kd: 38.77}
  heading: {kp: 82.2, kd: 23.01}
  hip_roll: {kp: 109.4, kd: 10.37}
  hip_yaw: {kp: 67.6, kd: 9.0}
  ankle_roll: {kp: 87.2, kd: 5.0}
states:
  - name: lift          # push off and swing the thigh forward, knee tucked
    duration: 0.234     # [s]
    exit: timeout
    stance: left
    balance: {cd: 0.0, cv: 0.37, cd_lateral: -0.319, cv_lateral: 0.39}
    targets:
      torso: -0.127
      swing_hip: 0.684
      swing_knee: -0.947
      swing_ankle: 0.238
      stance_knee: -0.199
      stance_ankle: 0.245
      swing_hip_roll: 0.127
  - name: reach         # straighten the swing leg and wait for touch-down
    duration: 1.0       # [s] the longest wait
    exit: swing_contact
    stance: left
    balance: {cd: 1.803, cv: 0.208, cd_lateral: 0.766, cv_lateral: 0.289}
    targets:
      torso: -0.041
      swing_hip: -0.069
      swing_knee: -0.262
      swing_ankle: 0.191
      stance_knee: -0.235
      stance_ankle: 0.242
      swing_hip_roll: 0.097
