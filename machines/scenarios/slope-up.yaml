# yaml-language-server: $schema=../../schemas/scenario.schema.json
kind: scenario
version: 1
name: slope-up
description: From x = 1 m on, the ground climbs at 5 degrees.
duration: 20
terrain:
  - {kind: slope, x: 1.0, degrees: 5}
