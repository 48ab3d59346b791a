"""The whole method: rig a target face from a reference rig (paper, §2-3).

``rig_face`` runs the steps of :mod:`facerig.method` in order, one stage helper each, and
returns a :class:`~facerig.result.RigResult`. The numbers are the steps' own (each module's
docstring starts with its number):

1. load: done by the caller (:func:`facerig.method.load.load_mesh`);
2-3. orient and depth: depth images of both faces (:func:`reference_depth`,
   :func:`target_depth`: the target's framing hypotheses are told apart by a quick
   registration);
4-5. descriptors, watershed and register: the landmark pairs of the two images
   (:func:`facerig.method.register.register`);
6. transfer of the feature points and joints through the 3D RBF learnt from the pairs
   (:func:`fit_warp`, :func:`transfer_rig`);
7. dense registration of every target vertex on the reference (:func:`dense_registration`) and
   weight transfer (:func:`transfer_weights`); then what the method reports about itself
   (:func:`measure_quality`, :func:`quality_warnings`);
8. export: done by the caller (:func:`facerig.outputs.export.export_rig`).

The options are one :class:`~facerig.options.RigOptions`. Each step is a module of its own and
can be used alone.
"""

from __future__ import annotations

import logging
import time
from contextlib import contextmanager
from dataclasses import fields, replace

import numpy as np

from facerig import interrupts
from facerig.confidence import Confidence, check_confidence, feature_point_signals, pose_signals, rig_confidence
from facerig.errors import InputError
from facerig.mesh import FaceMesh
from facerig.method.depth import (
    DepthImage,
    bbox_framing,
    canonical_mesh,
    frame_candidates,
    render_depth,
    rescaled,
    with_resolution,
)
from facerig.method.facecheck import CONCAVE_LEVEL, FaceSignals, check_face
from facerig.method.headpose import head_pose, target_head
from facerig.method.hypotheses import (
    HYPOTHESIS_RESOLUTION,
    _quick_options,
    choose_hypothesis,
    framing_agreement,
    hypothesis_scores,
    reference_feature_uv,
)
from facerig.method.orient import Orientation, orientation, rotation_orientation
from facerig.method.pose import Pose
from facerig.method.proxy import PROXY_ABOVE
from facerig.method.register import (
    EYE_MISS_MAX,
    eye_miss,
    eye_windows,
    feature_point_agreement,
    is_crease,
    pits_around,
    register,
    registration_residual,
    same_eyes,
    shape_image,
)
from facerig.method.rig_transfer import fit_warp, refine_registration, refined_rig, refinement_start, transfer_rig
from facerig.method.rules import (
    brows_off_front,
    brows_on_crest,
    chin_on_front,
    corners_on_mouth_line,
    eyes_on_opening,
    jaw_off_front,
    jaw_on_outline,
    nose_tip_on_peak,
)
from facerig.method.shape_transfer import chosen_shapes, embed_shapes, shape_turn, transfer_reference_shapes
from facerig.method.symmetry import (
    AGREED_BELOW_LANDMARKS,
    SYMMETRY_AGREED_TOLERANCE,
    eye_pit_landmarks,
    nose_base_landmarks,
    symmetric_landmarks,
    symmetric_pins,
    symmetry_warnings,
)
from facerig.method.transfer import SurfaceHits
from facerig.method.weights import (
    dense_registration,
    embed_rows,
    free_scan_caches,
    refined_dense_registration,
    transfer_weights,
)
from facerig.options import RigOptions
from facerig.pluginmanager import get_registry
from facerig.references.cache import mesh_digest, reference_depth
from facerig.references.package import Reference
from facerig.result import FramingHypothesis, LandmarkPairs, Quality, RigResult

log = logging.getLogger(__name__)


