"""Every rig carries a confidence; below a threshold it is refused, above a second one it warns."""

import numpy as np
import pytest

from devkit.procedural import procedural_head, procedural_reference
from facerig import rig_face
from facerig.confidence import WARN_CONFIDENCE, Confidence, RigRefused, _loo_residuals, check_confidence, twin
from facerig.errors import InputError
from facerig.method.register import warp_2d


@pytest.fixture(scope="module")
def reference():
    return procedural_reference(None, "human", subdivisions=5)


@pytest.fixture(scope="module")
def head():
    return procedural_head(7, "human", subdivisions=5)


def test_check_confidence_refuses_warns_or_passes():
    fp = {"nose_tip": 0.9, "chin": 0.2, "jaw_r": 0.4, "jaw_l": 0.5}
    with pytest.raises(RigRefused, match="could not be registered.*upside down"):
        check_confidence(Confidence(0.1, fp), 0.3, 0.6, ("upside down",), "head.obj")
    (warning,) = check_confidence(Confidence(0.45, fp), 0.3, 0.6)
    assert "low confidence 0.45" in warning and "chin 0.20" in warning
    assert check_confidence(Confidence(0.8, fp), 0.3, 0.6) == ()
    assert check_confidence(None) == ()
    assert check_confidence(Confidence(0.1, fp), 0.0, 0.0) == ()
    with pytest.raises(RigRefused, match="confidence 0.019 is below 0.020;"):  # never "0.02 below 0.02"
        check_confidence(Confidence(0.0195, fp), 0.02, 0.3)
    (warning,) = check_confidence(Confidence(0.2996, fp), 0.02, 0.3)
    assert "low confidence 0.300 (below 0.300)" not in warning and "low confidence 0.2996 (below 0.3000)" in warning


def test_twins_pair_left_and_right():
    assert twin("eye_outer_r") == "eye_outer_l" and twin("jaw_l") == "jaw_r" and twin("chin") is None


def test_leave_one_out_residuals_match_refitting():
    rng = np.random.default_rng(0)
    s = rng.random((25, 2))
    t = s + 0.02 * rng.standard_normal((25, 2))
    loo = _loo_residuals(s, t, 1e-4)
    keep = np.arange(25) != 3
    refit = warp_2d(s[keep], t[keep], 1e-4)(s[3:4])[0]
    assert abs(loo[3] - np.linalg.norm(refit - t[3])) < 1e-9


def test_a_good_rig_is_confident_and_the_report_says_so(reference, head):
    mesh, _ = head
    result = rig_face(mesh, reference, resolution=256)
    c = result.confidence
    assert c.overall >= WARN_CONFIDENCE and set(c.feature_points) == set(reference.feature_points)
    assert all(0.0 <= v <= 1.0 for v in c.feature_points.values())
    report = result.report()["confidence"]
    assert report["overall"] == c.overall and report["feature_points"]["nose_tip"] == c.feature_points["nose_tip"]


@pytest.mark.parametrize("axes", [dict(facing="-z", up="+y"), dict(facing="+z", up="-y")])
def test_a_back_of_the_head_or_upside_down_rig_never_passes_silently(reference, head, axes):
    mesh, _ = head
    # refused (exit 2 on the command line) by the confidence or when not even the registration
    # holds, or kept with a low-confidence warning
    try:
        kept = rig_face(mesh, reference, resolution=256, min_confidence=0.0, **axes)
    except InputError as exc:  # by the confidence, or already by the face check
        assert "could not be registered" in str(exc) or "no face found" in str(exc)
    else:
        assert kept.confidence.overall < WARN_CONFIDENCE and any("confidence" in w for w in kept.warnings)


def test_a_body_without_its_head_is_refused():
    """A non-face of the calibration corpus: neck, torso, arms and legs, no head."""
    from devkit.corpus import procedural_body
    from facerig.mesh import FaceMesh
    from facerig.references.registry import load_reference

    parts = procedural_body(procedural_head(1, "human", subdivisions=4)[0], 1)
    offsets = np.cumsum([0] + [len(v) for _, v, _ in parts])[:-1]
    body = FaceMesh(
        np.concatenate([v for _, v, _ in parts]), np.concatenate([t + o for (_, _, t), o in zip(parts, offsets)])
    )
    with pytest.raises(InputError, match="could not be registered|no face found"):
        rig_face(body, load_reference("human"), resolution=256)


def test_given_axes_are_vouched_for_by_the_registration_alone():
    """The overall model reads the pose search's margin without the prior only when the axes
    were given: a searched pose keeps its prior (assets are authored in their file's axes)."""
    from facerig.confidence import overall_confidence

    given = {"given": 1.0, "raw_margin": -0.3, "margin": 0.2}
    searched = {**given, "given": 0.0}
    assert overall_confidence(0.5, 1.0, pose_signals=given) < 0.25 * overall_confidence(0.5, 1.0, pose_signals=searched)
    better = {"given": 1.0, "raw_margin": 0.3, "margin": 0.8}
    assert overall_confidence(0.5, 1.0, pose_signals=better) > overall_confidence(0.5, 1.0, pose_signals=searched)
    assert overall_confidence(0.5, 0.5, rig_coefficients=None) == 0.25  # the product, without a model


def test_the_sample_face_given_upside_down_never_passes_silently():
    """``--up=-y`` on the built-in sample face (which looks along +z with +y up): the face check
    passes it (its features still read as a face's) and the given frame keeps its prior over
    the upright one, but it registers 0.33 worse than the upright frame. Its confidence is far
    below the warning's: 0.04, warned, with the built-in human's nostrils below the nostrils'
    outer ends (refused at 0.003 with them at the wing's outer edge; only warned, at 0.065,
    when the prior alone vouched for given axes)."""
    from facerig import load_mesh
    from facerig.io.resources import data_dir
    from facerig.references.registry import load_reference

    mesh = load_mesh(data_dir("samples") / "face.ply")
    try:
        result = rig_face(mesh, load_reference("human"), resolution=192, facing="+z", up="-y")
    except RigRefused as refused:
        assert "could not be registered" in str(refused)
        return
    assert result.confidence.overall < 0.1
    assert any("low confidence" in w for w in result.report()["warnings"])
