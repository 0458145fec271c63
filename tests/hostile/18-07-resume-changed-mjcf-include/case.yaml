description: "a search of a machine bound to an MJCF that includes its body from another file, resumed after a mass was doubled in the included file, is refused as another search naming the file; nothing touched"
args: ["optimize", "machine.yaml", "--population", "2", "--duration", "0.2", "--generations", "2", "--out", "o", "--resume"]
exit: 2
output_lines: 1
stderr: ["file 'biped2d-body.xml' as it was then (it has changed since)"]
