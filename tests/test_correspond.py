"""The shapes' surface-aware correspondence (facerig.method.correspond) on an ICT identity."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from devkit.datasets import ict_face, ict_reference, ict_vertex_ids
from devkit.remesh import remesh
from facerig.method.correspond import MatchOptions, boundary_loops, fit_reference, loop_goals, mean_curvature
from facerig.method.shapes import ExpressionShapes, delta_copy, in_plane_frame, linear_part
from facerig.method.transfer import closest_points

CROP = "narrow"


@pytest.fixture(scope="module")
def pair(model):
    """The ICT neutral with its 53 expressions, another identity re-meshed (in the same frame:
    a perfect warp), and that identity's true deltas on its new vertices."""
    ids = ict_vertex_ids(model, CROP)
    reference = ict_reference(model, CROP)
    names = tuple(str(n) for n in model["expression_names"])
    deltas = model["expression_deltas"][:, ids].astype(np.float64)
    reference = dataclasses.replace(reference, shapes=ExpressionShapes(names, deltas, "ICT expressions"))
    face, _ = ict_face(model, np.random.default_rng(3).standard_normal(100), None, CROP)
    target = remesh(face, 5000, seed=3, iterations=2)
    true = closest_points(face, target.vertices)
    truth = np.einsum("snkc,nk->snc", deltas[:, face.triangles[true.triangles]], true.barycentric)
    return reference, target, truth, face.part_of_triangle[true.triangles]


@pytest.fixture(scope="module")
def true_points(model, pair):
    """Where each of the pair's target vertices truly is on the reference (the same ICT vertex)."""
    reference, target, _, _ = pair
    face, _ = ict_face(model, np.random.default_rng(3).standard_normal(100), None, CROP)
    true = closest_points(face, target.vertices)
    mesh = reference.mesh
    return np.einsum("nkc,nk->nc", mesh.vertices[mesh.triangles[true.triangles]], true.barycentric)


def _copy_error(reference, target, hits, truth) -> float:
    frame = linear_part(hits, target.vertices)
    found = delta_copy(reference.shapes.deltas, reference.mesh.triangles, hits, frame)
    motion = np.linalg.norm(truth, axis=2).mean(axis=1)
    return float((np.linalg.norm(found - truth, axis=2).mean(axis=1) / motion).mean())


def test_the_ict_face_has_its_mouth_and_lids_as_inner_loops(pair):
    reference, target, _, _ = pair
    for mesh in (reference.mesh, target):
        loops = boundary_loops(mesh.n_vertices, mesh.triangles)
        centres = np.array([mesh.vertices[loop].mean(axis=0) for loop in loops])
        assert len(loops) == 3  # the mouth slit and the two lid openings, not the crop's edge
        assert np.sum(centres[:, 1] < centres[:, 1].max() - 3.0) == 1  # one loop well below (cm)


def test_lip_and_lid_motion_stays_on_its_side(pair):
    """The closest point (the registration's projection) sends lid vertices onto the eyeballs
    and lip vertices across the slit: the fitted correspondence carries the 53 expressions with
    a third of its mean relative error (measured 14.22 % against 44.5 % on this narrow crop at
    5,000 triangles, 14.59 % without the curvature in the search; 13.8 % without the
    point-to-plane stage and 14.3 % without the bending term, which this perfect warp does not
    need: they fix the sliding a real registration leaves, benchmarks/expressions.py)."""
    reference, target, truth, true_part = pair
    nearest = closest_points(reference.mesh, target.vertices)
    match = fit_reference(reference.mesh, target.vertices, target.triangles, target.vertex_normals)
    hits, centres = match.mesh_hits(target.vertices, target.triangles, target.vertex_normals)
    assert len(centres.triangles) == target.n_triangles
    part = reference.mesh.part_of_triangle
    wrong_part = np.sum(part[nearest.triangles] != true_part), np.sum(part[hits.triangles] != true_part)
    assert wrong_part[0] > 20 and wrong_part[1] <= 4, wrong_part  # each component on its own
    base, fitted = _copy_error(reference, target, nearest, truth), _copy_error(reference, target, hits, truth)
    assert fitted < 0.147 and fitted < 0.4 * base, (fitted, base)


