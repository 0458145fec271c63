version: 1
kind: composite
name: passwd-segment
schedule:
  - machine: stand.yaml
    until: 1.0
  - machine: ../../../../../../../../../../../../../../../../etc/passwd
    until: 2.0
