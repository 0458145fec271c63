description: validate on a FIFO with no writer is refused at once (it blocked for ever)
args: [validate, --no-feasibility, pipe.yaml]
setup: [fifo: pipe.yaml]
exit: 2
stderr: ["'pipe.yaml' is a named pipe (FIFO), not a file"]
