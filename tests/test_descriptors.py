"""The built-in depth-image descriptors on synthetic depth images, and the sequence parser."""

import numpy as np
import pytest

from facerig.errors import InputError
from facerig.method.descriptors import (
    BUILTIN_DESCRIPTORS,
    DEFAULT_SEQUENCE,
    Step,
    antisymmetric_h,
    antisymmetric_v,
    as_sequence,
    gaussian,
    laplacian_gaussian,
    masked_gaussian,
    parse_sequence,
)

N = 128
SCALE = N / 1.56  # the face width in pixels of a framed depth image (WINDOW_HALF_SIZE 0.78)
BUMP = (60, 70)  # row, col of the bump's centre
BUMP_SIGMA = 8.0


def _bump(centre=BUMP, sigma=BUMP_SIGMA) -> np.ndarray:
    """A depth image with one Gaussian protrusion (a nose: the depth is least at its centre)."""
    rr, cc = np.mgrid[0:N, 0:N].astype(float)
    return 0.5 - 0.2 * np.exp(-((rr - centre[0]) ** 2 + (cc - centre[1]) ** 2) / (2 * sigma**2))


def _disc(centre=(64, 64), radius=55) -> np.ndarray:
    rr, cc = np.mgrid[0:N, 0:N]
    return (rr - centre[0]) ** 2 + (cc - centre[1]) ** 2 < radius**2


def _argmin(image, mask):
    return np.unravel_index(np.argmin(np.where(mask, image, np.inf)), image.shape)


def _argmax(image, mask):
    return np.unravel_index(np.argmax(np.where(mask, image, -np.inf)), image.shape)


@pytest.mark.parametrize("descriptor", [gaussian, laplacian_gaussian])
@pytest.mark.parametrize("radius", [0.03, 0.1])
def test_a_protrusion_is_the_minimum_at_its_centre(descriptor, radius):
    # radius 0.1 of the face width is a 12.6-pixel Gaussian here: the wide filter takes the
    # Fourier path of masked_gaussian, the narrow one the spatial path
    mask = _disc()
    out = descriptor(_bump(), mask, SCALE, radius)
    assert tuple(int(i) for i in _argmin(out, mask)) == BUMP


def test_laplacian_of_a_protrusion_is_negative_at_it_and_positive_around_it():
    mask = _disc()
    out = laplacian_gaussian(_bump(), mask, SCALE, 0.03)
    r, c = BUMP
    assert out[r, c] < 0
    # two and a half bump radii away the surface curves the other way (the foot of the bump)
    ring = int(2.5 * BUMP_SIGMA)
    assert all(out[r + dr, c + dc] > 0 for dr, dc in ((ring, 0), (-ring, 0), (0, ring), (0, -ring)))


@pytest.mark.parametrize(
    "descriptor, axis", [(antisymmetric_h, 1), (antisymmetric_v, 0), (gaussian, None), (laplacian_gaussian, None)]
)
def test_mirroring_the_face_flips_the_antisymmetric_filters_only(descriptor, axis):
    depth, mask = _bump(), _disc(centre=(60, 66))
    for flip in (0, 1):
        mirrored = descriptor(np.flip(depth, flip), np.flip(mask, flip), SCALE, 0.04)
        expected = np.flip(descriptor(depth, mask, SCALE, 0.04), flip)
        m = np.flip(mask, flip)
        sign = -1.0 if flip == axis else 1.0
        # float summation order differs between the two: 1e-9 of values about 1
        np.testing.assert_allclose(mirrored[m], sign * expected[m], atol=1e-9)


