"""Joint moments and powers over the gait cycle, in the clinical convention and per kilogram of body mass,
against a published reference: from the inverse dynamics of fsmtool/analysis/inverse.py.

Clinical convention (the reference's, Plug-in Gait): internal moments, hip and knee extensor +, ankle
plantarflexor +, hip abductor +, ankle evertor +; power generation + (moment times angular velocity, a
joint doing positive work on its segments). Every moment is the opposite of its joint's clinical angle
direction (extension against flexion, plantarflexion against dorsiflexion, abduction against adduction), so
the mapping from fsmtool's signs is one rule: ``-ANGLE_SIGN`` times the convention's torque.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fsmtool.analysis.cycles import N_POINTS, Cycle
from fsmtool.analysis.normative import CLINICAL_SIGN, SIDE_SIGN
from fsmtool.spec.model import SIDE_NAMES

PERCENT = np.linspace(0.0, 100.0, N_POINTS)  # [%] of the cycle
MAX_CYCLES = 10  # per leg, spread over the run: the kinetics' cost is bounded whatever the run's length
# fsmtool's angle times this is the clinical angle's direction, per leg (left, right): the sagittal ones
# and hip adduction are fsmtool.analysis.normative's (the one home of the angles' signs); ankle inversion
# is -roll on the left leg and +roll on the right, as hip adduction (docs/conventions.md: a roll + turns
# the sole's +y edge up, the outer edge on the left).
ANGLE_SIGN = {**{k: (v, v) for k, v in CLINICAL_SIGN.items()}, "hip_roll": SIDE_SIGN["hip_adduction"],
              "ankle_roll": SIDE_SIGN["hip_adduction"]}
# (channel kind, clinical name of its moment, of its power; None: the reference has none by that name)
VARIABLES = (("hip", "hip_moment", "hip_power"), ("knee", "knee_moment", "knee_power"),
             ("ankle", "ankle_moment", "ankle_power"), ("hip_roll", "hip_abductor_moment", None),
             ("ankle_roll", "ankle_evertor_moment", None))
# each kind's joint and plane, and what its moment's + is
TITLES = {"hip": ("hip", "extensor +"), "knee": ("knee", "extensor +"), "ankle": ("ankle", "plantarflexor +"),
          "hip_roll": ("hip (coronal)", "abductor +"), "ankle_roll": ("ankle (coronal)", "evertor +")}


@dataclass(frozen=True)
class Kinetics:
    """Each kinetic cycle's moment and power curves (clinical convention, per kg)."""

    kinds: tuple[str, ...]  # channel kinds, VARIABLES order (3D bodies add the coronal ones)
    cycles: list[Cycle]
    moment: np.ndarray  # (n, N_POINTS, K) [N m/kg]
    power: np.ndarray  # (n, N_POINTS, K) [W/kg]

    def side(self, s: int) -> np.ndarray:
        return np.array([c.side == s for c in self.cycles], bool)


def kinetic_cycles(cycles: list[Cycle], most: int = MAX_CYCLES) -> list[Cycle]:
    """At most ``most`` cycles of each leg, evenly spread over the run (all when there are fewer)."""
    out = []
    for side in (0, 1):
        mine = [c for c in cycles if c.side == side]
        if len(mine) > most:
            mine = [mine[i] for i in np.linspace(0, len(mine) - 1, most).round().astype(int)]
        out += mine
    return out


def resample(index: np.ndarray, values: np.ndarray, start: int, end: int, n: int = N_POINTS) -> np.ndarray:
    """(n, k) of ``values`` (S, k) known at the recorded steps ``index`` (ascending), linear over the
    steps ``start`` .. ``end`` (0 to 100 %)."""
    lo, hi = np.searchsorted(index, [start, end + 1])
    at, part = index[lo:hi], values[lo:hi]
    grid = np.linspace(start, end, n)
    if at.size == 0:
        return np.full((n, values.shape[1]), np.nan)
    return np.stack([np.interp(grid, at, col) for col in part.T], axis=1)


def clinical_kinetics(dynamics, cycles: list[Cycle], channel_set) -> Kinetics:
    """The cycles' clinical moment [N m/kg] and power [W/kg] curves from ``dynamics``
    (fsmtool.analysis.inverse.Dynamics, its columns in ``channel_set.legs`` order)."""
    legs = list(channel_set.legs)
    kinds = tuple(k for k, _, _ in VARIABLES if f"{k}_l" in channel_set.names)
    moments, powers = [], []
    for c in cycles:
        cols = [legs.index(channel_set.leg(kind, c.side)) for kind in kinds]
        sign = np.array([-ANGLE_SIGN[kind][c.side] for kind in kinds])
        both = np.concatenate([dynamics.moment[:, cols] * sign, dynamics.power[:, cols]], axis=1)
        curves = resample(dynamics.index, both, c.start, c.end) / dynamics.mass
        moments.append(curves[:, :len(kinds)])
        powers.append(curves[:, len(kinds):])
    shape = (0, N_POINTS, len(kinds))
    return Kinetics(kinds, cycles, np.array(moments).reshape(-1, N_POINTS, len(kinds)) if moments
                    else np.zeros(shape), np.array(powers).reshape(-1, N_POINTS, len(kinds)) if powers
                    else np.zeros(shape))


def _compare(mean: np.ndarray, reference, name: str | None) -> dict:
    """Peaks of a mean curve over PERCENT and, where ``reference`` has curve ``name``, its r and RMS."""
    out = {"max": round(float(mean.max()), 4), "max_at_percent": round(float(PERCENT[mean.argmax()]), 1),
           "min": round(float(mean.min()), 4), "min_at_percent": round(float(PERCENT[mean.argmin()]), 1),
           "human": None}
    if reference is not None and name is not None and name in reference.curves:
        from fsmtool.analysis.reference import PERCENT_REF

        human = reference.band(name, PERCENT_REF)[0]
        biped = np.interp(PERCENT_REF, PERCENT, mean)
        r = float(np.corrcoef(biped, human)[0, 1]) if np.std(biped) > 1e-12 else 0.0
        out["human"] = {"curve": name, "r": round(r, 4),
                        "rms": round(float(np.sqrt(np.mean((biped - human) ** 2))), 4),
                        "max": round(float(human.max()), 4), "min": round(float(human.min()), 4)}
    return out


def kinetics_figures(kinetics: Kinetics, mass: float, reference) -> dict:
    """metrics.json's ``gait.kinetics``: per joint, the mean (both legs) moment and power curves' peaks
    and their r and RMS against ``reference``'s curves."""
    names = {k: (m, p) for k, m, p in VARIABLES}
    joints = {}
    for j, kind in enumerate(kinetics.kinds):
        moment_name, power_name = names[kind]
        joints[kind] = {"moment_n_m_per_kg": _compare(kinetics.moment[:, :, j].mean(axis=0), reference,
                                                      moment_name),
                        "power_w_per_kg": _compare(kinetics.power[:, :, j].mean(axis=0), reference,
                                                   power_name)}
    return {"cycles": {name: int(kinetics.side(s).sum()) for s, name in enumerate(SIDE_NAMES)},
            "mass_kg": round(mass, 4), "method": "mj_inverse", "joints": joints}
