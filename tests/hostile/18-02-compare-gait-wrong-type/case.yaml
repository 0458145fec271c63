description: "metrics.json's gait.reference a string where the record of a reference (an object) belongs: refused in one line naming the field and the value"
args: ["compare", "run", "run", "--out", "out"]
exit: 2
stderr: ["'gait.reference' must be an object, got 'pinzone2014'"]
output_lines: 1
absent: [out]
