"""Nearest reference by the similarity of depth signatures.

Each reference carries a compact signature of its frontal depth image
(:func:`facerig.method.depth.frontal_depth`, framed by the bounding box): a square window centred
just above the nose tip (the most prominent bump of the face's central strip,
:func:`nose_tip_candidates`; a reference takes the candidate at its own ``nose_tip`` feature
point) and as wide as the face at the nose, smoothed and resampled on a small fixed grid, with depth measured from the
nose tip in units of that width; plus the face coverage of each cell. Centring on the nose and
dividing by the face width make the signature independent of position, scale and of how much
neck or scalp a mesh has; smoothing before resampling makes it independent of mesh and image
resolution. Openings inside the face (eyes, mouth) are filled with the depth of the nearest face
pixel, so that a mesh with open eye holes and one with eyeballs compare by their surfaces.

The signature is stored in the package's ``reference.json`` under ``signature`` (``descriptor``
before facerig 0.2, still read) together with the SHA-256 of the rig file, and recomputed when
the rig has changed. (A signature describes a whole face; the descriptors of
:mod:`facerig.method.descriptors` are the filters of the registration.)

Depth alone is dominated by what the whole surface does, and a human face with cartoon eyes
(large openings, a small nose) still images much like a human. So the signature also carries
three proportions of the face, each in units of the face width W at the nose
(:func:`face_proportions`): the area of the openings (eyes, mouth) of the inner face over W
squared, found on the skin alone (:func:`largest_piece`: eyeballs are
separate pieces) as holes in the face or pits deeper than their surroundings by
``OPENING_DEPTH`` W; the depth of the eyes behind the nose tip; and the nose protrusion over the
cheeks.

The depth grid is dominated by the shape of the whole head (a skull, a jaw line), which differs
between sources of faces more than between kinds, so the signature also carries the relief on
the same lattice: the depth minus its Gaussian at ``RELIEF_SIGMA`` face widths (a difference of
Gaussians, as the paper's coarse descriptors), which keeps eye sockets, nose and mouth.

``choose_reference(target, candidates)`` computes the target's signature and scores every
candidate: ``distance`` (:func:`signature_distance`) is the root mean square of five
normalized differences, the RMS difference of the depth grids over ``GRID_SCALE``, that of the
relief grids over ``RELIEF_SCALE`` and each proportion's difference over its entry in
``PROPORTION_SCALES`` (each scale is about the difference between a human and a cartoon face,
so 1.0 is a human-to-cartoon gap and every part counts alike); ``similarity`` is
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

from facerig.errors import InputError
from facerig.io.atomic import atomic_write_text
from facerig.mesh import FaceMesh

SIGNATURE_METHOD = "depth-grid-v6"
#: Where a package's ``reference.json`` stores the signature, and where packages made before
#: facerig 0.2 stored it (still read).
MANIFEST_KEY = "signature"
OLD_MANIFEST_KEY = "descriptor"
GRID = 24
RESOLUTION = 160
#: The proportions appended to the depth grid, in this order.
PROPORTIONS = ("opening_area", "eye_depth", "nose_protrusion")
#: Normalizing scale of each proportion (about its human-to-cartoon difference).
PROPORTION_SCALES = (0.02, 0.09, 0.1)
#: Normalizing scale of the RMS difference of the depth grids (depth and coverage).
GRID_SCALE = 0.25
#: Scale (face widths) of the Gaussian the relief grid is measured against, and the
#: normalizing scale of the RMS difference of the relief grids.
RELIEF_SIGMA = 0.08
RELIEF_SCALE = 0.06
#: Depth (fraction of the face width) by which a pit lies behind its surroundings to count as
#: an opening, and the width of the surroundings it is compared with.
OPENING_DEPTH = 0.06
OPENING_WINDOW = 0.25
#: Nose-tip candidates of a target (:func:`nose_tip_candidates`): how many, the radius of the
#: disc their prominence is measured in and their least spacing, in face widths.
NOSE_CANDIDATES = 3
NOSE_RADIUS = 0.1
NOSE_SPACING = 0.08
#: Distance at which the similarity falls to 1/2.
DISTANCE_SCALE = 0.2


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
            "signature": SIGNATURE_METHOD,
            "candidates": [
                {"name": c.name, "kind": c.kind, "distance": round(c.distance, 6), "similarity": round(c.similarity, 6)}
                for c in self.scores
            ],
        }


@dataclass(frozen=True, eq=False)
class FrontalFace:
    """A face's frontal depth image (bounding-box framing) as the signature reads it.

    Attributes
    ----------
    image : DepthImage
    depth : (H, W) float64
        The depth image's depth.
    mask : (H, W) bool
        Face pixels.
    filled : (H, W) bool
        The face with its openings (eyes, mouth, nostrils) filled.
    full : (H, W) float64
        The depth with each opening taking the depth of the nearest face pixel, and the
        deepest face depth outside the face.
    """

    image: object
    depth: np.ndarray
    mask: np.ndarray
    filled: np.ndarray
    full: np.ndarray


def frontal_face(mesh: FaceMesh, facing=None, up=None, depth_parts=(), resolution: int = RESOLUTION) -> FrontalFace:
    """The :class:`FrontalFace` of ``mesh``.

    Raises
    ------
    InputError
        When the image shows almost nothing of the face.
    """
    from facerig.method.depth import frontal_depth

    img = frontal_depth(mesh, resolution=resolution, facing=facing, up=up, depth_parts=depth_parts, framing="bbox")
    mask = np.asarray(img.mask, dtype=bool)
    if mask.sum() < 16:
        raise InputError("the frontal depth image shows almost nothing of the face", mesh.source)
    depth = np.asarray(img.depth, dtype=np.float64)
    # openings inside the face (eyes, mouth, nostrils: open in one mesh, closed in another)
    # take the depth of the nearest face pixel, so that only the surface itself is compared
    filled = ndimage.binary_fill_holes(mask)
    full = np.where(filled, fill_from_nearest(depth, ~mask), depth[mask].max())
    return FrontalFace(img, depth, mask, filled, full)


@dataclass(frozen=True)
class FaceWindow:
    """The square window a signature is sampled in, in pixels of the depth image: centred
    on the face's middle column a tenth of the face width above the nose tip, as wide as the
    face at the nose."""

    nose_row: int
    nose_col: int
    middle_col: float
    width: float

    @classmethod
    def at_nose(cls, filled: np.ndarray, nose_row: int, nose_col: int) -> FaceWindow:
        """The window of the face ``filled`` (bool image) whose nose tip is at the pixel."""
        cols = np.flatnonzero(filled[nose_row])
        return cls(nose_row, nose_col, (cols.max() + cols.min()) / 2, float(cols.max() - cols.min() + 1))

    def lattice(self, grid: int) -> np.ndarray:
        """(2, grid * grid) pixel coordinates (row, col) of the centres of the window's
        ``grid x grid`` cells, for :func:`scipy.ndimage.map_coordinates`."""
        offsets = ((np.arange(grid) + 0.5) / grid - 0.5) * self.width
        rows, cols = np.meshgrid(self.nose_row - 0.1 * self.width + offsets, self.middle_col + offsets, indexing="ij")
        return np.stack([rows.ravel() - 0.5, cols.ravel() - 0.5])


def depth_signature(
    mesh: FaceMesh,
    facing: str | None = None,
    up: str | None = None,
    depth_parts=(),
    grid: int = GRID,
    resolution: int = RESOLUTION,
    nose_tip=None,
) -> np.ndarray:
    """The compact frontal-depth signature of a face: ``(3 * grid * grid + 3,)`` float64.

    The first ``grid * grid`` values are the depth relative to the nose tip on a
    ``grid x grid`` lattice over the nose-centred window (:class:`FaceWindow`; background
    filled with the deepest face value), the next ``grid * grid`` the face coverage of each
    cell (0..1), weighted by one half, the next ``grid * grid`` the relief (the depth minus its
    Gaussian at ``RELIEF_SIGMA`` face widths) on the same lattice, the last three the
    :data:`PROPORTIONS` of :func:`face_proportions`.

    The nose tip is the most prominent of :func:`nose_tip_candidates`, or, when ``nose_tip``
    is given (a known nose tip in mesh coordinates, as a reference has), the candidate nearest
    it: a reference is imaged by the same rule as a target, only the choice among the
    candidates is its own.
    """
    face = frontal_face(mesh, facing, up, depth_parts, resolution)
    window = FaceWindow.at_nose(face.filled, *nose_pixel(face, nose_tip))
    tip_depth = face.full[window.nose_row, window.nose_col]
    per_width = face.depth.shape[1] / window.width  # depth units to face widths
    relative = (face.full - tip_depth) * per_width
    skin_depth, skin = skin_image(mesh, face, facing, up, depth_parts, resolution)
    proportions = face_proportions(
        (skin_depth - tip_depth) * per_width,
        face.filled,
        face.filled & ~skin,
        (window.nose_row, window.middle_col),
        window.width,
    )
    depth, coverage, relief = signature_grids(relative, face.filled, window, grid)
    return np.concatenate([depth, 0.5 * coverage, relief, proportions])


def nose_pixel(face: FrontalFace, nose_tip=None) -> tuple[int, int]:
    """(row, col) of the nose tip: the most prominent candidate, or the one nearest a known
    ``nose_tip`` (mesh coordinates)."""
    if nose_tip is None:
        row, col = nose_tip_candidates(face.filled, face.full, 1)[0]
        return row, col
    noses = nose_tip_candidates(face.filled, face.full, NOSE_CANDIDATES)
    framing = face.image.framing
    known = framing.uv_to_pixel(face.image.uv_of(nose_tip)[0])
    row, col = noses[int(np.argmin(np.hypot(*(noses - known).T)))]
    return row, col


def skin_image(mesh: FaceMesh, face: FrontalFace, facing, up, depth_parts, resolution: int):
    """The depth and mask of the skin alone, framed as ``face``.

    Eye openings are measured on the skin alone (the largest connected piece of the imaged
    surface, :func:`largest_piece`), so that a face with eyeballs and one without compare by
    their eyelids. When that piece is not the visible face, the whole face is used.
    """
    from facerig.method.depth import frontal_depth

    skin_mask = largest_piece(mesh, depth_parts)
    if skin_mask.all() and not depth_parts:
        return face.depth, face.mask
    sub, _ = mesh.submesh(skin_mask)
    img = frontal_depth(sub, resolution=resolution, facing=facing, up=up, framing=face.image.framing)
    skin = np.asarray(img.mask, dtype=bool) & face.filled
    if skin.sum() < 16:
        return face.depth, face.mask
    return np.asarray(img.depth, dtype=np.float64), skin


def signature_grids(relative: np.ndarray, filled: np.ndarray, window: FaceWindow, grid: int):
    """The depth, coverage and relief grids of a signature, each ``(grid * grid,)``.

    The depth from the nose tip (``relative``, in face widths) and the face coverage are
    smoothed to the cell size first, so that mesh and image resolution do not matter; the
    relief is the smoothed depth minus its Gaussian at ``RELIEF_SIGMA`` face widths (a
    difference of Gaussians), which keeps the eyes, nose and mouth and drops the shape of the
    head.
    """
    sigma = window.width / grid / 2.0
    smooth = ndimage.gaussian_filter(relative, sigma, mode="nearest")
    cover = ndimage.gaussian_filter(filled.astype(np.float64), sigma, mode="constant")
    relief = smooth - ndimage.gaussian_filter(smooth, RELIEF_SIGMA * window.width, mode="nearest")
    cells = window.lattice(grid)
    depth = ndimage.map_coordinates(smooth, cells, order=1, mode="nearest")
    coverage = ndimage.map_coordinates(cover, cells, order=1, mode="constant", cval=0.0)
    return depth, coverage, ndimage.map_coordinates(relief, cells, order=1, mode="nearest")


def face_proportions(raw: np.ndarray, face: np.ndarray, holes: np.ndarray, nose: tuple, side: float) -> np.ndarray:
    """Opening area, eye depth and nose protrusion of a face, in units of its width.

    Parameters
    ----------
    raw : (H, W) array
        Depth of the skin from the nose tip, in face widths.
    face, holes : (H, W) bool arrays
        The face with its openings filled, and the pixels of it where the skin is missing.
    nose : (row, col)
        The nose tip's row and the face's middle column at that row.
    side : float
        The face width at the nose, in pixels.

    Returns
    -------
    (3,) array
        The :data:`PROPORTIONS`. Openings are the holes and the pits more than
        ``OPENING_DEPTH`` behind a grey opening of ``OPENING_WINDOW`` face widths; their area
        is counted on the inner face (farther than 0.1 widths from its outline), over the
        width squared. The skin with its openings filled by the nearest other skin
        depth and smoothed by 1/48 width gives the eye depth (mean of the points 0.2 above the
        tip and 0.17 to either side) and the nose protrusion (mean depth of the cheek points
        0.25 to either side of the tip).
    """
    r_n, c_m = nose
    # the inner face: farther than a tenth of the width from its outline
    inner = ndimage.distance_transform_edt(np.pad(face, 1))[1:-1, 1:-1] > 0.1 * side
    closed = np.where(holes | ~face, raw[face & ~holes].max(), raw)
    openings = face & (holes | pits(closed, side, 1.0))
    area = float((inner & openings).sum()) / side**2
    skin = fill_from_nearest(closed, openings | ~face)
    skin = ndimage.gaussian_filter(skin, side / 48.0, mode="nearest")
    pts = np.array(
        [
            [r_n - 0.2 * side] * 2 + [r_n] * 2,
            [c_m - 0.17 * side, c_m + 0.17 * side, c_m - 0.25 * side, c_m + 0.25 * side],
        ]
    )
    eye_l, eye_r, cheek_l, cheek_r = ndimage.map_coordinates(skin, pts, order=1, mode="nearest")
    return np.array([area, 0.5 * (eye_l + eye_r), 0.5 * (cheek_l + cheek_r)])


def fill_from_nearest(values: np.ndarray, missing: np.ndarray) -> np.ndarray:
    """``values`` with each ``missing`` pixel taking the value of the nearest pixel that is not."""
    _, (ri, ci) = ndimage.distance_transform_edt(missing, return_indices=True)
    return np.where(missing, values[ri, ci], values)


def pits(depth: np.ndarray, width: float, per_width: float) -> np.ndarray:
    """Pixels lying more than ``OPENING_DEPTH`` face widths behind a grey opening of
    ``OPENING_WINDOW`` widths: openings seen into (eyes, mouth). ``width`` is the face width in
    pixels, ``per_width`` one face width in units of ``depth``."""
    k = max(3, int(OPENING_WINDOW * width))
    return depth - ndimage.grey_opening(depth, size=(k, k)) > OPENING_DEPTH * per_width


def largest_piece(mesh: FaceMesh, parts=()) -> np.ndarray:
    """(T,) bool: the triangles of the largest edge-connected piece (most triangles) of the
    named parts (all parts when empty) — the skin, without separate eyeballs or teeth."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    sel = mesh.part_mask(parts) if parts else np.ones(mesh.n_triangles, dtype=bool)
    tris = mesh.triangles[sel]
    edges = np.concatenate([tris[:, [0, 1]], tris[:, [1, 2]]])
    n = mesh.n_vertices
    graph = coo_matrix((np.ones(len(edges)), (edges[:, 0], edges[:, 1])), shape=(n, n))
    _, label = connected_components(graph, directed=False)
    piece = label[mesh.triangles[:, 0]]
    sizes = np.bincount(piece[sel], minlength=label.max() + 1)
    return sel & (piece == int(np.argmax(sizes)))


