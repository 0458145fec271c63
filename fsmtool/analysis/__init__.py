"""Gait analysis of recorded runs: gait cycles, their figures, and the comparison with human walking."""
