"""Step 4a — descriptors: the preprocessing sequence applied before each watershed (paper, §2).

Each descriptor is a plain function ``f(depth, mask, scale, radius) -> image`` over the depth
image: ``mask`` marks the face pixels, ``scale`` is the face width in pixels and ``radius`` a
fraction of it, so a change of resolution does not change behaviour. Filters are normalised by
the mask (a Gaussian of the face alone), so the background does not leak into the face.

The sequence goes from coarse to fine, as the paper asks: Gaussians of decreasing radius
(the global relief: nose, forehead, cheeks), a Laplacian followed by a Gaussian (edges: the
borders of the nose, eyes, mouth), and the horizontal and vertical anti-symmetric filters (odd
kernels, zero on symmetric regions, extreme on the flanks of the nose, brows, lips). Plugins add
descriptors through the ``facerig_descriptors`` hook; a step names one and its radius.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Step:
    """One step of the sequence: a descriptor name and its radius (fraction of face width)."""

    descriptor: str
    radius: float

    @property
    def label(self) -> str:
        return f"{self.descriptor}({self.radius:g})"


#: The default coarse-to-fine sequence (paper, Fig. 1 e-j).
DEFAULT_SEQUENCE: tuple[Step, ...] = (
    Step("gaussian", 0.10),
    Step("gaussian", 0.05),
    Step("laplacian_gaussian", 0.06),
    Step("laplacian_gaussian", 0.03),
    Step("antisymmetric_h", 0.04),
    Step("antisymmetric_v", 0.04),
    Step("gaussian", 0.025),
    Step("laplacian_gaussian", 0.015),
)


def masked_gaussian(image: np.ndarray, mask: np.ndarray, sigma: float, order=0) -> np.ndarray:
    """Gaussian filter of the masked pixels only (normalised convolution).

    Parameters
    ----------
    image : (n, n) array
    mask : (n, n) bool
        Pixels that count; the others neither contribute nor receive a value (0).
    sigma : float
        Radius in pixels.
    order : int or sequence of int
        Derivative order per axis, as in :func:`scipy.ndimage.gaussian_filter`.
    """
    m = mask.astype(np.float64)
    den = _gaussian(m, sigma)
    if np.all(np.asarray(order) == 0):
        num = _gaussian(image * m, sigma)
        out = np.divide(num, den, out=np.zeros_like(num), where=den > 1e-6)
    else:
        # derivative of the locally normalised surface: fill the background with the
        # normalised smooth first, so the mask border is not seen as a step
        base = masked_gaussian(image, mask, max(1.0, sigma / 4))
        filled = np.where(mask, image, base)
        from scipy import ndimage  # imported when first used: the plugin registry loads this module

        out = ndimage.gaussian_filter(filled, sigma, order=order, mode="nearest")
    return np.where(mask, out, 0.0)


#: Above this radius (pixels) a Gaussian is applied in the Fourier domain: same result (the
#: image is zero-padded, as mode="constant"), far less time than a wide spatial kernel.
FFT_SIGMA = 6.0


def _gaussian(image: np.ndarray, sigma: float) -> np.ndarray:
    """Gaussian filter with zero padding outside the image (``mode="constant"``)."""
    from scipy import ndimage

    if sigma <= FFT_SIGMA:
        return ndimage.gaussian_filter(image, sigma, mode="constant")
    pad = int(np.ceil(4.0 * sigma))
    padded = np.pad(image, pad)
    spectrum = ndimage.fourier_gaussian(np.fft.rfft2(padded), sigma, n=padded.shape[1])
    out = np.fft.irfft2(spectrum, s=padded.shape)
    return out[pad:-pad, pad:-pad]


def _finish(image: np.ndarray, mask: np.ndarray) -> np.ndarray:
    """Background gets the highest value, so no basin seeds there."""
    out = image.copy()
    out[~mask] = image[mask].max() if mask.any() else 0.0
    return out


def gaussian(depth, mask, scale, radius):
    """Gaussian of the depth: its minima are the protrusions (nose, forehead, cheeks, chin)."""
    return _finish(masked_gaussian(depth, mask, radius * scale), mask)


#: The Laplacian is not measured this many pixels (4-connected) from the background: it would
#: see the depth's jump there. :func:`laplacian_gaussian` gives these pixels 0.
LAPLACIAN_RIM = 2


def laplacian_gaussian(depth, mask, scale, radius):
    """Laplacian of the (lightly smoothed) depth, followed by a Gaussian of ``radius``.

    Minima are the concave creases (eye corners, nostril wings, mouth line, the nose's borders).
    The Laplacian is scaled by the squared face width, so the image is scale-free. Pixels within
    :data:`LAPLACIAN_RIM` of the background get 0.
    """
    from scipy import ndimage

    pre = masked_gaussian(depth, mask, max(1.0, 0.006 * scale))
    lap = ndimage.laplace(np.where(mask, pre, 0.0)) * scale**2
    inner = ndimage.binary_erosion(mask, iterations=LAPLACIAN_RIM)
    lap = np.where(inner, lap, 0.0)
    return _finish(-masked_gaussian(lap, inner, radius * scale), mask)


def antisymmetric_h(depth, mask, scale, radius):
    """Horizontal anti-symmetric filter (odd kernel along x: a Gaussian derivative)."""
    return _finish(masked_gaussian(depth, mask, radius * scale, order=(0, 1)) * scale, mask)


def antisymmetric_v(depth, mask, scale, radius):
    """Vertical anti-symmetric filter (odd kernel along y: a Gaussian derivative)."""
    return _finish(masked_gaussian(depth, mask, radius * scale, order=(1, 0)) * scale, mask)


#: The built-in descriptors (registered by the ``facerig.plugins.descriptors`` plugin).
BUILTIN_DESCRIPTORS = {
    "gaussian": gaussian,
    "laplacian_gaussian": laplacian_gaussian,
    "antisymmetric_h": antisymmetric_h,
    "antisymmetric_v": antisymmetric_v,
}


def parse_sequence(text: str) -> tuple[Step, ...]:
    """The steps of a sequence written as text: ``"gaussian:0.1,laplacian_gaussian:0.03"``.

    Raises
    ------
    InputError
        When a step is not ``name:radius`` or there is no step.
    """
    from facerig.errors import InputError

    steps = []
    for item in filter(None, (s.strip() for s in text.split(","))):
        name, _, r = item.partition(":")
        try:
            steps.append(Step(name.strip(), float(r)))
        except ValueError:
            raise InputError(f"bad sequence step '{item}' (expected name:radius)") from None
    if not steps:
        raise InputError("empty descriptor sequence")
    return tuple(steps)


def as_sequence(value) -> tuple[Step, ...]:
    """A descriptor sequence as steps, from steps, ``(name, radius)`` pairs or text
    (:func:`parse_sequence`).

    Raises
    ------
    InputError
        When the text cannot be read, a pair is not ``(name, radius)`` or there is no step.
    """
    from facerig.errors import InputError

    if isinstance(value, str):
        return parse_sequence(value)
    try:
        steps = tuple(s if isinstance(s, Step) else _step(*s) for s in value)
    except (TypeError, ValueError):
        raise InputError(f"bad descriptor sequence {value!r} (expected steps or (name, radius) pairs)") from None
    if not steps:
        raise InputError("empty descriptor sequence")
    return steps


def _step(name, radius) -> Step:
    return Step(str(name), float(radius))