def pose_reasons(pose: Pose) -> tuple[str, ...]:
    """What the pose search says against the pose kept: a distinct frame that scored better."""
    if pose.margin is None or pose.margin >= 0 or pose.alternative is None:
        return ()
    alt = rotation_orientation(pose.alternative)
    return (f"the face seems to look along {alt.facing} with {alt.up} up, not {pose.facing} with {pose.up} up",)


#: Windows tried around the chosen nose tip, as ``(scale, stretch, lower)`` of
#: :func:`facerig.method.depth.rescaled`, when the chosen window's width was set by the head's
#: silhouette (:func:`_proportions_unsure`): a creature's ears or snout make the measured face
#: width a poor guide; or when the chosen window registers no better than chance
#: (:data:`CHANCE_AGREEMENT`).
WINDOW_VARIANTS = ((0.75, 1.0, 1.0), (1.25, 1.0, 1.0))
#: A variant window is taken only when this many more of the feature points agree (a fraction:
#: 0.2 is 4 of 20) than in the measured window, and it scores better too
#: (:func:`hypothesis_scores`): on a human face the measured window is right and a variant's
#: agreement differs from it by a point or two either way.
VARIANT_GAIN = 0.2
#: A measured window whose feature-point agreement is below this registers no better than
#: chance (about half of a face's feature points are concave, half convex): its face width is
#: no guide either, and the narrower variants are registered too (the face front can be as
#: wide as a round head, never narrower than the features; the wider one took the ogre-like
#: creature of ``benchmarks/stylized.py`` seed 0 from 5.02 to 6.56 %). A wide round cartoon head whose eyes,
#: nose and mouth are small for it (the procedural cartoon 0-3 of ``benchmarks/pose.py``: 20
#: cm wide, 15 cm tall) has a face front as wide as the head: its window, 1.4 times too large
#: for the features, agreed 0.50 (its variant 0.75 times as wide 0.90). The human faces
#: measured agree 0.67 to 1.0 in their measured window.
CHANCE_AGREEMENT = 0.6


def _proportions_unsure(framing) -> bool:
    """Whether the measured face width is a poor guide to the window: it was set by the head's
    silhouette rather than the face front (ears wider than the face, a snout), see
    :attr:`facerig.method.depth.Framing.width_from`. A human face's window is not varied for
    it (only when it registers at chance, :func:`_window_unsure`)."""
    return framing.width_from == "silhouette"


def _window_unsure(framing, agreement) -> bool:
    """Whether the window variants are registered around ``framing``: its width was set by
    the silhouette (:func:`_proportions_unsure`), or it registered no better than chance
    (``agreement`` below :data:`CHANCE_AGREEMENT`; None: not scored)."""
    return _proportions_unsure(framing) or (agreement is not None and agreement < CHANCE_AGREEMENT)


def choose_variant(best: int, agreement, residual, n_measured: int) -> int:
    """The window to keep: the variant (hypotheses from ``n_measured`` on) of the best
    agreement when it is clearly better than the measured window ``best`` (see
    :data:`VARIANT_GAIN`), else ``best``."""
    if len(agreement) <= n_measured:
        return best
    scores = hypothesis_scores(agreement, residual)
    k = n_measured + int(np.argmax(np.asarray(agreement[n_measured:]) + 1e-6 * scores[n_measured:]))
    log.debug(
        "window variants: agreement %s against %.2f, score %s against %.3f",
        np.round(agreement[n_measured:], 2),
        agreement[best],
        np.round(scores[n_measured:], 3),
        scores[best],
    )
    if agreement[k] >= agreement[best] + VARIANT_GAIN - 1e-9 and scores[k] > scores[best]:
        return k
    return best


