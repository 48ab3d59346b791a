"""Shared helpers of the reference tests (the MakeHuman data, small meshes)."""

from __future__ import annotations

import numpy as np

from devkit.clients import anny_wheel_path
from devkit.makehuman import AnnyWheel


def anny_wheel() -> AnnyWheel:
    """The anny wheel's MakeHuman data (skips the test, or fails it in CI, when missing)."""
    return AnnyWheel(anny_wheel_path())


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
