# yaml-language-server: $schema=../../../schemas/machine.schema.json
# a binding naming a package that is not installed
version: 1
name: binding-missing-package
model:
  package: no_such_package_here
  mjcf: walker.xml
  root: {forward: rootx, up: rootz, pitch: rooty}
  legs:
    left: {hip: left_hip, knee: left_knee, ankle: left_ankle}
    right: {hip: right_hip, knee: right_knee, ankle: right_ankle}
gains:
  torso: {kp: 300, kd: 30}
  hip: {kp: 300, kd: 30}
  knee: {kp: 300, kd: 30}
  ankle: {kp: 300, kd: 30}
states:
  - name: stand
    exit: never
    stance: both
