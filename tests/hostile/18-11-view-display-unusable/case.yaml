description: "view with a DISPLAY no X server answers is one error naming GLFW's reason and the display, before 'live in the viewer' (which GLFW's raw error and 'could not initialize GLFW' used to follow)"
args: ["view", "machine.yaml", "--duration", "0.5"]
env: {"DISPLAY": ":987", "WAYLAND_DISPLAY": null}
exit: 1
output_lines: 1
stderr: ["cannot open a window", "Failed to open display :987"]
not_stderr: ["live in the viewer", "GLFWError", "could not initialize"]
