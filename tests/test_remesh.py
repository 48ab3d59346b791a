"""Re-meshing keeps the surface, its outline and its parts, and changes the topology."""

import numpy as np
import pytest
import trimesh
from scipy.spatial import cKDTree

from devkit.remesh import crop, remesh
from facerig.mesh import FaceMesh


def _open_cap_with_ball():
    """An open spherical cap (one boundary loop) and a small closed ball: two parts."""
    sphere = trimesh.creation.icosphere(subdivisions=5, radius=10.0)
    keep = sphere.triangles_center[:, 2] > -3.0  # an open cap, boundary near z = -3
    cap = sphere.submesh([np.nonzero(keep)[0]], append=True)
    ball = trimesh.creation.icosphere(subdivisions=3, radius=1.5)
    ball.apply_translation([0.0, 0.0, 11.0])
    v = np.vstack([cap.vertices, ball.vertices])
    t = np.vstack([cap.faces, ball.faces + len(cap.vertices)])
    part = np.r_[np.zeros(len(cap.faces), np.int32), np.ones(len(ball.faces), np.int32)]
    return FaceMesh(v, t, part_of_triangle=part, part_names=("skin", "eye"))


def _boundary_edges(mesh: FaceMesh) -> np.ndarray:
    e = np.sort(mesh.triangles[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2), axis=1)
    u, c = np.unique(e, axis=0, return_counts=True)
    return u[c == 1]


def _distance_to_segments(points, a, b):
    ab = b - a
    t = np.clip(((points[:, None] - a[None]) * ab[None]).sum(-1) / (ab * ab).sum(-1)[None], 0, 1)
    closest = a[None] + t[..., None] * ab[None]
    return np.linalg.norm(points[:, None] - closest, axis=-1).min(1)


@pytest.fixture(scope="module")
def source():
    return _open_cap_with_ball()


@pytest.mark.parametrize("n", [1500, 6000, pytest.param(30000, marks=pytest.mark.slow)])
def test_triangle_count_in_range(source, n):
    out = remesh(source, n, seed=1)
    assert 0.85 * n <= out.n_triangles <= 1.15 * n
    assert out.part_names == source.part_names
    assert set(np.unique(out.part_of_triangle)) == {0, 1}


def test_surface_stays_close(source):
    out = remesh(source, 6000, seed=2)
    edge = np.sqrt(4 * out.trimesh.area / (np.sqrt(3) * out.n_triangles))
    # both ways: samples of the new surface near the old one, and of the old near the new
    for a, b in ((out, source), (source, out)):
        samples, _ = trimesh.sample.sample_surface_even(a.trimesh, 20000, seed=0)
        dense_b, _ = trimesh.sample.sample_surface_even(b.trimesh, 200000, seed=1)
        dist, _ = cKDTree(dense_b).query(samples)
        assert np.percentile(dist, 99) < 0.25 * edge
        assert dist.max() < 0.6 * edge


def test_boundary_is_kept(source):
    out = remesh(source, 3000, seed=3)
    old = _boundary_edges(source)
    new = _boundary_edges(out)
    assert len(new) > 20
    # new boundary vertices lie on the old outline, and the old outline is covered
    d_new = _distance_to_segments(out.vertices[np.unique(new)], source.vertices[old[:, 0]], source.vertices[old[:, 1]])
    d_old = _distance_to_segments(source.vertices[np.unique(old)], out.vertices[new[:, 0]], out.vertices[new[:, 1]])
    edge = np.sqrt(4 * out.trimesh.area / (np.sqrt(3) * out.n_triangles))
    assert d_new.max() < 0.05 * edge
    assert d_old.max() < 0.5 * edge
    # the closed ball stays closed
    ball, _ = out.submesh(out.part_of_triangle == 1)
    assert len(_boundary_edges(ball)) == 0