def choose_by_eyes(best: int, agreement, residual, misses, pits=None) -> int:
    """The window to keep when the eyes are known: ``best`` unless it sends the reference's
    eye pits farther than :data:`facerig.method.register.EYE_MISS_MAX` from the target's (a
    window around a snout's end or a muzzle's lips), then the best scoring
    (:func:`hypothesis_scores`) of the hypotheses that do not; ``best`` when none qualifies or
    its eyes are not known.

    When ``best``'s eye pits lie below its nose candidate (``pits``, one
    :class:`facerig.method.register.EyePits` or None a hypothesis: a brow or a forehead taken
    for a nose), only a window whose own pits are those eyes
    (:func:`facerig.method.register.same_eyes`) qualifies: the nose under them. A human nose
    whose window shows no pits above it but a pair below (the mouth) keeps its window unless
    another one has its eyes there."""
    if misses[best] is None or misses[best] <= EYE_MISS_MAX:
        return best
    near = [k for k, m in enumerate(misses) if m is not None and m <= EYE_MISS_MAX]
    if pits is not None and pits[best] is not None and pits[best].below:
        near = [k for k in near if pits[k] is not None and same_eyes(pits[k], pits[best])]
    if not near:
        return best
    scores = hypothesis_scores(agreement, residual)
    taken = max(near, key=lambda k: scores[k])
    log.debug("window %d misses the eyes (%.2f): taken %d", best, misses[best], taken)
    return taken


def target_depth(
    target: FaceMesh,
    reference: Reference,
    options: RigOptions,
    descriptors: dict,
    max_candidates: int = 3,
    orient: Orientation | None = None,
) -> tuple[DepthImage, tuple[FramingHypothesis, ...]]:
    """The target's depth image, framed by the nose-tip hypothesis that registers best.

    Each hypothesis of :func:`facerig.method.depth.frame_candidates` is registered against the
    reference at a low resolution with the first steps of the sequence, and scored twice:
    by how many of the reference's feature points land on surface of the same kind, concave
    or convex (:func:`facerig.method.register.feature_point_agreement`), and by how well the two
    depths agree once registered (:func:`facerig.method.register.registration_residual`).
    :func:`choose_hypothesis` keeps the best. Depth alone is not enough: lips or a snout that
    protrude more than the nose can register about as well, or better, around the mouth, but
    then the eyes land on a nose and the mouth corners on a chin; a window around lips under
    the nose (:func:`lips_taken_for_a_nose`) gives way to the nose's. No nose is looked for on
    a ridge (``ridges=False``: a cylindrical neck under the head, whose window shows little but
    background and registers with a low residual); the pose search keeps them (a whole body's
    limbs and torso are the surface it frames the views by). Returns the image and every
    hypothesis with its scores (none with ``"bbox"`` framing).
    """
    parts = options.depth_parts
    if orient is None:
        orient = orientation(*options.given_axes, target.up_axis)
    mesh_c = canonical_mesh(target, orient, parts)
    if options.framing == "bbox":
        return render_depth(mesh_c, bbox_framing(mesh_c, options.resolution), orient), ()
    candidates = frame_candidates(mesh_c, orient, options.resolution, max_candidates, uncapped=True, ridges=False)
    if len(candidates) > 1 or (candidates[0].method == "face" and _proportions_unsure(candidates[0])):
        residuals, agreements, misses, pits = _score_candidates(
            mesh_c, orient, candidates, reference, options, descriptors
        )
        best = choose_hypothesis(agreements, residuals)
        lips = lips_taken_for_a_nose(candidates, pits)
        if best in lips and agreements[lips[best]] >= agreements[best]:
            # the lips' window gives way to the nose's above it; the pair is a mouth, neither's eyes
            log.debug("window %d frames lips under the nose of window %d", best, lips[best])
            for k in (best, lips[best]):
                misses[k] = pits[k] = None
            best = lips[best]
        unsure = _window_unsure(candidates[best], agreements[best])
        # at chance alone only narrower windows: a face front measured as wide as a round
        # head can be too wide for the features, not too narrow
        narrower = not _proportions_unsure(candidates[best])
        variants = [rescaled(candidates[best], *v) for v in WINDOW_VARIANTS if unsure and not (narrower and v[0] >= 1)]
        more_res, more_agree, more_miss, more_pits = _score_candidates(
            mesh_c, orient, variants, reference, options, descriptors
        )
        best = choose_variant(best, agreements + more_agree, residuals + more_res, len(candidates))
        candidates, residuals, agreements = candidates + variants, residuals + more_res, agreements + more_agree
        misses, found = misses + more_miss, pits + more_pits
        if misses[best] is not None and misses[best] > EYE_MISS_MAX:
            # the window misses the eyes: windows placed by them compete too
            src = reference_depth(reference, HYPOTHESIS_RESOLUTION, options.framing)
            eyes = eye_windows(candidates[: len(pits)], pits, src)  # the measured windows' pits
            more_res, more_agree, more_miss, more_pits = _score_candidates(
                mesh_c, orient, eyes, reference, options, descriptors
            )
            candidates, residuals, agreements = candidates + eyes, residuals + more_res, agreements + more_agree
            best = choose_by_eyes(best, agreements, residuals, misses + more_miss, found + more_pits)
    else:
        residuals = agreements = [None]
        best = 0
    hypotheses = tuple(
        FramingHypothesis(
            center=tuple(float(c) for c in fr.center),
            half_size=float(fr.half_size),
            residual=residuals[i],
            feature_point_agreement=agreements[i],
            chosen=i == best,
        )
        for i, fr in enumerate(candidates)
    )
    return render_depth(mesh_c, with_resolution(candidates[best], options.resolution), orient), hypotheses


