description: "a search file whose machine is /etc/passwd is told what that file is (not a machine or composite file: a string, not a mapping), at the machine's line, without a word of its content; it was called 'a machine file'"
args: [validate, search.yaml]
exit: 1
rule: search.wrong-kind
line: search.yaml:4
stdout: ["is not a machine or composite file: it holds a string, not a mapping"]
not_stdout: ["is a machine file", "root:"]
not_stderr: ["root:"]
