# yaml-language-server: $schema=../../schemas/scenario.schema.json
kind: scenario
version: 1
name: stand-pushes
description: Torso pushes of 100 N for 0.1 s every 2 s, alternating forwards and backwards (the stand's test).
duration: 20
pushes:
  - {at: 2.0, every: 2.0, force: 100, duration: 0.1, body: torso, alternate: true}
