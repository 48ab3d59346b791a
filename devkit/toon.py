"""Toon heads sculpted from primitives: a labelled cartoon set independent of the built-in
cartoon reference's recipe.

The built-in ``cartoon`` reference is the MakeHuman head pushed by MakeHuman targets and space
warps (:func:`devkit.makehuman.cartoon_vertices`); the ICT caricatures of the selection
benchmark apply the same warps, and the procedural cartoons vary an ellipsoid head that was
designed beside it. A selection measured on those measures separation inside one generator.
These heads share no code, mesh, target or parameter with any of them: a signed distance field
of the primitives a modeller blocks a toon head out with -- a skull, a cheek and jaw mass, big
eyeballs set into the face, a ball or button nose, an optional snout, ears, a carved mouth --
combined by smooth unions, and turned into a mesh by marching cubes (scikit-image). The style
(bulging or set-in eyes, ball nose or snout, ears or none, proportions) is drawn from the seed.

Canonical axes as elsewhere in devkit: the face looks along +z, +y is up; units are about
centimetres (a head about 20 tall).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from facerig.mesh import FaceMesh


def _ellipsoid(p: np.ndarray, centre, radii) -> np.ndarray:
    """Approximate signed distance to an ellipsoid (exact for a sphere; Quilez's bound)."""
    q = (p - np.asarray(centre)) / np.asarray(radii)
    k0 = np.linalg.norm(q, axis=-1)
    k1 = np.linalg.norm(q / np.asarray(radii), axis=-1)
    return k0 * (k0 - 1.0) / np.maximum(k1, 1e-9)


def _smooth_union(a: np.ndarray, b: np.ndarray, k: float) -> np.ndarray:
    h = np.clip(0.5 + 0.5 * (b - a) / k, 0.0, 1.0)
    return b * (1 - h) + a * h - k * h * (1 - h)


def _smooth_subtract(a: np.ndarray, b: np.ndarray, k: float) -> np.ndarray:
    """``a`` with ``b`` carved out of it."""
    h = np.clip(0.5 - 0.5 * (a + b) / k, 0.0, 1.0)
    return a * (1 - h) + (-b) * h + k * h * (1 - h)


@dataclass(frozen=True)
class ToonStyle:
    """What a seed drew (lengths in centimetre-like units)."""

    skull: tuple  # radii
    jaw: tuple  # radii of the cheek and jaw mass
    jaw_drop: float  # how far below the skull's centre the jaw mass sits
    eye_radius: float
    eye_spacing: float  # half the distance between the eye centres
    eye_height: float
    eye_out: float  # how far the eyeballs stand out of the face (negative: set in)
    nose_radius: float
    snout: float  # 0: none; else the forward length of a muzzle
    ears: float  # 0: none; else the ear radius
    mouth_width: float

    @staticmethod
    def draw(rng: np.random.Generator) -> ToonStyle:
        u = rng.uniform
        return ToonStyle(
            skull=(u(8.0, 10.5), u(8.5, 11.0), u(8.0, 10.0)),
            jaw=(u(5.0, 7.5), u(4.0, 6.0), u(5.5, 7.5)),
            jaw_drop=u(3.5, 6.0),
            eye_radius=u(2.4, 3.6),
            eye_spacing=u(2.6, 4.0),
            eye_height=u(0.5, 2.5),
            eye_out=u(0.0, 1.8),
            nose_radius=u(0.7, 1.9),
            snout=u(2.0, 4.5) if rng.random() < 0.3 else 0.0,
            ears=u(2.0, 4.0) if rng.random() < 0.5 else 0.0,
            mouth_width=u(2.5, 4.5),
        )


def toon_field(p: np.ndarray, s: ToonStyle) -> np.ndarray:
    """Signed distance (approximate) of the toon head ``s`` at points ``p`` (..., 3)."""
    d = _ellipsoid(p, (0.0, 2.0, 0.0), s.skull)
    jaw_centre = (0.0, 2.0 - s.jaw_drop, s.skull[2] - s.jaw[2] + 0.5)
    d = _smooth_union(d, _ellipsoid(p, jaw_centre, s.jaw), 2.0)
    front = s.skull[2] * 0.92
    # the face's front at the eyes: where the skull's surface is at that height
    eye_z = front * np.sqrt(max(1e-3, 1 - ((s.eye_height - 2.0) / s.skull[1]) ** 2)) - s.eye_radius + s.eye_out
    for side in (-1.0, 1.0):
        eye = _ellipsoid(p, (side * s.eye_spacing, s.eye_height, eye_z), (s.eye_radius,) * 3)
        d = _smooth_union(d, eye, 0.4)
    nose_y = s.eye_height - s.eye_radius - 0.6
    face_z = front * np.sqrt(max(1e-3, 1 - ((nose_y - 2.0) / s.skull[1]) ** 2))
    mouth_y = nose_y - 2.2 - 0.3 * s.snout
    if s.snout:
        muzzle = _ellipsoid(p, (0.0, nose_y - 1.4, face_z + 0.4 * s.snout), (3.4, 2.6, 0.6 * s.snout + 1.5))
        d = _smooth_union(d, muzzle, 1.2)
        face_z += s.snout
    d = _smooth_union(d, _ellipsoid(p, (0.0, nose_y, face_z + 0.5 * s.nose_radius), (s.nose_radius,) * 3), 0.5)
    if s.ears:
        for side in (-1.0, 1.0):
            ear = _ellipsoid(p, (side * (s.skull[0] + 0.6 * s.ears), 2.5, -0.5), (0.6 * s.ears, s.ears, 0.35 * s.ears))
            d = _smooth_union(d, ear, 1.0)
    mouth = _ellipsoid(p, (0.0, mouth_y, face_z - 0.5), (s.mouth_width, 0.45, 2.0))
    return _smooth_subtract(d, mouth, 0.4)


def toon_head(seed: int, resolution: int = 88) -> FaceMesh:
    """A seeded toon head (one closed surface, about 30k triangles at the default resolution).

    Parameters
    ----------
    seed : int
        Draws the style (:class:`ToonStyle`).
    resolution : int
        Samples of the distance field along the longest side of the box.
    """
    from skimage.measure import marching_cubes

    style = ToonStyle.draw(np.random.default_rng(seed))
    lo = np.array([-18.0, -12.0, -13.0])
    hi = np.array([18.0, 16.0, 18.0])
    step = float((hi - lo).max() / resolution)
    axes = [np.arange(a, b + step, step) for a, b in zip(lo, hi)]
    grid = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1)
    field = toon_field(grid, style)
    verts, faces, _, _ = marching_cubes(field, 0.0, spacing=(step,) * 3)
    verts = verts + lo
    # keep the largest connected piece (a thin ear can leave a crumb)
    mesh = FaceMesh(verts, faces, source=f"toon-{seed}")
    pieces = mesh.trimesh.split(only_watertight=False)
    if len(pieces) > 1:
        big = max(pieces, key=lambda m: len(m.faces))
        mesh = FaceMesh(np.asarray(big.vertices), np.asarray(big.faces), source=f"toon-{seed}")
    return mesh
