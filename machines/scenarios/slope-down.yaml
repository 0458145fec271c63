# yaml-language-server: $schema=../../schemas/scenario.schema.json
kind: scenario
version: 1
name: slope-down
description: From x = 1 m on, the ground descends at 10 degrees.
duration: 20
terrain:
  - {kind: slope, x: 1.0, degrees: -10}
