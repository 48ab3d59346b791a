"""Naive skin weights: Gaussian falloff of straight-line distance to each feature point.

This is the baseline that authored weights are measured against, and the weights of quick
stand-in references (procedural samples, test rigs). It ignores the surface: upper and lower
lips share weights across the mouth opening, which proper authoring avoids.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree


def falloff_weights(vertices: np.ndarray, joint_positions: np.ndarray, radius: float | None = None, root_weight: float = 0.05) -> np.ndarray:
    """Dense ``(V, J)`` weights: joint 0 is the root, joints 1.. are feature points.

    Parameters
    ----------
    vertices : (V, 3) array
    joint_positions : (J, 3) array
        Row 0 (the root) is ignored for distances.
    radius : float, optional
        Gaussian radius; by default the median distance from each FP to its nearest other FP.
    root_weight : float
        Constant affinity of the root, so that vertices far from every FP follow the root.

    Returns
    -------
    (V, J) float64, rows summing to 1.
    """
    fp = np.asarray(joint_positions, dtype=np.float64)[1:]
    if radius is None:
        d, _ = cKDTree(fp).query(fp, k=2)
        radius = float(np.median(d[:, 1]))
    d2 = ((vertices[:, None, :] - fp[None, :, :]) ** 2).sum(-1)
    aff = np.exp(-d2 / (2.0 * radius**2))
    w = np.concatenate([np.full((len(vertices), 1), root_weight), aff], axis=1)
    return w / w.sum(axis=1, keepdims=True)
