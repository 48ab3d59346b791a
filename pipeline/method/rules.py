"""Step 6c — rules: corrections of the feature points the registration's warp carried.

After the registration, rules correct what the warp carried where the target's surface says
it landed wrong: the mouth corners onto the mouth line (:func:`corners_on_mouth_line`), the
eye corners onto the eye opening (:func:`eyes_on_opening`), the jaw points onto the outline
and off the face's front (:func:`jaw_on_outline`, :func:`jaw_off_front`), the nose tip onto
the depth peak (:func:`nose_tip_on_peak`), the inner brows onto their crest and the outer
ones off the forehead's front (:func:`brows_on_crest`, :func:`brows_off_front`), and the chin
off its underside (:func:`chin_on_front`). Each takes the carried rig
(:class:`facerig.method.rig_transfer.TransferredRig`) and returns it with the points it moved.
"""

from __future__ import annotations

import logging
from typing import TYPE_CHECKING

import numpy as np
from scipy import ndimage

from facerig.mesh import FaceMesh
from facerig.method.depth import DepthImage, front_sign
from facerig.method.register import eye_ends, mouth_ends, own_pits
from facerig.method.transfer import closest_points_few, snap_to_surface

if TYPE_CHECKING:  # annotations only: the rig imports the rules, never the other way
    from facerig.method.rig_transfer import TransferredRig
    from facerig.references.package import Reference

log = logging.getLogger(__name__)

#: The feature points at the two ends of the mouth line (subject's right first), and the lip
#: points between which its crease is looked for (:func:`corners_on_mouth_line`).
MOUTH_CORNERS = ("mouth_corner_r", "mouth_corner_l")
MOUTH_LIPS = ("lip_upper", "lip_lower")
#: Slide the mouth corners onto the ends of the target's mouth line after the refinement.
CORNERS_ON_MOUTH_LINE = True
#: ... when the end lies within this share of the face width W of the corner carried there.
CORNER_REACH = 0.2
#: On a registration of many landmarks (not weak) a corner slides as far as the evidence that
#: it was carried wrong: how far it lies above or below the mouth line at its x (off the
#: crease: on a lip or the cheek) and how far the line's end lies farther out from the mouth's
#: middle than it (a wide mouth's corner carried inside it), each a share of W. Each gives a
#: weight rising smoothly from 0 to 1 over :data:`CORNER_RAMP` times its value on each side of
#: it (:func:`corner_slide_weight`); the corner moves that share of the way to the end.
CORNER_OFF_LINE = 0.03
CORNER_OUTWARD = 0.035
CORNER_RAMP = 0.5
#: The corner slid to a mouth line's end sits on the surface there, seen with the gaps narrower
#: than twice this share of W closed over (:func:`closed_depth`: an open mouth's slit) ...
CORNER_SLIT = 0.02
#: ... raised towards the depth it was carried at by at most this share of W, then snapped
#: onto the surface (a corner carried on the lips' front comes down onto the lips' rim by the
#: end, not back along the lip).
CORNER_LIFT = 0.03


def corner_slide_weight(off_line: float, outward: float) -> float:
    """How far (0 to 1) a well-registered rig's mouth corner moves to its mouth line's end, from
    how far it was carried off the line (``off_line``) and how far the end lies farther out
    (``outward``), shares of W: the larger of two smooth steps, each from
    ``(1 - CORNER_RAMP)`` to ``(1 + CORNER_RAMP)`` times its threshold
    (:data:`CORNER_OFF_LINE`, :data:`CORNER_OUTWARD`). No jump: a corner near a threshold
    moves part of the way, and a re-meshing that moves the evidence a little moves the corner a
    little.

    Examples
    --------
    >>> corner_slide_weight(0.0, 0.0), corner_slide_weight(CORNER_OFF_LINE, 0.0), corner_slide_weight(0.0, 1.0)
    (0.0, 0.5, 1.0)
    """

    def step(value: float, threshold: float) -> float:
        lo, hi = (1.0 - CORNER_RAMP) * threshold, (1.0 + CORNER_RAMP) * threshold
        u = min(max((value - lo) / (hi - lo), 0.0), 1.0)
        return u * u * (3.0 - 2.0 * u)

    return max(step(off_line, CORNER_OFF_LINE), step(outward, CORNER_OUTWARD))


def closed_depth(image: DepthImage, xy, radius: float) -> float:
    """The canonical depth (z, larger nearer the camera) of ``image``'s surface at canonical
    ``xy`` once every gap narrower than a disk of ``radius`` (canonical units) is closed over:
    the grey closing of the hit points' z (the largest z within ``radius`` of each pixel, then
    the smallest of those within ``radius``; background pixels do not count).

    On a surface without narrow gaps it is the surface's own depth (a concave crease wider
    than the disk is raised by little); at a pixel that sees through an open mouth's slit, the
    lips' depth beside it, not the mouth's inside. It changes continuously with ``xy``.

    Examples
    --------
    >>> from facerig.method.depth import Framing
    >>> from facerig.method.orient import orientation
    >>> z = np.zeros((9, 9)); z[:, 4] = -1.0  # a slit one pixel wide, seen through
    >>> points = np.stack(np.broadcast_arrays(0.0, 0.0, z), axis=-1)
    >>> image = DepthImage(z, np.ones((9, 9), bool), np.zeros((9, 9), np.int64), points,
    ...                    Framing((0.0, 0.0), 0.5, 1.0, 9), orientation())
    >>> closed_depth(image, (0.0, 0.0), 0.12), closed_depth(image, (0.0, 0.0), 0.0)
    (0.0, -1.0)
    """
    fr = image.framing
    n = image.resolution
    uv = fr.xy_to_uv(np.asarray(xy, dtype=np.float64))
    r = int(round(radius / fr.pixel_size))
    if r < 1:
        return float(image.surface_points(uv[None], canonical=True)[0, 2])
    rc = np.clip(np.rint(fr.uv_to_pixel(uv)).astype(np.int64), 0, n - 1)
    lo, hi = np.maximum(rc - 2 * r, 0), np.minimum(rc + 2 * r + 1, n)
    patch = (slice(lo[0], hi[0]), slice(lo[1], hi[1]))
    z = np.where(image.mask[patch], image.points[patch][..., 2], -np.inf)
    yy, xx = np.mgrid[-r : r + 1, -r : r + 1]
    disk = yy**2 + xx**2 <= r * r
    top = ndimage.grey_dilation(z, footprint=disk, mode="constant", cval=-np.inf)
    closed = ndimage.grey_erosion(np.where(np.isfinite(top), top, np.inf), footprint=disk, mode="constant", cval=np.inf)
    value = closed[rc[0] - lo[0], rc[1] - lo[1]]
    if not np.isfinite(value):  # no surface within reach: the nearest face pixel's
        return float(image.surface_points(uv[None], canonical=True)[0, 2])
    return float(value)


