import numpy as np
import pytest
import trimesh

from devkit.procedural import procedural_head
from facerig.mesh import FaceMesh
from facerig.method.depth import frontal_depth


def _sphere(radius=2.0, centre=(0.3, -0.2, 0.5), subdivisions=5):
    s = trimesh.creation.icosphere(subdivisions=subdivisions, radius=radius)
    return FaceMesh(s.vertices + np.asarray(centre), s.faces)


def test_sphere_depth_matches_formula():
    r, c = 2.0, np.array([0.3, -0.2, 0.5])
    mesh = _sphere(r, c)
    img = frontal_depth(mesh, resolution=128, framing="bbox")
    f = img.framing
    n = f.resolution
    idx = (np.arange(n) + 0.5) / n
    u, v = np.meshgrid(idx, 1 - idx)
    xy = f.uv_to_xy(np.stack([u, v], -1))
    rho2 = ((xy - c[:2]) ** 2).sum(-1)
    inside = rho2 < (0.97 * r) ** 2  # away from the silhouette, where facets matter most
    expected = (f.z_top - (c[2] + np.sqrt(r**2 - rho2[inside]))) / (2 * f.half_size)
    assert img.mask[inside].all()
    # an icosphere of 5 subdivisions is within 0.1 % of the radius of the true sphere
    assert np.abs(img.depth[inside] - expected).max() < 2e-3 * r / (2 * f.half_size) * 2
    assert not img.mask[rho2 > (1.01 * r) ** 2].any()


def test_plane_depth_is_constant_and_reprojection_lands_on_surface():
    g = trimesh.creation.box(extents=(4.0, 3.0, 0.0001))
    plane = FaceMesh(g.vertices, g.faces)
    img = frontal_depth(plane, resolution=64, framing="bbox")
    d = img.depth[img.mask]
    assert np.ptp(d) < 1e-9
    z_front = plane.bounds[1][2]
    assert d[0] == pytest.approx((img.framing.z_top - z_front) / (2 * img.framing.half_size))
    uv = np.random.default_rng(0).uniform(0.2, 0.8, size=(50, 2))
    p = img.surface_points(uv)
    assert np.allclose(p[:, 2], z_front)


def test_sphere_reprojection_lands_on_surface():
    r, c = 2.0, np.array([0.3, -0.2, 0.5])
    img = frontal_depth(_sphere(r, c), resolution=128, framing="bbox")
    uv = np.random.default_rng(1).uniform(0.1, 0.9, size=(200, 2))
    p = img.surface_points(uv)
    assert np.abs(np.linalg.norm(p - c, axis=1) - r).max() < 2e-3 * r


def test_face_framing_is_invariant_to_scale_and_translation():
    mesh, _ = procedural_head(3, "human", subdivisions=4)
    a = frontal_depth(mesh, resolution=128)
    moved = mesh.with_vertices(mesh.vertices * 0.013 + [4.0, -2.0, 7.0])
    b = frontal_depth(moved, resolution=128)
    assert a.framing.method == b.framing.method == "face"
    assert (a.mask == b.mask).mean() > 0.999
    both = a.mask & b.mask
    assert np.abs(a.depth[both] - b.depth[both]).max() < 1e-6


def test_face_framing_of_face_crop_and_whole_head_agree():
    head, fp = procedural_head(5, "human", subdivisions=5, crop="head")
    face, _ = procedural_head(5, "human", subdivisions=5, crop="face")
    a, b = frontal_depth(head, resolution=128), frontal_depth(face, resolution=128)
    nose_a = a.framing.xy_to_uv(fp["nose_tip"][:2])
    nose_b = b.framing.xy_to_uv(fp["nose_tip"][:2])
    assert np.linalg.norm(nose_a - nose_b) < 0.03
    assert a.framing.half_size == pytest.approx(b.framing.half_size, rel=0.15)


