"""Left/right repair of feature points: which twin is wrong is read from the layout of the other
feature points, not only from the confidence."""

import numpy as np
import trimesh

from facerig.confidence import Confidence
from facerig.mesh import FaceMesh
from facerig.method.depth import Framing
from facerig.method.pose import SymmetryPlane, given_pose
from facerig.method.rig_transfer import TransferredRig
from facerig.method.symmetry import SYMMETRY_AGREED_TOLERANCE, layout_residuals, reference_plane, symmetric_pins
from facerig.options import RigOptions

#: A symmetric layout of feature points on the unit sphere (x to the subject's left).
LAYOUT = {
    "brow_outer_r": (-0.5, 0.45),
    "brow_outer_l": (0.5, 0.45),
    "eye_outer_r": (-0.45, 0.25),
    "eye_outer_l": (0.45, 0.25),
    "eye_inner_r": (-0.15, 0.25),
    "eye_inner_l": (0.15, 0.25),
    "mouth_corner_r": (-0.25, -0.4),
    "mouth_corner_l": (0.25, -0.4),
    "nose_tip": (0.0, 0.0),
    "chin": (0.0, -0.7),
}


def _on_sphere(x: float, y: float) -> np.ndarray:
    return np.array([x, y, np.sqrt(1.0 - x * x - y * y)])


class _Image:  # the face window of the target's depth image: 2 units wide
    framing = Framing((0.0, 0.0), 1.0, 2.0, 64)


def _case():
    s = trimesh.creation.icosphere(3)
    mesh = FaceMesh(np.asarray(s.vertices), np.asarray(s.faces))
    reference = {n: _on_sphere(*xy) for n, xy in LAYOUT.items()}
    target = dict(reference)
    target["eye_outer_l"] = _on_sphere(0.45, 0.55)  # on the brow: 0.3 above its place
    plane = SymmetryPlane(np.array([1.0, 0.0, 0.0]), 0.0, 0.001)
    return mesh, reference, target, given_pose(np.eye(3), symmetry=plane)


def test_the_twin_the_other_points_disagree_with_is_repaired_even_when_more_confident():
    mesh, reference, target, pose = _case()
    rig = TransferredRig(target, None)
    # the wrong twin looks surer than the right one: the confidence alone would move the right one
    sure = Confidence(0.5, {n: 0.5 for n in target} | {"eye_outer_l": 0.8, "eye_outer_r": 0.3})
    residuals = layout_residuals(target, reference, ("eye_outer_r", "eye_outer_l"))
    assert residuals[1] > 10 * residuals[0]
    pins = symmetric_pins(rig, sure, pose, mesh, _Image, RigOptions(), reference)
    assert set(pins) == {"eye_outer_l"}
    np.testing.assert_allclose(pins["eye_outer_l"], reference["eye_outer_l"], atol=0.05)
    # without the reference's layout the less confident twin is moved, as before
    assert set(symmetric_pins(rig, sure, pose, mesh, _Image, RigOptions())) == {"eye_outer_r"}


def test_a_smaller_asymmetry_is_repaired_only_on_a_weak_registration_when_layout_and_confidence_agree():
    mesh, reference, target, pose = _case()
    target["eye_outer_l"] = _on_sphere(0.45, 0.39)  # 0.14 above: 7 % of the window
    rig = TransferredRig(target, None)
    agreeing = Confidence(0.5, {n: 0.5 for n in target} | {"eye_outer_l": 0.1})
    weak = SYMMETRY_AGREED_TOLERANCE  # the tolerance a weak registration is repaired from
    assert set(symmetric_pins(rig, agreeing, pose, mesh, _Image, RigOptions(), reference, weak)) == {"eye_outer_l"}
    # not on a registration of many landmarks
    assert symmetric_pins(rig, agreeing, pose, mesh, _Image, RigOptions(), reference) == {}
    disagreeing = Confidence(0.5, {n: 0.5 for n in target} | {"eye_outer_r": 0.1})
    assert symmetric_pins(rig, disagreeing, pose, mesh, _Image, RigOptions(), reference, weak) == {}
    unsure = Confidence(0.5, {n: 0.5 for n in target})
    assert symmetric_pins(rig, unsure, pose, mesh, _Image, RigOptions(), reference, weak) == {}


def test_the_reference_plane_is_fitted_to_its_twins():
    class Reference:
        feature_points = {n: _on_sphere(*xy) + [0.25, 0.0, 0.0] for n, xy in LAYOUT.items()}

    plane = reference_plane(Reference)
    np.testing.assert_allclose(np.abs(plane.normal), [1.0, 0.0, 0.0], atol=1e-9)
    assert abs(plane.offset * plane.normal[0] - 0.25) < 1e-9
