# yaml-language-server: $schema=../../../schemas/machine.schema.json
# Broken on purpose: a held stand whose shins lean 0.3 rad forward (ankles toe up) with straight knees and
# an upright torso: the centre of mass ends up ahead of the toes, so the pose can only fall forward.
version: 1
name: stand_falls_forward
model: biped2d
gains:
  torso: {kp: 1000, kd: 100}
  hip: {kp: 300, kd: 30}
  knee: {kp: 300, kd: 30}
  ankle: {kp: 1000, kd: 100}
states:
  - name: stand
    exit: never
    stance: both
    targets: {torso: 0.0, stance_knee: 0.0, stance_ankle: 0.3}
