version: 1
kind: composite
name: peek
schedule:
  - machine: stand.yaml
    until: 1.0
  - machine: ../private/diary-2026.yaml
    until: 2.0
