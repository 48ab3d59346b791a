"""Dense refinement (facerig.method.refine): non-rigid ICP, landmark consistency, inpainting."""

import numpy as np
import pytest

from facerig.mesh import FaceMesh
from facerig.method.refine import (
    RefineOptions,
    boundary_vertices,
    consistent_pairs,
    inpaint_weights,
    refine,
)


def _grid(n: int = 31, size: float = 1.0):
    """A square sheet of (n x n) vertices in the z = 0 plane, facing +z."""
    u = np.linspace(-size / 2, size / 2, n)
    x, y = np.meshgrid(u, u, indexing="ij")
    v = np.column_stack([x.ravel(), y.ravel(), np.zeros(n * n)])
    idx = np.arange(n * n).reshape(n, n)
    a, b, c, d = idx[:-1, :-1].ravel(), idx[1:, :-1].ravel(), idx[1:, 1:].ravel(), idx[:-1, 1:].ravel()
    tris = np.vstack([np.column_stack([a, b, c]), np.column_stack([a, c, d])])
    return FaceMesh(v, tris)


def _bump(v: np.ndarray, height: float = 0.12) -> np.ndarray:
    out = v.copy()
    out[:, 2] += height * np.exp(-(v[:, 0] ** 2 + v[:, 1] ** 2) / 0.08)
    return out


def test_a_known_deformation_is_recovered():
    ref = _grid(31)
    tgt = _grid(45).with_vertices(_bump(_grid(45).vertices))  # another density, bumped
    truth = _bump(ref.vertices)
    before = np.abs(ref.vertices[:, 2] - truth[:, 2]).max()
    corners = np.array([[-0.5, -0.5, 0], [0.5, -0.5, 0], [0.5, 0.5, 0], [-0.5, 0.5, 0], [0, 0, 0]], float)
    out = refine(ref, ref.vertices, tgt, corners, _bump(corners))
    after = np.abs(out.mesh.vertices[:, 2] - truth[:, 2])
    assert before > 0.1
    assert after.max() < 0.1 * before
    assert np.median(after) < 0.01 * before


def test_the_factorisation_is_made_once_per_level():
    ref = _grid(15)
    tgt = ref.with_vertices(_bump(ref.vertices))
    opts = RefineOptions(stiffness=(1e3, 1e2, 10.0), landmark_weight=(0.1, 0.05, 0.02), iterations=5, tolerance=0.0)
    out = refine(ref, ref.vertices, tgt, np.zeros((0, 3)), np.zeros((0, 3)), options=opts)
    assert out.levels == 3 and out.factorisations == 3 and out.iterations == 15


def test_a_level_stops_once_no_vertex_moves_and_lands_where_running_on_would():
    ref = _grid(21)
    tgt = _grid(33).with_vertices(_bump(_grid(33).vertices))
    corners = np.array([[-0.5, -0.5, 0], [0.5, -0.5, 0], [0.5, 0.5, 0], [-0.5, 0.5, 0], [0, 0, 0]], float)
    fixed = RefineOptions(iterations=30, tolerance=0.0)
    early = RefineOptions(iterations=30, tolerance=1e-4)
    ran_on = refine(ref, ref.vertices, tgt, corners, _bump(corners), options=fixed)
    stopped = refine(ref, ref.vertices, tgt, corners, _bump(corners), options=early)
    assert stopped.iterations < ran_on.iterations == 30 * ran_on.levels
    assert np.abs(stopped.mesh.vertices - ran_on.mesh.vertices).max() < 0.01 * tgt.diagonal


def test_the_crop_edge_does_not_pull_the_surface():
    """A target cropped to half the sheet: the reference's other half keeps its shape instead of
    collapsing onto the crop's edge."""
    full = _grid(41)
    bumped = _bump(full.vertices)
    half, _ = full.with_vertices(bumped).submesh(full.vertices[full.triangles].mean(axis=1)[:, 0] < 0.05)
    ref = _grid(31)
    marks = np.array([[-0.5, -0.5, 0], [-0.5, 0.5, 0], [0, 0, 0], [0, -0.4, 0], [0, 0.4, 0]], float)
    out = refine(ref, ref.vertices, half, marks, _bump(marks))
    far = ref.vertices[:, 0] > 0.3  # well beyond the crop
    edge_x = half.vertices[boundary_vertices(half.n_vertices, half.triangles), 0].max()
    assert np.all(out.mesh.vertices[far, 0] > edge_x + 0.15)
    inside = ref.vertices[:, 0] < -0.1
    before = np.abs(ref.vertices[inside, 2] - _bump(ref.vertices)[inside, 2])
    after = np.abs(out.mesh.vertices[inside, 2] - _bump(ref.vertices)[inside, 2])
    assert after.max() < 0.6 * before.max()
    assert np.median(after) < 0.25 * np.median(before)


def test_an_inconsistent_landmark_pair_is_dropped():
    rng = np.random.default_rng(0)
    src = rng.uniform(-1, 1, (40, 3))
    tgt = src * 1.1 + 0.2
    tgt[7] += 0.5
    keep = consistent_pairs(src, tgt)
    assert not keep[7] and keep.sum() >= 36


