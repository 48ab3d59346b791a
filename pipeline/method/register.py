"""Step 5 — register: landmark correspondence by a sequence of watershed segmentations (paper, §2).

Step 0 puts landmarks on the frame of each depth image (its corners and edge midpoints, and the
nose tip the framing found), so the first warp is the correspondence of the two frames (when
the target's mouth line lies much lower for its window than the reference's, the target is
seen in a window reaching lower, its bottom landmarks moved down and the two mouth lines
matched too: :func:`lower_face_window`). Then,
for each step of the descriptor sequence, both descriptor images are segmented by watershed, and
basin i (source) and basin j (target) match when

    RBF(seed_i) falls in basin j  AND  RBF^-1(seed_j) falls in basin i,

where RBF is the 2D warp (thin-plate spline, :class:`scipy.interpolate.RBFInterpolator`) learnt
from the landmarks so far, and RBF^-1 the warp learnt from the same pairs inverted. Matched seeds
become landmarks, and both warps are rebuilt before the next step.

Two guards keep the warp sane (they only ever drop candidate pairs): a matched pair whose target
seed lies farther from where the warp sends the source seed than the step's filter radius (and
never more than ``max_shift``) is refused — two seeds of one large flat basin need not
correspond — and a
pair closer than ``min_separation`` to an existing landmark is skipped (it would add nothing but
ill-conditioning).
"""

from __future__ import annotations

import weakref
from dataclasses import dataclass, replace

import numpy as np
from scipy.interpolate import RBFInterpolator

from facerig.errors import InputError
from facerig.method.depth import (
    WINDOW_HALF_SIZE,
    DepthImage,
    Framing,
    eye_window,
    render_depth,
    rescaled,
    with_resolution,
)
from facerig.method.descriptors import (
    DEFAULT_SEQUENCE,
    LAPLACIAN_RIM,
    Step,
    as_sequence,
    laplacian_gaussian,
    masked_gaussian,
)
from facerig.method.watershed import Basins, watershed_basins


@dataclass(frozen=True, eq=False)
class LandmarkPairs:
    """Corresponding landmarks found by the watershed registration.

    ``source_2d``/``target_2d`` are in normalised image coordinates (0..1, x right, y up) of
    each face's framed depth image; ``source_3d``/``target_3d`` are the re-projected surface
    points in each mesh's own coordinates (NaN for the step-0 frame landmarks, which lie off the
    surface). ``step`` is the index in the descriptor sequence that produced each pair (-1 for
    step 0).
    """

    source_2d: np.ndarray
    target_2d: np.ndarray
    source_3d: np.ndarray
    target_3d: np.ndarray
    step: np.ndarray

    def __len__(self) -> int:
        return len(self.step)

    @property
    def on_surface(self) -> np.ndarray:
        return np.isfinite(self.source_3d).all(1) & np.isfinite(self.target_3d).all(1)


@dataclass(frozen=True)
class StepSummary:
    """What one step of the descriptor sequence found: its label (``"gaussian(0.1)"``), the
    basins of each image, the mutually matched basins and the landmark pairs it added."""

    step: str
    source_basins: int
    target_basins: int
    matched: int
    added: int

    def as_dict(self) -> dict:
        return {
            "step": self.step,
            "source_basins": self.source_basins,
            "target_basins": self.target_basins,
            "matched": self.matched,
            "added": self.added,
        }


#: Frame landmarks of step 0, in normalised image coordinates.
FRAME_UV = np.array([[u, v] for v in (0.0, 0.5, 1.0) for u in (0.0, 0.5, 1.0) if (u, v) != (0.5, 0.5)])


@dataclass(frozen=True)
class RegisterOptions:
    """Options of the registration.

    ``sequence`` is held as steps (given as steps, ``(name, radius)`` pairs or text, see
    :func:`facerig.method.descriptors.as_sequence`). ``max_shift`` and ``min_separation`` are
    in normalised image units (fractions of the window); ``min_distance`` (between watershed
    seeds) is a fraction of the face width; ``smoothing`` is that of the 2D warp.
    """

    sequence: tuple[Step, ...] = DEFAULT_SEQUENCE
    max_shift: float = 0.08
    shift_per_radius: float = 1.0
    min_separation: float = 0.012
    min_distance: float = 0.02
    smoothing: float = 1e-4
    subpixel: bool = False
    #: Register a lower face that is long for its upper face in a window reaching lower
    #: (:func:`lower_face_window`).
    lower_face: bool = True

    def __post_init__(self):
        object.__setattr__(self, "sequence", as_sequence(self.sequence))


_SEGMENTATIONS: weakref.WeakKeyDictionary[DepthImage, dict] = weakref.WeakKeyDictionary()
_STORES: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def keep_segmentations(image: DepthImage, store) -> None:
    """Read and write ``image``'s segmentations through ``store`` as well (an object with
    ``basins(descriptor, step, min_distance)``, ``None`` when it has none, and
    ``put_basins(descriptor, step, min_distance, basins)``): the reference cache on disk,
    :mod:`facerig.references.cache`."""
    _STORES[image] = store


def segmented(image: DepthImage, descriptor, step: Step, min_distance: float) -> Basins:
    """Watershed basins of one descriptor of a depth image, kept as long as the image lives.

    A reference's depth image is itself kept per reference, so its segmentations are
    computed once, not once per target (and once per machine: :func:`keep_segmentations`).
    """
    cache = _SEGMENTATIONS.setdefault(image, {})
    key = (step.descriptor, float(step.radius), float(min_distance), id(descriptor))
    hit = cache.get(key)
    if hit is None or hit[0] is not descriptor:
        store = _STORES.get(image)
        basins = None if store is None else store.basins(descriptor, step, min_distance)
        if basins is None:
            md = int(round(min_distance * image.face_scale_px))
            desc = descriptor(image.depth, image.mask, image.face_scale_px, step.radius)
            basins = watershed_basins(desc, image.mask, md)
            if store is not None:
                store.put_basins(descriptor, step, min_distance, basins)
        hit = (descriptor, basins)
        cache[key] = hit
    return hit[1]


def warp_2d(source_uv: np.ndarray, target_uv: np.ndarray, smoothing: float = 1e-4) -> RBFInterpolator:
    """The 2D thin-plate-spline warp sending ``source_uv`` onto ``target_uv``."""
    return RBFInterpolator(source_uv, target_uv, kernel="thin_plate_spline", smoothing=smoothing, degree=1)


def _label_at(basins: Basins, image: DepthImage, uv: np.ndarray) -> np.ndarray:
    rc = np.rint(image.framing.uv_to_pixel(uv)).astype(np.int64)
    n = image.resolution
    inside = (rc >= 0).all(1) & (rc < n).all(1)
    out = np.zeros(len(uv), dtype=np.int32)
    out[inside] = basins.labels[rc[inside, 0], rc[inside, 1]]
    return out


def seed_points(basins: Basins, subpixel: bool = False) -> np.ndarray:
    """The basins' seeds in pixels (float ``(row, col)``): within their pixel with
    ``subpixel``, else at its centre."""
    return basins.points if subpixel else basins.seeds.astype(np.float64)


def match_basins(
    src_basins: Basins, tgt_basins: Basins, src: DepthImage, tgt: DepthImage, forward, inverse, subpixel: bool = False
):
    """Bidirectional basin matching (paper, Fig. 2a).

    Returns ``(i, j)`` index arrays into the seeds of ``src_basins`` and ``tgt_basins``.
    """
    if len(src_basins) == 0 or len(tgt_basins) == 0:
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    src_uv = src.framing.pixel_to_uv(seed_points(src_basins, subpixel))
    tgt_uv = tgt.framing.pixel_to_uv(seed_points(tgt_basins, subpixel))
    j_of_i = _label_at(tgt_basins, tgt, forward(src_uv)) - 1  # basin of the target each source seed falls in
    i_of_j = _label_at(src_basins, src, inverse(tgt_uv)) - 1
    i = np.nonzero(j_of_i >= 0)[0]
    j = j_of_i[i]
    ok = i_of_j[j] == i
    return i[ok], j[ok]


