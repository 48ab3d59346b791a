"""glTF 2.0 exporter: a skinned mesh with one skin, as ``.glb`` or ``.gltf`` + ``.bin``.

Layout of the written asset::

    scene
      node "<name>"        mesh + skin, no transform (glTF ignores it for skinned meshes)
      node "root"          joint, translation = rest position
        node "nose_tip"    joint, translation = rest offset from the parent
        ...

glTF is +Y up and in metres, so the rig's coordinates are converted on export (a uniform
scale by ``meters_per_unit`` and, for a +Z-up rig, the rotation taking +Z to +Y); the mesh
node and the joints carry no extra conversion node, so each joint's rest world transform is
exactly the inverse of its inverse-bind matrix. Texture coordinates are flipped to glTF's
top-left origin (``v' = 1 - v``). A mesh of several parts becomes one mesh with one primitive
per part, all sharing the vertex attributes (the rig's vertex order is kept).

Influences: ``JOINTS_0``/``WEIGHTS_0`` hold four per vertex, ``JOINTS_1``/``WEIGHTS_1`` the next
four (``max_influences=4`` keeps only the first set: three.js and most engines read no more).

Expression shapes become morph targets (``POSITION`` deltas) on every primitive of the skinned
mesh (:func:`add_morph_targets`): their names in ``mesh.extras.targetNames`` and in each
primitive's extras (importers read one or the other), default weights zero, and a sparse
accessor for a shape that moves few enough vertices for it to be smaller. glTF has no
inbetween shapes: a shape's inbetweens (which USD writes) are left out, the full shape is written
and engines blend it linearly (a warning says so).

An animation (:class:`~facerig.skinning.skeleton.JointAnimation` and/or
:class:`~facerig.skinning.animation.ShapeAnimation`) becomes one glTF animation: translation,
rotation (and scale) channels of the joint nodes and a ``weights`` channel of the mesh node, all
``LINEAR``, samplers of the same times sharing one input accessor.
"""

from __future__ import annotations

import json
import logging
import struct
from pathlib import Path

import numpy as np
import pygltflib as gl

from facerig.errors import InputError
from facerig.hookspecs import Exporter, hookimpl
from facerig.io.atomic import atomic_write, atomic_write_text
from facerig.io.gltf import conversion_matrix  # noqa: F401 (the frame the exporter writes in)
from facerig.skinning.animation import ShapeAnimation
from facerig.skinning.skeleton import JointAnimation, Skeleton, decompose_trs, export_influences, rest_matrices

GENERATOR = "facerig glTF exporter"
log = logging.getLogger(__name__)


class _Builder:
    """Collects binary data, buffer views and accessors (4-byte aligned, deterministic)."""

    def __init__(self):
        self.blob = bytearray()
        self.views: list = []
        self.accessors: list = []

    def view(self, data: bytes, target=None) -> int:
        self.blob.extend(b"\0" * (-len(self.blob) % 4))
        self.views.append(gl.BufferView(buffer=0, byteOffset=len(self.blob), byteLength=len(data), target=target))
        self.blob.extend(data)
        return len(self.views) - 1

    def accessor(self, array: np.ndarray, kind: str, component: int, target=None, bounds=False) -> int:
        array = np.ascontiguousarray(array)
        count = len(array)
        view = self.view(array.tobytes(), target)
        acc = gl.Accessor(bufferView=view, byteOffset=0, componentType=component, count=count, type=kind)
        if bounds:
            flat = array.reshape(count, -1)
            acc.min = [float(x) for x in flat.min(axis=0)]
            acc.max = [float(x) for x in flat.max(axis=0)]
        self.accessors.append(acc)
        return len(self.accessors) - 1