def _score_candidates(mesh_c, orient, candidates, reference, options: RigOptions, descriptors: dict):
    """The registration residual, feature-point agreement, eye miss
    (:func:`facerig.method.register.eye_miss`, None without eye pits) and eye pits
    (:func:`facerig.method.register.pits_around`, face windows only) of each framing
    candidate, at :data:`HYPOTHESIS_RESOLUTION` with the first :data:`HYPOTHESIS_STEPS` of the
    sequence."""
    src = reference_depth(reference, HYPOTHESIS_RESOLUTION, options.framing)
    fp_uv = reference_feature_uv(reference, src)
    quick = _quick_options(options)
    residuals, agreements, misses, found = [], [], [], []
    for fr in candidates:
        low = render_depth(mesh_c, with_resolution(fr, HYPOTHESIS_RESOLUTION), orient)
        pairs, _ = register(src, low, descriptors, quick)
        residuals.append(float(registration_residual(src, low, pairs)))
        agreements.append(framing_agreement(src, low, pairs, fp_uv, quick.smoothing))
        pits = pits_around(mesh_c, orient, fr, HYPOTHESIS_RESOLUTION, below=True) if fr.method == "face" else None
        misses.append(eye_miss(src, low, pairs, pits, quick.smoothing))
        found.append(pits)
    return residuals, agreements, misses, found


#: Pits at most this high above a nose candidate (a fraction of its face width W), when they
#: are the two ends of one crease, may be the corners of the mouth beside lips taken for a nose
#: (:func:`lips_taken_for_a_nose`); a face's eyes lie higher (0.17 W and more on the faces
#: measured, the built-in cartoon's 0.22 W), Homer's mouth corners 0.15 W above his lower lip.
MOUTH_RISE = 0.3


def lips_taken_for_a_nose(candidates, pits) -> dict:
    """The framing windows around lips taken for a nose, each with the window of the nose
    above them: ``{lips: nose}``.

    A window whose pits are found below its nose candidate is taken for a brow's
    (:func:`choose_by_eyes`); but when those pits are the two ends of one crease
    (:func:`facerig.method.register.is_crease`) and another window has the same pair
    (:func:`facerig.method.register.same_eyes`) beside its own nose candidate, at most
    :data:`MOUTH_RISE` above it, the pair is a mouth line and that other candidate its lips:
    a cartoon's eyes that bulge leave no pits above its nose, and the lips of its muzzle, which
    protrude more than the nose, see the corners of the mouth as "eyes" beside them."""
    out = {}
    for a, pa in enumerate(pits):
        if pa is None or not pa.below or not is_crease(pa):
            continue
        for b, pb in enumerate(pits):
            if b == a or pb is None or pb.below or not is_crease(pb) or not same_eyes(pb, pa):
                continue
            fr = candidates[b]
            rise = 0.5 * (pb.right[1] + pb.left[1]) - fr.nose_xy[1]
            if rise <= MOUTH_RISE * fr.face_width:
                out[b] = a
    return out


