"""The framing of the target's depth image (paper, §2: the face window of the frontal depth
image), chosen among hypotheses by a quick registration against the reference.

:func:`target_depth` registers each nose-tip window of :func:`facerig.method.depth.frame_candidates`
(:func:`_score_candidates`) and keeps the best (:func:`facerig.method.hypotheses.choose_hypothesis`);
a window around lips under the nose gives way to the nose's (:func:`lips_taken_for_a_nose`);
where the face width is a poor guide, or the window registers at chance, narrower and wider
variants compete (:data:`WINDOW_VARIANTS`, :func:`choose_variant`); a window that misses the
eyes gives way to one placed by them (:func:`choose_by_eyes`).
"""

from __future__ import annotations

import logging
from typing import TYPE_CHECKING

import numpy as np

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
from facerig.method.hypotheses import (
    HYPOTHESIS_RESOLUTION,
    choose_hypothesis,
    framing_agreement,
    hypothesis_scores,
    quick_options,
    reference_feature_uv,
)
from facerig.method.orient import Orientation, orientation
from facerig.method.register import (
    EYE_MISS_MAX,
    eye_miss,
    eye_windows,
    is_crease,
    pits_around,
    register,
    registration_residual,
    same_eyes,
)
from facerig.references.cache import reference_depth
from facerig.result import FramingHypothesis

if TYPE_CHECKING:
    from facerig.options import RigOptions
    from facerig.references.package import Reference

log = logging.getLogger(__name__)


#: Windows tried around the chosen nose tip, as ``(scale, stretch, lower)`` of
#: :func:`facerig.method.depth.rescaled`, when the chosen window's width was set by the head's
#: silhouette (:func:`_proportions_unsure`): a creature's ears or snout make the measured face
#: width a poor guide; or when the chosen window registers no better than chance
#: (:data:`CHANCE_AGREEMENT`).
WINDOW_VARIANTS = ((0.75, 1.0, 1.0), (1.25, 1.0, 1.0))
#: A variant window is taken only when this many more of the feature points agree (a fraction:
#: 0.2 is 4 of 20) than in the measured window, and it scores better too
#: (:func:`facerig.method.hypotheses.hypothesis_scores`): on a human face the measured window is right and a variant's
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
    (:func:`facerig.method.hypotheses.hypothesis_scores`) of the hypotheses that do not; ``best`` when none qualifies or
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
    :func:`facerig.method.hypotheses.choose_hypothesis` keeps the best. Depth alone is not enough: lips or a snout that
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
    candidate, at :data:`facerig.method.hypotheses.HYPOTHESIS_RESOLUTION` with the first
    :data:`facerig.method.hypotheses.HYPOTHESIS_STEPS` of the sequence."""
    src = reference_depth(reference, HYPOTHESIS_RESOLUTION, options.framing)
    fp_uv = reference_feature_uv(reference, src)
    quick = quick_options(options)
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