def test_topology_changes(source):
    out = remesh(source, source.n_triangles, seed=4)  # even at the same density
    n = min(out.n_vertices, source.n_vertices)
    same_index = np.linalg.norm(out.vertices[:n] - source.vertices[:n], axis=1) < 1e-9
    assert same_index.mean() < 0.001
    d, _ = cKDTree(source.vertices).query(out.vertices)
    assert (d < 1e-9).mean() < 0.25  # most vertices are new points, not old ones reordered


def test_deterministic(source):
    a = remesh(source, 4000, seed=5)
    b = remesh(source, 4000, seed=5)
    c = remesh(source, 4000, seed=6)
    assert np.array_equal(a.vertices, b.vertices) and np.array_equal(a.triangles, b.triangles)
    assert np.array_equal(a.part_of_triangle, b.part_of_triangle)
    assert not np.array_equal(a.triangles, c.triangles)  # the seed reorders


def test_seam_parts_are_remeshed_without_crack():
    # a plane split in two parts that share the seam vertices
    plane = trimesh.creation.box(extents=(10, 10, 1e-3)).subdivide().subdivide().subdivide()
    top = plane.triangles_center[:, 2] > 0
    m = plane.submesh([np.nonzero(top)[0]], append=True)
    part = (m.triangles_center[:, 0] > 0).astype(np.int32)
    mesh = FaceMesh(m.vertices, m.faces, part_of_triangle=part, part_names=("left", "right"))
    out = remesh(mesh, 2000, seed=0)
    # one outline only: the seam did not open
    be = _boundary_edges(out)
    inner = np.abs(out.vertices[np.unique(be)][:, :2]).max(1) < 4.9
    assert not inner.any()
    assert set(np.unique(out.part_of_triangle)) == {0, 1}


def test_crop(source):
    mask = source.vertices[source.triangles].mean(1)[:, 2] > 5.0
    out = crop(source, mask)
    assert out.n_triangles == int(mask.sum())
    assert out.n_vertices == len(np.unique(source.triangles[mask]))
    assert out.part_names == source.part_names
    assert np.array_equal(out.part_of_triangle, source.part_of_triangle[mask])
    with pytest.raises(ValueError):
        crop(source, np.zeros(source.n_triangles, bool))


def test_single_part_mesh():
    ball = trimesh.creation.icosphere(subdivisions=4, radius=2.0)
    mesh = FaceMesh(ball.vertices, ball.faces)
    out = remesh(mesh, 1000, seed=0)
    assert out.part_of_triangle is None and out.part_names == ("mesh",)
    assert 850 <= out.n_triangles <= 1150
    r = np.linalg.norm(out.vertices, axis=1)
    assert np.abs(r - 2.0).max() < 0.05
    with pytest.raises(ValueError):
        remesh(mesh, 2)


def test_remeshing_does_not_depend_on_earlier_calls():
    # pymeshlab keeps a parameter's value from the previous call of a filter when a later
    # call leaves it out; isotropic_remeshing names every parameter, so it cannot drift
    import pymeshlab
    import trimesh

    from devkit.remesh import isotropic_remeshing

    sphere = trimesh.creation.icosphere(subdivisions=3)

    def run():
        ms = pymeshlab.MeshSet()
        ms.add_mesh(pymeshlab.Mesh(sphere.vertices, sphere.faces))
        isotropic_remeshing(ms, pymeshlab.PercentageValue(4.0), pymeshlab.PercentageValue(1.0), iterations=3)
        return ms.current_mesh().vertex_matrix()

    first = run()
    other = pymeshlab.MeshSet()
    other.add_mesh(pymeshlab.Mesh(sphere.vertices, sphere.faces))
    other.meshing_isotropic_explicit_remeshing(
        targetlen=pymeshlab.PercentageValue(4.0),
        iterations=3,
        featuredeg=5.0,
        checksurfdist=False,
        smoothflag=False,
        swapflag=False,
    )
    np.testing.assert_array_equal(run(), first)
