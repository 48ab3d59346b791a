"""The nose tip goes to the target's most protruding point near it, where the reference's is its
own; the inner brows go to the target's brow ridge, where the reference's forehead has none at
them."""

import dataclasses

import numpy as np

import facerig.method.rules
from devkit.rigs import check_points_moved, height_field
from facerig.method.rig_transfer import TransferredRig
from facerig.method.rules import (
    BROW_CREST_FIT,
    BROW_CREST_REACH,
    BROW_POINTS,
    NOSE_OFF_TIP,
    brows_on_crest,
    canonical_point,
    depth_peak,
    nose_tip_on_peak,
    profile_crest,
    with_canonical_points,
)
from facerig.options import RigOptions
from facerig.references.cache import reference_depth
from facerig.references.registry import load_reference


def _ridge(x, y):
    """A forehead rounded across, rising forward up to a brow ridge at y = 0.3 and falling back
    above it."""
    return -0.3 * x**2 - 0.2 * (y - 0.2) ** 2 + 0.03 * np.exp(-(((y - 0.3) / 0.05) ** 2))


def _brow_crest(image, point):
    return profile_crest(image, point, BROW_CREST_REACH, +1.0, BROW_CREST_FIT)


def _rig(reference, points: dict) -> TransferredRig:
    joints = np.array([points.get(n, reference.joint_positions[j]) for j, n in enumerate(reference.joint_names)])
    return TransferredRig(points, joints)


def test_the_crest_of_a_profile():
    image = height_field(_ridge)
    ys = np.linspace(0.2, 0.4, 20001)
    top = ys[np.argmax(_ridge(0.1, ys))]
    for below in (0.02, 0.06):  # a point on the slope under the ridge, within reach
        found = _brow_crest(image, np.array([0.1, top - below, _ridge(0.1, top - below)]))
        assert abs(found[1] - top) < 0.005 and abs(found[0] - 0.1) < 0.01
        assert abs(found[2] - _ridge(found[0], found[1])) < 1e-3
    # too far below the ridge to reach it: the profile still rises at the span's upper end
    assert _brow_crest(image, np.array([0.1, top - 0.2, 0.0])) is None
    # a forehead rising on, smooth, above the point (the built-in human's): no crest
    rising = height_field(lambda x, y: -0.3 * x**2 - 0.2 * (y - 0.8) ** 2)
    assert _brow_crest(rising, np.array([0.1, 0.3, 0.0])) is None
    # a plateau whose fall behind its most forward point is too small to be a ridge
    flat = height_field(lambda x, y: -0.3 * x**2 - 0.001 * (y - 0.32) ** 2)
    assert _brow_crest(flat, np.array([0.1, 0.3, 0.0])) is None


