version: 1
kind: search
name: passwd
machine: /etc/passwd
