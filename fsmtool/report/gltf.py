"""motion.gltf: the biped as glTF 2.0, one file (its buffer inline, base64): each body a node animated by
translation and rotation channels from forward kinematics, its geoms meshes under it (boxes, spheres,
ellipsoids; capsules and cylinders approximated by rings of vertices).

glTF is y up: a MuJoCo point (x, y, z) is (x, z, -y) here, and rotations are turned the same way, so a
body's node stands where MuJoCo put it.
"""

from __future__ import annotations

import base64
import json

import numpy as np

from fsmtool.report.motion import Motion

SEGMENTS = 16  # vertices around a ring of a round geom
RINGS = 8  # rings from a pole to the equator of a sphere or a capsule's cap
TO_GLTF = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])  # MuJoCo's axes -> glTF's (y up)
FLOAT, UINT32 = 5126, 5125  # glTF's component types
ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER = 34962, 34963


def _rings(radius: float, half: float, caps: bool) -> tuple[np.ndarray, np.ndarray]:
    """(vertices, triangles) of a round shape along z: a capsule (``caps``: hemispheres beyond +-``half``),
    a cylinder (flat ends at +-``half``) or, with ``half`` 0 and caps, a sphere."""
    around = np.linspace(0.0, 2 * np.pi, SEGMENTS, endpoint=False)
    if caps:  # latitude from the south pole to the north, the equator twice (the straight part between)
        lat = np.linspace(-np.pi / 2, np.pi / 2, 2 * RINGS + 1)
        lat = np.concatenate([lat[:RINGS + 1], lat[RINGS:]])
        shift = np.where(np.arange(lat.size) <= RINGS, -half, half)
        r, z = radius * np.cos(lat), radius * np.sin(lat) + shift
    else:  # the end discs' centres (radius 0) and the rim
        r, z = np.array([0.0, radius, radius, 0.0]), np.array([-half, -half, half, half])
    vertices = np.array([(ri * np.cos(a), ri * np.sin(a), zi) for ri, zi in zip(r, z, strict=True)
                         for a in around])
    triangles = []
    for ring in range(r.size - 1):
        for k in range(SEGMENTS):
            a, b = ring * SEGMENTS + k, ring * SEGMENTS + (k + 1) % SEGMENTS
            triangles += [(a, b, b + SEGMENTS), (a, b + SEGMENTS, a + SEGMENTS)]
    return vertices, np.array(triangles)


