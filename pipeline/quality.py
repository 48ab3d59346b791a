"""What a rig says about itself: its quality, its confidence, the face check's signals and the
warnings.

:func:`measure_quality` is the rig's :class:`facerig.result.Quality` (landmarks, framings, the
dense projection's distances); :func:`face_signals` the registration's
:class:`facerig.method.facecheck.FaceSignals`; :func:`measure_confidence` its
:class:`facerig.confidence.Confidence` from the final registration. :func:`quality_warnings`,
:func:`weak_registration` and :func:`pose_reasons` say what the user should hear about, and
what the refusal (:func:`facerig.confidence.check_confidence`) gives as its reasons.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from facerig.confidence import Confidence, feature_point_signals, pose_signals, rig_confidence
from facerig.method.facecheck import CONCAVE_LEVEL, FaceSignals
from facerig.method.hypotheses import reference_feature_uv
from facerig.method.orient import rotation_orientation
from facerig.method.pose import Pose
from facerig.method.register import feature_point_agreement, registration_residual, shape_image
from facerig.method.transfer import SurfaceHits
from facerig.result import LandmarkPairs, Quality

if TYPE_CHECKING:
    from facerig.options import RigOptions
    from facerig.references.package import Reference


def pose_reasons(pose: Pose) -> tuple[str, ...]:
    """What the pose search says against the pose kept: a distinct frame that scored better."""
    if pose.margin is None or pose.margin >= 0 or pose.alternative is None:
        return ()
    alt = rotation_orientation(pose.alternative)
    return (f"the face seems to look along {alt.facing} with {alt.up} up, not {pose.facing} with {pose.up} up",)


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
