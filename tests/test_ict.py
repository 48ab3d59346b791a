"""The whole method on faces built from the ICT Face Model (needs ../shared; skipped without it).

Every target is re-meshed (another topology and density), scaled and moved, so the method can
only use the shape. The truth is the FP of the face before re-meshing. The full measurement is
``benchmarks/accuracy.py``; these are a few of its cases with bounds it meets with a margin.
"""

import numpy as np
import pytest

from devkit.datasets import ict_face, ict_reference
from devkit.remesh import remesh
from facerig import rig_face
from facerig.conventions import FP_NAMES

pytestmark = pytest.mark.slow

#: Bound on the paper's metric (sum of the 20 FP errors / bounding-box diagonal) for random
#: identities rigged from the reference of the same crop: the three cases below measure 0.130,
#: 0.136 and 0.130 (at 512^2, December 2026); the bound is 1.5 times the largest. (The paper's
#: best face scores 1.17; benchmarks/accuracy.py measures the whole distribution.)
METRIC_BOUND = 0.20
#: Worst single feature point of those cases: measured 0.018 to 0.024 of the diagonal.
FP_BOUND = 0.036


@pytest.fixture(scope="module")
def references(model):
    return {crop: ict_reference(model, crop) for crop in ("face", "whole")}


def _place(mesh, points, scale, offset):
    moved = mesh.with_vertices(mesh.vertices * scale + offset)
    return moved, {k: np.asarray(v) * scale + offset for k, v in points.items()}


def _errors(result, truth, diagonal):
    return np.array([np.linalg.norm(result.feature_points[n] - truth[n]) for n in FP_NAMES]) / diagonal


@pytest.mark.parametrize("crop, triangles, scale", [("face", 12000, 37.0), ("whole", 6000, 0.02)])
def test_remeshed_reference_itself(references, crop, triangles, scale):
    ref = references[crop]
    target, truth = _place(
        remesh(ref.mesh, triangles, seed=11), ref.feature_points, scale, np.array([5.0, -3.0, 2.0]) * scale
    )
    result = rig_face(target, ref)
    err = _errors(result, truth, target.diagonal)
    worst = FP_NAMES[int(err.argmax())]
    # measured 0.27 % (face) and 0.58 % (whole head) at worst; the README promises under 1 %
    assert err.max() < 0.01, f"{worst} is {100 * err.max():.2f} % of the diagonal away"
    assert result.weights.shape == (target.n_vertices, 21)


@pytest.mark.parametrize("index, crop, triangles", [(1, "face", 8000), (2, "whole", 15000), (3, "face", 3000)])
def test_random_identities_meet_the_bound(model, references, index, crop, triangles):
    rng = np.random.default_rng([2024, index])
    expression = {"jawOpen": 0.3, "mouthSmile_L": 0.5} if index == 2 else None
    face, truth = ict_face(model, identity=rng.standard_normal(100), expression=expression, crop=crop)
    scale = float(10 ** rng.uniform(-2, 2))
    target, truth = _place(remesh(face, triangles, seed=index), truth, scale, rng.uniform(-50, 50, 3) * scale)
    result = rig_face(target, references[crop])
    err = _errors(result, truth, target.diagonal)
    assert err.sum() < METRIC_BOUND, f"metric {err.sum():.3f}, worst {FP_NAMES[int(err.argmax())]}"
    assert err.max() < FP_BOUND, f"{FP_NAMES[int(err.argmax())]} is {100 * err.max():.2f} % of the diagonal away"
    assert len(result.landmarks) >= 40  # measured 59 to 103


def test_mouth_corners_carried_onto_a_lip_slide_onto_the_mouth_line(model):
    # the built-in human registers an ICT face on many landmarks (42, not a weak registration)
    # and carries the corners up onto the upper lip, 0.9 and 1.1 % of the diagonal off: off
    # the mouth line, they slide to its ends (0.17 and 0.58 %)
    from facerig.method.symmetry import AGREED_BELOW_LANDMARKS
    from facerig.references.registry import load_reference

    rng = np.random.default_rng([2024, 3])
    face, truth = ict_face(model, identity=rng.standard_normal(100), crop="face")
    target = remesh(face, 3000, seed=3)
    result = rig_face(target, load_reference("human"))
    assert result.quality.landmarks_on_surface >= AGREED_BELOW_LANDMARKS
    for n in ("mouth_corner_r", "mouth_corner_l"):
        err = np.linalg.norm(result.feature_points[n] - truth[n]) / target.diagonal
        assert err < 0.008, f"{n} is {100 * err:.2f} % of the diagonal away"
