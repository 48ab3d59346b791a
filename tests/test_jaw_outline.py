"""The jaw points of a reference that has them on its outline go to the target's outline at
their height: carried a little nearer the midline, on the jaw's steep side, they sat well in
front of it."""

import dataclasses

import numpy as np
import trimesh

from devkit.rigs import carried_on_front, check_points_moved
from facerig.mesh import FaceMesh
from facerig.method.rig_transfer import TransferredRig
from facerig.method.rules import (
    JAW_POINTS,
    JAW_REACH,
    canonical_beside,
    first_turned,
    jaw_off_front,
    jaw_on_outline,
    outline_at,
    reference_jaw_on_outline,
    surface_turn,
)
from facerig.options import RigOptions
from facerig.references.cache import reference_depth
from facerig.references.registry import load_reference


def test_the_outline_of_an_ellipsoid_at_a_height():
    sphere = trimesh.creation.icosphere(subdivisions=5)
    mesh = FaceMesh(sphere.vertices * [1.0, 1.5, 0.8], sphere.faces)
    y = -0.6
    half = np.sqrt(1.0 - (y / 1.5) ** 2)  # the section's half width at that height
    # a point on the front of the section, nearer the midline than its outline
    x = half * np.cos(np.radians(60))
    front = np.array([x, y, 0.8 * np.sqrt(max(0.0, 1.0 - x**2 - (y / 1.5) ** 2))])
    found = outline_at(mesh, front, +1.0, reach=1.0)
    assert abs(found[1] - y) < 1e-9
    assert abs(found[0] - half) < 0.01
    assert abs(found[2]) < 0.05
    # the other side, and a reach too short to get there
    mirrored = front * [-1, 1, 1]
    assert abs(outline_at(mesh, mirrored, -1.0, reach=1.0)[0] + half) < 0.01
    near = outline_at(mesh, front, +1.0, reach=0.2)
    assert np.linalg.norm(near - front) <= 0.2 + 1e-9 and near[0] < half - 0.01
    assert outline_at(mesh, front + [0, 5.0, 0], +1.0, reach=0.2) is None


def _carried_in_front(image, point: np.ndarray, away: float) -> np.ndarray:
    """The point of the horizontal section of ``image``'s mesh through ``point`` that lies in
    front of it nearest ``away`` (a share of W) from it: nearer the midline, on the jaw's
    steep side."""
    c = image.orientation.to_canonical(point.reshape(1, 3))[0]
    mesh = image.mesh_c
    lines = trimesh.intersections.mesh_plane(
        trimesh.Trimesh(mesh.vertices, mesh.triangles, process=False), [0.0, 1.0, 0.0], c
    ).reshape(-1, 3)
    width = image.framing.face_width
    ahead = lines[(lines[:, 2] > c[2]) & (np.sign(c[0]) * (c[0] - lines[:, 0]) >= 0)]
    q = ahead[np.argmin(np.abs(np.linalg.norm(ahead - c, axis=1) - away * width))]
    return image.orientation.from_canonical(q.reshape(1, 3))[0]


def _jaw_carried(reference, truth: dict, place) -> tuple[TransferredRig, dict]:
    """The rig of ``reference``'s feature points ``truth`` with its jaw points moved by
    ``place`` (a joint at a jaw point moves with it), and those points."""
    carried = {**truth, **{n: place(truth[n]) for n in JAW_POINTS}}
    joints = np.array([carried.get(n, reference.joint_positions[j]) for j, n in enumerate(reference.joint_names)])
    return TransferredRig(carried, joints), carried


def test_jaw_points_carried_in_front_of_the_outline_go_back_to_it():
    reference = load_reference("human")
    image = reference_depth(reference, 160, "face")
    width = image.framing.face_width
    truth = {n: np.asarray(p, dtype=np.float64) for n, p in reference.feature_points.items()}
    assert all(reference_jaw_on_outline(image, reference, n) for n in JAW_POINTS)
    rig, carried = _jaw_carried(reference, truth, lambda p: _carried_in_front(image, p, 0.04))
    # the reference's own face as the target: its jaw points are its outline's
    out = jaw_on_outline(rig, image, image, reference, RigOptions())
    check_points_moved(out, carried, truth, JAW_POINTS, reference, width, before=0.02, after=0.005)

    # a pinned jaw point stays where it was given
    pinned = jaw_on_outline(rig, image, image, reference, RigOptions(pin={"jaw_r": carried["jaw_r"]}))
    np.testing.assert_array_equal(pinned.feature_points["jaw_r"], carried["jaw_r"])
    assert np.linalg.norm(pinned.feature_points["jaw_l"] - truth["jaw_l"]) < 0.005 * width

    # a reference whose jaw points lie in front of its outline keeps them where carried
    inside = dataclasses.replace(
        reference, feature_points={**reference.feature_points, **{n: carried[n] for n in JAW_POINTS}}
    )
    assert not any(reference_jaw_on_outline(image, inside, n) for n in JAW_POINTS)
    kept = jaw_on_outline(rig, image, image, inside, RigOptions())
    for n in JAW_POINTS:
        np.testing.assert_array_equal(kept.feature_points[n], carried[n])


def test_the_outline_is_looked_for_within_reach_only():
    reference = load_reference("human")
    image = reference_depth(reference, 160, "face")
    truth = {n: np.asarray(p, dtype=np.float64) for n, p in reference.feature_points.items()}
    # carried farther in front than the reach: it moves by the reach at most
    carried = dict(truth, jaw_r=_carried_in_front(image, truth["jaw_r"], 2 * JAW_REACH))
    joints = np.array([carried.get(n, reference.joint_positions[j]) for j, n in enumerate(reference.joint_names)])
    out = jaw_on_outline(TransferredRig(carried, joints), image, image, reference, RigOptions())
    moved = np.linalg.norm(out.feature_points["jaw_r"] - carried["jaw_r"]) / image.framing.face_width
    assert 0.5 * JAW_REACH < moved <= JAW_REACH + 1e-9


