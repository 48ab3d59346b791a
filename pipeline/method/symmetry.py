"""Left/right symmetry and the extra landmarks of the 3D warp (paper, §3: the feature points
carried by the RBF learnt from the landmark pairs).

Before the warp, the landmark pairs that contradict the two faces' left/right symmetry are
dropped (:func:`symmetric_landmarks`, about the reference's plane, :func:`reference_plane`);
a weak registration gets the eye pits as a landmark pair each (:func:`eye_pit_landmarks`), and
a nose base the registration misses is matched and places the nostrils
(:func:`nose_base_landmarks`). After the warp, a left/right pair of feature points that does
not mirror across the target's symmetry plane has its wrong twin pinned at the mirror image of
the other (:func:`symmetric_pins`, :func:`twin_to_move`, :func:`layout_residuals`), and the rig
warns about it (:func:`symmetry_warnings`).
"""

from __future__ import annotations

import logging
from typing import TYPE_CHECKING

import numpy as np

from facerig.confidence import Confidence, twin
from facerig.mesh import FaceMesh
from facerig.method.depth import DepthImage
from facerig.method.pose import Pose
from facerig.method.register import (
    LandmarkPairs,
    MirrorPlane,
    eye_pit_pairs,
    mirror_inconsistent,
    nose_base_pairs,
    twin_plane,
    with_pairs,
    without,
)
from facerig.method.transfer import snap_to_surface

if TYPE_CHECKING:
    from facerig.method.rig_transfer import TransferredRig
    from facerig.references.package import Reference

log = logging.getLogger(__name__)


#: Feature points on the reference's midline (on its symmetry plane).
MIDLINE_POINTS = ("nose_tip", "lip_upper", "lip_lower", "chin")
#: Drop the landmark pairs that contradict the faces' left/right symmetry before the warp
#: (:func:`symmetric_landmarks`).
PAIR_SYMMETRY = True


def reference_plane(reference: Reference) -> MirrorPlane | None:
    """The reference's symmetry plane, fitted to its left/right feature point twins
    (:func:`facerig.method.register.twin_plane`); ``None`` with fewer than three twins."""
    fp = reference.feature_points
    right = [n for n in fp if twin(n) in fp and n.endswith("_r")]
    if len(right) < 3:
        return None
    middle = np.array([fp[n] for n in MIDLINE_POINTS if n in fp]).reshape(-1, 3)
    return twin_plane(np.array([fp[n] for n in right]), np.array([fp[twin(n)] for n in right]), middle)


def symmetric_landmarks(pairs: LandmarkPairs, reference: Reference, src, tgt) -> tuple[LandmarkPairs, int]:
    """The landmark pairs less those that contradict the two faces' left/right symmetry
    (:func:`facerig.method.register.mirror_inconsistent`), and how many were dropped."""
    plane = reference_plane(reference) if PAIR_SYMMETRY else None
    if plane is None:
        return pairs, 0
    drop = mirror_inconsistent(pairs, plane, 2.0 * src.framing.half_size, 2.0 * tgt.framing.half_size)
    if drop.any():
        log.debug("symmetry: %d landmark pairs dropped (their mirror partners disagree)", int(drop.sum()))
    return without(pairs, drop), int(drop.sum())


#: A left/right pair of feature points is repaired when one lies farther than this (fraction of
#: the face window) from the mirror image of the other across the target's symmetry plane.
SYMMETRY_TOLERANCE = 0.10
#: Between this and :data:`SYMMETRY_TOLERANCE` a pair is repaired only when the confidence and
#: the layout (:func:`layout_residuals`) both say which twin is wrong: the confidence lower by
#: :data:`CONFIDENCE_MARGIN` and the layout residual :data:`LAYOUT_RATIO` times larger.
SYMMETRY_AGREED_TOLERANCE = 0.05
CONFIDENCE_MARGIN = 0.1
LAYOUT_RATIO = 1.3
#: ... and only on a weak registration, of fewer landmarks on the surface than this: where the
#: landmarks are many (the ICT benchmark's rigs have 21 to 80) a pair 5 to 10 % off the mirror
#: is more often an asymmetric face or expression than a wrong point.
AGREED_BELOW_LANDMARKS = 20
#: On a weak registration the two faces' eye pits are a landmark pair each (:func:`eye_pit_pairs`).
EYE_PIT_LANDMARKS = True


