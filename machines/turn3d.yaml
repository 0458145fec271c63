# yaml-language-server: $schema=../schemas/composite.schema.json
#
# A walk that turns: walk3d in segments, each turned 10 degrees (0.1745 rad) further to the left than
# the last, one every second, then straight on. The stance hip's rotation holds each segment's heading
# (docs/conventions.md, "In 3D"), so the walker turns a quarter turn in 9 s and walks on along +y.
version: 1
kind: composite
name: turn3d
description: >-
  walk3d, turning 10 degrees to the left every second from 3 s to 11 s (a quarter turn), then walking
  straight on until 20 s.
schedule:
  - {machine: walk3d.yaml, until: 3.0}
  - {machine: walk3d.yaml, until: 4.0, heading: 0.1745}
  - {machine: walk3d.yaml, until: 5.0, heading: 0.3491}
  - {machine: walk3d.yaml, until: 6.0, heading: 0.5236}
  - {machine: walk3d.yaml, until: 7.0, heading: 0.6981}
  - {machine: walk3d.yaml, until: 8.0, heading: 0.8727}
  - {machine: walk3d.yaml, until: 9.0, heading: 1.0472}
  - {machine: walk3d.yaml, until: 10.0, heading: 1.2217}
  - {machine: walk3d.yaml, until: 11.0, heading: 1.3963}
  - {machine: walk3d.yaml, until: 20.0, heading: 1.5708}
