"""Step 2a — pose: the frontal pose of a face, found from its geometry.

The method images a face looking down +z with +y up (:mod:`facerig.method.orient`). Real
assets arrive Z-up, tilted or turned any way, so the pose is searched for:

1. **The bilateral symmetry plane** (:func:`symmetry_plane`): mirror ICP on area-weighted
   surface samples, started from the principal axes and the file's axes (and, when
   :data:`GRID_STARTS` is set, the best planes of the global search :func:`plane_grid`); the
   plane whose mirror image lies closest to the surface wins. Its normal is the face's left-right axis.
2. **Candidate frames** (:func:`plane_frames`): the view direction turned in steps of
   :data:`IN_PLANE_STEP_DEG` within that plane, for both left-right senses (a face is the same
   up to the mirror, not up to a turn).
3. **A cheap score** of every candidate (:func:`depth_residual`): a small framed depth image
   compared pixel for pixel with the reference's, and a penalty for a view that curves inwards
   nowhere (:func:`no_face_penalty`: no eye sockets, no face); of the
   :data:`SHORTLIST_POOL` best, each turned half a grid step either way when that frames it
   better, the :data:`SHORTLIST` best go on (:func:`shortlisted`).
4. **The registration's own signals** on the shortlist: each candidate is registered against
   the reference at low resolution and scored by feature-point agreement and residual (the
   caller's ``score`` function, :func:`facerig.method.hypotheses.hypothesis_scores`).
5. **Continuous refinement** (:func:`refine_rotation`): the rotation that best maps the
   target's landmarks onto the reference's (Procrustes, trimmed), kept in the symmetry plane,
   registered again. A frame within :data:`SNAP_DEG` of one of the 24 axis-aligned frames of
   the file is taken as that frame: assets are authored axis-aligned.

The :class:`Pose` carries the rotation (``canonical = R @ p``), the axes nearest it, and a
confidence: how much better the kept frame scored than the best frame turned away from it by
more than :data:`DISTINCT_DEG` (a back-of-the-head or upside-down frame).
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from facerig.errors import InputError
from facerig.mesh import FaceMesh, mesh_edges
from facerig.method.facecheck import CONCAVE_LEVEL
from facerig.method.orient import axis_frames, rotation_angle, rotation_orientation

log = logging.getLogger(__name__)

#: Surface samples mirrored, and those they are compared with, in the symmetry search.
MIRRORED_SAMPLES = 800
SURFACE_SAMPLES = 4000
#: The global symmetry search (:func:`plane_grid`): plane normals on a Fibonacci hemisphere,
#: the samples mirrored for each, the offsets tried about the samples' centroid (fractions of
#: the diagonal), the weight of the normals' disagreement beside the (capped) distance, and how
#: many of its best distinct planes start a mirror ICP. On rotated procedural cartoons and
#: creatures of the tuning seeds 1 to 3 (21 heads) ICP from the principal and file axes alone
#: found the plane 0.24 degrees off at the median but 10 to 89 degrees off on 4 of them (the
#: cartoons' round skulls have local optima); with the grid's starts the worst is 10.4 degrees
#: and one other above 3 (``benchmarks/pose.py --planes --grid-starts 3``). It is off (0
#: starts): with it the pose benchmark regressed (``benchmarks/pose.py``: an ICT head of seed 0
#: rotated was rigged 178.4 degrees off, a procedural cartoon of seed 5151 21.9 degrees off;
#: ratios 3.16 and 1.68 against 1.03 and 1.04), the better planes feeding frames the cheap
#: score then ranks wrongly.
GRID_NORMALS = 400
GRID_SAMPLES = 200
GRID_OFFSETS = (-0.01, 0.0, 0.01)
GRID_CAP = 0.03
GRID_NORMAL_WEIGHT = 0.05
GRID_STARTS = 0
#: Principal spreads (standard deviations of the surface samples along the principal axes)
#: within this ratio of each other leave the two axes undetermined in their plane: a round
#: skull as wide as it is deep. Mirror ICP from them then runs away from the true plane (a
#: procedural cartoon 20 cm wide, 18 cm deep, its spreads 1.008 apart: started 5 degrees off its
#: plane ICP stopped 8 degrees off, started 29 degrees off 34 degrees off, and the plane found
#: was its top-bottom one, 90 degrees off), while the mirrored samples' median distance falls
#: steadily to the true plane. Such a pair's plane is searched in :data:`ROUND_STEP_DEG` steps
#: and each start descends that distance directly (:func:`_descended`) beside its ICP.
#: Faces measured: ICT 1.10 to 1.57, MakeHuman 1.09 to 1.38; procedural heads 1.01 to 1.14.
ROUND_SPREAD = 1.05
ROUND_STEP_DEG = 15.0
#: The direct descent's first and last steps: the normal turned (degrees), the plane moved
#: (a fraction of the diagonal).
DESCENT_STEPS_DEG = (4.0, 0.25)
DESCENT_SHIFT = 0.02
#: A start's descended plane and its ICP plane within this angle (degrees) are one optimum, and
#: ICP's is kept: the median distance is flat within a few tenths of a degree of the plane (the
#: ogre-like creature of ``benchmarks/pose.py --planes`` seed 2: ICP 0.07 degrees off, the
#: descent 0.32; the ball-nosed one 0.23 and 0.55).
BASIN_DEG = 2.0
#: Step (degrees) of the view direction within the symmetry plane.
IN_PLANE_STEP_DEG = 15.0
#: Resolution of the cheap score's images, and of its framing probe.
CHEAP_RESOLUTION = 40
CHEAP_PROBE = 56
#: A cheap view curving inwards (the shape descriptor above :data:`CONCAVE_LEVEL`, as in the
#: face check, :mod:`facerig.method.facecheck`) on less than :data:`MIN_CONCAVE_AREA` of its
#: window shows no eye sockets, nostrils or mouth (the back or the top of a skull) and loses
#: :data:`CHEAP_NO_FACE_PENALTY` (as much as no overlap at all with the reference). Without it
#: a bare skull can match a reference's overall relief better than a face of other proportions
#: (a procedural head against the built-in human: the true frame ranked 5th to 40th of the
#: cheap scores; with it, first on 7 of 8 rotated procedural heads).
MIN_CONCAVE_AREA = 0.01
CHEAP_NO_FACE_PENALTY = 0.05
#: Nose-tip hypotheses of the cheap score (a cartoon's eyes or lips can protrude more than its
#: nose).
CHEAP_FRAMINGS = 2
#: The file's declared frame (or the axes given) is kept unless a distinct frame scores this much better (ten
#: feature points more): assets are mostly authored in it, and between faces far apart
#: (a cartoon target, a human reference) the registration's scores are noisy.
DEFAULT_PRIOR = 0.5
#: A frame within :data:`DISTINCT_DEG` of the declared one (the same side of the head) whose
#: cheap score is at most 1 / :data:`NEAR_CHEAP_RATIO` of the declared frame's shares its prior,
#: less :data:`NEAR_PRIOR_LOSS` (three feature points): the prior says which side the face is
#: on, not that an asset whose face is framed far better a little turned is axis-aligned.
#: Without it an ICT head turned at random had its declared frame, 32.5 degrees off (registered
#: score 0.02, cheap score 0.087), kept over a frame 2.7 degrees off (0.42, 0.014) by the prior
#: alone. The ratio keeps the axis-aligned frame of small procedural heads against the built-in
#: human, whose frames 30 to 45 degrees off register better but frame no better (cheap ratios
#: 0.9 to 1.3), and of an upside-down head (a frame 17 degrees off the file's, upside down as
#: well: 2.3).
NEAR_PRIOR_LOSS = 0.15
NEAR_CHEAP_RATIO = 3.0
#: The declared frame loses its prior (:func:`declared_outdone`) to a distinct frame that frames
#: the face this many times better by the cheap score and registers better too. A procedural
#: head turned at random had its declared frame, 151 degrees off (cheap score 0.131, registered
#: -0.14), kept over the true one (0.025, 0.12) by the prior alone; the declared frames of the
#: meshes in ``../shared/data/faces`` (all right) frame at most 2.8 times worse than the best
#: distinct frame.
DECLARED_CHEAP_RATIO = 4.0
#: The declared frame also loses its prior to any frame that frames the face
#: :data:`YIELD_CHEAP_RATIO` times better by the cheap score and registers
#: :data:`YIELD_GAP` better (four feature points; :func:`declared_outdone`), however near it:
#: an ICT head turned at random had its declared frame, 38 degrees off (cheap 0.054, registered
#: 0.28), kept over a frame 1.5 degrees off (0.025, 0.70), and the statue turned at random its
#: declared frame 47 degrees off (0.063, 0.21) over one 3.8 degrees off (0.028, 0.47). The
#: small procedural heads whose frames 30 to 45 degrees off register better than their
#: (right) declared one frame no better (cheap ratios 0.9 to 1.3). The frame must also frame
#: like a face, at a cheap score of :data:`YIELD_CHEAP_LEVEL` or less (faces in their frame:
#: 0.014 to 0.028): the teapot-like non-face of the bad-input corpus has views that frame 2.5
#: times better than its file's (0.048 against 0.119) and register 0.35 better, and must stay
#: "no face found" in its file's frame.
YIELD_CHEAP_RATIO = 2.0
YIELD_CHEAP_LEVEL = 0.03
YIELD_GAP = 0.2
#: The declared frame has its prior only when the face's symmetry plane is one of the file's
#: (its normal within this many degrees of a file axis): a face authored in the file's axes
#: has its left-right axis on one of them. The meshes of ``../shared/data/faces`` have theirs
#: 0.1 to 4.3 degrees off an axis; a head turned at random has its plane more than 12 degrees
#: off every axis nine times in ten, and its declared frame is then as arbitrary as any other.
#: Turned at random (stylized seed 0), the big-eared, snouted, ball-nosed, monkey-muzzled and
#: ogre-like creatures all had their declared frame, 108 to 177 degrees off, kept by the prior
#: alone.
ALIGNED_PLANE_DEG = 12.0
#: The second-best symmetry plane is searched too (its candidate frames), and counts as the
#: face's for :data:`ALIGNED_PLANE_DEG`, when it mirrors the surface nearly as well: within this
#: ratio of the best plane's residual (a cube's diagonal plane and its axis plane mirror it
#: alike; the faces measured have their second plane 1.3 to 1.9 times the first).
SECOND_PLANE_RATIO = 1.3
#: On a whole character, a frame's up is at most this far (degrees) from the body's up (a head
#: can be bowed or tilted, not carried upside down; at 60 degrees the monkey-like creature on
#: the upright procedural body was framed bowed 52.5 degrees, its eyes on its brow).
MAX_UP_DEG = 45.0
#: Candidates registered after the cheap score (and the file's own default frame, always).
SHORTLIST = 3
#: The :data:`SHORTLIST` are chosen from the :data:`SHORTLIST_POOL` best distinct candidates
#: of the grid, each first turned half a grid step either way when that frames it better: the
#: cheap score is steep in the angle, and a face between two grid angles ranks below frames
#: that merely fall on one (the statue turned at random: its nearest candidate, 5.2 degrees
#: off, ranked 4th at 0.052 against a frame 131 degrees off at 0.044; turned 7.5 degrees it
#: frames at 0.03).
SHORTLIST_POOL = 6
#: The in-plane angle of each shortlisted candidate is refined on the cheap score to within
#: this (degrees) before registering.
ANGLE_TOLERANCE_DEG = 1.5
#: Frames nearer than this (degrees) count as one.
DISTINCT_DEG = 45.0
#: A found frame this close (degrees) to an axis-aligned frame of the file is taken as it.
SNAP_DEG = 8.0
#: Refinement rounds by the landmarks (each registers once more), and the score gain a round
#: must bring to be kept.
REFINE_ROUNDS = 1
REFINE_GAIN = 0.02
#: Resolution of the in-plane refinement's images.
REFINE_RESOLUTION = 64
#: The pose confidence is ``1 / (1 + exp(-(margin - CONFIDENCE_MARGIN) / CONFIDENCE_SCALE))`` of
#: the score margin over the best distinct frame (score units: agreeing feature points, 0.05
#: each; see ``benchmarks/stylized.py`` for the calibration).
CONFIDENCE_MARGIN = 0.144
CONFIDENCE_SCALE = 0.049


@dataclass(frozen=True, eq=False)
class SymmetryPlane:
    """A mirror plane ``normal . p = offset`` (mesh coordinates) and how well the surface
    mirrors onto itself: ``residual`` is the median distance of mirrored samples to the
    surface over the sample's bounding-box diagonal."""

    normal: np.ndarray
    offset: float
    residual: float

    def mirror(self, points: np.ndarray) -> np.ndarray:
        p = np.asarray(points, dtype=np.float64)
        return p - 2.0 * (p @ self.normal - self.offset)[..., None] * self.normal


