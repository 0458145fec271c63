description: "metrics.json nested 100 000 deep is refused in one line, no RecursionError"
args: ["compare", "run", "run", "--out", "out"]
exit: 2
stderr: ["run/metrics.json' is not JSON (nested deeper than the JSON reader goes)"]
output_lines: 1
absent: [out]