def test_the_turn_of_an_ellipsoid_and_its_first_point_turned_so_far():
    sphere = trimesh.creation.icosphere(subdivisions=5)
    mesh = FaceMesh(sphere.vertices * [1.0, 1.5, 0.8], sphere.faces)
    y = -0.6
    half = np.sqrt(1.0 - (y / 1.5) ** 2)
    front = np.array([0.0, y, 0.8 * np.sqrt(1.0 - (y / 1.5) ** 2)])
    assert abs(surface_turn(mesh, front, +1.0, 0.02)) < 2.0
    side = np.array([half, y, 0.0])
    assert abs(surface_turn(mesh, side, +1.0, 0.02) - 90.0) < 3.0
    assert abs(surface_turn(mesh, side * [-1, 1, 1], -1.0, 0.02) - 90.0) < 3.0
    # in the section (an ellipse of half axes a, c) the normal turns 60 degrees where
    # x = a sin(t), z = c cos(t) with tan(60) = (c / a) tan(t)
    a, c = half, 0.8 * half
    t = np.arctan(np.tan(np.radians(60.0)) * a / c)
    found = first_turned(mesh, front, +1.0, 60.0, reach=2.0)
    assert abs(found[1] - y) < 1e-9 and found[2] > 0
    assert abs(found[0] - a * np.sin(t)) < 0.03
    assert first_turned(mesh, front, +1.0, 60.0, reach=0.2) is None
    # the walk goes out along the section, not to the back half (turned 180 at the midline)
    assert np.allclose(first_turned(mesh, front * [-1, 1, 1], -1.0, 60.0, reach=2.0), found * [-1, 1, 1], atol=0.03)
    # the front half alone: its section ends at the edge before turning 95 degrees
    front_half, _ = mesh.submesh(mesh.triangle_normals[:, 2] > 0.2)
    edge = first_turned(front_half, front, +1.0, 95.0, reach=2.0)
    assert edge[0] > found[0] and abs(edge[1] - y) < 1e-9


def test_the_turn_reads_a_mesh_wound_inwards_as_the_same_surface():
    sphere = trimesh.creation.icosphere(subdivisions=5)
    mesh = FaceMesh(sphere.vertices * [1.0, 1.5, 0.8], sphere.faces)
    inwards = FaceMesh(mesh.vertices, mesh.triangles[:, ::-1])
    side = np.array([np.sqrt(1.0 - 0.16), -0.6, 0.0])
    assert abs(surface_turn(inwards, side, +1.0, 0.02, outward=-1.0) - surface_turn(mesh, side, +1.0, 0.02)) < 1e-9
    assert surface_turn(inwards, side, +1.0, 0.02) < -60.0  # unread: as if turned towards the midline
    front = np.array([0.0, -0.6, 0.8 * np.sqrt(1.0 - 0.16)])
    expected = first_turned(mesh, front, +1.0, 60.0, reach=2.0)
    assert np.allclose(first_turned(inwards, front, +1.0, 60.0, reach=2.0, outward=-1.0), expected)
    flat = FaceMesh(np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0]]), np.array([[0, 1, 2]]))
    assert np.isnan(surface_turn(flat, np.zeros(3), +1.0, 0.5))  # no area: no turn to read


def test_jaw_points_carried_onto_the_face_front_slide_out_to_the_jaw():
    reference = load_reference("human")
    image = reference_depth(reference, 160, "face")
    width = image.framing.face_width
    truth = {n: np.asarray(p, dtype=np.float64) for n, p in reference.feature_points.items()}
    rig, carried = _jaw_carried(reference, truth, lambda p: carried_on_front(image, p, 50.0))
    # beyond the outline rule's reach: it alone leaves them on the front
    alone = jaw_on_outline(rig, image, image, reference, RigOptions())
    assert all(np.linalg.norm(alone.feature_points[n] - truth[n]) > 0.05 * width for n in JAW_POINTS)
    slid = jaw_off_front(rig, image, image, reference, RigOptions())
    for n in JAW_POINTS:  # on the jaw's side, turned nearly edge-on to the view
        p, side = canonical_beside(image, slid.feature_points, n)
        assert surface_turn(image.mesh_c, p, side, 0.02 * width) > 75.0
    # then the outline rule takes them the rest of the way, as far as its reach (the outline
    # lies farther back along the jaw's nearly edge-on side)
    out = jaw_on_outline(slid, image, image, reference, RigOptions())
    check_points_moved(out, carried, truth, JAW_POINTS, reference, width, before=0.3, after=0.06)

    # a pinned jaw point stays; one carried on the jaw's side already is left to the outline rule
    pinned = jaw_off_front(rig, image, image, reference, RigOptions(pin={"jaw_l": carried["jaw_l"]}))
    np.testing.assert_array_equal(pinned.feature_points["jaw_l"], carried["jaw_l"])
    assert np.linalg.norm(pinned.feature_points["jaw_r"] - carried["jaw_r"]) > 0.05 * width
    side = dict(truth, jaw_r=carried_on_front(image, truth["jaw_r"], 75.0))
    kept = jaw_off_front(TransferredRig(side, rig.joint_positions), image, image, reference, RigOptions())
    np.testing.assert_array_equal(kept.feature_points["jaw_r"], side["jaw_r"])
