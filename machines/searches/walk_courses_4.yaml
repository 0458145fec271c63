# yaml-language-server: $schema=../../schemas/search.schema.json
#
# Issue 24's course walk, stage 4: from stage 3's best (walk_courses/stage3.yaml, 183 of 200 courses of
# `fsmtool stress --seed 1` crossed), the same search with a smaller step, 5 generations, seed 4.
# Measured (61 evaluations, 2 shared cores, 10 minutes): its best crosses 184 of 200 (92.0 %, 95 %
# interval 87.4-95.0 %) and is machines/walk_courses.yaml. (stage3.yaml's header comment was corrected
# after this run started: a resume would refuse it as another file.)
version: 1
kind: search
name: walk_courses_4
machine: walk_courses/stage3.yaml
method: cma
generations: 5
population: 12
sigma: 0.1
duration: 20
seed: 4
holdout_every: 5
parameters:
  - {path: states.*.targets.*, spread: 0.15}   # [rad] every key-pose angle of both states
  - {path: states.lift.duration, spread: 0.06}  # [s] the rhythm
  - {path: states.*.balance.*, spread: 0.5}     # [rad/m], [rad s/m] SIMBICON's cd and cv
  - {path: gains.*.*, range: 2}                 # every default kp and kd within a factor of 2
objective:
  fall: 2000
  speed: {weight: 400, target: 0.7}  # [m/s] a floor
  effort: 1
scenarios:
  training:
    - flat
    - {draw: courses, count: 16, drop: 0.2, step: 0.1, slope: 8, spacing: [1, 3]}
  heldout:
    - {draw: courses, count: 8}
