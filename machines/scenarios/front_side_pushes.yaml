# yaml-language-server: $schema=../../schemas/scenario.schema.json
kind: scenario
version: 1
name: front_side_pushes
description: >-
  For a 3D walker (issue 14's walk3d): 150 N for 0.2 s on the torso every 3 s from 3 s, in turn from
  behind (forward), from the right (towards the left), from the front (backward) and from the left
  (towards the right). A planar model cannot move sideways: it refuses this file.
duration: 30
pushes:
  - {at: 3.0, every: 12.0, force: 150, duration: 0.2, body: torso, direction: forward}
  - {at: 6.0, every: 12.0, force: 150, duration: 0.2, body: torso, direction: left}
  - {at: 9.0, every: 12.0, force: 150, duration: 0.2, body: torso, direction: backward}
  - {at: 12.0, every: 12.0, force: 150, duration: 0.2, body: torso, direction: right}