def corners_on_mouth_line(
    rig: TransferredRig, tgt: DepthImage, target: FaceMesh, reference: Reference, options, weak: bool = True
) -> TransferredRig:
    """The rig with its mouth corners on the two ends of the target's mouth line.

    The registration carries the mouth corners with the cheeks around them, and the warp of a
    few landmarks can leave them out on a cheek (a scan whose registration is weak) or inside
    big lips; the refinement pulls the surface, not the points, onto the target. The mouth
    line is a crease of the target's depth image between the lips: it is found between the
    carried ``lip_upper`` and ``lip_lower`` and followed to each end
    (:func:`facerig.method.register.mouth_ends`), and each corner moves to the end on its side
    when that lies within :data:`CORNER_REACH` of the face width from where it was carried:
    onto the surface at the end, the slit of an open mouth closed over (:func:`closed_depth`,
    :data:`CORNER_SLIT`: seen through the slit, the end is the mouth's inside) and at most
    :data:`CORNER_LIFT` of W nearer the camera when it was carried nearer, then snapped onto
    the target's surface. Where no crease is clear (a closed smiling mouth, a muzzle), or a
    corner was pinned, the corners stay; a joint that sat at its corner moves with it.

    ``weak``: the registration is weak (:func:`facerig.rig.rig_face`: fewer than
    :data:`facerig.method.symmetry.AGREED_BELOW_LANDMARKS` landmarks on the surface, as the left/right repair), and
    every corner within reach slides all the way. Otherwise a corner moves the share of the
    way to the end that :func:`corner_slide_weight` gives: all of it when it was carried off
    the mouth line, 0.045 W or more above or below the crease at its x
    (:meth:`facerig.method.register.MouthEnds.height_at`; a reference's lips carried onto a
    face of other proportions leave the corners on a lip), or carried onto the line but
    0.0525 W or more short of its end (a wide mouth's corner carried inside it); none when it
    was carried within 0.015 W of the line and the end lies less than 0.0175 W farther out,
    for the crease of a coarse mesh's open mouth is traced short at the slit's rim and its end
    would pull a right corner in along the line; part of it in between.
    """
    fp = rig.feature_points
    if not CORNERS_ON_MOUTH_LINE or any(n not in fp for n in (*MOUTH_CORNERS, *MOUTH_LIPS)):
        return rig
    upper, lower = (tgt.uv_of(fp[n])[0] for n in MOUTH_LIPS)
    ends = mouth_ends(tgt, upper, lower)
    if ends is None:
        return rig
    width = tgt.framing.face_width
    middle = 0.5 * (ends.right[0] + ends.left[0])
    surface = target.restricted_to(options.depth_parts)
    slid = {}
    for name, end in zip(MOUTH_CORNERS, (ends.right, ends.left), strict=True):
        carried = canonical_point(tgt, fp, name)
        if name in options.pin or np.linalg.norm(np.subtract(end, carried[:2])) > CORNER_REACH * width:
            continue
        off_line = abs(carried[1] - ends.height_at(carried[0])) / width
        outward = (abs(end[0] - middle) - abs(carried[0] - middle)) / width
        weight = 1.0 if weak else corner_slide_weight(off_line, outward)
        if weight <= 0.0:
            continue  # on the mouth line already, at or beyond its end: the trace may end short
        # on the surface at the end, the slit of an open mouth closed over (seen through it,
        # the end is the mouth's inside: the lips' skin beside it), a little nearer the camera
        # when it was carried so, then snapped
        depth = closed_depth(tgt, end, CORNER_SLIT * width)
        depth += min(max(carried[2] - depth, 0.0), CORNER_LIFT * width)
        at_end = tgt.orientation.to_canonical(
            snap_to_surface(surface, tgt.orientation.from_canonical(np.array([[end[0], end[1], depth]])))
        )[0]
        slid[name] = carried + weight * (at_end - carried)
    if not slid:
        return rig
    names = list(slid)
    moved = tgt.orientation.from_canonical(np.array([slid[n] for n in names]))
    snapped = snap_to_surface(surface, moved)
    log.debug("mouth corners slid to the mouth line's ends: %s", ", ".join(names))
    return rig.with_points(dict(zip(names, snapped, strict=True)), reference)


#: Each eye's feature points (subject's right first): its inner corner, its outer corner (placed
#: on the outer end of the eye's opening) and its upper lid (placed by the two corners), see
#: :func:`eyes_on_opening`.
EYE_POINTS = (("eye_inner_r", "eye_outer_r", "eyelid_upper_r"), ("eye_inner_l", "eye_outer_l", "eyelid_upper_l"))
#: Slide the outer eye corners onto the ends of the target's eye openings after the refinement
#: of a weak registration.
EYES_ON_OPENING = True
#: ... a corner carried farther than this share of the face width W from the crease followed
#: (on the lid or the fold above it, on the cheek); one carried onto the crease stays, wherever
#: along it, for past the corner a crease of the skin can carry the trace on ...
EYE_CORNER_OFF = 0.06
#: ... and within this share of W of it (farther, the end is another feature's). Nothing moves
#: where both carried corners lie below the crease followed, the inner one farther than
#: :data:`EYE_FOLD_INNER` from it and the outer one farther than :data:`EYE_CORNER_OFF`
#: (:func:`below_line`, :func:`fold_above`): the trace followed the fold above the
#: upper lid, not the opening the eye was carried onto (the built-in human onto a coarse narrow
#: ICT crop, seed 1 #18: its inner corner 0.065 W and its outer corner 0.09 W below the fold's
#: trace, the outer one 0.1 % of the diagonal from the true one, moved to the fold's end, 4.6 %).
#: A corner carried below the opening, its inner corner on it, still moves (the ogre-like head
#: of ``benchmarks/stylized.py``, seed 0), as does one carried above it (the statue's, seed 0
#: #22's).
EYE_CORNER_REACH = 0.15
#: The inner corner counts as below the fold when farther than this share of W from it (the
#: outer one: :data:`EYE_CORNER_OFF`): with the refinement's softer end, seed 1 #18's inner
#: corner lies 0.041 W below the fold's trace (0.065 W before), the ogre-like head's on its
#: opening 0.005 W (the other stylized heads of seed 0: above the trace).
EYE_FOLD_INNER = 0.03


