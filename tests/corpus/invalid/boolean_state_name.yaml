# yaml-language-server: $schema=../../../schemas/machine.schema.json
# `true` is a boolean even in YAML 1.2 and `42` a number: names that look like them need quotes.
version: 1
name: 42
gains:
  torso: {kp: 300, kd: 30}
  hip: {kp: 300, kd: 30}
  knee: {kp: 300, kd: 30}
  ankle: {kp: 300, kd: 30}
states:
  - name: true
    duration: 0.3
  - name: "false"
    duration: 0.3
