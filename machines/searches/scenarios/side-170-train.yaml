# yaml-language-server: $schema=../../../schemas/scenario.schema.json
kind: scenario
version: 1
name: side-170-train
description: >-
  Training for walk3d: torso pushes of 170 N for 0.2 s every 3 s from 2 s, alternating towards the left
  and the right (stronger than, and out of step with, the held-out side_pushes.yaml).
duration: 30
pushes:
  - {at: 2.0, every: 3.0, force: 170, duration: 0.2, body: torso, direction: left, alternate: true}
