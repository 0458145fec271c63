# yaml-language-server: $schema=../../../schemas/machine.schema.json
description: no version, no name, no states; a state without a name
gains:
  torso: {kp: 300, kd: 30}
  hip: {kp: 300, kd: 30}
  knee: {kp: 300, kd: 30}
  ankle: {kp: 300, kd: 30}
