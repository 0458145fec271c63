version: 1
name: first
states: [{name: a, duration: 1}]
---
version: 1
name: second
