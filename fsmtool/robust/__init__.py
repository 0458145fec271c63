"""Robustness that generalises: push-recovery maps and random courses, batched through the front door."""
