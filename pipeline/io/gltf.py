"""Reading glTF 2.0 files: the document (through pygltflib) and its accessors as numpy arrays.

Buffers come from the GLB binary chunk, ``data:`` URIs or files beside the document, each read
once and only when an accessor needs it. Accessors honour ``byteStride``, ``normalized``
integers and sparse substitution (glTF 2.0 specification, section 3.6.2).
"""

from __future__ import annotations

import base64
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pygltflib

from facerig.errors import InputError


def conversion_matrix(up: str, meters_per_unit: float) -> np.ndarray:
    """``(4, 4)`` column-vector matrix from a rig's coordinates to glTF's (+Y up, metres): the
    conversion facerig's glTF exporter applies, and that readers of its files undo."""
    m = np.eye(4)
    if up == "+z":  # (x, y, z) -> (x, z, -y): a -90 degree turn about x
        m[:3, :3] = [[1, 0, 0], [0, 0, 1], [0, -1, 0]]
    elif up != "+y":
        raise InputError(f"glTF output is written from a +y or +z up rig; this rig's up axis is {up}")
    m[:3, :3] *= float(meters_per_unit)
    return m


#: numpy type of each accessor component type.
COMPONENT_DTYPES = {
    pygltflib.BYTE: np.dtype(np.int8),
    pygltflib.UNSIGNED_BYTE: np.dtype(np.uint8),
    pygltflib.SHORT: np.dtype(np.int16),
    pygltflib.UNSIGNED_SHORT: np.dtype(np.uint16),
    pygltflib.UNSIGNED_INT: np.dtype(np.uint32),
    pygltflib.FLOAT: np.dtype(np.float32),
}
#: Number of components of each accessor type.
TYPE_SIZES = {
    pygltflib.SCALAR: 1,
    pygltflib.VEC2: 2,
    pygltflib.VEC3: 3,
    pygltflib.VEC4: 4,
    pygltflib.MAT2: 4,
    pygltflib.MAT3: 9,
    pygltflib.MAT4: 16,
}


@dataclass(frozen=True, eq=False)
class GltfAsset:
    """A glTF document and the buffers its accessors read.

    Parameters
    ----------
    document : pygltflib.GLTF2
        The document; a GLB's binary chunk is its ``binary_blob()``.
    path : Path
        The file the document came from (external buffer files are relative to its folder).
    """

    document: pygltflib.GLTF2
    path: Path
    _buffers: dict = field(default_factory=dict, init=False, repr=False)

    def buffer(self, index: int) -> bytes:
        """The bytes of buffer ``index``.

        Raises
        ------
        InputError
            When a GLB has no binary chunk or an external buffer file is missing.
        """
        if index not in self._buffers:
            self._buffers[index] = self._read_buffer(index)
        return self._buffers[index]

    def _read_buffer(self, index: int) -> bytes:
        uri = self.document.buffers[index].uri
        if uri is None:
            blob = self.document.binary_blob()
            if blob is None:
                raise InputError("the GLB has no binary chunk", self.path)
            return bytes(blob)
        if uri.startswith("data:"):
            return base64.b64decode(uri.split(",", 1)[1])
        f = self.path.parent / uri
        if not f.is_file():
            raise InputError(f"buffer file {uri} not found", self.path)
        return f.read_bytes()

    def accessor(self, index: int) -> np.ndarray:
        """Accessor ``index`` as a ``(count, n_components)`` array.

        Integers keep their component type, except ``normalized`` ones, which become float64
        in 0..1 (unsigned) or -1..1 (signed).
        """
        acc = self.document.accessors[index]
        dtype, n = COMPONENT_DTYPES[acc.componentType], TYPE_SIZES[acc.type]
        if acc.bufferView is None:
            out = np.zeros((acc.count, n), dtype=dtype)
        else:
            out = self._elements(acc.bufferView, acc.byteOffset, acc.count, dtype, n)
        if acc.sparse is not None and acc.sparse.count:
            out = self._substitute(out, acc.sparse)
        if acc.normalized and dtype.kind in "ui":
            return np.maximum(out.astype(np.float64) / np.iinfo(dtype).max, -1.0)
        return out

    def _substitute(self, dense: np.ndarray, sparse) -> np.ndarray:
        """``dense`` with the rows a sparse accessor names replaced by its values."""
        indices = self._elements(
            sparse.indices.bufferView,
            sparse.indices.byteOffset,
            sparse.count,
            COMPONENT_DTYPES[sparse.indices.componentType],
            1,
        )
        out = dense.copy()
        out[indices.ravel().astype(np.int64)] = self._elements(
            sparse.values.bufferView, sparse.values.byteOffset, sparse.count, dense.dtype, dense.shape[1]
        )
        return out

    def _elements(self, view_index: int, offset: int | None, count: int, dtype: np.dtype, n: int) -> np.ndarray:
        """``count`` elements of ``n`` components at ``offset`` in a buffer view (its stride
        honoured)."""
        if count == 0:
            return np.zeros((0, n), dtype=dtype)
        view = self.document.bufferViews[view_index]
        size = dtype.itemsize * n
        stride = view.byteStride or size
        start = (view.byteOffset or 0) + (offset or 0)
        raw = np.frombuffer(self.buffer(view.buffer), dtype=np.uint8, count=stride * (count - 1) + size, offset=start)
        rows = np.lib.stride_tricks.as_strided(raw, shape=(count, size), strides=(stride, 1))
        return np.ascontiguousarray(rows).view(dtype).reshape(count, n)


def read_gltf(path: str | os.PathLike) -> GltfAsset:
    """Read a ``.glb`` or ``.gltf`` file (buffers are read when first needed).

    Raises
    ------
    InputError
        When the file is missing or not a readable glTF document.
    """
    path = Path(path)
    if not path.is_file():
        raise InputError("file not found", path)
    try:
        doc = pygltflib.GLTF2().load(str(path))
    except Exception as exc:
        raise InputError(f"not a readable glTF file ({exc.__class__.__name__}: {exc})", path) from None
    if doc is None:
        raise InputError("not a readable glTF file", path)
    return GltfAsset(doc, path)
