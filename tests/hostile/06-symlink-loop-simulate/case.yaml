description: simulate of a composite whose segment is a symlink loop lists the finding and writes nothing (a traceback before)
args: [simulate, composite.yaml, --out, out]
setup: [symlink_loop: loop.yaml]
exit: 1
rule: composite.not-a-file
line: composite.yaml:7
absent: [out]
