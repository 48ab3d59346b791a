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
   below it (:data:`BELOW_NECK`: a jaw can hang lower than the neck's narrowest row) but never
   below the top of the shoulders' first row (:func:`shoulder_row`: a short neck puts the
   shoulders within that reach, and the chest's top and the arms' roots would be rigged as
   the face), within a cylinder around the head's axis (so a hand raised beside the head
   stays out) and, above the neck's row, what reaches beyond it in front or behind while the
   side view shows it joined to the head (a long nose, a snout: cut off, its tip left a hole
   that the framing took for the nose). A head sunk
   between its shoulders (a creature whose trapezius rises to its ears) narrows at the eyes, and
   its jaw hangs far below that row in front of the chest: the head's midline profile then finds
   the chin (:func:`chin_cut`) and the head goes down to it.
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
#: The head's midline profile (:func:`chin_cut`) is read in steps of this fraction of the head's
#: depth (the profile's front to back above the neck's row) ...
PROFILE_STEP = 0.02
#: ... down to this many head depths below the neck's row;
CHIN_REACH = 1.0
#: the face goes on below the neck's row when the profile there is within this fraction of the
#: head's depth of the head's foremost point above it;
FACE_AT_NECK = 0.15
#: it ends (under the chin) where the profile falls back by this fraction of the head's depth
#: from its foremost point below the neck's row ...
CHIN_RETREAT = 0.25
#: ... for at least this fraction of the head's depth (not an open mouth, not a nose's tip);
CHIN_GAP = 0.06
#: the head is cut this fraction of the head's depth below the chin (its underside).
UNDER_CHIN = 0.05
#: Below the neck's row a head that goes on to its chin is no wider than this many times the
#: silhouette at that row (the skull at the eyes; a heavy jaw's jowls are wider, the shoulders
#: rising beside it wider still).
JAW_WIDTH = 1.6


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


def _run_bounds(grid: np.ndarray, col: int) -> tuple[np.ndarray, np.ndarray]:
    """Per row, the first and last column of the run of filled cells through column ``col``
    (``grid.shape[1]`` and -1 on a row where ``col`` is empty)."""
    n_rows, n_cols = grid.shape
    lo = np.full(n_rows, n_cols)
    hi = np.full(n_rows, -1)
    for r in np.nonzero(grid[:, col])[0]:
        lab, _ = ndimage.label(grid[r])
        where = np.nonzero(lab == lab[col])[0]
        lo[r], hi[r] = where[0], where[-1]
    return lo, hi


def _run_widths(grid: np.ndarray, col: int) -> np.ndarray:
    """Per row, the length of the run of filled cells through column ``col`` (0: empty)."""
    lo, hi = _run_bounds(grid, col)
    return np.maximum(hi - lo + 1, 0).astype(np.float64)