def register(src: DepthImage, tgt: DepthImage, descriptors: dict, options: RegisterOptions = RegisterOptions()):
    """Find landmark pairs between two framed depth images.

    Parameters
    ----------
    src, tgt : DepthImage
        The reference (source) and target depth images.
    descriptors : dict
        ``{name: function}``, from the plugin registry.
    options : RegisterOptions

    Returns
    -------
    pairs : LandmarkPairs
        2D landmarks (normalised image coordinates) and their re-projections on both surfaces
        (mesh coordinates; NaN for the frame landmarks of step 0).
    per_step : list of StepSummary
        For each step: its label, the basin counts and the number of pairs added.
    """
    shown = lower_face_window(src, tgt) if options.lower_face else None
    s_uv = [FRAME_UV, np.array([src.framing.nose_uv])]
    steps = [np.full(len(FRAME_UV), -1), np.array([-1])]
    on_surface = [np.zeros(len(FRAME_UV), bool), np.array([True])]
    if shown is None:
        image = tgt
        t_uv = [FRAME_UV, np.array([tgt.framing.nose_uv])]
    else:
        # the mouth lines' centres correspond too
        image, source_mouth, target_mouth = shown
        # the frame's top and middle rows stay where they were, its bottom row moves down
        frame = image.framing.xy_to_uv(tgt.framing.uv_to_xy(FRAME_UV))
        frame[FRAME_UV[:, 1] == 0.0, 1] = 0.0
        t_uv = [frame, np.array([image.framing.nose_uv])]
        s_uv.append(np.array([source_mouth]))
        t_uv.append(np.array([target_mouth]))
        steps.append(np.array([-1]))
        on_surface.append(np.array([MOUTH_ON_SURFACE]))
    tgt_shown, tgt = tgt, image
    per_step = []
    sl, tl = np.concatenate(s_uv), np.concatenate(t_uv)
    forward, inverse = warp_2d(sl, tl, options.smoothing), warp_2d(tl, sl, options.smoothing)
    for k, step in enumerate(options.sequence):
        fn = descriptors.get(step.descriptor)
        if fn is None:
            raise InputError(f"unknown descriptor '{step.descriptor}' (known: {', '.join(sorted(descriptors))})")
        bs = segmented(src, fn, step, options.min_distance)
        bt = segmented(tgt, fn, step, options.min_distance)
        i, j = match_basins(bs, bt, src, tgt, forward, inverse, options.subpixel)
        added = 0
        if len(i):
            pu = src.framing.pixel_to_uv(seed_points(bs, options.subpixel)[i])
            qu = tgt.framing.pixel_to_uv(seed_points(bt, options.subpixel)[j])
            keep = _new_pairs(pu, qu, forward(pu), sl, tl, _shift_limit(step, src, options), options.min_separation)
            pu, qu = pu[keep], qu[keep]
            added = len(pu)
            if added:
                s_uv.append(pu)
                t_uv.append(qu)
                steps.append(np.full(added, k))
                on_surface.append(np.ones(added, bool))
                sl, tl = np.concatenate(s_uv), np.concatenate(t_uv)
                forward, inverse = warp_2d(sl, tl, options.smoothing), warp_2d(tl, sl, options.smoothing)
        per_step.append(StepSummary(step.label, len(bs), len(bt), int(len(i)), int(added)))
    surf = np.concatenate(on_surface)
    s3 = np.full((len(sl), 3), np.nan)
    t3 = np.full((len(tl), 3), np.nan)
    s3[surf] = src.surface_points(sl[surf])
    t3[surf] = tgt.surface_points(tl[surf])
    if tgt is not tgt_shown:  # back to the coordinates of the target's own window
        tl = tgt_shown.framing.xy_to_uv(tgt.framing.uv_to_xy(tl))
    pairs = LandmarkPairs(sl, tl, s3, t3, np.concatenate(steps))
    return pairs, per_step


@dataclass(frozen=True)
class MirrorPlane:
    """A mirror plane ``normal . p = offset`` (mesh coordinates)."""

    normal: np.ndarray
    offset: float

    def mirror(self, points: np.ndarray) -> np.ndarray:
        p = np.asarray(points, dtype=np.float64)
        return p - 2.0 * (p @ self.normal - self.offset)[..., None] * self.normal


def twin_plane(right: np.ndarray, left: np.ndarray, middle: np.ndarray | None = None) -> MirrorPlane:
    """The plane that mirrors ``right[k]`` onto ``left[k]`` best, robustly: the normal is the
    mean direction of the 70 % of ``right - left`` closest to their median direction, the offset
    the median of the pairs' midpoints (and of the ``middle`` points, which lie on the plane)
    along it.

    Examples
    --------
    >>> r = np.array([[1.0, 0, 0], [2.0, 1, 0], [1.5, 2, 1]])
    >>> plane = twin_plane(r, r * [-1, 1, 1] + [0.2, 0, 0])
    >>> plane.normal.round(6).tolist(), round(plane.offset, 6)
    ([1.0, 0.0, 0.0], 0.1)
    """
    d = np.asarray(right, dtype=np.float64) - np.asarray(left, dtype=np.float64)
    u = d / np.maximum(np.linalg.norm(d, axis=1, keepdims=True), 1e-300)
    n = np.median(u, axis=0)
    n /= max(float(np.linalg.norm(n)), 1e-300)
    close = u @ n >= np.quantile(u @ n, 0.3)
    n = u[close].mean(axis=0)
    n /= max(float(np.linalg.norm(n)), 1e-300)
    mids = 0.5 * (np.asarray(right) + np.asarray(left))
    if middle is not None and len(middle):
        mids = np.vstack([mids, middle])
    return MirrorPlane(n, float(np.median(mids @ n)))


def mirror_partners(points: np.ndarray, plane: MirrorPlane, radius: float) -> tuple[np.ndarray, np.ndarray]:
    """Mutual mirror partners among ``points``: ``(k, m)`` with ``k < m``, where ``points[m]``
    is the point nearest to the mirror image of ``points[k]`` (within ``radius``) and the other
    way round. Points nearer than ``radius`` to the plane have no partner but themselves and
    are left out. Non-finite points are ignored."""
    points = np.asarray(points, dtype=np.float64)
    ok = np.isfinite(points).all(axis=1) & (np.abs(points @ plane.normal - plane.offset) > radius)
    idx = np.nonzero(ok)[0]
    if len(idx) < 2:
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    p = points[idx]
    d = np.linalg.norm(plane.mirror(p)[:, None] - p[None], axis=2)
    nearest = np.argmin(d, axis=1)
    near = d[np.arange(len(p)), nearest] <= radius
    mutual = near & (nearest[nearest] == np.arange(len(p)))
    k = np.nonzero(mutual & (np.arange(len(p)) < nearest))[0]
    return idx[k], idx[nearest[k]]


#: A landmark pair and its mirror partner (the pair whose source landmark is the mirror image
#: of its own, :func:`mirror_partners`) disagree when the target of one lies farther than this
#: (fraction of the target's window) from the mirror image of the other's target, beyond the
#: two source landmarks' own asymmetry.
MIRROR_TOLERANCE = 0.04
#: Source landmarks within this distance (fraction of the reference's window) of each other's
#: mirror image are mirror partners.
MIRROR_RADIUS = 0.02


def mirror_inconsistent(
    pairs: LandmarkPairs,
    source_plane: MirrorPlane,
    source_window: float,
    target_window: float,
    tolerance: float = MIRROR_TOLERANCE,
    radius: float = MIRROR_RADIUS,
    smoothing: float = 1e-4,
) -> np.ndarray:
    """Which landmark pairs contradict the left/right symmetry of the two faces (a boolean
    mask over ``pairs``).

    The reference is left/right symmetric about ``source_plane``, the target about a plane
    fitted (:func:`twin_plane`) to the targets of the pairs whose source landmarks are mirror
    partners. A partner couple whose targets do not mirror each other within ``tolerance`` of
    the target window (beyond the mismatch of the two sources) holds one wrong pair: the one
    that the 2D warp of all the other pairs predicts worse. Landmarks off the surface (the
    frame) are never marked.
    """
    out = np.zeros(len(pairs), bool)
    k, m = mirror_partners(pairs.source_3d, source_plane, radius * source_window)
    if len(k) < 3:
        return out
    t3, s3 = pairs.target_3d, pairs.source_3d
    target_plane = twin_plane(t3[k], t3[m])
    src_off = np.linalg.norm(s3[m] - source_plane.mirror(s3[k]), axis=1) / source_window
    tgt_off = np.linalg.norm(t3[m] - target_plane.mirror(t3[k]), axis=1) / target_window
    for a, b in zip(k[tgt_off - src_off > tolerance], m[tgt_off - src_off > tolerance]):
        rest = np.ones(len(pairs), bool)
        rest[[a, b]] = False
        rest &= ~out
        forward = warp_2d(pairs.source_2d[rest], pairs.target_2d[rest], smoothing)
        miss = np.linalg.norm(forward(pairs.source_2d[[a, b]]) - pairs.target_2d[[a, b]], axis=1)
        out[a if miss[0] >= miss[1] else b] = True
    return out


def without(pairs: LandmarkPairs, drop: np.ndarray) -> LandmarkPairs:
    """``pairs`` less those marked in ``drop``."""
    keep = ~np.asarray(drop, bool)
    return LandmarkPairs(
        pairs.source_2d[keep], pairs.target_2d[keep], pairs.source_3d[keep], pairs.target_3d[keep], pairs.step[keep]
    )


