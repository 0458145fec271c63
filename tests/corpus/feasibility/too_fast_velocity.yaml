# yaml-language-server: $schema=../../../schemas/machine.schema.json
# Broken on purpose: state 'flick' turns the swing ankle through 1.5 rad in 0.05 s. The light foot could
# be accelerated that fast, but not beyond the ankle's velocity limit (20 rad/s by default).
version: 1
name: too_fast_velocity
model: biped2d
gains:
  torso: {kp: 300, kd: 30}
  hip: {kp: 300, kd: 30}
  knee: {kp: 300, kd: 30}
  ankle: {kp: 300, kd: 30}
states:
  - name: raise
    duration: 1.0
    stance: left
    targets: {swing_hip: 0.3, swing_knee: -1.0, swing_ankle: -0.7, stance_knee: -0.05}
  - name: flick
    duration: 0.05
    stance: left
    targets: {swing_hip: 0.3, swing_knee: -1.0, swing_ankle: 0.8, stance_knee: -0.05}
