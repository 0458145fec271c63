description: "a <mesh file> that is a named pipe is refused before MuJoCo opens it"
args: ["validate", "--no-feasibility", "machine.yaml"]
exit: 1
rule: "semantics.model"
stdout: ["names the file 'shin.stl' in its <mesh>, which is a named pipe (FIFO), not a file"]
setup: [{"fifo": "shin.stl"}]
timeout: 20
