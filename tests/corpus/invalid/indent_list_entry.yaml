version: 1
name: indent-list
states:
  - name: lift
    duration: 0.3
    targets: {swing_hip: 0.4}
 - name: reach
   duration: 0.5
