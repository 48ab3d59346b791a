"""A nose that overhangs a long upper lip (the ogre's ball nose): its base is matched, and the
reference's nostrils and nose tip are placed by it, not carried onto the lip."""

from dataclasses import replace

import numpy as np
import pytest

from devkit.clients import shared_file
from devkit.procedural import HUMAN, procedural_head
from facerig.method.depth import WINDOW_HALF_SIZE, DepthImage, Framing, frontal_depth
from facerig.method.orient import orientation
from facerig.method.register import (
    NOSE_BASE_LIP_RATIO,
    NOSE_BASE_MISS,
    NOSE_BASE_RADIUS,
    NOSE_BASE_SIDE,
    LandmarkPairs,
    nose_base,
    nose_base_pairs,
    reference_nose_base,
    upper_lip,
    with_pairs,
    without,
)
from facerig.references.registry import load_reference

RESOLUTION = 160


def _head(**params):
    mesh, truth = procedural_head(params=replace(HUMAN, **params), subdivisions=4)
    return mesh, truth, frontal_depth(mesh, RESOLUTION, nose_tip=truth["nose_tip"])


def _ball_image(radius: float, n: int = 128, drop: float = 0.0, mouth: float = 0.45) -> DepthImage:
    """A face front (1 W wide, the window 1.56 W) with a half ball of ``radius`` (of W) on the
    nose candidate, a mouth crease ``mouth`` (of W) below it, and everything under the ball's
    centre ``drop`` (of W) deeper."""
    framing = Framing((0.0, 0.0), WINDOW_HALF_SIZE, 1.0, n, nose_uv=(0.5, 0.5))
    rows, cols = np.mgrid[0:n, 0:n].astype(np.float64)
    xy = framing.uv_to_xy(framing.pixel_to_uv(np.stack([rows, cols], axis=-1)))
    x, y = xy[..., 0], xy[..., 1]
    depth = 0.3 + 0.02 * np.exp(-(((y + mouth) / 0.02) ** 2)) + drop * (y < 0)
    if radius > 0:
        depth = depth - radius * np.sqrt(np.clip(1.0 - (x**2 + y**2) / radius**2, 0.0, None))
    mask = np.ones((n, n), bool)
    points = np.zeros((n, n, 3))
    return DepthImage(depth / (2 * WINDOW_HALF_SIZE), mask, np.zeros((n, n), np.int64), points, framing, orientation())


def test_a_references_nose_base_is_found_once_per_image():
    image = _ball_image(0.13)
    kept = reference_nose_base(image)
    np.testing.assert_array_equal(kept, nose_base(image))
    assert reference_nose_base(image) is kept
    assert reference_nose_base(_ball_image(0.0)) is None  # none is kept too


def test_a_ball_noses_base_is_its_lower_outline():
    radius = 0.13  # its lower edge above where the mouth line is looked for (0.15 W)
    image = _ball_image(radius)
    base = nose_base(image)
    assert base is not None and np.isfinite(base).all()
    pixel = 1.0 / image.face_scale_px
    for (u, v), side in zip(base, (-NOSE_BASE_SIDE, 0.0, NOSE_BASE_SIDE), strict=True):
        x, y = image.framing.uv_to_xy(np.array([u, v]))
        assert x == pytest.approx(side, abs=pixel)
        # the ball's lower edge in that column, to a pixel or two
        assert y == pytest.approx(-np.sqrt(radius**2 - side**2), abs=2.5 * pixel)
    # a nose that does not rise off the face has none
    assert nose_base(_ball_image(0.0)) is None


def _grid_pairs(image: DepthImage, push: float) -> LandmarkPairs:
    """Landmark pairs of ``image`` with itself on a grid, those more than 0.02 below the nose
    candidate carried ``push`` (normalised) lower."""
    u, v = np.meshgrid(np.linspace(0.05, 0.95, 13), np.linspace(0.05, 0.95, 13))
    source = np.column_stack([u.ravel(), v.ravel()])
    target = source.copy()
    target[source[:, 1] < image.framing.nose_uv[1] - 0.02, 1] -= push
    points = np.zeros((len(source), 3))
    return LandmarkPairs(source, target, points, points, np.full(len(source), 3))


def _nostrils(image: DepthImage) -> np.ndarray:
    # just under the base's sides, as a reference's are
    return nose_base(image)[[0, 2]] - [0.0, 0.01]


#: The reference's upper lip (nose tip to mouth line, of W) and a long one, the ogre's share of
#: it (1.6 times the cartoon's).
SHORT_LIP, LONG_LIP = 0.28, 0.45


