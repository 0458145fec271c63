version: 1
name: indent-tab
states:
  - name: lift
	duration: 0.3
