# yaml-language-server: $schema=../../schemas/search.schema.json
#
# Issue 12's rough-terrain walk: from the shipped walk, over its targets, lift duration, balance
# feedback and gains, trained on flat ground, under +-500 N pushes (so the pushes the shipped walk rides
# out are not traded away), on the target course (three 20 cm step-downs 1.5 m apart, then 6 degree
# slopes up and down) and on four variations of it (steps 1.2-1.9 m apart, the slopes in either order).
# Judged on what it never saw: the course 0.6 m further on, 22 cm steps 2 m apart, 18 cm and 15 cm
# steps at other spacings, the shipped +-600 N pushes, +-400 N at other times, a 6 degree slope, a 5 cm
# step up. The shipped walk falls at the first or second step of every course.
# How it got here (each run 2 shared cores, `--backend local`): trained on the target course, one
# variation, flat and pushes only (12 x 12, seed 0), the winner crossed those but only 6 of 14 copies
# of the course shifted by 0.2-1.2 m: it had fitted where the edges fall in its stride. With five
# courses and a speed weight of 200 towards 1.2 m/s (16 x 12, seed 0) it crossed all five at 0.69 m/s,
# a shuffle that cannot leave the course in 20 s. The weight of 400 towards 1.0 m/s, sigma 0.3 and
# seed 1 below found a walk that crosses all five at 1.34 m/s, faster than the shipped walk.
# The spreads are wider than robust_walk.yaml's: a 20 cm drop is twice that search's training step.
version: 1
kind: search
name: terrain_walk
machine: ../walk.yaml
method: cma
generations: 16
population: 12
sigma: 0.3
duration: 16            # [s] the course ends at x = 15 m: about 13 s at the walk's speed
seed: 1
holdout_every: 3
parameters:
  - {path: states.*.targets.*, spread: 0.12}   # [rad] every key-pose angle of both states
  - {path: states.lift.duration, spread: 0.05}  # [s] the rhythm
  - {path: states.*.balance.*, spread: 0.4}     # [rad/m], [rad s/m] SIMBICON's cd and cv
  - {path: gains.*.*, range: 2}                 # every default kp and kd within a factor of 2
objective:
  fall: 1000
  speed: {weight: 400, target: 1.0}  # [m/s] a walk, not a shuffle (above)
  effort: 1
scenarios:
  training: [flat, scenarios/pushes-500-train.yaml, scenarios/step-down-course.yaml,
             scenarios/step-down-course-near.yaml, scenarios/step-down-course-far.yaml,
             scenarios/step-down-course-b.yaml, scenarios/step-down-course-c.yaml]
  heldout: [scenarios/step-down-course-shifted-heldout.yaml, scenarios/step-down-22-heldout.yaml,
            scenarios/step-down-18-heldout.yaml, scenarios/step-down-15-heldout.yaml,
            ../scenarios/pushes.yaml, scenarios/pushes-400-heldout.yaml, scenarios/slope-6.yaml,
            scenarios/step-up-5.yaml]