def test_antisymmetric_filters_are_extreme_on_the_flanks_of_a_bump():
    full = np.ones((N, N), bool)  # no mask border
    r, c = BUMP
    radius = 0.04
    # the derivative of a Gaussian bump seen through a Gaussian: extreme at sqrt(s^2 + sigma^2)
    offset = np.hypot(BUMP_SIGMA, radius * SCALE)
    h = antisymmetric_h(_bump(), full, SCALE, radius)
    (r_lo, c_lo), (r_hi, c_hi) = _argmin(h, full), _argmax(h, full)
    assert r_lo == r_hi == r  # on the bump's row
    assert abs((c - c_lo) - offset) < 1.0 and abs((c_hi - c) - offset) < 1.0  # depth falls, then rises
    v = antisymmetric_v(_bump(), full, SCALE, radius)
    (r_lo, c_lo), (r_hi, c_hi) = _argmin(v, full), _argmax(v, full)
    assert c_lo == c_hi == c
    assert abs((r - r_lo) - offset) < 1.0 and abs((r_hi - r) - offset) < 1.0
    # and zero across the axis of symmetry
    assert np.abs(h[:, c]).max() < 1e-9 * np.abs(h).max()
    assert np.abs(v[r, :]).max() < 1e-9 * np.abs(v).max()


@pytest.mark.parametrize("name", sorted(BUILTIN_DESCRIPTORS))
def test_the_mask_is_respected(name):
    descriptor = BUILTIN_DESCRIPTORS[name]
    depth, mask = _bump(), _disc()
    out = descriptor(depth, mask, SCALE, 0.05)
    # the background takes the highest value, so no watershed basin seeds there
    assert np.all(out[~mask] == out[mask].max())
    # what lies outside the mask does not reach the face
    noisy = np.where(mask, depth, np.random.default_rng(0).uniform(-5, 5, depth.shape))
    np.testing.assert_array_equal(descriptor(noisy, mask, SCALE, 0.05)[mask], out[mask])


def test_masked_gaussian_of_a_constant_is_the_constant_up_to_the_mask_border():
    mask = _disc()
    out = masked_gaussian(np.full((N, N), 0.25), mask, 6.0)
    np.testing.assert_allclose(out[mask], 0.25, rtol=1e-9)  # normalised convolution: no dark rim
    assert np.all(out[~mask] == 0.0)


def test_radius_is_a_fraction_of_the_face_width():
    # the same face at twice the resolution gives the same image at twice the size
    depth, mask = _bump(), _disc()
    big = np.kron(depth, np.ones((2, 2)))
    big_mask = np.kron(mask, np.ones((2, 2))).astype(bool)
    small = gaussian(depth, mask, SCALE, 0.1)
    large = gaussian(big, big_mask, 2 * SCALE, 0.1)
    assert abs(large[_argmin(large, big_mask)] - small[_argmin(small, mask)]) < 2e-3
    assert np.max(np.abs(np.asarray(_argmin(large, big_mask)) - 2 * np.asarray(BUMP))) <= 1


def test_parse_sequence_reads_name_radius_pairs():
    steps = parse_sequence(" gaussian:0.1, laplacian_gaussian:0.03 ,")
    assert steps == (Step("gaussian", 0.1), Step("laplacian_gaussian", 0.03))
    assert [s.label for s in steps] == ["gaussian(0.1)", "laplacian_gaussian(0.03)"]


@pytest.mark.parametrize(
    "text, message",
    [
        ("gaussian", "bad sequence step 'gaussian'"),
        ("gaussian:wide", "bad sequence step 'gaussian:wide'"),
        ("gaussian:0.1,:", "bad sequence step ':'"),
        ("", "empty descriptor sequence"),
        (" , ,", "empty descriptor sequence"),
    ],
)
def test_parse_sequence_errors_name_the_bad_step(text, message):
    with pytest.raises(InputError, match=message):
        parse_sequence(text)


def test_as_sequence_takes_steps_pairs_or_text():
    assert as_sequence(DEFAULT_SEQUENCE) == DEFAULT_SEQUENCE
    assert as_sequence([("gaussian", "0.1"), Step("antisymmetric_h", 0.04)]) == (
        Step("gaussian", 0.1),
        Step("antisymmetric_h", 0.04),
    )
    assert as_sequence("gaussian:0.1") == (Step("gaussian", 0.1),)
    for bad in ([("gaussian",)], [("gaussian", 0.1, 2)], [("gaussian", "wide")], [3]):
        with pytest.raises(InputError, match="bad descriptor sequence"):
            as_sequence(bad)
    with pytest.raises(InputError, match="empty"):
        as_sequence(())
