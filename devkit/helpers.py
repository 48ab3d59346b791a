"""Shared helpers of the reference tests (data locations, small meshes)."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

from devkit import datasets
from devkit.makehuman import WHEEL_NAME, AnnyWheel, default_wheel_path


def shared_dir() -> Path:
    """``../shared`` beside this clone (or ``$FACERIG_SHARED``)."""
    return datasets.shared_dir(__file__)


def anny_wheel() -> AnnyWheel:
    # the clone's own cache first: the tests may import an installed copy of the package
    local = Path(__file__).resolve().parents[1] / ".cache" / "anny" / WHEEL_NAME
    path = local if local.is_file() and not os.environ.get("FACERIG_ANNY_WHEEL") else default_wheel_path()
    if path is None:
        pytest.skip("anny 0.6.2 wheel not in .cache/anny/ (run `bash .ci/anny.sh`)")
    return AnnyWheel(path)


def slit_plane(n: int = 41):
    """A unit square grid with a horizontal slit (a 'mouth') through its middle third."""
    xs = np.linspace(-1, 1, n)
    gx, gy = np.meshgrid(xs, xs)
    v = np.column_stack([gx.ravel(), gy.ravel(), np.zeros(n * n)])
    idx = np.arange(n * n).reshape(n, n)
    a, b, c, d = idx[:-1, :-1].ravel(), idx[:-1, 1:].ravel(), idx[1:, 1:].ravel(), idx[1:, :-1].ravel()
    quads = np.column_stack([a, b, c, d])
    row = np.repeat(np.arange(n - 1), n - 1)
    col = np.tile(np.arange(n - 1), n - 1)
    mid = (n - 1) // 2
    cut = (row == mid) & (np.abs(xs[col] + (xs[1] - xs[0]) / 2) < 0.4)  # remove one row of quads
    quads = quads[~cut]
    tris = np.concatenate([quads[:, [0, 1, 2]], quads[:, [0, 2, 3]]])
    return v, tris, xs[1] - xs[0]