def test_facing_axis_option():
    mesh, _ = procedural_head(2, "human", subdivisions=4)
    # the same head modelled Z-up, looking along -y (the usual DCC front view)
    rot = np.array([[1.0, 0, 0], [0, 0, -1.0], [0, 1.0, 0]])  # canonical -> mesh coordinates
    turned = mesh.with_vertices(mesh.vertices @ rot.T)
    a = frontal_depth(mesh, resolution=96, framing="bbox")
    b = frontal_depth(turned, resolution=96, facing="-y", up="+z", framing="bbox")
    assert np.allclose(a.depth, b.depth, atol=1e-9)
    assert b.orientation.facing == "-y"
    # framed by the face: the same window to within a pixel (the head is exactly symmetric, so
    # which of two equal nose pixels is found first may differ by rounding)
    fa = frontal_depth(mesh, resolution=96).framing
    fb = frontal_depth(turned, resolution=96, facing="-y", up="+z").framing
    assert np.allclose(fa.center, fb.center, atol=2 * fa.pixel_size) and fa.half_size == pytest.approx(fb.half_size)
    a = frontal_depth(mesh, resolution=96)
    # without the option the same file is seen from the top of the head: a different image
    c = frontal_depth(turned, resolution=96)
    assert not np.allclose(a.depth, c.depth, atol=1e-3)


def test_depth_resolution_changes_nothing_but_sampling():
    mesh, _ = procedural_head(4, "human", subdivisions=4)
    lo, hi = frontal_depth(mesh, resolution=128), frontal_depth(mesh, resolution=256)
    assert lo.framing.center == pytest.approx(hi.framing.center, abs=1e-9)
    down = hi.depth.reshape(128, 2, 128, 2).mean(axis=(1, 3))
    m = lo.mask & hi.mask.reshape(128, 2, 128, 2).all(axis=(1, 3))
    assert np.median(np.abs(down[m] - lo.depth[m])) < 1e-3


def test_triangle_and_barycentric_buffers_map_pixels_back_to_the_mesh():
    mesh, _ = procedural_head(6, "human", subdivisions=4)
    img = frontal_depth(mesh, resolution=96)
    m = img.mask
    tri = img.mesh_c.triangles[img.triangle[m]]
    b = img.barycentric[m]
    assert np.allclose(b.sum(axis=1), 1.0) and b.min() > -1e-6
    rebuilt = np.einsum("pk,pkc->pc", b, img.mesh_c.vertices[tri])
    assert np.allclose(rebuilt, img.points[m], atol=1e-9 * mesh.diagonal)
    assert np.isnan(img.barycentric[~m]).all()


def test_a_turned_view_has_the_bounds_of_the_turned_mesh():
    from scipy.spatial.transform import Rotation

    from facerig.mesh import corner_bounds
    from facerig.method.depth import rotated_view

    rng = np.random.default_rng(3)
    points = rng.normal(size=(500, 3))
    rows = np.sort(rng.choice(500, 200, replace=False))
    assert np.array_equal(corner_bounds(points), np.stack([points.min(0), points.max(0)]))
    assert np.array_equal(corner_bounds(points, rows), np.stack([points[rows].min(0), points[rows].max(0)]))
    mask = np.zeros(500, bool)
    mask[rows] = True
    assert np.array_equal(corner_bounds(points, mask), corner_bounds(points, rows))
    head, _ = procedural_head(1, "human", subdivisions=3)
    # a vertex no triangle uses lies outside the head: neither bounds may count it
    spare = FaceMesh(np.vstack([head.vertices, [[50.0, 50.0, 50.0]]]), head.triangles)
    for mesh in (head, spare):
        r = Rotation.from_euler("xyz", [30, -70, 110], degrees=True).as_matrix()
        view = rotated_view(mesh, r)
        turned = FaceMesh(mesh.vertices @ r.T, mesh.triangles)
        assert np.array_equal(view.bounds, turned.bounds)
        assert np.all(view.bounds[1] < 40.0)
