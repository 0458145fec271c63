# yaml-language-server: $schema=../../schemas/search.schema.json
#
# Stage 2 of the natural walk (docs/authoring.md, "A natural walk"): the knees held to their range, speed
# weighted more, push-off, the knee at heel strike and torso sway added; flat ground, 10 s runs. Its best
# (961 evaluations: 1.39 m/s over 30 s, GPS 6.6 deg, push-off only -5 deg) is natural_walk/stage3.yaml.
version: 1
kind: search
name: natural_walk_2
machine: natural_walk/stage2.yaml
method: cma
generations: 60
population: 16
sigma: 0.3
duration: 10
seed: 1
parameters:
  - {path: states.*.targets.torso, spread: 0.2}
  - {path: states.*.targets.swing_hip, spread: 0.3}
  - {path: states.*.targets.swing_knee, low: -1.6, high: 0.0}
  - {path: states.*.targets.swing_ankle, spread: 0.3}
  - {path: states.*.targets.stance_knee, low: -0.8, high: 0.0}
  - {path: states.*.targets.stance_ankle, spread: 0.3}
  - {path: states.load.duration, low: 0.08, high: 0.2}
  - {path: states.swing.duration, low: 0.15, high: 0.35}
  - {path: states.reach.duration, low: 0.1, high: 0.45}
  - {path: states.swing.balance.*, spread: 0.8}
  - {path: states.reach.balance.*, spread: 0.8}
  - {path: gains.*.kp, range: 2}
objective:
  fall: 1000
  speed: {weight: 300, target: 1.3}
  cadence: 3
  toe_off: 5
  double_support: 5
  tracking: 8
  push_off: 2
  strike_knee: 2
  torso: 2
scenarios:
  training: [flat]