def build_gltf(
    result,
    *,
    max_influences: int | None = None,
    animation: JointAnimation | None = None,
    meters_per_unit: float | None = None,
    name: str | None = None,
    sparse: bool = True,
    shape_animation: ShapeAnimation | None = None,
) -> tuple[gl.GLTF2, bytes]:
    """The glTF document and its binary buffer for a :class:`facerig.result.RigResult`."""
    from facerig.outputs.export import resolve_meters_per_unit

    mesh = result.mesh
    sk = Skeleton.of(result)
    mpu = resolve_meters_per_unit(result, meters_per_unit)
    conv = conversion_matrix(result.file_up, mpu)
    lin = conv[:3, :3]
    rot = lin / mpu
    name = name or "face"
    b = _Builder()

    # vertex attributes
    pos = (mesh.vertices @ lin.T).astype(np.float32)
    attrs = {"POSITION": b.accessor(pos, gl.VEC3, gl.FLOAT, gl.ARRAY_BUFFER, bounds=True)}
    nrm = mesh.vertex_normals @ rot.T
    length = np.linalg.norm(nrm, axis=1, keepdims=True)
    nrm = np.where(length > 1e-12, nrm / np.where(length > 1e-12, length, 1.0), [0.0, 1.0, 0.0])
    attrs["NORMAL"] = b.accessor(nrm.astype(np.float32), gl.VEC3, gl.FLOAT, gl.ARRAY_BUFFER)
    if mesh.uv is not None:
        uv = np.column_stack([mesh.uv[:, 0], 1.0 - mesh.uv[:, 1]]).astype(np.float32)
        attrs["TEXCOORD_0"] = b.accessor(uv, gl.VEC2, gl.FLOAT, gl.ARRAY_BUFFER)
    idx, w = export_influences(result, max_influences, multiple=4)
    jtype, jdtype = (gl.UNSIGNED_BYTE, np.uint8) if len(sk) <= 256 else (gl.UNSIGNED_SHORT, np.uint16)
    for s in range(idx.shape[1] // 4):
        attrs[f"JOINTS_{s}"] = b.accessor(idx[:, 4 * s : 4 * s + 4].astype(jdtype), gl.VEC4, jtype, gl.ARRAY_BUFFER)
        attrs[f"WEIGHTS_{s}"] = b.accessor(w[:, 4 * s : 4 * s + 4], gl.VEC4, gl.FLOAT, gl.ARRAY_BUFFER)

    # one primitive per part, sharing the attributes
    itype, idtype = (gl.UNSIGNED_SHORT, np.uint16) if mesh.n_vertices < 65535 else (gl.UNSIGNED_INT, np.uint32)
    primitives = []
    parts = np.zeros(mesh.n_triangles, np.int32) if mesh.part_of_triangle is None else mesh.part_of_triangle
    for p in range(len(mesh.part_names)):
        tris = mesh.triangles[parts == p]
        if len(tris) == 0:
            continue
        ind = b.accessor(tris.ravel().astype(idtype), gl.SCALAR, itype, gl.ELEMENT_ARRAY_BUFFER, bounds=True)
        primitives.append(gl.Primitive(attributes=gl.Attributes(**attrs), indices=ind, mode=gl.TRIANGLES))
    if not primitives:
        raise InputError("the rigged mesh has no triangles to write")
    gmesh = gl.Mesh(name=name, primitives=primitives)
    if len(primitives) > 1:
        gmesh.extras = {"parts": [n for p, n in enumerate(mesh.part_names) if (parts == p).any()]}
    add_morph_targets(b, gmesh, getattr(result, "shapes", None), lin, sparse=sparse)

    # joints: node 0 is the mesh, nodes 1..J the joints in the rig's order
    local = rest_matrices(sk)
    nodes = [gl.Node(name=name, mesh=0, skin=0)]
    children = [[] for _ in range(len(sk))]
    for j, p in enumerate(sk.parents):
        if p >= 0:
            children[p].append(1 + j)
    for j in range(len(sk)):
        t = lin @ local[j, :3, 3]
        node = gl.Node(name=sk.names[j], translation=[float(x) for x in t])
        if children[j]:
            node.children = children[j]
        nodes.append(node)
    world = (sk.positions @ lin.T).astype(np.float64)
    ibm = np.broadcast_to(np.eye(4), (len(sk), 4, 4)).copy()
    ibm[:, :3, 3] = -world
    ibm_acc = b.accessor(
        np.ascontiguousarray(np.swapaxes(ibm, 1, 2)).astype(np.float32).reshape(-1, 16), gl.MAT4, gl.FLOAT
    )
    roots = [1 + j for j, p in enumerate(sk.parents) if p < 0]
    skin = gl.Skin(
        name=f"{name}_skin",
        joints=list(range(1, 1 + len(sk))),
        inverseBindMatrices=ibm_acc,
        skeleton=roots[0] if len(roots) == 1 else None,
    )

    animations = []
    if animation is not None or shape_animation is not None:
        if animation is not None:
            animation.check(sk)
        if shape_animation is not None:
            shape_animation.check(getattr(result, "shapes", None))
        animations.append(_animation(b, animation, sk, conv, shape_animation))

    doc = gl.GLTF2(
        asset=gl.Asset(version="2.0", generator=GENERATOR),
        scene=0,
        scenes=[gl.Scene(name=name, nodes=[0] + roots)],
        nodes=nodes,
        meshes=[gmesh],
        skins=[skin],
        accessors=b.accessors,
        bufferViews=b.views,
        buffers=[gl.Buffer(byteLength=len(b.blob))],
        animations=animations,
    )
    doc.asset.extras = {
        "up_axis_source": result.file_up,
        "meters_per_unit_source": mpu,
        "reference": result.reference_name,
    }
    return doc, b.blob


def _sparse_pays(moved: int, n_vertices: int) -> bool:
    """A sparse accessor (4-byte index + 12-byte value a moved vertex) beats a dense one."""
    return moved * 16 < n_vertices * 12


def morph_accessor(b: _Builder, deltas: np.ndarray, sparse: bool = True) -> int:
    """A ``POSITION`` morph-target accessor of (V, 3) float32 ``deltas`` (bounds included),
    sparse when that is smaller; a shape that moves nothing stores one zero."""
    deltas = np.ascontiguousarray(deltas, dtype=np.float32)
    n = len(deltas)
    moved = np.flatnonzero(np.any(deltas != 0, axis=1)).astype(np.uint32)
    lo = [float(x) for x in deltas.min(axis=0)]
    hi = [float(x) for x in deltas.max(axis=0)]
    if not (sparse and _sparse_pays(len(moved), n)):
        acc = b.accessor(deltas, gl.VEC3, gl.FLOAT, gl.ARRAY_BUFFER)
        b.accessors[acc].min, b.accessors[acc].max = lo, hi
        return acc
    if not len(moved):
        moved = np.zeros(1, np.uint32)
    index_view = b.view(moved.tobytes())
    value_view = b.view(deltas[moved].tobytes())
    acc = gl.Accessor(byteOffset=None, componentType=gl.FLOAT, count=n, type=gl.VEC3, min=lo, max=hi)
    acc.sparse = gl.Sparse(
        count=len(moved),
        indices=gl.AccessorSparseIndices(bufferView=index_view, componentType=gl.UNSIGNED_INT),
        values=gl.AccessorSparseValues(bufferView=value_view),
    )
    b.accessors.append(acc)
    return len(b.accessors) - 1


def add_morph_targets(b: _Builder, gmesh: gl.Mesh, shapes, lin: np.ndarray, sparse: bool = True) -> None:
    """Write ``shapes`` (:class:`facerig.method.shapes.ExpressionShapes` or ``None``) as morph
    targets of every primitive of ``gmesh``, converted by the exporter's linear map ``lin``."""
    if shapes is None or not len(shapes):
        return
    if shapes.inbetweens:
        which = sorted({n for n, _ in shapes.inbetweens})
        log.warning("glTF has no inbetween shapes: those of %s are not written (the full shapes are)", ", ".join(which))
    accessors = [morph_accessor(b, shapes.deltas[s].astype(np.float64) @ lin.T, sparse) for s in range(len(shapes))]
    names = list(shapes.names)
    for prim in gmesh.primitives:
        prim.targets = [gl.Attributes(POSITION=a) for a in accessors]
        prim.extras = {**(prim.extras or {}), "targetNames": names}
    gmesh.weights = [0.0] * len(names)
    gmesh.extras = {**(gmesh.extras or {}), "targetNames": names}


def _animation(
    b: _Builder, anim: JointAnimation | None, sk: Skeleton, conv: np.ndarray, shapes: ShapeAnimation | None = None
) -> gl.Animation:
    """One animation: translation/rotation/scale channels of the animated joints and a
    ``weights`` channel of the mesh node for the shapes (samplers of equal times share one
    input accessor)."""
    samplers, channels = [], []
    inputs: dict = {}

    def times_accessor(times: np.ndarray) -> int:
        key = times.astype(np.float32).tobytes()
        if key not in inputs:
            inputs[key] = b.accessor(times.astype(np.float32), gl.SCALAR, gl.FLOAT, bounds=True)
        return inputs[key]

    def channel(node: int, path: str, times: int, values: np.ndarray, kind: str) -> None:
        out = b.accessor(values, kind, gl.FLOAT)
        samplers.append(gl.AnimationSampler(input=times, output=out, interpolation="LINEAR"))
        channels.append(
            gl.AnimationChannel(sampler=len(samplers) - 1, target=gl.AnimationChannelTarget(node=node, path=path))
        )

    if anim is not None:
        inv = np.linalg.inv(conv)
        mats = conv @ anim.local_matrices() @ inv  # local transforms in glTF's frame
        t, q, s = decompose_trs(mats)
        times = times_accessor(anim.times)
        for a, jname in enumerate(anim.joint_names):
            node = 1 + sk.names.index(jname)
            for path, values, kind in (
                ("translation", t[:, a], gl.VEC3),
                ("rotation", q[:, a], gl.VEC4),
                ("scale", s[:, a], gl.VEC3),
            ):
                if path == "scale" and np.allclose(values, 1.0, atol=1e-7):
                    continue
                if path == "rotation" and np.allclose(values, [0, 0, 0, 1], atol=1e-9):
                    continue
                values = values.astype(np.float32)
                if path == "rotation":
                    values = (values / np.linalg.norm(values.astype(np.float64), axis=1, keepdims=True)).astype(
                        np.float32
                    )
                channel(node, path, times, values, kind)
    if shapes is not None:
        weights = np.ascontiguousarray(shapes.weights, dtype=np.float32).reshape(-1, 1)
        channel(0, "weights", times_accessor(shapes.times), weights, gl.SCALAR)
    return gl.Animation(name="animation", samplers=samplers, channels=channels)


def write_glb(doc: gl.GLTF2, blob, path) -> None:
    """Write ``doc`` and its one binary buffer ``blob`` as a GLB container (glTF 2.0, section 4.4),
    streamed: the buffer is written as it is, never copied (pygltflib's ``save_binary`` copies
    it twice, which at scan scale is hundreds of megabytes). The bytes are those
    ``save_binary`` writes: the same chunk padding and the same compact JSON."""
    pad = -len(blob) % 4
    doc.buffers = [gl.Buffer(byteLength=len(blob) + pad)]
    text = doc.gltf_to_json(separators=(",", ":"), indent=None).encode("utf-8")
    text += b" " * (-len(text) % 4)
    total = 12 + 8 + len(text) + 8 + len(blob) + pad
    with open(path, "wb") as f:
        f.write(b"glTF" + struct.pack("<II", 2, total))
        f.write(struct.pack("<I", len(text)) + b"JSON" + text)
        f.write(struct.pack("<I", len(blob) + pad) + b"BIN\0")
        f.write(blob)
        f.write(b"\0" * pad)


class GltfExporter:
    """Writes ``.glb`` (one file) or ``.gltf`` (JSON + a ``.bin`` beside it)."""

    name = "gltf"
    suffixes = (".glb", ".gltf")

    def write(
        self,
        result,
        path,
        *,
        max_influences: int | None = None,
        animation: JointAnimation | None = None,
        meters_per_unit: float | None = None,
        name: str | None = None,
        shape_animation: ShapeAnimation | None = None,
    ) -> list[Path]:
        path = Path(path)
        doc, blob = build_gltf(
            result,
            max_influences=max_influences,
            animation=animation,
            meters_per_unit=meters_per_unit,
            name=name,
            shape_animation=shape_animation,
        )
        if path.suffix.lower() == ".glb":
            atomic_write(path, lambda tmp: write_glb(doc, blob, tmp))
            return [path]
        bin_path = path.with_suffix(".bin")
        doc.buffers[0].uri = bin_path.name
        atomic_write(bin_path, lambda tmp: tmp.write_bytes(blob))
        text = json.dumps(json.loads(doc.gltf_to_json()), indent=1, sort_keys=False) + "\n"
        atomic_write_text(path, text)
        return [path, bin_path]


@hookimpl
def facerig_exporters() -> list[Exporter]:
    return [GltfExporter()]
