"""Procedural heads: parametric human-like and cartoon-like faces with exact feature points.

The built-in sample face of ``facerig demo`` and the synthetic ground truth of the tests that
must run with no external data come from here. A head is an ellipsoid (icosphere) displaced by
smooth features — brow ridge, eye sockets with eyeballs behind lid openings, nose ridge and
nostrils, cheekbones, lips around a mouth opening, chin, a narrowing jaw — whose parameters a
seed varies. Feature points are defined in the face plane and placed on the surface by casting
a ray along the viewing direction, so they are exact points of the returned mesh.

Canonical axes: the face looks along +z, +y is up, +x is the subject's left; units are
centimetre-like (a human head is about 15 x 20 x 18).
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace

import numpy as np
import trimesh

from facerig.conventions import FP_NAMES
from facerig.mesh import FaceMesh


@dataclass(frozen=True)
class HeadParams:
    """Shape parameters of a procedural head (lengths in cm)."""

    radii: tuple = (7.4, 10.0, 9.0)
    jaw_narrowing: float = 0.28
    brow_height: float = 4.3
    brow_amp: float = 0.7
    eye_x: float = 3.2
    eye_y: float = 2.5
    eye_half_width: float = 1.3
    eye_half_height: float = 0.42
    socket_amp: float = 1.1
    eyeball_radius: float = 1.5
    eyeball_out: float = -0.1
    nose_length: float = 4.2
    nose_amp: float = 2.6
    nose_width: float = 0.85
    nostril_x: float = 1.15
    mouth_y: float = -4.5
    mouth_half_width: float = 2.4
    lip_amp: float = 0.75
    chin_y: float = -7.5
    chin_amp: float = 0.8
    cheek_amp: float = 0.6
    jaw_x: float = 5.5
    #: a creature's muzzle: a broad forward bulge over the nose and the mouth (0: none)
    muzzle_amp: float = 0.0
    #: a ball nose of this radius on the tip (0: none)
    ball_nose: float = 0.0
    #: an ogre's heavy lower lip: a forward bulge hanging below the mouth line (0: none)
    lower_lip_amp: float = 0.0

    def varied(self, rng: np.random.Generator, amount: float = 0.08) -> HeadParams:
        """The same head with every parameter scaled by ``1 + N(0, amount)``."""
        out = {}
        for f in fields(self):
            v = getattr(self, f.name)
            if isinstance(v, tuple):
                out[f.name] = tuple(float(x * (1 + amount * rng.standard_normal())) for x in v)
            else:
                out[f.name] = float(v * (1 + amount * rng.standard_normal()))
        return replace(self, **out)


HUMAN = HeadParams()
CARTOON = HeadParams(
    radii=(8.6, 9.4, 8.8),
    jaw_narrowing=0.12,
    brow_height=5.0,
    brow_amp=0.35,
    eye_x=3.3,
    eye_y=2.6,
    eye_half_width=1.9,
    eye_half_height=1.1,
    socket_amp=0.4,
    eyeball_radius=2.3,
    eyeball_out=1.0,
    nose_length=1.8,
    nose_amp=1.3,
    nose_width=0.75,
    nostril_x=0.7,
    mouth_y=-3.4,
    mouth_half_width=2.0,
    lip_amp=0.45,
    chin_y=-6.4,
    chin_amp=0.35,
    cheek_amp=1.0,
    jaw_x=6.0,
)


#: How far below the mouth line a heavy lower lip (``lower_lip_amp``) bulges most (cm).
LOWER_LIP_DROP = 0.9


def _g(x, y, cx, cy, sx, sy):
    return np.exp(-(((x - cx) / sx) ** 2 + ((y - cy) / sy) ** 2) / 2.0)


def _front_offset(x: np.ndarray, y: np.ndarray, p: HeadParams) -> np.ndarray:
    """Forward (z) displacement of the face surface at face-plane point (x, y)."""
    z = np.zeros_like(x)
    z += p.brow_amp * np.exp(-(((y - p.brow_height) / 0.75) ** 2) / 2) * np.exp(-((x / 4.5) ** 2) / 2)
    for s in (-1, 1):
        z -= p.socket_amp * _g(x, y, s * p.eye_x, p.eye_y, 1.7 * p.eye_half_width / 1.35, 1.1)
        z += p.cheek_amp * _g(x, y, s * (p.eye_x + 1.3), p.eye_y - 2.6, 1.6, 1.2)
        z += 0.55 * p.nose_amp / 2.6 * _g(x, y, s * p.nostril_x, p.eye_y - p.nose_length - 0.5, 0.45, 0.45)
    # nose: a ridge rising from the nasion to the tip, then a rounded tip
    tip_y = p.eye_y - p.nose_length
    t = np.clip((p.eye_y + 0.4 - y) / (p.nose_length + 0.4), 0.0, 1.0)
    ridge = (0.25 + 0.75 * t) * np.exp(-((x / (p.nose_width * (0.6 + 0.6 * t))) ** 2) / 2)
    ridge *= 1.0 / (1.0 + np.exp((tip_y - 0.2 - y) / 0.25))  # ends under the tip
    ridge *= 1.0 / (1.0 + np.exp((y - p.eye_y - 0.9) / 0.35))  # and starts at the nasion
    z += p.nose_amp * ridge
    z += 0.35 * p.nose_amp * _g(x, y, 0.0, tip_y, 0.7 * p.nose_width / 0.85, 0.6)
    # lips on both sides of the mouth line, chin below
    z += p.lip_amp * _g(x, y, 0.0, p.mouth_y + 0.45, p.mouth_half_width * 0.85, 0.42)
    z += p.lip_amp * _g(x, y, 0.0, p.mouth_y - 0.55, p.mouth_half_width * 0.75, 0.45)
    z += p.chin_amp * _g(x, y, 0.0, p.chin_y + 0.4, 1.7, 1.0)
    if p.muzzle_amp:
        z += p.muzzle_amp * _g(x, y, 0.0, 0.5 * (tip_y + p.mouth_y), 1.2 * p.mouth_half_width, 0.6 * (tip_y - p.chin_y))
    if p.lower_lip_amp:
        y0 = p.mouth_y - LOWER_LIP_DROP
        z += p.lower_lip_amp * _g(x, y, 0.0, y0, 0.95 * p.mouth_half_width, 0.75)
    if p.ball_nose:
        r2 = (x**2 + (y - tip_y) ** 2) / p.ball_nose**2
        z += p.ball_nose * np.sqrt(np.clip(1.0 - r2, 0.0, None))
    return z


def _openings(x, y, p: HeadParams) -> np.ndarray:
    """True where the surface is cut open: the mouth slit and the two lid openings."""
    mouth = (x / p.mouth_half_width) ** 2 + ((y - p.mouth_y) / 0.16) ** 2 < 1.0
    eyes = np.zeros_like(mouth)
    for s in (-1, 1):
        eyes |= ((x - s * p.eye_x) / p.eye_half_width) ** 2 + ((y - p.eye_y) / p.eye_half_height) ** 2 < 1.0
    return mouth | eyes


def _feature_xy(p: HeadParams) -> dict:
    tip_y = p.eye_y - p.nose_length
    xy = {
        "brow_inner_r": (-1.3, p.brow_height),
        "brow_inner_l": (1.3, p.brow_height),
        "brow_outer_r": (-(p.eye_x + 1.9), p.brow_height - 0.35),
        "brow_outer_l": (p.eye_x + 1.9, p.brow_height - 0.35),
        "eye_outer_r": (-(p.eye_x + p.eye_half_width), p.eye_y),
        "eye_inner_r": (-(p.eye_x - p.eye_half_width), p.eye_y),
        "eye_inner_l": (p.eye_x - p.eye_half_width, p.eye_y),
        "eye_outer_l": (p.eye_x + p.eye_half_width, p.eye_y),
        "eyelid_upper_r": (-p.eye_x, p.eye_y + p.eye_half_height + 0.05),
        "eyelid_upper_l": (p.eye_x, p.eye_y + p.eye_half_height + 0.05),
        "nose_tip": (0.0, tip_y),
        "nostril_r": (-p.nostril_x, tip_y - 0.5),
        "nostril_l": (p.nostril_x, tip_y - 0.5),
        "mouth_corner_r": (-p.mouth_half_width, p.mouth_y),
        "mouth_corner_l": (p.mouth_half_width, p.mouth_y),
        "lip_upper": (0.0, p.mouth_y + 0.4),
        "lip_lower": (0.0, p.mouth_y - (LOWER_LIP_DROP if p.lower_lip_amp else 0.5)),
        "chin": (0.0, p.chin_y),
        "jaw_r": (-p.jaw_x, p.chin_y + 2.3),
        "jaw_l": (p.jaw_x, p.chin_y + 2.3),
    }
    return {n: xy[n] for n in FP_NAMES}


def _surface(d: np.ndarray, p: HeadParams) -> np.ndarray:
    """Points of the displaced ellipsoid for unit directions ``d``."""
    v = d * np.asarray(p.radii)
    y = v[:, 1]
    narrow = 1.0 - p.jaw_narrowing / (1.0 + np.exp((y + 3.0) / 1.5))  # narrower below the cheeks
    v[:, 0] *= narrow
    front = 1.0 / (1.0 + np.exp(-(d[:, 2] - 0.35) / 0.08))  # features only on the front
    v[:, 2] += front * _front_offset(v[:, 0], v[:, 1], p)
    return v


def procedural_head(
    seed: int | None = 0,
    kind: str = "human",
    subdivisions: int = 5,
    crop: str = "head",
    params: HeadParams | None = None,
):
    """A procedural head and its 20 feature points.

    Parameters
    ----------
    seed : int or None
        Varies every shape parameter by about 8 % (``None``: the mean head of the kind).
    kind : {"human", "cartoon"}
        Mean proportions: a human face, or big eyes, a small nose and a round skull.
    subdivisions : int
        Icosphere subdivisions (5 gives about 20k triangles).
    crop : {"head", "face"}
        The whole head, or only the front of the face (a mask-like crop).
    params : HeadParams, optional
        Explicit parameters (``seed`` and ``kind`` are then ignored).

    Returns
    -------
    mesh : FaceMesh
        Parts ``skin``, ``eye_r``, ``eye_l``; facing +z, up +y.
    feature_points : dict of str to (3,) array
        Exact surface points of ``mesh``.
    """
    if params is None:
        base = {"human": HUMAN, "cartoon": CARTOON}.get(kind)
        if base is None:
            raise ValueError(f"unknown procedural kind '{kind}' (human or cartoon)")
        params = base if seed is None else base.varied(np.random.default_rng(seed))
    p = params
    sphere = trimesh.creation.icosphere(subdivisions=subdivisions)
    d = np.asarray(sphere.vertices)
    v = _surface(d, p)
    faces = np.asarray(sphere.faces)
    centroid = v[faces].mean(axis=1)
    cdir = d[faces].mean(axis=1)
    keep = ~(_openings(centroid[:, 0], centroid[:, 1], p) & (cdir[:, 2] > 0.3))
    if crop == "face":
        keep &= (cdir[:, 2] > 0.25) & (centroid[:, 1] < p.brow_height + 3.5) & (centroid[:, 1] > p.chin_y - 1.5)
    elif crop != "head":
        raise ValueError(f"unknown crop '{crop}' (head or face)")
    skin, _ = FaceMesh(v, faces[keep]).submesh(np.ones(int(keep.sum()), bool))
    # eyeballs behind the lid openings
    parts = [("skin", skin.vertices, skin.triangles)]
    ball = trimesh.creation.icosphere(subdivisions=max(2, subdivisions - 2))
    for s, name in ((-1, "eye_r"), (1, "eye_l")):
        x, y = s * p.eye_x, p.eye_y
        # the eyeball's front sits eyeball_out in front of the opening's rim (behind it: < 0)
        rim = place_on_surface(skin, {"rim": (x, y + p.eye_half_height + 0.08)})["rim"]
        centre = np.array([x, y, rim[2] + p.eyeball_out - p.eyeball_radius])
        parts.append((name, ball.vertices * p.eyeball_radius + centre, ball.faces))
    verts, tris, part = [], [], []
    off = 0
    for i, (_, pv, pt) in enumerate(parts):
        verts.append(pv)
        tris.append(pt + off)
        part.append(np.full(len(pt), i, np.int32))
        off += len(pv)
    mesh = FaceMesh(
        np.concatenate(verts),
        np.concatenate(tris),
        part_of_triangle=np.concatenate(part),
        part_names=tuple(n for n, _, _ in parts),
        source=f"procedural:{kind}:{seed}",
    )
    fps = place_on_surface(skin, _feature_xy(p))
    return mesh, fps


def place_on_surface(mesh: FaceMesh, xy: dict) -> dict:
    """Cast each face-plane point along -z onto ``mesh``: the frontmost front-facing hit.

    A point over an opening takes the nearest surface point of the opening's rim instead.
    """
    names = list(xy)
    pts = np.array([xy[n] for n in names], dtype=np.float64)
    z0 = mesh.bounds[1][2] + 1.0
    origins = np.column_stack([pts, np.full(len(pts), z0)])
    dirs = np.tile([0.0, 0.0, -1.0], (len(pts), 1))
    tri, ray, loc = mesh.intersector.intersects_id(origins, dirs, multiple_hits=True, return_locations=True)
    front = mesh.triangle_normals[tri, 2] > 0
    tri, ray, loc = tri[front], ray[front], loc[front]
    out = {}
    for i, n in enumerate(names):
        z = loc[ray == i]
        if len(z):
            out[n] = z[np.argmax(z[:, 2])].astype(np.float64)
        else:
            front_pts = mesh.vertices[mesh.vertex_normals[:, 2] > 0.3]
            j = np.argmin(np.linalg.norm(front_pts[:, :2] - pts[i], axis=1))
            out[n] = front_pts[j].astype(np.float64)
    return out


def procedural_reference(seed: int | None = None, kind: str = "human", subdivisions: int = 5, name: str | None = None):
    """A procedural head rigged with falloff weights: a stand-in reference for samples and tests.

    Joint 0 is the root (at the head's centre); one joint per feature point sits at the FP.
    """
    from facerig.references.falloff import falloff_weights
    from facerig.references.package import Reference
    from facerig.skinning.skeleton import star_skeleton
    from facerig.skinning.weights import sparse_top_k

    mesh, fps = procedural_head(seed, kind, subdivisions)
    skeleton = star_skeleton(mesh.bounds.mean(axis=0), fps)
    # the root has the affinity of an FP at 2.45 radii (0.05)
    dense = falloff_weights(mesh.vertices, skeleton.positions[1:], root_level=np.sqrt(-2 * np.log(0.05)))
    return Reference(
        name=name or f"procedural-{kind}",
        kind=kind,
        mesh=mesh,
        feature_points=fps,
        joint_names=skeleton.names,
        joint_parents=skeleton.parents,
        joint_positions=skeleton.positions,
        weights=sparse_top_k(dense, 8),
        units="cm",
        meters_per_unit=0.01,
        depth_parts=(),
        description=f"procedural {kind} head with falloff weights",
    )
