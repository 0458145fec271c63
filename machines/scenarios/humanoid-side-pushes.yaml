# yaml-language-server: $schema=../../schemas/scenario.schema.json
kind: scenario
version: 1
name: humanoid-side-pushes
description: >-
  Issue 22's test of the humanoid walk (machines/dm_humanoid/walk.yaml): +-100 N for 0.2 s on the torso
  every 3 s from 3 s, alternating towards the left (+y) and the right. A planar model refuses this file.
duration: 30
pushes:
  - {at: 3.0, every: 3.0, force: 100, duration: 0.2, body: torso, direction: left, alternate: true}
