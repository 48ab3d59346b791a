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

import functools
import gc
import logging
import time
import weakref
from collections import OrderedDict
from contextlib import contextmanager
from dataclasses import dataclass, fields, replace

import numpy as np
from scipy import ndimage

from facerig import interrupts
from facerig.confidence import (
    Confidence,
    check_confidence,
    feature_point_signals,
    pose_signals,
    rig_confidence,
    twin,
)
from facerig.errors import InputError
from facerig.mesh import FaceMesh
from facerig.method.convention import (
    authored_up_axis,
    body_facing,
    file_frame,
    remembered_scores,
)
from facerig.method.correspond import LANDMARKS, fit_reference
from facerig.method.depth import (
    DepthImage,
    bbox_framing,
    canonical_mesh,
    frame_candidates,
    frontal_depth,
    render_depth,
    rescaled,
    rotated_view,
    with_resolution,
)
from facerig.method.facecheck import (
    CONCAVE_LEVEL,
    FACE_CONCAVE_AREA,
    FACE_THRESHOLDS,
    FaceSignals,
    check_face,
)
from facerig.method.locate import HeadRegion, locate_head
from facerig.method.orient import Orientation, frame_rotation, orientation, parse_axis, rotation_orientation
from facerig.method.pose import (
    CHEAP_RESOLUTION,
    REFINE_RESOLUTION,
    Pose,
    find_pose,
    symmetry_planes,
)
from facerig.method.proxy import PROXY_ABOVE, PROXY_TRIANGLES, SCAN_PROXY_ABOVE, proxy_of
from facerig.method.refine import Refinement, inpaint_on_proxy, inpaint_weights, refine, refined_hits
from facerig.method.register import (
    EYE_MISS_MAX,
    MirrorPlane,
    eye_miss,
    eye_pit_pairs,
    eye_windows,
    feature_point_agreement,
    is_crease,
    mirror_inconsistent,
    nose_base_pairs,
    pits_around,
    register,
    registration_residual,
    same_eyes,
    shape_image,
    twin_plane,
    warp_2d,
    with_pairs,
    without,
)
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
from facerig.method.shapes import (
    ExpressionShapes,
    shapes_through_proxy,
    transfer_shapes,
)
from facerig.method.transfer import (
    SurfaceHits,
    Warp3D,
    closest_points,
    fit_warp_3d,
    snap_to_surface,
    spherical_projection,
)
from facerig.options import RigOptions
from facerig.pluginmanager import get_registry
from facerig.references.cache import mesh_digest, reference_image
from facerig.references.package import Reference
from facerig.result import FramingHypothesis, LandmarkPairs, Quality, RigResult
from facerig.skinning.weights import sparse_top_k

_REF_DEPTH: weakref.WeakKeyDictionary[Reference, dict] = weakref.WeakKeyDictionary()

log = logging.getLogger(__name__)


def reference_depth(reference: Reference, resolution: int, framing: str) -> DepthImage:
    """The reference's depth image (computed once per reference, resolution and framing).

    A reference knows its nose tip, so its face window is placed around it.
    """
    cache = _REF_DEPTH.setdefault(reference, {})
    key = (int(resolution), framing)
    if key not in cache:

        def compute():
            return frontal_depth(
                reference.mesh,
                resolution,
                reference.facing,
                reference.up,
                reference.depth_parts,
                framing=framing,
                nose_tip=reference.feature_points.get("nose_tip"),
            )

        cache[key] = reference_image(reference, int(resolution), framing, compute)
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


#: Framing hypotheses registered for each frame of the pose search.
POSE_FRAMINGS = 2
#: The residual :func:`pose_score` measures against (its value only shifts every score alike).
RESIDUAL_UNIT = 0.01


def pose_score(agreement: float, residual: float, concave_area: float | None = None) -> float:
    """:func:`hypothesis_scores` on an absolute scale, so that hypotheses scored apart (the
    frames of the pose search) compare: differences are the same. A view that curves inwards
    on little of its window (``concave_area``: the back, the top or the underside of a head)
    loses up to :data:`NO_FACE_PENALTY`: all of it below the face check's minimum, none above
    :data:`facerig.method.facecheck.FACE_CONCAVE_AREA`, in proportion between."""
    value = float(agreement - RESIDUAL_WEIGHT * np.log(max(residual, 1e-12) / RESIDUAL_UNIT))
    if concave_area is not None:
        low = FACE_THRESHOLDS["min_concave_area"]
        value -= NO_FACE_PENALTY * float(np.clip((FACE_CONCAVE_AREA - concave_area) / (FACE_CONCAVE_AREA - low), 0, 1))
    return value


