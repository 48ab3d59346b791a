"""Step 4b — watershed: segment a descriptor image into catchment basins (paper, §2).

The image is read as a topographic surface; every basin is represented by its seed, the
minimum it drains to. scikit-image's watershed does the flooding; the markers are the regional
minima that stand out from their surroundings (a minimum distance between seeds, so that
pixel noise does not make basins of its own).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from skimage.feature import peak_local_max
from skimage.segmentation import watershed


@dataclass(frozen=True, eq=False)
class Basins:
    """A watershed segmentation.

    Attributes
    ----------
    labels : (n, n) int32
        Basin number of each pixel (1..N; 0 on the background).
    seeds : (N, 2) int64
        ``(row, col)`` of each basin's seed; ``seeds[k]`` belongs to basin ``k + 1``.
    offsets : (N, 2) float64 or None
        Where each seed's minimum lies within its pixel (rows, columns; -0.5..0.5), from a
        parabola through the seed and its neighbours (:func:`subpixel_offsets`); ``None``:
        at the pixel centre.
    """

    labels: np.ndarray
    seeds: np.ndarray
    offsets: np.ndarray | None = None

    def __len__(self) -> int:
        return len(self.seeds)

    @property
    def points(self) -> np.ndarray:
        """The seeds' positions ``(row, col)`` in pixels, with their sub-pixel offsets."""
        points = self.seeds.astype(np.float64)
        return points if self.offsets is None else points + self.offsets


def subpixel_offsets(image: np.ndarray, mask: np.ndarray, seeds: np.ndarray) -> np.ndarray:
    """Where the minimum of ``image`` lies around each integer seed, along each axis: the
    vertex of the parabola through the seed and its two neighbours, clipped to half a pixel
    (0 where a neighbour is off ``mask`` or the parabola does not open upwards).

    Examples
    --------
    >>> y, x = np.mgrid[0:9, 0:9]
    >>> img = (y - 4.2) ** 2 + (x - 3.7) ** 2
    >>> subpixel_offsets(img, np.ones_like(img, bool), np.array([[4, 4]])).round(3).tolist()
    [[0.2, -0.3]]
    """
    seeds = np.asarray(seeds, dtype=np.int64).reshape(-1, 2)
    out = np.zeros(seeds.shape, dtype=np.float64)
    n_rows, n_cols = image.shape
    for axis, size in enumerate((n_rows, n_cols)):
        step = np.eye(2, dtype=np.int64)[axis]
        lo, hi = seeds - step, seeds + step
        inside = (lo[:, axis] >= 0) & (hi[:, axis] < size)
        k = np.nonzero(inside)[0]
        k = k[mask[lo[k, 0], lo[k, 1]] & mask[hi[k, 0], hi[k, 1]]]
        f0 = image[seeds[k, 0], seeds[k, 1]]
        fm, fp = image[lo[k, 0], lo[k, 1]], image[hi[k, 0], hi[k, 1]]
        curvature = fm - 2.0 * f0 + fp
        ok = curvature > 0
        d = np.zeros(len(k))
        d[ok] = 0.5 * (fm[ok] - fp[ok]) / curvature[ok]
        out[k, axis] = np.clip(d, -0.5, 0.5)
    return out


def watershed_basins(image: np.ndarray, mask: np.ndarray, min_distance: int = 3) -> Basins:
    """Watershed basins of ``image`` inside ``mask``, seeded at its local minima.

    Parameters
    ----------
    image : (n, n) float array
        A descriptor image; low values are the basins' bottoms.
    mask : (n, n) bool
        Pixels to segment (the face).
    min_distance : int
        Smallest distance in pixels between two seeds.

    Returns
    -------
    Basins

    Examples
    --------
    >>> y, x = np.mgrid[0:64, 0:64]
    >>> img = -np.exp(-((x - 16) ** 2 + (y - 32) ** 2) / 50) - np.exp(-((x - 48) ** 2 + (y - 32) ** 2) / 50)
    >>> b = watershed_basins(img, np.ones_like(img, bool), min_distance=5)
    >>> sorted(map(tuple, b.seeds.tolist()))
    [(32, 16), (32, 48)]
    """
    mask = np.asarray(mask, dtype=bool)
    if not mask.any():
        return Basins(np.zeros(image.shape, np.int32), np.zeros((0, 2), np.int64))
    neg = np.where(mask, -image, -np.inf)
    finite_min = neg[mask].min()
    neg = np.where(mask, neg, finite_min - 1.0)
    seeds = peak_local_max(
        neg, min_distance=max(1, int(min_distance)), labels=mask.astype(np.int32), exclude_border=False
    )
    # deterministic order: by row, then column
    seeds = seeds[np.lexsort((seeds[:, 1], seeds[:, 0]))] if len(seeds) else seeds.reshape(0, 2)
    markers = np.zeros(image.shape, dtype=np.int32)
    markers[seeds[:, 0], seeds[:, 1]] = np.arange(1, len(seeds) + 1)
    labels = watershed(image, markers=markers, mask=mask).astype(np.int32)
    seeds = seeds.astype(np.int64)
    return Basins(labels, seeds, subpixel_offsets(image, mask, seeds))
