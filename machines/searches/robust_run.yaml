# yaml-language-server: $schema=../../schemas/search.schema.json
#
# Issue 12's push-proof run: from the shipped run (which holds +-200 N and falls at the third +-400 N
# push, 6.4 s), over its targets, state durations, balance feedback and gains, trained on flat ground,
# on the target (+-400 N x 0.1 s torso pushes every 2 s from 2 s) and on +-450 N pushes at other times,
# backwards first. Judged on +-400 N and +-300 N pushes at times it never saw and on 5 cm steps up and
# down (the shipped run's own claims). The speed target keeps it a run: 2.5 m/s, a little below the
# shipped 2.7 m/s.
version: 1
kind: search
name: robust_run
machine: ../run.yaml
method: cma
generations: 12
population: 12
sigma: 0.25
duration: 20            # [s] nine pushes of the target: a 14 s search found a run that fell at the 9th (17.6 s)
seed: 0
holdout_every: 3
parameters:
  - {path: states.*.targets.*, spread: 0.12}    # [rad] every key-pose angle of both states
  - {path: states.*.duration, spread: 0.04}     # [s] the rhythm of throw and land
  - {path: balance.*, spread: 0.3}              # [rad/m], [rad s/m] SIMBICON's cd and cv
  - {path: gains.*.*, range: 2}                 # every default kp and kd within a factor of 2
objective:
  fall: 1000
  speed: {weight: 200, target: 2.5}  # [m/s] a run, not a jog: the shipped run makes 2.7 m/s
  effort: 1
scenarios:
  training: [flat, scenarios/run-pushes-400.yaml, scenarios/run-pushes-450-train.yaml]
  heldout: [scenarios/run-pushes-400-heldout.yaml, scenarios/pushes-400-heldout.yaml,
            scenarios/pushes-300-heldout.yaml, scenarios/step-up-5.yaml, scenarios/step-down-5.yaml]