def _box(half: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    corners = np.array([(x, y, z) for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], float) * half
    faces = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    return corners, np.array([t for a, b, c, d in faces for t in ((a, b, c), (a, c, d))])


def geom_mesh(kind: str, size: np.ndarray):
    """(vertices [m] in the geom's frame, triangles) of a MuJoCo geom of type name ``kind``; None for
    what has no solid shape here (a plane, a height field, a mesh)."""
    if kind == "BOX":
        return _box(np.asarray(size, float))
    if kind == "SPHERE":
        return _rings(size[0], 0.0, True)
    if kind == "ELLIPSOID":
        vertices, triangles = _rings(1.0, 0.0, True)
        return vertices * np.asarray(size, float), triangles
    if kind in ("CAPSULE", "CYLINDER"):
        return _rings(size[0], size[1], kind == "CAPSULE")
    return None


def turned(quats: np.ndarray) -> np.ndarray:
    """MuJoCo quaternions (..., 4) as (w, x, y, z) -> glTF's rotations (x, y, z, w) in glTF's axes."""
    quats = np.asarray(quats, float)
    return np.concatenate([quats[..., 1:] @ TO_GLTF.T, quats[..., :1]], axis=-1)


def continuous(quats: np.ndarray) -> np.ndarray:
    """(F, 4) quaternions each on the side of the one before (q and -q are one rotation), so that glTF's
    interpolation between frames takes the short way."""
    out = np.array(quats, float)
    flips = np.cumsum(np.einsum("ij,ij->i", out[1:], out[:-1]) < 0) % 2
    out[1:][flips == 1] *= -1
    return out


class Blob:
    """The one buffer: each array appended 4-byte aligned, with its view and accessor."""

    def __init__(self) -> None:
        self.data, self.views, self.accessors = bytearray(), [], []

    def add(self, array: np.ndarray, kind: str, target: int | None = None, bounds: bool = False) -> int:
        array = np.ascontiguousarray(array, np.uint32 if kind == "SCALAR" and target else np.float32)
        self.data += b"\0" * (-len(self.data) % 4)
        view = {"buffer": 0, "byteOffset": len(self.data), "byteLength": array.nbytes}
        if target is not None:
            view["target"] = target
        self.data += array.tobytes()
        self.views.append(view)
        accessor = {"bufferView": len(self.views) - 1, "componentType": UINT32 if array.dtype == np.uint32
                    else FLOAT, "count": int(array.shape[0]), "type": kind}
        if bounds:  # glTF requires them of positions and of an animation's times
            flat = array.reshape(array.shape[0], -1)
            accessor["min"], accessor["max"] = flat.min(axis=0).tolist(), flat.max(axis=0).tolist()
        self.accessors.append(accessor)
        return len(self.accessors) - 1


def _geoms(motion: Motion, blob: Blob, body: int, nodes: list, meshes: list, materials: list) -> list[int]:
    """The nodes of ``body``'s geoms (each with its mesh and colour), in the body's frame."""
    import mujoco

    model, children = motion.model, []
    for g in np.flatnonzero(model.geom_bodyid == body):
        shape = geom_mesh(mujoco.mjtGeom(model.geom_type[g]).name.removeprefix("mjGEOM_"), model.geom_size[g])
        if shape is None:
            continue
        vertices, triangles = shape
        material = int(model.geom_matid[g])
        colour = model.mat_rgba[material] if material >= 0 else model.geom_rgba[g]
        materials.append({"pbrMetallicRoughness": {"baseColorFactor": [float(c) for c in colour],
                                                   "metallicFactor": 0.0}})
        position = blob.add(vertices @ TO_GLTF.T, "VEC3", ARRAY_BUFFER, bounds=True)
        indices = blob.add(triangles.reshape(-1), "SCALAR", ELEMENT_ARRAY_BUFFER)
        meshes.append({"primitives": [{"attributes": {"POSITION": position}, "indices": indices,
                                       "material": len(materials) - 1}]})
        nodes.append({"name": model.geom(g).name or f"geom{g}", "mesh": len(meshes) - 1,
                      "translation": (TO_GLTF @ model.geom_pos[g]).tolist(),
                      "rotation": turned(model.geom_quat[g]).tolist()})
        children.append(len(nodes) - 1)
    return children


def gltf_text(motion: Motion, name: str) -> str:
    """The glTF 2.0 document (JSON, buffer inline) of ``motion``, its animation called ``name``."""
    model, blob = motion.model, Blob()
    nodes, meshes, materials, roots, channels, samplers = [], [], [], [], [], []
    times = blob.add(motion.time - motion.time[0], "SCALAR", bounds=True)
    for k, body in enumerate(motion.bodies):
        children = _geoms(motion, blob, body, nodes, meshes, materials)
        node = {"name": model.body(body).name or f"body{body}",
                "translation": (TO_GLTF @ motion.xpos[0, k]).tolist(),
                "rotation": turned(motion.xquat[0, k]).tolist()}
        if children:
            node["children"] = children
        nodes.append(node)
        roots.append(len(nodes) - 1)
        for path, values, kind in (("translation", motion.xpos[:, k] @ TO_GLTF.T, "VEC3"),
                                   ("rotation", turned(continuous(motion.xquat[:, k])), "VEC4")):
            samplers.append({"input": times, "output": blob.add(values, kind), "interpolation": "LINEAR"})
            channels.append({"sampler": len(samplers) - 1, "target": {"node": len(nodes) - 1, "path": path}})
    uri = "data:application/octet-stream;base64," + base64.b64encode(bytes(blob.data)).decode("ascii")
    document = {"asset": {"version": "2.0", "generator": "fsmtool simulate --export gltf"},
                "scene": 0, "scenes": [{"name": name, "nodes": roots}], "nodes": nodes, "meshes": meshes,
                "materials": materials, "animations": [{"name": name, "channels": channels,
                                                        "samplers": samplers}],
                "buffers": [{"byteLength": len(blob.data), "uri": uri}], "bufferViews": blob.views,
                "accessors": blob.accessors}
    return json.dumps(document, separators=(",", ":")) + "\n"
