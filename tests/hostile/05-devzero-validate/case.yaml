description: validate /dev/zero is refused at once as a character device (it read without end)
args: [validate, /dev/zero]
exit: 2
stderr: ["'/dev/zero' is a character device, not a file"]
