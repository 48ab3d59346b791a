"""Scan-scale paths: blocked closest points, the clustered proxy and shapes carried from it.

The speed and memory they buy are measured by ``benchmarks/speed.py``; here, only that they give
the answers of the paths they replace.
"""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from facerig import load_reference
from facerig.mesh import FaceMesh
from facerig.method.proxy import carry_to_full, cluster_proxy
from facerig.method.shapes import ExpressionShapes, shapes_through_proxy, transfer_shapes
from facerig.method.transfer import block_threads, closest_points, closest_points_few, in_blocks


@pytest.fixture(scope="module")
def human():
    return load_reference("human")


@pytest.fixture(scope="module")
def skin_target(human):
    """The human's skin subdivided once (about 4x its triangles), its shapes on the skin."""
    skin, _ = human.mesh.submesh(human.mesh.part_mask(("skin",)))
    keep = np.unique(human.mesh.triangles[human.mesh.part_mask(("skin",))])
    shapes = ExpressionShapes(human.shapes.names, human.shapes.deltas[:, keep])
    v2, t2 = trimesh.remesh.subdivide(skin.vertices, skin.triangles)
    return skin, shapes, FaceMesh(v2, t2)


def test_closest_points_in_blocks_give_the_unblocked_answer(human):
    rng = np.random.default_rng(0)
    lo, hi = human.mesh.bounds
    points = rng.uniform(lo, hi, size=(1000, 3))
    whole = closest_points(human.mesh, points, block=len(points))
    blocked = closest_points(human.mesh, points, block=37)
    for name in ("points", "triangles", "barycentric", "distance"):
        assert np.array_equal(getattr(whole, name), getattr(blocked, name)), name


def test_closest_points_of_a_few_points_are_those_of_the_whole_meshs_tree(human, monkeypatch):
    """Near the surface and far from it, in blocks of triangles smaller than the mesh: the
    same points, bit for bit, as the tree of the whole mesh gives."""
    import facerig.method.transfer as transfer

    rng = np.random.default_rng(1)
    lo, hi = human.mesh.bounds
    near = human.mesh.vertices[rng.integers(0, human.mesh.n_vertices, 6)] + rng.normal(0, 0.3, (6, 3))
    points = np.vstack([near, rng.uniform(lo - (hi - lo), hi + (hi - lo), size=(6, 3))])
    monkeypatch.setattr(transfer, "FEW_BLOCK", 1000)
    assert np.array_equal(closest_points_few(human.mesh, points), closest_points(human.mesh, points).points)
    # the mesh's longest edge, measured once, bounds the triangles of every later query
    assert transfer.longest_edge(human.mesh) == transfer.longest_edges(human.mesh.vertices, human.mesh.triangles).max()
    assert np.array_equal(closest_points_few(human.mesh, points[::-1]), closest_points(human.mesh, points[::-1]).points)


def test_blocks_on_threads_come_back_in_order():
    import threading
    import time

    seen = set()

    def work(i):
        time.sleep(0.01 * (i % 3))  # later blocks finish first
        seen.add(threading.get_ident())
        return i

    assert in_blocks(work, 20, 2) == list(range(0, 20, 2))
    assert len(seen) == block_threads()
    assert in_blocks(work, 0, 5) == [0]  # at least one call, as one block of nothing


def test_the_proxy_is_deterministic_coarse_and_on_the_surface(skin_target):
    _, _, target = skin_target
    a, b = cluster_proxy(target, 4000), cluster_proxy(target, 4000)
    assert np.array_equal(a.mesh.vertices, b.mesh.vertices) and np.array_equal(a.mesh.triangles, b.mesh.triangles)
    assert 2000 < a.mesh.n_triangles < 6000 < target.n_triangles
    assert a.cluster.shape == (target.n_vertices,) and a.cluster.max() < a.mesh.n_vertices
    # every proxy vertex is the mean of its cluster, so it stays near the surface
    gap = closest_points(target, a.mesh.vertices).distance
    assert np.percentile(gap, 95) < 0.01 * target.diagonal