def similarity_fit(a: np.ndarray, b: np.ndarray):
    """The similarity transform (rotation, uniform scale, translation; Umeyama) taking the
    points ``a`` closest to ``b``, as a function of points."""
    ma, mb = a.mean(axis=0), b.mean(axis=0)
    u, sv, vt = np.linalg.svd((b - mb).T @ (a - ma))
    d = np.diag([1.0, 1.0, np.sign(np.linalg.det(u @ vt))])
    rotation = u @ d @ vt
    scale = float((sv * np.diag(d)).sum() / max(((a - ma) ** 2).sum(), 1e-300))
    return lambda p: scale * (np.asarray(p, dtype=np.float64) - ma) @ rotation.T + mb


def layout_residuals(points: dict, reference_points: dict, names: tuple[str, ...]) -> np.ndarray:
    """How far each of ``names`` lies from where the other feature points put it: the
    reference's layout of feature points is fitted (:func:`similarity_fit`) to the target's
    without ``names``, and the distance of each of ``names`` from its fitted place returned
    (mesh units). Of two twins that do not mirror each other, the wrong one is usually the
    one the rest of the face disagrees with."""
    rest = [n for n in points if n not in names and n in reference_points]
    fit = similarity_fit(
        np.array([reference_points[n] for n in rest], dtype=np.float64),
        np.array([points[n] for n in rest], dtype=np.float64),
    )
    return np.array([np.linalg.norm(fit(reference_points[n]) - points[n]) for n in names])


def twin_to_move(
    pair: tuple[str, str],
    off: float,
    confidence: Confidence,
    residuals: np.ndarray | None,
    agreed_tolerance: float | None = SYMMETRY_AGREED_TOLERANCE,
) -> str | None:
    """Which of two twins ``off`` (of the window) from each other's mirror image is repaired,
    or ``None`` (see :data:`SYMMETRY_TOLERANCE` and ``agreed_tolerance``, ``None``: not used):
    the one the layout disagrees with (``residuals``, :func:`layout_residuals`), without it the
    less confident."""
    c = np.array([confidence.feature_points.get(n, 0.0) for n in pair])
    by_confidence = pair[int(np.argmin(c))] if abs(c[0] - c[1]) >= CONFIDENCE_MARGIN else None
    if residuals is None:
        return pair[0 if c[0] <= c[1] else 1] if off > SYMMETRY_TOLERANCE else None
    by_layout = pair[int(np.argmax(residuals))]
    if off > SYMMETRY_TOLERANCE:
        return by_layout
    clear = residuals.max() >= LAYOUT_RATIO * residuals.min()
    if agreed_tolerance is not None and off > agreed_tolerance and clear and by_layout == by_confidence:
        return by_layout
    return None


def symmetric_pins(
    rig: TransferredRig,
    confidence: Confidence,
    pose: Pose,
    target: FaceMesh,
    tgt,
    options,
    reference_points: dict | None = None,
    agreed_tolerance: float | None = None,
) -> dict:
    """Feature points to pin so that left/right twins mirror each other.

    A face is left/right symmetric about its symmetry plane (:attr:`Pose.symmetry`). When a
    point lies farther than :data:`SYMMETRY_TOLERANCE` of the window from the mirror image of
    its twin, the registration got one side wrong (an eye corner on the brow): the one the
    layout of the other feature points disagrees with (:func:`layout_residuals` against
    ``reference_points``, the reference's feature points; without them the less confident) is
    pinned at the mirror image of the other, snapped to the surface, and the warp is fitted
    again with it. From ``agreed_tolerance`` (:data:`SYMMETRY_AGREED_TOLERANCE` on a weak
    registration, :data:`AGREED_BELOW_LANDMARKS`; ``None``: not used) a pair is repaired when
    the layout and the confidence agree on the wrong twin (:func:`twin_to_move`). Points the
    user pinned are kept as given.
    """
    plane = pose.symmetry
    if plane is None:
        return {}
    width = 2.0 * tgt.framing.half_size
    fp = rig.feature_points
    wrong = {}
    for name in fp:
        other = twin(name)
        if other not in fp or name > other or (name in options.pin and other in options.pin):
            continue
        mirrored = plane.mirror(np.asarray(fp[other]))
        off = float(np.linalg.norm(mirrored - fp[name]) / width)
        log.debug("symmetry: %s is %.3f of the window from its twin's mirror image", name, off)
        if off <= min(SYMMETRY_TOLERANCE, agreed_tolerance or SYMMETRY_TOLERANCE):
            continue
        residuals = None if reference_points is None else layout_residuals(fp, reference_points, (name, other))
        move = twin_to_move((name, other), off, confidence, residuals, agreed_tolerance)
        if move is not None and move not in options.pin:
            keep = other if move == name else name
            wrong[move] = plane.mirror(np.asarray(fp[keep]))
    if not wrong:
        return {}
    names = [n for n in fp if n in wrong]
    snapped = snap_to_surface(target.restricted_to(options.depth_parts), np.array([wrong[n] for n in names]))
    return {n: tuple(float(x) for x in snapped[i]) for i, n in enumerate(names)}


