version: 1
kind: composite
name: nul-path
schedule:
  - machine: stand.yaml
    until: 1.0
  - machine: "stand\0.yaml"
    until: 2.0