def test_the_proxy_keeps_close_sheets_and_parts_apart():
    # two parallel sheets 1e-3 apart: one grid cell holds both, but nothing connects them in it
    u, v = np.meshgrid(np.linspace(0, 1, 40), np.linspace(0, 1, 40))
    sheet = np.column_stack([u.ravel(), v.ravel(), np.zeros(u.size)])
    ij = np.arange(1600).reshape(40, 40)
    a, b, c, d = ij[:-1, :-1].ravel(), ij[:-1, 1:].ravel(), ij[1:, :-1].ravel(), ij[1:, 1:].ravel()
    tris = np.concatenate([np.column_stack([a, b, d]), np.column_stack([a, d, c])])
    mesh = FaceMesh(np.vstack([sheet, sheet + [0, 0, 1e-3]]), np.vstack([tris, tris + 1600]))
    proxy = cluster_proxy(mesh, 400)
    assert not set(proxy.cluster[:1600]) & set(proxy.cluster[1600:])
    parts = FaceMesh(mesh.vertices, mesh.triangles, np.repeat([0, 1], len(tris)), ("skin", "eye"))
    proxy = cluster_proxy(parts, 400)
    assert not set(proxy.cluster[:1600]) & set(proxy.cluster[1600:])
    assert set(np.unique(proxy.mesh.part_of_triangle)) == {0, 1}


def test_carrying_from_the_proxy_reproduces_a_linear_field(skin_target):
    _, _, target = skin_target
    proxy = cluster_proxy(target, 4000)
    field = np.stack([proxy.mesh.vertices @ np.diag([1.0, 2.0, -0.5]), proxy.mesh.vertices * 0.1])
    carried = carry_to_full(field, proxy, target)
    assert np.array_equal(carried, carry_to_full(field, proxy, target, block=101))
    truth = np.stack([target.vertices @ np.diag([1.0, 2.0, -0.5]), target.vertices * 0.1])
    err = np.linalg.norm(carried - truth, axis=2)
    assert np.percentile(err, 95) < 0.01 * target.diagonal


def test_shapes_through_the_proxy_follow_the_full_solve(human, skin_target):
    skin, shapes, target = skin_target
    shapes = shapes.select(("jawOpen", "mouthSmileLeft", "eyeBlinkLeft", "browInnerUp"))
    ref_v, ref_t = skin.vertices, skin.triangles
    hits = closest_points(skin, target.vertices)
    centres = closest_points(skin, target.vertices[target.triangles].mean(axis=1))
    full, _ = transfer_shapes(shapes, ref_v, ref_t, target.vertices, target.triangles, hits, "deformation", centres)
    proxy = cluster_proxy(target, 24000)
    pm = proxy.mesh
    p_hits = closest_points(skin, pm.vertices)
    p_centres = closest_points(skin, pm.vertices[pm.triangles].mean(axis=1))
    carried, timings = shapes_through_proxy(shapes, ref_v, ref_t, target, hits, proxy, p_hits, p_centres)
    assert carried.deltas.shape == full.deltas.shape and carried.deltas.dtype == np.float32
    assert set(timings) == {"factorise", "solve", "carry"}
    motion = np.linalg.norm(full.deltas, axis=2).mean(axis=1)
    err = np.linalg.norm(carried.deltas - full.deltas, axis=2).mean(axis=1) / motion
    # the proxy is coarser than the reference here: the localised shapes (blink, brow) lose most
    assert err.max() < 0.2, err


def _inpainting_case(mesh: FaceMesh, joints: int = 5):
    """Smooth weights on ``mesh`` known on the half with x < 0.3 of the width (the rest to
    inpaint), and a far-off fallback."""
    rng = np.random.default_rng(1)
    centres = mesh.vertices[rng.choice(mesh.n_vertices, joints, replace=False)]
    d = np.linalg.norm(mesh.vertices[:, None] - centres[None], axis=2) / mesh.diagonal
    weights = np.exp(-((d / 0.25) ** 2))
    weights /= weights.sum(axis=1, keepdims=True)
    lo, hi = mesh.bounds
    known = mesh.vertices[:, 0] < lo[0] + 0.3 * (hi[0] - lo[0])
    fallback = np.zeros_like(weights)
    fallback[:, 0] = 1.0
    return weights, known, fallback