#: What a frame of the pose search that shows no face (see :func:`pose_score`) loses: twenty
#: agreeing feature points. Against the built-in human (18 of its 20 feature points convex at
#: the shape radius) a bare skull agrees nine times in ten, more than many a face.
NO_FACE_PENALTY = 1.0


def _quick_options(options: RigOptions):
    """The registration options that score framing hypotheses and poses: the first
    :data:`HYPOTHESIS_STEPS` of the sequence, the window as framed (no lower-face window)."""
    return replace(options.register_options, sequence=options.sequence[:HYPOTHESIS_STEPS], lower_face=False)


def _pose_scorer(
    mesh: FaceMesh, reference: Reference, options: RigOptions, descriptors: dict, declared=None, with_concave=False
):
    """``score(rotations)`` for :func:`facerig.method.pose.find_pose`: each frame's best
    :func:`pose_score` over two framing hypotheses, and the landmark pairs of that framing (and
    ``with_concave``, third, the share of that framing's window curving inwards). The
    reference's feature points on its outline do not vote (:func:`voting_feature_uv`)."""
    src = reference_depth(reference, HYPOTHESIS_RESOLUTION, "face")
    fp_uv = voting_feature_uv(src, reference_feature_uv(reference, src))
    sign_s = np.sign(src.sample(shape_image(src), fp_uv))
    quick = _quick_options(options)

    def score(rotations):
        out = []
        for r in rotations:
            orient = rotation_orientation(r)
            mesh_c = rotated_view(mesh, orient.rotation)
            best = (-np.inf, None, 0.0)
            try:
                framings = frame_candidates(mesh_c, orient, HYPOTHESIS_RESOLUTION, POSE_FRAMINGS)
            except InputError:  # this view sees (almost) nothing
                framings = []
            for fr in framings:
                if fr.method != "face":
                    continue
                try:
                    low = render_depth(mesh_c, fr, orient)
                    pairs, _ = register(src, low, descriptors, quick)
                except InputError:
                    continue
                res = registration_residual(src, low, pairs)
                shape_t = shape_image(low)
                moved = warp_2d(pairs.source_2d, pairs.target_2d, quick.smoothing)(fp_uv)
                agree = float(np.mean(np.sign(low.sample(shape_t, moved)) == sign_s))
                concave = float(np.mean(shape_t[low.mask] > CONCAVE_LEVEL)) if low.mask.any() else 0.0
                # the file's own frame is left to the face check: a non-face (a teapot) seen
                # as the file has it stays "no face found" rather than the search finding
                # some view of it that creases like a face
                own = declared is not None and np.allclose(r, declared)
                value = pose_score(agree, res, None if own else concave) if np.isfinite(res) else -np.inf
                if value > best[0]:
                    best = (value, pairs, concave)
            out.append(best if with_concave else best[:2])
        return out

    return score


_REF_DIGEST: weakref.WeakKeyDictionary[Reference, str] = weakref.WeakKeyDictionary()


def _reference_pose_key(reference: Reference) -> str:
    """What a target's pose depends on in ``reference``: its mesh, axes, depth parts and
    feature points (two objects read from the same package give the same key)."""
    key = _REF_DIGEST.get(reference)
    if key is None:
        fps = sorted((n, tuple(float(x) for x in p)) for n, p in reference.feature_points.items())
        extra = repr((reference.facing, reference.up, tuple(reference.depth_parts), fps))
        key = _REF_DIGEST[reference] = mesh_digest(reference.mesh) + extra
    return key


#: The head regions and poses found lately, by target, reference and the options they depend
#: on: choosing a reference (``auto``) finds the target's pose before the rig does, and the
#: rig reuses it instead of searching again. A few entries: a batch rigs one target at a time.
_FOUND: OrderedDict = OrderedDict()
FOUND_KEPT = 4


def _remembered(key: tuple, compute):
    hit = _FOUND.get(key)
    if hit is None:
        hit = _FOUND[key] = compute()
        while len(_FOUND) > FOUND_KEPT:
            _FOUND.popitem(last=False)
    else:
        try:
            _FOUND.move_to_end(key)
        except KeyError:  # dropped meanwhile by another thread's rig
            pass
    return hit


