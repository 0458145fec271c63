version: 1
name: syntax
states:
  - name: lift
   duration: 0.3
