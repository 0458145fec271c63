# yaml-language-server: $schema=../../../schemas/machine.schema.json
#
# Stage 1's best (natural_walk_1.yaml) with its stance-knee targets of 'swing' (+0.186) and 'reach'
# (-0.0016) set to -0.01 (the knee's range ends at 0) and the feasibility check's ground tolerance raised
# for the double support of 'load'; natural_walk_2.yaml starts from it.
version: 1
name: natural_walk_stage2
description: >-
  A planar walk with human timing and joint curves: three states per step (loading with the trailing
  leg's push-off, swing, reach to heel strike), linear blends between key poses.
model: "biped2d"
units: radians
symmetric: true
feasibility:
  ground_tolerance: 0.08  # [m] the trailing foot is still on the ground in 'load' (double support)
interpolation: linear
balance: {cd: 0.0, cv: 0.0}
gains:
  torso: {kp: 346.07, kd: 60.0}
  hip: {kp: 170.53, kd: 30.0}
  knee: {kp: 235.61, kd: 15.0}
  ankle: {kp: 128.37, kd: 20.0}
  stance_knee: {kp: 799.96, kd: 40.0}
  stance_ankle: {kp: 520.66, kd: 30.0}
states:
  - name: "load"
    duration: 0.15682
    exit: timeout
    stance: left
    targets: {torso: -0.27516, swing_hip: -0.26023, swing_knee: -0.48582, swing_ankle: -0.5909, stance_knee: -0.39469, stance_ankle: -0.13173}
  - name: "swing"
    duration: 0.24659
    exit: timeout
    stance: left
    targets: {torso: 0.045955, swing_hip: 0.60752, swing_knee: -1.3023, swing_ankle: 0.15298, stance_knee: -0.01, stance_ankle: 0.10635}
    balance: {cd: 0.6235, cv: 0.91898}
  - name: "reach"
    duration: 0.33229
    exit: swing_contact
    stance: left
    targets: {torso: 0.15535, swing_hip: 0.029537, swing_knee: -0.076372, swing_ankle: -0.26974, stance_knee: -0.01, stance_ankle: 0.15262}
    balance: {cd: 0.56899, cv: 0.25955}
