# yaml-language-server: $schema=../../../schemas/machine.schema.json
# Broken on purpose: SIMBICON's walk with a lift state of 0.08 s instead of 0.3 s. Swapping legs and
# swinging the thigh forward from rest in that time needs more than the 500 N m of the stance hip, which
# holds the torso against the swing.
version: 1
name: too_fast_torque
model: biped2d
symmetric: true
gains:
  torso: {kp: 300, kd: 30}
  hip: {kp: 300, kd: 30}
  knee: {kp: 300, kd: 30}
  ankle: {kp: 300, kd: 30}
states:
  - name: lift
    duration: 0.08
    stance: left
    targets: {torso: 0.0, swing_hip: 0.4, swing_knee: -1.1, swing_ankle: 0.2, stance_knee: -0.05,
              stance_ankle: 0.2}
  - name: reach
    duration: 1.0
    exit: swing_contact
    stance: left
    targets: {torso: 0.0, swing_hip: -0.7, swing_knee: -0.05, swing_ankle: 0.2, stance_knee: -0.1,
              stance_ankle: 0.2}
