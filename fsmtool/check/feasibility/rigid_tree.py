"""MuJoCo's body tree as adam-robotics links and joints, for rigid.py: one link per joint, at its anchor.

adam 0.5.0's own MuJoCo reader gives each joint of a body an edge of its own and puts the child's frame
at the joint's anchor, which is wrong for bodies with several joints (biped3d's hips) or with anchored
joints (gymnasium's Walker2d). Here each MuJoCo body is a chain of one link per joint, the links at the
joints' anchors, the body's inertia and its children offset back from the last anchor, so the tree is
MuJoCo's exactly. Hinge and slide joints; a free root joint is left to adam's floating base. adam is
imported on the first call only (rigid.py imports it first, without adam's own MuJoCo reader).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

FREE, BALL, SLIDE, HINGE = 0, 1, 2, 3  # mjtJoint values
WORLD = "world"


def _matrix(quat) -> np.ndarray:
    """The rotation matrix of a MuJoCo quaternion (w, x, y, z), normalised first."""
    w, x, y, z = np.asarray(quat, float) / np.linalg.norm(quat)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def _rpy(quat: np.ndarray) -> np.ndarray:
    """URDF's fixed-axis roll, pitch, yaw of a MuJoCo quaternion: R = Rz(yaw) Ry(pitch) Rx(roll)."""
    r = _matrix(quat)
    pitch = np.arctan2(-r[2, 0], np.hypot(r[0, 0], r[1, 0]))
    if np.hypot(r[0, 0], r[1, 0]) > 1e-12:
        return np.array([np.arctan2(r[2, 1], r[2, 2]), pitch, np.arctan2(r[1, 0], r[0, 0])])
    return np.array([0.0, pitch, np.arctan2(-r[0, 1], r[1, 1])])  # pitch +-90 deg: the roll taken 0


@dataclass
class _Origin:  # the descriptions adam's StdLink and StdJoint read (URDF's fields)
    xyz: np.ndarray  # [m]
    rpy: np.ndarray  # [rad]


@dataclass
class _Inertia:  # [kg m^2]
    ixx: float
    ixy: float
    ixz: float
    iyy: float
    iyz: float
    izz: float


@dataclass
class _Inertial:
    mass: float  # [kg]
    inertia: _Inertia
    origin: _Origin


@dataclass
class _Link:
    name: str
    inertial: _Inertial
    visuals: list
    collisions: list


@dataclass
class _Joint:
    name: str
    parent: str
    child: str
    joint_type: str
    axis: np.ndarray | None
    origin: _Origin
    limit: None


def _joint_class():
    """adam's StdJoint with a slide's motion subspace corrected."""
    from adam.model.std_factories.std_joint import StdJoint

    class Joint(StdJoint):
        def motion_subspace(self):
            if self.type != "prismatic":
                return super().motion_subspace()
            # adam 0.5.0 stacks zeros(3) three times here (a 12-row subspace); a slide's is (axis, 0)
            z = self.math.zeros(1)
            return self.math.vertcat(self.axis[0], self.axis[1], self.axis[2], z, z, z)

    return Joint