def test_inner_brows_carried_below_the_ridge_go_up_to_it(monkeypatch):
    reference = load_reference("human")
    src = reference_depth(reference, 160, "face")
    for name in BROW_POINTS:  # the built-in human's forehead has no crest at its inner brows
        own = src.orientation.to_canonical(np.asarray(reference.feature_points[name]).reshape(1, 3))[0]
        assert _brow_crest(src, own) is None
    image = height_field(_ridge)
    ys = np.linspace(0.2, 0.4, 20001)
    top = ys[np.argmax(_ridge(0.12, ys))]
    truth = {n: np.array([0.0, -0.3, 0.0]) + 0.001 * i for i, n in enumerate(reference.feature_points)}
    truth.update({n: np.array([s, top, _ridge(s, top)]) for n, s in zip(BROW_POINTS, (-0.12, 0.12))})
    y = top - 0.7 * BROW_CREST_REACH[1]
    carried = {**truth, **{n: np.array([p[0], y, _ridge(p[0], y)]) for n, p in truth.items() if n in BROW_POINTS}}
    rig = _rig(reference, carried)
    calls, few = [], facerig.method.rules.closest_points_few
    monkeypatch.setattr(
        facerig.method.rules, "closest_points_few", lambda mesh, p: calls.append(len(p)) or few(mesh, p)
    )
    out = brows_on_crest(rig, src, image, reference, RigOptions())
    monkeypatch.undo()
    check_points_moved(out, carried, truth, BROW_POINTS, reference, 1.0, before=0.05, after=0.006)
    assert calls == [2]  # both brows onto the surface at once (each call measures every triangle)
    crest = {n: _brow_crest(image, canonical_point(image, carried, n)) for n in BROW_POINTS}
    each = {n: few(image.mesh_c, c)[0] for n, c in crest.items()}
    one_by_one = with_canonical_points(rig, image, each, reference, "")
    for n in BROW_POINTS:  # the same points as one call a brow, bit for bit
        np.testing.assert_array_equal(out.feature_points[n], one_by_one.feature_points[n])

    # a pinned inner brow stays where it was given
    pinned = brows_on_crest(rig, src, image, reference, RigOptions(pin={"brow_inner_r": carried["brow_inner_r"]}))
    np.testing.assert_array_equal(pinned.feature_points["brow_inner_r"], carried["brow_inner_r"])
    assert np.linalg.norm(pinned.feature_points["brow_inner_l"] - truth["brow_inner_l"]) < 0.006

    # a reference whose inner brows lie on its own ridge keeps them where carried
    ridged = dataclasses.replace(reference, feature_points={**reference.feature_points, **truth})
    kept = brows_on_crest(rig, image, image, ridged, RigOptions())
    for n in BROW_POINTS:
        np.testing.assert_array_equal(kept.feature_points[n], carried[n])


def test_a_nose_tip_carried_off_the_tip_goes_back_to_it():
    reference = load_reference("human")
    image = reference_depth(reference, 160, "face")
    width = image.framing.face_width
    truth = {n: np.asarray(p, dtype=np.float64) for n, p in reference.feature_points.items()}
    tip = image.orientation.to_canonical(truth["nose_tip"].reshape(1, 3))[0]
    assert np.linalg.norm(depth_peak(image, tip[:2], 0.1 * width)[:2] - tip[:2]) <= image.framing.pixel_size
    # onto the nose's side, below and beside the tip
    side = image.framing.xy_to_uv(tip[:2] + np.array([0.04, -0.04]) * width)
    carried = {**truth, "nose_tip": image.surface_points(side.reshape(1, 2))[0]}
    behind = (tip[2] - image.orientation.to_canonical(carried["nose_tip"].reshape(1, 3))[0, 2]) / width
    assert behind > NOSE_OFF_TIP[0]
    rig = _rig(reference, carried)
    out = nose_tip_on_peak(rig, image, image, reference, RigOptions())
    check_points_moved(out, carried, truth, ("nose_tip",), reference, width, before=0.05, after=0.012)
    # carried near the tip, hardly behind it: left where carried
    near = image.framing.xy_to_uv(tip[:2] + np.array([0.01, -0.01]) * width)
    close = {**truth, "nose_tip": image.surface_points(near.reshape(1, 2))[0]}
    assert (tip[2] - image.orientation.to_canonical(close["nose_tip"].reshape(1, 3))[0, 2]) / width < NOSE_OFF_TIP[1]
    kept = nose_tip_on_peak(_rig(reference, close), image, image, reference, RigOptions())
    np.testing.assert_array_equal(kept.feature_points["nose_tip"], close["nose_tip"])

    # a pinned nose tip stays where it was given
    pinned = nose_tip_on_peak(rig, image, image, reference, RigOptions(pin={"nose_tip": carried["nose_tip"]}))
    np.testing.assert_array_equal(pinned.feature_points["nose_tip"], carried["nose_tip"])
    # a reference whose nose tip is not its most protruding point keeps it where carried
    off = dataclasses.replace(reference, feature_points={**reference.feature_points, "nose_tip": carried["nose_tip"]})
    kept = nose_tip_on_peak(rig, image, image, off, RigOptions())
    np.testing.assert_array_equal(kept.feature_points["nose_tip"], carried["nose_tip"])
