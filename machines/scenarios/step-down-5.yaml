# yaml-language-server: $schema=../../schemas/scenario.schema.json
kind: scenario
version: 1
name: step-down-5
description: The ground drops by 5 cm at x = 3 m (issue 20's natural walks).
duration: 30
terrain:
  - {kind: step, x: 3.0, height: -0.05}
