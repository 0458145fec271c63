version: 1
name: recursive
states: &s [*s]
