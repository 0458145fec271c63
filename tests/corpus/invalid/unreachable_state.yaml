# yaml-language-server: $schema=../../../schemas/machine.schema.json
version: 1
name: unreachable
gains:
  torso: {kp: 300, kd: 30}
  hip: {kp: 300, kd: 30}
  knee: {kp: 300, kd: 30}
  ankle: {kp: 300, kd: 30}
states:
  - name: a
    duration: 0.3
    next: b
  - name: orphan
    duration: 0.3
  - name: b
    duration: 0.3
    next: a
  - name: stand
    exit: never
  - name: after-stand
    duration: 0.3
    next: stand
