"""Feasibility of a machine: can its key poses and transitions be executed by the model (casadi + IPOPT)?

The checks live in machine.py (one machine, a switch) and composite.py (a schedule); heavy modules
(casadi, mujoco) load on the first call, never at import.
"""

from __future__ import annotations

from fsmtool.check.feasibility.composite import check_composite as check_composite_feasibility
from fsmtool.check.feasibility.machine import (
    check_machine_feasibility,
    check_spatial_transitions,
    check_switch,
    check_switch_poses,
)

__all__ = ["check_composite_feasibility", "check_machine_feasibility", "check_spatial_transitions",
           "check_switch", "check_switch_poses"]
