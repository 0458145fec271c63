# yaml-language-server: $schema=../../../schemas/machine.schema.json
# biped2d bound by name through its package, with one joint misspelt and one sign contradicting the axis
version: 1
name: binding-misspelt-joint
model:
  package: fsmtool
  mjcf: models/biped2d.xml
  root: {forward: root_x, up: root_z, pitch: root_pitch}
  legs:
    left: {hip: hip_l, knee: knee_lft, ankle: ankle_l}
    right: {hip: hip_r, knee: knee_r, ankle: {joint: ankle_r, sign: -1}}
gains:
  torso: {kp: 300, kd: 30}
  hip: {kp: 300, kd: 30}
  knee: {kp: 300, kd: 30}
  ankle: {kp: 300, kd: 30}
states:
  - name: stand
    exit: never
    stance: both
