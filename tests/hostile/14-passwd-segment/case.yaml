description: a segment naming ../etc/passwd is "not a machine file" at the segment's line, and not a word of the file is quoted
args: [validate, --no-feasibility, composite.yaml]
exit: 1
rule: composite.invalid-machine
line: composite.yaml:7
stdout: ["is not a machine file: it holds a string"]
not_stdout: ["root:", "/bin/", "nologin", "/etc/passwd:"]
