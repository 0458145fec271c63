# yaml-language-server: $schema=../../../schemas/machine.schema.json
# YAML 1.1 would read 'yes' as true; here it is the string 'yes', and symmetric wants a boolean.
version: 1
name: yes-no
symmetric: yes
gains:
  torso: {kp: 300, kd: 30}
  hip: {kp: 300, kd: 30}
  knee: {kp: 300, kd: 30}
  ankle: {kp: 300, kd: 30}
states:
  - name: lift
    duration: 0.3