def _shift_limit(step: Step, src: DepthImage, options: RegisterOptions) -> float:
    """How far (image units) a matched target seed may lie from where the warp sends its source
    seed: about the radius of the step's filter (coarse steps correct a lot, fine steps only a
    little), at most ``max_shift`` and at least two pixels."""
    limit = min(options.max_shift, options.shift_per_radius * step.radius * src.face_scale_px / src.resolution)
    return max(limit, 2.0 / src.resolution)


def _new_pairs(pu, qu, warped, held_s, held_t, limit: float, min_separation: float) -> np.ndarray:
    """Which matched pairs ``(pu, qu)`` become landmarks: the target seed lies within ``limit``
    of the warped source seed (``warped``), and neither seed is closer than ``min_separation``
    to a landmark already held on its side (``held_s``, ``held_t``)."""
    keep = np.linalg.norm(warped - qu, axis=1) <= limit
    d_s = np.min(np.linalg.norm(pu[:, None] - held_s[None], axis=2), axis=1)
    d_t = np.min(np.linalg.norm(qu[:, None] - held_t[None], axis=2), axis=1)
    return keep & (d_s >= min_separation) & (d_t >= min_separation)


def registration_residual(
    src: DepthImage, tgt: DepthImage, pairs: LandmarkPairs, smoothing: float = 1e-4, stride: int = 2
) -> float:
    """How badly two depth images agree once registered (lower is better).

    Every ``stride``-th target face pixel is sent through ``RBF^-1`` into the source image and
    the two depths are compared, up to a constant offset (the two camera planes differ): the
    median absolute deviation of the depth difference, in units of the window size, plus a
    penalty for target face that lands off the source face. A wrong framing (a window around
    the chin, say) magnifies or shrinks the relief and misplaces it, and scores badly.
    """
    inverse = warp_2d(pairs.target_2d, pairs.source_2d, smoothing)
    rows, cols = np.nonzero(tgt.mask[::stride, ::stride])
    rc = np.stack([rows, cols], axis=1).astype(float) * stride
    uv_s = inverse(tgt.framing.pixel_to_uv(rc))
    prc = np.rint(src.framing.uv_to_pixel(uv_s)).astype(np.int64)
    n = src.resolution
    inside = (prc >= 0).all(1) & (prc < n).all(1)
    ok = np.zeros(len(prc), bool)
    ok[inside] = src.mask[prc[inside, 0], prc[inside, 1]]
    coverage = ok.mean() if len(ok) else 0.0
    if ok.sum() < 16:
        return float("inf")
    d_t = tgt.depth[rc[ok, 0].astype(int), rc[ok, 1].astype(int)]
    d_s = src.depth[prc[ok, 0], prc[ok, 1]]
    diff = d_t - d_s
    mad = float(np.median(np.abs(diff - np.median(diff))))
    return mad + 0.05 * (1.0 - coverage)


#: Radius (fraction of the face width) of the Laplacian-of-Gaussian that tells a concave
#: feature point from a convex one in :func:`feature_point_agreement` (the sequence's first
#: Laplacian step: eye sockets, mouth corners and nostril wings, not skin texture).
SHAPE_RADIUS = 0.06


_SHAPES: weakref.WeakKeyDictionary[DepthImage, dict] = weakref.WeakKeyDictionary()


def shape_image(image: DepthImage, radius: float = SHAPE_RADIUS) -> np.ndarray:
    """The Laplacian of ``image``'s depth at ``radius`` (:func:`facerig.method.descriptors.
    laplacian_gaussian`): positive where the surface curves inwards. Kept (read-only) as long
    as the image lives: the framing hypotheses, the face check and the confidence all read it."""
    cache = _SHAPES.setdefault(image, {})
    out = cache.get(float(radius))
    if out is None:
        out = laplacian_gaussian(image.depth, image.mask, image.face_scale_px, radius)
        out.flags.writeable = False
        cache[float(radius)] = out
    return out


def feature_point_agreement(
    src: DepthImage,
    tgt: DepthImage,
    pairs: LandmarkPairs,
    source_uv: np.ndarray,
    smoothing: float = 1e-4,
    radius: float = SHAPE_RADIUS,
) -> float:
    """The fraction of feature points that land on surface of the same kind (higher is better).

    Each feature point of the reference (``source_uv``, normalised coordinates of ``src``) is
    sent through ``RBF`` onto the target. A feature point is concave (eye corners, mouth
    corners, nostril wings, under the lower lip) or convex (nose tip, brows, chin) where it
    sits: the sign of the Laplacian of the depth at ``radius`` (:func:`facerig.method.descriptors.
    laplacian_gaussian`). It agrees when the target is of the same sign where it lands. A
    framing around the lips or a snout can register about as well as the right one depth for
    depth, but then the eyes land on cheeks or a nose, the mouth corners on a chin: the layout
    of the face no longer agrees.
    """
    source_uv = np.asarray(source_uv, dtype=np.float64).reshape(-1, 2)
    if len(source_uv) == 0:
        return 0.0
    forward = warp_2d(pairs.source_2d, pairs.target_2d, smoothing)
    shape_s, shape_t = shape_image(src, radius), shape_image(tgt, radius)
    a = np.sign(src.sample(shape_s, source_uv))
    b = np.sign(tgt.sample(shape_t, forward(source_uv)))
    return float(np.mean(a == b))


#: Eye pits (:func:`eye_pits`): the radius of the Laplacian that finds them (a fraction of the
#: face width W), how far apart the two may lie (fractions of W), how high above the nose tip
#: (fractions of W), and how far off the mirror image of each other across the nose's column
#: and level with each other (fractions of their distance).
EYE_PIT_RADIUS = 0.06
EYE_SEPARATION = (0.2, 0.9)
EYE_HEIGHT = (0.1, 1.2)
EYE_ASYMMETRY = 0.15
#: The strongest concave peaks looked at.
EYE_PEAKS = 12


@dataclass(frozen=True)
class EyePits:
    """Two eye pits, canonical ``(x, y)`` (``right``: the subject's right, smaller x), the
    weaker pit's concavity (the Laplacian of :func:`eye_pits`), whether they lie below the
    nose candidate (``below``: a brow or a forehead taken for a nose, see :func:`pits_around`),
    and how concave the surface stays on the way from one to the other (``crease``: the least
    concavity between them over ``strength``, :func:`crease_between`; near 1 where a crease
    joins them, the two ends of a mouth line, negative where a bridge of the nose parts them)."""

    right: tuple
    left: tuple
    strength: float
    below: bool = False
    crease: float = 0.0


def eye_pits(
    image: DepthImage, nose_xy, width: float, radius: float = EYE_PIT_RADIUS, below: bool = False
) -> EyePits | None:
    """The eye pits of a face whose nose tip lies at ``nose_xy`` and whose face width is
    ``width`` (canonical units), seen in ``image`` (a window large enough to hold the eyes).
    With ``below``, the pair is looked for as far below the nose candidate instead (the eyes
    of a face whose brow or forehead was taken for its nose).

    The pits are the pair of the most concave points of the depth (a Laplacian of ``radius``
    times ``width``, :func:`facerig.method.descriptors.laplacian_gaussian`) that mirror each
    other across the nose tip's column, level with each other, above the nose and a plausible
    distance apart (:data:`EYE_SEPARATION`, :data:`EYE_HEIGHT`, :data:`EYE_ASYMMETRY`): the
    eye sockets and inner eye corners, which a snout, a muzzle or a ball nose leave where they
    are. The sides of the face (concave where the cheeks meet the ears) lie too far apart.
    None when no pair qualifies.
    """
    from skimage.feature import peak_local_max

    scale = width / image.framing.pixel_size
    lap = laplacian_gaussian(image.depth, image.mask, scale, radius)
    inner = image.mask & (lap > 0)
    if not inner.any():
        return None
    peaks = peak_local_max(
        np.where(inner, lap, 0.0),
        min_distance=max(2, int(round(0.05 * scale))),
        num_peaks=EYE_PEAKS,
        exclude_border=2,
    )
    if len(peaks) < 2:
        return None
    xy = image.framing.uv_to_xy(image.framing.pixel_to_uv(peaks.astype(np.float64)))
    strength = lap[peaks[:, 0], peaks[:, 1]]
    nose = np.asarray(nose_xy, dtype=np.float64)
    best = None
    for a in range(len(xy)):
        for b in range(a + 1, len(xy)):
            right, left = (xy[a], xy[b]) if xy[a][0] < xy[b][0] else (xy[b], xy[a])
            sep = left[0] - right[0]
            rise = (-1.0 if below else 1.0) * (0.5 * (right[1] + left[1]) - nose[1])
            if not EYE_SEPARATION[0] * width <= sep <= EYE_SEPARATION[1] * width:
                continue
            if not EYE_HEIGHT[0] * width <= rise <= EYE_HEIGHT[1] * width:
                continue
            if abs(left[1] - right[1]) > EYE_ASYMMETRY * sep:
                continue
            if abs(0.5 * (right[0] + left[0]) - nose[0]) > EYE_ASYMMETRY * sep:
                continue
            weaker = float(min(strength[a], strength[b]))
            if best is None or weaker > best.strength:
                best = EyePits(tuple(float(c) for c in right), tuple(float(c) for c in left), weaker, below)
    if best is None:
        return None
    return replace(best, crease=crease_between(image, lap, best.right, best.left) / best.strength)


