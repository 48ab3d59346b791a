"""The built-in human's feature points sit where the convention defines them."""

import numpy as np
import pytest

from facerig.references.registry import resolve_reference


@pytest.fixture(scope="module")
def human():
    return resolve_reference("human")[0]


def _midline(ref, tol=1e-3):
    skin = np.unique(ref.mesh.triangles[ref.mesh.part_mask(("skin",))])
    v = ref.mesh.vertices
    return skin[np.abs(v[skin, 0]) < tol]


def test_nose_tip_is_the_noses_most_protruding_point(human):
    # MPEG-4 9.3, Multi-PIE 30: the pronasale (the reference faces +z)
    mid = _midline(human)
    tip = human.mesh.vertices[mid[np.argmax(human.mesh.vertices[mid, 2])]]
    np.testing.assert_allclose(human.feature_points["nose_tip"], tip, atol=1e-6)


@pytest.mark.parametrize("side", ["r", "l"])
def test_brow_tail_lies_beyond_the_eye_corner_on_the_nostril_eye_line(human, side):
    fp = {k: np.asarray(p)[:2] for k, p in human.feature_points.items()}  # the frontal view
    nostril, eye, brow = fp[f"nostril_{side}"], fp[f"eye_outer_{side}"], fp[f"brow_outer_{side}"]
    assert abs(brow[0]) > abs(eye[0]) + 0.05 * np.linalg.norm(fp["eye_outer_l"] - fp["eye_outer_r"])
    d = (eye - nostril) / np.linalg.norm(eye - nostril)
    off_line = abs(d[0] * (brow - nostril)[1] - d[1] * (brow - nostril)[0])
    assert off_line < 0.02 * np.linalg.norm(fp["eye_outer_l"] - fp["eye_outer_r"])
