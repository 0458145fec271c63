# yaml-language-server: $schema=../../schemas/scenario.schema.json
kind: scenario
version: 1
name: split-belt
description: >-
  A split-belt treadmill, the classic experiment of gait adaptation: the left belt at 1.0 m/s, the
  right at 1.4 m/s, for 30 s.
duration: 30
treadmill:
  left: 1.0
  right: 1.4