def distance_to_line(point, line: np.ndarray) -> float:
    """The distance of the 2D ``point`` from the polyline ``line`` ((k, 2), k >= 1).

    Examples
    --------
    >>> distance_to_line((1.0, 1.0), np.array([[0.0, 0.0], [2.0, 0.0]]))
    1.0
    >>> distance_to_line((3.0, 0.0), np.array([[0.0, 0.0]]))
    3.0
    """
    p = np.asarray(point, dtype=np.float64)
    line = np.asarray(line, dtype=np.float64).reshape(-1, 2)
    a, b = line[:-1], line[1:]
    if len(a) == 0:
        return float(np.linalg.norm(p - line[0]))
    ab = b - a
    t = np.clip(np.einsum("ij,ij->i", p - a, ab) / np.maximum(np.einsum("ij,ij->i", ab, ab), 1e-300), 0.0, 1.0)
    return float(np.min(np.linalg.norm(a + t[:, None] * ab - p, axis=1)))


def below_line(point, line: np.ndarray) -> bool:
    """Whether the 2D ``point`` lies below the polyline ``line`` ((k, 2), k >= 1; +y up): below
    its height at the point's x, read off the line's segment spanning that x (its nearest end's
    height where none does).

    Examples
    --------
    >>> line = np.array([[0.0, 0.0], [2.0, 1.0]])
    >>> below_line((1.0, 0.2), line), below_line((1.0, 0.8), line), below_line((3.0, 0.9), line)
    (True, False, True)
    """
    x, y = (float(v) for v in point)
    line = np.asarray(line, dtype=np.float64).reshape(-1, 2)
    a, b = line[:-1], line[1:]
    across = (np.minimum(a[:, 0], b[:, 0]) <= x) & (x <= np.maximum(a[:, 0], b[:, 0])) & (a[:, 0] != b[:, 0])
    if across.any():
        k = int(np.flatnonzero(across)[0])
        height = a[k, 1] + (x - a[k, 0]) * (b[k, 1] - a[k, 1]) / (b[k, 0] - a[k, 0])
    else:
        height = line[int(np.argmin(np.abs(line[:, 0] - x))), 1]
    return bool(y < height)


def fold_above(corners: np.ndarray, line: np.ndarray, inner_off: float, outer_off: float) -> bool:
    """Whether both of an eye's carried ``corners`` ((2, 2): inner, outer; canonical xy) lie
    below the crease ``line`` followed, the inner farther than ``inner_off`` from it and the
    outer farther than ``outer_off``: the crease is then a fold above the eye the rig has, not
    its opening (:func:`eyes_on_opening`).

    Examples
    --------
    >>> line = np.array([[0.0, 0.0], [2.0, 0.0]])
    >>> fold_above(np.array([[0.0, -0.1], [2.0, -0.1]]), line, 0.025, 0.05)
    True
    >>> fold_above(np.array([[0.0, 0.0], [2.0, -0.1]]), line, 0.025, 0.05)  # the inner corner on it
    False
    >>> fold_above(np.array([[0.0, -0.04], [2.0, -0.1]]), line, 0.05, 0.05)  # the inner one too near
    False
    """
    limits = (inner_off, outer_off)
    return all(below_line(c, line) and distance_to_line(c, line) > d for c, d in zip(corners, limits, strict=True))


def eyes_on_opening(
    rig: TransferredRig, src: DepthImage, tgt: DepthImage, target: FaceMesh, reference: Reference, options
) -> TransferredRig:
    """The rig with each eye's outer corner on the end of the eye's opening in the target's
    depth image, and its upper lid placed by the corners.

    A weak registration (fewer than :data:`facerig.method.symmetry.AGREED_BELOW_LANDMARKS` landmarks on the surface)
    can leave an eye without a landmark, and the warp's smoothing carries the reference's eye
    corners where the reference has them (the statue's outer corner on the fold above its lid),
    which the refinement does not undo. Each eye's opening is the crease between its lids,
    started by the eye pit of the target's own window (:func:`facerig.method.register.own_pits`)
    and followed away from the nose to its outer end (:func:`facerig.method.register.eye_ends`).
    The outer corner moves to that end when it was carried off the crease, farther than
    :data:`EYE_CORNER_OFF` of the face width from it (a corner on the crease stays: past the
    corner a shallower crease of the skin can carry the trace on), and within
    :data:`EYE_CORNER_REACH` of the end, unless both corners lie below the crease, that far
    from it (:func:`fold_above`: the trace followed the fold above the upper lid); the eye's
    upper lid then keeps its place relative to the two corners as the reference has it (the
    similarity of the image plane taking the reference's inner and outer corner to the
    target's). The inner corner stays: the crease runs on beside the nose past it. Nothing
    moves where the target's window was placed by its eye pits (a creature's sockets), where
    either pit or crease is not found, or for pinned points; a joint that sat at a moved point
    moves with it. The skin weights stay as the refinement carried them.
    """
    fp = rig.feature_points
    names = [n for eye in EYE_POINTS for n in eye]
    if not EYES_ON_OPENING or tgt.framing.width_from == "eyes" or any(n not in fp for n in names):
        return rig
    pits = own_pits(tgt)
    if pits is None:
        return rig
    width = tgt.framing.face_width
    moved = {}
    for (inner, outer, lid), pit, outward in zip(EYE_POINTS, pits, (-1, 1), strict=True):
        ends = eye_ends(tgt, pit, outward)
        if ends is None:
            continue
        at = tgt.orientation.to_canonical(np.array([fp[inner], fp[outer]], dtype=np.float64))[:, :2]
        off = distance_to_line(at[1], np.array(ends.line))
        reach = float(np.linalg.norm(np.subtract(ends.outer, at[1])))
        if outer in options.pin or off <= EYE_CORNER_OFF * width or reach > EYE_CORNER_REACH * width:
            continue
        if fold_above(at, np.array(ends.line), EYE_FOLD_INNER * width, EYE_CORNER_OFF * width):
            continue  # the trace is a fold above the lid: the eye was carried onto the opening below it
        moved[outer] = np.asarray(ends.outer, dtype=np.float64)
        if lid not in options.pin:
            own = src.orientation.to_canonical(np.array([reference.feature_points[n] for n in (inner, outer, lid)]))
            a, b, c = (complex(*p[:2]) for p in own)
            ti, to = complex(*at[0]), complex(*moved[outer])
            placed = ti + (c - a) * (to - ti) / (b - a)
            moved[lid] = np.array([placed.real, placed.imag])
    if not moved:
        return rig
    names = list(moved)
    uv = tgt.framing.xy_to_uv(np.array([moved[n] for n in names]))
    points = tgt.surface_points(uv)
    snapped = snap_to_surface(target.restricted_to(options.depth_parts), points)
    log.debug("eye points slid to the eyes' openings: %s", ", ".join(names))
    return rig.with_points(dict(zip(names, snapped, strict=True)), reference)


