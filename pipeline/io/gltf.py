"""Reading glTF 2.0 files: the document (through pygltflib) and its accessors as numpy arrays.

Buffers come from the GLB binary chunk, ``data:`` URIs (base64) or files beside the document,
each read once and only when an accessor needs it. Accessors honour ``byteStride``,
``normalized`` integers and sparse substitution (glTF 2.0 specification, section 3.6.2).

Everything a file could get wrong is an :class:`~facerig.errors.InputError` that names the file
and says what is wrong: a GLB whose header or chunks are cut short, a JSON chunk that is not
JSON, a buffer whose ``data:`` URI is not base64, a URI that is absolute or leads outside the
asset's folder, a buffer shorter than its ``byteLength``, a buffer view or accessor that runs
past the end of what holds it, an unknown component type.
"""

from __future__ import annotations

import base64
import binascii
import json
import os
import re
import struct
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from urllib.parse import unquote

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
GLB_MAGIC = b"glTF"
CHUNK_JSON = 0x4E4F534A
CHUNK_BIN = 0x004E4942
#: The arrays of a glTF document's top level (each a list of objects when present).
TOP_LEVEL_ARRAYS = (
    "accessors",
    "animations",
    "buffers",
    "bufferViews",
    "cameras",
    "images",
    "materials",
    "meshes",
    "nodes",
    "samplers",
    "scenes",
    "skins",
    "textures",
)
_SCHEME = re.compile(r"^[A-Za-z][A-Za-z0-9+.-]*:")


def resolve_uri(uri, document: Path, what: str) -> Path:
    """The file a relative URI of ``document`` names.

    Raises
    ------
    InputError
        When the URI is not a string, is absolute or a URL (only files beside the asset are
        read: an asset must not reach into the rest of the machine), or leads outside the
        asset's folder.
    """
    if not isinstance(uri, str) or not uri:
        raise InputError(f"{what} has a uri that is not a file name", document)
    name = unquote(uri)
    if name.startswith(("/", "\\")) or _SCHEME.match(name) or re.match(r"^[A-Za-z]:[\\/]", name):
        raise InputError(
            f"{what} refers to '{uri}': an absolute path or URL (only files beside the asset are read)", document
        )
    folder = document.resolve().parent
    target = (folder / name).resolve()
    if target != folder and folder not in target.parents:
        raise InputError(f"{what} refers to '{uri}', outside the asset's folder", document)
    return target


def decode_data_uri(uri: str, document: Path, what: str) -> tuple[bytes, str]:
    """The bytes and media type of a ``data:`` URI (base64, as glTF requires)."""
    head, sep, payload = uri.partition(",")
    if not sep or not head.endswith(";base64"):
        raise InputError(f"{what} has a data: URI that is not base64", document)
    try:
        data = base64.b64decode(payload, validate=True)
    except (binascii.Error, ValueError):
        raise InputError(f"{what} has a data: URI that is not valid base64", document) from None
    return data, head[len("data:") : -len(";base64")]


def read_external(uri: str, document: Path, what: str) -> bytes:
    """The bytes of a file a relative URI of ``document`` names (:func:`resolve_uri`)."""
    from facerig.io.files import check_input_file

    target = resolve_uri(uri, document, what)
    if not target.is_file():
        raise InputError(f"{what}: {uri} not found beside the asset", document)
    check_input_file(target, f"file of {what}", empty_ok=True)
    return target.read_bytes()


