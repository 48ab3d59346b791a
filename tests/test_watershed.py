import numpy as np

from facerig.method.watershed import watershed_basins


def test_seeds_of_known_bumps_are_the_bumps():
    y, x = np.mgrid[0:128, 0:128].astype(float)
    centres = [(30, 40), (90, 30), (64, 100), (100, 95)]
    img = np.zeros_like(x)
    for r, c in centres:
        img -= np.exp(-((x - c) ** 2 + (y - r) ** 2) / (2 * 8.0**2))
    mask = np.ones_like(img, bool)
    b = watershed_basins(img, mask, min_distance=5)
    assert sorted(map(tuple, b.seeds.tolist())) == sorted(centres)
    # each bump's seed is the bottom of its own basin
    for k, (r, c) in enumerate(b.seeds):
        assert b.labels[r, c] == k + 1
    assert set(np.unique(b.labels)) == set(range(1, len(centres) + 1))


def test_background_is_not_segmented():
    y, x = np.mgrid[0:64, 0:64].astype(float)
    img = -np.exp(-((x - 32) ** 2 + (y - 32) ** 2) / 50.0)
    mask = (x - 32) ** 2 + (y - 32) ** 2 < 25**2
    b = watershed_basins(img, mask, min_distance=3)
    assert (b.labels[~mask] == 0).all()
    assert (b.labels[mask] > 0).all()
    assert len(b) == 1 and tuple(b.seeds[0]) == (32, 32)


def test_empty_mask():
    b = watershed_basins(np.zeros((16, 16)), np.zeros((16, 16), bool))
    assert len(b) == 0


def test_seeds_lie_within_their_pixel_where_the_bump_is():
    y, x = np.mgrid[0:64, 0:64].astype(float)
    centres = [(20.3, 17.8), (44.6, 40.2)]
    img = np.zeros_like(x)
    for r, c in centres:
        img -= np.exp(-((x - c) ** 2 + (y - r) ** 2) / (2 * 4.0**2))
    b = watershed_basins(img, np.ones_like(img, bool), min_distance=5)
    found = sorted(map(tuple, b.points.tolist()))
    # a Gaussian is nearly a parabola at its bottom: within 0.05 pixel, against 0.3 when rounded
    np.testing.assert_allclose(found, sorted(centres), atol=0.05)
    assert np.abs(b.offsets).max() <= 0.5