class _Tree:
    """The links and joints of MuJoCo's tree, built body by body in MuJoCo's order (parents first), with
    each body's link name and anchor [m] (its last joint's position in the body's frame)."""

    def __init__(self, model, math):
        self.model, self.math, self.joint_class = model, math, _joint_class()
        self.zero = np.zeros(3)  # [m, rad] every zero offset of this tree; shared with no other tree
        self.links, self.joints, self.anchors, self.names = [], [], {0: self.zero}, {0: WORLD}
        self.free_root = any(int(model.jnt_type[j]) == FREE for j in range(model.njnt))
        if not self.free_root:
            self.links.append(self._link(WORLD, None, self.zero))
        for b in range(1, model.nbody):
            self._add_body(b)

    def _link(self, name: str, body: int | None, anchor: np.ndarray):
        """Body ``body``'s link with its frame at ``anchor``; None: a massless link (the world, or one
        between two joints of a body)."""
        from adam.model.std_factories.std_link import StdLink

        model = self.model
        if body is None:
            inertial = _Inertial(0.0, _Inertia(0, 0, 0, 0, 0, 0), _Origin(self.zero, self.zero))
        else:
            ixx, iyy, izz = (float(v) for v in model.body_inertia[body])
            centre = np.array(model.body_ipos[body], float) - anchor  # from the link's frame at the anchor
            origin = _Origin(centre, _rpy(model.body_iquat[body]))
            inertia = _Inertia(ixx, 0, 0, iyy, 0, izz)  # principal axes: the origin's rotation
            inertial = _Inertial(float(model.body_mass[body]), inertia, origin)
        return StdLink(_Link(name, inertial, [], []), self.math)

    def _joint(self, name, parent, child, kind, axis, xyz, rpy):
        return self.joint_class(_Joint(name, parent, child, kind, axis, _Origin(xyz, rpy), None), self.math)

    def _add_body(self, b: int) -> None:
        """Body ``b``'s link and what joins it to its parent: its joints, a fixed joint if it has none,
        nothing if it is the floating base."""
        model = self.model
        parent = int(model.body_parentid[b])
        own = [j for j in np.flatnonzero(model.jnt_bodyid == b) if int(model.jnt_type[j]) != FREE]
        anchor = np.array(model.jnt_pos[own[-1]], float) if own else self.zero
        self.names[b], self.anchors[b] = f"body{b}", anchor
        self.links.append(self._link(self.names[b], b, anchor))
        if self.free_root and parent == 0:
            return  # the floating base
        xyz = np.array(model.body_pos[b], float) - self.anchors[parent]  # [m] from the parent's link frame
        rpy = _rpy(np.array(model.body_quat[b], float))
        if not own:
            self.joints.append(self._joint(f"fixed{b}", self.names[parent], self.names[b], "fixed", None,
                                           xyz, rpy))
            return
        self._add_joint_chain(b, own, xyz, rpy)

    def _add_joint_chain(self, b: int, own: list, xyz: np.ndarray, rpy: np.ndarray) -> None:
        """Body ``b``'s joints ``own`` in order, a massless link between each two: the first placed by the
        body's pose in its parent (``xyz``, ``rpy``), each next one from the anchor before it."""
        model = self.model
        rot = _matrix(model.body_quat[b])
        previous_name, previous_anchor = self.names[int(model.body_parentid[b])], None
        for k, j in enumerate(own):
            here = np.array(model.jnt_pos[j], float)
            child = self.names[b] if k == len(own) - 1 else f"body{b}joint{k}"
            if child != self.names[b]:
                self.links.append(self._link(child, None, self.zero))
            if previous_anchor is None:
                origin = (xyz + rot @ here, rpy)
            else:
                origin = (here - previous_anchor, self.zero)
            kind = "revolute" if int(model.jnt_type[j]) == HINGE else "prismatic"
            self.joints.append(self._joint(f"joint{j}", previous_name, child, kind,
                                           np.array(model.jnt_axis[j], float), *origin))
            previous_name, previous_anchor = child, here


def tree_factory(model, math):
    """An adam ModelFactory of MuJoCo's tree (one link per joint, each at its joint's anchor), each body's
    link name and anchor [m], and whether the root joint is free (adam's floating base)."""
    from adam.model.abc_factories import ModelFactory

    tree = _Tree(model, math)

    class Factory(ModelFactory):
        def build_link(self):  # pragma: no cover - the links are built above
            raise NotImplementedError

        def build_joint(self):  # pragma: no cover
            raise NotImplementedError

        def get_links(self):
            return tree.links

        def get_joints(self):
            return tree.joints

        def get_frames(self):
            return []

    return Factory(math, "mjcf"), tree.names, tree.anchors, tree.free_root
