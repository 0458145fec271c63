# yaml-language-server: $schema=../../../schemas/machine.schema.json
version: 1
name: several
units: radians
gains:
  torso: {kp: 300, kd: 30}
  hip: {kp: 300, kd: 30}
  knee: {kp: 300, kd: 30}
  ankle: {kp: 300, kd: 30}
  elbow: {kp: 1, kd: 1}
states:
  - name: lift
    duration: 0.3
    stnce: right
    targets: {swing_hip: 3.0, stance_knee: 0.5}
    next: strik
  - name: strike
    duration: 0.3
    targets: {swing_ankle: 1.2}
  - name: lift
    duration: 0
