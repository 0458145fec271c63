# yaml-language-server: $schema=../../schemas/search.schema.json
#
# Issue 12's first test: from the shipped walk with every kp and kd halved (it falls), CMA-ES over the
# default gains, at most 128 evaluations (1 baseline + 7 x 16), must find a walk that goes 20 s forward
# at >= 0.8 m/s and rides out +-300 N pushes at times it never trained on.
version: 1
kind: search
name: halved_walk_cma
machine: walk_halved.yaml
method: cma
generations: 7
population: 16
sigma: 0.3
duration: 20
seed: 0
holdout_every: 2
parameters:
  - {path: gains.*.*, range: 4}     # every default kp and kd, within [k / 4, 4 k] of the halved value
objective:
  fall: 1000                         # per share of the run lost to a fall
  speed: {weight: 200, target: 1.0}  # [m/s] the speed to reach: the shortfall below it costs
  effort: 1                          # sum |joint velocity| per second survived [rad/s]
scenarios:
  training: [flat, scenarios/pushes-300-train.yaml]
  heldout: [scenarios/pushes-300-heldout.yaml]
