# yaml-language-server: $schema=../../../schemas/machine.schema.json
version: 1
name: feasibility-limits
feasibility:
  velocity_limit: {knee: 0, elbow: 3}
  ground_tolerence: 0.05
  support_margin: -0.01
gains:
  torso: {kp: 300, kd: 30}
  hip: {kp: 300, kd: 30}
  knee: {kp: 300, kd: 30}
  ankle: {kp: 300, kd: 30}
states:
  - name: lift
    duration: 0.3
