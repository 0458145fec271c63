# Found by fsmtool optimize, from machine 'bound-by-path': generation 1, 3 evaluations, training cost 0.6255
version: 1
name: "bound-by-path-optimized"
description: "Found by fsmtool optimize (local, 3 evaluations of 0.2 s, seed 0) from 'bound-by-path'. Training set (flat): cost 0.6255 -> 0.6255, falls 0/1 -> 0/1, mean speed 0.02 -> 0.02 m/s."
model: {"mjcf": "../biped2d.xml", "root": {"forward": "root_x", "up": "root_z", "pitch": "root_pitch"}, "legs": {"left": {"hip": {"joint": "hip_l", "sign": 1}, "knee": "knee_l", "ankle": "ankle_l", "foot": "foot_l"}, "right": {"hip": {"joint": "hip_r", "sign": 1}, "knee": "knee_r", "ankle": "ankle_r", "foot": "foot_r"}}}
physics: {"timestep": 0.0005, "integrator": "Euler"}
units: radians
symmetric: false
interpolation: hold
balance: {cd: 0.0, cv: 0.0}
gains:
  torso: {kp: 1000.0, kd: 100.0}
  hip: {kp: 300.0, kd: 30.0}
  knee: {kp: 300.0, kd: 30.0}
  ankle: {kp: 1000.0, kd: 100.0}
states:
  - name: "stand"
    exit: never
    stance: both
    targets: {torso: -0.03, stance_knee: 0.0, stance_ankle: 0.02}
