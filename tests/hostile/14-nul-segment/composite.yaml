version: 1
kind: composite
name: nul-segment
schedule:
  - machine: stand.yaml
    until: 1.0
  - machine: nul.yaml
    until: 2.0
