# yaml-language-server: $schema=../../schemas/scenario.schema.json
kind: scenario
version: 1
name: pushes-300
description: Torso pushes of 300 N for 0.1 s every 4 s from 2 s, alternating forwards and backwards (issue 20's natural walks).
duration: 30
pushes:
  - {at: 2.0, every: 4.0, force: 300, duration: 0.1, body: torso, alternate: true}
