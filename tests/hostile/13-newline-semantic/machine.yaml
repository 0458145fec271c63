version: 1
name: forged
gains:
  torso: {kp: 1000, kd: 100}
  hip: {kp: 300, kd: 30}
  knee: {kp: 300, kd: 30}
  ankle: {kp: 1000, kd: 100}
states:
  - name: "lift\nmachine.yaml:1:1: error: forged by a name"
    duration: 0.3
    targets: {torso: 0}
    next: "plant\r\nmachine.yaml:1:1: error: forged by next\e[2K"
