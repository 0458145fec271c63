# yaml-language-server: $schema=../../../schemas/machine.schema.json
version: 1
name: unknown-model
model: biped9d
gains:
  torso: {kp: 300, kd: 30}
  hip: {kp: 300, kd: 30}
  knee: {kp: 300, kd: 30}
  ankle: {kp: 300, kd: 30}
states:
  - name: lift
    duration: 0.3
