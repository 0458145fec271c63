version: 1
kind: search
name: dotted
machine: machine.yaml
generations: 1
population: 2
duration: 0.2
parameters:
  - {path: states.*.duration, spread: 0.05}
  - {path: states.*.targets.torso, spread: 0.05}
