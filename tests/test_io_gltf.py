"""The one glTF accessor reader: buffers of every kind, strides, normalised integers, sparse data."""

import base64

import numpy as np
import pygltflib as gl
import pytest

from facerig.errors import InputError
from facerig.io.gltf import read_gltf

POSITIONS = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=np.float32)
COLOURS = np.array([[0, 255, 51, 255], [255, 0, 0, 255], [0, 0, 255, 102], [1, 2, 3, 4]], dtype=np.uint8)
SIGNED = np.array([[-128], [-127], [0], [127]], dtype=np.int8)
SPARSE_ROWS = np.array([1, 3], dtype=np.uint16)
SPARSE_VALUES = np.array([[5, 6, 7], [8, 9, 10]], dtype=np.float32)


def _document() -> tuple[gl.GLTF2, bytes]:
    """Accessors 0-1 interleaved in one strided view (positions, normalised colours), 2 a
    normalised signed byte, 3 sparse over positions, 4 sparse over nothing (zeros)."""
    interleaved = np.zeros(len(POSITIONS), dtype=[("p", np.float32, 3), ("c", np.uint8, 4)])
    interleaved["p"], interleaved["c"] = POSITIONS, COLOURS
    chunks = [interleaved.tobytes(), SIGNED.tobytes(), SPARSE_ROWS.tobytes(), SPARSE_VALUES.tobytes()]
    blob, views = b"", []
    for i, chunk in enumerate(chunks):
        blob += b"\0" * (-len(blob) % 4)
        view = gl.BufferView(buffer=0, byteOffset=len(blob), byteLength=len(chunk))
        if i == 0:
            view.byteStride = interleaved.itemsize
        views.append(view)
        blob += chunk

    def sparse():
        return gl.Sparse(
            count=2,
            indices=gl.AccessorSparseIndices(bufferView=2, componentType=gl.UNSIGNED_SHORT),
            values=gl.AccessorSparseValues(bufferView=3),
        )

    accessors = [
        gl.Accessor(bufferView=0, componentType=gl.FLOAT, count=4, type=gl.VEC3),
        gl.Accessor(bufferView=0, byteOffset=12, componentType=gl.UNSIGNED_BYTE, normalized=True, count=4, type="VEC4"),
        gl.Accessor(bufferView=1, componentType=gl.BYTE, normalized=True, count=4, type=gl.SCALAR),
        gl.Accessor(bufferView=0, componentType=gl.FLOAT, count=4, type=gl.VEC3, sparse=sparse()),
        gl.Accessor(componentType=gl.FLOAT, count=4, type=gl.VEC3, sparse=sparse()),
    ]
    doc = gl.GLTF2(
        asset=gl.Asset(version="2.0"), accessors=accessors, bufferViews=views, buffers=[gl.Buffer(byteLength=len(blob))]
    )
    return doc, blob


def _check(asset):
    np.testing.assert_array_equal(asset.accessor(0), POSITIONS)
    np.testing.assert_allclose(asset.accessor(1), COLOURS / 255.0)
    np.testing.assert_allclose(asset.accessor(2).ravel(), [-1.0, -1.0, 0.0, 1.0])  # -128 clamps to -1
    want = POSITIONS.copy()
    want[SPARSE_ROWS] = SPARSE_VALUES
    np.testing.assert_array_equal(asset.accessor(3), want)
    want = np.zeros_like(POSITIONS)
    want[SPARSE_ROWS] = SPARSE_VALUES
    np.testing.assert_array_equal(asset.accessor(4), want)


def test_glb_binary_chunk(tmp_path):
    doc, blob = _document()
    doc.set_binary_blob(blob)
    doc.save_binary(str(tmp_path / "a.glb"))
    _check(read_gltf(tmp_path / "a.glb"))


def test_external_buffer_file(tmp_path):
    doc, blob = _document()
    doc.buffers[0].uri = "a.bin"
    (tmp_path / "a.bin").write_bytes(blob)
    doc.save_json(str(tmp_path / "a.gltf"))
    _check(read_gltf(tmp_path / "a.gltf"))
    (tmp_path / "a.bin").unlink()
    asset = read_gltf(tmp_path / "a.gltf")  # buffers are read when an accessor needs them
    with pytest.raises(InputError, match="a.bin not found"):
        asset.accessor(0)


def test_data_uri_buffer(tmp_path):
    doc, blob = _document()
    doc.buffers[0].uri = "data:application/octet-stream;base64," + base64.b64encode(blob).decode()
    doc.save_json(str(tmp_path / "a.gltf"))
    _check(read_gltf(tmp_path / "a.gltf"))


def test_unreadable_files(tmp_path):
    with pytest.raises(InputError, match="not found"):
        read_gltf(tmp_path / "missing.glb")
    (tmp_path / "junk.glb").write_bytes(b"not a glb")
    with pytest.raises(InputError, match="glTF"):
        read_gltf(tmp_path / "junk.glb")
