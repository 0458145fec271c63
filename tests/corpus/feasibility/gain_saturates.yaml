# yaml-language-server: $schema=../../../schemas/machine.schema.json
# A warning on purpose: state 'tuck' folds the swing knee 1.3 rad with kp 5000, which asks 6500 N m of
# a 500 N m motor: the servo is a bang-bang switch between the motor's limits for 92 % of the step.
version: 1
name: gain_saturates
model: biped2d
gains:
  torso: {kp: 300, kd: 30}
  hip: {kp: 300, kd: 30}
  knee: {kp: 300, kd: 30}
  ankle: {kp: 300, kd: 30}
states:
  - name: straight
    duration: 1.0
    stance: left
    targets: {swing_hip: 0.2, swing_knee: -0.1, stance_knee: -0.05}
  - name: tuck
    duration: 1.0
    stance: left
    gains:
      swing_knee: {kp: 5000, kd: 100}
    targets: {swing_hip: 0.2, swing_knee: -1.4, stance_knee: -0.05}
