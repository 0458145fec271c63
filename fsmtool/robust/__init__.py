"""Robustness that generalises: push-recovery maps and random courses, run as batches through the front door."""
