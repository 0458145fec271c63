"""One cached casadi engine per bound model: the symbolic model, its planted reductions and their NLPs."""

from __future__ import annotations

import functools

import numpy as np

from fsmtool.body.bind import KEEP_PHYSICS, load_body
from fsmtool.body.locate import model_file
from fsmtool.check.feasibility.dynamics import BOTH, Planted, build_planted
from fsmtool.check.feasibility.kinematics import SymbolicModel, build_symbolic
from fsmtool.errors import ModelError
from fsmtool.spec.model import ModelRef, Physics


class Engine:
    """The symbolic model of one planar MJCF; reductions and NLPs are built on first use and kept."""

    spatial = False

    def __init__(self, body):
        self.path = body.path
        self.sym: SymbolicModel = build_symbolic(body.model, body.biped)
        self._planted: dict[str, Planted] = {}
        self._nlp: dict = {}
        self._symmetric: bool | None = None
        self._profile: dict = {}

    def planted(self, mode: str) -> Planted:
        if mode not in self._planted:
            self._planted[mode] = build_planted(self.sym, mode)
        return self._planted[mode]

    def nlp(self, mode: str):
        """The transition NLP of a planted mode; a mirror-symmetric model shares the left one."""
        from fsmtool.check.feasibility.transition import MirroredNLP, TransitionNLP

        if mode not in self._nlp:
            if mode == "r" and self.mirror_symmetric():
                self._nlp[mode] = MirroredNLP(self.nlp("l"), self.planted("r"))
            else:
                self._nlp[mode] = TransitionNLP(self.planted(mode))
        return self._nlp[mode]

    def profile(self, mode: str):
        """The fast smooth-profile witness of a planted mode."""
        from fsmtool.check.feasibility.transition import ProfileCheck

        if mode not in self._profile:
            self._profile[mode] = ProfileCheck(self.planted(mode))
        return self._profile[mode]

    def mirror_symmetric(self) -> bool:
        """Do the legs mirror each other (same dynamics with left and right swapped)? Tested numerically."""
        if self._symmetric is None:
            left, right = self.planted("l"), self.planted("r")
            rng = np.random.default_rng(0)
            same = all(np.array_equal(getattr(left, f), getattr(right, f))
                       for f in ("lower", "upper", "torque", "support"))
            same = same and left.free_torque == tuple(k + 3 if k < 3 else k - 3 for k in right.free_torque)
            for _ in range(3):
                r, v, a = (rng.uniform(-0.5, 0.5, 6) for _ in range(3))
                sw = np.r_[3:6, 0:3]
                tl = np.array(left.inverse(r, v, a)).ravel()
                tr = np.array(right.inverse(r[sw], v[sw], a[sw])).ravel()[sw]
                sl, sr = np.array(left.swing_sole(r)), np.array(right.swing_sole(r[sw]))
                same = same and np.allclose(tl, tr, rtol=1e-9, atol=1e-9) and np.allclose(sl, sr, atol=1e-12)
            self._symmetric = bool(same)
        return self._symmetric

    def reduced(self, pose: dict[str, float], mode: str) -> np.ndarray:
        """A joint pose (joint name -> angle) as the reduced coordinates of ``mode``."""
        names = self.planted(mode).names
        try:
            return np.array([pose[name] for name in names])
        except KeyError as exc:
            raise ModelError(f"joint {exc.args[0]!r} of the model has no key-pose angle") from None

    def names(self, mode: str) -> tuple[str, ...]:
        p = self.planted(mode)
        if mode == BOTH:
            return tuple(name[:-2] for name in p.names)  # "knee_l" -> "knee": both legs alike
        return p.names


# Intervals of a 3D transition NLP: twelve joints at the planar 12 knots take 4 s to differentiate and
# 5 s to solve here, at 8 2.6 s and 0.75 s; natural_walk3d's shortest times moved from 0.0968 to
# 0.0969 s ('swing') and from 0.206 to 0.197 s ('loading', limits checked at fewer points).
KNOTS_3D = 8


class SpatialEngine:
    """A 3D body's planted models (one foot planted; spatial_dynamics.py) and their NLPs, built on first use.

    No double support (its two feet close a loop the reduction does not take) and no mirrored NLP: the
    left- and right-planted problems are built each on its own.
    """

    spatial = True

    def __init__(self, body):
        from fsmtool.check.feasibility.rigid import build_rigid

        self.path = body.path
        self.body = body
        biped = body.biped
        self.rigid = build_rigid(body.model, (biped.root_body, *biped.foot_bodies))
        self._planted: dict[str, Planted] = {}
        self._nlp: dict = {}
        self._profile: dict = {}

    def planted(self, mode: str) -> Planted:
        from fsmtool.check.feasibility.spatial_dynamics import build_planted3d

        if mode == BOTH:
            raise ModelError("the 3D transition checks plant one foot; double support is not reduced")
        if mode not in self._planted:
            self._planted[mode] = build_planted3d(self.body, self.rigid, mode)
        return self._planted[mode]

    def nlp(self, mode: str):
        from fsmtool.check.feasibility.transition import TransitionNLP

        if mode not in self._nlp:
            self._nlp[mode] = TransitionNLP(self.planted(mode), knots=KNOTS_3D)
        return self._nlp[mode]

    def profile(self, mode: str):
        from fsmtool.check.feasibility.transition import ProfileCheck

        if mode not in self._profile:
            self._profile[mode] = ProfileCheck(self.planted(mode))
        return self._profile[mode]

    def reduced(self, pose: dict[str, float], mode: str) -> np.ndarray:
        return np.array([pose.get(name, 0.0) for name in self.planted(mode).names])

    def names(self, mode: str) -> tuple[str, ...]:
        return self.planted(mode).names


@functools.lru_cache(maxsize=8)
def _engine(model: ModelRef, physics: Physics, mtime: float):
    body = load_body(model, physics)
    return SpatialEngine(body) if body.biped.channel_set.spatial else Engine(body)


def engine_for(model: ModelRef, physics: Physics = KEEP_PHYSICS) -> Engine | SpatialEngine:
    """The cached engine of a model as bound (rebuilt when its MJCF file changes): planar or 3D."""
    return _engine(model, physics, model_file(model).stat().st_mtime)
