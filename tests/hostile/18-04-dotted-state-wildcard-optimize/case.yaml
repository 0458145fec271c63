description: "optimize of a search whose machine has a state 'li.ft' and wildcard paths was a KeyError traceback: now the located findings, exit 1, and no output folder"
args: [optimize, search.yaml, --out, o]
exit: 1
findings:
  - {rule: schema.pattern, line: "machine.yaml:25"}
  - {rule: search.invalid-file, line: "search.yaml:4"}
absent: [o]
