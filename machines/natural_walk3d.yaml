# yaml-language-server: $schema=../schemas/machine.schema.json
#
# A 3D walk with human timing and human sagittal joint curves on biped3d (issue 20). Four states per step,
# SIMBICON's balance in both planes, found by CMA-ES against the reference curves (pinzone2014: children
# and adolescents) and the issue's adult gait-event bands
# (machines/searches/natural_walk3d.yaml; docs/authoring.md, "A 3D walk that looks human").
version: 1
name: natural_walk3d
description: >-
  Draft (work in progress, issue 20): a four-state 3D walk on biped3d, tuned by CMA-ES towards the human reference curves (pinzone2014); 1.32 m/s, cadence 147 steps/min, double support 13 %, knee 24 deg at heel strike over 30 s. Not yet the issue's figures.
model: biped3d
units: radians
symmetric: true
interpolation: hold
feasibility:
  ground_tolerance: 0.06  # [m] the trailing foot is still on the ground while its leg pushes off
gains:
  torso: {kp: 931.46, kd: 40.2}
  hip: {kp: 182.24, kd: 28.3}
  knee: {kp: 474.14, kd: 36.7}
  ankle: {kp: 383.93, kd: 28.5}
  torso_roll: {kp: 235, kd: 39.3}
  heading: {kp: 287, kd: 56.3}
  hip_roll: {kp: 216, kd: 22.3}
  hip_yaw: {kp: 102, kd: 8.08}
  ankle_roll: {kp: 301, kd: 36}
states:
  - name: loading  # the new stance leg takes the weight; the trailing leg pushes off and lifts
    duration: 0.17496  # [s]
    exit: timeout
    stance: left
    balance: {cd: 0, cv: 0.17661, cd_lateral: -0.167, cv_lateral: 0.302}
    targets:
      torso: 0.066692
      swing_hip: 0.5001
      swing_knee: -1.1143
      swing_ankle: -0.18471
      stance_knee: -0.17763
      stance_ankle: 0.38263
      swing_hip_roll: 0.038419
  - name: swing  # the swing thigh goes forward, the knee flexed to clear the ground
    duration: 0.060291  # [s]
    exit: timeout
    stance: left
    balance: {cd: 0, cv: 0.205, cd_lateral: -0.167, cv_lateral: 0.21536}
    targets:
      torso: -0.063902
      swing_hip: 0.54111
      swing_knee: -0.87976
      swing_ankle: 0.32914
      stance_knee: -0.00071459
      stance_ankle: 0.40806
      swing_hip_roll: 0.054958
  - name: extend  # the swing knee straightens ahead of touch-down
    duration: 0.10039  # [s]
    exit: timeout
    stance: left
    balance: {cd: 0, cv: 0.42034, cd_lateral: -0.167, cv_lateral: 0.302}
    targets:
      torso: -0.026824
      swing_hip: 0.33172
      swing_knee: -0.83372
      swing_ankle: 0.20746
      stance_knee: -0.19534
      stance_ankle: 0.44036
      swing_hip_roll: 0.11462
  - name: reach  # the swing leg reaches for the ground, placed by SIMBICON's feedback; waits for touch-down
    duration: 1  # [s] the longest wait for touch-down
    exit: swing_contact
    stance: left
    balance: {cd: 0.94704, cv: 0.1527, cd_lateral: 0.41809, cv_lateral: 0.0296}
    targets:
      torso: 0.019053
      swing_hip: -0.4166
      swing_knee: -0.19055
      swing_ankle: -0.15941
      stance_knee: 0
      stance_ankle: 0.086711
      swing_hip_roll: 0.024288
