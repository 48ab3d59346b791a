"""The whole method: rig a target face from a reference rig (paper, §2-3).

``rig_face`` runs the steps in order — depth images, watershed registration, 3D RBF,
feature-point transfer, dense registration, weight transfer — and returns a
:class:`~facerig.result.RigResult`. Each step is a module of its own and can be used alone.
"""

from __future__ import annotations

import time
import weakref
from contextlib import contextmanager

import numpy as np

from facerig.errors import InputError
from facerig.mesh import FaceMesh
from facerig.method.depth import (
    DepthImage,
    _bbox_framing,
    canonical_mesh,
    frame_candidates,
    frontal_depth,
    render_depth,
    with_resolution,
)
from facerig.method.descriptors import Step, parse_sequence
from facerig.method.orient import orientation
from facerig.method.register import RegisterOptions, feature_point_agreement, register, registration_residual, warp_2d
from facerig.method.transfer import closest_points, fit_warp_3d, snap_to_surface, spherical_projection
from facerig.pluginmanager import get_registry
from facerig.references.package import Reference, sparse_top_k
from facerig.result import RigResult

_REF_DEPTH: weakref.WeakKeyDictionary[Reference, dict] = weakref.WeakKeyDictionary()


def reference_depth(reference: Reference, resolution: int, framing: str) -> DepthImage:
    """The reference's depth image (computed once per reference, resolution and framing).

    A reference knows its nose tip, so its face window is placed around it.
    """
    cache = _REF_DEPTH.setdefault(reference, {})
    key = (int(resolution), framing)
    if key not in cache:
        cache[key] = frontal_depth(
            reference.mesh,
            resolution,
            reference.facing,
            reference.up,
            reference.depth_parts,
            framing=framing,
            nose_tip=reference.feature_points.get("nose_tip"),
        )
    return cache[key]


#: Resolution and descriptor steps used to tell the framing hypotheses of a target apart.
HYPOTHESIS_RESOLUTION = 160
HYPOTHESIS_STEPS = 4
#: How much one more agreeing feature point (0.05 of twenty) is worth against the registration
#: residual: a hypothesis may have a residual exp(0.05 / RESIDUAL_WEIGHT), about 1.18 times
#: the best, for each feature point more that lands on surface of its own kind.
RESIDUAL_WEIGHT = 0.3


def reference_feature_uv(reference: Reference, image: DepthImage) -> np.ndarray:
    """The reference's feature points in normalised coordinates of its depth image."""
    return image.uv_of([reference.feature_points[n] for n in reference.feature_points])


def hypothesis_scores(agreement, residual) -> np.ndarray:
    """The score of each framing hypothesis (higher is better).

    The feature-point agreement (:func:`facerig.method.register.feature_point_agreement`) less
    :data:`RESIDUAL_WEIGHT` times the log of the residual over the best residual: agreement
    decides, and a much better residual outweighs a feature point or two.
    """
    agreement = np.asarray(agreement, dtype=np.float64)
    residual = np.maximum(np.asarray(residual, dtype=np.float64), 1e-12)
    return agreement - RESIDUAL_WEIGHT * np.log(residual / residual.min())


def choose_hypothesis(agreement, residual) -> int:
    """The framing hypothesis to keep: the best :func:`hypothesis_scores` (the first on a tie,
    the most protruding nose)."""
    return int(np.argmax(hypothesis_scores(agreement, residual)))


def target_depth(
    target: FaceMesh,
    reference: Reference,
    resolution: int,
    facing,
    up,
    depth_parts,
    framing: str,
    descriptors: dict,
    options: RegisterOptions,
    max_candidates: int = 3,
):
    """The target's depth image, framed by the nose-tip hypothesis that registers best.

    Each hypothesis of :func:`facerig.method.depth.frame_candidates` is registered against the
    reference at a low resolution with the first steps of the sequence, and scored twice:
    by how many of the reference's feature points land on surface of the same kind, concave
    or convex (:func:`facerig.method.register.feature_point_agreement`), and by how well the two
    depths agree once registered (:func:`facerig.method.register.registration_residual`).
    :func:`choose_hypothesis` keeps the best. Depth alone is not enough: lips or a snout that
    protrude more than the nose can register about as well, or better, around the mouth, but
    then the eyes land on a nose and the mouth corners on a chin. Returns the image and the
    scores of every hypothesis.
    """
    orient = orientation(facing, up, target.up_axis)
    mesh_c = canonical_mesh(target, orient, depth_parts)
    if framing == "bbox":
        return render_depth(mesh_c, _bbox_framing(mesh_c, resolution), orient), []
    if framing != "face":
        raise InputError(f"unknown framing '{framing}' (expected 'face' or 'bbox')")
    candidates = frame_candidates(mesh_c, orient, resolution, max_candidates)
    residuals, agreements = [], []
    if len(candidates) > 1:
        src = reference_depth(reference, HYPOTHESIS_RESOLUTION, framing)
        fp_uv = reference_feature_uv(reference, src)
        quick = RegisterOptions(**{**options.__dict__, "sequence": options.sequence[:HYPOTHESIS_STEPS]})
        for fr in candidates:
            low = render_depth(mesh_c, with_resolution(fr, HYPOTHESIS_RESOLUTION), orient)
            pairs, _ = register(src, low, descriptors, quick)
            residuals.append(registration_residual(src, low, pairs))
            agreements.append(feature_point_agreement(src, low, pairs, fp_uv, quick.smoothing))
        best = choose_hypothesis(agreements, residuals)
    else:
        best = 0
    hypotheses = [
        {
            "center": [float(c) for c in fr.center],
            "half_size": float(fr.half_size),
            "residual": (float(residuals[i]) if residuals else None),
            "feature_point_agreement": (float(agreements[i]) if agreements else None),
            "chosen": i == best,
        }
        for i, fr in enumerate(candidates)
    ]
    return render_depth(mesh_c, with_resolution(candidates[best], resolution), orient), hypotheses


