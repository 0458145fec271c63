description: "an <include> that is /dev/zero (endless bytes) is refused before it is opened; simulate runs nothing"
args: ["simulate", "machine.yaml", "--duration", "0.5", "--no-report", "--out", "out"]
exit: 1
stderr: ["in its <include>, which is a character device, not a file"]
absent: ["out"]
setup: [{"devzero_link": "parts.xml"}]
timeout: 20