def nose_tip_candidates(
    mask: np.ndarray, depth: np.ndarray, max_candidates: int = NOSE_CANDIDATES, rows=(0.2, 0.9), strip: float = 0.12
) -> np.ndarray:
    """Nose-tip candidates: ``(K, 2)`` int pixels (row, col), the most prominent first.

    Candidates are the local minima of the lightly smoothed depth (points standing out towards
    the viewer) in the central vertical strip of the face (``strip`` x its width on either side
    of its middle, between ``rows`` fractions of its height), at least ``NOSE_SPACING`` x the
    width apart. They are ranked by prominence: how far the point stands in front of the
    surface around it, the grey closing of the depth by a disc of radius ``NOSE_RADIUS`` x the
    width minus the depth. A nose is a narrow bump, so it stands out from the cheeks beside it
    even when a cartoon's inflated forehead or a jaw lies nearer the viewer than the nose tip;
    a broad dome (forehead, cheeks) or a step (chin over the neck) has little prominence. The
    most frontal point of the strip is no nose-tip rule: it lands on such a forehead.
    """
    from skimage.feature import peak_local_max

    r, c = np.nonzero(mask)
    r0, r1, c0, c1 = r.min(), r.max(), c.min(), c.max()
    width = c1 - c0 + 1
    # pits (an open mouth seen into, eye sockets without eyeballs) take the depth of the
    # nearest surface around them: the lips at the rim of a deep pit would stand out from it
    pit = mask & pits(depth, width, width / mask.shape[1])
    depth = fill_from_nearest(depth, pit)
    rr, cc = np.indices(mask.shape)
    sel = (
        mask
        & ~pit
        & (rr >= r0 + rows[0] * (r1 - r0))
        & (rr <= r0 + rows[1] * (r1 - r0))
        & (np.abs(cc - (c0 + c1) / 2) < strip * width)
    )
    if not sel.any():
        sel = mask
    smooth = ndimage.gaussian_filter(depth, width / 60)
    k = max(1, int(round(NOSE_RADIUS * width)))
    yy, xx = np.mgrid[-k : k + 1, -k : k + 1]
    prominence = ndimage.grey_closing(smooth, footprint=xx**2 + yy**2 <= k * k) - smooth
    peaks = peak_local_max(
        np.where(sel, -smooth, -np.inf),
        min_distance=max(2, int(NOSE_SPACING * width)),
        labels=sel.astype(np.int32),
        exclude_border=False,
    )
    if len(peaks) == 0:
        peaks = np.argwhere(sel & (smooth == smooth[sel].min()))[:1]
    order = np.lexsort((peaks[:, 1], peaks[:, 0], -prominence[peaks[:, 0], peaks[:, 1]]))
    return peaks[order[: max(1, int(max_candidates))]].astype(np.int64)


