"""Hypotheses of the target's pose and framing, told apart by a quick registration against the
reference (paper, §2: the frontal depth image the method needs).

Each hypothesis (a frame of the pose search, a window of the depth image) is registered at
:data:`HYPOTHESIS_RESOLUTION` with the first :data:`HYPOTHESIS_STEPS` of the descriptor sequence
(:func:`quick_options`) and scored by how many of the reference's feature points land on
surface of their own kind, less the log of its registration residual
(:func:`hypothesis_scores`, :func:`choose_hypothesis`; on an absolute scale for the pose search,
:func:`pose_score`, whose frames also lose :data:`NO_FACE_PENALTY` when they show no face).
The reference's feature points on its outline do not vote (:func:`voting_feature_uv`,
:func:`framing_agreement`). :func:`pose_scorer` is the pose search's ``score``.
"""

from __future__ import annotations

from dataclasses import replace
from typing import TYPE_CHECKING

import numpy as np
from scipy import ndimage

from facerig.errors import InputError
from facerig.mesh import FaceMesh
from facerig.method.depth import DepthImage, frame_candidates, render_depth, rotated_view
from facerig.method.facecheck import CONCAVE_LEVEL, FACE_CONCAVE_AREA, FACE_THRESHOLDS
from facerig.method.orient import rotation_orientation
from facerig.method.register import (
    LandmarkPairs,
    feature_point_agreement,
    register,
    registration_residual,
    shape_image,
    warp_2d,
)
from facerig.references.cache import reference_depth

if TYPE_CHECKING:
    from facerig.options import RigOptions
    from facerig.references.package import Reference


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


def quick_options(options: RigOptions):
    """The registration options that score framing hypotheses and poses: the first
    :data:`HYPOTHESIS_STEPS` of the sequence, the window as framed (no lower-face window)."""
    return replace(options.register_options, sequence=options.sequence[:HYPOTHESIS_STEPS], lower_face=False)


def pose_scorer(
    mesh: FaceMesh, reference: Reference, options: RigOptions, descriptors: dict, declared=None, with_concave=False
):
    """``score(rotations)`` for :func:`facerig.method.pose.find_pose`: each frame's best
    :func:`pose_score` over two framing hypotheses, and the landmark pairs of that framing (and
    ``with_concave``, third, the share of that framing's window curving inwards). The
    reference's feature points on its outline do not vote (:func:`voting_feature_uv`)."""
    src = reference_depth(reference, HYPOTHESIS_RESOLUTION, "face")
    fp_uv = voting_feature_uv(src, reference_feature_uv(reference, src))
    sign_s = np.sign(src.sample(shape_image(src), fp_uv))
    quick = quick_options(options)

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
