# yaml-language-server: $schema=../schemas/machine.schema.json
#
# A 3D walk with human timing and human sagittal joint curves on biped3d (issue 20). Four states per step,
# SIMBICON's balance in both planes, found by CMA-ES against the reference curves (pinzone2014: children
# and adolescents) and the issue's adult gait-event bands
# (machines/searches/natural_walk3d.yaml; docs/authoring.md, "A 3D walk that looks human").
version: 1
name: natural_walk3d
description: >-
  A four-state SIMBICON walk on the 3D biped with human timing and sagittal joint curves (issue 20), found
  by CMA-ES from walk3d against the reference (pinzone2014): over 30 s 1.21 m/s, 133 steps/min, 1.16 m strides,
  toe-off at 57 %, double support 14 %, the knee 9 deg at heel strike, Gait Profile Score 7.8 deg (thigh
  r 0.94, knee 0.94, ankle 0.76). Not yet every figure issue 20 asks: the cadence is high, the ankle's
  shape short of r 0.8, and it falls under issue 14's 150 N side pushes (docs/authoring.md, "A 3D walk
  that looks human").
model: biped3d
units: radians
symmetric: true
interpolation: hold
feasibility:
  # [m] the static check puts each key pose on a flat stance foot without the balance feedback: 'loading'
  # has the trailing leg still on the ground, and 'reach' aims the thigh behind the vertical, where
  # SIMBICON's cd d + cv v (about +0.5 rad at touch-down) brings it forward; both sit up to 0.08 m "below"
  # the ground there
  ground_tolerance: 0.08
gains:
  torso: {kp: 845.17, kd: 40.2}
  hip: {kp: 188.77, kd: 28.3}
  knee: {kp: 511.18, kd: 36.7}
  ankle: {kp: 375.7, kd: 28.5}
  torso_roll: {kp: 148.1, kd: 39.3}
  heading: {kp: 250.33, kd: 55.433}
  hip_roll: {kp: 236.3, kd: 22.3}
  hip_yaw: {kp: 99.455, kd: 8.08}
  ankle_roll: {kp: 239.25, kd: 36}
states:
  - name: loading  # the new stance leg takes the weight; the trailing leg pushes off and lifts
    duration: 0.16518  # [s]
    exit: timeout
    stance: left
    balance: {cd: 0, cv: 0.20949, cd_lateral: -0.167, cv_lateral: 0.28851}
    targets:
      torso: 0.047405
      swing_hip: 0.45068
      swing_knee: -1.0572
      swing_ankle: -0.33419
      stance_knee: -0.18396
      stance_ankle: 0.38801
      torso_roll: 0.067324
      swing_hip_roll: 0.045625
  - name: swing  # the swing thigh goes forward, the knee flexed to clear the ground
    duration: 0.068055  # [s]
    exit: timeout
    stance: left
    balance: {cd: 0, cv: 0.205, cd_lateral: -0.167, cv_lateral: 0.3587}
    targets:
      torso: -0.044369
      swing_hip: 0.43999
      swing_knee: -0.9128
      swing_ankle: 0.16844
      stance_knee: 0
      stance_ankle: 0.38
      swing_hip_roll: 0.041919
  - name: extend  # the swing knee straightens ahead of touch-down
    duration: 0.099499  # [s]
    exit: timeout
    stance: left
    balance: {cd: 0, cv: 0.42195, cd_lateral: -0.167, cv_lateral: 0.302}
    gains:
      swing_knee: {kp: 631.27, kd: 36.7}
    targets:
      torso: -0.081279
      swing_hip: 0.36227
      swing_knee: -0.7457
      swing_ankle: 0.18264
      stance_knee: -0.20438
      stance_ankle: 0.51793
      swing_hip_roll: 0.095324
  - name: reach  # the swing leg reaches for the ground, placed by SIMBICON's feedback; waits for touch-down
    duration: 1  # [s] the longest wait for touch-down
    exit: swing_contact
    stance: left
    balance: {cd: 1.3407, cv: 0.12832, cd_lateral: 0.43701, cv_lateral: 0.13497}
    gains:
      swing_knee: {kp: 748.77, kd: 36.7}
    targets:
      torso: 0.007824
      swing_hip: -0.35264
      swing_knee: -0.11648
      swing_ankle: -0.36123
      stance_knee: 0
      stance_ankle: 0.24776
      torso_roll: 0.012705
      swing_hip_roll: 0.012997
