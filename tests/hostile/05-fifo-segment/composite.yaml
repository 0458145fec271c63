version: 1
kind: composite
name: fifo-segment
schedule:
  - machine: stand.yaml
    until: 1.0
  - machine: pipe.yaml
    until: 2.0