#: Points sampled between two pits by :func:`crease_between` (their inner part: a pit's own
#: hollow is left out, :data:`CREASE_INNER` of the way from each end).
CREASE_SAMPLES = 9
CREASE_INNER = 0.2


def crease_between(image: DepthImage, lap: np.ndarray, a, b) -> float:
    """The least of ``lap`` (an image on ``image``'s grid) on the segment between the canonical
    points ``a`` and ``b``, leaving out :data:`CREASE_INNER` of it at each end; ``-inf`` where
    the segment leaves the surface."""
    t = np.linspace(CREASE_INNER, 1.0 - CREASE_INNER, CREASE_SAMPLES)[:, None]
    xy = (1.0 - t) * np.asarray(a, dtype=np.float64) + t * np.asarray(b, dtype=np.float64)
    uv = image.framing.xy_to_uv(xy)
    if not image.sample(image.mask, uv).all():
        return float("-inf")
    return float(image.sample(lap, uv).min())


#: Two pairs of eye pits are the same eyes (:func:`same_eyes`) when each pit lies within this
#: share of the pair's separation of its counterpart.
SAME_EYES = 0.25


def same_eyes(a: EyePits, b: EyePits, tolerance: float = SAME_EYES) -> bool:
    """Whether the pairs ``a`` and ``b`` are the same two eyes: each pit within ``tolerance``
    times ``b``'s separation of its counterpart (the pits of a brow's window, found below it,
    and those of the nose's window under them).

    Examples
    --------
    >>> same_eyes(EyePits((-1.0, 1.0), (1.0, 1.0), 1.0), EyePits((-1.1, 0.9), (1.0, 1.1), 1.0, below=True))
    True
    >>> same_eyes(EyePits((-1.0, 1.0), (1.0, 1.0), 1.0), EyePits((-1.0, 0.0), (1.0, 0.0), 1.0, below=True))
    False
    """
    sep = abs(b.left[0] - b.right[0])
    return bool(
        np.linalg.norm(np.subtract(a.right, b.right)) <= tolerance * sep
        and np.linalg.norm(np.subtract(a.left, b.left)) <= tolerance * sep
    )


#: The eye pits are searched in a window this many times as large as the measured one (around
#: the same nose tip), rendered at the resolution of the window compared.
EYE_SEARCH_SCALE = 2.0
#: An eye-placed window is tried only where it differs from the measured one: by this share in
#: size or height for width, or a centre this share of the half size away.
EYE_WINDOW_CHANGE = 0.1

_PITS: weakref.WeakKeyDictionary[DepthImage, tuple] = weakref.WeakKeyDictionary()


def pits_around(mesh_c, orient, framing: Framing, resolution: int, below: bool = False) -> EyePits | None:
    """The eye pits (:func:`eye_pits`) of the face around ``framing``'s nose tip, looked for
    in a window :data:`EYE_SEARCH_SCALE` times as large. With ``below``, where no pair lies
    above the nose candidate, a pair below it is looked for too (``EyePits.below``): a heavy
    brow or a forehead that protrudes more than the nose is taken for a nose tip, and its
    window shows the eyes under it."""
    big = render_depth(mesh_c, with_resolution(rescaled(framing, EYE_SEARCH_SCALE), resolution), orient)
    nose, width = framing.nose_xy, framing.face_width
    pits = eye_pits(big, nose, width)
    return eye_pits(big, nose, width, below=True) if pits is None and below else pits


def reference_pits(src: DepthImage) -> tuple | None:
    """The reference's eye pits in its window's normalised coordinates ``((u, v), (u, v))``
    (subject's right first), found as a target's are; kept as long as the image lives."""
    hit = _PITS.get(src)
    if hit is None:
        pits = pits_around(src.mesh_c, src.orientation, src.framing, src.resolution)
        uv = (
            None
            if pits is None
            else tuple(tuple(float(c) for c in src.framing.xy_to_uv(p)) for p in (pits.right, pits.left))
        )
        hit = _PITS[src] = (uv,)
    return hit[0]


def _differs(a: Framing, b: Framing) -> bool:
    shift = np.linalg.norm(np.subtract(a.center, b.center)) / b.half_size
    return bool(
        abs(a.half_size / b.half_size - 1.0) > EYE_WINDOW_CHANGE
        or abs(a.stretch / b.stretch - 1.0) > EYE_WINDOW_CHANGE
        or shift > EYE_WINDOW_CHANGE
    )


def eye_windows(candidates, pits, src: DepthImage) -> list[Framing]:
    """For each face window of ``candidates`` whose eye pits were found (``pits``, one per
    candidate: :func:`pits_around`, None where none), the window that puts them where the
    reference ``src`` has its own (:func:`facerig.method.depth.eye_window`), as wide as the
    geometric mean of that window and the measured one, when it differs from the measured one
    (:data:`EYE_WINDOW_CHANGE`): framing hypotheses for faces whose proportions the width at
    the nose does not tell (a snout, a muzzle)."""
    ref = reference_pits(src)
    if ref is None:
        return []
    out = []
    for fr, found in zip(candidates, pits, strict=True):
        if fr.method != "face" or found is None or found.below:
            continue
        window = eye_window(fr, (found.right, found.left), ref, src.framing.nose_uv)
        # the pits' width is that of a human's inner eye corners (the deepest points of its
        # sockets); a creature's or a cartoon's sockets are deepest farther out: between the
        # two estimates of the width
        w = rescaled(window, float(np.sqrt(fr.half_size / window.half_size)))
        if _differs(w, fr):
            out.append(w)
    return out


#: A framing hypothesis misses the eyes when the registration sends the reference's eye pits
#: farther than this (a fraction of the window's width, mean of the two) from the target's.
EYE_MISS_MAX = 0.25
#: The eye miss of a window whose eye pits lie below its nose candidate (``EyePits.below``): a
#: brow or a forehead is not a nose, however well its window registers.
EYE_BELOW_MISS = 1.0


def eye_miss(src: DepthImage, tgt: DepthImage, pairs: LandmarkPairs, pits: EyePits | None, smoothing: float = 1e-4):
    """How far (fraction of ``tgt``'s window width, mean of the two eyes) the 2D warp of
    ``pairs`` sends the reference's eye pits (:func:`reference_pits`) from the target's
    ``pits``; None when either has none, :data:`EYE_BELOW_MISS` when the target's lie below
    its nose candidate. A window around a snout's end or a muzzle's lips can register its
    relief as well as the face's window, but sends the eyes onto the snout."""
    ref = reference_pits(src)
    if ref is None or pits is None:
        return None
    if pits.below:
        return EYE_BELOW_MISS
    found = np.array([pits.right, pits.left])
    return float(np.mean(pit_misses(ref, tgt, pairs, found, smoothing)) / (2.0 * tgt.framing.half_size))


def pit_misses(source_uv, tgt: DepthImage, pairs: LandmarkPairs, found_xy, smoothing: float = 1e-4) -> np.ndarray:
    """How far (``tgt``'s depth-plane units) the 2D warp of ``pairs`` sends each of the
    reference's eye pits ``source_uv`` (normalised coordinates of its window) from the
    target's ``found_xy``, one per eye."""
    moved = tgt.framing.uv_to_xy(warp_2d(pairs.source_2d, pairs.target_2d, smoothing)(np.asarray(source_uv)))
    return np.linalg.norm(moved - np.asarray(found_xy), axis=1)


#: Two pits joined by a crease this concave (the least concavity between them over the weaker
#: pit's, :attr:`EyePits.crease`) are the two ends of one crease, a mouth line, rather than two
#: eyes (a bridge of the nose parts those: -0.1 to -3 on the faces measured; Homer's mouth
#: 0.9).
MOUTH_CREASE = 0.5


def is_crease(pits: EyePits | None) -> bool:
    """Whether ``pits`` are the two ends of one crease (:data:`MOUTH_CREASE`): a mouth line."""
    return pits is not None and pits.crease >= MOUTH_CREASE


