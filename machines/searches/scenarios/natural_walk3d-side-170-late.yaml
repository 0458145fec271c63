# yaml-language-server: $schema=../../../schemas/scenario.schema.json
kind: scenario
version: 1
name: natural_walk3d-side-170-late
description: >-
  Training for natural_walk3d: the 170 N x 0.2 s side pushes of side-170-train.yaml 1.5 s later in the
  stride's clock (every 3 s from 3.5 s, alternating left and right), so that a candidate meets them at
  other phases of its steps than the held-out side_pushes.yaml's.
duration: 30
pushes:
  - {at: 3.5, every: 3.0, force: 170, duration: 0.2, body: torso, direction: left, alternate: true}
