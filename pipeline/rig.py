"""The whole method: rig a target face from a reference rig (paper, §2-3).

``rig_face`` runs the steps of :mod:`facerig.method` in order, each stage a call into the
module that does it, timed under the stage's name, and returns a
:class:`~facerig.result.RigResult`. The numbers are the steps' own (each step module's
docstring starts with its number):

1. load: done by the caller (:func:`facerig.method.load.load_mesh`);
2-3. orient and depth: the reference's depth image
   (:func:`facerig.references.cache.reference_depth`); the target's head and pose
   (:func:`facerig.method.headpose.target_head`, :func:`~facerig.method.headpose.head_pose`:
   frames scored by a quick registration, :mod:`facerig.method.hypotheses`); the target's
   depth image, its framing chosen among hypotheses the same way
   (:func:`facerig.method.framing.target_depth`);
4-5. descriptors, watershed and register: the landmark pairs of the two images
   (:func:`facerig.method.register.register`), less those that contradict the faces'
   left/right symmetry (:func:`facerig.method.symmetry.symmetric_landmarks`), and the face
   check (:func:`facerig.quality.face_signals`, :func:`facerig.method.facecheck.check_face`);
6. transfer of the feature points and joints through the 3D RBF learnt from the pairs and the
   extra landmarks (:mod:`facerig.method.rig_transfer`, :mod:`facerig.method.symmetry`), then
   the refinement (:mod:`facerig.method.refine`) and the rules that correct the feature points
   (:mod:`facerig.method.rules`);
7. dense registration of every target vertex on the reference and weight transfer
   (:mod:`facerig.method.weight_transfer`), the expression shapes (:mod:`facerig.method.shape_transfer`);
   then what the method reports about itself (:mod:`facerig.quality`) and the confidence's
   refusal (:func:`facerig.confidence.check_confidence`);
8. export: done by the caller (:func:`facerig.outputs.export.export_rig`).

The options are one :class:`~facerig.options.RigOptions`. Each step is a module of its own and
can be used alone.
"""

from __future__ import annotations

import time
from contextlib import contextmanager
from dataclasses import fields, replace

import numpy as np

from facerig import interrupts
from facerig.confidence import check_confidence
from facerig.errors import InputError
from facerig.mesh import FaceMesh
from facerig.method.facecheck import check_face
from facerig.method.framing import target_depth
from facerig.method.headpose import head_pose, target_head
from facerig.method.proxy import PROXY_ABOVE
from facerig.method.register import register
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
from facerig.method.weight_transfer import (
    dense_registration,
    embed_rows,
    free_scan_caches,
    refined_dense_registration,
    transfer_weights,
)
from facerig.options import RigOptions
from facerig.pluginmanager import get_registry
from facerig.quality import (
    face_signals,
    measure_confidence,
    measure_quality,
    pose_reasons,
    quality_warnings,
    weak_registration,
)
from facerig.references.cache import mesh_digest, reference_depth
from facerig.references.package import Reference
from facerig.result import RigResult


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
