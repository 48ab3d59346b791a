"""A chin carried under the chin goes up onto its front, and an outer brow carried onto the
forehead's front slides out to the temple's turn, by the turn of the reference's own points."""

import dataclasses

import numpy as np

from devkit.rigs import carried_on_front, check_points_moved, height_field
from facerig.method.rig_transfer import TransferredRig
from facerig.method.rules import (
    BROW_OUTER_POINTS,
    CHIN_FRONT_TURN,
    brows_off_front,
    canonical_beside,
    chin_on_front,
    profile_tilted,
    surface_tilt,
    surface_turn,
)
from facerig.options import RigOptions
from facerig.references.cache import reference_depth
from facerig.references.registry import load_reference

#: The synthetic chin: the lower half of a cylinder across x of radius R about y = YC.
R, YC = 0.3, -0.2


def _chin(x, y):
    return -0.3 * x**2 + np.sqrt(np.clip(R**2 - np.minimum(y - YC, 0.0) ** 2, 0.0, None))


def _at_tilt(degrees: float) -> np.ndarray:
    """The point of the chin's profile at x = 0 turned ``degrees`` down from the view."""
    y = YC - R * np.sin(np.radians(degrees))
    return np.array([0.0, y, _chin(0.0, y)])


def _rig(reference, points: dict) -> TransferredRig:
    joints = np.array([points.get(n, reference.joint_positions[j]) for j, n in enumerate(reference.joint_names)])
    return TransferredRig(points, joints)


def test_the_tilt_of_a_chin_and_the_first_point_up_its_profile_so_tilted():
    image = height_field(_chin)
    for degrees in (0.0, 30.0, 60.0):
        assert abs(surface_tilt(image.mesh_c, _at_tilt(degrees), 0.02) - degrees) < 3.0
    found = profile_tilted(image, _at_tilt(85.0), 50.0, 0.3)
    assert abs(found[1] - _at_tilt(50.0)[1]) < 0.01 and abs(found[2] - _chin(0.0, found[1])) < 1e-3
    # from above that tilt already: the point itself; too far below to reach it: none
    assert abs(profile_tilted(image, _at_tilt(30.0), 50.0, 0.3)[1] - _at_tilt(30.0)[1]) < 0.01
    assert profile_tilted(image, _at_tilt(85.0), 50.0, 0.02) is None


def test_a_chin_carried_under_the_chin_goes_up_onto_its_front():
    reference = load_reference("human")
    image = height_field(_chin)
    truth = {n: np.array([0.0, 0.3, _chin(0.0, 0.3)]) + 0.001 * i for i, n in enumerate(reference.feature_points)}
    truth["chin"] = _at_tilt(45.0 + CHIN_FRONT_TURN)  # where the walk up stops: the reference's turn and the margin
    joints = reference.joint_positions.copy()
    joints[reference.joint_names.index("chin")] = _at_tilt(45.0)
    points = {**reference.feature_points, "chin": _at_tilt(45.0)}
    own = dataclasses.replace(reference, feature_points=points, joint_positions=joints)
    carried = {**truth, "chin": _at_tilt(82.0)}
    out = chin_on_front(_rig(own, carried), image, image, own, RigOptions())
    check_points_moved(out, carried, truth, ("chin",), own, 1.0, before=0.1, after=0.015)

    # a chin turned down not much more than the reference's stays; so does a pinned one
    front = {**truth, "chin": _at_tilt(60.0)}
    kept = chin_on_front(_rig(own, front), image, image, own, RigOptions())
    np.testing.assert_array_equal(kept.feature_points["chin"], front["chin"])
    pinned = chin_on_front(_rig(own, carried), image, image, own, RigOptions(pin={"chin": carried["chin"]}))
    np.testing.assert_array_equal(pinned.feature_points["chin"], carried["chin"])


def test_outer_brows_carried_onto_the_forehead_slide_out_to_the_temples_turn():
    reference = load_reference("human")
    image = reference_depth(reference, 160, "face")
    width = image.framing.face_width
    truth = {n: np.asarray(p, dtype=np.float64) for n, p in reference.feature_points.items()}
    turns = {}
    for n in BROW_OUTER_POINTS:
        p, side = canonical_beside(image, truth, n)
        turns[n] = surface_turn(image.mesh_c, p, side, 0.02 * width)
    carried = {**truth, **{n: carried_on_front(image, truth[n], turns[n] - 24.0) for n in BROW_OUTER_POINTS}}
    out = brows_off_front(_rig(reference, carried), image, image, reference, RigOptions())
    check_points_moved(out, carried, truth, BROW_OUTER_POINTS, reference, width, before=0.02, after=0.02)
    for n in BROW_OUTER_POINTS:  # as turned as the reference's, within a few degrees
        p, side = canonical_beside(image, out.feature_points, n)
        assert abs(surface_turn(image.mesh_c, p, side, 0.02 * width) - turns[n]) < 8.0

    # turned a little less than the reference's: left where carried; a pinned one stays
    near = {**truth, "brow_outer_r": carried_on_front(image, truth["brow_outer_r"], turns["brow_outer_r"] - 5.0)}
    kept = brows_off_front(_rig(reference, near), image, image, reference, RigOptions())
    np.testing.assert_array_equal(kept.feature_points["brow_outer_r"], near["brow_outer_r"])
    pin = RigOptions(pin={"brow_outer_l": carried["brow_outer_l"]})
    pinned = brows_off_front(_rig(reference, carried), image, image, reference, pin)
    np.testing.assert_array_equal(pinned.feature_points["brow_outer_l"], carried["brow_outer_l"])
