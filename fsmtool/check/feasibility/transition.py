"""The transition NLP: the shortest joint trajectory from one key pose to the next, by IPOPT.

The motion starts at rest (a PD servo that has settled on its key pose has no velocity left) and must
pass through the next key pose by the end of the time it is given, at any speed within the velocity
limits (the state may hand over before the body settles there).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fsmtool.check.feasibility.dynamics import BOTH, Planted

KNOTS = 12  # intervals of constant joint acceleration: a bang-bang profile to a few per cent
T_MAX = 10.0  # [s] longest transition the NLP considers
_REGULARISE = 1e-6  # [s^3] weight of the integrated squared acceleration: picks one of many optima
_IPOPT = {
    "ipopt.print_level": 0,
    "print_time": False,
    "ipopt.sb": "yes",
    "ipopt.max_iter": 300,
    "ipopt.tol": 1e-7,
    "ipopt.hessian_approximation": "limited-memory",
}


@dataclass(frozen=True)
class TransitionResult:
    """The outcome of one transition NLP."""

    solved: bool  # IPOPT found a (locally) optimal trajectory
    min_time: float  # [s] shortest feasible duration (nan unless solved)
    binding: tuple[str, int] | None  # ("velocity" | "torque" | "ground" | "range", reduced index)
    peak_torque: np.ndarray | None  # [N m] per reduced coordinate on the shortest trajectory
    status: str  # IPOPT's return status
    path: np.ndarray | None = None  # (n, knots + 1) [rad] the shortest trajectory's joint angles at the knots


class TransitionNLP:
    """A cached nlpsol for one planted mode; every pose, limit and floor enters through bounds."""

    def __init__(self, planted: Planted, knots: int = KNOTS, graph: str = "SX"):
        """``graph`` "MX" keeps the dynamics as calls of the planted Functions (a 3D body's twelve joints:
        its expressions inlined at every knot take seconds to differentiate); "SX" inlines them."""
        import casadi as ca

        self.planted = planted
        self.knots = knots
        n = len(planted.names)
        self.n = n
        sym = getattr(ca, graph).sym
        t = sym("T")
        q = sym("q", n, knots + 1)
        v = sym("v", n, knots + 1)
        a = sym("a", n, knots)
        h = t / knots
        dyn = []
        for k in range(knots):
            # exact integration of a constant acceleration over each interval
            dyn.append(q[:, k + 1] - (q[:, k] + h * v[:, k] + h * h / 2 * a[:, k]))
            dyn.append(v[:, k + 1] - (v[:, k] + h * a[:, k]))
        inverse = planted.inverse.map(knots)
        last = planted.inverse(q[:, -1], v[:, -1], a[:, -1])  # at the final pose, still accelerating
        tau = ca.horzcat(inverse(q[:, :knots], v[:, :knots], a), last)
        sole = []
        if planted.mode != BOTH:
            sole_fn = planted.swing_sole.map(knots - 1)
            sole = [ca.vec(sole_fn(q[:, 1:knots])[1, :])]
        g = ca.vertcat(*dyn, ca.vec(tau), *sole)
        self.n_dyn = 2 * n * knots
        self.n_tau = n * (knots + 1)
        self.n_sole = 0 if planted.mode == BOTH else (knots - 1) * planted.swing_sole.size2_out(0)
        w = ca.vertcat(t, ca.vec(q), ca.vec(v), ca.vec(a))
        objective = t + _REGULARISE * h * ca.sumsqr(a)
        self.solver = ca.nlpsol("transition", "ipopt", {"x": w, "f": objective, "g": g}, dict(_IPOPT))

    def _split(self, w: np.ndarray):
        n, k = self.n, self.knots
        t = w[0]
        q = w[1 : 1 + n * (k + 1)].reshape(k + 1, n).T
        v = w[1 + n * (k + 1) : 1 + 2 * n * (k + 1)].reshape(k + 1, n).T
        a = w[1 + 2 * n * (k + 1) :].reshape(k, n).T
        return t, q, v, a

    def solve(self, start, end, velocity, floor: float, t_lower: float, t_guess: float) -> TransitionResult:
        """Shortest motion from rest at ``start`` through ``end`` in the limits; sole above ``floor`` [m]."""
        p, n, k = self.planted, self.n, self.knots
        start = np.clip(np.asarray(start, float), p.lower, p.upper)
        end = np.clip(np.asarray(end, float), p.lower, p.upper)
        velocity = np.asarray(velocity, float)
        big = 1e6
        ql = np.tile(np.where(np.isfinite(p.lower), p.lower, -big), (k + 1, 1))
        qu = np.tile(np.where(np.isfinite(p.upper), p.upper, big), (k + 1, 1))
        ql[0] = qu[0] = start
        ql[-1] = qu[-1] = end
        vl = np.tile(-velocity, (k + 1, 1))
        vu = np.tile(velocity, (k + 1, 1))
        vl[0] = vu[0] = 0.0  # start at rest; the end velocity is free within the limits
        lbx = np.concatenate([[t_lower], ql.ravel(), vl.ravel(), np.full(n * k, -big)])
        ubx = np.concatenate([[max(T_MAX, t_lower * 1.01)], qu.ravel(), vu.ravel(), np.full(n * k, big)])
        limit = np.where(np.isfinite(p.torque), p.torque, big)
        limit[list(p.free_torque)] = big
        lbg = np.concatenate([np.zeros(self.n_dyn), np.tile(-limit, k + 1), np.full(self.n_sole, floor)])
        ubg = np.concatenate([np.zeros(self.n_dyn), np.tile(limit, k + 1), np.full(self.n_sole, big)])
        # initial guess: a smooth rest-to-rest cosine profile of duration t_guess
        s = np.linspace(0.0, 1.0, k + 1)
        delta = end - start
        q0 = start[:, None] + delta[:, None] * (1 - np.cos(np.pi * s)) / 2
        v0 = delta[:, None] * np.pi / (2 * t_guess) * np.sin(np.pi * s)
        sm = (s[:-1] + s[1:]) / 2
        a0 = delta[:, None] * np.pi**2 / (2 * t_guess**2) * np.cos(np.pi * sm)
        x0 = np.concatenate([[t_guess], q0.T.ravel(), v0.T.ravel(), a0.T.ravel()])
        x0 = np.clip(x0, lbx, ubx)
        sol = self.solver(x0=x0, lbx=lbx, ubx=ubx, lbg=lbg, ubg=ubg)
        stats = self.solver.stats()
        status = str(stats.get("return_status", ""))
        if not stats.get("success", False):
            return TransitionResult(False, float("nan"), None, None, status)
        w = np.array(sol["x"]).ravel()
        lam_x = np.abs(np.array(sol["lam_x"]).ravel())
        lam_g = np.abs(np.array(sol["lam_g"]).ravel())
        t, q, v, a = self._split(w)
        _, lq, lv, _ = self._split(lam_x)
        tau_lam = lam_g[self.n_dyn : self.n_dyn + self.n_tau].reshape(k + 1, n).T
        g = np.array(sol["g"]).ravel()
        tau = g[self.n_dyn : self.n_dyn + self.n_tau].reshape(k + 1, n).T
        # Rank the active limits by the sensitivity of the shortest time to a relative change of each
        # limit (multiplier x limit), so that rad/s, N m and metres compare.
        weights = {
            "velocity": lv[:, 1:].sum(axis=1) * velocity,  # the start is a rest condition
            "torque": tau_lam.sum(axis=1) * np.where(limit < big, limit, 0.0),  # free ankles never bind
            "range": lq[:, 1:-1].sum(axis=1),  # per radian of range
        }
        # the lower bound on T is the velocity bound of the joint that has the farthest to go
        ratio = np.abs(end - start) / velocity
        weights["velocity"][int(np.argmax(ratio))] += lam_x[0] * t_lower
        candidates = [(float(val[i]), kind, i) for kind, val in weights.items() for i in range(n)]
        if self.n_sole:
            # per 5 cm of clearance: the size of a typical tolerance
            candidates.append((0.05 * float(lam_g[self.n_dyn + self.n_tau :].sum()), "ground", -1))
        best = max(candidates)
        binding = (best[1], best[2]) if best[0] > 1e-9 else None
        return TransitionResult(True, float(t), binding, np.max(np.abs(tau), axis=1), status, q)


class MirroredNLP:
    """The left-planted NLP serving the right-planted mode of a mirror-symmetric model (legs swapped)."""

    def __init__(self, left: TransitionNLP, planted: Planted):
        self.left = left
        self.planted = planted
        self.swap = np.r_[3:6, 0:3]

    def solve(self, start, end, velocity, floor: float, t_lower: float, t_guess: float) -> TransitionResult:
        sw = self.swap
        res = self.left.solve(np.asarray(start)[sw], np.asarray(end)[sw], np.asarray(velocity)[sw],
                              floor, t_lower, t_guess)
        binding = res.binding
        if binding is not None and binding[1] >= 0:
            binding = (binding[0], int(sw[binding[1]]))
        peak = None if res.peak_torque is None else res.peak_torque[sw]
        path = None if res.path is None else res.path[sw]
        return TransitionResult(res.solved, res.min_time, binding, peak, res.status, path)


class ProfileCheck:
    """A fast witness: smooth profiles from rest over the whole time, checked at sample points.

    A quarter cosine (from rest, arriving at speed: half the peak acceleration) and a half cosine (rest
    to rest: gentler arrival). When one keeps every limit the transition is feasible and IPOPT is not
    needed; most sound machines are decided this way. Only when both fail does the NLP look further.
    """

    SAMPLES = 2 * KNOTS + 1  # twice as fine as the NLP's knots

    def __init__(self, planted: Planted):
        self.planted = planted
        self.inverse = planted.inverse.map(self.SAMPLES)
        self.sole = None if planted.mode == BOTH else planted.swing_sole.map(self.SAMPLES - 2)

    def feasible(self, start, end, velocity, floor: float, duration: float) -> bool:
        t = min(duration, T_MAX)
        s = np.linspace(0.0, 1.0, self.SAMPLES)
        start = np.asarray(start, float)[:, None]
        delta = np.asarray(end, float)[:, None] - start
        w = np.pi / 2  # quarter cosine: q = 1 - cos(w s), at rest at s = 0 only
        quarter = (start + delta * (1 - np.cos(w * s)), delta * w / t * np.sin(w * s),
                   delta * (w / t) ** 2 * np.cos(w * s))
        half = (start + delta * (1 - np.cos(np.pi * s)) / 2, delta * np.pi / (2 * t) * np.sin(np.pi * s),
                delta * np.pi**2 / (2 * t**2) * np.cos(np.pi * s))
        return any(self._keeps_limits(*profile, velocity, floor) for profile in (quarter, half))

    def _keeps_limits(self, q, v, a, velocity, floor: float) -> bool:
        p = self.planted
        if np.any(np.abs(v) > np.asarray(velocity)[:, None]):
            return False
        tau = np.abs(np.array(self.inverse(q, v, a)))
        limited = [k for k in range(len(p.names)) if k not in p.free_torque]
        if np.any(tau[limited] > p.torque[limited][:, None]):
            return False
        if self.sole is not None and np.min(np.array(self.sole(q[:, 1:-1]))[1]) < floor:
            return False
        return True
