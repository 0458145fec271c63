version: 1
kind: composite
name: bad_schedule
schedule:
  - machine: stand.yaml
  - machine: walk.yaml
    until: 0.5
    durations: {from: 0.3, to: -0.2}
  - machine: wallk.yaml
    until: 0.4
