# yaml-language-server: $schema=../../../schemas/machine.schema.json
version: 1
name: several-schema
symmetric: "true"
interpolation: spline
gains:
  torso: {kp: 300, kd: 30}
  hip: {kp: 300, kd: 30}
  knee: {kp: 300, kd: 30}
  ankle: {kp: 300, kd: 30}
states:
  - name: lift
    duration: -0.3
    exit: never
    targets: {swing_hip: "0.5"}
  - name: strike
    duration: 1:30
    balance: {cd: 0.5, cx: 0.1}
