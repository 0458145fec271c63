"""The bundled biped models: MJCF package data, found and read through fsmtool.body.locate."""
