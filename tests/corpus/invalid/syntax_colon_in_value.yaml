version: 1
name: colon
description: a walk: fast
states:
  - {name: lift, duration: 0.3