def test_weights_inpainted_on_the_proxy_follow_the_inpainting_on_the_mesh(skin_target):
    from facerig.method.refine import inpaint_on_proxy, inpaint_weights

    _, _, target = skin_target
    weights, known, fallback = _inpainting_case(target)
    full = inpaint_weights(target.triangles, weights, known, fallback)
    errors = []
    for size in (2000, 8000):
        proxied = inpaint_on_proxy(target, weights, known, fallback, cluster_proxy(target, size))
        assert np.array_equal(proxied[known], full[known])  # the known weights are kept
        assert np.allclose(proxied.sum(axis=1), 1.0) and proxied.min() >= 0.0
        errors.append(np.abs(proxied - full).max(axis=1)[~known])
    # both are harmonic fills of the uniform graph Laplacian, on meshes of other densities: they
    # agree within a few hundredths, closer on a finer proxy (measured: mean 0.025 and 0.012)
    assert errors[1].max() < 0.06 and errors[1].mean() < 0.02, (errors[1].max(), errors[1].mean())
    assert errors[1].mean() < 0.75 * errors[0].mean()
    # and no seam where the band solved on the mesh meets the weights carried from the proxy
    e = np.concatenate([target.triangles[:, [0, 1]], target.triangles[:, [1, 2]], target.triangles[:, [2, 0]]])
    jump = np.abs(proxied[e[:, 0]] - proxied[e[:, 1]]).max()
    assert jump <= np.abs(full[e[:, 0]] - full[e[:, 1]]).max() + 0.01


def test_a_part_with_no_known_weight_keeps_the_fallback_through_the_proxy(skin_target):
    from facerig.method.refine import inpaint_on_proxy

    _, _, target = skin_target
    far = target.vertices + np.array([10.0 * target.diagonal, 0.0, 0.0])
    both = FaceMesh(np.vstack([target.vertices, far]), np.vstack([target.triangles, target.triangles + len(far)]))
    weights, known, fallback = _inpainting_case(both)
    known[target.n_vertices :] = False  # the copy far off: nothing known
    out = inpaint_on_proxy(both, weights, known, fallback, cluster_proxy(both, 4000))
    assert np.array_equal(out[target.n_vertices :], fallback[target.n_vertices :])


def test_a_dense_target_is_posed_on_its_proxy_as_on_itself(monkeypatch):
    import facerig.method.headpose as headpose_module
    import facerig.method.proxy as proxy_module
    from devkit.procedural import procedural_head
    from facerig.method.headpose import head_pose, pose_mesh, target_head
    from facerig.options import RigOptions
    from facerig.pluginmanager import get_registry

    human = load_reference("human")
    target, _ = procedural_head(5, "human", subdivisions=4)
    options, descriptors = RigOptions(), get_registry().descriptors()
    head = target_head(target, options)
    assert pose_mesh(target) is target  # a target of this size is posed on itself
    headpose_module._FOUND.clear()
    itself = head_pose(target, head, target, human, options, descriptors)
    monkeypatch.setattr(headpose_module, "SCAN_PROXY_ABOVE", target.n_triangles - 1)  # counted dense
    monkeypatch.setattr(proxy_module, "PROXY_TRIANGLES", 1500)
    assert pose_mesh(target).n_triangles < target.n_triangles / 4
    headpose_module._FOUND.clear()
    proxied = head_pose(target, head, target, human, options, descriptors)
    headpose_module._FOUND.clear()
    angle = np.degrees(np.arccos(np.clip((np.trace(itself.rotation.T @ proxied.rotation) - 1) / 2, -1, 1)))
    assert angle < 3.0 and (proxied.facing, proxied.up) == (itself.facing, itself.up)


def test_closest_on_triangles_is_trimesh_closest_point_bit_for_bit():
    from facerig.method.transfer import closest_on_triangles

    rng = np.random.default_rng(3)
    tri = rng.normal(size=(6000, 3, 3))
    tri[:500, 1] = tri[:500, 0]  # A = B: a segment
    tri[500:800, 2] = tri[500:800, 0]  # A = C
    tri[800:900] = tri[800:900, :1]  # a point
    tri[900:1000, 2] = 2 * tri[900:1000, 1] - tri[900:1000, 0]  # collinear corners
    points = rng.normal(size=(6000, 3)) * rng.choice([0.1, 1.0, 10.0], size=(6000, 1))
    with np.errstate(all="ignore"):
        expected = trimesh.triangles.closest_point(tri, points)
    assert np.array_equal(closest_on_triangles(tri, points), expected, equal_nan=True)