def target_head(target: FaceMesh, options: RigOptions, digest: str | None = None) -> HeadRegion:
    """The part of ``target`` to rig (:func:`facerig.method.locate.locate_head`; the whole mesh
    without ``options.locate``), remembered for the same mesh (``digest``: its
    :func:`mesh_digest`, when known)."""
    if not options.locate:
        return HeadRegion(np.ones(target.n_triangles, bool), "whole")
    return _remembered(("head", digest or mesh_digest(target)), lambda: locate_head(target))


def head_pose(
    target: FaceMesh,
    head: HeadRegion,
    face: FaceMesh,
    reference: Reference,
    options: RigOptions,
    descriptors: dict,
    digest: str | None = None,
) -> Pose:
    """:func:`target_pose` of ``face``, the mesh of ``head`` in ``target``, remembered for the
    same target, reference and the options the search depends on (it is deterministic: the
    same pose)."""
    pose_options = (options.locate, options.auto_pose, options.given_axes, tuple(options.depth_parts))
    pose_options += (options.register_options, tuple(options.sequence))
    key = ("pose", digest or mesh_digest(target), _reference_pose_key(reference), pose_options)
    key += (tuple(sorted(descriptors.items())),)
    planes = head.planes if head.is_whole else None
    body = None if head.up is None else (target, head.triangles)
    return _remembered(
        key, lambda: target_pose(pose_mesh(face), reference, options, descriptors, planes, head.up, body)
    )


def pose_mesh(face: FaceMesh) -> FaceMesh:
    """The mesh the pose is searched on: ``face``, or above
    :data:`facerig.method.proxy.SCAN_PROXY_ABOVE` triangles its proxy
    (:func:`facerig.method.proxy.proxy_of`): the search renders dozens of low-resolution views
    (40 to 160 pixels), which a 40k-triangle proxy fills as the scan does, with a ray-casting
    structure and rotated copies of a proxy's size."""
    if face.n_triangles <= SCAN_PROXY_ABOVE:
        return face
    return proxy_of(face).mesh


def _authored_judge(reference: Reference) -> Reference:
    """The reference :func:`facerig.method.convention.authored_frame` judges a target's up-axis
    convention against: the built-in human, whatever reference rigs it (the convention is the
    file's, and the choice of a reference, ``auto``, poses the target against the human first).
    Against the cartoon the shared ogre head turned Z up registered 0.02 better in its Z-up
    frame, against the human 0.19: with the cartoon's judgement it was seen from its crown and
    refused, where the reference choice had posed it right."""
    return reference if reference.name == "human" else _builtin_human()


@functools.lru_cache(maxsize=1)
def _builtin_human() -> Reference:
    """The built-in human, read once a process: :func:`_authored_judge` asks for it on every
    head alone rigged from another reference (a batch of cartoon heads read it 0.15-0.2 s a
    rig, and its depth images again with it)."""
    from facerig.references.registry import load_reference

    return load_reference("human")


def target_pose(
    target: FaceMesh,
    reference: Reference,
    options: RigOptions,
    descriptors: dict,
    planes=None,
    up=None,
    body=None,
) -> Pose:
    """The target's pose: searched with ``"auto"`` axes, else the given (or the file's) axes,
    checked against the search (:func:`facerig.method.pose.find_pose`). ``planes``: the
    target's symmetry planes when already known; ``up``: the up of the body the head was cut
    from (:attr:`facerig.method.locate.HeadRegion.up`); ``body``: that character and the head's
    triangles in it, ``(mesh, triangles)``, which say which way it faces
    (:func:`facerig.method.convention.body_facing`)."""
    mesh = target.restricted_to(options.depth_parts)
    images = (
        reference_depth(reference, CHEAP_RESOLUTION, "face"),
        reference_depth(reference, REFINE_RESOLUTION, "face"),
    )
    ref_orient = orientation(reference.facing, reference.up)

    given = None
    if not options.auto_pose:
        given = orientation(*options.given_axes, target.up_axis).rotation
    if mesh is not target or not planes:
        planes = symmetry_planes(mesh)
    default = orientation(None, None, authored_up_axis(target.up_axis, up)).rotation
    if given is None and up is None:  # a head alone: its file's convention is judged (a body's up says it)
        judge = _authored_judge(reference)
        scorer = remembered_scores(_pose_scorer(mesh, judge, options, descriptors, with_concave=True))
        coarse = reference_depth(judge, CHEAP_RESOLUTION, "face")
        default = file_frame(mesh, target.up_axis, planes[0], coarse, scorer)
    elif given is None and body is not None:
        default = body_facing(default, planes[0], body[0], body[1], mesh)
    score = _pose_scorer(mesh, reference, options, descriptors, default)
    pose, _ = find_pose(mesh, images, score, ref_orient, given=given, planes=planes, default=default, up=up)
    return pose


