"""On a weak registration the two faces' eye pits are matched as landmarks: a registration of
few landmarks can leave an eye without one, and the warp then carries the reference's eye to
where the reference has it (onto the target's brow) instead of the target's own."""

from dataclasses import replace

import numpy as np
import pytest

from facerig.method.depth import WINDOW_HALF_SIZE, DepthImage, Framing, frontal_depth
from facerig.method.orient import orientation
from facerig.method.register import (
    EYE_PIT_REACH,
    EYE_PIT_SUPPORT,
    FRAME_UV,
    LandmarkPairs,
    eye_pit_pairs,
    own_pits,
    reference_own_pits,
    with_pairs,
)

N = 128


def _image(sockets_y: float | None, groove: bool = False) -> DepthImage:
    """A synthetic face window of face width W = 1 (canonical x, y in units of W, the nose tip at
    the centre): a rounded face with two eye sockets at ``(+-0.22, sockets_y)`` (none: ``None``),
    with ``groove`` joined by a crease (the ends of a mouth line)."""
    t = (np.arange(N) + 0.5) / N * 2.0 * WINDOW_HALF_SIZE - WINDOW_HALF_SIZE
    x, y = t[None, :].repeat(N, axis=0), t[::-1, None].repeat(N, axis=1)
    depth = 0.3 * (x**2 + y**2)
    if sockets_y is not None:
        for ex in (-0.22, 0.22):
            depth = depth + 0.02 * np.exp(-((x - ex) ** 2 + (y - sockets_y) ** 2) / 0.08**2)
        if groove:
            across = np.exp(-(np.maximum(np.abs(x) - 0.22, 0.0) ** 2) / 0.05**2)
            depth = depth + 0.08 * np.exp(-(((y - sockets_y) / 0.08) ** 2)) * across
    framing = Framing((0.0, 0.0), WINDOW_HALF_SIZE, 1.0, N)
    mask = np.ones(depth.shape, bool)
    return DepthImage(depth, mask, np.zeros(depth.shape, np.int64), np.zeros((N, N, 3)), framing, orientation())


def _frame_pairs() -> LandmarkPairs:
    """The step-0 landmarks only: the frames' corners and edge midpoints, and the nose tips."""
    uv = np.vstack([FRAME_UV, [[0.5, 0.5]]])
    s3 = np.full((len(uv), 3), np.nan)
    return LandmarkPairs(uv, uv.copy(), s3, s3.copy(), np.full(len(uv), -1))


def _uv(image: DepthImage, xy) -> np.ndarray:
    return image.framing.xy_to_uv(np.array(xy, dtype=np.float64))


def test_the_eye_pits_of_both_faces_are_a_landmark_pair_each():
    src, tgt = _image(0.35), _image(0.25)
    found = eye_pit_pairs(src, tgt, _frame_pairs())
    assert found is not None
    s_uv, t_uv = found
    tol = 2.0 / N  # two pixels
    np.testing.assert_allclose(s_uv, _uv(src, [(-0.22, 0.35), (0.22, 0.35)]), atol=tol)
    np.testing.assert_allclose(t_uv, _uv(tgt, [(-0.22, 0.25), (0.22, 0.25)]), atol=tol)
    # appended to the pairs, re-projected on both surfaces, as frame landmarks
    pairs = with_pairs(_frame_pairs(), src, tgt, s_uv, t_uv)
    assert len(pairs) == len(FRAME_UV) + 3
    np.testing.assert_array_equal(pairs.target_2d[-2:], t_uv)
    assert pairs.on_surface[-2:].all() and (pairs.step[-2:] == -1).all()


def test_no_pits_a_mouth_line_or_pits_out_of_reach_are_no_landmarks():
    src = _image(0.35)
    assert eye_pit_pairs(src, _image(None), _frame_pairs()) is None
    assert eye_pit_pairs(_image(None), src, _frame_pairs()) is None
    # a window placed by the eye pits has them matched already
    by_eyes = _image(0.25)
    by_eyes = DepthImage(
        by_eyes.depth,
        by_eyes.mask,
        by_eyes.triangle,
        by_eyes.points,
        replace(by_eyes.framing, width_from="eyes"),
        by_eyes.orientation,
    )
    assert eye_pit_pairs(src, by_eyes, _frame_pairs()) is None
    # the two ends of one crease are a mouth line's, not eyes
    assert eye_pit_pairs(src, _image(0.25, groove=True), _frame_pairs()) is None
    # pits farther from where the registration sends the reference's are other features
    miss = 0.1 / (2.0 * WINDOW_HALF_SIZE)  # of the window's width
    assert eye_pit_pairs(src, _image(0.25), _frame_pairs(), reach=0.8 * miss) is None
    assert eye_pit_pairs(src, _image(0.25), _frame_pairs(), reach=1.2 * miss) is not None
    assert EYE_PIT_REACH > 1.2 * miss


