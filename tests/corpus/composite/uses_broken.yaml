version: 1
kind: composite
name: uses_broken
schedule:
  - machine: stand.yaml
    until: 2
  - machine: broken_walk.yaml
    until: 5
