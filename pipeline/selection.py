"""Nearest reference by depth-descriptor similarity.

Each reference carries a compact descriptor of its frontal depth image
(:func:`pipeline.depth.frontal_depth`, framed by the bounding box): a square window centred
just above the nose tip (the most frontal point of the face's central strip) and as wide as the
face at the nose, smoothed and resampled on a small fixed grid, with depth measured from the
nose tip in units of that width; plus the face coverage of each cell. Centring on the nose and
dividing by the face width make the descriptor independent of position, scale and of how much
neck or scalp a mesh has; smoothing before resampling makes it independent of mesh and image
resolution. Openings inside the face (eyes, mouth) are filled with the depth of the nearest face
pixel, so that a mesh with open eye holes and one with eyeballs compare by their surfaces.

The descriptor is stored in the package's ``reference.json`` under ``descriptor`` together with
the SHA-256 of the rig file, and recomputed when the rig has changed.

``choose_reference(target, candidates)`` computes the target's descriptor and scores every
candidate: ``distance`` is the RMS difference of the two descriptors, ``similarity`` is
``1 / (1 + distance / DISTANCE_SCALE)``; the most similar candidate wins (ties: by name).
"""

from __future__ import annotations

import hashlib
import json
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy import ndimage

from .errors import InputError
from .io_atomic import atomic_write_text
from .mesh import FaceMesh

DESCRIPTOR_METHOD = "depth-grid-v3"
GRID = 24
RESOLUTION = 160
#: Distance at which the similarity falls to 1/2.
DISTANCE_SCALE = 0.05


@dataclass(frozen=True)
class Candidate:
    """One reference's score against a target."""

    name: str
    kind: str
    distance: float
    similarity: float


@dataclass(frozen=True)
class Selection:
    """The chosen reference and the score of every candidate (best first)."""

    chosen: str
    scores: tuple

    def as_dict(self) -> dict:
        return {
            "chosen": self.chosen,
            "descriptor": DESCRIPTOR_METHOD,
            "candidates": [
                {"name": c.name, "kind": c.kind, "distance": round(c.distance, 6), "similarity": round(c.similarity, 6)}
                for c in self.scores
            ],
        }


def depth_descriptor(mesh: FaceMesh, facing: str | None = None, up: str | None = None, skin_parts=(),
                     grid: int = GRID, resolution: int = RESOLUTION) -> np.ndarray:
    """The compact frontal-depth descriptor of a face: ``(2 * grid * grid,)`` float64.

    The first half is the depth relative to the nose tip on a ``grid x grid`` lattice over the
    nose-centred window (background filled with the deepest face value), the second the face
    coverage of each cell (0..1), weighted by one half.
    """
    from .depth import frontal_depth

    img = frontal_depth(mesh, resolution=resolution, facing=facing, up=up, skin_parts=skin_parts, framing="bbox")
    mask = np.asarray(img.mask, dtype=bool)
    if mask.sum() < 16:
        raise InputError("the frontal depth image shows almost nothing of the face", mesh.source)
    depth = np.asarray(img.depth, dtype=np.float64)
    face = depth[mask]
    # openings inside the face (eyes, mouth, nostrils: open in one mesh, closed in another)
    # take the depth of the nearest face pixel, so that only the surface itself is compared
    filled = ndimage.binary_fill_holes(mask)
    _, (ri, ci) = ndimage.distance_transform_edt(~mask, return_indices=True)
    depth = np.where(filled & ~mask, depth[ri, ci], depth)
    mask = filled
    full = np.where(mask, depth, face.max())
    r_n, c_n = nose_tip_pixel(mask, full)
    row = np.flatnonzero(mask[r_n])
    side = float(row.max() - row.min() + 1)  # the face's width at the nose
    rc, cc = r_n - 0.1 * side, (row.max() + row.min()) / 2
    # depth from the nose tip, as a fraction of the face's width
    rel = (full - full[r_n, c_n]) * (depth.shape[1] / side)
    sigma = side / grid / 2.0
    rel = ndimage.gaussian_filter(rel, sigma, mode="nearest")
    cover = ndimage.gaussian_filter(mask.astype(np.float64), sigma, mode="constant")
    t = (np.arange(grid) + 0.5) / grid - 0.5
    rr, cc2 = np.meshgrid(rc + t * side, cc + t * side, indexing="ij")
    coords = np.stack([rr.ravel() - 0.5, cc2.ravel() - 0.5])
    d = ndimage.map_coordinates(rel, coords, order=1, mode="nearest")
    c = ndimage.map_coordinates(cover, coords, order=1, mode="constant", cval=0.0)
    return np.concatenate([d, 0.5 * c])


