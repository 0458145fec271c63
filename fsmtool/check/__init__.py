"""Checks that turn specs into findings: schema, semantics against the model, feasibility."""
