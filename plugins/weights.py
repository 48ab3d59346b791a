"""Built-in weight-transfer methods (paper, §3: both give similar results).

Each is a :data:`facerig.hookspecs.WeightMethod`: it takes the reference's dense ``(V_ref, J)``
weights, the three reference vertices of the triangle each target vertex landed in, the
barycentric coordinates of the landing point and its distances to those vertices, and returns
``(V_target, J)`` weights (not yet pruned).
"""

import numpy as np

from facerig.hookspecs import WeightMethod, hookimpl


def barycentric(reference_weights, corners, barycentric, distances):
    """Barycentric interpolation of the three corner weights."""
    return np.einsum("vk,vkj->vj", barycentric, reference_weights[corners])


def inverse_distance(reference_weights, corners, barycentric, distances, power: float = 2.0):
    """Inverse-distance weighting of the three corner weights (a corner hit exactly wins)."""
    d = np.maximum(distances, 1e-12)
    w = d**-power
    w /= w.sum(axis=1, keepdims=True)
    return np.einsum("vk,vkj->vj", w, reference_weights[corners])


@hookimpl
def facerig_weight_methods() -> dict[str, WeightMethod]:
    return {"barycentric": barycentric, "idw": inverse_distance}
