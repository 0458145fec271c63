description: "a 5000-digit decimal as the gait reference's key (a float to the JSON reader, not an integer it bounds): refused in one line listing the shipped keys (the number shown as the float the reader took it for)"
args: ["compare", "run", "run", "--out", "out"]
exit: 2
stderr: ["'gait.reference.key' must be a shipped reference's key (pinzone2014, schwartz2008-very-slow", "got 1."]
output_lines: 1
absent: [out]