def posed_target(target: FaceMesh, options: RigOptions | None = None, reference: Reference | None = None) -> FaceMesh:
    """The target's head turned into its pose (face towards +z, +y up), for what compares
    faces in the canonical frame (the automatic choice of a reference). The pose is found
    against ``reference`` (default: the built-in ``human``)."""
    from facerig.references.registry import load_reference

    options = options or RigOptions()
    reference = reference or load_reference("human")
    digest = mesh_digest(target)
    head = target_head(target, options, digest)
    face = head.mesh(target)
    pose = head_pose(target, head, face, reference, options, get_registry().descriptors(), digest)
    return replace(face, vertices=pose.orientation.to_canonical(face.vertices), normals=None, up_axis="Y")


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


#: A reference's feature point this near its depth image's outline (a fraction of the face
#: width W, half the shape radius :data:`facerig.method.register.SHAPE_RADIUS`) lies on it and
#: does not vote on the framing (:func:`framing_agreement`). The built-in human's and the
#: cartoon's jaw points lie on it, every other of their points 0.07 W (the cartoon's chin) or
#: more inside.
OUTLINE_ON = 0.03
#: A side seen this steeply (depth change per unit across the image, 3: within 18 degrees of
#: edge-on) is outline too where it reaches the silhouette: a narrow crop's cheek, a chin over
#: the neck.
OUTLINE_SLOPE = 3.0


def outline_distance(image: DepthImage) -> np.ndarray:
    """Each pixel's distance (a fraction of the face width W) to ``image``'s outline: the
    background round the face, and the sides seen edge-on (:data:`OUTLINE_SLOPE`) that reach
    it: the silhouette's fall-off, and the jumps of depth where the face hides what lies
    behind it (a chin over the neck)."""
    outside = ~ndimage.binary_fill_holes(image.mask)  # a hole in the face (eyes, mouth) is no outline
    gy, gx = np.gradient(image.depth)
    steep = image.mask & (np.hypot(gx, gy) * image.resolution > OUTLINE_SLOPE)
    # steep sides that reach the silhouette: a ball nose's sides, within the face, stay face
    parts, _ = ndimage.label(outside | steep)
    outline = np.isin(parts, np.unique(parts[outside]))
    if outline.all() or not outline.any():
        return np.full(outline.shape, 0.0 if outline.all() else np.inf)
    return ndimage.distance_transform_edt(~outline) / image.face_scale_px


def voting_feature_uv(src: DepthImage, source_uv) -> np.ndarray:
    """The reference's feature points (normalised coordinates of its image ``src``) that vote
    on the framing: those not on its outline (:data:`OUTLINE_ON`, :func:`outline_distance`).
    A point on the outline reads the outline's rim or the background there, and where a
    target's window puts its outline or its background it agrees by construction, not because
    the match is right: the built-in human's jaw points, on the frontal outline as the
    convention defines them, made a window 1.5 times too large agree best on the scanned
    statue ``igea.ply``. All of them when every point lies on the outline."""
    source_uv = np.asarray(source_uv, dtype=np.float64).reshape(-1, 2)
    voting = src.sample(outline_distance(src), source_uv) >= OUTLINE_ON
    return source_uv[voting] if voting.any() else source_uv


def framing_agreement(src: DepthImage, tgt: DepthImage, pairs: LandmarkPairs, source_uv, smoothing: float) -> float:
    """The framing vote: :func:`facerig.method.register.feature_point_agreement` of the
    reference's feature points off its outline (:func:`voting_feature_uv`)."""
    return float(feature_point_agreement(src, tgt, pairs, voting_feature_uv(src, source_uv), smoothing))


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


@dataclass(frozen=True, eq=False)
class TransferredRig:
    """The reference's feature points and joints carried onto the target (paper, §3)."""

    feature_points: dict
    joint_positions: np.ndarray

    def with_points(self, moved: dict, reference: Reference) -> TransferredRig:
        """The rig with the feature points ``moved`` (``{name: (3,) point}``) put there, and
        each joint that sits at its feature point in ``reference`` moved with it
        (:func:`joints_at_points`); every other point and joint as it was."""
        feature_points = {**self.feature_points, **moved}
        return TransferredRig(feature_points, joints_at_points(self.joint_positions.copy(), reference, moved))