@dataclass(frozen=True, eq=False)
class Pose:
    """The pose of a face: ``canonical = rotation @ p``.

    Attributes
    ----------
    rotation : (3, 3) float64
    facing, up : str
        The axes nearest the face's view and up directions.
    confidence : float
        0..1: how clearly this frame beat the frames turned away from it.
    method : str
        ``"given"`` (explicit axes), ``"auto"`` (searched) or ``"auto-axis"`` (searched and
        taken as the nearest axis-aligned frame).
    symmetry : SymmetryPlane or None
    margin : float or None
        The score margin the confidence comes from.
    alternative : (3, 3) float64 or None
        The best distinct frame (for messages: where else the face might look).
    raw_margin : float or None
        :attr:`margin` without the priors of the declared or given frame: how much better the
        kept frame registered than the best distinct one, by the registration alone.
    """

    rotation: np.ndarray
    facing: str
    up: str
    confidence: float
    method: str
    symmetry: SymmetryPlane | None = None
    margin: float | None = None
    alternative: np.ndarray | None = None
    raw_margin: float | None = None

    @property
    def orientation(self):
        return rotation_orientation(self.rotation)

    def as_dict(self) -> dict:
        """The ``pose`` of the rig report."""
        return {
            "rotation": [[float(x) for x in row] for row in self.rotation],
            "facing": self.facing,
            "up": self.up,
            "confidence": float(self.confidence),
            "method": self.method,
            "symmetry_residual": None if self.symmetry is None else float(self.symmetry.residual),
        }


