# yaml-language-server: $schema=../../schemas/scenario.schema.json
kind: scenario
version: 1
name: step-up
description: The ground rises by 5 cm at x = 2 m.
duration: 20
terrain:
  - {kind: step, x: 2.0, height: 0.05}