def fit_warp(pairs: LandmarkPairs, reference: Reference, options: RigOptions, src: DepthImage, tgt: DepthImage):
    """``RBF_src->tar`` from the landmark pairs on both surfaces and the pinned feature points."""
    s3, t3 = pairs.source_3d, pairs.target_3d
    if options.pin:
        s3 = np.vstack([s3, [reference.feature_points[n] for n in options.pin]])
        t3 = np.vstack([t3, list(options.pin.values())])
    try:
        return fit_warp_3d(s3, t3, src, tgt, smoothing=options.rbf_smoothing)
    except np.linalg.LinAlgError:  # landmarks on a plane or a line: no 3D warp through them
        raise InputError(
            "the faces could not be registered: the landmarks found on the target lie on a plane (is it flat?)",
            getattr(tgt.mesh_c, "source", None),
        ) from None


def joints_at_points(joints: np.ndarray, reference: Reference, points: dict) -> np.ndarray:
    """``joints`` (J, 3), changed in place and returned, with each joint that sits at its
    feature point in ``reference`` put at that point's place in ``points``."""
    for j, name in enumerate(reference.joint_names):
        if name in points and np.allclose(reference.joint_positions[j], reference.feature_points[name]):
            joints[j] = points[name]
    return joints


def transfer_rig(
    warp: Warp3D,
    pairs: LandmarkPairs,
    target: FaceMesh,
    reference: Reference,
    options: RigOptions,
    src: DepthImage,
    tgt: DepthImage,
) -> TransferredRig:
    """The feature points and joints of ``reference`` on the target.

    Feature points go through the 3D RBF (``fp_transfer="rbf3d"``, the paper) or the final 2D
    warp, re-projected on the target's depth image (``"rbf2d"``), then snap to the target's
    imaged surface; pinned ones stay where given. Every joint goes through the 3D RBF, and a
    joint that sat at its feature point in the reference sits at it on the target.
    """
    names = list(reference.feature_points)
    fp_src = np.array([reference.feature_points[n] for n in names])
    if options.fp_transfer == "rbf2d":
        plane = warp_2d(pairs.source_2d, pairs.target_2d, options.warp_smoothing)
        moved = tgt.surface_points(plane(src.uv_of(fp_src)))
    else:
        moved = warp.source_to_target(fp_src)
    snapped = snap_to_surface(target.restricted_to(options.depth_parts), moved)
    feature_points = {n: snapped[i] for i, n in enumerate(names)}
    feature_points.update({n: np.asarray(p, dtype=np.float64) for n, p in options.pin.items()})
    joints = warp.source_to_target(reference.joint_positions)
    return TransferredRig(feature_points, joints_at_points(joints, reference, feature_points))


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


def dense_registration(warp: Warp3D, target: FaceMesh, reference: Reference, projection: str) -> SurfaceHits:
    """Where each target vertex, sent through ``RBF_tar->src``, lands on the reference surface:
    the closest point, or along the ray from the reference's centre (``"spherical"``)."""
    return dense_registration_points(warp, target.vertices, reference, projection)


def dense_registration_points(warp: Warp3D, points, reference: Reference, projection: str) -> SurfaceHits:
    """:func:`dense_registration` of any target-space points."""
    back = warp.target_to_source(points)
    if projection == "spherical":
        return spherical_projection(reference.mesh, back, reference.mesh.bounds.mean(axis=0))
    return closest_points(reference.mesh, back)


def free_scan_caches(mesh: FaceMesh) -> None:
    """Forget a scan's trimesh and centroid tree once the weights are made (its vertex normals
    stay): at 1.5M triangles the trimesh's caches are a quarter of a gigabyte, which the
    shapes and the export would otherwise carry. The trimesh's reference cycles are collected
    at once."""
    mesh.clear_cache("trimesh", "centroid_tree")
    gc.collect()


def chosen_shapes(reference: Reference, choice) -> ExpressionShapes | None:
    """The reference's shapes picked by ``choice`` (``"all"``, ``"none"`` or names); ``None``
    when there is nothing to transfer."""
    if choice == "none" or reference.shapes is None:
        if choice not in ("all", "none"):
            raise InputError(f"reference '{reference.name}' has no expression shapes (asked for {', '.join(choice)})")
        return None
    return reference.shapes if choice == "all" else reference.shapes.select(choice)


