version: 1
kind: composite
name: until-inf
schedule:
  - machine: stand.yaml
    until: 1e308
  - machine: stand.yaml
    until: .inf
