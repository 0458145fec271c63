# yaml-language-server: $schema=../../schemas/search.schema.json
#
# Issue 12's second test: over the walk's targets, lift duration, balance feedback and gains, trained on
# flat ground, +-500 N pushes and a 10 cm step down, judged on what it never saw: other push times and
# sizes, a 6 degree slope up and down, a 5 cm step up. The speed target is the shipped walk's own
# (1.26 m/s), so a winner may not buy robustness with speed. Steps stay near the shipped walk (sigma
# 0.15, narrow spreads): a wider search (sigma 0.3, spreads 0.15 rad, gains x2) fitted its training set
# and fell on the held-out step up (docs/optimize.md, "Measured").
version: 1
kind: search
name: robust_walk
machine: ../walk.yaml
method: cma
generations: 8
population: 16
sigma: 0.15
duration: 20
seed: 0
holdout_every: 2
parameters:
  - {path: states.*.targets.*, spread: 0.08}  # [rad] every key-pose angle of both states
  - {path: states.lift.duration, spread: 0.04}  # [s] the rhythm
  - {path: states.*.balance.*, spread: 0.3}    # [rad/m], [rad s/m] SIMBICON's cd and cv
  - {path: gains.*.*, range: 1.5}               # every default kp and kd within a factor of 1.5
objective:
  fall: 1000
  speed: {weight: 200, target: 1.26}  # [m/s] the shipped walk's speed: no loss allowed
  effort: 1
scenarios:
  training: [flat, scenarios/pushes-500-train.yaml, scenarios/step-down-10.yaml]
  heldout: [scenarios/pushes-400-heldout.yaml, scenarios/pushes-700-heldout.yaml, scenarios/slope-6.yaml,
            scenarios/step-up-5.yaml]
