# yaml-language-server: $schema=../../../schemas/machine.schema.json
version: 1
name: misspelt
descripton: a state key and a top-level key are misspelt
gains:
  torso: {kp: 300, kd: 30}
  hip: {kp: 300, kd: 30}
  knee: {kp: 300, kd: 30}
  ankle: {kp: 300, kd: 30}
states:
  - name: lift
    duraton: 0.3
    targets: {swing_hip: 0.5, swing_kne: -1.0}
