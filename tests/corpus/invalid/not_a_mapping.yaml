- name: lift
  duration: 0.3