#: The jaw's feature points (subject's right first): Multi-PIE 68 points 4 and 12, on the
#: face's outline in a frontal view, at the lower jaw's contour (:func:`jaw_on_outline`).
JAW_POINTS = ("jaw_r", "jaw_l")
#: Take the jaw points to the target's outline at their height after the refinement, where the
#: reference's lie on its own outline.
JAW_ON_OUTLINE = True
#: ... the outline within this share of the face width W of the point carried there.
JAW_REACH = 0.07
#: A reference's jaw point lies on its outline when the outline point at its height is this
#: near it (a share of W): the built-in human's and cartoon's are the outline point itself,
#: the ICT faces' lie 0.06 W in front of it.
JAW_AT_OUTLINE = 0.01


def jaw_on_outline(
    rig: TransferredRig, src: DepthImage, tgt: DepthImage, reference: Reference, options
) -> TransferredRig:
    """The rig with its jaw points on the target's outline, where the reference has its own.

    The jaw points lie where the face turns edge-on to a frontal view, and there a point
    carried by the registration a little nearer the midline than the outline lies well in
    front of it: the side of the jaw runs nearly along the view, so that 1 % of the face width
    across the image is several per cent of it in depth (the built-in human's, on the outline
    of its own depth image, came 1-2 cm in front of the ICT faces' outline on their cheeks).
    Where the reference's jaw point is the outline point of its own face at its height
    (:func:`outline_at` within :data:`JAW_REACH` finds it within :data:`JAW_AT_OUTLINE` of W:
    the built-in human's and cartoon's), the target's moves on its surface, along the
    horizontal section of the imaged mesh through it, to the section's point farthest out
    from the midline (the nose tip's side) within :data:`JAW_REACH` of W: the outline at its
    height, or the crop's edge where a narrow crop ends on the jaw's side. A reference whose
    jaw points lie in front of its outline (the ICT faces' landmarks, 0.06 W in front of it
    on the jaw's steep side) keeps them where the registration carried them, as do pinned
    points; a joint that sat at its point moves with it.
    """
    fp = rig.feature_points
    names = [n for n in JAW_POINTS if n in fp and n in reference.feature_points and n not in options.pin]
    if not JAW_ON_OUTLINE or not names or tgt.mesh_c is None or src.mesh_c is None or "nose_tip" not in fp:
        return rig
    names = [n for n in names if reference_jaw_on_outline(src, reference, n)]
    reach = JAW_REACH * tgt.framing.face_width
    moved = {}
    for name in names:
        _, q = outline_beside(tgt, fp, name, reach)
        if q is not None:
            moved[name] = q
    return with_canonical_points(rig, tgt, moved, reference, "jaw points taken to the outline at their height")


def reference_jaw_on_outline(src: DepthImage, reference: Reference, name: str) -> bool:
    """Whether the reference's feature point ``name`` is the outline point of its face at its
    height (:func:`outline_at`, within :data:`JAW_AT_OUTLINE` of the face width W), on its
    depth image ``src``."""
    if "nose_tip" not in reference.feature_points:
        return False
    width = src.framing.face_width
    p, q = outline_beside(src, reference.feature_points, name, JAW_REACH * width)
    return q is not None and float(np.linalg.norm(q - p)) <= JAW_AT_OUTLINE * width


def outline_beside(image: DepthImage, feature_points: dict, name: str, reach: float):
    """``(p, q)``: the feature point ``name`` in ``image``'s canonical coordinates, and the
    outline point of the imaged mesh at its height on its side of the nose tip
    (:func:`outline_at` within ``reach``; None when there is none)."""
    p, side = canonical_beside(image, feature_points, name)
    return p, outline_at(image.mesh_c, p, side, reach)


def outline_at(mesh: FaceMesh, point: np.ndarray, side: float, reach: float) -> np.ndarray | None:
    """The point of ``mesh``'s horizontal section through ``point`` (canonical coordinates: +y
    up, the face looking down +z) within ``reach`` of it that lies farthest along ``side`` (the
    sign of x away from the midline): the outline of the frontal view at that height, on the
    surface. None when the section has no point within reach."""
    import trimesh

    near = np.linalg.norm(mesh.vertices - point, axis=1) <= 2.0 * reach
    triangles = mesh.triangles[near[mesh.triangles].any(axis=1)]
    if not len(triangles) or side == 0:
        return None
    lines = trimesh.intersections.mesh_plane(
        trimesh.Trimesh(mesh.vertices, triangles, process=False), [0.0, 1.0, 0.0], point
    ).reshape(-1, 3)
    lines = lines[np.linalg.norm(lines - point, axis=1) <= reach]
    if not len(lines):
        return None
    return lines[np.argmax(side * lines[:, 0])]


#: Slide a jaw point carried onto the front of the face out to the jaw's side
#: (:func:`jaw_off_front`).
JAW_OFF_FRONT = True
#: The surface at a jaw point carried onto the target is turned this many degrees less from
#: the view than the reference's at its own (:func:`surface_turn`): the point slides the whole
#: way out (first value) or not at all (second value), by degrees between.
JAW_FRONT_TURN = (35.0, 25.0)
#: ... out to the first point of its height's section turned within this many degrees of the
#: reference's ...
JAW_SIDE_TURN = 10.0
#: ... within this share of the face width W of the point carried there.
JAW_FRONT_REACH = 0.4
#: The surface's turn at a point is measured on the triangles within this share of W of it.
JAW_TURN_RADIUS = 0.02


def jaw_off_front(
    rig: TransferredRig, src: DepthImage, tgt: DepthImage, reference: Reference, options
) -> TransferredRig:
    """The rig with each jaw point carried onto the front of the face slid out to the jaw's side.

    A jaw point lies where the face turns towards edge-on to a frontal view (the built-in
    human's on its outline, turned 90 degrees from the view, the ICT faces' 85). The dense
    refinement can carry it well in front of there on a narrow, mask-like crop, whose edge
    leaves the jaw's side without data to hold it: onto the cheek, where the surface still
    faces the view (the built-in human onto a narrow ICT crop, turned 40 degrees, 12.8 % of the
    diagonal from the truth). Where the target's surface at the carried point is turned
    (:func:`surface_turn`) less than the reference's at its own jaw point by more than
    :data:`JAW_FRONT_TURN`, the point slides along the horizontal section of the imaged mesh
    through it, outwards, to the first point turned within :data:`JAW_SIDE_TURN` of the
    reference's (:func:`first_turned`, within :data:`JAW_FRONT_REACH` of W), by degrees between
    the two values of :data:`JAW_FRONT_TURN` (so that a re-meshing does not make it jump), then
    onto the surface. A point on a surface turned away from the view (inside the mouth) and
    pinned points stay; a joint that sat at its point moves with it.
    """
    if not JAW_OFF_FRONT:
        return rig
    turns = (JAW_FRONT_TURN, JAW_SIDE_TURN, JAW_FRONT_REACH)
    moved = slid_off_front(rig, src, tgt, reference, options, JAW_POINTS, *turns)
    return with_canonical_points(rig, tgt, moved, reference, "jaw points slid off the face's front")