def shape_turn(pose: Pose, reference: Reference) -> np.ndarray | None:
    """The rotation that takes the reference's shapes into the target's coordinates, when both
    heads lie in axis-aligned frames: the reference's declared axes, and the target's pose
    given or found to be its file's axes (``"given"``, ``"auto-axis"``, within
    :data:`facerig.method.pose.SNAP_DEG`); None for a head turned in its file, whose shapes
    take the registration's own rotation (:func:`facerig.method.shapes.in_plane_frame`).

    Measured with benchmarks/expressions.py, seed 0: the registration's rotation turned the
    shapes of five ICT identities that are not turned 0.7 to 1.9 degrees (with the true
    correspondence too), 9.4 % of the motion off on average against 9.0 % with this one."""
    if pose.method not in ("given", "auto-axis"):
        return None
    return pose.rotation.T @ frame_rotation(reference.facing, reference.up)


def transfer_reference_shapes(
    warp: Warp3D,
    hits: SurfaceHits,
    target: FaceMesh,
    reference: Reference,
    shapes: ExpressionShapes,
    options,
    refinement: Refinement | None = None,
    feature_points: dict | None = None,
    turn: np.ndarray | None = None,
) -> tuple[ExpressionShapes, dict]:
    """The reference's ``shapes`` on the target (:func:`facerig.method.shapes.transfer_shapes`),
    through the surface-aware correspondence of :func:`shape_correspondence` (or, given a
    ``refinement``, through ``hits`` and the refined surface), the target triangles' gradients
    taken where their centroids land on the reference; ``turn``: :func:`shape_turn`.

    A target of more than :data:`facerig.method.proxy.PROXY_ABOVE` triangles gets them through
    a proxy of about :data:`facerig.method.proxy.PROXY_TRIANGLES` (:func:`proxy_shapes`).
    """
    if options.shape_method == "deformation" and target.n_triangles > PROXY_ABOVE:
        return proxy_shapes(warp, target, reference, shapes, options, feature_points=feature_points, turn=turn)
    if refinement is None:
        hits, centre_hits = shape_correspondence(warp, target, reference, feature_points)
    else:
        centre_hits = closest_points(refinement.mesh, _centroids(target))
    return transfer_shapes(
        shapes,
        reference.mesh.vertices,
        reference.mesh.triangles,
        target.vertices,
        target.triangles,
        hits,
        options.shape_method,
        centre_hits,
        parse_axis(reference.facing),
        turn,
    )


def in_reference_frame(warp: Warp3D, mesh: FaceMesh) -> tuple[np.ndarray, np.ndarray]:
    """A target mesh's vertices and unit vertex normals carried into the reference's
    coordinates by the warp (the normals through a step of a thousandth of the diagonal)."""
    back = warp.target_to_source(mesh.vertices)
    step = 1e-3 * mesh.diagonal
    normals = warp.target_to_source(mesh.vertices + step * mesh.vertex_normals) - back
    return back, normals / np.maximum(np.linalg.norm(normals, axis=1, keepdims=True), 1e-30)


def shape_landmarks(warp: Warp3D, reference: Reference, feature_points: dict | None):
    """The fit's soft landmarks (:data:`facerig.method.correspond.LANDMARKS`): the reference
    vertex nearest each of those feature points the reference has, and the target's feature
    point in the reference's coordinates; ``None`` without target feature points."""
    names = [n for n in LANDMARKS if n in reference.feature_points and n in (feature_points or {})]
    if not names:
        return None
    at = np.array([reference.feature_points[n] for n in names], np.float64)
    ids = np.argmin(((reference.mesh.vertices[None] - at[:, None]) ** 2).sum(axis=2), axis=1)
    return ids, warp.target_to_source(np.array([feature_points[n] for n in names], np.float64))


def shape_match(warp: Warp3D, mesh: FaceMesh, reference: Reference, feature_points: dict | None = None):
    """The reference fitted onto ``mesh`` (:func:`facerig.method.correspond.fit_reference`),
    with the mesh's vertices and normals in the reference's coordinates; the target's
    ``feature_points`` at the jaw as soft landmarks (:func:`shape_landmarks`)."""
    back, normals = in_reference_frame(warp, mesh)
    landmarks = shape_landmarks(warp, reference, feature_points)
    return fit_reference(reference.mesh, back, mesh.triangles, normals, landmarks=landmarks), back, normals


def shape_correspondence(
    warp: Warp3D, mesh: FaceMesh, reference: Reference, feature_points: dict | None = None
) -> tuple[SurfaceHits, SurfaceHits]:
    """Where the shapes find each vertex and each triangle centroid of ``mesh`` on the
    reference: surface-aware at the lips and lids (:mod:`facerig.method.correspond`)."""
    match, back, normals = shape_match(warp, mesh, reference, feature_points)
    return match.mesh_hits(back, mesh.triangles, normals)


