# yaml-language-server: $schema=../../../schemas/machine.schema.json
version: 1
name: missing-state-name
gains:
  torso: {kp: 300, kd: 30}
  hip: {kp: 300, kd: 30}
  knee: {kp: 300, kd: 30}
  ankle: {kp: 300, kd: 30}
states:
  - duration: 0.3
  - name: ""
    duration: 0.3
