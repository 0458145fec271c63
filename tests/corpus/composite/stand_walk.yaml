# A composite of the test machines beside it: stand 2 s, walk faster and faster, then walk on.
version: 1
kind: composite
name: stand_walk
schedule:
  - machine: stand.yaml
    until: 2
  - machine: walk.yaml
    until: 8
    durations: {from: 0.3, to: 0.2}
    gain_scale: {from: 1.0, to: 1.2}
  - machine: walk.yaml
    until: 12
    switch: immediate
    gains: {ankle: {kp: 350, kd: 35}}
