# yaml-language-server: $schema=../../../schemas/machine.schema.json
#
# Stage 3's best (natural_walk_3.yaml): the shape of a human walk on flat ground; natural_walk.yaml
# makes it robust.
version: 1
name: natural_walk_stage4
description: "A planar walk with human timing and joint curves: three states per step (loading with the trailing leg's push-off, swing, reach to heel strike), linear blends between key poses. Found by fsmtool optimize (search natural_walk_3.yaml, cma, 1281 evaluations of 12 s, seed 3) from natural_walk/stage3.yaml. Training set (flat): cost 118.3 -> 59.09, falls 0/1 -> 0/1, mean speed 1.23 -> 1.37 m/s."
model: "biped2d"
units: radians
symmetric: true
interpolation: linear
balance: {cd: 0.0, cv: 0.0}
feasibility: {ground_tolerance: 0.08}
gains:
  torso: {kp: 421.26, kd: 60.0}
  hip: {kp: 181.55, kd: 30.0}
  knee: {kp: 145.8, kd: 15.0}
  ankle: {kp: 214.25, kd: 20.0}
  stance_knee: {kp: 446.93, kd: 40.0}
  stance_ankle: {kp: 556.12, kd: 30.0}
states:
  - name: "load"
    duration: 0.12283
    exit: timeout
    stance: left
    targets: {torso: -0.21244, swing_hip: 0.13908, swing_knee: -0.00017045, swing_ankle: -0.29541, stance_knee: -0.47371, stance_ankle: 0.08963}
    gains:
      swing_ankle: {kp: 376.26, kd: 20.0}
  - name: "swing"
    duration: 0.29234
    exit: timeout
    stance: left
    targets: {torso: -0.18703, swing_hip: 0.85152, swing_knee: -1.3979, swing_ankle: -0.29813, stance_knee: -0.039839, stance_ankle: 0.069156}
    gains:
      swing_ankle: {kp: 158.86, kd: 20.0}
    balance: {cd: 1.1175, cv: 0.33632}
  - name: "reach"
    duration: 0.31074
    exit: swing_contact
    stance: left
    targets: {torso: -0.00063288, swing_hip: -0.25714, swing_knee: -0.028232, swing_ankle: 0.26727, stance_knee: -0.14932, stance_ankle: 0.35955}
    balance: {cd: 0.50294, cv: -0.1737}