#: The mouth line (:func:`mouth_line`): the radius of the Laplacian that finds it (a fraction of
#: the face width W), the half width of the band around the nose's column it is averaged over
#: and how far below the nose tip it is looked for (fractions of W: below the nostrils' crease,
#: above the chin's lower border).
MOUTH_RADIUS = 0.015
MOUTH_BAND = 0.08
MOUTH_BELOW_NOSE = (0.15, 0.7)
#: The mouth line is the highest crease at least this share as concave as the deepest.
MOUTH_STRENGTH = 0.5
#: Concavities are counted up to this quantile of the face's: a depth step (the chin over the
#: neck) is not a deeper crease than a closed mouth; an open mouth's slit counts more.
MOUTH_CAP = 0.95


def mouth_line(image: DepthImage, radius: float = MOUTH_RADIUS) -> float | None:
    """The height (normalised ``v`` of ``image``'s window) of the mouth line: a horizontal
    crease below the nose tip, across the nose's column.

    The Laplacian of the depth (``radius`` times the face width W,
    :func:`facerig.method.descriptors.laplacian_gaussian`; positive where the surface curves
    inwards) is averaged over each row of a band :data:`MOUTH_BAND` wide on each side of the
    nose tip's column, from 0.15 to 0.7 W below the nose (:data:`MOUTH_BELOW_NOSE`: below the
    nostrils' crease). The creases are the rows where that profile peaks; the mouth line is
    the highest one at least half as deep as the deepest (:data:`MOUTH_STRENGTH`): the crease
    between the lower lip and the chin, which can be deeper than a closed mouth's, lies below
    it. An open mouth (a hole of the face) counts as deeper than any crease, and the
    Laplacian is capped at its 95th percentile on the face (:data:`MOUTH_CAP`), so that the
    step where a chin overhangs the neck is not taken for one. A creature's heavy lower lip
    or long jaw leave the mouth line where it is, while they move the chin and the bottom of
    the face. None when no crease is found.
    """
    fr = image.framing
    scale = image.face_scale_px
    lap = shape_image(image, radius)  # the same Laplacian mouth_ends reads, made once
    n = image.resolution
    nose_rc = fr.uv_to_pixel(np.asarray(fr.nose_uv, dtype=np.float64))
    half = max(1, int(round(MOUTH_BAND * scale)))
    col = int(round(nose_rc[1]))
    cols = slice(max(0, col - half), min(n, col + half + 1))
    rows_per_width = scale / fr.stretch
    start = int(np.ceil(nose_rc[0] + MOUTH_BELOW_NOSE[0] * rows_per_width))
    stop = min(n, int(np.floor(nose_rc[0] + MOUTH_BELOW_NOSE[1] * rows_per_width)) + 1)
    if start >= stop - 1:
        return None
    from scipy import ndimage

    filled = ndimage.binary_fill_holes(image.mask)
    cap = float(np.quantile(lap[image.mask], MOUTH_CAP))
    slit = max(float(lap[image.mask].max()), 2.0 * cap)
    values = np.where(image.mask, np.minimum(lap, cap), np.where(filled, slit, np.nan))
    band = values[start:stop, cols]
    if band.shape[0] < 3:
        return None
    full = np.isfinite(band).all(axis=1)
    profile = np.where(full, np.mean(np.where(full[:, None], band, 0.0), axis=1), -np.inf)
    # a crease is a local maximum of the concavity: the flank of the nose where the band
    # starts is not one
    peaks = np.nonzero((profile[1:-1] >= profile[:-2]) & (profile[1:-1] > profile[2:]))[0] + 1
    if not len(peaks) or profile[peaks].max() <= 0:
        return None
    # the highest of the deep ones: the crease between the lower lip and the chin can be
    # deeper than a closed mouth's, and lies below it
    k = int(peaks[profile[peaks] >= MOUTH_STRENGTH * profile[peaks].max()][0])
    return float(fr.pixel_to_uv(np.array([start + k, col], dtype=np.float64))[1])


#: The mouth's ends (:func:`mouth_ends`): the crease between the lips is followed from its
#: centre while it stays at least :data:`CORNER_KEEP` as concave as there (the Laplacian of
#: :data:`MOUTH_RADIUS`, capped at its :data:`MOUTH_CAP` quantile on the face, the slit of an
#: open mouth counting as the cap), across dips up to :data:`CORNER_GAP` long (a fraction of
#: W: the lip's own relief breaks a shallow crease), and no steeper than :data:`CORNER_SLOPE`
#: over :data:`CORNER_SLOPE_RUN` (fractions of W: it stops where the crease turns down into a
#: fold of the cheek or a crack).
CORNER_KEEP = 0.35
CORNER_GAP = 0.02
CORNER_SLOPE = 0.7
CORNER_SLOPE_RUN = 0.03
#: The crease is clear when its centre is at least this share of the cap: a face without a
#: mouth line there (a closed smiling mouth, a muzzle) has none to follow.
CORNER_CLEAR = 0.4
#: Each half of the crease is at least this long (a fraction of W), at most
#: :data:`CORNER_LONGEST`.
CORNER_SHORTEST = 0.08
CORNER_LONGEST = 0.6
#: ... and at least this share as long as the other: a mouth is about as long on each side of
#: its centre between the lips, and a crease much shorter on one side stopped short of the
#: corner there (at the rim of a coarse mesh's open mouth, where the slit shows its inside).
CORNER_BALANCE = 0.7


@dataclass(frozen=True)
class MouthEnds:
    """The two ends of the crease between the lips, canonical ``(x, y)`` (``right``: the
    subject's right, smaller x), how concave its centre is (``strength``: a share of the
    face's capped concavity, :data:`CORNER_CLEAR`) and the crease followed between them
    (``line``: canonical ``(x, y)`` of its pixels from the right end to the left one; empty:
    not known)."""

    right: tuple
    left: tuple
    strength: float
    line: tuple = ()

    def height_at(self, x: float) -> float:
        """The crease's height (canonical y) at ``x``; beyond an end, the end's (the line
        from ``right`` to ``left`` when it was not kept)."""
        line = np.asarray(self.line, dtype=np.float64).reshape(-1, 2)
        if len(line) < 2:
            line = np.array([self.right, self.left], dtype=np.float64)
        order = np.argsort(line[:, 0], kind="stable")
        return float(np.interp(x, line[order, 0], line[order, 1]))


def _follow(values: np.ndarray, start, step: int, floor: float, gap: int, run: int, slope: float, longest: int):
    """The pixels of a crease of ``values`` followed from ``start`` (row, col) one column at a
    time in the direction ``step`` (-1 or +1), to the last at least ``floor``: each step goes
    to the most concave of the three pixels beside the last, across at most ``gap`` weaker
    ones, and stops where the crease rises or falls more than ``slope`` rows a column over
    ``run`` columns."""
    r, c = int(start[0]), int(start[1])
    path, last, weak = [(r, c)], 0, 0
    n_rows, n_cols = values.shape
    while len(path) <= longest:
        c += step
        if not 0 <= c < n_cols:
            break
        rows = np.arange(max(0, r - 1), min(n_rows, r + 2))
        column = values[rows, c]
        k = int(np.argmax(column - 1e-9 * np.abs(rows - r)))  # ties: stay on the row
        if not np.isfinite(column[k]) or (len(path) >= run and abs(rows[k] - path[-run][0]) > slope * run):
            break
        weak = 0 if column[k] >= floor else weak + 1
        if weak > gap:
            break
        r = int(rows[k])
        path.append((r, c))
        if weak == 0:
            last = len(path) - 1
    return path[: last + 1]