def slid_off_front(
    rig: TransferredRig,
    src: DepthImage,
    tgt: DepthImage,
    reference: Reference,
    options,
    names: tuple[str, ...],
    front_turn: tuple[float, float],
    side_turn: float,
    reach: float,
) -> dict:
    """The points of ``names`` carried onto a surface turned less from the view than the
    reference's at its own by ``front_turn`` degrees (the whole way at the first value, none at
    the second), each slid out along the horizontal section through it to the first point
    turned within ``side_turn`` of the reference's (:func:`first_turned`, within ``reach`` of
    the face width W), as ``{name: canonical point}`` (see :func:`jaw_off_front`)."""
    fp = rig.feature_points
    names = [n for n in names if n in fp and n in reference.feature_points and n not in options.pin]
    if not names or tgt.mesh_c is None or src.mesh_c is None:
        return {}
    if "nose_tip" not in fp or "nose_tip" not in reference.feature_points:
        return {}
    full, none = front_turn
    width = tgt.framing.face_width
    # triangles wound inwards: the sign the depth images read their front by
    src_out, tgt_out = (front_sign(i.mesh_c, i.triangle[i.mask]) for i in (src, tgt))
    moved = {}
    for name in names:
        r, r_side = canonical_beside(src, reference.feature_points, name)
        p, side = canonical_beside(tgt, fp, name)
        if r_side == 0 or side == 0:
            continue
        # an outline point's triangles turn past edge-on as well: edge-on is as far as the view tells
        src_turn = surface_turn(src.mesh_c, r, r_side, JAW_TURN_RADIUS * src.framing.face_width, src_out)
        wanted = min(src_turn, 90.0)
        turn = surface_turn(tgt.mesh_c, p, side, JAW_TURN_RADIUS * width, tgt_out)
        if not (np.isfinite(wanted) and np.isfinite(turn)):  # no surface to read the turn from
            continue
        share = float(np.clip((wanted - turn - none) / (full - none), 0.0, 1.0))
        if share <= 0.0 or turn <= -90.0:  # not on the face's front (a surface turned away from the view)
            continue
        q = first_turned(tgt.mesh_c, p, side, wanted - side_turn, reach * width, tgt_out)
        if q is not None and share < 1.0:
            q = closest_points_few(tgt.mesh_c, p + share * (q - p))[0]
        if q is not None:
            moved[name] = q
    return moved


def with_canonical_points(
    rig: TransferredRig, image: DepthImage, moved: dict, reference: Reference, what: str
) -> TransferredRig:
    """``rig`` with the feature points of ``moved`` (name to a point in ``image``'s canonical
    coordinates) placed there, logged as ``what``; ``rig`` itself when none moved."""
    if not moved:
        return rig
    log.debug("%s: %s", what, ", ".join(moved))
    points = image.orientation.from_canonical(np.array(list(moved.values())))
    return rig.with_points(dict(zip(moved, points, strict=True)), reference)


def canonical_point(image: DepthImage, feature_points: dict, name: str) -> np.ndarray:
    """The feature point ``name`` of ``feature_points`` (the mesh's coordinates) in ``image``'s
    canonical coordinates: the twin of :func:`with_canonical_points`."""
    return image.orientation.to_canonical(np.asarray(feature_points[name], dtype=np.float64).reshape(1, 3))[0]


def canonical_beside(image: DepthImage, feature_points: dict, name: str) -> tuple[np.ndarray, float]:
    """The feature point ``name`` in ``image``'s canonical coordinates, and its side of the
    nose tip (the sign of x away from the midline; 0 on it)."""
    p = canonical_point(image, feature_points, name)
    return p, float(np.sign(p[0] - canonical_point(image, feature_points, "nose_tip")[0]))


def surface_turn(mesh: FaceMesh, point: np.ndarray, side: float, radius: float, outward: float = 1.0) -> float:
    """How far (degrees) ``mesh``'s surface at ``point`` (canonical coordinates) is turned
    from the view towards ``side`` in the horizontal plane: 0 facing the view, 90 edge-on with
    its normal pointing away from the midline. The area-weighted normal of the triangles with
    a corner within ``radius`` of the point (those of its nearest vertex where none is), times
    ``outward`` (:func:`facerig.method.depth.front_sign`: -1 for triangles wound inwards); NaN
    where those triangles have no area. No search tree is built for a scan's few points."""
    normal = surface_normal(mesh, point, radius, outward)
    return float("nan") if normal is None else float(turn_from_view(normal, side))


def surface_normal(mesh: FaceMesh, point: np.ndarray, radius: float, outward: float = 1.0) -> np.ndarray | None:
    """The area-weighted normal (not normalised) of ``mesh``'s triangles with a corner within
    ``radius`` of ``point`` (those of its nearest vertex where none is), times ``outward``;
    None where those triangles have no area."""
    distance = np.linalg.norm(mesh.vertices - np.asarray(point, dtype=np.float64), axis=1)
    near = distance <= radius
    if not near.any():
        near = distance <= distance.min()
    corners = mesh.vertices[mesh.triangles[near[mesh.triangles].any(axis=1)]]
    normal = outward * np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]).sum(axis=0)
    return normal if np.linalg.norm(normal) > 0 else None


def surface_tilt(mesh: FaceMesh, point: np.ndarray, radius: float, outward: float = 1.0) -> float:
    """How far (degrees) ``mesh``'s surface at ``point`` (canonical coordinates) is turned
    down from the view in the vertical plane: 0 facing the view, 90 facing straight down, as
    :func:`surface_turn` reads it (NaN where the triangles have no area)."""
    normal = surface_normal(mesh, point, radius, outward)
    return float("nan") if normal is None else float(np.degrees(np.arctan2(-normal[1], normal[2])))


