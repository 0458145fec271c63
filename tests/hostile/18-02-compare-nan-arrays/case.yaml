description: "timeseries.npz whose time and angles are NaN is refused in one line naming the array"
args: ["compare", "run", "run", "--out", "out"]
exit: 2
stderr: ["run/timeseries.npz': array 'time' must hold finite numbers"]
output_lines: 1
absent: [out]