def test_the_refinement_search_finds_the_nearest_target_vertex_within_the_cut_off():
    from scipy.spatial import cKDTree

    from facerig.method.refine import _closest_vertex, point_tree

    rng = np.random.default_rng(4)
    surface = rng.uniform(-1, 1, size=(20000, 3)) * [1.0, 1.0, 0.01]
    x = rng.uniform(-1.5, 1.5, size=(3000, 3)) * [1.0, 1.0, 0.2]
    dist, j = _closest_vertex(point_tree(surface), x, 0.1)
    d_all, j_all = cKDTree(surface).query(x)
    near = d_all <= 0.1
    assert near.any() and not near.all()
    assert np.array_equal(dist[near], d_all[near]) and np.array_equal(j[near], j_all[near])
    assert np.isinf(dist[~near]).all() and (j[~near] == 0).all()


def test_used_vertices_are_those_np_unique_finds():
    from facerig.mesh import used_vertices

    triangles = np.random.default_rng(5).integers(0, 500, size=(300, 3))
    assert np.array_equal(used_vertices(700, triangles), np.unique(triangles))


def test_exact_closest_points_are_never_farther_than_the_candidate_search(human):
    """libigl's AABB tree finds the closest point of the whole mesh: where the twelve nearest
    centroids held it, the same point; elsewhere a nearer one."""
    rng = np.random.default_rng(1)
    mesh = human.mesh
    near = mesh.vertices[rng.integers(0, mesh.n_vertices, 2000)] + rng.normal(0, 0.02 * mesh.diagonal, (2000, 3))
    exact = closest_points(mesh, near)
    searched = closest_points(mesh, near, candidates=12)
    assert np.all(exact.distance <= searched.distance + 1e-12)
    same = exact.distance >= searched.distance - 1e-12
    assert same.mean() > 0.95
    np.testing.assert_allclose(exact.points[same], searched.points[same], atol=1e-9 * mesh.diagonal)


def test_the_correspondence_projection_finds_the_closest_qualifying_triangle(human):
    """The projection onto the fitted reference: never farther than the search among the
    nearest centroids' triangles did (the exact closest triangle of the point's component when
    its normal agrees, that search where it does not), and on a triangle that qualifies."""
    from facerig.method.correspond import MatchOptions, SurfaceMatch, vertex_components

    rng = np.random.default_rng(2)
    mesh = human.mesh
    fitted = mesh.vertices + rng.normal(0, 1e-3 * mesh.diagonal, mesh.vertices.shape)
    match = SurfaceMatch(mesh, fitted, MatchOptions())
    pick = rng.integers(0, mesh.n_vertices, 3000)
    points = fitted[pick] + rng.normal(0, 0.01 * mesh.diagonal, (3000, 3))
    normals = mesh.vertex_normals[pick] + rng.normal(0, 0.5, (3000, 3))
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    component = vertex_components(mesh.n_vertices, mesh.triangles)[pick]
    got = match.project(points, normals, component)
    old = match._project_block(points, normals, component)
    vertex_component = vertex_components(mesh.n_vertices, mesh.triangles)

    def qualifies(hits):
        cos = np.einsum("nc,nc->n", match._fitted_normals[hits.triangles], normals)
        return (cos >= match.options.project_cos) & (vertex_component[mesh.triangles[hits.triangles, 0]] == component)

    found = qualifies(old)  # the search found a qualifying triangle: one at least as near
    assert np.all(qualifies(got)[found]) and np.all(got.distance[found] <= old.distance[found] + 1e-12)
    assert np.mean(np.abs(got.distance - old.distance) < 1e-12) > 0.9
    # the hits are on the reference at rest, at the same barycentric coordinates
    rest = np.einsum("nk,nkd->nd", got.barycentric, mesh.vertices[mesh.triangles[got.triangles]])
    np.testing.assert_allclose(got.points, rest, atol=1e-12 * mesh.diagonal)


def test_row_norms_leave_out_subnormal_squares_and_keep_the_bits():
    from facerig.method.shapes import row_norms

    rng = np.random.default_rng(3)
    x = rng.normal(0, 1e-3, (1000, 3)).astype(np.float32)
    x[::3, 1] = 1e-22  # a component whose square is subnormal, beside normal ones
    x[1::7] = np.float32(3e-21)  # a row of such components only
    plain = np.sqrt(x[:, 0] * x[:, 0] + x[:, 1] * x[:, 1] + x[:, 2] * x[:, 2])
    got = row_norms(x)
    tiny = np.zeros(len(x), bool)
    tiny[1::7] = True
    assert np.array_equal(got[~tiny], plain[~tiny])
    assert np.all(got[tiny] == 0.0) and got.dtype == np.float32