def signature_distance(a: np.ndarray, b: np.ndarray) -> float:
    """Distance of two signatures of the same method: the root mean square of the RMS
    difference of their depth grids (depth and coverage) over ``GRID_SCALE``, of their relief
    grids over ``RELIEF_SCALE`` and of each proportion's difference over its
    ``PROPORTION_SCALES`` entry."""
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    if a.shape != b.shape:
        raise InputError(f"signatures of different sizes ({a.size} and {b.size})")
    n = len(PROPORTIONS)
    if a.size <= n or (a.size - n) % 3:
        raise InputError(f"a signature of {a.size} values does not fit method {SIGNATURE_METHOD}")
    g = (a.size - n) // 3  # cells of one grid
    diff = a - b
    terms = np.concatenate(
        [
            [
                np.sqrt(np.mean(diff[: 2 * g] ** 2)) / GRID_SCALE,
                np.sqrt(np.mean(diff[2 * g : 3 * g] ** 2)) / RELIEF_SCALE,
            ],
            diff[-n:] / np.asarray(PROPORTION_SCALES),
        ]
    )
    return float(np.sqrt(np.mean(terms**2)))


def _rig_digest(directory: Path, manifest: dict) -> str:
    h = hashlib.sha256()
    for key in ("rig",):
        h.update((directory / manifest["files"][key]).read_bytes())
    return h.hexdigest()


