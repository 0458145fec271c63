# yaml-language-server: $schema=../../schemas/scenario.schema.json
kind: scenario
version: 1
name: front_pushes
description: >-
  +-150 N for 0.2 s on the torso every 3 s from 3 s, alternating forwards and backwards: the pushes of
  side_pushes.yaml from the front and the back, for walk3d (a planar walker takes them too).
duration: 30
pushes:
  - {at: 3.0, every: 3.0, force: 150, duration: 0.2, body: torso, direction: forward, alternate: true}
