import numpy as np

from devkit.procedural import procedural_head
from facerig.method.depth import frontal_depth
from facerig.method.register import (
    LandmarkPairs,
    MirrorPlane,
    RegisterOptions,
    match_basins,
    mirror_inconsistent,
    register,
    warp_2d,
)
from facerig.method.watershed import Basins
from facerig.pluginmanager import get_registry


def _warp(xy):
    """A smooth, known deformation of the face plane (cm): up to ~0.45 cm."""
    x, y = xy[..., 0], xy[..., 1]
    return np.stack([x + 0.35 * np.sin(y / 4.0) + 0.03 * x, y + 0.3 * np.sin(x / 5.0) - 0.02 * y], axis=-1)


def test_registration_recovers_a_known_smooth_warp():
    mesh, _ = procedural_head(11, "human", subdivisions=5)
    v = mesh.vertices.copy()
    v[:, :2] = _warp(v[:, :2])
    warped = mesh.with_vertices(v)
    src = frontal_depth(mesh, resolution=256)
    tgt = frontal_depth(warped, resolution=256)
    pairs, steps = register(src, tgt, get_registry().descriptors())
    found = pairs.step >= 0
    assert found.sum() >= 30, steps
    s_xy = src.framing.uv_to_xy(pairs.source_2d[found])
    t_xy = tgt.framing.uv_to_xy(pairs.target_2d[found])
    err_px = np.linalg.norm(_warp(s_xy) - t_xy, axis=1) / tgt.framing.pixel_size
    # seeds are pixel minima of filtered images, so a warped face moves them by a pixel or two
    assert np.median(err_px) < 2.0, np.percentile(err_px, [50, 90, 100])
    # measured: median 1.1 px, 90th percentile 5 px, worst 9 px of 256
    assert np.percentile(err_px, 90) < 6.5, np.percentile(err_px, [50, 90, 100])
    assert err_px.max() < 13.0, np.percentile(err_px, [50, 90, 100])
    # and the 3D re-projections lie on each surface where the 2D landmarks are
    assert np.isfinite(pairs.source_3d[found]).all() and np.isfinite(pairs.target_3d[found]).all()


def test_match_is_bidirectional():
    """Two basins match only when each seed falls in the other's basin (paper, Fig. 2a)."""
    from facerig.method.depth import DepthImage, Framing
    from facerig.method.orient import orientation

    n = 32
    fr = Framing((0.0, 0.0), 1.0, 1.0, n)
    blank = np.zeros((n, n))
    img = DepthImage(blank, np.ones((n, n), bool), np.zeros((n, n), int), np.zeros((n, n, 3)), fr, orientation())
    # source: left half basin 1, right half basin 2; target: a narrow left strip is basin 1
    ls = np.where(np.arange(n)[None, :] < n // 2, 1, 2).repeat(n, 0).astype(np.int32)
    lt = np.where(np.arange(n)[None, :] < 4, 1, 2).repeat(n, 0).astype(np.int32)
    src = Basins(ls, np.array([[16, 8], [16, 24]]))
    tgt = Basins(lt, np.array([[16, 2], [16, 24]]))
    ident = warp_2d(np.array([[0, 0], [1, 0], [0, 1], [1, 1.0]]), np.array([[0, 0], [1, 0], [0, 1], [1, 1.0]]))
    i, j = match_basins(src, tgt, img, img, ident, ident)
    # source seed 0 (col 8) falls in target basin 2, whose seed falls back in source basin 2:
    # only the right-hand pair is mutual
    assert list(zip(i.tolist(), j.tolist())) == [(1, 1)]


def test_more_steps_give_more_landmarks():
    mesh, _ = procedural_head(1, "human", subdivisions=4)
    other, _ = procedural_head(2, "human", subdivisions=4)
    src, tgt = frontal_depth(mesh, resolution=192), frontal_depth(other, resolution=192)
    d = get_registry().descriptors()
    few, _ = register(src, tgt, d, RegisterOptions(sequence=RegisterOptions().sequence[:2]))
    many, _ = register(src, tgt, d)
    assert len(many) > len(few)


def test_a_pair_its_mirror_partner_contradicts_is_dropped():
    """A symmetric grid of landmarks on both faces (the target wider and shifted); one target
    landmark moved 0.1 of the window away: that pair, not its mirror partner, is dropped."""
    u, v = np.meshgrid(np.linspace(0.15, 0.85, 6), np.linspace(0.15, 0.85, 6))
    uv = np.column_stack([u.ravel(), v.ravel()])
    source_3d = np.column_stack([uv - 0.5, np.zeros(len(uv))])
    target_3d = source_3d * [1.2, 1.0, 1.0] + [0.3, 0.1, 0.0]
    target_uv = uv * [1.2, 1.0] + [-0.1, 0.0]
    bad = 14
    target_3d[bad, 1] += 0.1
    target_uv[bad, 1] += 0.1
    pairs = LandmarkPairs(uv, target_uv, source_3d, target_3d, np.zeros(len(uv), int))
    plane = MirrorPlane(np.array([1.0, 0.0, 0.0]), 0.0)
    drop = mirror_inconsistent(pairs, plane, 1.0, 1.2)
    assert np.nonzero(drop)[0].tolist() == [bad]
    # symmetric targets: nothing is dropped
    pairs = LandmarkPairs(uv, uv, source_3d, source_3d * [1.2, 1.0, 1.0], np.zeros(len(uv), int))
    assert not mirror_inconsistent(pairs, plane, 1.0, 1.2).any()