def mouth_ends(image: DepthImage, upper_uv, lower_uv, radius: float = MOUTH_RADIUS) -> MouthEnds | None:
    """The two ends of the mouth line: the concave crease between the lips, found between the
    upper and the lower lip (``upper_uv``, ``lower_uv``: normalised coordinates of ``image``)
    and followed to each side.

    The crease's centre is the most concave point of the Laplacian of the depth (``radius``
    times the face width W, :func:`shape_image`) on the segment between the two lip points;
    from there the crease is followed column by column to each side (:func:`_follow`) while
    it stays at least :data:`CORNER_KEEP` as concave as at its centre, across short dips
    (:data:`CORNER_GAP`), and no steeper than :data:`CORNER_SLOPE`: a crease that turns down
    into a fold of the cheek or a crack at the corner of the mouth is left there. The
    Laplacian is capped at its :data:`MOUTH_CAP` quantile on the face and the slit of an open
    mouth (a hole inside the face, and its rim of :data:`~facerig.method.descriptors.LAPLACIAN_RIM`
    pixels where the Laplacian is not measured) counts as the cap, as in :func:`mouth_line`; a slit between
    the lip points is the crease's centre before any crease as concave. None when
    the crease is not clear (its centre less than :data:`CORNER_CLEAR` of the cap: a closed
    mouth without a crease, a muzzle), a half of it is shorter than :data:`CORNER_SHORTEST` W,
    or one half is less than :data:`CORNER_BALANCE` times as long as the other.
    """
    fr = image.framing
    scale = image.face_scale_px
    if not image.mask.any():
        return None
    lap = shape_image(image, radius)
    from scipy import ndimage

    cap = float(np.quantile(lap[image.mask], MOUTH_CAP))
    if cap <= 0:
        return None
    filled = ndimage.binary_fill_holes(image.mask)
    hole = filled & ~image.mask
    # the rim of the slit, where the Laplacian is not measured, is the slit: else a thin slit's
    # rim breaks the crease into pieces too short to follow
    hole = filled & ndimage.binary_dilation(hole, iterations=LAPLACIAN_RIM)
    values = np.where(hole, cap, np.where(image.mask, np.minimum(lap, cap), -np.inf))
    n = image.resolution
    a, b = (np.clip(np.rint(fr.uv_to_pixel(np.asarray(uv, dtype=np.float64))), 0, n - 1) for uv in (upper_uv, lower_uv))
    k = max(2, int(abs(b[0] - a[0])) + 1)
    rows = np.rint(np.linspace(a[0], b[0], k)).astype(np.int64)
    cols = np.rint(np.linspace(a[1], b[1], k)).astype(np.int64)
    # an open mouth's slit is the mouth line, before any crease as concave (the nose's base
    # between lip points carried too high)
    i = int(np.argmax(values[rows, cols] + cap * hole[rows, cols]))
    centre, peak = (int(rows[i]), int(cols[i])), float(values[rows[i], cols[i]])
    if not peak >= CORNER_CLEAR * cap:
        return None
    run = max(2, int(round(CORNER_SLOPE_RUN * scale)))
    gap = int(round(CORNER_GAP * scale))
    # the slope in canonical units: a row of a window taller than wide is taller than a column
    slope = CORNER_SLOPE / fr.stretch
    follow = dict(floor=CORNER_KEEP * peak, gap=gap, run=run, slope=slope, longest=int(CORNER_LONGEST * scale))
    halves = [_follow(values, centre, step, **follow) for step in (-1, 1)]
    if min(len(h) - 1 for h in halves) < CORNER_SHORTEST * scale:
        return None
    pixels = np.array(halves[0][::-1] + halves[1][1:], dtype=np.float64)
    line = fr.uv_to_xy(fr.pixel_to_uv(pixels))
    middle, right, left = line[len(halves[0]) - 1], line[0], line[-1]
    lengths = np.linalg.norm(right - middle), np.linalg.norm(left - middle)
    if min(lengths) < CORNER_BALANCE * max(lengths):
        return None
    kept = tuple((float(x), float(y)) for x, y in line)
    return MouthEnds(tuple(float(x) for x in right), tuple(float(x) for x in left), peak / cap, kept)


#: The eye's opening (:func:`eye_ends`): the crease between the lids is read in the depth's
#: second derivative across the rows (a horizontal crease: the lid margins and the corners
#: where they meet), smoothed over this share of the face width W ...
EYE_CREASE_RADIUS = 0.006
#: ... from its most concave point within this share of W of the eye pit (the inner corner's
#: hollow, :func:`own_pits`) ...
EYE_START_REACH = 0.05
#: ... which is at least this share of the cap (the face's concavity at its :data:`MOUTH_CAP`
#: quantile): an eye without a crease there (a creature's socket, a cartoon's eyeball) has no
#: opening to follow.
EYE_CLEAR = 1.0
#: The crease is followed (:func:`_follow`) while it stays at least this share of the cap, across
#: dips up to :data:`CORNER_GAP` of W, at most :data:`EYE_SLOPE` rows a column (the lid margins
#: curve from the inner corner) ...
EYE_KEEP = 0.35
EYE_SLOPE = 1.0
#: ... and ends at its last point at least this share as concave as the crease followed is (its
#: median): past the outer corner a faint crease of the skin can run on, far shallower than the
#: lids' margins ...
EYE_END = 0.5
#: ... and is at least :data:`EYE_SHORTEST` and at most :data:`EYE_LONGEST` of W long (a human
#: eye's opening is about a quarter of the face width).
EYE_SHORTEST = 0.12
EYE_LONGEST = 0.4


@dataclass(frozen=True)
class EyeEnds:
    """The two ends of an eye's opening, canonical ``(x, y)``: ``inner`` (the hollow of the
    inner corner, where the crease was started) and ``outer``; how concave the crease is at its
    start (``strength``: a share of the face's concavity at its :data:`MOUTH_CAP` quantile,
    :data:`EYE_CLEAR`) and the
    crease followed (``line``: canonical ``(x, y)`` of its pixels from the inner end to the
    outer one)."""

    inner: tuple
    outer: tuple
    strength: float
    line: tuple = ()


def row_creases(image: DepthImage, radius: float = EYE_CREASE_RADIUS) -> np.ndarray:
    """How concave ``image``'s depth is across its rows: minus its second derivative along the
    columns (a Gaussian of ``radius`` times the face width W, :func:`facerig.method.descriptors.
    masked_gaussian`), in units of W; positive on a horizontal crease, ``-inf`` off the face
    and on its border. Kept (read-only) as long as the image lives."""
    cache = _SHAPES.setdefault(image, {})
    key = ("rows", float(radius))
    out = cache.get(key)
    if out is None:
        from scipy import ndimage

        scale = image.face_scale_px
        second = masked_gaussian(image.depth, image.mask, radius * scale, order=(2, 0))
        inner = ndimage.binary_erosion(image.mask, iterations=3)
        out = np.where(inner, -second * scale, -np.inf)
        out.flags.writeable = False
        cache[key] = out
    return out


def eye_ends(image: DepthImage, pit_uv, outward: int) -> EyeEnds | None:
    """The two ends of the opening of the eye whose pit is at ``pit_uv`` (normalised
    coordinates of ``image``; ``outward``: -1 for the subject's right eye, whose outer corner
    has the smaller x, +1 for the left).

    The crease between the lids (:func:`row_creases`) is started at its most concave point
    within :data:`EYE_START_REACH` of W of the pit (the hollow of the inner corner: ``inner``)
    and followed column by column away from the nose (:func:`_follow`) while it stays at least
    :data:`EYE_KEEP` of the cap (the face's concavity at its :data:`MOUTH_CAP` quantile), at most
    :data:`EYE_SLOPE` rows a column: along a lid's margin to the outer corner, where the lids
    meet (``outer``: the last point followed at least :data:`EYE_END` as concave as the
    crease's median, for a shallower crease of the skin can run on from the corner). Towards
    the nose the crease runs on beside it, past the inner corner, and is not followed.

    None when the start is less concave than :data:`EYE_CLEAR` of the cap (no crease: a
    socket, an eyeball), or when the crease to its end is shorter than :data:`EYE_SHORTEST` or
    longer than :data:`EYE_LONGEST` of W (it ran on into a fold of the cheek or the brow).
    """
    if not image.mask.any():
        return None
    fr, scale, n = image.framing, image.face_scale_px, image.resolution
    values = row_creases(image)
    face = np.isfinite(values)
    if not face.any():
        return None
    cap = float(np.quantile(values[face], MOUTH_CAP))
    if cap <= 0:
        return None
    pit = fr.uv_to_pixel(np.asarray(pit_uv, dtype=np.float64))
    rows, cols = np.ogrid[:n, :n]
    near = (rows - pit[0]) ** 2 + (cols - pit[1]) ** 2 <= (EYE_START_REACH * scale) ** 2
    start = np.unravel_index(int(np.argmax(np.where(near, values, -np.inf))), values.shape)
    strength = float(values[start]) / cap
    if not strength >= EYE_CLEAR:
        return None
    follow = dict(
        floor=EYE_KEEP * cap,
        gap=int(round(CORNER_GAP * scale)),
        run=max(2, int(round(CORNER_SLOPE_RUN * scale))),
        slope=EYE_SLOPE / fr.stretch,
        longest=int(EYE_LONGEST * scale) + 1,
    )
    path = _follow(values, start, outward, **follow)
    crease = values[tuple(np.array(path).T)]
    path = path[: int(np.flatnonzero(crease >= EYE_END * np.median(crease))[-1]) + 1]
    if not EYE_SHORTEST * scale <= len(path) - 1 <= EYE_LONGEST * scale:
        return None
    line = fr.uv_to_xy(fr.pixel_to_uv(np.array(path, dtype=np.float64)))
    kept = tuple((float(x), float(y)) for x, y in line)
    return EyeEnds(kept[0], kept[-1], strength, kept)


def _kept(cache: weakref.WeakKeyDictionary, image: DepthImage, compute):
    """``compute(image)``, kept in ``cache`` as long as ``image`` lives (None too: a reference
    without the feature is asked again by every rig of a batch)."""
    hit = cache.get(image)
    if hit is None:
        hit = cache[image] = (compute(image),)
    return hit[0]


