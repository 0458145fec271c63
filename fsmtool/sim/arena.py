"""The model a run happens on: the body's own, or the body's MjSpec as the scenario's kinds edit it."""

from __future__ import annotations

import dataclasses

from fsmtool.perturb.terrain import ground_height, ground_profile


class Arena:
    """The compiled model and its Biped for a scenario: the ground profile, the floor, the friction.

    When no perturbation kind edits the model and the friction is the model's own, the run happens on
    the body's compiled model itself (nothing is compiled again); else on a fresh MjSpec of the body
    (``Body.spec()``) that each kind's effect edits in the registry's order, then compiled.
    """

    def __init__(self, scenario, body, duration: float, effects) -> None:
        self.scenario, self.body, self.duration = scenario, body, duration  # [s]
        self.pieces = ground_profile(scenario)
        editors = [effect for effect in effects if effect.edits_model]
        if editors or scenario.friction is not None:
            spec = body.spec()
            for effect in editors:
                effect.edit(spec, self)
            if scenario.friction is not None:
                # MuJoCo takes the larger friction of two touching geoms: set every geom's
                for geom in spec.geoms:
                    geom.friction = [scenario.friction, *list(geom.friction)[1:]]
            self.model = body.compile(spec)
            self.biped = body.bind(self.model)
            grounds = [d for effect in editors if (d := effect.ground_dofs(self.model)) is not None]
            if grounds:  # the feet stand on moving ground: the balance law reads its velocity
                self.biped = dataclasses.replace(self.biped, ground_dof=grounds[0])
        else:
            self.model, self.biped = body.model, body.biped
        self.camera = body.camera

    def ground_height(self, x: float) -> float:
        """[m] the ground's height at ``x`` [m]."""
        return ground_height(self.pieces, x)

    @staticmethod
    def take_floor(spec, keep: bool = False):
        """The model's ground: the first plane of the world body (removed from ``spec`` unless ``keep``), or
        None."""
        import mujoco

        planes = [g for g in spec.worldbody.geoms if g.type == mujoco.mjtGeom.mjGEOM_PLANE]
        if planes and not keep:
            spec.delete(planes[0])
        return planes[0] if planes else None
