version: 1
name: indent-entry
states:
  - name: lift
  duration: 0.3