_MOUTHS: weakref.WeakKeyDictionary[DepthImage, tuple] = weakref.WeakKeyDictionary()


def reference_mouth_line(src: DepthImage) -> float | None:
    """The reference's mouth line (:func:`mouth_line`), kept as long as its image lives: the
    reference is the same for every target."""
    return _kept(_MOUTHS, src, mouth_line)


#: A lower face is long for its upper face (:func:`lower_face_window`) when its mouth line lies
#: this many times as far below the nose, for the window, as the reference's; a mouth line
#: found more than :data:`LOWER_FACE_MAX` times as low is taken for the chin's crease (a
#: cartoon's big closed lips), and the window is left as it is.
LOWER_FACE_RATIO = 1.3
LOWER_FACE_MAX = 2.0
#: The mouth lines' pair is a landmark of the 3D warp too.
MOUTH_ON_SURFACE = True


def lower_face_window(src: DepthImage, tgt: DepthImage, ratio: float = LOWER_FACE_RATIO):
    """The target seen in a window reaching lower, when its lower face is long for the rest.

    The window is placed by the nose and the face's width (:func:`facerig.method.depth.
    frame_candidates`): the step-0 frame landmarks make the reference's bottom edge, below its
    chin, the target's. A creature's long jaw or heavy lower lip then reaches below the window,
    the warp squeezes the reference's lower face into the part shown, and its basins match the
    wrong ones (the chin on the lower lip, the mouth corners on the upper lip). The mouth line
    (:func:`mouth_line`) tells: when the target's lies more than ``ratio`` times as far below
    the nose (a share of the window's height) as the reference's, the target is rendered again
    in a window whose bottom edge lies that many times as far below the nose
    (:func:`reaching_lower`; the top edge, the width and the nose stay). The frame's bottom
    landmarks go to the new bottom edge, its others stay where they were, and the two mouth
    lines' centres are matched as a landmark.

    Returns
    -------
    None, or ``(image, source_mouth, target_mouth)``
        The target rendered in the lower window, and the two mouth lines' centres (normalised
        coordinates of ``src`` and of the new window) to be matched as a landmark.
    """
    if tgt.mesh_c is None:
        return None
    ms, mt = reference_mouth_line(src), mouth_line(tgt)
    if ms is None or mt is None:
        return None
    below_s = src.framing.nose_uv[1] - ms
    below_t = tgt.framing.nose_uv[1] - mt
    if below_s <= 0 or not ratio * below_s < below_t <= LOWER_FACE_MAX * below_s:
        return None
    lower = reaching_lower(tgt.framing, below_t / below_s)
    image = render_depth(tgt.mesh_c, lower, tgt.orientation)
    mouth_xy = tgt.framing.uv_to_xy(np.array([tgt.framing.nose_uv[0], mt]))
    return image, (float(src.framing.nose_uv[0]), float(ms)), tuple(float(c) for c in lower.xy_to_uv(mouth_xy))


def reaching_lower(framing: Framing, lower: float) -> Framing:
    """``framing`` with its bottom edge ``lower`` times as far below the nose tip (its top
    edge, width and the nose tip's place stay).

    Examples
    --------
    >>> fr = Framing((0.0, 0.0), 1.0, 5.0, 64, nose_uv=(0.5, 0.5))
    >>> w = reaching_lower(fr, 2.0)
    >>> w.center, w.stretch, w.nose_uv
    ((0.0, -0.5), 1.5, (0.5, 0.6666666666666666))
    """
    nose = framing.nose_xy
    top = framing.center[1] + framing.half_size * framing.stretch
    bottom = nose[1] - lower * (nose[1] - (framing.center[1] - framing.half_size * framing.stretch))
    fr = replace(
        framing,
        center=(float(framing.center[0]), float(0.5 * (top + bottom))),
        stretch=float((top - bottom) / (2.0 * framing.half_size)),
    )
    return replace(fr, nose_uv=tuple(float(c) for c in fr.xy_to_uv(nose)))


#: The eye pits (:func:`eye_pit_pairs`) are taken only when the registration sends the
#: reference's within this share of the window's width of the target's (farther, the two pairs
#: of pits are not the same features: a creature's sockets, a cartoon's eyeballs) ...
EYE_PIT_REACH = 0.25
#: ... and a pit only where no landmark of the registration lies within this share of the
#: window's width of it: an eye the registration found landmarks on is carried by them.
EYE_PIT_SUPPORT = 0.1


def eye_pit_pairs(
    src: DepthImage,
    tgt: DepthImage,
    pairs: LandmarkPairs,
    smoothing: float = 1e-4,
    reach: float = EYE_PIT_REACH,
    support: float = EYE_PIT_SUPPORT,
):
    """The eye pits (:func:`eye_pits`, each face's found in its own window) that no landmark of
    ``pairs`` supports, as landmark pairs: ``(source_uv, target_uv)``, each ``(k, 2)`` (the
    subject's right first), or None.

    None when the target's window was placed by its eye pits (``Framing.width_from ==
    "eyes"``: they are matched already, and a creature's, the centres of its sockets, are not
    a human's inner eye corners), when either face has no pair of pits above its nose, when
    the target's are the two
    ends of one crease (:func:`is_crease`: a mouth line), when the warp of ``pairs`` sends
    either of the reference's farther than ``reach`` (of the window's width,
    :data:`EYE_PIT_REACH`) from the target's, or when each of the target's has a landmark on
    the surface within ``support`` of it (:data:`EYE_PIT_SUPPORT`).
    """
    if tgt.framing.width_from == "eyes":
        return None
    s_uv, t_uv = reference_own_pits(src), own_pits(tgt)
    if s_uv is None or t_uv is None:
        return None
    width = 2.0 * tgt.framing.half_size
    pits_xy = tgt.framing.uv_to_xy(t_uv)
    if pit_misses(s_uv, tgt, pairs, pits_xy, smoothing).max() > reach * width:
        return None
    landmarks = tgt.framing.uv_to_xy(pairs.target_2d[pairs.on_surface]).reshape(-1, 1, 2)
    nearest = np.linalg.norm(landmarks - pits_xy[None], axis=2).min(axis=0, initial=np.inf)
    bare = nearest > support * width
    if not bare.any():
        return None
    return s_uv[bare], t_uv[bare]


def own_pits(image: DepthImage) -> np.ndarray | None:
    """(2, 2) normalised coordinates of ``image``'s eye pits found in its own window
    (:func:`eye_pits`; the subject's right first), or None when it has no pair above its nose
    or the pair is the two ends of one crease (:func:`is_crease`)."""
    fr = image.framing
    pits = eye_pits(image, fr.nose_xy, fr.face_width)
    if pits is None or is_crease(pits):
        return None
    return fr.xy_to_uv(np.array([pits.right, pits.left]))


_OWN_PITS: weakref.WeakKeyDictionary[DepthImage, tuple] = weakref.WeakKeyDictionary()


def reference_own_pits(src: DepthImage) -> np.ndarray | None:
    """:func:`own_pits` of a reference's image, kept as long as the image lives (every weak
    rig of a batch asks for them)."""
    return _kept(_OWN_PITS, src, own_pits)


def with_pairs(pairs: LandmarkPairs, src: DepthImage, tgt: DepthImage, source_uv, target_uv) -> LandmarkPairs:
    """``pairs`` and the landmark pairs ``source_uv`` -> ``target_uv`` (normalised coordinates
    of ``src`` and ``tgt``), re-projected on both surfaces (step -1, as the frame's)."""
    s, t = np.asarray(source_uv, dtype=np.float64), np.asarray(target_uv, dtype=np.float64)
    return LandmarkPairs(
        np.concatenate([pairs.source_2d, s]),
        np.concatenate([pairs.target_2d, t]),
        np.concatenate([pairs.source_3d, src.surface_points(s)]),
        np.concatenate([pairs.target_3d, tgt.surface_points(t)]),
        np.concatenate([pairs.step, np.full(len(s), -1)]),
    )


#: The nose's base (:func:`nose_base`): the columns its profile is read in (the nose tip's and
#: this share of the face width W to each side), each averaged over a band of
#: :data:`NOSE_BASE_BAND` of W on each side of it ...
NOSE_BASE_SIDE = 0.1
NOSE_BASE_BAND = 0.02
#: ... from the nose tip's row down to :data:`NOSE_BASE_REACH` of W below it, and at most half
#: way to the mouth line (:func:`mouth_line`): the upper lip's own relief lies below.
NOSE_BASE_REACH = 0.3
#: The base is the first row where the depth has risen this share of the way from the tip's
#: row to the deepest of the profile: where the nose has come down onto the upper lip.
NOSE_BASE_RISE = 0.95
#: A column whose depth rises less than this (a share of W) shows no nose over the lip.
NOSE_BASE_MIN_RISE = 0.02


