description: "ESC, BEL, CR and a newline in the gait reference's title: refused in one line, the title shown escaped (no raw control character reaches the terminal)"
args: ["compare", "run", "run", "--out", "out"]
exit: 2
stderr: ["'gait.reference.title' must be a line of at most 300 printable characters, got 'typically developing children\\x1b[2J"]
not_stderr: ["\u001b", "\u0007", "\r"]
output_lines: 1
absent: [out]