def neck_row(widths: np.ndarray, min_rows: int = 4, reach: float = 1.0) -> int | None:
    """The neck in a width profile read from the top, or None.

    A row ``r`` can be the neck when the shoulders follow it closely: within ``reach`` times
    the head's height (rows from the top to ``r``) some row is :data:`SHOULDER_RATIO` times as
    wide as the widest row above ``r`` (the skull), which lies at least three rows above ``r``
    (a surface that only widens, a cone or a round head seen from its nose, has no neck). Of
    those rows the neck is the middle of the narrowest stretch; a muscular neck as wide as the
    skull still qualifies, the legs (the run through the axis breaks) never do. When no row
    qualifies, the skull's widest row is taken as the first within one cell of it
    (:data:`SKULL_SLACK`): a head sunk between its shoulders widens by a cell every few rows
    down to where the trapezius joins it, no row narrower than one above.
    """
    if not (widths > 0).any():
        return None
    # the top: the first row a third as wide as the widest just under it (not a spike: a chin,
    # a horn, a tuft)
    first = int(np.argmax(widths > 0))
    top = first + int(np.argmax(widths[first:] >= 0.3 * widths[first : first + 2 * min_rows].max()))
    ratios = _neck_ratios(widths, top, min_rows, reach, 0) or _neck_ratios(widths, top, min_rows, reach, SKULL_SLACK)
    if not ratios:
        return None
    # the middle of the narrowest stretch (a neck is often as narrow for several rows)
    least = min(ratios.values())
    rows = [r for r, v in ratios.items() if v <= least + 0.02]
    return int(rows[(len(rows) - 1) // 2])


#: Cells of the skull's width within which a row counts as its widest when no neck is found
#: otherwise (:func:`neck_row`).
SKULL_SLACK = 1


def _neck_ratios(widths: np.ndarray, top: int, min_rows: int, reach: float, slack: int) -> dict:
    """The rows that can be the neck (:func:`neck_row`) and their width over the skull's, the
    skull's widest row the first within ``slack`` cells of it."""
    ratios = {}
    for r in range(top + min_rows, len(widths)):
        if widths[r] == 0:
            break  # the run through the axis broke: below the crotch, or not a head on a neck
        skull = widths[top:r].max()
        widest = top + int(np.argmax(widths[top:r] >= skull - slack))
        ahead = widths[r + 1 : r + 1 + max(min_rows, int(reach * (r - top)))]
        ratio = widths[r] / skull
        # the skull stopped widening a few rows above (a surface that only widens is no head)
        if ratio <= 1.0 and r - widest >= 3 and len(ahead) and ahead.max() >= SHOULDER_RATIO * skull:
            ratios[r] = ratio
        if widths[r] >= SHOULDER_RATIO * skull and ratios:
            break  # past the shoulders
    return ratios


def shoulder_row(widths: np.ndarray, neck: int) -> int | None:
    """The shoulders in a width profile read from the top: the first row below ``neck`` at
    least :data:`SHOULDER_RATIO` times as wide as the widest row above it (the skull), or None
    (the run through the axis breaks first, or no row is that wide)."""
    if not (widths > 0).any():
        return None
    first = int(np.argmax(widths > 0))
    skull = widths[first:neck].max() if neck > first else widths[first]
    for r in range(neck + 1, len(widths)):
        if widths[r] == 0:
            return None
        if widths[r] >= SHOULDER_RATIO * skull:
            return r
    return None


def _grid(u: np.ndarray, h: np.ndarray, cell: float, centre: float) -> tuple[np.ndarray, int]:
    """The silhouette of samples at ``u`` across and ``h`` along the height, in cells of
    ``cell`` (rows from the top of ``h``), and the column of ``centre``."""
    rows = np.clip(((h.max() - h) / cell).astype(int), 0, ROWS - 1)
    half = int(np.ceil(np.abs(u - centre).max() / cell)) + 1
    cols = np.clip(((u - centre) / cell).astype(int) + half, 0, 2 * half)
    grid = np.zeros((ROWS, 2 * half + 1), bool)
    grid[rows, cols] = True
    return ndimage.binary_closing(grid, np.ones((3, 3)), iterations=2) | grid, half


def _profile(u: np.ndarray, h: np.ndarray, cell: float, centre: float) -> np.ndarray:
    """Per row (from the top of ``h``), the width of the silhouette run through ``centre``."""
    grid, half = _grid(u, h, cell, centre)
    return _run_widths(grid, half)


def in_run(grid: np.ndarray, col: int, rows: np.ndarray, cols: np.ndarray, margin: int = 1) -> np.ndarray:
    """Whether each cell ``(rows, cols)`` lies on its row's run of filled cells through column
    ``col`` of ``grid``, or within ``margin`` cells of its ends (False on a row the run misses)."""
    lo, hi = _run_bounds(grid, col)
    return (cols >= lo[rows] - margin) & (cols <= hi[rows] + margin)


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
            best = (sense, neck, float(front[neck]) * cell, shoulder_row(front, neck))
    if best is None:
        return None
    sense, neck, neck_width, shoulders = best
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
    if shoulders is not None:
        # not into the shoulders: the chest's top and the arms' roots are no jaw
        cut = max(cut, top - shoulders * cell)
    across = np.cross(up, n)
    across /= np.linalg.norm(across)
    chin = chin_cut(mesh, up, across, axis_point, top, level, radius)
    # the cylinder, and above the neck's row what sticks out of it in front or behind while the
    # side view shows it joined to the head: a long nose, a snout (a hand raised beside the
    # head lies to the side; below the row the back and the trapezius join the head too)
    grid, half = _grid(pts @ across, sense * h, cell, float(axis_point @ across))
    rows = np.clip(((top - centroids @ up) / cell).astype(int), 0, ROWS - 1)
    cols = np.clip((rel @ across / cell).astype(int) + half, 0, 2 * half)
    joined = in_run(grid, half, rows, cols) & (np.abs(rel @ n) <= radius) & (centroids @ up >= level)
    keep = (side <= radius) | joined
    if chin is not None and chin < cut:
        # the shoulders rise beside the jaw: below the neck's row the head is a column no wider
        # than the silhouette there
        log.info("the face goes on below the neck's row: cut at the chin, %.3g below", level - chin)
        cut = chin
        keep &= (centroids @ up >= level) | (np.abs(centroids @ n - plane.offset) <= 0.5 * JAW_WIDTH * neck_width)
    keep &= centroids @ up >= cut
    if keep.sum() < 200:
        return None
    log.info("head found above the neck: %d of %d triangles", int(keep.sum()), mesh.n_triangles)
    return HeadRegion(keep, "silhouette", up, cut)


def midline_profile(mesh: FaceMesh, up, across, centre, heights, radius) -> np.ndarray:
    """(2, H): how far the surface reaches from the head's axis along ``+across`` and
    ``-across`` at each of ``heights`` (along ``up``), within ``radius`` of the axis.

    Rays cast towards the axis from outside the cylinder of ``radius`` around it (through
    ``centre``, along ``up``), on the symmetry plane and a tenth of the radius to either side of
    it; per height and side the farthest first hit, no farther than ``radius`` (a body wider
    than the cylinder fills it; ``-inf``: no surface)."""
    normal = np.cross(across, up)
    base = centre - np.dot(centre, up) * up
    lateral = np.array([-0.1, 0.0, 0.1]) * radius
    out = np.full((2, len(heights)), -np.inf)
    for k, sign in enumerate((1.0, -1.0)):
        direction = sign * across
        origins = (
            base[None, None]
            + np.asarray(heights, float)[:, None, None] * up
            + lateral[None, :, None] * normal
            + 2.0 * radius * direction
        ).reshape(-1, 3)
        dirs = np.broadcast_to(-direction, origins.shape)
        hits, rays, _ = mesh.intersector.intersects_location(origins, dirs, multiple_hits=False)
        reach = np.full(len(origins), -np.inf)
        reach[rays] = np.minimum((hits - centre) @ direction, radius)
        out[k] = reach.reshape(len(heights), len(lateral)).max(axis=1)
    return out


def chin_cut(mesh: FaceMesh, up, across, centre, top: float, level: float, radius: float) -> float | None:
    """Where a face that goes on below the neck's row ends (under the chin), along ``up``; or None.

    The head's midline profile (:func:`midline_profile`) is read from the top down, from each
    side of the head (``across``: in the symmetry plane, across ``up``; either side may be the
    face). Under a face the profile falls back from the chin to the neck or the chest; behind
    the head it does not. A side whose profile at the neck's row (``level``) is near its
    foremost point above it (:data:`FACE_AT_NECK`: the row cuts through the face, not the neck)
    is followed down while it stays within :data:`CHIN_RETREAT` of its foremost point below the
    row; the chin is the last height before it falls back for :data:`CHIN_GAP`, and the head is
    cut :data:`UNDER_CHIN` below it. A body jutting out beyond the head, or a profile that does
    not fall back within :data:`CHIN_REACH`, finds no chin. Lengths are fractions of the head's
    depth: the profile's front and back reach above the row.
    """
    if top <= level:
        return None
    coarse = np.linspace(top, level, 24)
    depth = float(np.clip(midline_profile(mesh, up, across, centre, coarse, radius).max(axis=1), 0, None).sum())
    if depth <= 0:
        return None
    step = PROFILE_STEP * depth
    heights = np.arange(top - 0.5 * step, level - CHIN_REACH * depth, -step)
    first = int(np.searchsorted(-heights, -level))  # the first height below the neck's row
    if first < 1 or first >= len(heights):
        return None
    gap = max(2, int(np.ceil(CHIN_GAP / PROFILE_STEP)))
    found = []
    for reach in midline_profile(mesh, up, across, centre, heights, radius):
        front = reach[:first].max()
        foremost = max(reach[first - 1], reach[first])
        if not np.isfinite(front) or foremost < front - FACE_AT_NECK * depth:
            continue  # the row cuts through the neck (or behind the head): the face is above it
        last, out = None, 0
        for i in range(first, len(heights)):
            if reach[i] > front + CHIN_RETREAT * depth:
                last = None
                break  # the body juts out beyond the head: no face
            if reach[i] >= foremost - CHIN_RETREAT * depth:
                foremost, last, out = max(foremost, reach[i]), i, 0
            else:
                out += 1
                if out >= gap:
                    break
        else:
            last = None  # the profile never fell back: no chin within reach
        if last is not None:
            found.append(float(heights[last] - UNDER_CHIN * depth))
    return min(found) if found else None