def nose_base(image: DepthImage) -> np.ndarray | None:
    """Where the nose comes down onto the upper lip, below its tip, in ``image``'s normalised
    coordinates: ``(3, 2)``, the subject's right side, the nose's column, the left side
    (:data:`NOSE_BASE_SIDE`); a row of NaN where a column shows no nose over the lip.

    In each column (a band :data:`NOSE_BASE_BAND` wide) the depth is read down from the nose
    tip's row to :data:`NOSE_BASE_REACH` of the face width W below it, and at most half way
    to the mouth line; the base is the first row where it has risen
    :data:`NOSE_BASE_RISE` of the way to its deepest, when it rises at least
    :data:`NOSE_BASE_MIN_RISE` of W. Under a big nose that overhangs the lip (a ball nose,
    a creature's) that is the depth step at its lower outline; under a small one, where its
    slope meets the lip. None when the nose's own column shows none.
    """
    fr = image.framing
    scale = image.face_scale_px
    n = image.resolution
    nose_rc = fr.uv_to_pixel(np.asarray(fr.nose_uv, dtype=np.float64))
    rows_per_width = scale / fr.stretch
    r0 = int(round(nose_rc[0]))
    stop = nose_rc[0] + NOSE_BASE_REACH * rows_per_width
    mouth = mouth_line(image)
    if mouth is not None:
        mouth_row = fr.uv_to_pixel(np.array([0.5, mouth]))[0]
        if mouth_row > nose_rc[0]:
            stop = min(stop, 0.5 * (nose_rc[0] + mouth_row))
    stop = min(n, int(np.floor(stop)) + 1)
    if r0 < 0 or stop - r0 < 3:
        return None
    # depth in units of W (the image's is in units of the window's width, 2 * WINDOW_HALF_SIZE W)
    depth = image.depth * (2.0 * WINDOW_HALF_SIZE)
    half = max(1, int(round(NOSE_BASE_BAND * scale)))
    out = np.full((3, 2), np.nan)
    for i, side in enumerate((-NOSE_BASE_SIDE, 0.0, NOSE_BASE_SIDE)):
        col = int(round(nose_rc[1] + side * scale))
        cols = slice(max(0, col - half), min(n, col + half + 1))
        band_mask = image.mask[r0:stop, cols]
        if band_mask.shape[1] == 0 or not band_mask.all():
            continue  # off the face (a hole, the outline): no reading
        profile = depth[r0:stop, cols].mean(axis=1)
        deepest = int(np.argmax(profile))
        rise = profile[deepest] - profile[0]
        if rise < NOSE_BASE_MIN_RISE:
            continue
        k = int(np.nonzero(profile[: deepest + 1] >= profile[0] + NOSE_BASE_RISE * rise)[0][0])
        out[i] = fr.pixel_to_uv(np.array([r0 + k, nose_rc[1] + side * scale], dtype=np.float64))
    return None if not np.isfinite(out[1]).all() else out


_NOSE_BASES: weakref.WeakKeyDictionary[DepthImage, tuple] = weakref.WeakKeyDictionary()


def reference_nose_base(src: DepthImage) -> np.ndarray | None:
    """:func:`nose_base` of a reference's image, kept as long as the image lives (as
    :func:`reference_own_pits`: every rig of a batch asks for it)."""
    return _kept(_NOSE_BASES, src, nose_base)


#: The nose's base (:func:`nose_base_pairs`) is matched as landmarks where the registration
#: carries the reference's nostrils farther than this share of the face width W (mean of
#: the two) below where the target's base puts them (the ogre's, from the cartoon: 0.074; an
#: ICT identity's, from the human: 0.031) ...
NOSE_BASE_MISS = 0.05
#: ... and the registration's landmarks whose reference point lies within this share of W of
#: a point of the reference's base and that the base's pairs contradict (their target farther
#: than :data:`NOSE_BASE_MISS` from where the base's nearest pair's shift puts it) are dropped.
NOSE_BASE_RADIUS = 0.1
#: ... and only on a long upper lip: the target's (:func:`upper_lip`) at least this many times
#: the reference's, the ratio at which a lower face is long for its upper face
#: (:data:`LOWER_FACE_RATIO`; the ogre's from the cartoon 1.61, its whole body's 1.70, an ICT
#: identity's from the ICT or the built-in references 0.72 to 1.21).
NOSE_BASE_LIP_RATIO = LOWER_FACE_RATIO


def upper_lip(image: DepthImage, reference: bool = False) -> float | None:
    """How far the mouth line (:func:`mouth_line`; a reference's kept,
    :func:`reference_mouth_line`) lies below the nose tip in ``image``, in face widths W;
    None when no mouth line is found."""
    mouth = reference_mouth_line(image) if reference else mouth_line(image)
    if mouth is None:
        return None
    return float((image.framing.nose_uv[1] - mouth) * image.framing.stretch * 2.0 * WINDOW_HALF_SIZE)


def nose_base_pairs(
    src: DepthImage, tgt: DepthImage, pairs: LandmarkPairs, points_uv, smoothing: float = 1e-4
) -> NoseBasePairs | None:
    """The nose's base (:func:`nose_base`) of both faces as landmark pairs, when the
    registration carries the reference's points ``points_uv`` (normalised, ``(k, 2)``: its
    nostrils, which lie at or just under its nose's base) below the target's base: a
    :class:`NoseBasePairs`, or None.

    A nose much bigger than the reference's (a ball nose) overhangs its upper lip: the
    registration matches the lip and the mouth (the mouth line, the lips' creases) and the
    nose's tip, and the reference's nostrils, between them, are carried onto the upper lip
    below the target's nose (the ogre's, a tenth of the face width). Each point is placed
    where it keeps its offset from the nearest point of the reference's base from the
    target's (``placed_uv``); the base is matched, and the points placed, only when the 2D
    warp of ``pairs`` carries them farther than :data:`NOSE_BASE_MISS` of W below those
    places (mean over the points: a face whose nostrils the registration leaves on the nose,
    or above its base, keeps them), and only when the target's upper lip (:func:`upper_lip`)
    is at least :data:`NOSE_BASE_LIP_RATIO` times as long as the reference's: on a face of
    the reference's proportions the side columns of the base cross the nostrils (an ICT
    identity's read their rims or their tops, 0.05 W apart on its two sides) and a nostril
    placed by them is no better than the warp's. None when either face shows no base or no
    mouth line.
    """
    s_lip, t_lip = upper_lip(src, reference=True), upper_lip(tgt)
    if s_lip is None or t_lip is None or not t_lip >= NOSE_BASE_LIP_RATIO * s_lip > 0:
        return None
    s_base, t_base = reference_nose_base(src), nose_base(tgt)
    points_uv = np.asarray(points_uv, dtype=np.float64).reshape(-1, 2)
    if s_base is None or t_base is None or not len(points_uv):
        return None
    both = np.isfinite(s_base).all(axis=1) & np.isfinite(t_base).all(axis=1)
    s_uv, t_uv = s_base[both], t_base[both]
    to_w = 2.0 * WINDOW_HALF_SIZE  # normalised window coordinates to face widths W
    ratio = [1.0, src.framing.stretch / tgt.framing.stretch]
    at = np.argmin(np.linalg.norm(points_uv[:, None] - s_uv[None], axis=2), axis=1)
    placed = t_uv[at] + (points_uv - s_uv[at]) * ratio
    carried = warp_2d(pairs.source_2d, pairs.target_2d, smoothing)(points_uv)
    below = (placed[:, 1] - carried[:, 1]) * tgt.framing.stretch * to_w
    if float(np.mean(below)) <= NOSE_BASE_MISS:
        return None
    gap = np.linalg.norm(pairs.source_2d[:, None] - s_uv[None], axis=2) * to_w
    nearest = np.argmin(gap, axis=1)
    expected = t_uv[nearest] + (pairs.source_2d - s_uv[nearest]) * ratio
    off = np.linalg.norm((pairs.target_2d - expected) * [1.0, tgt.framing.stretch], axis=1) * to_w
    drop = (gap.min(axis=1) <= NOSE_BASE_RADIUS) & (off > NOSE_BASE_MISS) & (pairs.step >= 0)
    return NoseBasePairs(s_uv, t_uv, drop, placed)


@dataclass(frozen=True, eq=False)
class NoseBasePairs:
    """The two faces' nose bases matched (:func:`nose_base_pairs`): the pairs' normalised
    points (``source_uv``, ``target_uv``, ``(k, 2)``), the registration's landmarks they
    contradict (``drop``, bool per pair) and where the points asked about go on the target
    (``placed_uv``, normalised, one per point)."""

    source_uv: np.ndarray
    target_uv: np.ndarray
    drop: np.ndarray
    placed_uv: np.ndarray
