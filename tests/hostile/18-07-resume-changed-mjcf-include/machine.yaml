# biped2d bound by a path, its MJCF including the body from another file (hostile case 18-07)
version: 1
name: bound-by-path
model:
  mjcf: biped2d.xml
  root: {forward: root_x, up: root_z, pitch: root_pitch}
  legs:
    left: {hip: {joint: hip_l, sign: 1, offset: 0.0}, knee: knee_l, ankle: ankle_l, foot: foot_l}
    right: {hip: {joint: hip_r, sign: 1}, knee: knee_r, ankle: ankle_r, foot: foot_r}
physics: {timestep: 0.0005, integrator: Euler}
gains:
  torso: {kp: 1000, kd: 100}
  hip: {kp: 300, kd: 30}
  knee: {kp: 300, kd: 30}
  ankle: {kp: 1000, kd: 100}
states:
  - name: stand
    exit: never
    stance: both
    targets: {torso: -0.03, stance_knee: 0.0, stance_ankle: 0.02}
