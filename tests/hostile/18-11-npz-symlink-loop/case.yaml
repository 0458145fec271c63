description: "a timeseries.npz that is a symlink loop is named as one, not taken for a --no-report run"
args: [compare, run, run, --out, out]
exit: 2
setup:
  - symlink: {name: run/timeseries.npz, target: timeseries.npz.loop}
  - symlink: {name: run/timeseries.npz.loop, target: timeseries.npz}
stderr: ["run/timeseries.npz' is a symlink loop, not a file"]
not_stderr: ["--no-report"]
output_lines: 1
absent: [out]