def turn_from_view(normals: np.ndarray, side: float) -> np.ndarray:
    """Degrees each normal (``(..., 3)``, canonical coordinates) is turned from the view
    towards ``side`` in the horizontal plane: 0 facing it, 90 edge-on pointing away from the
    midline (``side``: the sign of x away from it)."""
    n = np.asarray(normals, dtype=np.float64)
    return np.degrees(np.arctan2(side * n[..., 0], n[..., 2]))


def first_turned(
    mesh: FaceMesh, point: np.ndarray, side: float, turn: float, reach: float, outward: float = 1.0
) -> np.ndarray | None:
    """The first point turned at least ``turn`` degrees from the view towards ``side`` (see
    :func:`surface_turn`) met walking from ``point`` (canonical coordinates) along ``mesh``'s
    horizontal section through it, outwards (``side``: the sign of x away from the midline).

    The walk follows the section's own segments, one triangle to the next, so that another
    surface at the same height (the neck behind the jaw, the inside of the mouth) is never
    taken. Where the section ends first (a crop's edge), its end; None when the walk leaves
    ``reach`` of ``point`` first or the section has no segment there. ``outward``: as for
    :func:`surface_turn`."""
    import trimesh
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components
    from scipy.spatial import cKDTree

    near = np.linalg.norm(mesh.vertices - point, axis=1) <= 2.0 * reach
    rows = np.flatnonzero(near[mesh.triangles].any(axis=1))
    if not len(rows) or side == 0:
        return None
    segments, faces = trimesh.intersections.mesh_plane(
        trimesh.Trimesh(mesh.vertices, mesh.triangles[rows], process=False),
        [0.0, 1.0, 0.0],
        point,
        return_faces=True,
    )
    if not len(segments):
        return None
    normals = outward * mesh.triangle_normals[rows[faces]]
    turned = turn_from_view(normals, side) >= turn
    # the segments' ends, the same point where two segments meet on a shared edge
    ends = segments.reshape(-1, 3)
    pairs = cKDTree(ends).query_pairs(1e-9 * max(reach, 1e-12), output_type="ndarray")
    graph = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(len(ends), len(ends)))
    node = connected_components(graph, directed=False)[1].reshape(-1, 2)
    at = {}
    for k, (a, b) in enumerate(node):
        at.setdefault(a, []).append(k)
        at.setdefault(b, []).append(k)
    # the walk starts on the segment nearest the point
    d = segments[:, 1] - segments[:, 0]
    along = np.einsum("ij,ij->i", point - segments[:, 0], d) / np.maximum(np.einsum("ij,ij->i", d, d), 1e-300)
    nearest = segments[:, 0] + np.clip(along, 0.0, 1.0)[:, None] * d
    k = int(np.argmin(np.linalg.norm(nearest - point, axis=1)))
    e = int(np.argmax(side * segments[k, :, 0]))  # the walk leaves the first segment by its outer end
    visited = {k}
    while True:
        here, joint = segments[k, e], node[k, e]
        if np.linalg.norm(here - point) > reach:
            return None
        following = [j for j in at[joint] if j not in visited]
        if not following:
            return here  # the section ends: the crop's edge
        k = following[0]
        visited.add(k)
        if turned[k]:
            return here
        e = 1 if node[k, 0] == joint else 0  # on along the segment, out by its other end


#: Take the nose tip to the target's most protruding point near it after the refinement
#: (:func:`nose_tip_on_peak`), where the reference's is its own.
NOSE_TIP_ON_PEAK = True
#: ... the most protruding point of the frontal depth image within this share of the face
#: width W (in the image plane) of the carried point. Chosen on seed 0 (the built-in human onto
#: its 12 face-only targets): the carried tips lie 0.004-0.07 W from the true ones in the image.
NOSE_PEAK_REACH = 0.1
#: ... when the carried point lies this share of W or more behind that point (the whole way;
#: none at the second value, a share of the way between, so that a re-meshing does not make
#: it jump). Chosen on seed 0: the two tips the refinement carried onto the nose's side lie
#: 0.09 and 0.14 W behind the peak, the other ten less than 0.02 W, where the peak is no nearer
#: the true tip than the carried point (the ICT tips lie up to 0.03 W above their peak; on the
#: MakeHuman head of ``benchmarks/stylized.py``, seed 0, moving such a tip to the peak cost 0.9 %
#: of the diagonal).
NOSE_OFF_TIP = (0.04, 0.02)
#: A reference's nose tip is its most protruding point when that point (within
#: :data:`NOSE_PEAK_REACH`) lies this near it (a share of W, or a pixel of its image where that
#: is more): the built-in human's is 0.002 W from it at 512^2; the cartoon's 0.016 W, the ICT
#: faces' 0.024 W.
NOSE_AT_PEAK = 0.005


def nose_tip_on_peak(
    rig: TransferredRig, src: DepthImage, tgt: DepthImage, reference: Reference, options
) -> TransferredRig:
    """The rig with a nose tip carried off the tip back on the target's most protruding point
    near it, where the reference's nose tip is its own most protruding point.

    The nose tip is the most protruding point of the nose (the built-in human's is placed
    there). The dense refinement can carry it off the tip onto the nose's side where the two
    noses' shapes differ (the built-in human onto narrow ICT crops: 0.1 W behind the tip, on
    the nose's side, 5-6 % of the diagonal from the true point). Where the reference's tip is the
    most protruding point of its own frontal depth image within :data:`NOSE_PEAK_REACH` of it
    (:func:`depth_peak`, within :data:`NOSE_AT_PEAK` of W or a pixel), and the carried point
    lies behind the most protruding point of the target's image within
    :data:`NOSE_PEAK_REACH` of it by :data:`NOSE_OFF_TIP`, it goes there (a share of the way
    between the two values, then onto the surface). A reference whose tip lies elsewhere keeps
    it where the registration carried it, as do pinned points and a carried point near its
    peak; a joint that sat at the point moves with it.
    """
    name = "nose_tip"
    if not NOSE_TIP_ON_PEAK or name not in rig.feature_points or name not in reference.feature_points:
        return rig
    if name in options.pin or not tgt.mask.any() or not src.mask.any():
        return rig
    r = canonical_point(src, reference.feature_points, name)
    own = depth_peak(src, r[:2], NOSE_PEAK_REACH * src.framing.face_width)
    at_peak = max(NOSE_AT_PEAK * src.framing.face_width, src.framing.pixel_size)
    if own is None or np.linalg.norm(own[:2] - r[:2]) > at_peak:
        return rig
    p = canonical_point(tgt, rig.feature_points, name)
    q = depth_peak(tgt, p[:2], NOSE_PEAK_REACH * tgt.framing.face_width)
    if q is None:
        return rig
    full, none = NOSE_OFF_TIP
    share = float(np.clip(((q[2] - p[2]) / tgt.framing.face_width - none) / (full - none), 0.0, 1.0))
    if share <= 0.0:
        return rig
    if share < 1.0:
        q = closest_points_few(tgt.mesh_c, p + share * (q - p))[0]
    return with_canonical_points(rig, tgt, {name: q}, reference, "nose tip taken to the most protruding point")


