description: a FIFO as a segment is named as such at the segment's line, never opened for a blocking read
args: [validate, --no-feasibility, composite.yaml]
setup: [fifo: pipe.yaml]
exit: 1
rule: composite.not-a-file
line: composite.yaml:7
stdout: ["machine file 'pipe.yaml' is a named pipe (FIFO), not a file"]
