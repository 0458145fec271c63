description: "a state named 'li.ft' and wildcard search paths (states.*.duration) were a KeyError traceback in validate: now the name is a located schema finding at its line and the search names the machine as invalid (the path code takes such a name as one name either way: test_optimize_search)"
args: [validate, search.yaml]
exit: 1
findings:
  - {rule: schema.pattern, line: "machine.yaml:25"}
  - {rule: search.invalid-file, line: "search.yaml:4"}
