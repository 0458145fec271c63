version: 1
kind: composite
name: loop-segment
schedule:
  - machine: stand.yaml
    until: 1.0
  - machine: loop.yaml
    until: 2.0