def measure_quality(
    pairs, per_step, src, tgt, hypotheses, hits: SurfaceHits, reference: Reference, face: FaceSignals | None = None
) -> Quality:
    """What the rig reports about itself (:class:`facerig.result.Quality`)."""
    diagonal = reference.mesh.diagonal
    return Quality(
        landmarks=len(pairs),
        landmarks_on_surface=int(pairs.on_surface.sum()),
        steps=tuple(per_step),
        reference_framing=src.framing.method,
        target_framing=tgt.framing.method,
        target_hypotheses=tuple(hypotheses),
        projection_median=float(np.median(hits.distance) / diagonal),
        projection_p95=float(np.percentile(hits.distance, 95) / diagonal),
        face=face,
    )


def measure_confidence(src, tgt, pairs, reference: Reference, rig, pose: Pose, options: RigOptions) -> Confidence:
    """The rig's :class:`facerig.confidence.Confidence` from the final registration."""
    names = list(reference.feature_points)
    signals = feature_point_signals(
        src,
        tgt,
        pairs,
        reference_feature_uv(reference, src),
        names,
        [rig.feature_points[n] for n in names],
        pose.symmetry,
        options.warp_smoothing,
    )
    return rig_confidence(signals, pose.confidence, pose_signals=pose_signals(pose))


def weak_registration(quality: Quality) -> tuple[str, ...]:
    if quality.landmarks_on_surface < MIN_SURFACE_LANDMARKS:
        return (f"only {quality.landmarks_on_surface} landmarks on the surface",)
    return ()


#: Fewer landmark pairs on the surface than this make a weak registration (a warning).
MIN_SURFACE_LANDMARKS = 12


def face_signals(pairs: LandmarkPairs, reference: Reference, options: RigOptions, src, tgt) -> FaceSignals:
    """The :class:`facerig.method.facecheck.FaceSignals` of a registration."""
    on = pairs.on_surface
    uv = pairs.target_2d[on]
    spread = 0.0
    if len(uv) >= 3:
        spread = float(np.linalg.svd(uv - uv.mean(0), compute_uv=False)[-1] / np.sqrt(len(uv)))
    agreement, residual = 0.0, float("inf")
    if len(pairs) >= 3:
        agreement = float(feature_point_agreement(src, tgt, pairs, reference_feature_uv(reference, src)))
        residual = float(registration_residual(src, tgt, pairs))
    shape = shape_image(tgt)
    concave = float(np.mean(shape[tgt.mask] > CONCAVE_LEVEL)) if tgt.mask.any() else 0.0
    return FaceSignals(tgt.framing.method, int(on.sum()), spread, agreement, concave, residual)


def quality_warnings(quality: Quality, framing: str) -> tuple[str, ...]:
    """What the user should hear about: a face front not found, a weak registration."""
    out = [
        f"{name}: the face front was not found; framed by the bounding box"
        for name, method in (("reference", quality.reference_framing), ("target", quality.target_framing))
        if method != framing
    ]
    if quality.landmarks_on_surface < MIN_SURFACE_LANDMARKS:
        out.append(f"only {quality.landmarks_on_surface} landmarks on the surface: the registration is weak")
    return tuple(out)


@contextmanager
def _timed(timings: dict, name: str):
    interrupts.check()  # a Ctrl-C a library swallowed stops the run here
    t0 = time.perf_counter()
    yield
    timings[name] = timings.get(name, 0.0) + time.perf_counter() - t0