def depth_peak(image: DepthImage, xy, reach: float) -> np.ndarray | None:
    """The hit point (canonical coordinates) of ``image``'s pixel nearest the camera among
    those within ``reach`` of canonical ``xy`` in the image plane; None when none is."""
    near = image.mask & (np.linalg.norm(image.points[..., :2] - np.asarray(xy, dtype=np.float64), axis=-1) <= reach)
    if not near.any():
        return None
    z = np.where(near, image.points[..., 2], -np.inf)
    return image.points[np.unravel_index(int(np.argmax(z)), z.shape)].copy()


#: Put the inner brow points on the brow ridge's crest after the refinement
#: (:func:`brows_on_crest`), where the reference shows none at its own.
BROWS_ON_CREST = True
BROW_POINTS = ("brow_inner_r", "brow_inner_l")
#: The crest is looked for on the target's frontal depth profile through the carried point
#: (the image column at its x), from this share of the face width W below it to this share
#: above. Chosen on seed 0 (the built-in human onto its 12 face-only ICT targets): the carried
#: inner brows lie 0.02-0.08 W below the true ones, which lie on the crest.
BROW_CREST_REACH = (0.05, 0.1)
#: A crest (:func:`profile_crest`) is the profile's most forward point within reach, not at
#: either end of it, behind which the profile falls back by at least this share of W within
#: :data:`CREST_SPAN` on the side away from the face's middle (above a brow: the ICT targets'
#: fall 0.010-0.040 W; the built-in human's forehead, rising on above its inner brows, none) ...
CREST_FALL = 0.005
CREST_SPAN = 0.1
#: ... at the height of the vertex of a parabola fitted to the profile within this share of W
#: of that point (the brow ridge is broad: 0.003 W of depth over 0.08 W of height).
BROW_CREST_FIT = 0.04


def brows_on_crest(
    rig: TransferredRig, src: DepthImage, tgt: DepthImage, reference: Reference, options
) -> TransferredRig:
    """The rig with its inner brow points on the target's brow ridge, where the reference
    shows no ridge at its own.

    The inner ends of the brows lie on the brow ridge, the crest of the forehead's profile
    above the orbit (the ICT Face Model's landmarks: on its crest within 0.03 W). A reference
    whose forehead has no crest there (the built-in human's rises on, smooth, above its inner
    brows, which sit on the orbit's upper rim) gives the refinement nothing to hold the
    points' height by, and they are carried below the target's crest (0.04 W on average onto
    ICT faces). Where :func:`profile_crest` finds no crest on the reference's own depth image
    at its point and finds one on the target's near the carried point, the point moves up or
    down its image column, onto the surface at the crest's height. A reference whose points
    lie on a crest keeps them where the registration carried them, as do pinned points; a
    joint that sat at its point moves with it.
    """
    names = [n for n in BROW_POINTS if n in rig.feature_points and n in reference.feature_points]
    names = [n for n in names if n not in options.pin]
    if not BROWS_ON_CREST or not names or tgt.mesh_c is None or not tgt.mask.any():
        return rig
    crests = {}
    for name in names:
        r = canonical_point(src, reference.feature_points, name)
        if profile_crest(src, r, BROW_CREST_REACH, +1.0, BROW_CREST_FIT) is not None:
            continue
        p = canonical_point(tgt, rig.feature_points, name)
        crest = profile_crest(tgt, p, BROW_CREST_REACH, +1.0, BROW_CREST_FIT)
        if crest is not None:
            crests[name] = crest
    # both brows onto the surface in one call: each call measures every triangle (0.5 s at 1.5M)
    moved = dict(zip(crests, closest_points_few(tgt.mesh_c, np.array(list(crests.values()))))) if crests else {}
    return with_canonical_points(rig, tgt, moved, reference, "inner brows taken to the brow ridge")


#: Slide an outer brow point carried onto the forehead's front out to where the forehead
#: turns to the temple (:func:`brows_off_front`), as the jaw points (:func:`jaw_off_front`).
BROWS_OFF_FRONT = True
BROW_OUTER_POINTS = ("brow_outer_r", "brow_outer_l")
#: ... when the surface at the carried point is turned this many degrees less from the view
#: than the reference's at its own (the whole way; none at the second value) ...
BROW_FRONT_TURN = (20.0, 15.0)
#: ... out to the first point turned within this many degrees of the reference's, within
#: :data:`BROW_FRONT_REACH` of the face width W. Chosen on seed 0: the built-in human's outer
#: brows are turned 55 degrees from the view, the ICT targets' true ones 55-72, the ones it
#: carried onto #10, #14 and #22 60-72 but one carried onto the forehead's front (#22, 36
#: degrees, 5.2 % of the diagonal); the ICT references' own are turned 67, and the points they
#: carry onto whole head #5 (where they are right) 55-57, 10-12 degrees less.
BROW_SIDE_TURN = 0.0
BROW_FRONT_REACH = 0.15


def brows_off_front(
    rig: TransferredRig, src: DepthImage, tgt: DepthImage, reference: Reference, options
) -> TransferredRig:
    """The rig with each outer brow point carried onto the forehead's front slid out to the
    temple's turn.

    The outer end of a brow lies where the forehead turns towards the temple (the built-in
    human's turned 55 degrees from a frontal view, the ICT faces' 55-72). A registration that
    carries it a little towards the midline puts it well in front of its place, as for the
    jaw points: where the target's surface at the carried point is turned less than the
    reference's at its own by :data:`BROW_FRONT_TURN`, it slides along the horizontal section
    through it, outwards, to the first point turned within :data:`BROW_SIDE_TURN` of the
    reference's (within :data:`BROW_FRONT_REACH` of W; :func:`slid_off_front`), then onto the
    surface. Pinned points stay; a joint that sat at its point moves with it.
    """
    if not BROWS_OFF_FRONT:
        return rig
    turns = (BROW_FRONT_TURN, BROW_SIDE_TURN, BROW_FRONT_REACH)
    moved = slid_off_front(rig, src, tgt, reference, options, BROW_OUTER_POINTS, *turns)
    return with_canonical_points(rig, tgt, moved, reference, "outer brows slid off the forehead's front")