def _centroids(mesh: FaceMesh) -> np.ndarray:
    v, t = mesh.vertices, mesh.triangles
    return (v[t[:, 0]] + v[t[:, 1]] + v[t[:, 2]]) / 3.0


#: Candidate triangles of the shapes' projection of each vertex of a target shaped through a proxy.
PROXY_CANDIDATES = 8


def proxy_shapes(
    warp: Warp3D,
    target: FaceMesh,
    reference: Reference,
    shapes: ExpressionShapes,
    options,
    n_triangles: int = PROXY_TRIANGLES,
    feature_points: dict | None = None,
    turn: np.ndarray | None = None,
) -> tuple[ExpressionShapes, dict]:
    """The shapes of a dense target through a clustered proxy of it
    (:func:`facerig.method.proxy.cluster_proxy`): the delta copy on every vertex of the
    target, plus what deformation transfer changes from the delta copy, solved on the proxy
    and carried to each vertex (:func:`facerig.method.proxy.carry_to_full`), all through the
    reference fitted onto the proxy (:func:`shape_match`). The Poisson solve's and the fit's
    cost stay those of the proxy."""
    t0 = time.perf_counter()
    proxy = proxy_of(target, n_triangles)
    pmesh = proxy.mesh
    match, back, normals = shape_match(warp, pmesh, reference, feature_points)
    p_hits, p_centres = match.mesh_hits(back, pmesh.triangles, normals)
    back, normals = in_reference_frame(warp, target)
    # every vertex of the scan: fewer candidate triangles (the reference is the coarser mesh)
    dense = replace(match, options=replace(match.options, candidates=PROXY_CANDIDATES))
    hits, _ = dense.mesh_hits(back, target.triangles, normals, centres=False)
    built = time.perf_counter() - t0
    shapes, timings = shapes_through_proxy(
        shapes,
        reference.mesh.vertices,
        reference.mesh.triangles,
        target,
        hits,
        proxy,
        p_hits,
        p_centres,
        parse_axis(reference.facing),
        turn,
    )
    return shapes, {"proxy": built, **timings}


#: Target vertices whose weights :func:`transfer_weights` interpolates at a time.
WEIGHT_BLOCK = 65_536


def transfer_weights(
    hits: SurfaceHits, reference: Reference, method, max_influences: int, matched=None, target: FaceMesh | None = None
):
    """(V, J) CSR skin weights: ``method`` interpolates the reference's weights at each hit
    from its triangle's corners, then each vertex keeps its ``max_influences`` largest.

    With ``matched`` (a (V,) mask) and the ``target``, the weights of the unmatched vertices are
    inpainted from the matched ones over the target mesh instead
    (:func:`facerig.method.refine.inpaint_weights`; on a target of more than
    :data:`facerig.method.proxy.SCAN_PROXY_ABOVE` triangles, over its proxy:
    :func:`facerig.method.refine.inpaint_on_proxy`)."""
    ref_weights = reference.dense_weights.astype(np.float64)
    dense = np.empty((len(hits.triangles), ref_weights.shape[1]))
    for start in range(0, len(dense), WEIGHT_BLOCK):  # rows apart: bounds the (block, 3, J) gather
        rows = slice(start, start + WEIGHT_BLOCK)
        corners = reference.mesh.triangles[hits.triangles[rows]]
        dist = np.linalg.norm(reference.mesh.vertices[corners] - hits.points[rows, None], axis=2)
        dense[rows] = method(ref_weights, corners, hits.barycentric[rows], dist)
    if matched is not None and target is not None and not matched.all():
        if target.n_triangles > SCAN_PROXY_ABOVE:
            dense = inpaint_on_proxy(target, dense, matched, dense, proxy_of(target))
        else:
            dense = inpaint_weights(target.triangles, dense, matched, dense)
    return sparse_top_k(dense, max_influences)


#: Weights after refinement: a target vertex takes the reference's weights where it lands on
#: the refined surface when it lies within this fraction of the diagonal and its normal is
#: within :data:`MATCH_ANGLE` degrees; the others are inpainted.
MATCH_DISTANCE = 0.02
MATCH_ANGLE = 60.0


#: The refinement starts from a 3D RBF at least this smooth (``rbf_smoothing``): the sharper warp
#: of the feature points follows each landmark's noise, which the refinement cannot slide back
#: along the surface, so the same face re-meshed moved its feature points by up to 1 % of the
#: diagonal (``benchmarks/accuracy.py``, re-meshing invariance).
REFINE_START_SMOOTHING = 1.0


