# yaml-language-server: $schema=../../../schemas/machine.schema.json
version: 1
name: infinite-gain
gains:
  torso: {kp: .inf, kd: 30}
  hip: {kp: 300, kd: .nan}
  knee: {kp: 300, kd: 30}
  ankle: {kp: 300, kd: 30}
states:
  - name: lift
    duration: .inf
