version: 1
name: indent-value
states:
  - name: lift
    duration: 0.3
      exit: timeout
