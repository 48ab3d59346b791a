"""Labelled faces for the pose, locate and confidence benchmarks and tests.

Each :class:`LabelledFace` is a mesh with its 20 true feature points (FP) and the rotation
that turns it back into the frontal pose (``canonical = rotation @ p``). Kinds:

``ict``, ``ict_caricature``
    ICT Face Model identities (N(0, 1) weights, or tripled: a caricature), re-meshed.
``makehuman``, ``makehuman_exaggerated``
    MakeHuman heads from the anny wheel's CC0 modifiers (pushed 2.5 times further, and through
    the cartoon warp, for the exaggerated kind).
``cartoon``
    The built-in cartoon reference's own mesh, re-meshed (its FP are the reference's).
``creature_ears``, ``creature_snout``, ``creature_ballnose``, ``creature_monkey``, ``creature_ogre``
    Procedural heads (:mod:`devkit.procedural`): ears much wider than the face, a snout, a
    ball nose, a monkey-like muzzle with close-set eyes under a heavy brow, an ogre's long lower
    face with a heavy protruding lower lip under a big nose.

:func:`posed` turns and moves any of them (seeded, full SO(3)); :func:`on_body` puts a head
on a procedural body (arms in T-pose, legs); :func:`in_scene` adds other meshes around.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np
import trimesh

from facerig.mesh import FaceMesh

KINDS = (
    "ict",
    "ict_caricature",
    "makehuman",
    "makehuman_exaggerated",
    "cartoon",
    "creature_ears",
    "creature_snout",
    "creature_ballnose",
    "creature_monkey",
    "creature_ogre",
)


@dataclass(frozen=True, eq=False)
class LabelledFace:
    kind: str
    name: str
    mesh: FaceMesh
    truth: dict
    rotation: np.ndarray = field(default_factory=lambda: np.eye(3))


def random_rotation(rng: np.random.Generator) -> np.ndarray:
    """A rotation drawn uniformly from SO(3) (a unit quaternion from four normals)."""
    q = rng.standard_normal(4)
    w, x, y, z = q / np.linalg.norm(q)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


def transformed(face: LabelledFace, rotation: np.ndarray, translation) -> LabelledFace:
    """``face`` turned by ``rotation`` about the origin and moved by ``translation``."""
    r = np.asarray(rotation, dtype=np.float64)
    t = np.asarray(translation, dtype=np.float64)
    mesh = replace(face.mesh, vertices=face.mesh.vertices @ r.T + t, normals=None)
    truth = {k: np.asarray(v) @ r.T + t for k, v in face.truth.items()}
    return LabelledFace(face.kind, face.name, mesh, truth, face.rotation @ r.T)


def posed(face: LabelledFace, seed: int) -> LabelledFace:
    """``face`` under a seeded random rotation (full SO(3)) and a translation of up to a
    bounding-box diagonal."""
    rng = np.random.default_rng([seed, 7])
    return transformed(face, random_rotation(rng), rng.uniform(-1, 1, 3) * face.mesh.diagonal)


def ict_labelled(model, seed: int, index: int, caricature: bool = False, crop: str = "whole") -> LabelledFace:
    from devkit.datasets import ict_face
    from devkit.remesh import remesh

    rng = np.random.default_rng([seed, index, 11])
    identity = rng.standard_normal(100) * (3.0 if caricature else 1.0)
    face, truth = ict_face(model, identity, None, crop)
    mesh = remesh(face, int(rng.integers(8000, 30000)), seed=seed * 1009 + index)
    kind = "ict_caricature" if caricature else "ict"
    return LabelledFace(kind, f"{kind}-{seed}-{index}", mesh, truth)


def makehuman_labelled(wheel, seed: int, exaggerated: bool = False) -> LabelledFace:
    from devkit.makehuman import synthetic_head

    if exaggerated:
        mesh, truth = synthetic_head(wheel, seed, "cartoon", expressions=False, shape_amount=1.5)
        kind = "makehuman_exaggerated"
    else:
        mesh, truth = synthetic_head(wheel, seed, "human", expressions=True)
        kind = "makehuman"
    return LabelledFace(kind, f"{kind}-{seed}", mesh, truth)


def cartoon_labelled(seed: int) -> LabelledFace:
    from devkit.remesh import remesh
    from facerig.references.registry import load_reference

    ref = load_reference("cartoon")
    rng = np.random.default_rng([seed, 3])
    mesh = remesh(ref.mesh, int(rng.integers(6000, 20000)), seed=seed)
    return LabelledFace("cartoon", f"cartoon-{seed}", mesh, dict(ref.feature_points))


def _with_parts(mesh: FaceMesh, extra: list[tuple[str, np.ndarray, np.ndarray]]) -> FaceMesh:
    verts, tris, part = [mesh.vertices], [mesh.triangles], []
    part.append(np.zeros(mesh.n_triangles, np.int32) if mesh.part_of_triangle is None else mesh.part_of_triangle)
    names = list(mesh.part_names)
    off = mesh.n_vertices
    for name, v, t in extra:
        verts.append(v)
        tris.append(t + off)
        part.append(np.full(len(t), len(names), np.int32))
        names.append(name)
        off += len(v)
    return FaceMesh(
        np.concatenate(verts),
        np.concatenate(tris),
        part_of_triangle=np.concatenate(part),
        part_names=tuple(names),
        source=mesh.source,
    )


CREATURES = {
    "creature_ears": dict(),
    "creature_snout": dict(muzzle_amp=4.5, nose_amp=1.6, lip_amp=1.4, mouth_half_width=2.8),
    "creature_ballnose": dict(ball_nose=2.2, nose_amp=1.0, nose_length=3.2),
    "creature_monkey": dict(
        muzzle_amp=3.0, eye_x=2.4, eye_half_width=1.0, socket_amp=1.8, brow_amp=1.8, nose_amp=0.8, mouth_half_width=3.0
    ),
    "creature_ogre": dict(
        radii=(7.8, 11.0, 9.0),
        nose_amp=3.6,
        mouth_y=-5.6,
        chin_y=-9.6,
        lip_amp=0.9,
        lower_lip_amp=1.4,
        mouth_half_width=2.9,
        chin_amp=0.5,
        jaw_x=5.9,
        brow_amp=1.3,
        socket_amp=1.4,
    ),
}


def creature_labelled(kind: str, seed: int) -> LabelledFace:
    """A procedural creature head of ``kind`` (see :data:`CREATURES`)."""
    from devkit.procedural import HUMAN, procedural_head

    rng = np.random.default_rng([seed, 5])
    params = replace(HUMAN, **CREATURES[kind]).varied(rng, 0.05)
    mesh, truth = procedural_head(params=params, subdivisions=5)
    if kind == "creature_ears":
        ear = trimesh.creation.icosphere(3)
        rx, ry, _ = params.radii
        parts = []
        for s, name in ((-1, "ear_r"), (1, "ear_l")):
            v = np.asarray(ear.vertices) * [6.0, 7.5, 1.2] + [s * (rx + 5.0), params.eye_y, -1.0]
            parts.append((name, v, np.asarray(ear.faces)))
        mesh = _with_parts(mesh, parts)
    return LabelledFace(kind, f"{kind}-{seed}", replace(mesh, source=f"{kind}-{seed}"), truth)


def labelled(kind: str, seed: int, index: int = 0, model=None, wheel=None) -> LabelledFace:
    """One face of ``kind`` (see :data:`KINDS`); ``model`` (ICT) and ``wheel`` (anny) when
    the kind needs them."""
    if kind in ("ict", "ict_caricature"):
        return ict_labelled(model, seed, index, caricature=kind == "ict_caricature")
    if kind in ("makehuman", "makehuman_exaggerated"):
        return makehuman_labelled(wheel, seed * 100 + index, exaggerated=kind == "makehuman_exaggerated")
    if kind == "cartoon":
        return cartoon_labelled(seed * 100 + index)
    if kind in CREATURES:
        return creature_labelled(kind, seed * 100 + index)
    raise ValueError(f"unknown kind {kind!r}")


def procedural_body(head: FaceMesh, seed: int = 0, hunched: bool = False) -> list[tuple[str, np.ndarray, np.ndarray]]:
    """A body under ``head`` (frontal, +y up): neck, torso, arms in T-pose, legs, as parts.

    Sizes follow the head's height H: a neck of 0.45 H diameter, a torso 1.6 H wide and 3 H
    tall, arms 3.2 H long, legs 4 H long. ``hunched``: a creature's posture instead (the Beast's,
    an ogre's), the head thrust forward and sunk between the shoulders: the torso's top at the
    head's mouth and behind it (the chin hangs in front of the chest), a thick neck from the back
    of the skull, and the trapezius rising from the shoulders to behind the cheeks, so that seen
    from the front the silhouette widens from the cheekbones down."""
    if hunched:
        return _hunched_body(head, seed)
    rng = np.random.default_rng(seed)
    lo, hi = head.bounds
    h = hi[1] - lo[1]
    cx, cz = 0.5 * (lo[0] + hi[0]), 0.5 * (lo[2] + hi[2]) - 0.1 * h
    bottom = lo[1] + 0.08 * h
    k = 1.0 + 0.1 * rng.standard_normal()

    def box(name, centre, size):
        b = trimesh.creation.box(extents=size)
        return (name, np.asarray(b.vertices) + centre, np.asarray(b.faces))

    shoulder = bottom - 0.45 * h
    torso_h = 3.0 * h * k
    parts = [
        _capsule("neck", [cx, bottom + 0.15 * h, cz], [cx, shoulder, cz], 0.22 * h),
        box("torso", [cx, shoulder - 0.5 * torso_h, cz], [1.6 * h * k, torso_h, 0.8 * h]),
    ]
    for s in (-1, 1):
        parts.append(
            _capsule(
                f"arm_{'l' if s > 0 else 'r'}",
                [cx + s * 0.7 * h * k, shoulder - 0.2 * h, cz],
                [cx + s * 3.9 * h * k, shoulder - 0.25 * h, cz],
                0.2 * h,
            )
        )
        parts.append(
            _capsule(
                f"leg_{'l' if s > 0 else 'r'}",
                [cx + s * 0.45 * h, shoulder - torso_h, cz],
                [cx + s * 0.55 * h, shoulder - torso_h - 4.0 * h, cz],
                0.27 * h,
            )
        )
    return parts


def _capsule(name, a, b, radius):
    a, b = np.asarray(a, float), np.asarray(b, float)
    c = trimesh.creation.capsule(height=float(np.linalg.norm(b - a)), radius=radius, count=[16, 16])
    rot = trimesh.geometry.align_vectors([0.0, 0.0, 1.0], (b - a) / np.linalg.norm(b - a))[:3, :3]
    return (name, np.asarray(c.vertices) @ rot.T + 0.5 * (a + b), np.asarray(c.faces))


def _hunched_body(head: FaceMesh, seed: int) -> list[tuple[str, np.ndarray, np.ndarray]]:
    """The hunched body of :func:`procedural_body`."""
    rng = np.random.default_rng(seed)
    lo, hi = head.bounds
    h = hi[1] - lo[1]
    cx, cz = 0.5 * (lo[0] + hi[0]), 0.5 * (lo[2] + hi[2])
    k = 1.0 + 0.1 * rng.standard_normal()
    shoulder = lo[1] + 0.15 * h  # the torso's top, at the mouth's height
    back = cz - 0.55 * h  # the chest behind the chin
    torso_h = 3.0 * h * k
    box = trimesh.creation.box(extents=[1.7 * h * k, torso_h, 0.8 * h])
    parts = [
        _capsule("neck", [cx, lo[1] + 0.55 * h, cz - 0.2 * h], [cx, shoulder, back], 0.3 * h),
        ("torso", np.asarray(box.vertices) + [cx, shoulder - 0.5 * torso_h, back], np.asarray(box.faces)),
    ]
    for s, side in ((-1, "r"), (1, "l")):
        top = [cx + s * 0.2 * h, lo[1] + 0.4 * h, cz - 0.3 * h]
        parts.append(_capsule(f"trapezius_{side}", [cx + s * 0.75 * h, shoulder - 0.1 * h, back], top, 0.15 * h))
        parts.append(
            _capsule(
                f"arm_{side}",
                [cx + s * 0.75 * h, shoulder - 0.2 * h, back],
                [cx + s * 3.9 * h * k, shoulder - 0.35 * h, back],
                0.2 * h,
            )
        )
        hip = [cx + s * 0.45 * h, shoulder - torso_h, back]
        parts.append(_capsule(f"leg_{side}", hip, [cx + s * 0.55 * h, shoulder - torso_h - 4.0 * h, back], 0.27 * h))
    return parts


def on_body(face: LabelledFace, seed: int = 0, hunched: bool = False) -> LabelledFace:
    """``face`` (frontal) on a procedural body (``hunched``: see :func:`procedural_body`)."""
    mesh = _with_parts(face.mesh, procedural_body(face.mesh, seed, hunched))
    what, tag = ("a hunched body", "hunched") if hunched else ("a body", "body")
    return LabelledFace(face.kind, f"{face.name}-{tag}", replace(mesh, source=f"{face.name} on {what}"), face.truth)


def in_scene(face: LabelledFace, seed: int = 0) -> LabelledFace:
    """``face`` on a body with props (a crate beside, a lamp post behind), parts named as a
    scene's nodes would be (``Head``, ``Body``, ``Crate``, ``Lamp``)."""
    rng = np.random.default_rng([seed, 9])
    body = procedural_body(face.mesh, seed)
    lo, hi = face.mesh.bounds
    h = hi[1] - lo[1]
    crate = trimesh.creation.box(extents=[2 * h, 2 * h, 2 * h])
    lamp = trimesh.creation.cylinder(radius=0.15 * h, height=9 * h)
    x = (5.0 + rng.uniform(0, 1)) * h
    props = [
        ("Crate", np.asarray(crate.vertices) + [lo[0] - x, lo[1] - 7 * h, lo[2]], np.asarray(crate.faces)),
        (
            "Lamp",
            np.asarray(lamp.vertices) @ np.array([[1, 0, 0], [0, 0, 1], [0, 1, 0]])
            + [hi[0] + x, lo[1] - 3 * h, lo[2] - 4 * h],
            np.asarray(lamp.faces),
        ),
    ]
    head = replace(face.mesh, part_of_triangle=None, part_names=("Head",))
    verts = np.concatenate([v for _, v, _ in body])
    off = np.cumsum([0] + [len(v) for _, v, _ in body])[:-1]
    tris = np.concatenate([t + o for (_, _, t), o in zip(body, off)])
    mesh = _with_parts(head, [("Body", verts, tris), *props])
    return LabelledFace(face.kind, f"{face.name}-scene", replace(mesh, source=f"{face.name} in a scene"), face.truth)
