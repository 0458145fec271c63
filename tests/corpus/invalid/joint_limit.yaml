# yaml-language-server: $schema=../../../schemas/machine.schema.json
version: 1
name: joint-limit
gains:
  torso: {kp: 300, kd: 30}
  hip: {kp: 300, kd: 30}
  knee: {kp: 300, kd: 30}
  ankle: {kp: 300, kd: 30}
states:
  - name: lift
    duration: 0.3
    targets:
      torso: -0.4
      swing_hip: 2.0    # world frame: 2.0 - (-0.4) = 2.4 rad at the hip, beyond 2.2
      swing_knee: 0.3   # knees only bend (< 0)
      stance_ankle: -1.0
  - name: lean
    duration: 0.3
    targets: {torso: 1.2}
