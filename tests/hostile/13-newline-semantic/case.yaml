description: state names and successors with newlines, CR and escape codes (refused by the state-name pattern since issue 18) are quoted escaped and stay on their finding's line
args: [validate, --no-feasibility, machine.yaml]
exit: 1
rule: schema.pattern
line: machine.yaml:12
stdout: ["\\r\\nmachine.yaml:1:1: error: forged by next\\x1b[2K"]
not_stdout: ["\nmachine.yaml:1:1", "\r", "\x1b"]
