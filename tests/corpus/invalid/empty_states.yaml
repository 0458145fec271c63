# yaml-language-server: $schema=../../../schemas/machine.schema.json
version: 2
name: empty
model: biped9d
states: []
