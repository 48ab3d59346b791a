"""The rigged face: what :func:`facerig.rig_face` returns and what the exporters read."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp

from facerig.mesh import FaceMesh
from facerig.references.package import top_k_influences


@dataclass(frozen=True, eq=False)
class LandmarkPairs:
    """Corresponding landmarks found by the watershed registration.

    ``source_2d``/``target_2d`` are in normalised image coordinates (0..1, x right, y up) of
    each face's framed depth image; ``source_3d``/``target_3d`` are the re-projected surface
    points in each mesh's own coordinates (NaN for the step-0 frame landmarks, which lie off the
    surface). ``step`` is the index in the descriptor sequence that produced each pair (-1 for
    step 0).
    """

    source_2d: np.ndarray
    target_2d: np.ndarray
    source_3d: np.ndarray
    target_3d: np.ndarray
    step: np.ndarray
    step_names: tuple = ()

    def __len__(self) -> int:
        return len(self.step)

    @property
    def on_surface(self) -> np.ndarray:
        return np.isfinite(self.source_3d).all(1) & np.isfinite(self.target_3d).all(1)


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
        Seconds per stage.
    warnings : list of str
    quality : dict
        Signals the method reports about itself (landmark counts per step, residuals).
    options : dict
        The options used (for the report and for reproducibility).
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
    warnings: list = field(default_factory=list)
    quality: dict = field(default_factory=dict)
    options: dict = field(default_factory=dict)
    reference_kind: str = ""
    reference_candidates: list = field(default_factory=list)
    up: str = "+y"
    facing: str = "+z"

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
