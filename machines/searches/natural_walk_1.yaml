# yaml-language-server: $schema=../../schemas/search.schema.json
#
# Stage 1 of the natural walk (docs/authoring.md, "A natural walk"): from the hand-written key poses
# (natural_walk/start.yaml, which falls at 1.4 s) to a walk with human timing, on flat ground, 10 s runs.
# Its best (641 evaluations: no fall, cadence and events in the bands, GPS 11.8 deg, but 0.49 m/s) with
# its two stance-knee targets pulled back to the knee's range (the search let them past 0) is
# natural_walk/stage2.yaml.
version: 1
kind: search
name: natural_walk_1
machine: natural_walk/start.yaml
method: cma
generations: 40
population: 16
sigma: 0.4
duration: 10
seed: 0
parameters:
  - {path: states.*.targets.*, spread: 0.3}
  - {path: states.load.duration, low: 0.08, high: 0.2}
  - {path: states.swing.duration, low: 0.15, high: 0.35}
  - {path: states.reach.duration, low: 0.1, high: 0.4}
  - {path: states.swing.balance.*, spread: 0.8}
  - {path: states.reach.balance.*, spread: 0.8}
  - {path: gains.*.kp, range: 2}
objective:
  fall: 1000
  speed: {weight: 200, target: 1.3}
  cadence: 2
  toe_off: 5
  double_support: 5
  tracking: 5
scenarios:
  training: [flat]
