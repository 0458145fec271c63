# yaml-language-server: $schema=../../../schemas/machine.schema.json
version: 1
name: swing-in-double-support
gains:
  torso: {kp: 300, kd: 30}
  hip: {kp: 300, kd: 30}
  knee: {kp: 300, kd: 30}
  ankle: {kp: 300, kd: 30}
states:
  - name: stand
    stance: both
    exit: swing_contact
    duration: 1.0
    targets: {torso: 0.0, swing_hip: 0.3, stance_knee: -0.1}
