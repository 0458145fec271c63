version: 1
name: forged
gains:
  torso: {kp: 1000, kd: 100}
  hip: {kp: 300, kd: 30}
  knee: {kp: 300, kd: 30}
  ankle: {kp: 1000, kd: 100}
"bad\nmachine.yaml:1:1: error: forged by a key [x]": 1
units: "degrees\nmachine.yaml:1:1: error: forged by a value [x]"
states:
  - name: "lift\nmachine.yaml:1:1: error: forged by a state name [x]"
    duration: 0.3
    targets: {torso: 0}
    next: "plant\rmachine.yaml:1:1: error: forged by next [x]\e[2K"