def refinement_start(warp: Warp3D, pairs: LandmarkPairs, reference: Reference, options) -> Warp3D:
    """The warp the refinement starts from: ``warp`` refitted to the same pairs (and pins) with
    a smoothing of at least :data:`REFINE_START_SMOOTHING`."""
    if options.rbf_smoothing >= REFINE_START_SMOOTHING:
        return warp
    smooth = replace(options, rbf_smoothing=REFINE_START_SMOOTHING)
    return fit_warp(pairs, reference, smooth, warp.src, warp.tgt)


def refine_registration(
    warp: Warp3D, pairs: LandmarkPairs, target: FaceMesh, reference: Reference, options
) -> Refinement:
    """The RBF-warped reference refined onto the target's imaged parts
    (:func:`facerig.method.refine.refine`), with the registration's landmark pairs and the
    pinned feature points."""
    ref = reference.mesh
    warped = warp.source_to_target(ref.vertices)
    data = np.ones(ref.n_vertices, bool)
    if reference.depth_parts and ref.part_of_triangle is not None:
        data = np.zeros(ref.n_vertices, bool)
        data[np.unique(ref.triangles[ref.part_mask(reference.depth_parts)])] = True
    names = list(options.pin)
    pins_source = np.array([reference.feature_points[n] for n in names]).reshape(-1, 3)
    pins_target = np.array([options.pin[n] for n in names]).reshape(-1, 3)
    restricted = target.restricted_to(options.depth_parts)
    landmarks = (pairs.source_3d, pairs.target_3d)
    return refine(ref, warped, restricted, *landmarks, data, pins_source=pins_source, pins_target=pins_target)


def refined_rig(refinement: Refinement, rig: TransferredRig, target: FaceMesh, reference: Reference, options):
    """The feature points carried by the refined surface (then snapped to the target; pinned
    ones stay), and the joints moved as the surface near them moved."""
    names = list(reference.feature_points)
    carried = refinement.carry(reference.mesh, np.array([reference.feature_points[n] for n in names]))
    snapped = snap_to_surface(target.restricted_to(options.depth_parts), carried)
    feature_points = {n: snapped[i] for i, n in enumerate(names)}
    feature_points.update({n: np.asarray(p, dtype=np.float64) for n, p in options.pin.items()})
    joints = rig.joint_positions + refinement.displacement_at(rig.joint_positions)
    return TransferredRig(feature_points, joints_at_points(joints, reference, feature_points))


def refined_dense_registration(
    refinement: Refinement, target: FaceMesh, projection: str = "closest"
) -> tuple[SurfaceHits, np.ndarray]:
    """Every target vertex on the refined reference surface (``projection`` as in
    :func:`dense_registration`), and which of them are matched (:data:`MATCH_DISTANCE`,
    :data:`MATCH_ANGLE`)."""
    return refined_hits(
        refinement, target.vertices, target.vertex_normals, MATCH_DISTANCE * target.diagonal, MATCH_ANGLE, projection
    )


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


def embed_rows(weights, rows: np.ndarray, root: int = 0):
    """(V, J) CSR weights: ``weights`` on the ``rows`` selected, the root joint elsewhere."""
    import scipy.sparse as sp

    if rows.all():
        return weights
    n = len(rows)
    full = sp.lil_matrix((n, weights.shape[1]), dtype=weights.dtype)
    full[np.flatnonzero(~rows), root] = 1.0
    out = sp.csr_matrix(full)
    placed = sp.csr_matrix((weights.data, weights.indices, weights.indptr), shape=weights.shape)
    selector = sp.csr_matrix(
        (np.ones(rows.sum()), (np.flatnonzero(rows), np.arange(rows.sum()))), shape=(n, rows.sum())
    )
    out = out + selector @ placed
    out = sp.csr_matrix(out, dtype=weights.dtype)
    out.sort_indices()
    return out


def embed_shapes(shapes, rows: np.ndarray):
    """Expression shapes made on the rows selected, with no motion on the others."""
    if shapes is None or rows.all():
        return shapes

    def embedded(d):
        full = np.zeros((d.shape[0], len(rows), 3), dtype=np.float32)
        full[:, rows] = d
        return full

    if not shapes.inbetweens:
        return replace(shapes, deltas=embedded(shapes.deltas))
    return replace(shapes, deltas=embedded(shapes.deltas), inbetween_deltas=embedded(shapes.inbetween_deltas))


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
