"""The 3D RBF and the surface queries of the transfer step, on known geometry."""

import numpy as np
import pytest
import trimesh

from facerig.errors import InputError
from facerig.mesh import FaceMesh
from facerig.method.depth import DepthImage, Framing
from facerig.method.orient import orientation
from facerig.method.transfer import closest_points, fit_warp_3d, snap_to_surface, spherical_projection


def _image(center, half_size, z_top, facing="+z", up="+y") -> DepthImage:
    """A depth image that only carries a framing and an orientation (what the 3D RBF reads)."""
    n = 8
    blank, fr = np.zeros((n, n)), Framing(center, half_size, z_top, n)
    return DepthImage(blank, blank > -1, blank.astype(int), np.zeros((n, n, 3)), fr, orientation(facing, up))


# two faces framed differently, one of them Z-up and looking along -y: the warp works in
# each face's normalised frame and must undo both framings and orientations
SRC = _image((0.0, 1.0), 2.0, 3.0)
TGT = _image((10.0, -4.0), 30.0, 50.0, facing="-y", up="+z")


def _landmarks(n=60, seed=0):
    return np.random.default_rng(seed).uniform(-2.0, 2.0, (n, 3)) + [0.0, 1.0, 0.0]


def _bend(p):
    """A smooth non-affine map into the target's coordinates (units about 15 times larger)."""
    x, y, z = p.T
    return np.column_stack([15 * x + 2 * np.sin(y), -15 * z + 0.5 * x * y, 15 * y + 3 * np.cos(x)]) + [10, 0, -4]


def _sphere(subdivisions=2, radius=1.5, centre=(0.2, -0.1, 0.3)) -> FaceMesh:
    s = trimesh.creation.icosphere(subdivisions, radius)
    return FaceMesh(s.vertices + centre, s.faces)


def _wavy_sheet(n=12) -> FaceMesh:
    """An open, non-convex height field z = f(x, y) over [-1, 1]^2."""
    t = np.linspace(-1.0, 1.0, n)
    x, y = np.meshgrid(t, t)
    z = 0.3 * np.sin(3 * x) * np.cos(2 * y)
    ij = np.arange(n * n).reshape(n, n)
    a, b, c, d = ij[:-1, :-1].ravel(), ij[:-1, 1:].ravel(), ij[1:, :-1].ravel(), ij[1:, 1:].ravel()
    tris = np.concatenate([np.column_stack([a, b, d]), np.column_stack([a, d, c])])
    return FaceMesh(np.column_stack([x.ravel(), y.ravel(), z.ravel()]), tris)


def _exact_distance(mesh: FaceMesh, points) -> np.ndarray:
    return trimesh.proximity.closest_point(mesh.trimesh, points)[1]


def test_warp_reproduces_an_affine_map_exactly_in_both_directions():
    # the spline's affine part reproduces an affine map whatever the smoothing (kernel weights 0)
    a = np.array([[14.0, 1.0, -2.0], [0.5, -3.0, 16.0], [1.0, 13.0, 0.5]])
    s = _landmarks()
    t = s @ a.T + [10.0, -4.0, 20.0]
    warp = fit_warp_3d(s, t, SRC, TGT, smoothing=1e-3)
    other = _landmarks(25, seed=1)  # points that are not landmarks
    np.testing.assert_allclose(warp.source_to_target(other), other @ a.T + [10.0, -4.0, 20.0], atol=1e-9 * 30)
    np.testing.assert_allclose(warp.target_to_source(other @ a.T + [10.0, -4.0, 20.0]), other, atol=1e-9)


def test_warp_without_smoothing_interpolates_the_landmarks_both_ways():
    s = _landmarks()
    t = _bend(s)
    warp = fit_warp_3d(s, t, SRC, TGT, smoothing=0.0)
    np.testing.assert_allclose(warp.source_to_target(s), t, atol=1e-8 * 30)
    np.testing.assert_allclose(warp.target_to_source(t), s, atol=1e-8)
    # between the landmarks the two directions are each other's inverse up to the spline's
    # error: half a percent of the 4-unit landmark cloud (measured: 0.013 units at most)
    mid = _landmarks(25, seed=2) * 0.8 + [0.0, 0.2, 0.0]
    back = warp.target_to_source(warp.source_to_target(mid))
    assert np.linalg.norm(back - mid, axis=1).max() < 0.005 * 4.0


def test_warp_ignores_landmarks_off_the_surface_and_duplicates():
    s = _landmarks(30)
    t = _bend(s)
    s_nan = np.vstack([s, np.full((9, 3), np.nan), s[:5]])  # step-0 frame landmarks, repeats
    t_nan = np.vstack([t, np.full((9, 3), np.nan), t[:5]])
    clean = fit_warp_3d(s, t, SRC, TGT, smoothing=0.0)
    messy = fit_warp_3d(s_nan, t_nan, SRC, TGT, smoothing=0.0)
    probe = _landmarks(10, seed=3)
    np.testing.assert_allclose(messy.source_to_target(probe), clean.source_to_target(probe), atol=1e-9)


def test_warp_needs_five_landmarks_on_the_surface():
    s = _landmarks(4)
    with pytest.raises(InputError, match="only 4 landmark pairs"):
        fit_warp_3d(np.vstack([s, np.full((8, 3), np.nan)]), np.vstack([_bend(s), np.zeros((8, 3))]), SRC, TGT)


