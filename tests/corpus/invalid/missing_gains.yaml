# yaml-language-server: $schema=../../../schemas/machine.schema.json
version: 1
name: missing-gains
gains:
  torso: {kp: 300, kd: 30}
  hip: {kp: 300, kd: 30}
  swing_knee: {kp: 300, kd: 30}
states:
  - name: lift
    duration: 0.3
    gains:
      ankle: {kp: 100, kd: 10}
  - name: strike
    exit: swing_contact
