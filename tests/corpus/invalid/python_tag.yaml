# yaml-language-server: $schema=../../../schemas/machine.schema.json
version: 1
name: !!python/object/apply:os.system ["echo pwned"]
gains:
  torso: {kp: 300, kd: 30}
  hip: {kp: 300, kd: 30}
  knee: {kp: 300, kd: 30}
  ankle: {kp: 300, kd: 30}
states:
  - name: lift
    duration: !!python/name:time.sleep
