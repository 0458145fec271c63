# yaml-language-server: $schema=../../../schemas/machine.schema.json
version: 1
name: stand-degrees
description: |
  A held double-support pose written in degrees; exit never needs no duration.
units: degrees
gains:
  torso: {kp: 1000, kd: 100}
  knee: {kp: 1000, kd: 100}
  ankle: {kp: 1000, kd: 100}
states:
  - name: stand
    exit: never
    stance: both
    targets: {torso: -3, stance_knee: -5, stance_ankle: 2.5}
