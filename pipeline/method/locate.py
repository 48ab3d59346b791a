"""Step 2b — locate: the head on a whole character or in a scene of several meshes.

The method rigs a face; game characters arrive whole (body, arms, legs: the head a small part
of the bounding box). :func:`locate_head` finds the part to rig:

1. **Names**: parts (OBJ groups, glTF nodes, USD prims) named ``head`` or ``face`` are the head
   (:data:`HEAD_NAMES`), with whatever lies in their box (eyes, teeth, hair), when they are a
   small part of the asset (a head made of parts named "Face" and "Head and Neck" is rigged
   whole).
2. **The silhouette**: the coarse frame of the whole asset is its symmetry plane
   (:func:`facerig.method.pose.symmetry_plane`; a body is left-right symmetric too) and, within
   it, its longest axis (the height). Looking along the symmetry plane, the asset's silhouette
   is cut in rows from each end of that axis; in each row the run through the symmetry axis
   gives the width. From the head end the width grows (the skull), shrinks (the neck) and jumps
   (the shoulders); from the feet end the symmetry axis runs between the legs. The head is what
   lies above the narrowest row between the skull's widest row and the shoulders, and a little
   below it (:data:`BELOW_NECK`: a jaw can hang lower than the neck's narrowest row), within a
   cylinder around the head's axis (so a hand raised beside the head stays out).
3. Nothing found (a head, a bust, a mask): the whole mesh is the head.

The rest of the asset is kept; its vertices get the root joint.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, replace

import numpy as np
from scipy import ndimage

from facerig.mesh import FaceMesh

log = logging.getLogger(__name__)

#: Part names (lower case, as a word of the name) taken for the head.
HEAD_NAMES = ("head", "face")
#: Rows of the silhouette along the asset's height.
ROWS = 160
#: The shoulders: the first row at least this many times as wide as the skull.
SHOULDER_RATIO = 2.0
#: A head above the neck taller than this fraction of the whole is no body's head (a bust or a
#: head and shoulders crop: the whole mesh is rigged).
MAX_HEAD_FRACTION = 0.33
#: A body is at least this many times taller (along its longest axis in the symmetry plane)
#: than deep.
MIN_ELONGATION = 1.8
#: A head is at least this tall for its width (rows over the skull's widest row).
MIN_HEAD_ASPECT = 0.5
#: Below the neck, at least this many times the head's surface.
MIN_BODY_RATIO = 1.5
#: Parts named as the head are taken (with whatever lies in their box: eyes, teeth, hair) when
#: their box is at most this fraction of the asset's diagonal.
MAX_NAMED_EXTENT = 0.7
#: Surface samples of the silhouette.
SAMPLES = 20000
#: The face hangs below the neck's narrowest row (a chin in front of the neck, a heavy jaw that
#: sits on the chest): the head is rigged down to this fraction of its height (top to neck)
#: below that row, within the head's cylinder.
BELOW_NECK = 0.4


@dataclass(frozen=True, eq=False)
class HeadRegion:
    """The part of a mesh to rig.

    Attributes
    ----------
    triangles : (T,) bool
        The head's triangles.
    method : str
        ``"whole"`` (nothing else found), ``"name"`` (parts named head/face) or
        ``"silhouette"`` (above the neck of a whole character).
    up : (3,) float64 or None
        The up direction of the character (mesh coordinates) when a body was found.
    neck : float or None
        Where the head was cut, along ``up``.
    planes : tuple of SymmetryPlane
        The whole mesh's symmetry planes, when they were searched (the pose search reuses them
        when the head is the whole mesh).
    """

    triangles: np.ndarray
    method: str
    up: np.ndarray | None = None
    neck: float | None = None
    planes: tuple = ()

    @property
    def is_whole(self) -> bool:
        return bool(self.triangles.all())

    def mesh(self, mesh: FaceMesh) -> FaceMesh:
        """The head's sub-mesh (the same coordinates; the mesh itself when whole)."""
        return mesh if self.is_whole else mesh.submesh(self.triangles)[0]

    def vertices(self, mesh: FaceMesh) -> np.ndarray:
        """(V,) bool: the vertices of the head's triangles (every vertex when whole)."""
        if self.is_whole:
            return np.ones(mesh.n_vertices, bool)
        out = np.zeros(mesh.n_vertices, bool)
        out[mesh.triangles[self.triangles].ravel()] = True
        return out

    def as_dict(self, mesh: FaceMesh) -> dict:
        """The ``head`` of the rig report."""
        return {
            "method": self.method,
            "triangles": int(self.triangles.sum()),
            "vertices": int(self.vertices(mesh).sum()),
            "up": None if self.up is None else [float(x) for x in self.up],
        }