def test_an_eye_the_registration_found_landmarks_on_keeps_them():
    src, tgt = _image(0.35), _image(0.25)
    width = 2.0 * WINDOW_HALF_SIZE

    def with_landmark_at(xy):
        pairs = _frame_pairs()
        uv = _uv(tgt, [xy])
        return with_pairs(pairs, src, tgt, uv, uv)

    # a landmark by the subject's left eye: only the right eye's pits are matched
    near = with_landmark_at((0.22 + 0.5 * EYE_PIT_SUPPORT * width, 0.25))
    s_uv, t_uv = eye_pit_pairs(src, tgt, near)
    np.testing.assert_allclose(t_uv, _uv(tgt, [(-0.22, 0.25)]), atol=2.0 / N)
    np.testing.assert_allclose(s_uv, _uv(src, [(-0.22, 0.35)]), atol=2.0 / N)
    # farther than the support, it is not the eye's
    assert len(eye_pit_pairs(src, tgt, with_landmark_at((0.22 + 1.5 * EYE_PIT_SUPPORT * width, 0.25)))[1]) == 2
    # a landmark by each eye: nothing to add
    both = with_pairs(near, src, tgt, _uv(tgt, [(-0.2, 0.27)]), _uv(tgt, [(-0.2, 0.27)]))
    assert eye_pit_pairs(src, tgt, both) is None


@pytest.fixture(scope="module")
def lowered_eyes():
    """A labelled procedural face whose eyes and brows lie lower than the reference's, its depth
    image, the reference's and a weak registration: landmarks on the nose, the mouth and the
    chin only (none on the eyes)."""
    from devkit.procedural import HUMAN, procedural_head, procedural_reference
    from facerig.references.cache import reference_depth

    reference = procedural_reference()
    mesh, truth = procedural_head(params=replace(HUMAN, eye_y=1.7, brow_height=3.6), subdivisions=5)
    src = reference_depth(reference, 160, "face")
    tgt = frontal_depth(mesh, 160, nose_tip=truth["nose_tip"])
    names = ["nose_tip", "mouth_corner_r", "mouth_corner_l", "chin", "nostril_r", "nostril_l"]
    s_uv = np.vstack([FRAME_UV, src.uv_of(np.array([reference.feature_points[n] for n in names]))])
    t_uv = np.vstack([FRAME_UV, tgt.uv_of(np.array([truth[n] for n in names]))])
    s3, t3 = np.full((len(s_uv), 3), np.nan), np.full((len(t_uv), 3), np.nan)
    s3[len(FRAME_UV) :] = src.surface_points(s_uv[len(FRAME_UV) :])
    t3[len(FRAME_UV) :] = tgt.surface_points(t_uv[len(FRAME_UV) :])
    pairs = LandmarkPairs(s_uv, t_uv, s3, t3, np.full(len(s_uv), -1))
    return reference, mesh, truth, src, tgt, pairs


def test_eyes_a_weak_registration_left_on_the_brow_come_back_to_the_targets_eyes(lowered_eyes):
    from facerig.method.rig_transfer import fit_warp, transfer_rig
    from facerig.method.symmetry import eye_pit_landmarks
    from facerig.options import RigOptions

    reference, mesh, truth, src, tgt, pairs = lowered_eyes
    options = RigOptions()
    width = tgt.framing.face_width
    eyes = [f"{p}_{s}" for p in ("eye_inner", "eye_outer", "eyelid_upper") for s in "rl"]

    def errors(landmarks):
        warp = fit_warp(landmarks, reference, options, src, tgt)
        rig = transfer_rig(warp, landmarks, mesh, reference, options, src, tgt)
        return np.array([np.linalg.norm(rig.feature_points[n] - truth[n]) / width for n in eyes])

    before = errors(pairs)
    anchored = eye_pit_landmarks(pairs, src, tgt, options)
    assert len(anchored) == len(pairs) + 2
    after = errors(anchored)
    # carried at the reference's height, the eyes lay up to 0.07 W off (up on the lids, the
    # outer corners on the brow); the pits bring every eye point within 0.02 W
    assert before.max() > 0.05, before
    assert after.max() < 0.02, after


def test_a_references_own_eye_pits_are_found_once_per_image(monkeypatch):
    import facerig.method.register as register

    src, tgt = _image(0.35), _image(0.25)
    calls = []
    found = register.eye_pits
    monkeypatch.setattr(register, "eye_pits", lambda *a, **k: calls.append(1) or found(*a, **k))
    first = eye_pit_pairs(src, tgt, _frame_pairs())
    again = eye_pit_pairs(src, tgt, _frame_pairs())
    assert len(calls) == 3  # the reference's once, the target's each time
    np.testing.assert_array_equal(first[0], again[0])
    np.testing.assert_array_equal(reference_own_pits(src), own_pits(src))