@dataclass(frozen=True, eq=False)
class GltfAsset:
    """A glTF document and the buffers its accessors read.

    Parameters
    ----------
    document : pygltflib.GLTF2
        The document; a GLB's binary chunk is its ``binary_blob()``.
    path : Path
        The file the document came from (external buffer files are relative to its folder).
    json : dict, optional
        The document's JSON as read (every property, extension and extra as the file has it),
        when read by :func:`read_gltf`.
    """

    document: pygltflib.GLTF2
    path: Path
    json: dict | None = None
    _buffers: dict = field(default_factory=dict, init=False, repr=False)

    def buffer(self, index: int) -> bytes:
        """The bytes of buffer ``index`` (at least its ``byteLength``).

        Raises
        ------
        InputError
            A GLB without its binary chunk, a missing or short external file, a bad URI.
        """
        if index not in self._buffers:
            self._buffers[index] = self._read_buffer(index)
        return self._buffers[index]

    def _read_buffer(self, index: int) -> bytes:
        buffers = self.document.buffers or []
        if not isinstance(index, int) or not 0 <= index < len(buffers):
            raise InputError(f"a buffer view refers to buffer {index}, which does not exist", self.path)
        buf = buffers[index]
        what = f"buffer {index}"
        uri = buf.uri
        if uri is None:
            blob = self.document.binary_blob()
            if blob is None:
                raise InputError(f"{what} has no uri and the file has no GLB binary chunk", self.path)
            data = bytes(blob)
        elif isinstance(uri, str) and uri.startswith("data:"):
            data, _ = decode_data_uri(uri, self.path, what)
        else:
            data = read_external(uri, self.path, what)
        length = buf.byteLength
        if not isinstance(length, int) or length < 1:
            raise InputError(f"{what} has no valid byteLength", self.path)
        if len(data) < length:
            raise InputError(f"{what} holds {len(data)} bytes, fewer than its byteLength {length}", self.path)
        return data

    def accessor(self, index: int) -> np.ndarray:
        """Accessor ``index`` as a ``(count, n_components)`` array.

        Integers keep their component type, except ``normalized`` ones, which become float64
        in 0..1 (unsigned) or -1..1 (signed).

        Raises
        ------
        InputError
            An accessor that does not exist, has an unknown type, or reads past the end of its
            buffer view.
        """
        accessors = self.document.accessors or []
        if not isinstance(index, int) or not 0 <= index < len(accessors):
            raise InputError(f"accessor {index} is referred to but does not exist", self.path)
        acc = accessors[index]
        what = f"accessor {index}"
        dtype, n = COMPONENT_DTYPES.get(acc.componentType), TYPE_SIZES.get(acc.type)
        if dtype is None or n is None:
            raise InputError(
                f"{what} has an unknown componentType or type ({acc.componentType}, {acc.type})", self.path
            )
        count = acc.count
        if not isinstance(count, int) or count < 0:
            raise InputError(f"{what} has no valid count", self.path)
        if acc.bufferView is None:
            out = np.zeros((count, n), dtype=dtype)
        else:
            out = self._elements(acc.bufferView, acc.byteOffset, count, dtype, n, what)
        if acc.sparse is not None and acc.sparse.count:
            out = self._substitute(out, acc.sparse, what)
        if acc.normalized and dtype.kind in "ui":
            return np.maximum(out.astype(np.float64) / np.iinfo(dtype).max, -1.0)
        return out

    def _substitute(self, dense: np.ndarray, sparse, what: str) -> np.ndarray:
        """``dense`` with the rows a sparse accessor names replaced by its values."""
        itype = COMPONENT_DTYPES.get(sparse.indices.componentType)
        if itype is None or itype.kind != "u":
            raise InputError(f"{what} has sparse indices of an unknown type", self.path)
        indices = self._elements(
            sparse.indices.bufferView, sparse.indices.byteOffset, sparse.count, itype, 1, f"{what} (sparse indices)"
        ).ravel()
        if len(indices) and int(indices.max()) >= len(dense):
            raise InputError(
                f"{what} has a sparse index past its count ({int(indices.max())} >= {len(dense)})", self.path
            )
        out = dense.copy()
        out[indices.astype(np.int64)] = self._elements(
            sparse.values.bufferView,
            sparse.values.byteOffset,
            sparse.count,
            dense.dtype,
            dense.shape[1],
            f"{what} (sparse values)",
        )
        return out

    def _elements(self, view_index, offset, count: int, dtype: np.dtype, n: int, what: str) -> np.ndarray:
        """``count`` elements of ``n`` components at ``offset`` in a buffer view (its stride
        honoured), checked to lie inside the view and its buffer."""
        if count == 0:
            return np.zeros((0, n), dtype=dtype)
        views = self.document.bufferViews or []
        if not isinstance(view_index, int) or not 0 <= view_index < len(views):
            raise InputError(f"{what} refers to buffer view {view_index}, which does not exist", self.path)
        view = views[view_index]
        size = dtype.itemsize * n
        stride = view.byteStride or size
        offset = offset or 0
        view_offset = view.byteOffset or 0
        if not all(isinstance(x, int) and x >= 0 for x in (offset, view_offset, stride, view.byteLength or 0)):
            raise InputError(f"{what}: buffer view {view_index} has a negative or non-integer offset", self.path)
        if stride < size:
            raise InputError(f"{what}: buffer view {view_index}'s byteStride {stride} is below the element", self.path)
        end = offset + stride * (count - 1) + size
        if end > (view.byteLength or 0):
            raise InputError(f"{what} runs past the end of buffer view {view_index}", self.path)
        data = self.buffer(view.buffer)
        if view_offset + (view.byteLength or 0) > len(data):
            raise InputError(f"buffer view {view_index} runs past the end of buffer {view.buffer}", self.path)
        start = view_offset + offset
        raw = np.frombuffer(data, dtype=np.uint8, count=end - offset, offset=start)
        rows = np.lib.stride_tricks.as_strided(raw, shape=(count, size), strides=(stride, 1))
        return np.ascontiguousarray(rows).view(dtype).reshape(count, n)