def whole(mesh: FaceMesh, planes=()) -> HeadRegion:
    return HeadRegion(np.ones(mesh.n_triangles, bool), "whole", planes=tuple(planes))


def _named_head(mesh: FaceMesh) -> np.ndarray | None:
    if mesh.part_of_triangle is None or len(mesh.part_names) < 2:
        return None
    import re

    words = [set(re.split(r"[^a-z]+", n.lower())) for n in mesh.part_names]
    ids = [i for i, w in enumerate(words) if w & set(HEAD_NAMES)]
    if not ids:
        return None
    sel = np.isin(mesh.part_of_triangle, ids)
    if sel.sum() < 200:
        return None
    lo, hi = mesh.submesh(sel)[0].bounds
    if np.linalg.norm(hi - lo) > MAX_NAMED_EXTENT * mesh.diagonal:
        return None  # the named parts are most of the asset: a head made of parts
    pad = 0.05 * (hi - lo)
    centroids = mesh.vertices[mesh.triangles].mean(axis=1)
    return np.all((centroids >= lo - pad) & (centroids <= hi + pad), axis=1)


def _run_widths(grid: np.ndarray, col: int) -> np.ndarray:
    """Per row, the length of the run of filled cells through column ``col`` (0: empty)."""
    rows, cols = grid.shape
    out = np.zeros(rows)
    for r in range(rows):
        line = grid[r]
        if not line[col]:
            continue
        lab, _ = ndimage.label(line)
        out[r] = np.count_nonzero(lab == lab[col])
    return out