def nose_tip_pixel(mask: np.ndarray, depth: np.ndarray, rows=(0.35, 0.85), strip: float = 0.12) -> tuple[int, int]:
    """The most frontal pixel of the central vertical strip of the face (``strip`` x its width
    on either side of its middle), between ``rows`` fractions of its height: the nose tip."""
    r, c = np.nonzero(mask)
    r0, r1, c0, c1 = r.min(), r.max(), c.min(), c.max()
    width = c1 - c0 + 1
    rr, cc = np.indices(mask.shape)
    sel = mask & (rr >= r0 + rows[0] * (r1 - r0)) & (rr <= r0 + rows[1] * (r1 - r0)) & (np.abs(cc - (c0 + c1) / 2) < strip * width)
    if not sel.any():
        sel = mask
    smooth = ndimage.gaussian_filter(depth, width / 60)
    r_n, c_n = np.unravel_index(np.argmin(np.where(sel, smooth, np.inf)), smooth.shape)
    return int(r_n), int(c_n)


def descriptor_distance(a: np.ndarray, b: np.ndarray) -> float:
    """RMS difference of two descriptors of the same method."""
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    if a.shape != b.shape:
        raise InputError(f"descriptors of different sizes ({a.size} and {b.size})")
    return float(np.sqrt(np.mean((a - b) ** 2)))


def _rig_digest(directory: Path, manifest: dict) -> str:
    h = hashlib.sha256()
    for key in ("rig",):
        h.update((directory / manifest["files"][key]).read_bytes())
    return h.hexdigest()


def reference_descriptor(ref) -> np.ndarray:
    """The descriptor of a :class:`~pipeline.reference.Reference`: the one stored in its
    package when it is still valid for the package's rig file, else computed now."""
    manifest = ref.manifest or {}
    stored = manifest.get("descriptor")
    if ref.path is not None and stored and stored.get("method") == DESCRIPTOR_METHOD:
        try:
            if stored.get("rig_sha256") == _rig_digest(Path(ref.path), manifest):
                return np.asarray(stored["values"], dtype=np.float64)
        except (OSError, KeyError):
            pass
    return depth_descriptor(ref.mesh, facing=ref.facing, up=ref.up, skin_parts=ref.skin_parts)


def store_descriptor(directory: str | os.PathLike) -> dict:
    """Compute the descriptor of the reference package in ``directory`` and store it in its
    ``reference.json`` (with the rig file's SHA-256, so that a changed rig invalidates it)."""
    from .reference import MANIFEST, load_reference

    directory = Path(directory)
    ref = load_reference(directory)
    manifest = json.loads((directory / MANIFEST).read_text(encoding="utf-8"))
    values = depth_descriptor(ref.mesh, facing=ref.facing, up=ref.up, skin_parts=ref.skin_parts)
    manifest["descriptor"] = {
        "method": DESCRIPTOR_METHOD,
        "grid": GRID,
        "rig_sha256": _rig_digest(directory, manifest),
        "values": [round(float(x), 5) for x in values],
    }
    atomic_write_text(directory / MANIFEST, json.dumps(manifest, indent=1) + "\n")
    return manifest["descriptor"]


def choose_reference(target: FaceMesh, candidates, facing: str | None = None, up: str | None = None,
                     skin_parts=()) -> Selection:
    """Pick the candidate reference most similar to ``target``.

    Parameters
    ----------
    target : FaceMesh
    candidates : sequence of Reference
    facing, up, skin_parts
        How to image the target (as for :func:`pipeline.depth.frontal_depth`).

    Returns
    -------
    Selection
    """
    candidates = list(candidates)
    if not candidates:
        raise InputError("no reference to choose from (the registry found none)")
    desc = depth_descriptor(target, facing=facing, up=up, skin_parts=skin_parts)
    scores = []
    for ref in candidates:
        dist = descriptor_distance(desc, reference_descriptor(ref))
        scores.append(Candidate(ref.name, ref.kind, dist, 1.0 / (1.0 + dist / DISTANCE_SCALE)))
    scores.sort(key=lambda c: (-c.similarity, c.name))
    return Selection(scores[0].name, tuple(scores))