@pytest.mark.parametrize("mesh", [_sphere(), _wavy_sheet()], ids=["sphere", "wavy sheet"])
def test_closest_points_match_trimesh_exactly(mesh):
    rng = np.random.default_rng(4)
    lo, hi = mesh.bounds
    points = rng.uniform(lo - 0.3, hi + 0.3, (400, 3))
    hits = closest_points(mesh, points)
    exact = _exact_distance(mesh, points)
    np.testing.assert_allclose(hits.distance, exact, atol=1e-9)
    np.testing.assert_allclose(np.linalg.norm(hits.points - points, axis=1), hits.distance, atol=1e-12)
    # the triangle and barycentric coordinates put the point where it is
    corners = mesh.vertices[mesh.triangles[hits.triangles]]
    np.testing.assert_allclose(np.einsum("nk,nkd->nd", hits.barycentric, corners), hits.points, atol=1e-9)
    assert hits.barycentric.min() >= 0.0
    np.testing.assert_allclose(hits.barycentric.sum(axis=1), 1.0, atol=1e-12)


def test_snap_to_surface_lands_on_the_surface_and_keeps_surface_points():
    mesh = _sphere(3)
    rng = np.random.default_rng(5)
    points = rng.normal(size=(200, 3)) * 0.8 + mesh.bounds.mean(axis=0)
    snapped = snap_to_surface(mesh, points)
    assert _exact_distance(mesh, snapped).max() < 1e-9  # on the surface
    np.testing.assert_allclose(np.linalg.norm(snapped - points, axis=1), _exact_distance(mesh, points), atol=1e-9)
    np.testing.assert_allclose(snap_to_surface(mesh, snapped), snapped, atol=1e-12)
    np.testing.assert_allclose(snap_to_surface(mesh, mesh.vertices), mesh.vertices, atol=1e-12)


def test_spherical_projection_moves_points_along_the_ray_from_the_centre():
    mesh = _sphere(3)
    centre = mesh.bounds.mean(axis=0)
    rng = np.random.default_rng(6)
    direction = rng.normal(size=(300, 3))
    direction /= np.linalg.norm(direction, axis=1, keepdims=True)
    points = centre + direction * rng.uniform(0.3, 3.0, (300, 1))  # inside and outside
    hits = spherical_projection(mesh, points, centre)
    assert _exact_distance(mesh, hits.points).max() < 1e-9  # on the surface
    along = hits.points - centre
    # on the ray through the point, on the point's side of the centre (not the far side)
    np.testing.assert_allclose(np.cross(along, direction), 0.0, atol=1e-9)
    assert np.all(np.einsum("nd,nd->n", along, direction) > 0)
    np.testing.assert_allclose(hits.distance, np.linalg.norm(hits.points - points, axis=1), atol=1e-12)
    corners = mesh.vertices[mesh.triangles[hits.triangles]]
    np.testing.assert_allclose(np.einsum("nk,nkd->nd", hits.barycentric, corners), hits.points, atol=1e-9)


def test_spherical_projection_falls_back_to_the_closest_point_when_the_line_misses():
    sheet = _wavy_sheet()
    centre = np.array([0.0, 0.0, -2.0])  # below the sheet
    inside = np.array([[0.3, -0.2, 0.5], [-0.5, 0.4, 0.8]])  # lines from the centre cross the sheet
    beside = np.array([[4.0, 0.0, -2.0], [0.0, -5.0, -1.9]])  # nearly horizontal lines miss it
    hits = spherical_projection(sheet, np.vstack([inside, beside]), centre)
    along = hits.points[:2] - centre
    np.testing.assert_allclose(np.cross(along, inside - centre), 0.0, atol=1e-9)
    closest = closest_points(sheet, beside)
    np.testing.assert_allclose(hits.points[2:], closest.points, atol=1e-12)
    np.testing.assert_array_equal(hits.triangles[2:], closest.triangles)


def test_closest_points_refuse_points_that_are_not_finite():
    mesh = _sphere(2)
    with pytest.raises(ValueError, match="non-finite"):
        closest_points(mesh, np.array([[0.0, np.nan, 0.0]]))


def test_a_mesh_s_tree_lives_as_long_as_its_owner_and_no_longer():
    import gc
    import subprocess
    import sys

    from facerig import mesh as mesh_module

    mesh = _sphere()
    copy = FaceMesh(mesh.vertices.copy(), mesh.triangles.copy())
    before = len(mesh_module._TREES)
    tree = copy.triangle_tree
    assert len(mesh_module._TREES) == before + 1
    assert tree.squared_distance(copy.vertices, copy.triangles.astype(np.int64), copy.vertices[:3])[0].max() < 1e-20
    del tree, copy
    gc.collect()
    assert len(mesh_module._TREES) == before
    # a tree still referenced at exit is gone before libigl is unloaded: nothing reported
    code = (
        "import sys, numpy as np\n"
        "from facerig.mesh import FaceMesh\n"
        "m = FaceMesh(np.eye(3), np.array([[0, 1, 2]]))\n"
        "m.triangle_tree\n"
        "sys.kept = m\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert done.returncode == 0 and "leak" not in done.stderr.lower(), done.stderr
