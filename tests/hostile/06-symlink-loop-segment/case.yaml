description: a symlink loop as a segment is a finding at the segment's line (RuntimeError from Path.resolve before)
args: [validate, composite.yaml]
setup: [symlink_loop: loop.yaml]
exit: 1
rule: composite.not-a-file
line: composite.yaml:7
stdout: ["machine file 'loop.yaml' is a symlink loop, not a file"]