def eye_pit_landmarks(pairs: LandmarkPairs, src: DepthImage, tgt: DepthImage, options) -> LandmarkPairs:
    """``pairs`` and, when :data:`EYE_PIT_LANDMARKS`, the two faces' eye pits as a landmark pair
    each (:func:`facerig.method.register.eye_pit_pairs`): a weak registration can leave an eye
    without a landmark, and the warp then carries the reference's eye where the reference has
    it, not where the target's is (the statue's right eye on its brow)."""
    found = eye_pit_pairs(src, tgt, pairs, options.warp_smoothing) if EYE_PIT_LANDMARKS else None
    if found is None:
        return pairs
    log.debug("eye pits: matched as landmarks")
    return with_pairs(pairs, src, tgt, *found)


#: Match the nose's base as landmarks where the registration misses it, and place the
#: reference's nostrils by it (:func:`nose_base_landmarks`).
NOSE_BASE_LANDMARKS = True
#: The feature points placed by the nose's base: each keeps its offset from the nearest point
#: of the base (the reference's offset, in the window's normalised coordinates) ...
NOSE_BASE_POINTS = ("nostril_r", "nostril_l")
#: ... and those placed by the nose's tip (the window's nose candidate, the most protruding
#: point), from which each keeps the reference's offset.
NOSE_TIP_POINTS = ("nose_tip",)


def nose_base_landmarks(
    pairs: LandmarkPairs, src: DepthImage, tgt: DepthImage, reference: Reference, face: FaceMesh, options
) -> tuple[LandmarkPairs, dict]:
    """``pairs`` and, when :data:`NOSE_BASE_LANDMARKS` and the registration misses it, the two
    faces' nose bases as landmark pairs, less the landmarks they contradict
    (:func:`facerig.method.register.nose_base_pairs`); and the places of the nostrils
    (:data:`NOSE_BASE_POINTS`) by the target's base and of the nose tip
    (:data:`NOSE_TIP_POINTS`) by its nose candidate, as pins (name to mesh point; empty when
    the base is not matched).

    A ball nose that overhangs a long upper lip had the reference's nostrils carried onto the
    lip, about a tenth of the face width below the nose (the ogre's): the warp stretches the
    reference's short upper lip over the target's long one, and the nostrils, just under the
    reference's nose, follow the lip; the reference's small nose, refined onto the big one,
    left its tip on the hidden side of the ball. Placed by the base, each nostril keeps the
    reference's offset from the nearest point of its own base, and the tip its offset from the
    reference's nose candidate; pinned points (``options.pin``) stay.
    """
    names = [n for n in NOSE_BASE_POINTS if n in reference.feature_points]
    if not NOSE_BASE_LANDMARKS or len(names) != len(NOSE_BASE_POINTS):
        return pairs, {}
    fp_uv = src.uv_of(np.array([reference.feature_points[n] for n in names]))
    found = nose_base_pairs(src, tgt, pairs, fp_uv, options.warp_smoothing)
    if found is None:
        return pairs, {}
    log.debug("nose base: matched as landmarks, %d contradicting landmarks dropped", int(found.drop.sum()))
    anchored = with_pairs(without(pairs, found.drop), src, tgt, found.source_uv, found.target_uv)
    place = dict(zip(names, found.placed_uv, strict=True))
    for name in NOSE_TIP_POINTS:
        if name in reference.feature_points:
            offset = src.uv_of(reference.feature_points[name])[0] - np.asarray(src.framing.nose_uv, dtype=np.float64)
            ratio = [1.0, src.framing.stretch / tgt.framing.stretch]
            place[name] = np.asarray(tgt.framing.nose_uv, dtype=np.float64) + offset * ratio
    place = {n: uv for n, uv in place.items() if n not in options.pin}
    if not place:
        return anchored, {}
    names = list(place)
    points = tgt.surface_points(np.array([place[n] for n in names]))
    placed = snap_to_surface(face.restricted_to(options.depth_parts), points)
    return anchored, {n: tuple(float(x) for x in placed[i]) for i, n in enumerate(names)}


def symmetry_warnings(pins: dict) -> tuple[str, ...]:
    """The warning that names the feature points :func:`symmetric_pins` placed: the
    registration had them elsewhere, so the rig deserves a look there."""
    if not pins:
        return ()
    return (f"placed by left/right symmetry (the registration had them off the mirror): {', '.join(pins)}",)
