version: 1
kind: composite
name: nested
schedule:
  - machine: stand.yaml
    until: 2
  - machine: stand_walk.yaml
    until: 5
