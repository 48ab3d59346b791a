"""OpenUSD's Python modules, loaded once with Ctrl-C held, and the triangles of a ``UsdGeom.Mesh``'s
polygons."""

from __future__ import annotations

import importlib
import importlib.util

import numpy as np

from facerig.interrupts import signals_held

#: OpenUSD's Python modules facerig uses, loaded together by :func:`load_pxr`.
PXR_MODULES = ("Tf", "Gf", "Vt", "Sdf", "Ar", "Kind", "Usd", "UsdGeom", "UsdShade", "UsdSkel", "UsdUtils")
#: Modules some usd-core builds lack; loaded with the others when present.
PXR_OPTIONAL = ("UsdValidation",)


def load_pxr() -> None:
    """Import OpenUSD's Python modules once, with Ctrl-C and SIGTERM held while they load.

    OpenUSD loads the modules a library depends on from C++ and reports any exception raised
    inside one of those imports as a page of "Error loading lib ...'s module" warnings before
    going on. A Ctrl-C landing in the first half second of USD work would print them; held
    here, it is delivered just after the modules are in place, where Python raises it as usual
    (and the run unwinds with its files intact). Every function that works with ``pxr`` calls
    this first; after the first call it costs a dictionary lookup.
    """
    if _loaded:
        return
    with signals_held():
        for name in PXR_MODULES:
            importlib.import_module(f"pxr.{name}")
        for name in PXR_OPTIONAL:
            if importlib.util.find_spec(f"pxr.{name}") is not None:
                importlib.import_module(f"pxr.{name}")
    _loaded.append(True)


_loaded: list[bool] = []


def fan_triangles(counts, indices, *, left_handed: bool = False) -> np.ndarray:
    """Fan triangulation of polygons given as USD's ``faceVertexCounts``/``faceVertexIndices``.

    Polygon ``(v0, v1, ..., vn-1)`` becomes ``(v0, vk, vk+1)`` for ``k = 1 .. n-2``, polygon
    after polygon. A ``leftHanded`` mesh winds its polygons clockwise: its triangles are
    reversed to ``(v0, vk+1, vk)``, so that every result is right-handed (counter-clockwise seen
    from the front), as the other formats are.

    Returns
    -------
    (T, 3) int64

    Raises
    ------
    ValueError
        When a polygon has fewer than 3 vertices or the counts do not add up to the indices.

    Examples
    --------
    >>> fan_triangles([4], [0, 1, 2, 3]).tolist()
    [[0, 1, 2], [0, 2, 3]]
    >>> fan_triangles([3], [0, 1, 2], left_handed=True).tolist()
    [[0, 2, 1]]
    """
    counts = np.asarray(counts, dtype=np.int64)
    indices = np.asarray(indices, dtype=np.int64)
    if len(counts) == 0:
        return np.zeros((0, 3), dtype=np.int64)
    if counts.min() < 3 or counts.sum() != len(indices):
        raise ValueError("malformed faceVertexCounts")
    starts = np.concatenate([[0], np.cumsum(counts)[:-1]])
    n_tri = counts - 2
    poly = np.repeat(np.arange(len(counts)), n_tri)
    k = np.arange(n_tri.sum()) - np.repeat(np.cumsum(n_tri) - n_tri, n_tri)
    s = starts[poly]
    tris = np.stack([indices[s], indices[s + k + 1], indices[s + k + 2]], axis=1)
    return tris[:, [0, 2, 1]] if left_handed else tris


def mesh_triangles(mesh) -> np.ndarray | None:
    """The triangles of a ``pxr.UsdGeom.Mesh`` (:func:`fan_triangles`, honouring its
    ``orientation``), or None when it has no faces.

    Raises
    ------
    ValueError
        When its ``faceVertexCounts`` are malformed.
    """
    from pxr import UsdGeom

    counts = mesh.GetFaceVertexCountsAttr().Get()
    indices = mesh.GetFaceVertexIndicesAttr().Get()
    if counts is None or indices is None or len(counts) == 0:
        return None
    left_handed = mesh.GetOrientationAttr().Get() == UsdGeom.Tokens.leftHanded
    return fan_triangles(counts, indices, left_handed=left_handed)
