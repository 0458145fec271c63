description: simulate on a symlink to /dev/zero is a usage error naming a character device, and writes nothing
args: [simulate, zero.yaml, --duration, "0.1"]
setup: [devzero_link: zero.yaml]
exit: 2
stderr: ["'zero.yaml' is a character device, not a file"]
absent: [runs]