def _merged(options: RigOptions | None, overrides: dict) -> RigOptions:
    unknown = sorted(set(overrides) - {f.name for f in fields(RigOptions)})
    if unknown:
        raise TypeError(f"rig_face() got unknown options: {', '.join(unknown)} (see facerig.RigOptions)")
    if options is None:
        return RigOptions(**overrides)
    if not isinstance(options, RigOptions):
        raise TypeError(f"options must be a facerig.RigOptions, not {type(options).__name__}")
    return replace(options, **overrides) if overrides else options


def rig_face(target: FaceMesh, reference: Reference, options: RigOptions | None = None, **overrides) -> RigResult:
    """Rig ``target`` by transferring the rig of ``reference``.

    Parameters
    ----------
    target : FaceMesh
        The face to rig, in its own coordinates and units (left unchanged).
    reference : Reference
        A rigged reference face.
    options : RigOptions, optional
        How to rig (default ``RigOptions()``: the method's defaults).
    **overrides
        Fields of :class:`~facerig.options.RigOptions` to change (``resolution=384``,
        ``sequence="gaussian:0.1,laplacian_gaussian:0.03"``, ``pin={...}``, ...), applied to
        ``options`` with :func:`dataclasses.replace`.

    Returns
    -------
    RigResult
        Its ``options`` are the options used, with the target's axes as resolved.

    Raises
    ------
    TypeError
        When ``target`` is not a FaceMesh or an override is not a field of RigOptions.
    InputError
        When an option is out of range, a pinned feature point is not one of the reference's,
        or the faces cannot be registered.
    """
    if not isinstance(target, FaceMesh):
        raise TypeError("target must be a FaceMesh (see facerig.load_mesh)")
    options = _merged(options, overrides)
    unknown = sorted(set(options.pin) - set(reference.feature_points))
    if unknown:
        raise InputError(f"pinned feature points {unknown} are not feature points of reference '{reference.name}'")
    missing = sorted(set(options.depth_parts) - set(target.part_names))
    if missing:
        raise InputError(
            f"the target has no part named {missing} (its parts: {', '.join(target.part_names)})", target.source
        )
    shapes = chosen_shapes(reference, options.shapes)
    registry = get_registry()
    descriptors = registry.descriptors()
    timings: dict = {}

    with _timed(timings, "depth_reference"):
        src = reference_depth(reference, options.resolution, options.framing)
    with _timed(timings, "locate"):
        digest = mesh_digest(target)
        head = target_head(target, options, digest)
        face = head.mesh(target)
    with _timed(timings, "pose"):
        pose = head_pose(target, head, face, reference, options, descriptors, digest)
    with _timed(timings, "depth_target"):
        tgt, hypotheses = target_depth(face, reference, options, descriptors, orient=pose.orientation)
        # the ray casting is done with: free the intersectors (a scan's BVH) before the transfer
        for mesh in (tgt.mesh_c, face):
            if mesh is not None:
                mesh.clear_cache("intersector")
    options = replace(options, facing=pose.facing, up=pose.up)
    with _timed(timings, "register"):
        pairs, per_step = register(src, tgt, descriptors, options.register_options)
        pairs, _ = symmetric_landmarks(pairs, reference, src, tgt)
        signals = face_signals(pairs, reference, options, src, tgt)
    if options.require_face:
        check_face(signals, target.source)
    with _timed(timings, "transfer_feature_points"):
        weak = int(pairs.on_surface.sum()) < AGREED_BELOW_LANDMARKS
        # the warp's landmarks: on a weak registration, the eye pits' pair too (the
        # confidence and the quality read the registration's own landmarks)
        anchored = eye_pit_landmarks(pairs, src, tgt, options) if weak else pairs
        anchored, nostrils = nose_base_landmarks(anchored, src, tgt, reference, face, options)
        # the nostrils placed by the nose's base are held as pins by the warp and the
        # refinement (the options returned keep the user's pins alone)
        placing = replace(options, pin={**nostrils, **options.pin}) if nostrils else options
        warp = fit_warp(anchored, reference, placing, src, tgt)
        rig = transfer_rig(warp, anchored, face, reference, placing, src, tgt)
        first = measure_confidence(src, tgt, pairs, reference, rig, pose, options)
        agreed = SYMMETRY_AGREED_TOLERANCE if weak else None
        pins = symmetric_pins(rig, first, pose, face, tgt, placing, reference.feature_points, agreed)
        if pins:
            mirrored = replace(placing, pin={**pins, **placing.pin})
            warp = fit_warp(anchored, reference, mirrored, src, tgt)
            rig = transfer_rig(warp, anchored, face, reference, mirrored, src, tgt)
    refinement = None
    if options.refine:
        with _timed(timings, "refine"):
            start = refinement_start(warp, anchored, reference, replace(placing, pin={**pins, **placing.pin}))
            refinement = refine_registration(start, anchored, face, reference, placing)
            rig = replace(rig, joint_positions=start.source_to_target(reference.joint_positions))
            rig = refined_rig(refinement, rig, face, reference, placing)
            rig = corners_on_mouth_line(rig, tgt, face, reference, placing, weak=weak)
            if weak:
                rig = eyes_on_opening(rig, src, tgt, face, reference, placing)
            rig = jaw_off_front(rig, src, tgt, reference, placing)
            rig = jaw_on_outline(rig, src, tgt, reference, placing)
            rig = nose_tip_on_peak(rig, src, tgt, reference, placing)
            rig = brows_on_crest(rig, src, tgt, reference, placing)
            rig = chin_on_front(rig, src, tgt, reference, placing)
            rig = brows_off_front(rig, src, tgt, reference, placing)
    with _timed(timings, "dense_registration"):
        inside = np.ones(target.n_vertices, bool) if head.is_whole else head.vertices(target)
        if refinement is None:
            hits, matched = dense_registration(warp, face, reference, options.projection), None
        else:
            hits, matched = refined_dense_registration(refinement, face, options.projection)
    with _timed(timings, "weights"):
        method = registry.weight_methods()[options.weight_method]
        weights = transfer_weights(hits, reference, method, options.max_influences, matched, face)
        weights = embed_rows(weights, inside)
    if face.n_triangles > PROXY_ABOVE:
        free_scan_caches(face)
    shape_timings = {}
    if shapes is not None:
        with _timed(timings, "shapes"):
            # the shapes use their own surface-aware correspondence, not the refined one: the
            # refinement's graph nodes carry lip and lid motion across the mouth slit and the lid
            # gaps (benchmarks/expressions.py)
            shapes, shape_timings = transfer_reference_shapes(
                warp,
                hits,
                face,
                reference,
                shapes,
                options,
                feature_points=rig.feature_points,
                turn=shape_turn(pose, reference),
            )
            shapes = embed_shapes(shapes, inside)
    with _timed(timings, "confidence"):
        confidence = measure_confidence(src, tgt, pairs, reference, rig, pose, options)

    quality = measure_quality(pairs, per_step, src, tgt, hypotheses, hits, reference, signals)
    reasons = pose_reasons(pose) + weak_registration(quality)
    warnings = quality_warnings(quality, options.framing) + symmetry_warnings(pins)
    warnings += check_confidence(confidence, options.min_confidence, options.warn_confidence, reasons, target.source)
    return RigResult(
        mesh=target,
        reference_name=reference.name,
        reference_kind=reference.kind,
        feature_points=rig.feature_points,
        joint_names=tuple(reference.joint_names),
        joint_parents=tuple(reference.joint_parents),
        joint_positions=rig.joint_positions,
        weights=weights,
        landmarks=pairs,
        timings=timings,
        warnings=warnings,
        quality=quality,
        options=options,
        up=options.up,
        facing=options.facing,
        pose=pose,
        confidence=confidence,
        head=head,
        shapes=shapes,
        shape_timings=shape_timings,
    )
