# yaml-language-server: $schema=../../schemas/scenario.schema.json
kind: scenario
version: 1
name: humanoid-stand-pushes
description: >-
  Issue 22's test of the humanoid stand (machines/dm_humanoid/stand.yaml): torso pushes of 100 N for
  0.1 s every 2 s, alternating forwards and backwards, and, one second later, alternating towards the
  left and the right. A planar model refuses this file (it cannot move sideways).
duration: 20
pushes:
  - {at: 2.0, every: 2.0, force: 100, duration: 0.1, body: torso, direction: forward, alternate: true}
  - {at: 3.0, every: 2.0, force: 100, duration: 0.1, body: torso, direction: left, alternate: true}