def test_the_upper_lip_is_the_nose_tip_to_the_mouth_line():
    pixel = 2 * WINDOW_HALF_SIZE / 128  # of W
    for lip in (SHORT_LIP, LONG_LIP):
        assert upper_lip(_ball_image(0.13, mouth=lip)) == pytest.approx(lip, abs=2 * pixel)
        assert upper_lip(_ball_image(0.13, mouth=lip), reference=True) == pytest.approx(lip, abs=2 * pixel)


def test_nostrils_the_registration_leaves_in_place_are_not_moved():
    src, tgt = _ball_image(0.13, mouth=SHORT_LIP), _ball_image(0.13, mouth=LONG_LIP)
    assert nose_base_pairs(src, tgt, _grid_pairs(tgt, 0.0), _nostrils(src)) is None
    # nor carried lower by a fifth of the miss allowed
    small = 0.2 * NOSE_BASE_MISS / (2 * WINDOW_HALF_SIZE)
    assert nose_base_pairs(src, tgt, _grid_pairs(tgt, small), _nostrils(src)) is None


def test_nostrils_carried_below_the_base_are_placed_on_it_and_contradicting_landmarks_dropped():
    src, tgt = _ball_image(0.13, mouth=SHORT_LIP), _ball_image(0.13, mouth=LONG_LIP)
    pairs = _grid_pairs(tgt, 0.08)
    found = nose_base_pairs(src, tgt, pairs, _nostrils(src))
    assert found is not None
    np.testing.assert_allclose(found.source_uv, nose_base(src))
    np.testing.assert_allclose(found.target_uv, nose_base(tgt))
    # each keeps its offset from the base: here, where it was
    np.testing.assert_allclose(found.placed_uv, _nostrils(tgt))
    # the pushed landmarks beside the base are dropped, and only those
    near = np.linalg.norm(pairs.source_2d[:, None] - found.source_uv[None], axis=2).min(axis=1)
    pushed = pairs.target_2d[:, 1] != pairs.source_2d[:, 1]
    assert found.drop.any()
    np.testing.assert_array_equal(found.drop, pushed & (near * 2 * WINDOW_HALF_SIZE <= NOSE_BASE_RADIUS))
    merged = with_pairs(without(pairs, found.drop), src, tgt, found.source_uv, found.target_uv)
    assert len(merged) == len(pairs) - found.drop.sum() + 3


def test_nostrils_carried_below_the_base_of_a_face_with_the_references_upper_lip_are_left():
    # the same miss on a face of the reference's proportions (an upper lip shorter than
    # NOSE_BASE_LIP_RATIO times the reference's) is the base's reading, not the warp's: left
    src = _ball_image(0.13, mouth=SHORT_LIP)
    for lip in (SHORT_LIP, 0.97 * NOSE_BASE_LIP_RATIO * SHORT_LIP):
        tgt = _ball_image(0.13, mouth=lip)
        assert nose_base_pairs(src, tgt, _grid_pairs(tgt, 0.08), _nostrils(src)) is None, lip
    tgt = _ball_image(0.13, mouth=1.05 * NOSE_BASE_LIP_RATIO * SHORT_LIP)
    assert nose_base_pairs(src, tgt, _grid_pairs(tgt, 0.08), _nostrils(src)) is not None


@pytest.mark.slow
def test_ogre_nostrils_and_nose_tip_are_on_its_ball_nose():
    # the ogre's ball nose: its front at z = 4.0 to 4.1, its lower outline at y = 27.6 (27.75 at
    # 0.1 W to the sides), its upper lip down to the mouth line at y = 26.3; from the cartoon
    # its nostrils were carried onto the lip (y = 27.3) and its tip onto the ball's underside
    # (z = 3.6)
    from facerig.method.load import load_mesh
    from facerig.rig import rig_face

    mesh = load_mesh(shared_file("data", "faces", "ogre_head.obj"))
    fp = rig_face(mesh, load_reference("cartoon"), resolution=256, min_confidence=0.0).feature_points
    assert fp["nose_tip"][2] > 3.9
    for name in ("nostril_r", "nostril_l"):
        assert 27.5 < fp[name][1] < fp["nose_tip"][1], name
    # the mouth corners at the mouth's ends, below
    assert fp["mouth_corner_l"][0] - fp["mouth_corner_r"][0] > 2.0
    assert max(fp[n][1] for n in ("mouth_corner_r", "mouth_corner_l")) < 26.6
