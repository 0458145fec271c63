# yaml-language-server: $schema=../../../schemas/machine.schema.json
#
# Stage 2's best (natural_walk_2.yaml); natural_walk_3.yaml starts from it.
version: 1
name: natural_walk_stage3
description: "A planar walk with human timing and joint curves: three states per step (loading with the trailing leg's push-off, swing, reach to heel strike), linear blends between key poses. Found by fsmtool optimize (search natural_walk_2.yaml, cma, 961 evaluations of 10 s, seed 1) from natural_walk/stage2.yaml. Training set (flat): cost 677.6 -> 110.9, falls 0/1 -> 0/1, mean speed -0.02 -> 1.18 m/s."
model: "biped2d"
units: radians
symmetric: true
feasibility:
  ground_tolerance: 0.08  # [m] the trailing foot is still on the ground in 'load' (double support)
interpolation: linear
balance: {cd: 0.0, cv: 0.0}
gains:
  torso: {kp: 265.38, kd: 60.0}
  hip: {kp: 147.45, kd: 30.0}
  knee: {kp: 174.21, kd: 15.0}
  ankle: {kp: 239.46, kd: 20.0}
  stance_knee: {kp: 444.86, kd: 40.0}
  stance_ankle: {kp: 876.13, kd: 30.0}
states:
  - name: "load"
    duration: 0.1334
    exit: timeout
    stance: left
    targets: {torso: -0.19774, swing_hip: -0.02617, swing_knee: -0.0066734, swing_ankle: -0.35041, stance_knee: -0.28329, stance_ankle: 0.039735}
  - name: "swing"
    duration: 0.27506
    exit: timeout
    stance: left
    targets: {torso: -0.098784, swing_hip: 0.8586, swing_knee: -1.5904, swing_ankle: -0.14231, stance_knee: -0.14886, stance_ankle: 0.23655}
    balance: {cd: 0.92574, cv: 0.36276}
  - name: "reach"
    duration: 0.19321
    exit: swing_contact
    stance: left
    targets: {torso: -0.026576, swing_hip: -0.12343, swing_knee: -0.014926, swing_ankle: 0.030237, stance_knee: -0.014213, stance_ankle: 0.37631}
    balance: {cd: 0.45557, cv: -0.17267}
