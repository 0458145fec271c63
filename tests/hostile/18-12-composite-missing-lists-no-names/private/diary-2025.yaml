version: 1
name: not-yours