@contextmanager
def _timed(timings: dict, name: str):
    t0 = time.perf_counter()
    yield
    timings[name] = timings.get(name, 0.0) + time.perf_counter() - t0


def _pins(pin, target: FaceMesh) -> dict:
    if not pin:
        return {}
    out = {}
    for name, xyz in dict(pin).items():
        a = np.asarray(xyz, dtype=np.float64).reshape(-1)
        if a.shape != (3,) or not np.all(np.isfinite(a)):
            raise InputError(f"pinned feature point '{name}' must be three finite numbers")
        out[name] = a
    return out


def rig_face(
    target: FaceMesh,
    reference: Reference,
    *,
    resolution: int = 512,
    facing: str | None = None,
    up: str | None = None,
    depth_parts=(),
    framing: str = "face",
    sequence=None,
    max_influences: int = 8,
    projection: str = "closest",
    weight_method: str = "barycentric",
    rbf_smoothing: float = 0.3,
    fp_transfer: str = "rbf3d",
    pin: dict | None = None,
    register_options: RegisterOptions | None = None,
) -> RigResult:
    """Rig ``target`` by transferring the rig of ``reference``.

    Parameters
    ----------
    target : FaceMesh
        The face to rig, in its own coordinates and units (left unchanged).
    reference : Reference
        A rigged reference face.
    resolution : int
        Depth image size in pixels (default 512, as in the paper).
    facing, up : str, optional
        The target's facing and up axes (``"+z"``, ``"-y"``, ...); see :mod:`facerig.method.orient`.
    depth_parts : sequence of str
        Target parts to image (default: all).
    framing : {"face", "bbox"}
        How both depth images are framed (see :func:`facerig.method.depth.frame_face`).
    sequence : sequence of Step or str, optional
        The descriptor sequence (default :data:`facerig.method.descriptors.DEFAULT_SEQUENCE`);
        a string such as ``"gaussian:0.1,laplacian_gaussian:0.03"`` is accepted.
    max_influences : int
        At most this many joints influence a vertex (default 8).
    projection : {"closest", "spherical"}
        How a target vertex, sent through ``RBF_tar->src``, lands on the reference surface.
    weight_method : str
        A weight-transfer method of the registry (``"barycentric"`` or ``"idw"`` built in).
    rbf_smoothing : float
        Smoothing of the 3D RBF (in the normalised frame).
    fp_transfer : {"rbf3d", "rbf2d"}
        Feature points go through the 3D RBF (the paper), or through the final 2D warp and are
        re-projected on the target's depth image.
    pin : dict, optional
        ``{fp_name: xyz}`` feature points fixed by the user (target coordinates); they are kept
        where given and added as landmarks for the dense step.

    Returns
    -------
    RigResult
    """
    if not isinstance(target, FaceMesh):
        raise TypeError("target must be a FaceMesh (see facerig.load_mesh)")
    if int(max_influences) < 1:
        raise InputError(f"max_influences must be at least 1 (got {max_influences})")
    if fp_transfer not in ("rbf3d", "rbf2d"):
        raise InputError(f"unknown feature-point transfer '{fp_transfer}' (rbf3d or rbf2d)")
    if projection not in ("closest", "spherical"):
        raise InputError(f"unknown projection '{projection}' (closest or spherical)")
    registry = get_registry()
    methods = registry.weight_methods()
    if weight_method not in methods:
        raise InputError(f"unknown weight method '{weight_method}' (known: {', '.join(sorted(methods))})")
    if isinstance(sequence, str):
        sequence = parse_sequence(sequence)
    opts = register_options or RegisterOptions()
    if sequence is not None:
        opts = RegisterOptions(
            **{**opts.__dict__, "sequence": tuple(s if isinstance(s, Step) else Step(*s) for s in sequence)}
        )
    pins = _pins(pin, target)
    unknown = sorted(set(pins) - set(reference.feature_points))
    if unknown:
        raise InputError(f"pinned feature points {unknown} are not feature points of reference '{reference.name}'")
    timings: dict = {}
    warnings: list = []

    with _timed(timings, "depth_reference"):
        src_img = reference_depth(reference, resolution, framing)
    with _timed(timings, "depth_target"):
        tgt_img, hypotheses = target_depth(
            target, reference, resolution, facing, up, depth_parts, framing, registry.descriptors(), opts
        )
    for name, img in (("reference", src_img), ("target", tgt_img)):
        if img.framing.method != framing:
            warnings.append(f"{name}: the face front was not found; framed by the bounding box")

    with _timed(timings, "register"):
        pairs, per_step = register(src_img, tgt_img, registry.descriptors(), opts)
    n_surface = int(pairs.on_surface.sum())
    if n_surface < 12:
        warnings.append(f"only {n_surface} landmarks on the surface: the registration is weak")

    with _timed(timings, "transfer_feature_points"):
        s3, t3 = pairs.source_3d, pairs.target_3d
        if pins:
            s3 = np.vstack([s3, [reference.feature_points[n] for n in pins]])
            t3 = np.vstack([t3, list(pins.values())])
        warp = fit_warp_3d(s3, t3, src_img, tgt_img, smoothing=rbf_smoothing)
        tgt_skin = target.restricted_to(depth_parts)
        fp_names = list(reference.feature_points)
        fp_src = np.array([reference.feature_points[n] for n in fp_names])
        if fp_transfer == "rbf2d":
            # through the final 2D warp, re-projected on the target's depth image
            moved = tgt_img.surface_points(
                warp_2d(pairs.source_2d, pairs.target_2d, opts.smoothing)(src_img.uv_of(fp_src))
            )
        else:
            moved = warp.source_to_target(fp_src)
        snapped = snap_to_surface(tgt_skin, moved)
        feature_points = {n: snapped[i] for i, n in enumerate(fp_names)}
        feature_points.update(pins)
        joint_positions = warp.source_to_target(reference.joint_positions)
        fp_index = {n: i for i, n in enumerate(fp_names)}
        for ji, jn in enumerate(reference.joint_names):
            if jn in feature_points and (jn in fp_index or jn in pins):
                # a joint that is an FP sits at its FP when it did in the reference
                if np.allclose(reference.joint_positions[ji], reference.feature_points[jn]):
                    joint_positions[ji] = feature_points[jn]

    with _timed(timings, "dense_registration"):
        back = warp.target_to_source(target.vertices)
        if projection == "spherical":
            centre = reference.mesh.bounds.mean(axis=0)
            hits = spherical_projection(reference.mesh, back, centre)
        else:
            hits = closest_points(reference.mesh, back)
    with _timed(timings, "weights"):
        corners = reference.mesh.triangles[hits.triangles]
        dist = np.linalg.norm(reference.mesh.vertices[corners] - hits.points[:, None], axis=2)
        dense = methods[weight_method](reference.dense_weights.astype(np.float64), corners, hits.barycentric, dist)
        weights = sparse_top_k(dense, int(max_influences))

    quality = {
        "landmarks": len(pairs),
        "landmarks_on_surface": n_surface,
        "steps": per_step,
        "framing": {
            "reference": src_img.framing.method,
            "target": tgt_img.framing.method,
            "target_hypotheses": hypotheses,
        },
        "dense_projection_distance": {
            "median": float(np.median(hits.distance) / reference.mesh.diagonal),
            "p95": float(np.percentile(hits.distance, 95) / reference.mesh.diagonal),
        },
    }
    options = {
        "resolution": int(resolution),
        "facing": tgt_img.orientation.facing,
        "up": tgt_img.orientation.up,
        "framing": framing,
        "sequence": [s.label for s in opts.sequence],
        "max_influences": int(max_influences),
        "projection": projection,
        "weight_method": weight_method,
        "rbf_smoothing": float(rbf_smoothing),
        "fp_transfer": fp_transfer,
        "pinned": sorted(pins),
    }
    return RigResult(
        mesh=target,
        reference_name=reference.name,
        reference_kind=reference.kind,
        feature_points=feature_points,
        joint_names=tuple(reference.joint_names),
        joint_parents=tuple(reference.joint_parents),
        joint_positions=joint_positions,
        weights=weights,
        landmarks=pairs,
        timings=timings,
        warnings=warnings,
        quality=quality,
        options=options,
        up=tgt_img.orientation.up,
        facing=tgt_img.orientation.facing,
    )
