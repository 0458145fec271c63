"""The command line: one module per verb, each with ``add_parser`` and ``run``; only this layer prints."""
