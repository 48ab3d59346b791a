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
    _remembered_scores,
    authored_frame,
    authored_up_axis,
    facing_back,
)
from facerig.method.correspond import LANDMARKS, fit_reference
from facerig.method.depth import (
    DepthImage,
    bbox_framing,
    canonical_mesh,
    frame_candidates,
    front_sign,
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
    eye_ends,
    eye_miss,
    eye_pit_pairs,
    eye_windows,
    feature_point_agreement,
    is_crease,
    mirror_inconsistent,
    mouth_ends,
    nose_base_pairs,
    own_pits,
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
from facerig.method.shapes import (
    ExpressionShapes,
    shapes_through_proxy,
    transfer_shapes,
)
from facerig.method.transfer import (
    SurfaceHits,
    Warp3D,
    closest_points,
    closest_points_few,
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
    return _remembered(key, lambda: target_pose(pose_mesh(face), reference, options, descriptors, planes, head.up))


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
    target: FaceMesh, reference: Reference, options: RigOptions, descriptors: dict, planes=None, up=None
) -> Pose:
    """The target's pose: searched with ``"auto"`` axes, else the given (or the file's) axes,
    checked against the search (:func:`facerig.method.pose.find_pose`). ``planes``: the
    target's symmetry planes when already known; ``up``: the up of the body the head was cut
    from (:attr:`facerig.method.locate.HeadRegion.up`)."""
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
        scorer = _remembered_scores(_pose_scorer(mesh, judge, options, descriptors, with_concave=True))
        coarse = reference_depth(judge, CHEAP_RESOLUTION, "face")
        default = facing_back(authored_frame(mesh, target.up_axis, up, planes[0], coarse, scorer), planes[0], scorer)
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

    ``weak``: the registration is weak (:func:`rig_face`: fewer than
    :data:`AGREED_BELOW_LANDMARKS` landmarks on the surface, as the left/right repair), and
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
#: ... and within this share of W of it (farther, the end is another feature's).
EYE_CORNER_REACH = 0.15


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


def eyes_on_opening(
    rig: TransferredRig, src: DepthImage, tgt: DepthImage, target: FaceMesh, reference: Reference, options
) -> TransferredRig:
    """The rig with each eye's outer corner on the end of the eye's opening in the target's
    depth image, and its upper lid placed by the corners.

    A weak registration (fewer than :data:`AGREED_BELOW_LANDMARKS` landmarks on the surface)
    can leave an eye without a landmark, and the warp's smoothing carries the reference's eye
    corners where the reference has them (the statue's outer corner on the fold above its lid),
    which the refinement does not undo. Each eye's opening is the crease between its lids,
    started by the eye pit of the target's own window (:func:`facerig.method.register.own_pits`)
    and followed away from the nose to its outer end (:func:`facerig.method.register.eye_ends`).
    The outer corner moves to that end when it was carried off the crease, farther than
    :data:`EYE_CORNER_OFF` of the face width from it (a corner on the crease stays: past the
    corner a shallower crease of the skin can carry the trace on), and within
    :data:`EYE_CORNER_REACH` of the end; the eye's upper lid then keeps its place relative to
    the two corners as the reference has it (the similarity of the image plane taking the
    reference's inner and outer corner to the target's). The inner corner stays: the crease
    runs on beside the nose past it. Nothing moves where the target's window was placed by its
    eye pits (a creature's sockets), where either pit or crease is not found, or for pinned
    points; a joint that sat at a moved point moves with it. The skin weights stay as the
    refinement carried them.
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
