"""The reference's feature points and joints carried onto the target (paper, §3), and the
refinement's start and what the refined surface carries.

:func:`fit_warp` learns ``RBF_src->tar`` from the landmark pairs and the pinned feature points;
:func:`transfer_rig` carries the feature points (snapped to the target's surface) and the joints
through it into a :class:`TransferredRig`. With the dense non-rigid refinement
(:mod:`facerig.method.refine`), the reference is refined onto the target from a smoother warp
(:func:`refinement_start`, :func:`refine_registration`) and the refined surface carries the
feature points and joints again (:func:`refined_rig`).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

import numpy as np

from facerig.errors import InputError
from facerig.mesh import FaceMesh
from facerig.method.depth import DepthImage
from facerig.method.refine import Refinement, refine
from facerig.method.register import LandmarkPairs, warp_2d
from facerig.method.transfer import Warp3D, fit_warp_3d, snap_to_surface

if TYPE_CHECKING:
    from facerig.options import RigOptions
    from facerig.references.package import Reference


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