def neck_row(widths: np.ndarray, min_rows: int = 4, reach: float = 1.0) -> int | None:
    """The neck in a width profile read from the top, or None.

    A row ``r`` can be the neck when the shoulders follow it closely: within ``reach`` times
    the head's height (rows from the top to ``r``) some row is :data:`SHOULDER_RATIO` times as
    wide as the widest row above ``r`` (the skull), which lies at least three rows above ``r``
    (a surface that only widens, a cone or a round head seen from its nose, has no neck). Of
    those rows the neck is the middle of the narrowest stretch; a muscular neck as wide as the
    skull still qualifies, the legs (the run through the axis breaks) never do.
    """
    if not (widths > 0).any():
        return None
    # the top: the first row a third as wide as the widest just under it (not a spike: a chin,
    # a horn, a tuft)
    first = int(np.argmax(widths > 0))
    top = first + int(np.argmax(widths[first:] >= 0.3 * widths[first : first + 2 * min_rows].max()))
    ratios = {}
    for r in range(top + min_rows, len(widths)):
        if widths[r] == 0:
            break  # the run through the axis broke: below the crotch, or not a head on a neck
        skull = widths[top:r].max()
        widest = top + int(np.argmax(widths[top:r]))
        ahead = widths[r + 1 : r + 1 + max(min_rows, int(reach * (r - top)))]
        ratio = widths[r] / skull
        # the skull stopped widening a few rows above (a surface that only widens is no head)
        if ratio <= 1.0 and r - widest >= 3 and len(ahead) and ahead.max() >= SHOULDER_RATIO * skull:
            ratios[r] = ratio
        if widths[r] >= SHOULDER_RATIO * skull and ratios:
            break  # past the shoulders
    if not ratios:
        return None
    # the middle of the narrowest stretch (a neck is often as narrow for several rows)
    least = min(ratios.values())
    rows = [r for r, v in ratios.items() if v <= least + 0.02]
    return int(rows[(len(rows) - 1) // 2])


def _profile(u: np.ndarray, h: np.ndarray, cell: float, centre: float) -> np.ndarray:
    """Per row (from the top of ``h``), the width of the silhouette run through ``centre``."""
    rows = np.clip(((h.max() - h) / cell).astype(int), 0, ROWS - 1)
    half = int(np.ceil(np.abs(u - centre).max() / cell)) + 1
    cols = np.clip(((u - centre) / cell).astype(int) + half, 0, 2 * half)
    grid = np.zeros((ROWS, 2 * half + 1), bool)
    grid[rows, cols] = True
    grid = ndimage.binary_closing(grid, np.ones((3, 3)), iterations=2) | grid
    return _run_widths(grid, half)


def locate_head(mesh: FaceMesh, seed: int = 0) -> HeadRegion:
    """The head of ``mesh`` (see the module's docstring); the whole mesh when it is a head."""
    named = _named_head(mesh)
    if named is not None:
        return HeadRegion(named, "name")
    if mesh.n_triangles < 500:
        return whole(mesh)
    from facerig.method.pose import surface_samples, symmetry_planes

    planes = symmetry_planes(mesh, seed)
    pts = surface_samples(mesh, SAMPLES, seed)
    # a body can be nearly as symmetric front to back as left to right: the two best planes
    # when they are alike
    for plane in [p for p in planes[:2] if p.residual <= 1.25 * planes[0].residual]:
        found = _head_above_neck(mesh, pts, plane)
        if found is not None:
            return replace(found, planes=tuple(planes))
    return whole(mesh, planes)


def _head_above_neck(mesh: FaceMesh, pts: np.ndarray, plane) -> HeadRegion | None:
    """The head above the neck seen across ``plane``, or None."""
    from facerig.method.pose import principal_axes

    n = plane.normal
    inplane = principal_axes(pts - np.outer(pts @ n, n))
    height = inplane[0]
    h = pts @ height
    x = pts @ n - plane.offset
    total = float(np.ptp(h))
    if total <= 0 or total < MIN_ELONGATION * float(np.ptp(pts @ inplane[1])):
        return None  # a standing body is much taller than it is deep; a head is not
    cell = total / ROWS
    best = None
    for sense in (1.0, -1.0):
        hs = sense * h
        front = _profile(x, hs, cell, 0.0)
        neck = neck_row(front)
        if neck is None or neck > MAX_HEAD_FRACTION * ROWS:
            continue
        top_row = int(np.nonzero(front > 0)[0][0])
        skull = front[top_row:neck].max()
        if neck - top_row < MIN_HEAD_ASPECT * skull:
            continue  # a strip wider than tall (a forehead above a mask's eye line) is no head
        if np.count_nonzero(hs < hs.max() - (neck + 0.5) * cell) < MIN_BODY_RATIO * np.count_nonzero(
            hs >= hs.max() - (neck + 0.5) * cell
        ):
            continue  # a head on a body has more body than head
        if best is None or neck < best[1]:
            best = (sense, neck)
    if best is None:
        return None
    sense, neck = best
    up = sense * height
    top = float((sense * h).max())
    level = top - (neck + 0.5) * cell
    above = pts[sense * h >= level]
    axis_point = above.mean(axis=0)
    flat = above - axis_point
    flat -= np.outer(flat @ up, up)
    radius = 1.25 * float(np.percentile(np.linalg.norm(flat, axis=1), 98))
    centroids = mesh.vertices[mesh.triangles].mean(axis=1)
    rel = centroids - axis_point
    side = np.linalg.norm(rel - np.outer(rel @ up, up), axis=1)
    cut = level - BELOW_NECK * (top - level)
    keep = (centroids @ up >= cut) & (side <= radius)
    if keep.sum() < 200:
        return None
    log.info("head found above the neck: %d of %d triangles", int(keep.sum()), mesh.n_triangles)
    return HeadRegion(keep, "silhouette", up, cut)
