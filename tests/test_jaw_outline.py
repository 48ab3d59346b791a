"""The jaw points of a reference that has them on its outline go to the target's outline at
their height: carried a little nearer the midline, on the jaw's steep side, they sat well in
front of it."""

import dataclasses

import numpy as np
import trimesh

from devkit.rigs import check_points_moved
from facerig.mesh import FaceMesh
from facerig.options import RigOptions
from facerig.references.registry import load_reference
from facerig.rig import (
    JAW_POINTS,
    JAW_REACH,
    TransferredRig,
    jaw_on_outline,
    outline_at,
    reference_depth,
    reference_jaw_on_outline,
)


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


def test_jaw_points_carried_in_front_of_the_outline_go_back_to_it():
    reference = load_reference("human")
    image = reference_depth(reference, 160, "face")
    width = image.framing.face_width
    truth = {n: np.asarray(p, dtype=np.float64) for n, p in reference.feature_points.items()}
    assert all(reference_jaw_on_outline(image, reference, n) for n in JAW_POINTS)
    carried = dict(truth)
    for n in JAW_POINTS:
        carried[n] = _carried_in_front(image, truth[n], 0.04)
    joints = np.array([carried.get(n, reference.joint_positions[j]) for j, n in enumerate(reference.joint_names)])
    rig = TransferredRig(carried, joints)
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
