description: a push every 1e-300 s (duration 1e-300 s) is refused at its line, never enumerated (it hung simulate)
args: [validate, scenario.yaml]
exit: 1
findings:
  - {rule: schema.minimum, line: "scenario.yaml:5"}
stdout: ["'every' of push", "must be >= 0.01", "'duration' of push"]
