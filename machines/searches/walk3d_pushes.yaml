# yaml-language-server: $schema=../../schemas/search.schema.json
#
# Issue 24's 3D push walk: from machines/walk3d.yaml (holds 30-40 N s of the push map), over every
# key-pose angle, the lift's duration, both planes' balance feedback in both states and every default
# gain, trained on flat ground and on 8 random torso pushes drawn afresh each generation: 40-70 N s
# (200-350 N for 0.2 s), from any of 8 directions, at a uniform time in 3-10 s (so at any phase of the
# cycle). The fall term dominates; speed, lateral travel and heading drift keep it a straight walk.
# Measured (145 evaluations of 14 s, seed 0, 2 shared cores, 9 minutes): the best stays up in all 9 of
# its training runs but falls in 6 of the 8 held-out pushes of 50-70 N s, as walk3d.yaml does; its map
# (`fsmtool stress --courses 0 --impulses 30,40,50,60,70`) holds 70 N s at every phase only pushed
# backward (180 deg), 50 N s on the back diagonals, 30 N s sideways and on the front diagonals and not
# 30 N s forward: better than walk3d.yaml backward, worse forward and sideways. Not shipped: issue 24's
# 70 N s from every direction is not met (docs/stress.md).
version: 1
kind: search
name: walk3d_pushes
machine: ../walk3d.yaml
method: cma
generations: 12
population: 12
sigma: 0.25
duration: 14
seed: 0
holdout_every: 4
parameters:
  - {path: states.*.targets.*, spread: 0.08}    # [rad] every key-pose angle of both states
  - {path: states.lift.duration, spread: 0.05}   # [s] the rhythm
  - {path: states.*.balance.*, spread: 0.4}      # [rad/m], [rad s/m] cd, cv, cd_lateral, cv_lateral
  - {path: gains.*.*, range: 2}                  # every default kp and kd within a factor of 2
objective:
  fall: 2000
  speed: {weight: 200, target: 0.8}  # [m/s]
  effort: 1
  lateral: 20   # per metre of sideways travel
  heading: 2    # per degree of heading drift
scenarios:
  training:
    - flat
    - {draw: pushes, count: 8, impulse: [40, 70], directions: 8, at: [3, 10], duration: 0.2}
  heldout:
    - {draw: pushes, count: 8, impulse: [50, 70], directions: 8, at: [3, 10], duration: 0.2}
