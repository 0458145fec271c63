# yaml-language-server: $schema=../../../schemas/machine.schema.json
# YAML 1.1 would read these names as booleans; fsmtool reads YAML 1.2 core: they stay names.
version: 1
name: on-off
gains:
  torso: {kp: 300, kd: 30}
  hip: {kp: 300, kd: 30}
  knee: {kp: 300, kd: 30}
  ankle: {kp: 300, kd: 30}
states:
  - name: on
    duration: 0.3
    targets: {swing_hip: 0.4}
    next: off
  - name: off
    duration: 0.3
    stance: right
    next: yes
  - name: yes
    duration: 0.2
    next: no
  - name: no
    duration: 0.2
    next: on
