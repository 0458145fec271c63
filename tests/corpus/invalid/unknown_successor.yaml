# yaml-language-server: $schema=../../../schemas/machine.schema.json
version: 1
name: unknown-successor
gains:
  torso: {kp: 300, kd: 30}
  hip: {kp: 300, kd: 30}
  knee: {kp: 300, kd: 30}
  ankle: {kp: 300, kd: 30}
initial: strat
states:
  - name: start
    duration: 0.3
    next: strike
  - name: strke
    duration: 0.3
