version: 1
kind: composite
name: sparse-segment
schedule:
  - machine: stand.yaml
    until: 1.0
  - machine: big.yaml
    until: 2.0
