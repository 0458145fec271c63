# yaml-language-server: $schema=../../schemas/search.schema.json
#
# How machines/walk3d.yaml was tuned: CMA-ES over every key-pose angle, the lift's duration, both planes'
# balance feedback and every default gain of the first hand-written 3D walk, trained on flat ground and
# on pushes a little stronger than the ones it must hold, judged on issue 14's pushes.
version: 1
kind: search
name: walk3d_robust
description: >-
  A 3D walk that holds pushes from any side: +-170 N x 0.2 s from the side, the front and diagonally in
  training; the held-out set is issue 14's +-150 N x 0.2 s every 3 s from the side, from the front, and
  both in turn.
machine: ../walk3d.yaml
method: cma
generations: 12
population: 16
sigma: 0.15
duration: 30
seed: 0
holdout_every: 2
parameters:
  - {path: states.*.targets.*, spread: 0.05}   # [rad] every key-pose angle of both states
  - {path: states.lift.duration, spread: 0.03}  # [s] the rhythm
  - {path: states.lift.balance.cv, spread: 0.2}  # [rad s/m] SIMBICON's speed feedback
  - {path: states.lift.balance.cv_lateral, spread: 0.2}  # [rad s/m] and sideways
  - {path: states.reach.balance.cd, spread: 0.3}  # [rad/m] foot placement
  - {path: states.reach.balance.cd_lateral, spread: 0.2}  # [rad/m] and sideways
  - {path: states.lift.balance.cd_lateral, low: -0.5, high: 1.0}  # [rad/m] none so far: may help
  - {path: states.reach.balance.cv_lateral, low: -0.5, high: 1.0}  # [rad s/m]
  - {path: gains.*.*, range: 1.5}               # every default kp and kd within a factor of 1.5
objective:
  fall: 1000
  speed: {weight: 200, target: 0.9}  # [m/s]
  effort: 1
  lateral: 20   # per metre of sideways travel
  heading: 2    # per degree of heading drift
scenarios:
  training: [flat, scenarios/side-170-train.yaml, scenarios/front-170-train.yaml]
  heldout: [../scenarios/side_pushes.yaml, ../scenarios/front_pushes.yaml, ../scenarios/front_side_pushes.yaml]
