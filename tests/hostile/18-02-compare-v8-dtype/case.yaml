description: "timeseries.npz whose angles are raw bytes (dtype V8) is refused in one line naming the array and the dtype"
args: ["compare", "run", "run", "--out", "out"]
exit: 2
stderr: ["run/timeseries.npz': array 'angle' must hold numbers, not |V8"]
output_lines: 1
absent: [out]
