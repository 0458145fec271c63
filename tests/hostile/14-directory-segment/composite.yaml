version: 1
kind: composite
name: directory-segment
schedule:
  - machine: stand.yaml
    until: 1.0
  - machine: walks.yaml
    until: 2.0