def test_bending_keeps_a_face_of_other_proportions_from_drifting(pair, true_points):
    """The identity widened steadily from chin to brow (a displacement that grows across the
    face): resisting bending more than stretching lands its vertices nearer their true points
    than the membrane alone (measured 1.08 % of the diagonal against 1.21 %)."""
    reference, target, _, _ = pair
    v = target.vertices
    height = (v[:, 1] - v[:, 1].min()) / np.ptp(v[:, 1])
    wide = v.copy()
    wide[:, 0] = v[:, 0].mean() + (v[:, 0] - v[:, 0].mean()) * (1.0 + 0.3 * (height - 0.5))
    widened = dataclasses.replace(target, vertices=wide, normals=None)
    miss = []
    for options in (MatchOptions(membrane=1.0, bending=0.0), MatchOptions()):
        match = fit_reference(reference.mesh, wide, target.triangles, widened.vertex_normals, options)
        hits, _ = match.mesh_hits(wide, target.triangles, widened.vertex_normals, centres=False)
        miss.append(float(np.linalg.norm(hits.points - true_points, axis=1).mean() / reference.mesh.diagonal))
    assert miss[1] < 0.0115 and miss[1] < 0.95 * miss[0], miss


def test_the_shapes_follow_the_proportions_across_the_face_only():
    """The shapes' frame keeps the registration's stretch in the face's plane and its rotation,
    and scales the depth by the stretch's mean (its cube root)."""
    turn = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    linear = turn @ np.diag([1.3, 1.1, 2.0])
    frame = in_plane_frame(linear, (0.0, 0.0, 1.0))
    np.testing.assert_allclose(frame @ [1.0, 0.0, 0.0], linear @ [1.0, 0.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(frame @ [0.0, 1.0, 0.0], linear @ [0.0, 1.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(frame @ [0.0, 0.0, 1.0], [0.0, 0.0, (1.3 * 1.1 * 2.0) ** (1 / 3)], atol=1e-12)


def test_the_shapes_turn_as_the_heads_do_when_both_lie_in_their_axes():
    """A known turn replaces the registration's rotation (its stretch kept) where the two agree;
    the rig knows it when the target's pose is its file's axes (given or snapped), not for a
    head turned in its file."""
    from facerig.method.orient import frame_rotation
    from facerig.method.pose import Pose
    from facerig.method.shape_transfer import shape_turn

    tilt = np.array([[1.0, 0.0, 0.0], [0.0, np.cos(0.03), -np.sin(0.03)], [0.0, np.sin(0.03), np.cos(0.03)]])
    linear = tilt @ np.diag([1.3, 1.1, 2.0])  # an identity's shape tilts the fit a little
    frame = in_plane_frame(linear, (0.0, 0.0, 1.0), np.eye(3))
    np.testing.assert_allclose(frame, np.diag([1.3, 1.1, (1.3 * 1.1 * 2.0) ** (1 / 3)]), atol=1e-12)
    # a fit turned farther from the axes than TURN_AGREEMENT follows a head tilted in its file
    tilted = np.array([[1.0, 0.0, 0.0], [0.0, np.cos(0.09), -np.sin(0.09)], [0.0, np.sin(0.09), np.cos(0.09)]])
    linear = tilted @ np.diag([1.3, 1.1, 2.0])
    np.testing.assert_allclose(
        in_plane_frame(linear, (0.0, 0.0, 1.0), np.eye(3)), in_plane_frame(linear, (0.0, 0.0, 1.0)), atol=1e-12
    )

    class Ref:
        facing, up = "+z", "+y"

    # a target lying on its back (facing +y, up -z in its file): +z of the reference is its +y
    r = frame_rotation("+y", "-z")
    for method, expected in (("given", True), ("auto-axis", True), ("auto", False)):
        turn = shape_turn(Pose(r, "+y", "-z", 1.0, method), Ref())
        assert (turn is not None) is expected
        if expected:
            np.testing.assert_allclose(turn @ [0.0, 0.0, 1.0], [0.0, 1.0, 0.0], atol=1e-12)
            np.testing.assert_allclose(turn @ [0.0, 1.0, 0.0], [0.0, 0.0, -1.0], atol=1e-12)


def test_a_dense_target_gets_its_shapes_through_the_proxy_alike(monkeypatch):
    """The path of scans above facerig.method.proxy.PROXY_ABOVE triangles (lowered here to take
    it on a small head): the correspondence is fitted on the proxy, the delta copy made on every
    vertex; the shapes agree with the direct solve's."""
    import facerig.method.shape_transfer
    from devkit.procedural import procedural_head
    from facerig import load_reference, rig_face

    human = load_reference("human")
    target, _ = procedural_head(4, "human", subdivisions=4)
    direct = rig_face(target, human, resolution=160, shapes="jawOpen,eyeBlinkLeft")
    monkeypatch.setattr(facerig.method.shape_transfer, "PROXY_ABOVE", target.n_triangles - 1)
    proxied = rig_face(target, human, resolution=160, shapes="jawOpen,eyeBlinkLeft")
    assert "proxy" in proxied.shape_timings and "proxy" not in direct.shape_timings
    a, b = direct.shapes.deltas.astype(np.float64), proxied.shapes.deltas.astype(np.float64)
    motion = np.linalg.norm(a, axis=2).mean(axis=1)
    assert np.all(motion > 0)
    assert np.all(np.linalg.norm(a - b, axis=2).mean(axis=1) < 0.25 * motion)


def _loop(upper: float, n: int) -> np.ndarray:
    """A closed loop in the z = 0 plane from the corner (1, 0) round to (-1, 0) and back: the
    upper half bulging ``upper`` high, the lower half 0.3 low, ``n`` points a half."""
    t = np.linspace(0.0, np.pi, n, endpoint=False)
    top = np.column_stack([np.cos(t), upper * np.sin(t), np.zeros(n)])
    bottom = np.column_stack([-np.cos(t), -0.3 * np.sin(t), np.zeros(n)])
    return np.vstack([top, bottom])


def test_a_loop_meets_the_other_at_both_corners():
    """A mouth slit whose upper lip is much longer on the target than on the reference: the
    reference's far corner goes to the target's far corner (by arc length over the whole loop
    it would land on the upper lip), and every reference point stays on its own half."""
    ref, tgt = _loop(0.3, 40), _loop(1.2, 25)
    which, goals = loop_goals(ref, [np.arange(80)], tgt, [np.arange(50)], reach=1.0)
    goal = dict(zip(which.tolist(), goals))
    np.testing.assert_allclose(goal[0], [1.0, 0.0, 0.0], atol=1e-9)
    np.testing.assert_allclose(goal[40], [-1.0, 0.0, 0.0], atol=1e-9)
    upper = np.array([goal[i][1] for i in range(1, 40)])
    lower = np.array([goal[i][1] for i in range(41, 80)])
    assert np.all(upper > 0) and np.all(lower < 0)


def test_a_feature_point_landmark_pulls_its_reference_vertex(pair):
    """A soft landmark (a target feature point) moves its reference vertex onto it along the
    surface, where the data term alone leaves it (measured 0.15 cm from it against 0.27)."""
    reference, target, _, _ = pair
    mesh = reference.mesh
    vertex = int(np.argmin(np.linalg.norm(mesh.vertices - mesh.vertices.mean(axis=0), axis=1)))
    fit = fit_reference(mesh, target.vertices, target.triangles, target.vertex_normals)
    goal = fit.fitted[vertex] + 0.01 * mesh.diagonal * np.array([1.0, 0.0, 0.0])
    pulled = fit_reference(
        mesh, target.vertices, target.triangles, target.vertex_normals, landmarks=(np.array([vertex]), goal[None])
    )
    before, after = (float(np.linalg.norm(f.fitted[vertex] - goal)) for f in (fit, pulled))
    assert after < 0.7 * before, (before, after)


def test_mean_curvature_is_the_same_at_every_resolution():
    """The curvature the fit's search compares (times the diagonal) does not depend on the mesh's
    resolution: a sphere of radius R has -1/R (convex) at every subdivision."""
    import trimesh

    for subdivisions in (3, 5):
        sphere = trimesh.creation.icosphere(subdivisions=subdivisions, radius=2.0)
        k = mean_curvature(sphere.vertices, sphere.faces, 0.005)
        np.testing.assert_allclose(k, -2.0 * np.sqrt(3.0), rtol=0.02)  # diagonal 4 sqrt(3), R 2
    box = trimesh.creation.box().subdivide().subdivide()
    assert mean_curvature(box.vertices, box.faces, 0.05).max() < 1e-9  # convex: no crease anywhere


def test_the_fit_is_the_same_with_its_search_bounded_and_its_reference_side_kept(pair, monkeypatch):
    """The levels' search stops at the reach (a vertex with nothing within it has no
    correspondence either way) and the reference's own terms are made once per mesh: the fit of
    half a face, where much of the reference finds nothing within reach, is the same to the
    bit as with an unbounded search and every term made anew."""
    import weakref

    from scipy.spatial import cKDTree

    from facerig.method import correspond

    reference, target, _, _ = pair
    centres_x = target.vertices[target.triangles].mean(axis=1)[:, 0]
    half, _ = target.submesh(centres_x > np.median(target.vertices[:, 0]))
    mesh = reference.mesh
    short = MatchOptions(stiffness=(30.0, 1.0), iterations=2, plane_stiffness=(0.1,))  # the schedule, shortened
    bounded = fit_reference(mesh, half.vertices, half.triangles, half.vertex_normals, short)
    side = correspond.reference_side(mesh, MatchOptions())
    assert side is correspond.reference_side(mesh, MatchOptions())
    missed = []

    class Unbounded(cKDTree):
        def query(self, x, k=1, eps=0, p=2, distance_upper_bound=np.inf, workers=1):
            missed.append(int(np.isinf(super().query(x, distance_upper_bound=distance_upper_bound)[0]).sum()))
            return super().query(x)

    monkeypatch.setattr(correspond, "cKDTree", Unbounded)
    monkeypatch.setattr(correspond, "_SIDES", weakref.WeakKeyDictionary())
    unbounded = fit_reference(mesh, half.vertices, half.triangles, half.vertex_normals, short)
    assert correspond.reference_side(mesh, MatchOptions()) is not side
    assert max(missed) > 0.1 * mesh.n_vertices  # the bound did leave vertices out
    assert np.array_equal(bounded.fitted, unbounded.fitted)


def test_vertex_components_are_those_of_the_unique_edges():
    import scipy.sparse as sp
    from scipy.sparse.csgraph import connected_components

    from facerig.mesh import mesh_edges
    from facerig.method.correspond import vertex_components

    rng = np.random.default_rng(3)
    for _ in range(50):
        n = int(rng.integers(3, 60))
        tri = rng.integers(0, n, (int(rng.integers(0, 40)), 3))
        e, _ = mesh_edges(tri)
        graph = sp.coo_matrix((np.ones(len(e)), (e[:, 0], e[:, 1])), shape=(n, n))
        assert np.array_equal(vertex_components(n, tri), connected_components(graph, directed=False)[1])