def own_signature(ref) -> np.ndarray:
    """The signature of a :class:`~facerig.references.package.Reference` computed now, with the
    window on its own nose tip (its ``nose_tip`` feature point) when it has one."""
    nose = (ref.feature_points or {}).get("nose_tip")
    return depth_signature(ref.mesh, facing=ref.facing, up=ref.up, depth_parts=ref.depth_parts, nose_tip=nose)


def reference_signature(ref) -> np.ndarray:
    """The signature of a :class:`~facerig.references.package.Reference`: the one stored in its
    package (under :data:`MANIFEST_KEY`, or :data:`OLD_MANIFEST_KEY` in an older package) when
    it is still valid for the package's rig file, else computed now (:func:`own_signature`)."""
    manifest = ref.manifest or {}
    stored = manifest.get(MANIFEST_KEY) or manifest.get(OLD_MANIFEST_KEY)
    if ref.path is not None and stored and stored.get("method") == SIGNATURE_METHOD:
        try:
            if stored.get("rig_sha256") == _rig_digest(Path(ref.path), manifest):
                return np.asarray(stored["values"], dtype=np.float64)
        except (OSError, KeyError):
            pass
    return own_signature(ref)


def store_signature(directory: str | os.PathLike) -> dict:
    """Compute the signature of the reference package in ``directory`` and store it in its
    ``reference.json`` under :data:`MANIFEST_KEY` (with the rig file's SHA-256, so that a
    changed rig invalidates it); an older package's :data:`OLD_MANIFEST_KEY` is dropped."""
    from facerig.references.package import MANIFEST, read_reference_package

    directory = Path(directory)
    ref = read_reference_package(directory)
    manifest = json.loads((directory / MANIFEST).read_text(encoding="utf-8"))
    values = own_signature(ref)
    manifest.pop(OLD_MANIFEST_KEY, None)
    manifest[MANIFEST_KEY] = {
        "method": SIGNATURE_METHOD,
        "grid": GRID,
        "proportions": list(PROPORTIONS),
        "rig_sha256": _rig_digest(directory, manifest),
        "values": [round(float(x), 5) for x in values],
    }
    atomic_write_text(directory / MANIFEST, json.dumps(manifest, indent=1) + "\n")
    return manifest[MANIFEST_KEY]


def choose_reference(
    target: FaceMesh, candidates, facing: str | None = None, up: str | None = None, depth_parts=()
) -> Selection:
    """Pick the candidate reference most similar to ``target``.

    Parameters
    ----------
    target : FaceMesh
    candidates : sequence of Reference
    facing, up, depth_parts
        How to image the target (as for :func:`facerig.method.depth.frontal_depth`).

    Returns
    -------
    Selection
    """
    candidates = list(candidates)
    if not candidates:
        raise InputError("no reference to choose from (the registry found none)")
    signature = depth_signature(target, facing=facing, up=up, depth_parts=depth_parts)
    scores = []
    for ref in candidates:
        dist = signature_distance(signature, reference_signature(ref))
        scores.append(Candidate(ref.name, ref.kind, dist, 1.0 / (1.0 + dist / DISTANCE_SCALE)))
    scores.sort(key=lambda c: (-c.similarity, c.name))
    return Selection(scores[0].name, tuple(scores))
