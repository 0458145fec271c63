description: "a timeseries.npz of 100 000 empty members is refused from the zip's directory record, before any member is parsed (it took 14 s)"
args: [compare, run, run, --out, out]
exit: 2
setup:
  - npz_members: {name: run/timeseries.npz, count: 100000}
stderr: ["run/timeseries.npz' is not a readable timeseries.npz: it has 100000 members", "a run writes at most 64"]
output_lines: 1
absent: [out]
