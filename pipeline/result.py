"""The rigged face: what :func:`facerig.rig_face` returns and what the exporters read."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np
import scipy.sparse as sp

from facerig.mesh import FaceMesh
from facerig.method.register import LandmarkPairs, StepSummary
from facerig.method.shapes import ExpressionShapes
from facerig.skinning.weights import top_k_influences

if TYPE_CHECKING:
    from facerig.confidence import Confidence
    from facerig.method.locate import HeadRegion
    from facerig.method.pose import Pose
    from facerig.options import RigOptions


@dataclass(frozen=True)
class FramingHypothesis:
    """One nose-tip hypothesis of the target's framing and how it scored.

    ``center`` and ``half_size`` are the window (canonical coordinates); ``residual`` and
    ``feature_point_agreement`` are ``None`` when there was only one hypothesis to score.
    """

    center: tuple[float, float]
    half_size: float
    residual: float | None
    feature_point_agreement: float | None
    chosen: bool

    def as_dict(self) -> dict:
        return {
            "center": list(self.center),
            "half_size": self.half_size,
            "residual": self.residual,
            "feature_point_agreement": self.feature_point_agreement,
            "chosen": self.chosen,
        }


@dataclass(frozen=True)
class Quality:
    """Signals the method reports about itself.

    Attributes
    ----------
    landmarks, landmarks_on_surface : int
        Landmark pairs found, and those lying on both surfaces (not the frame's).
    steps : tuple of StepSummary
        Per step of the descriptor sequence.
    reference_framing, target_framing : str
        How each depth image was framed (``"face"``, or ``"bbox"`` when no face front was found).
    target_hypotheses : tuple of FramingHypothesis
        The target's framing hypotheses (empty with ``"bbox"`` framing).
    projection_median, projection_p95 : float
        Median and 95th percentile of the dense step's projection distance, over the
        reference's bounding-box diagonal.
    face : FaceSignals or None
        What the registration says about whether the target is a face
        (:class:`facerig.method.facecheck.FaceSignals`).
    """

    landmarks: int
    landmarks_on_surface: int
    steps: tuple[StepSummary, ...]
    reference_framing: str
    target_framing: str
    target_hypotheses: tuple[FramingHypothesis, ...]
    projection_median: float
    projection_p95: float
    face: object = None

    def as_dict(self) -> dict:
        """The ``quality`` of the rig report (the steps are reported with the landmarks)."""
        return {
            "landmarks": self.landmarks,
            "landmarks_on_surface": self.landmarks_on_surface,
            "framing": {
                "reference": self.reference_framing,
                "target": self.target_framing,
                "target_hypotheses": [h.as_dict() for h in self.target_hypotheses],
            },
            "dense_projection_distance": {"median": self.projection_median, "p95": self.projection_p95},
            "face": self.face.as_dict() if self.face is not None else None,
        }


@dataclass(frozen=True, eq=False)
class RigResult:
    """A rigged target face.

    Attributes
    ----------
    mesh : FaceMesh
        The target mesh, in its own coordinates and units (unchanged).
    reference_name : str
        Name of the reference the rig came from.
    feature_points : dict of str to (3,) array
        Transferred FP positions, in the target's coordinates.
    joint_names : tuple of str
        ``joint_names[0]`` is the root joint.
    joint_parents : tuple of int
        Parent of each joint (-1 for the root).
    joint_positions : (J, 3) array
        Joint rest positions in the target's coordinates (FP joints sit at their FP).
    weights : scipy.sparse.csr_matrix (V, J) float32
        Skin weights: non-negative, rows sum to 1, at most ``max_influences`` non-zeros a row.
    landmarks : LandmarkPairs
    timings : dict of str to float
        Seconds per stage (:func:`facerig.ingest.rig_file` puts ``load``, ``choose_reference``
        and ``repair`` first when it did them).
    warnings : tuple of str
    quality : Quality or None
        Signals the method reports about itself (landmark counts per step, residuals).
    options : RigOptions or None
        The options used, with the target's facing and up axes as resolved (for the report and
        for reproducibility).
    reference_kind : str
    reference_candidates : tuple of dict
        With an automatic choice of reference: every candidate and its score (the report's
        ``reference_candidates``); attach with ``dataclasses.replace``.
    up, facing : str
        The target's up and facing axes (with a pose of any rotation: the nearest axes).
    pose : Pose or None
        The pose found (:class:`facerig.method.pose.Pose`: rotation, confidence, method).
    confidence : Confidence or None
        :class:`facerig.confidence.Confidence`: ``overall`` (float) and ``feature_points``
        (dict of FP name to float), both 0..1.
    head : HeadRegion or None
        The part of the target that was rigged (:class:`facerig.method.locate.HeadRegion`);
        the rest has the root joint.
    shapes : ExpressionShapes or None
        The reference's expression shapes on the target (``None``: none transferred).
    shape_timings : dict of str to float
        Seconds of the shape transfer's parts (``factorise``, ``solve``).
    """

    mesh: FaceMesh
    reference_name: str
    feature_points: dict
    joint_names: tuple
    joint_parents: tuple
    joint_positions: np.ndarray
    weights: sp.csr_matrix
    landmarks: LandmarkPairs
    timings: dict = field(default_factory=dict)
    warnings: tuple = ()
    quality: Quality | None = None
    options: RigOptions | None = None
    reference_kind: str = ""
    reference_candidates: tuple = ()
    up: str = "+y"
    facing: str = "+z"
    pose: Pose | None = None
    confidence: Confidence | None = None
    head: HeadRegion | None = None

    @property
    def file_up(self) -> str:
        """The up axis the rig's files are written with: the rig's own when it is ``+y`` or
        ``+z`` (a Z-up scan becomes a Y-up glTF), else the one the input file declares (a head
        found lying or upside down in its file is written as the file has it)."""
        if self.up in ("+y", "+z"):
            return self.up
        return "+z" if str(self.mesh.up_axis).upper() == "Z" else "+y"

    @property
    def rotation(self) -> np.ndarray:
        """``canonical = rotation @ p``: the pose found (or given) for the target."""
        if self.pose is not None:
            return self.pose.rotation
        from facerig.method.orient import frame_rotation

        return frame_rotation(self.facing, self.up)

    shapes: ExpressionShapes | None = None
    shape_timings: dict = field(default_factory=dict)

    @property
    def n_joints(self) -> int:
        return len(self.joint_names)

    def influences(self, k: int | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Fixed-size influences: ``(V, k)`` joint indices (int32) and weights (float32).

        With ``k`` below the stored maximum, the smallest weights are dropped and each vertex is
        renormalised (the engines' 4-influence limit).
        """
        kmax = int(np.diff(self.weights.indptr).max(initial=1))
        k = kmax if k is None else int(k)
        return top_k_influences(np.asarray(self.weights.todense(), dtype=np.float64), k)

    def report(self) -> dict:
        """A JSON-ready summary (the REPORT.json of ``facerig rig``)."""
        from facerig.report import build_report

        return build_report(self)