def parse_glb(data: bytes, path: Path) -> tuple[bytes, bytes | None]:
    """The JSON chunk and the BIN chunk (or None) of a GLB file's bytes.

    Raises
    ------
    InputError
        Not a GLB (magic), a version other than 2, a header or chunk cut short, no JSON chunk.
    """
    if len(data) < 12:
        raise InputError(f"not a GLB (binary glTF) file: {len(data)} bytes, less than its 12-byte header", path)
    magic, version, length = struct.unpack_from("<4sII", data)
    if magic != GLB_MAGIC:
        raise InputError("not a GLB (binary glTF) file: it does not start with 'glTF'", path)
    if version != 2:
        raise InputError(f"GLB version {version}: only glTF 2.0 is read", path)
    if length > len(data):
        raise InputError(f"the GLB is cut short: its header says {length} bytes, the file has {len(data)}", path)
    chunks: list[tuple[int, bytes]] = []
    at = 12
    while at < length:
        if at + 8 > length:
            raise InputError(f"the GLB is cut short inside the header of chunk {len(chunks)}", path)
        size, kind = struct.unpack_from("<II", data, at)
        if at + 8 + size > length:
            raise InputError(
                f"the GLB is cut short: chunk {len(chunks)} needs {size} bytes, {length - at - 8} remain", path
            )
        chunks.append((kind, data[at + 8 : at + 8 + size]))
        at += 8 + size + (-size % 4 if at + 8 + size + (-size % 4) <= length else 0)
    if not chunks or chunks[0][0] != CHUNK_JSON:
        raise InputError("the GLB has no JSON chunk first", path)
    binary = next((c for k, c in chunks[1:] if k == CHUNK_BIN), None)
    return chunks[0][1], binary


def parse_json_document(text: bytes, path: Path) -> dict:
    """The glTF JSON as a dict, checked for the top-level shape pygltflib relies on."""
    try:
        decoded = text.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise InputError(f"the glTF JSON is not UTF-8 text (byte {exc.start})", path) from None
    try:
        doc = json.loads(decoded)
    except json.JSONDecodeError as exc:
        raise InputError(
            f"the glTF JSON is not valid (line {exc.lineno}, column {exc.colno}: {exc.msg})", path
        ) from None
    except RecursionError:
        raise InputError("the glTF JSON is nested too deeply", path) from None
    if not isinstance(doc, dict):
        raise InputError("the glTF JSON is not an object", path)
    asset = doc.get("asset")
    if not isinstance(asset, dict) or not isinstance(asset.get("version"), str):
        raise InputError("not a glTF document (no asset.version)", path)
    if not asset["version"].startswith("2."):
        raise InputError(f"glTF version {asset['version']}: only glTF 2.0 is read", path)
    for key in TOP_LEVEL_ARRAYS:
        value = doc.get(key)
        if value is not None and not (isinstance(value, list) and all(isinstance(x, dict) for x in value)):
            raise InputError(f"the glTF's '{key}' is not a list of objects", path)
    return doc


def read_gltf(path: str | os.PathLike) -> GltfAsset:
    """Read a ``.glb`` or ``.gltf`` file (buffers are read when first needed).

    Raises
    ------
    InputError
        When the file is missing or not a readable glTF document.
    """
    from facerig.io.files import check_input_file

    path = Path(path)
    check_input_file(path, "glTF file")
    data = path.read_bytes()
    binary = None
    if data[:4] == GLB_MAGIC or path.suffix.lower() == ".glb":
        text, binary = parse_glb(data, path)
    else:
        text = data
    raw = parse_json_document(text, path)
    try:
        with warnings.catch_warnings():  # dataclasses_json warns of every optional property left out
            warnings.simplefilter("ignore")
            doc = pygltflib.GLTF2.gltf_from_json(text.decode("utf-8-sig"))  # as pygltflib.GLTF2.load does
    except Exception:  # pygltflib's typed model refuses a value of the wrong type
        raise InputError("not a readable glTF document (a property has a value of the wrong type)", path) from None
    if binary is not None:
        doc.set_binary_blob(binary)
    return GltfAsset(doc, path, raw)
