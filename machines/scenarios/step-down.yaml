# yaml-language-server: $schema=../../schemas/scenario.schema.json
kind: scenario
version: 1
name: step-down
description: The ground drops by 10 cm at x = 2 m.
duration: 20
terrain:
  - {kind: step, x: 2.0, height: -0.10}
