"""Naive skin weights: Gaussian falloff of straight-line distance to each feature point.

This is the baseline that authored weights are measured against (``author_weights(...,
method="gaussian")``), and the weights of quick stand-in references (procedural samples, the
ICT test rigs). It ignores the surface: upper and lower lips share weights across the mouth
opening, which proper authoring (:mod:`facerig.references.authoring`) avoids.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree


def nearest_gaps(points: np.ndarray) -> np.ndarray:
    """(F,) distance from each point to its nearest other point."""
    d, _ = cKDTree(points).query(points, k=2)
    return d[:, 1]


def falloff_weights(vertices: np.ndarray, points: np.ndarray, sigma=None, root_level: float = 2.0) -> np.ndarray:
    """Dense ``(V, 1 + F)`` weights: column 0 is the root, then one column per feature point.

    Parameters
    ----------
    vertices : (V, 3) array
    points : (F, 3) array
        Feature point positions.
    sigma : float or (F,) array, optional
        Gaussian radius of every FP, or of each; by default the median distance from each FP
        to its nearest other FP.
    root_level : float
        The root gets the constant affinity an FP has at ``root_level`` radii, so that vertices
        far from every FP follow the root.

    Returns
    -------
    (V, 1 + F) float64, rows summing to 1.
    """
    p = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    if sigma is None:
        sigma = float(np.median(nearest_gaps(p)))
    sigma = np.broadcast_to(np.asarray(sigma, dtype=np.float64), (len(p),))
    d2 = ((np.asarray(vertices, dtype=np.float64)[:, None, :] - p[None]) ** 2).sum(-1)
    aff = np.exp(-0.5 * d2 / sigma[None] ** 2)
    w = np.concatenate([np.full((len(aff), 1), np.exp(-0.5 * root_level**2)), aff], axis=1)
    return w / w.sum(axis=1, keepdims=True)