def depth_profile(image: DepthImage, x: float) -> tuple[np.ndarray, np.ndarray]:
    """``(y, z)``: the hit points of ``image``'s pixel column at canonical ``x``, by height
    (background pixels left out)."""
    col = int(np.rint(image.framing.uv_to_pixel(image.framing.xy_to_uv([x, 0.0]))[1]))
    if not 0 <= col < image.resolution:
        return np.empty(0), np.empty(0)
    hits = image.points[image.mask[:, col], col]
    order = np.argsort(hits[:, 1])
    return hits[order, 1], hits[order, 2]


def profile_crest(image: DepthImage, point: np.ndarray, reach, side: float, fit: float) -> np.ndarray | None:
    """The crest of ``image``'s depth profile through ``point`` (canonical coordinates): its
    most forward point from ``reach[0]`` below ``point`` to ``reach[1]`` above it (shares of the
    face width W), not at either end of that span, behind which the profile falls back by
    :data:`CREST_FALL` of W within :data:`CREST_SPAN` on ``side`` (+1 above, -1 below), at
    the height of the vertex of a parabola fitted within ``fit`` of W of it; as a point of the
    profile (canonical coordinates), or None where the profile has none."""
    width = image.framing.face_width
    y, z = depth_profile(image, point[0])
    below, above = reach
    span = np.flatnonzero((y >= point[1] - below * width) & (y <= point[1] + above * width))
    if len(span) < 3:
        return None
    k = span[int(np.argmax(z[span]))]
    if k in (span[0], span[-1]):  # still rising at an end of the span: no crest within reach
        return None
    beyond = (side * (y - y[k]) > 0) & (np.abs(y - y[k]) <= CREST_SPAN * width)
    if not beyond.any() or z[k] - z[beyond].min() < CREST_FALL * width:
        return None
    near = np.abs(y - y[k]) <= fit * width
    height = y[k]
    if near.sum() >= 3:
        a, b, _ = np.polyfit((y[near] - y[k]) / width, (z[near] - z[k]) / width, 2)
        if a < 0:
            height = y[k] + float(np.clip(-b / (2.0 * a), -fit, fit)) * width
    return np.array([point[0], height, float(np.interp(height, y, z))])


#: Take the chin up onto the chin's front after the refinement (:func:`chin_on_front`) when it
#: was carried under the chin.
CHIN_ON_FRONT = True
#: ... when the target's surface at the carried chin is turned down from the view this many
#: degrees more than the reference's at its own (the whole way; none at the second value, a
#: share of the way between, so that a re-meshing does not make it jump). Chosen on seed 0
#: (the built-in human onto its 12 face-only targets): the built-in human's chin is turned 48
#: degrees down, the ICT targets' true chins 50-57, the chin carried under a narrow crop's
#: chin (#14, 5.1 % of the diagonal) 87.
CHIN_UNDER_TURN = (30.0, 20.0)
#: ... up the target's depth profile through it (its image column) to the first point turned
#: down no more than this many degrees more than the reference's chin ...
CHIN_FRONT_TURN = 10.0
#: ... within this share of the face width W above the carried point.
CHIN_REACH = 0.1
#: The turn of a depth profile at a point is its slope between this share of W below and above.
CHIN_SLOPE_SPAN = 0.01


def chin_on_front(
    rig: TransferredRig, src: DepthImage, tgt: DepthImage, reference: Reference, options
) -> TransferredRig:
    """The rig with a chin carried under the target's chin moved up onto the chin's front.

    The chin point lies on the chin's front where it turns down towards the underside (the
    built-in human's turned 48 degrees down from a frontal view). Where a narrow crop goes on
    below the chin, the refinement can carry the point round the chin's lower edge onto its
    underside, seen edge-on from the front (the built-in human onto a narrow ICT crop: turned
    87 degrees down, 0.1 W behind the true chin). Where the target's surface at the carried
    chin (:func:`surface_tilt`) is turned down more than the reference's at its own by
    :data:`CHIN_UNDER_TURN`, the chin moves up the target's frontal depth profile through it
    to the first point turned down no more than :data:`CHIN_FRONT_TURN` more than the
    reference's chin, within :data:`CHIN_REACH` of W (a share of the way between the two values
    of :data:`CHIN_UNDER_TURN`), then onto the surface. A chin on the front, a pinned one and
    one with no such point in reach stay; a joint that sat at the point moves with it.
    """
    name = "chin"
    if not CHIN_ON_FRONT or name not in rig.feature_points or name not in reference.feature_points:
        return rig
    if name in options.pin or tgt.mesh_c is None or src.mesh_c is None or not tgt.mask.any():
        return rig
    src_out, tgt_out = (front_sign(i.mesh_c, i.triangle[i.mask]) for i in (src, tgt))
    width = tgt.framing.face_width
    r = canonical_point(src, reference.feature_points, name)
    wanted = surface_tilt(src.mesh_c, r, JAW_TURN_RADIUS * src.framing.face_width, src_out)
    p = canonical_point(tgt, rig.feature_points, name)
    tilt = surface_tilt(tgt.mesh_c, p, JAW_TURN_RADIUS * width, tgt_out)
    if not (np.isfinite(wanted) and np.isfinite(tilt)):
        return rig
    full, none = CHIN_UNDER_TURN
    share = float(np.clip((tilt - wanted - none) / (full - none), 0.0, 1.0))
    if share <= 0.0:
        return rig
    q = profile_tilted(tgt, p, wanted + CHIN_FRONT_TURN, CHIN_REACH * width)
    if q is None:
        return rig
    q = closest_points_few(tgt.mesh_c, p + share * (q - p))[0]
    return with_canonical_points(rig, tgt, {name: q}, reference, "chin taken up onto the chin's front")


def profile_tilted(image: DepthImage, point: np.ndarray, tilt: float, reach: float) -> np.ndarray | None:
    """The first point of ``image``'s depth profile through ``point`` (canonical coordinates;
    :func:`depth_profile`) met going up from its height whose slope (over
    :data:`CHIN_SLOPE_SPAN` of the face width each side) turns it down from the view by at most
    ``tilt`` degrees, within ``reach`` above it; None when there is none."""
    y, z = depth_profile(image, point[0])
    if len(y) < 2:
        return None
    h = CHIN_SLOPE_SPAN * image.framing.face_width
    up = np.flatnonzero((y >= point[1]) & (y <= point[1] + reach))
    if not len(up):
        return None
    slope = (np.interp(y[up] + h, y, z) - np.interp(y[up] - h, y, z)) / (2.0 * h)
    flat = np.flatnonzero(np.degrees(np.arctan(slope)) <= tilt)
    if not len(flat):
        return None
    k = up[flat[0]]
    return np.array([point[0], y[k], z[k]])