def given_pose(rotation, confidence: float = 1.0, margin=None, alternative=None, symmetry=None) -> Pose:
    o = rotation_orientation(rotation)
    return Pose(o.rotation, o.facing, o.up, float(confidence), "given", symmetry, margin, alternative)


def surface_samples(mesh: FaceMesh, n: int, seed: int = 0) -> np.ndarray:
    """``n`` area-weighted points on the surface (seeded: the same mesh gives the same points)."""
    return surface_samples_normals(mesh, n, seed)[0]


def surface_samples_normals(mesh: FaceMesh, n: int, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """:func:`surface_samples` and the unit normal of the triangle each lies on."""
    tri = mesh.vertices[mesh.triangles]
    cross = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    area = 0.5 * np.linalg.norm(cross, axis=1)
    total = area.sum()
    if not np.isfinite(total) or total <= 0:
        raise InputError("the mesh has no surface area", mesh.source)
    rng = np.random.default_rng(seed)
    pick = rng.choice(len(area), size=n, p=area / total)
    r1, r2 = rng.random((2, n))
    s = np.sqrt(r1)
    w = np.stack([1.0 - s, s * (1.0 - r2), s * r2], axis=1)
    normals = cross[pick] / np.maximum(2.0 * area[pick], 1e-300)[:, None]
    return np.einsum("nk,nkc->nc", w, tri[pick]), normals


def principal_axes(points: np.ndarray) -> np.ndarray:
    """(3, 3) rows: the principal axes of a point set, largest spread first."""
    q = points - points.mean(axis=0)
    _, vectors = np.linalg.eigh(q.T @ q)
    return vectors[:, ::-1].T


def fibonacci_hemisphere(n: int) -> np.ndarray:
    """(n, 3) unit vectors spread evenly over the hemisphere ``z > 0`` (a plane's normal and its
    opposite are one plane)."""
    i = np.arange(n) + 0.5
    z = i / n
    phi = np.pi * (1.0 + np.sqrt(5.0)) * i
    r = np.sqrt(1.0 - z * z)
    return np.stack([r * np.cos(phi), r * np.sin(phi), z], axis=1)


def plane_grid(cloud: np.ndarray, normals: np.ndarray, tree: cKDTree, count: int = 3) -> list[tuple]:
    """The ``count`` best distinct (15 degrees apart) planes ``(normal, offset)`` of a global
    search: every plane of :data:`GRID_NORMALS` normals through the centroid of ``cloud``
    (shifted by :data:`GRID_OFFSETS`) scored at once on :data:`GRID_SAMPLES` samples by the
    mirrored samples' distance to the nearest sample (capped at :data:`GRID_CAP` of the
    diagonal) plus :data:`GRID_NORMAL_WEIGHT` times how much the mirrored surface normal
    (``normals``, per sample) disagrees with that sample's."""
    diagonal = float(np.linalg.norm(np.ptp(cloud, axis=0))) or 1.0
    step = max(1, len(cloud) // GRID_SAMPLES)
    pts, pn = cloud[::step], normals[::step]
    grid = fibonacci_hemisphere(GRID_NORMALS)
    offsets = (grid @ cloud.mean(axis=0))[:, None] + np.asarray(GRID_OFFSETS)[None] * diagonal  # (G, O)
    h = pts @ grid.T  # (P, G)
    mirrored = pts[None, None] - 2.0 * (h.T[:, None, :] - offsets[:, :, None])[..., None] * grid[:, None, None]
    dist, j = tree.query(mirrored.reshape(-1, 3))
    dist, j = dist.reshape(mirrored.shape[:3]), j.reshape(mirrored.shape[:3])
    turned = pn[None] - 2.0 * (pn @ grid.T).T[..., None] * grid[:, None]  # (G, P, 3)
    agree = np.abs(np.einsum("gpc,gopc->gop", turned, normals[j]))
    score = np.minimum(dist, GRID_CAP * diagonal).mean(axis=2) / diagonal
    score = score + GRID_NORMAL_WEIGHT * (1.0 - agree).mean(axis=2)  # (G, O)
    best_offset = np.argmin(score, axis=1)
    value = score[np.arange(len(grid)), best_offset]
    out: list[tuple] = []
    for g in np.argsort(value, kind="stable"):
        if all(abs(float(grid[g] @ n)) < np.cos(np.radians(15.0)) for n, _ in out):
            out.append((grid[g], float(offsets[g, best_offset[g]])))
        if len(out) == count:
            break
    return out


def _mirror_icp(points, tree, normal, offset, iterations: int = 30):
    """Mirror ICP: pair each point with the surface sample nearest its mirror image, and fit
    the plane through the midpoints of the closest 70 % of pairs (the midpoints of true mirror
    pairs lie on the plane); repeat until the plane stops moving."""
    n, off = normal / np.linalg.norm(normal), float(offset)
    for _ in range(iterations):
        mirrored = points - 2.0 * (points @ n - off)[:, None] * n
        dist, j = tree.query(mirrored)
        keep = dist <= np.quantile(dist, 0.7)
        mid = 0.5 * (points[keep] + tree.data[j[keep]])
        centre = mid.mean(axis=0)
        _, vectors = np.linalg.eigh((mid - centre).T @ (mid - centre))
        n_new = vectors[:, 0] * (1.0 if vectors[:, 0] @ n >= 0 else -1.0)
        off_new = float(centre @ n_new)
        moved = float(n_new @ n) < 1 - 1e-10 or abs(off_new - off) > 1e-9 * (1.0 + abs(off))
        n, off = n_new, off_new
        if not moved:
            break
    dist, _ = tree.query(points - 2.0 * (points @ n - off)[:, None] * n)
    return n, off, float(np.median(dist))


def _mirror_distance(points, tree, normal, offset) -> float:
    """The median distance of ``points`` mirrored in the plane to the nearest surface sample."""
    dist, _ = tree.query(points - 2.0 * (points @ normal - offset)[:, None] * normal)
    return float(np.median(dist))


def _descended(points, tree, normal, offset, diagonal: float, pivot):
    """``(normal, offset, distance)``: the plane moved downhill on :func:`_mirror_distance` by a
    pattern search (the normal turned either way about two axes of the plane, the plane moved
    either way along it; the first move that lowers the distance is taken, the steps halved
    when none does, from :data:`DESCENT_STEPS_DEG` down to its last). The normal turns about
    the plane's point nearest ``pivot`` (the samples' centroid)."""
    n = np.asarray(normal, dtype=np.float64) / np.linalg.norm(normal)
    off = float(offset)
    best = _mirror_distance(points, tree, n, off)
    turn, shift = np.radians(DESCENT_STEPS_DEG[0]), DESCENT_SHIFT * diagonal
    while turn >= np.radians(DESCENT_STEPS_DEG[1]) - 1e-12:
        e1, e2 = plane_axes(n)
        on_plane = pivot - (pivot @ n - off) * n
        moves = []
        for d in (turn * e1, -turn * e1, turn * e2, -turn * e2):
            m = (n + d) / np.linalg.norm(n + d)
            moves.append((m, float(m @ on_plane)))
        moves += [(n, off + shift), (n, off - shift)]
        for m, o in moves:
            value = _mirror_distance(points, tree, m, o)
            if value < best:
                n, off, best = m, o, value
                break
        else:
            turn, shift = 0.5 * turn, 0.5 * shift
    return n, off, best


def round_starts(cloud: np.ndarray, pca: np.ndarray) -> list[tuple]:
    """Further starts ``(normal, offset)`` of the symmetry search where two principal spreads
    lie within :data:`ROUND_SPREAD` of each other: normals every :data:`ROUND_STEP_DEG` in
    their plane, through the samples' centroid."""
    q = cloud - cloud.mean(axis=0)
    spread = np.sqrt(np.maximum(np.sum((q @ pca.T) ** 2, axis=0), 0.0))
    centre = cloud.mean(axis=0)
    out = []
    for k in range(2):
        if spread[k] <= ROUND_SPREAD * spread[k + 1]:
            for deg in np.arange(ROUND_STEP_DEG, 180.0, ROUND_STEP_DEG):
                t = np.radians(deg)
                a = np.cos(t) * pca[k] + np.sin(t) * pca[k + 1]
                out.append((a, float(centre @ a)))
    return out


def symmetry_planes(mesh: FaceMesh, seed: int = 0) -> list[SymmetryPlane]:
    """Mirror planes of the surface, best first (one per distinct local optimum found from the
    principal axes, the file's axes and the best planes of :func:`plane_grid`). On a round
    head (two principal spreads alike, :data:`ROUND_SPREAD`) the plane of those two axes is
    searched too (:func:`round_starts`), and each start also descends the mirrored samples'
    distance directly (:func:`_descended`), the lower of that and its ICP kept."""
    cloud, normals = surface_samples_normals(mesh, SURFACE_SAMPLES, seed)
    points = cloud[:: max(1, SURFACE_SAMPLES // MIRRORED_SAMPLES)]
    tree = cKDTree(cloud)
    diagonal = float(np.linalg.norm(np.ptp(cloud, axis=0))) or 1.0
    centre = cloud.mean(axis=0)
    pca = principal_axes(cloud)
    starts = [(a, centre @ a) for a in pca]
    starts += [(a, centre @ a) for a in np.eye(3) if all(abs(float(a @ p)) < np.cos(np.radians(15.0)) for p in pca)]
    starts += plane_grid(cloud, normals, tree) if GRID_STARTS > 0 else []
    more = round_starts(cloud, pca)
    round_head = bool(more)
    found: list[SymmetryPlane] = []
    for start, offset in starts + more:
        start = np.asarray(start, dtype=np.float64)
        start /= np.linalg.norm(start)
        n, off, res = _mirror_icp(points, tree, start, offset)
        if round_head:
            descended = _descended(points, tree, start, offset, diagonal, centre)
            if abs(float(descended[0] @ n)) < np.cos(np.radians(BASIN_DEG)):
                # ICP ended elsewhere: ICP again from the plane descended to, kept where it
                # stays near it (it is more precise than the descent's median), else that plane
                again = _mirror_icp(points, tree, *descended[:2])
                near = abs(float(again[0] @ descended[0])) >= np.cos(np.radians(BASIN_DEG))
                d_n, d_off, d_res = again if near else descended
                if d_res < res:
                    n, off, res = d_n, d_off, d_res
        plane = SymmetryPlane(n, off, res / diagonal)
        if all(abs(float(p.normal @ n)) < np.cos(np.radians(10.0)) for p in found):
            found.append(plane)
        else:
            k = next(i for i, p in enumerate(found) if abs(float(p.normal @ n)) >= np.cos(np.radians(10.0)))
            if plane.residual < found[k].residual:
                found[k] = plane
    return sorted(found, key=lambda p: p.residual)


def symmetry_plane(mesh: FaceMesh, seed: int = 0) -> SymmetryPlane:
    """The bilateral symmetry plane of a face (the best of :func:`symmetry_planes`)."""
    return symmetry_planes(mesh, seed)[0]


def _snapped_normal(normal: np.ndarray) -> np.ndarray:
    axis = int(np.argmax(np.abs(normal)))
    if abs(normal[axis]) >= np.cos(np.radians(SNAP_DEG)):
        out = np.zeros(3)
        out[axis] = np.sign(normal[axis])
        return out
    return normal


def frame_from(normal: np.ndarray, facing: np.ndarray, sense: float = 1.0) -> np.ndarray:
    """The rotation whose x axis is ``sense * normal`` and whose view axis is ``facing``
    projected into the plane of ``normal``."""
    x = sense * normal / np.linalg.norm(normal)
    f = facing - (facing @ x) * x
    f /= np.linalg.norm(f)
    return np.stack([x, np.cross(f, x), f])


def plane_axes(normal: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Two unit axes spanning the plane of unit ``normal``: the file axis most nearly in the
    plane, made perpendicular to the normal, and the normal crossed with it."""
    axis = np.eye(3)[int(np.argmin(np.abs(normal)))]
    e1 = axis - (axis @ normal) * normal
    e1 /= np.linalg.norm(e1)
    return e1, np.cross(normal, e1)


def plane_frames(normal: np.ndarray, step_deg: float = IN_PLANE_STEP_DEG) -> list[np.ndarray]:
    """Candidate rotations whose x axis is ``±normal``: the view direction turned within the
    plane in steps of ``step_deg``, starting from the file axis most nearly in the plane (so a
    file-aligned face has its frame among them)."""
    n = _snapped_normal(np.asarray(normal, dtype=np.float64))
    e1, e2 = plane_axes(n)
    out = []
    for sense in (1.0, -1.0):
        for k in range(int(round(360.0 / step_deg))):
            t = np.radians(k * step_deg)
            out.append(frame_from(n, np.cos(t) * e1 + np.sin(t) * e2, sense))
    return out


def depth_residual(reference, image) -> float:
    """How badly two framed depth images of the same size agree pixel for pixel (no
    registration): the median absolute deviation of their depth difference over the pixels
    both see, plus ``0.05`` times the part of either face the other does not cover."""
    both = reference.mask & image.mask
    if both.sum() < 16:
        return float("inf")
    diff = image.depth[both] - reference.depth[both]
    mad = float(np.median(np.abs(diff - np.median(diff))))
    union = (reference.mask | image.mask).sum()
    return mad + 0.05 * (1.0 - both.sum() / union)


def outward_sign(mesh: FaceMesh) -> float:
    """+1 when the mesh's triangle normals point out of it (the usual winding), -1 when in:
    the sign of the area-weighted normals' agreement with the direction from the centre."""
    centroids = mesh.vertices[mesh.triangles].mean(axis=1)
    tri = mesh.vertices[mesh.triangles]
    cross = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])  # area-weighted normals
    return 1.0 if float(np.sum(cross * (centroids - centroids.mean(axis=0)))) >= 0 else -1.0


def cheap_score(mesh: FaceMesh, rotation: np.ndarray, reference_image, outward: float | None = None) -> float:
    """:func:`depth_residual` of ``mesh`` turned by ``rotation``, framed around its most
    protruding nose candidate, against the reference's image at the same resolution (lower is
    better). A view that sees mostly the inside of the surface (a mask from behind) scores
    ``inf``: ``outward`` is the mesh's :func:`outward_sign`."""
    from facerig.method.depth import frame_candidates, render_depth, rotated_view

    orient = rotation_orientation(rotation)
    mesh_c = rotated_view(mesh, orient.rotation)
    res = reference_image.resolution
    best = float("inf")
    try:
        framings = frame_candidates(mesh_c, orient, res, max_candidates=CHEAP_FRAMINGS, probe_resolution=CHEAP_PROBE)
    except InputError:  # a view that sees (almost) nothing: a sheet edge-on
        return best
    for fr in framings:
        if fr.method != "face":
            continue
        try:
            img = render_depth(mesh_c, fr, orient)
        except InputError:
            continue
        if outward is not None:
            nz = mesh_c.triangle_normals[img.triangle[img.mask], 2] * outward
            if np.mean(nz > 0) < 0.5:
                return float("inf")
        best = min(best, depth_residual(reference_image, img) + no_face_penalty(img))
    return best


def no_face_penalty(image) -> float:
    """:data:`CHEAP_NO_FACE_PENALTY` when ``image`` curves inwards almost nowhere, else 0."""
    from facerig.method.descriptors import laplacian_gaussian
    from facerig.method.register import SHAPE_RADIUS

    if not image.mask.any():
        return CHEAP_NO_FACE_PENALTY
    shape = laplacian_gaussian(image.depth, image.mask, image.face_scale_px, SHAPE_RADIUS)
    concave = float(np.mean(shape[image.mask] > CONCAVE_LEVEL))
    return CHEAP_NO_FACE_PENALTY if concave < MIN_CONCAVE_AREA else 0.0


def refine_angle(mesh, rotation, normal, reference_image, outward, step_deg=IN_PLANE_STEP_DEG) -> tuple:
    """The in-plane turn of ``rotation`` (about ``normal``) with the lowest cheap score, by a
    golden-section search over one step either side; returns ``(rotation, score)``."""
    x = rotation[0]
    f0 = rotation[2]
    side = np.cross(x, f0)

    def turned(deg):
        t = np.radians(deg)
        return frame_from(x, np.cos(t) * f0 + np.sin(t) * side)

    def f(deg):
        return cheap_score(mesh, turned(deg), reference_image, outward)

    g = (np.sqrt(5.0) - 1.0) / 2.0
    a, b = -0.5 * step_deg, 0.5 * step_deg
    c, d = b - g * (b - a), a + g * (b - a)
    fc, fd = f(c), f(d)
    while b - a > ANGLE_TOLERANCE_DEG:
        if fc <= fd:
            b, d, fd = d, c, fc
            c = b - g * (b - a)
            fc = f(c)
        else:
            a, c, fc = c, d, fd
            d = a + g * (b - a)
            fd = f(d)
    best = (c, fc) if fc <= fd else (d, fd)
    f_zero = f(0.0)
    if f_zero <= best[1]:
        return np.asarray(rotation), f_zero
    return turned(best[0]), best[1]


def similarity_rotation(a: np.ndarray, b: np.ndarray, rounds: int = 2) -> np.ndarray:
    """The rotation ``Q`` of the similarity ``s Q a + t ≈ b`` (Kabsch-Umeyama), refitted
    without the pairs farther than twice the median residual."""
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    keep = np.ones(len(a), bool)
    q = np.eye(3)
    for _ in range(rounds + 1):
        ca, cb = a[keep].mean(axis=0), b[keep].mean(axis=0)
        h = (a[keep] - ca).T @ (b[keep] - cb)
        u, s, vt = np.linalg.svd(h)
        d = np.sign(np.linalg.det(vt.T @ u.T)) or 1.0
        q = vt.T @ np.diag([1.0, 1.0, d]) @ u.T
        scale = s.sum() / max(np.sum((a[keep] - ca) ** 2), 1e-30)
        r = np.linalg.norm(scale * (a - ca) @ q.T + cb - b, axis=1)
        keep = r <= 2.0 * np.median(r[keep])
        if keep.sum() < 6:
            break
    return q


def refine_rotation(rotation, pairs, reference_orientation, symmetry: SymmetryPlane | None) -> np.ndarray:
    """A better frame from the landmark pairs of a registration: the rotation that maps the
    target's landmarks onto the reference's (canonical) ones, with its x axis kept on the
    symmetry plane's normal when that is within 20 degrees of it."""
    ok = pairs.on_surface
    if ok.sum() < 8:
        return np.asarray(rotation)
    b = reference_orientation.to_canonical(pairs.source_3d[ok])
    q = similarity_rotation(pairs.target_3d[ok], b)
    if np.linalg.det(q) < 0:
        return np.asarray(rotation)
    if symmetry is not None:
        n = _snapped_normal(symmetry.normal)
        cos = float(q[0] @ n)
        if abs(cos) >= np.cos(np.radians(20.0)):
            q = frame_from(n, q[2], np.sign(cos))
    return q


def snap_to_axes(rotation: np.ndarray) -> tuple[np.ndarray, bool]:
    """The axis-aligned frame within :data:`SNAP_DEG` of ``rotation`` (and True), or
    ``rotation`` itself (and False)."""
    for _, _, frame in axis_frames():
        if rotation_angle(rotation, frame) < SNAP_DEG:
            return frame, True
    return rotation, False


def pose_confidence(margin: float | None) -> float:
    if margin is None:
        return 1.0
    return float(1.0 / (1.0 + np.exp(-(margin - CONFIDENCE_MARGIN) / CONFIDENCE_SCALE)))


def plane_aligned(plane: SymmetryPlane, side=None) -> bool:
    """Whether ``plane``'s normal lies within :data:`ALIGNED_PLANE_DEG` of a file axis, or,
    given ``side`` (a frame's side-to-side axis in mesh coordinates), of that axis."""
    cos = np.cos(np.radians(ALIGNED_PLANE_DEG))
    if side is None:
        return bool(np.max(np.abs(plane.normal)) >= cos)
    s = np.asarray(side, dtype=np.float64)
    return bool(abs(float(plane.normal @ s)) >= cos * np.linalg.norm(s))


def turned_about_up(default: np.ndarray, planes: list[SymmetryPlane]) -> list[np.ndarray]:
    """The two axis-aligned frames of a head turned 90 degrees about its up in its file: they
    keep ``default``'s up (its +y row) and have their side-to-side axis along the normal of
    the first of ``planes`` that lies on a file axis (:func:`plane_aligned`), facing either
    way along the third axis (the face and the back of the head). None when that plane lies
    across ``default``'s own side axis (the file's frame is the face's or its back's), when no
    plane lies on a file axis (a head turned at random), or when it lies across the up (a
    head on its side). The first such plane decides: a round head's second plane, nearly as
    good a mirror, may lie across its face.

    Such a head has its plane on a file axis as an upright head does, and the file's frame
    then looks at the side of the head: ``igea.ply`` and ``ogre_head.obj`` turned 90 degrees
    about +y were refused, the side view kept by its prior (the ogre's registered 0.29 against
    the human, its face frame found 17 degrees tilted 0.20), where their faces in the
    axis-aligned frame register 0.39 and 0.36 and the backs 0.01 and -0.25."""
    aligned = [p for p in planes if plane_aligned(p)]
    if not aligned or plane_aligned(aligned[0], default[0]):
        return []
    side = np.eye(3)[int(np.argmax(np.abs(aligned[0].normal)))]
    up = np.asarray(default[1], dtype=np.float64)
    if abs(float(side @ up)) > 0.5:
        return []
    facing = np.cross(up, side)
    return [np.stack([np.cross(up, f), up, f]) for f in (facing, -facing)]


def _up_agrees(rotation: np.ndarray, up) -> bool:
    """Whether the frame's up (its +y, in mesh coordinates) is within :data:`MAX_UP_DEG` of ``up``."""
    u = np.asarray(up, dtype=np.float64)
    return bool(rotation[1] @ u >= np.cos(np.radians(MAX_UP_DEG)) * np.linalg.norm(u))


def declared_priors(frames: list[np.ndarray], cheap: list[float]) -> list[float]:
    """The prior of each frame of the pose search, the declared (or given) one first:
    :data:`DEFAULT_PRIOR` for it; that less :data:`NEAR_PRIOR_LOSS` for a frame within
    :data:`DISTINCT_DEG` of it whose :func:`cheap_score` is at most 1 / :data:`NEAR_CHEAP_RATIO`
    of its own (the same side of the head, clearly better framed); 0 for the rest."""
    out = [DEFAULT_PRIOR]
    for r, c in zip(frames[1:], cheap[1:]):
        near = rotation_angle(r, frames[0]) < DISTINCT_DEG
        out.append(DEFAULT_PRIOR - NEAR_PRIOR_LOSS if near and NEAR_CHEAP_RATIO * c <= cheap[0] else 0.0)
    log.debug(
        "pose priors: %s",
        ", ".join(
            f"{rotation_angle(r, frames[0]):.1f} deg cheap {c:.4f} prior {p:.2f}" for r, c, p in zip(frames, cheap, out)
        ),
    )
    return out


def declared_outdone(frames: list[np.ndarray], cheap: list[float], raw: list[float]) -> bool:
    """Whether a frame distinct from the declared one (``frames[0]``) both frames the face
    :data:`DECLARED_CHEAP_RATIO` times better (:func:`cheap_score`) and registers better
    (``raw``), or any other frame frames it as a face (:data:`YIELD_CHEAP_LEVEL`) and
    :data:`YIELD_CHEAP_RATIO` times better, registers :data:`YIELD_GAP` better and best of
    all, and is the only frame (of those apart by :data:`DISTINCT_DEG`) that frames like a
    face: the file's axes are then not the face's, and the declared frame loses its prior. A
    frontal procedural cartoon has two such frames, its back of the head (cheap 0.027,
    registered 0.53) and a frame 35 degrees off (0.028, 0.57), against its right declared frame
    (0.059, 0.29): the cheap score does not single the face out, and the prior holds."""

    def outdoes(r, c, v):
        if rotation_angle(r, frames[0]) >= DISTINCT_DEG and DECLARED_CHEAP_RATIO * c <= cheap[0] and v > raw[0]:
            return True
        framed = c <= min(YIELD_CHEAP_LEVEL, cheap[0] / YIELD_CHEAP_RATIO)
        alone = not any(
            rotation_angle(q, r) >= DISTINCT_DEG and d <= YIELD_CHEAP_LEVEL for q, d in zip(frames[1:], cheap[1:])
        )
        return framed and alone and v >= raw[0] + YIELD_GAP and v >= max(raw)

    return any(outdoes(r, c, v) for r, c, v in zip(frames[1:], cheap[1:], raw[1:]))


def turned_in_plane(rotation: np.ndarray, deg: float) -> np.ndarray:
    """``rotation`` with its view direction turned by ``deg`` about its x axis."""
    t = np.radians(deg)
    x, f0 = rotation[0], rotation[2]
    return frame_from(x, np.cos(t) * f0 + np.sin(t) * np.cross(x, f0))


def shortlisted(mesh, candidates, cheap, reference_image, outward, step_deg=IN_PLANE_STEP_DEG) -> list[np.ndarray]:
    """The :data:`SHORTLIST` frames to register: of the :data:`SHORTLIST_POOL` best distinct
    ``candidates`` by their ``cheap`` scores, each turned half a grid step either way when that
    frames it better, the best."""
    pool: list[tuple[float, np.ndarray]] = []
    for k in np.argsort(cheap, kind="stable"):
        if np.isfinite(cheap[k]) and _distinct([r for _, r in pool], candidates[k]):
            pool.append((float(cheap[k]), candidates[k]))
        if len(pool) == SHORTLIST_POOL:
            break
    better = []
    for c, r in pool:
        for deg in (-0.5 * step_deg, 0.5 * step_deg):
            turned = turned_in_plane(r, deg)
            v = cheap_score(mesh, turned, reference_image, outward)
            if v < c:
                c, r = v, turned
        better.append((c, r))
    out: list[np.ndarray] = []
    for _, r in sorted(better, key=lambda x: x[0]):
        if _distinct(out, r):
            out.append(r)
        if len(out) == SHORTLIST:
            break
    return out


def refined_frames(shortlist, scored, score, reference_orientation, plane, up=None) -> tuple[list, list]:
    """Every registered frame of ``shortlist`` refined once by its landmarks
    (:func:`refine_rotation`, registered together), the refined frame kept where it scores
    :data:`REFINE_GAIN` better: with no declared frame to prefer, the frames compete at their
    best angle. The registration's score is steep in the angle (a big-eared creature turned at
    random: its true frame -0.09, a frame 4.3 degrees off -0.19; a ball-nosed one 0.21 and 0.05
    3 degrees off), so a near frame loses to wrong ones that happen to register well."""
    todo = []
    for i, (r, (v, pairs)) in enumerate(zip(shortlist, scored)):
        if pairs is None or not np.isfinite(v):
            continue
        q = refine_rotation(r, pairs, reference_orientation, plane)
        if rotation_angle(q, r) >= 0.5 and (up is None or _up_agrees(q, up)):
            todo.append((i, q))
    shortlist, scored = list(shortlist), list(scored)
    for (i, q), new in zip(todo, score([q for _, q in todo]) if todo else []):
        if new[0] > scored[i][0] + REFINE_GAIN:
            shortlist[i], scored[i] = q, new
    return shortlist, scored


def _distinct(rotations: list[np.ndarray], r: np.ndarray) -> bool:
    return all(rotation_angle(r, q) >= DISTINCT_DEG * 0.5 for q in rotations)


def find_pose(
    mesh: FaceMesh,
    reference_images: tuple,
    score,
    reference_orientation,
    given=None,
    planes: list[SymmetryPlane] | None = None,
    default=None,
    up=None,
) -> tuple[Pose, object]:
    """Search the frontal pose of ``mesh``.

    Parameters
    ----------
    mesh : FaceMesh
        The face (its depth parts only), in its own coordinates.
    reference_images : (DepthImage, DepthImage)
        The reference's framed depth image at :data:`CHEAP_RESOLUTION` (the cheap score) and at
        :data:`REFINE_RESOLUTION` (the in-plane refinement).
    score : callable
        ``score(rotations) -> list of (score, pairs)``: the registration's score of each frame
        (higher is better, comparable across the calls) and its landmark pairs.
    reference_orientation : Orientation
        The reference's (to read its landmarks in the canonical frame).
    given : (3, 3) array, optional
        A frame given by the user: it is kept, and its confidence says whether the search
        found a clearly better, distinct one.
    planes : list of SymmetryPlane, optional
        The mesh's :func:`symmetry_planes`, when already known.
    default : (3, 3) array, optional
        The frame the file declares (+z/+y, or -y/+z for Z up): always registered too, since
        most assets are authored in it.
    up : (3,) array, optional
        The up direction of the character the head was cut from (mesh coordinates): the head
        sits on the neck, so frames whose up turns more than :data:`MAX_UP_DEG` away from it
        are not searched (a head alone is as plausible upside down as not to the cheap score).

    Returns
    -------
    pose : Pose
    best : object
        The landmark pairs ``score`` returned for the kept frame.
    """
    coarse, fine = reference_images
    planes = planes or symmetry_planes(mesh)
    plane = planes[0]
    outward = outward_sign(mesh)
    # the best plane, and the second where it mirrors the surface nearly as well
    searched = [plane] + [p for p in planes[1:2] if p.residual < SECOND_PLANE_RATIO * plane.residual]
    candidates = [r for p in searched for r in plane_frames(p.normal)]
    if up is not None:
        candidates = [r for r in candidates if _up_agrees(r, up)] or candidates
        if default is not None and not _up_agrees(np.asarray(default, dtype=np.float64), up):
            default = None
    cheap = np.array([cheap_score(mesh, r, coarse, outward) for r in candidates])
    shortlist = shortlisted(mesh, candidates, cheap, coarse, outward)
    shortlist = [refine_angle(mesh, r, r[0], fine, outward)[0] for r in shortlist]
    if up is not None:
        shortlist = [r for r in shortlist if _up_agrees(r, up)]
    near: list[np.ndarray] = []  # frames near the declared one, registered only when it fails
    known = None  # the score of the frame that replaced the file's, registered already
    if default is not None and given is None:
        default = np.asarray(default, dtype=np.float64)
        turned = turned_about_up(default, searched)
        if turned:  # a head turned 90 degrees about its up: its face's axis-aligned frame is the file's
            results = score(turned)
            values = [v for v, _ in results]
            if np.isfinite(values).any():
                k = int(np.argmax(values))
                default, known = turned[k], results[k]
        near = [r for r in shortlist if 0.5 <= rotation_angle(r, default) < DISTINCT_DEG * 0.5]
        shortlist = [default] + [r for r in shortlist if rotation_angle(r, default) >= DISTINCT_DEG * 0.5]
    if given is not None:
        given = np.asarray(given, dtype=np.float64)
        shortlist = [given] + [r for r in shortlist if rotation_angle(r, given) >= DISTINCT_DEG * 0.5]
    if not shortlist:
        raise InputError("no face found: the face could not be registered from any view of the mesh", mesh.source)
    scored = [known, *score(shortlist[1:])] if known is not None else score(shortlist)
    if near and not np.isfinite(scored[0][0]):
        # the declared frame does not register at all (a neck stub framed as the face): the
        # shortlisted frames near it stand in for it
        shortlist, scored = shortlist + near, scored + score(near)
    raw = [s for s, _ in scored]
    if not np.isfinite(raw).any():
        raise InputError("no face found: the face could not be registered from any view of the mesh", mesh.source)
    # the file's frame (or, for a head turned 90 degrees about its up, the face's axis-aligned
    # frame that replaced it above) keeps its prior when the face's symmetry plane lies on a
    # file axis; a plane across the up (a shape mirrored top to bottom, the teapot-like
    # non-face) keeps it on the file's frame, which the face check then judges
    aligned = default is not None and any(map(plane_aligned, searched))
    declared = given if given is not None else (default if aligned else None)
    refined_all = given is None and declared is None
    if refined_all:
        shortlist, scored = refined_frames(shortlist, scored, score, reference_orientation, plane, up)
        raw = [s for s, _ in scored]
    priors = [0.0] * len(shortlist)
    if declared is not None:
        cheap_kept = [cheap_score(mesh, r, coarse, outward) for r in shortlist]
        priors = declared_priors(shortlist, cheap_kept)
        if given is None and declared_outdone(shortlist, cheap_kept, raw):
            priors = [0.0] * len(shortlist)
    values = [v + p for v, p in zip(raw, priors)]
    k = 0 if given is not None else int(np.argmax(values))
    rotation, (best_score, best_pairs) = shortlist[k], scored[k]
    method = "given"
    if given is None:
        method = "auto"
        # the declared frame itself is kept as it is (assets are authored axis-aligned)
        rounds = 0 if refined_all or best_pairs is None or (k == 0 and priors[0]) else REFINE_ROUNDS
        for _ in range(rounds):
            refined = refine_rotation(rotation, best_pairs, reference_orientation, plane)
            if rotation_angle(refined, rotation) < 0.5 or (up is not None and not _up_agrees(refined, up)):
                break
            new_score, new_pairs = score([refined])[0]
            if new_score <= best_score + REFINE_GAIN:
                break
            rotation, best_score, best_pairs = refined, new_score, new_pairs
        best_score += priors[k]
        snapped, was_snapped = snap_to_axes(rotation)
        if was_snapped:
            rotation, method = snapped, "auto-axis"
    else:
        best_score += priors[0]
    others = [(v, r, w) for v, r, w in zip(values, shortlist, raw) if rotation_angle(r, rotation) >= DISTINCT_DEG]
    margin = alternative = raw_margin = None
    if others:
        v, alternative, _ = max(others, key=lambda x: x[0])
        margin = float(best_score - v)
        raw_margin = float(best_score - priors[k] - max(w for _, _, w in others))  # k is 0 when given
    o = rotation_orientation(rotation)
    pose = Pose(o.rotation, o.facing, o.up, pose_confidence(margin), method, plane, margin, alternative, raw_margin)
    log.debug("pose %s/%s (%s), margin %s, symmetry residual %.4f", o.facing, o.up, method, margin, plane.residual)
    return pose, best_pairs


@dataclass(frozen=True, eq=False)
class Opening:
    """The largest hole of an open surface (its longest boundary loop): the cut under a head's
    neck, the rim of a face crop open behind, or a mouth or eye hole of a closed head.

    Attributes
    ----------
    normal : (3,) float64
        The unit normal of the loop's best-fitting plane, pointing out of the surface (away
        from the bulk of its vertices): under the chin for a neck cut.
    centre : (3,) float64
        The mean of the loop's vertices.
    length : float
        The loop's length over the mesh's bounding-box diagonal.
    depth : float
        How far the surface reaches into its side of the loop's plane, over the loop's diameter
        (twice its mean radius): a head above its neck cut reaches one to three of its
        diameters, a face crop half of its rim's.
    beyond : float
        The share of the surface's area lying beyond the loop's plane (on the normal's side)
        by more than :data:`OPENING_TOLERANCE` of the diagonal: nothing of a head hangs below
        its neck cut, whereas the lips, nose and chin stand out of a mouth's plane.
    """

    normal: np.ndarray
    centre: np.ndarray
    length: float
    depth: float
    beyond: float


#: How far beyond an opening's plane the surface counts as standing out of it
#: (:attr:`Opening.beyond`), over the bounding-box diagonal: a neck cut is not quite planar.
OPENING_TOLERANCE = 0.02


def boundary_loops(mesh: FaceMesh) -> list[np.ndarray]:
    """The boundary loops of ``mesh`` as arrays of their boundary edges (vertex index pairs),
    longest first: edges of one triangle only, joined where they share a vertex."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    edges, counts = mesh_edges(mesh.triangles)
    boundary = edges[counts == 1]
    if not len(boundary):
        return []
    n = len(mesh.vertices)
    graph = coo_matrix((np.ones(len(boundary)), (boundary[:, 0], boundary[:, 1])), shape=(n, n))
    _, label = connected_components(graph, directed=False)
    component = label[boundary[:, 0]]
    v = np.asarray(mesh.vertices, dtype=np.float64)
    lengths = np.bincount(component, np.linalg.norm(v[boundary[:, 0]] - v[boundary[:, 1]], axis=1))
    present = np.unique(component)
    order = present[np.argsort(-lengths[present], kind="stable")]
    return [boundary[component == c] for c in order]


def largest_opening(mesh: FaceMesh) -> Opening | None:
    """The :class:`Opening` of ``mesh``'s longest boundary loop, or None for a closed surface."""
    loops = boundary_loops(mesh)
    if not loops:
        return None
    v = np.asarray(mesh.vertices, dtype=np.float64)
    loop = loops[0]
    points = v[np.unique(loop)]
    centre = points.mean(axis=0)
    normal = np.linalg.svd(points - centre, full_matrices=False)[2][2]
    height = (v - centre) @ normal
    if float(height.mean()) > 0:  # the surface lies on the normal's side: point away from it
        normal, height = -normal, -height
    in_plane = points - centre - np.outer((points - centre) @ normal, normal)
    diameter = 2.0 * float(np.mean(np.linalg.norm(in_plane, axis=1)))
    diagonal = mesh.diagonal
    area = mesh.triangle_areas
    out = (v[mesh.triangles].mean(axis=1) - centre) @ normal > OPENING_TOLERANCE * diagonal
    return Opening(
        normal=normal,
        centre=centre,
        length=float(np.linalg.norm(v[loop[:, 0]] - v[loop[:, 1]], axis=1).sum()) / max(diagonal, 1e-30),
        depth=float(-height.min()) / max(diameter, 1e-30),
        beyond=float(area[out].sum() / max(float(area.sum()), 1e-30)),
    )
