description: validate on a symlink loop names it as such
args: [validate, loop.yaml]
setup: [symlink_loop: loop.yaml]
exit: 2
stderr: ["'loop.yaml' is a symlink loop, not a file"]
