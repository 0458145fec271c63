version: 1
name: indent-gains
gains:
  hip: {kp: 300, kd: 30}
    knee: {kp: 300, kd: 30}
states:
  - name: stand
    exit: never
    stance: both