def test_inpainting_fills_each_part_from_its_own_known_vertices():
    a = _grid(9)
    b = _grid(5)
    mesh = FaceMesh(np.vstack([a.vertices, b.vertices + 5.0]), np.vstack([a.triangles, b.triangles + a.n_vertices]))
    n = mesh.n_vertices
    w = np.zeros((n, 2))
    known = np.zeros(n, bool)
    left, right = a.vertices[:, 0] < -0.3, a.vertices[:, 0] > 0.3
    w[np.nonzero(left)[0], 0] = 1.0
    w[np.nonzero(right)[0], 1] = 1.0
    known[: a.n_vertices] = left | right
    fallback = np.tile([0.25, 0.75], (n, 1))
    out = inpaint_weights(mesh.triangles, w, known, fallback)
    assert np.allclose(out.sum(axis=1), 1.0)
    middle = np.nonzero(np.abs(a.vertices[:, 0]) < 0.01)[0]
    # harmonic: between the two sides, half-way on average (the sheet is point-symmetric)
    assert np.all((out[middle] > 0.2) & (out[middle] < 0.8))
    assert abs(out[middle, 0].mean() - 0.5) < 1e-6
    assert np.allclose(out[a.n_vertices :], fallback[a.n_vertices :])  # the part with no known vertex


@pytest.mark.slow
def test_the_refined_rig_is_at_least_as_good_on_an_ict_face(model):
    from devkit.datasets import ict_face, ict_reference
    from devkit.remesh import remesh
    from facerig import rig_face
    from facerig.conventions import FP_NAMES

    ref = ict_reference(model, "face")
    face, truth = ict_face(model, np.random.default_rng(3).standard_normal(100), None, "face")
    mesh = remesh(face, 6000, seed=11)

    def error(result):
        return np.mean([np.linalg.norm(result.feature_points[n] - truth[n]) for n in FP_NAMES]) / mesh.diagonal

    plain = rig_face(mesh, ref, resolution=192, refine=False, shapes="none")
    refined = rig_face(mesh, ref, resolution=192, shapes="none")
    assert "refine" in refined.timings and "refine" not in plain.timings
    assert refined.options.as_dict()["refine"] is True
    assert error(refined) <= error(plain) + 1e-4


def _scrambled_mesh(seed: int = 0):
    """A sheet with its vertices renumbered and some triangles repeated (edges of 3 and more)."""
    grid = _grid(13)
    rng = np.random.default_rng(seed)
    perm = rng.permutation(grid.n_vertices)
    tris = np.argsort(perm)[grid.triangles]
    return np.vstack([tris, tris[rng.choice(len(tris), 9, replace=False)]])


def test_the_edges_are_those_of_one_sort_of_the_edge_keys():
    from facerig.mesh import mesh_edges

    tris = _scrambled_mesh()
    e = np.sort(np.concatenate([tris[:, [0, 1]], tris[:, [1, 2]], tris[:, [2, 0]]]), axis=1)
    n = int(tris.max()) + 1
    keys, count = np.unique(e[:, 0] * n + e[:, 1], return_counts=True)
    edges, got = mesh_edges(tris)
    assert edges.dtype == np.int64 and got.dtype == np.int64
    assert np.array_equal(edges, np.column_stack([keys // n, keys % n]))
    assert np.array_equal(got, count) and set(got.tolist()) >= {1, 2, 3}
    assert np.array_equal(edges, np.unique(e, axis=0))  # graph_laplacian's edges before
    none, zero = mesh_edges(np.zeros((0, 3), np.int64))
    assert none.shape == (0, 2) and zero.shape == (0,)


def test_the_nearest_vertex_is_looked_for_only_where_asked():
    from facerig.method.refine import _closest_vertex, point_tree

    rng = np.random.default_rng(1)
    tree = point_tree(_grid(21).vertices)
    x = rng.uniform(-0.7, 0.7, (200, 3)) * [1, 1, 0.2]
    only = rng.random(200) < 0.6
    dist, j = _closest_vertex(tree, x, 0.1)
    d_only, j_only = _closest_vertex(tree, x, 0.1, only)
    assert np.array_equal(d_only[only], dist[only]) and np.array_equal(j_only[only], j[only])
    assert np.all(np.isinf(d_only[~only])) and np.all(j_only[~only] == 0)
    assert np.isinf(dist).any() and np.isfinite(dist[only]).any()  # some beyond the bound, some not


def test_the_proxy_cells_sum_their_vertices_as_bincount_does():
    from facerig.method.refine import _cell_sums

    rng = np.random.default_rng(2)
    n, k = 5000, 70
    cluster = rng.integers(0, k, n)
    values = rng.random((n, 6)) * (rng.random((n, 6)) < 0.3)
    rows = np.flatnonzero(rng.random(n) < 0.7)
    sums = _cell_sums(cluster, rows, k, n) @ values
    for j in range(values.shape[1]):
        assert np.array_equal(sums[:, j], np.bincount(cluster[rows], values[rows, j], minlength=k))
