# yaml-language-server: $schema=../../schemas/scenario.schema.json
kind: scenario
version: 1
name: treadmill
description: >-
  A treadmill at walk.yaml's flat-ground speed (1.26 m/s over 30 s): the walker walks in place, and
  metrics.json's treadmill.speed_relative_mps is its own walking speed.
duration: 30
treadmill:
  speed: 1.26
