"""glTF 2.0 exporter: the asset with its face skinned, as ``.glb`` or ``.gltf`` + ``.bin``.

The document model is glTF-Transform's: read a document, add to it, write it.

* **From a glTF input** the input's own document is written back, property for property
  (nodes, names, hierarchy, meshes, materials, textures, samplers, extensions, extras,
  animations, cameras), with every buffer merged into one and every image embedded byte for
  byte (a ``.gltf`` output then has one ``.bin`` and needs nothing else beside it). What is
  added: the joint nodes, one skin per distinct placement of the skinned meshes, the
  ``JOINTS_n``/``WEIGHTS_n`` attributes of the skinned meshes, an optional animation. Nothing
  is removed or changed but this: glTF ignores the transform of a skinned mesh's node (and
  its validator warns when the node is not a root), so a skinned mesh whose node is not a
  root without transform moves to a new root node ``<node name>.skinned``; the node keeps its
  name, place, transform and children. The skin's inverse-bind matrices hold the node's world
  transform, so every vertex stays where it was.
* **From any other input** a document is made from the scene (:mod:`facerig.io.scene`): a node
  per node or object, a mesh per mesh with a primitive per material, the materials as glTF
  metallic-roughness ones, their images embedded. glTF is +Y up and in metres: positions,
  normals and node transforms are converted (a uniform scale by ``meters_per_unit`` and, for a
  +Z-up asset, the rotation taking +Z to +Y), and texture coordinates flipped to glTF's
  top-left origin (``v' = 1 - v``).

Layout of what is added::

    node "root"            joint (a root node), translation = rest position
      node "nose_tip"      joint, translation = rest offset from the parent
    skin "<name>_skin"     joints, inverseBindMatrices, skeleton = the root joint

A mesh made from a bare rig (no asset) is node 0, named ``name`` ("face"), with the mesh and
the skin, one primitive per part sharing the vertex attributes.

Influences: ``JOINTS_0``/``WEIGHTS_0`` hold four per vertex, ``JOINTS_1``/``WEIGHTS_1`` the next
four (``max_influences=4`` keeps only the first set: three.js and most engines read no more).
Meshes bound rigidly (see :func:`facerig.io.scene.assign_roles`) get the root joint with weight
1.

Expression shapes become morph targets (``POSITION`` deltas, in each mesh's own frame) on every
primitive of the skinned face meshes (:func:`add_morph_targets`): their names in
``mesh.extras.targetNames`` and in each primitive's extras (importers read one or the other),
default weights zero, and a sparse accessor for a shape that moves few enough vertices for it to
be smaller. glTF has no inbetween shapes: a shape's inbetweens (which USD writes) are left out,
the full shape is written and engines blend it linearly (a warning says so).

An animation (:class:`~facerig.skinning.skeleton.JointAnimation` and/or
:class:`~facerig.skinning.animation.ShapeAnimation`) becomes one glTF animation: translation,
rotation (and scale) channels of the joint nodes and a ``weights`` channel of each face mesh
node, all ``LINEAR``, samplers of the same times sharing one input accessor.
"""

from __future__ import annotations

import copy
import json
import logging
import struct
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from facerig.hookspecs import Exporter, hookimpl
from facerig.io.atomic import atomic_write
from facerig.io.gltf import conversion_matrix  # noqa: F401 (the frame the exporter writes in)
from facerig.method.orient import rows_times

if TYPE_CHECKING:
    import pygltflib

    from facerig.io.scene import Asset, Scene
    from facerig.skinning.animation import ShapeAnimation
    from facerig.skinning.skeleton import JointAnimation, Skeleton

GENERATOR = "facerig glTF exporter"
log = logging.getLogger(__name__)
FLOAT, UNSIGNED_BYTE, UNSIGNED_SHORT, UNSIGNED_INT = 5126, 5121, 5123, 5125
ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER = 34962, 34963
_TYPES = {1: "SCALAR", 2: "VEC2", 3: "VEC3", 4: "VEC4", 16: "MAT4"}
_COMPONENTS = {np.dtype(np.float32): FLOAT, np.dtype(np.uint8): UNSIGNED_BYTE, np.dtype(np.uint16): UNSIGNED_SHORT}
_COMPONENTS[np.dtype(np.uint32)] = UNSIGNED_INT


class _Builder:
    """Collects binary data, buffer views and accessors of one buffer (4-byte aligned,
    deterministic), appended to a document's own lists."""

    def __init__(self, doc: dict):
        self.doc = doc
        self.blob = bytearray()

    def raw(self, data: bytes) -> int:
        """Append ``data`` (4-byte aligned); its offset in the buffer."""
        self.blob.extend(b"\0" * (-len(self.blob) % 4))
        offset = len(self.blob)
        self.blob.extend(data)
        return offset

    def view(self, data: bytes, target=None) -> int:
        view = {"buffer": 0, "byteOffset": self.raw(data), "byteLength": len(data)}
        if target is not None:
            view["target"] = target
        self.doc.setdefault("bufferViews", []).append(view)
        return len(self.doc["bufferViews"]) - 1

    def accessor(self, array: np.ndarray, target=None, bounds=False, mat4=False) -> int:
        array = np.ascontiguousarray(array)
        count = len(array)
        flat = array.reshape(count, -1)
        acc = {
            "bufferView": self.view(array.tobytes(), target),
            "componentType": _COMPONENTS[array.dtype],
            "count": count,
            "type": "MAT4" if mat4 else _TYPES[flat.shape[1]],
        }
        if bounds:
            acc["min"] = [_number(x) for x in flat.min(axis=0)]
            acc["max"] = [_number(x) for x in flat.max(axis=0)]
        self.doc.setdefault("accessors", []).append(acc)
        return len(self.doc["accessors"]) - 1


def _number(x):
    return int(x) if isinstance(x, np.integer) else float(x)


def _trs(m: np.ndarray) -> dict:
    """A node's transform properties for the column-vector matrix ``m`` (none for identity)."""
    from facerig.skinning.skeleton import decompose_trs, trs_matrices

    if np.allclose(m, np.eye(4), atol=1e-12):
        return {}
    t, q, s = decompose_trs(m)
    if np.allclose(trs_matrices(t, q, s), m, atol=1e-9 * max(1.0, np.abs(m).max())):
        out = {}
        if not np.allclose(t, 0, atol=0):
            out["translation"] = [float(x) for x in t]
        if not np.allclose(q, [0, 0, 0, 1], atol=1e-12):
            out["rotation"] = [float(x) for x in q / np.linalg.norm(q)]
        if not np.allclose(s, 1, atol=1e-12):
            out["scale"] = [float(x) for x in s]
        return out
    return {"matrix": [float(x) for x in m.T.ravel()]}


# -- the document: the input's own, or one made from the scene ----------------------------------
def _native_document(source) -> tuple[dict, _Builder]:
    """The input's document with its buffers merged into one and its images embedded."""
    doc = copy.deepcopy(source.json)
    builder = _Builder(doc)
    bases = [builder.raw(source.buffer(i)[: b["byteLength"]]) for i, b in enumerate(doc.get("buffers", []))]
    for view in doc.get("bufferViews", []):
        view["byteOffset"] = view.get("byteOffset", 0) + bases[view["buffer"]]
        view["buffer"] = 0
    from facerig.io.scene.gltf import read_gltf_image

    for i, image in enumerate(doc.get("images", [])):
        if "uri" in image:
            data, mime = read_gltf_image(source, i)
            image.pop("uri")
            image["bufferView"] = builder.view(data)
            image["mimeType"] = mime
    return doc, builder


def _model_document(scene: Scene, conv: np.ndarray, name: str) -> tuple[dict, _Builder]:
    """A glTF document of the scene, in glTF's frame (``conv`` applied)."""
    inv = np.linalg.inv(conv)
    doc: dict = {"asset": {"version": "2.0", "generator": GENERATOR}, "scene": 0, "scenes": [{"name": name}]}
    b = _Builder(doc)
    doc["nodes"] = []
    for node in scene.nodes:
        out = {"name": node.name, **_trs(conv @ node.matrix @ inv)}
        if node.mesh is not None and scene.meshes[node.mesh].n_triangles:
            out["mesh"] = node.mesh
        doc["nodes"].append(out)
    for i, node in enumerate(scene.nodes):
        if node.parent >= 0:
            doc["nodes"][node.parent].setdefault("children", []).append(i)
    doc["scenes"][0]["nodes"] = [i for i, n in enumerate(scene.nodes) if n.parent < 0]
    textures: dict = {}
    if scene.materials:
        doc["materials"] = [_material(m, doc, textures) for m in scene.materials]
    if scene.images:
        doc["images"] = [
            {"name": im.name, "bufferView": b.view(im.data), "mimeType": im.mime_type} for im in scene.images
        ]
    doc["meshes"] = [_mesh(b, mesh, conv) for mesh in scene.meshes]
    return doc, b


def _texture_info(ref, doc: dict, textures: dict, extra=None) -> dict:
    key = (ref.image, json.dumps(ref.sampler, sort_keys=True))
    if key not in textures:
        tex = {"source": ref.image}
        if ref.sampler:
            doc.setdefault("samplers", []).append(dict(ref.sampler))
            tex["sampler"] = len(doc["samplers"]) - 1
        doc.setdefault("textures", []).append(tex)
        textures[key] = len(doc["textures"]) - 1
    info = {"index": textures[key]}
    if ref.texcoord:
        info["texCoord"] = ref.texcoord
    return {**info, **(extra or {})}


def _material(m, doc: dict, textures: dict) -> dict:
    pbr = {"baseColorFactor": list(m.base_color), "metallicFactor": m.metallic, "roughnessFactor": m.roughness}
    if m.base_color_texture is not None:
        pbr["baseColorTexture"] = _texture_info(m.base_color_texture, doc, textures)
    if m.metallic_roughness_texture is not None:
        pbr["metallicRoughnessTexture"] = _texture_info(m.metallic_roughness_texture, doc, textures)
    out = {"name": m.name, "pbrMetallicRoughness": pbr}
    for key, ref in (("normalTexture", m.normal_texture), ("occlusionTexture", m.occlusion_texture)):
        if ref is not None:
            out[key] = _texture_info(ref, doc, textures)
    if m.emissive_texture is not None:
        out["emissiveTexture"] = _texture_info(m.emissive_texture, doc, textures)
    if any(m.emissive):
        out["emissiveFactor"] = list(m.emissive)
    if m.alpha_mode != "OPAQUE":
        out["alphaMode"] = m.alpha_mode
        if m.alpha_mode == "MASK" and m.alpha_cutoff is not None:
            out["alphaCutoff"] = m.alpha_cutoff
    if m.double_sided:
        out["doubleSided"] = True
    return out


def _mesh(b: _Builder, mesh, conv: np.ndarray) -> dict:
    lin = conv[:3, :3]
    rot = lin / np.cbrt(np.linalg.det(lin))
    attributes = []
    for geom in mesh.geometries:
        at = {"POSITION": b.accessor((geom.positions @ lin.T).astype(np.float32), ARRAY_BUFFER, bounds=True)}
        if geom.normals is not None:
            at["NORMAL"] = b.accessor(_unit(geom.normals @ rot.T).astype(np.float32), ARRAY_BUFFER)
        if geom.tangents is not None:
            t = np.column_stack(
                [_unit(geom.tangents[:, :3] @ rot.T), np.sign(geom.tangents[:, 3]) + (geom.tangents[:, 3] == 0)]
            )
            at["TANGENT"] = b.accessor(t.astype(np.float32), ARRAY_BUFFER)
        for s, uv in enumerate(geom.uvs):
            at[f"TEXCOORD_{s}"] = b.accessor(
                np.column_stack([uv[:, 0], 1.0 - uv[:, 1]]).astype(np.float32), ARRAY_BUFFER
            )
        if geom.colors is not None:
            at["COLOR_0"] = b.accessor(np.clip(geom.colors, 0, 1).astype(np.float32), ARRAY_BUFFER)
        attributes.append(at)
    primitives = []
    for p in mesh.primitives:
        if not len(p.triangles):
            continue
        n = mesh.geometries[p.geometry].n_vertices
        dtype = np.uint16 if n < 65535 else np.uint32
        prim = {
            "attributes": dict(attributes[p.geometry]),
            "indices": b.accessor(p.triangles.ravel().astype(dtype), ELEMENT_ARRAY_BUFFER, bounds=True),
            "mode": 4,
        }
        if p.material is not None:
            prim["material"] = p.material
        primitives.append(prim)
    out = {"name": mesh.name, "primitives": primitives}
    if len(primitives) > 1 and all(p.material is None for p in mesh.primitives):
        out["extras"] = {"parts": [p.name for p in mesh.primitives if len(p.triangles)]}
    return out


def _unit(v: np.ndarray) -> np.ndarray:
    length = np.linalg.norm(v, axis=1, keepdims=True)
    return np.where(length > 1e-12, v / np.where(length > 1e-12, length, 1.0), [0.0, 1.0, 0.0])


# -- the rig added to the document --------------------------------------------------------------
def _joint_nodes(doc: dict, sk: Skeleton, lin: np.ndarray) -> list[int]:
    """Append the joints as nodes (parents before children, in the rig's order); their
    indices."""
    from facerig.skinning.skeleton import rest_matrices

    local = rest_matrices(sk)
    first = len(doc["nodes"])
    for j in range(len(sk)):
        doc["nodes"].append({"name": sk.names[j], "translation": [float(x) for x in lin @ local[j, :3, 3]]})
    for j, p in enumerate(sk.parents):
        if p >= 0:
            doc["nodes"][first + p].setdefault("children", []).append(first + j)
    return list(range(first, first + len(sk)))


def _is_identity(node: dict) -> bool:
    return not any(k in node for k in ("matrix", "translation", "rotation", "scale")) or np.allclose(
        _local(node), np.eye(4), atol=1e-12
    )


def _local(node: dict) -> np.ndarray:
    from facerig.skinning.skeleton import trs_matrices

    if "matrix" in node:
        return np.asarray(node["matrix"], dtype=np.float64).reshape(4, 4).T
    return trs_matrices(
        node.get("translation", [0, 0, 0]), node.get("rotation", [0, 0, 0, 1]), node.get("scale", [1, 1, 1])
    )


def _geometry_keys(mesh: dict) -> list:
    """The attribute set of each primitive (the reader's geometries, in order)."""
    keys: list = []
    out = []
    for prim in mesh["primitives"]:
        key = tuple(sorted((k, v) for k, v in prim["attributes"].items() if not k.startswith(("JOINTS_", "WEIGHTS_"))))
        if key not in keys:
            keys.append(key)
        out.append(keys.index(key))
    return out


def _influences_of(asset: Asset, node: int, geometry: int, n_vertices: int, idx, w, role: str):
    """The fixed-size influences of one geometry of a skinned node."""
    if role == "face" and (node, geometry) in asset.face_vertices:
        a, z = asset.face_vertices[(node, geometry)]
        return idx[a:z], w[a:z]
    rigid_i = np.zeros((n_vertices, idx.shape[1]), np.int32)
    rigid_w = np.zeros((n_vertices, idx.shape[1]), np.float32)
    rigid_w[:, 0] = 1.0  # joint 0 is the root
    return rigid_i, rigid_w


def _sparse_pays(moved: int, n_vertices: int) -> bool:
    """A sparse accessor (4-byte index + 12-byte value a moved vertex) beats a dense one."""
    return moved * 16 < n_vertices * 12


def morph_accessor(b: _Builder, deltas: np.ndarray, sparse: bool = True) -> int:
    """A ``POSITION`` morph-target accessor of (V, 3) float32 ``deltas`` (bounds included),
    sparse when that is smaller; a shape that moves nothing stores one zero."""
    deltas = np.ascontiguousarray(deltas, dtype=np.float32)
    n = len(deltas)
    nonzero = deltas != 0
    moved = np.flatnonzero(nonzero[:, 0] | nonzero[:, 1] | nonzero[:, 2]).astype(np.uint32)
    lo, hi = _bounds(deltas, moved)
    if not (sparse and _sparse_pays(len(moved), n)):
        acc = b.accessor(deltas, ARRAY_BUFFER)
        b.doc["accessors"][acc].update(min=lo, max=hi)
        return acc
    if not len(moved):
        moved = np.zeros(1, np.uint32)
    acc = {
        "componentType": FLOAT,
        "count": n,
        "type": "VEC3",
        "min": lo,
        "max": hi,
        "sparse": {
            "count": len(moved),
            "indices": {"bufferView": b.view(moved.tobytes()), "componentType": UNSIGNED_INT},
            "values": {"bufferView": b.view(deltas[moved].tobytes())},
        },
    }
    b.doc.setdefault("accessors", []).append(acc)
    return len(b.doc["accessors"]) - 1


def _bounds(deltas: np.ndarray, moved: np.ndarray) -> tuple[list[float], list[float]]:
    """Per-axis min and max of (V, 3) ``deltas`` whose rows ``moved`` are the only ones not all
    zero: read from those rows (a scan's shape moves a fraction of its vertices), the rows at
    rest counting as zero. An axis whose bound is a zero (0.0 or -0.0, whichever the full
    reduction keeps) is taken over every row, as are all of them when every row moves."""
    if len(moved) == len(deltas) or not len(moved):
        return [float(x) for x in deltas.min(axis=0)], [float(x) for x in deltas.max(axis=0)]
    some = deltas[moved]
    lo, hi = some.min(axis=0), some.max(axis=0)
    lo = [float(lo[c]) if lo[c] < 0 else float(deltas[:, c].min()) for c in range(3)]
    hi = [float(hi[c]) if hi[c] > 0 else float(deltas[:, c].max()) for c in range(3)]
    return lo, hi


def _morph_deltas(asset: Asset, node: int, geometry: int, n_vertices: int, shapes, local: np.ndarray):
    """Each shape's deltas for one geometry of a skinned node, in the mesh's own frame
    (``local``: the linear map from the rig's frame to it); zero off the face. One shape at a
    time (a generator): a scan's float64 deltas of every shape at once would be gigabytes. Turned
    in blocks of rows (:func:`facerig.method.orient.rows_times`: the same values; one product
    of a scan's rows started BLAS's threads, a fifth of a second a shape, most of the export)."""
    if (node, geometry) not in asset.face_vertices:
        for _ in range(len(shapes)):
            yield np.zeros((n_vertices, 3))
        return
    a, z = asset.face_vertices[(node, geometry)]
    for s in range(len(shapes)):
        yield rows_times(shapes.deltas[s, a:z], local.T)


def add_morph_targets(b: _Builder, mesh: dict, targets: dict, names: list[str]) -> None:
    """Give every primitive of ``mesh`` the morph targets of its geometry (``targets``:
    ``{geometry: [accessor per shape]}``, in the order of ``_geometry_keys``), named ``names``,
    after the targets the mesh already had (kept, with their names and weights)."""
    keys = _geometry_keys(mesh)
    had = len(mesh["primitives"][0].get("targets", ()))
    old_names = list((mesh.get("extras") or {}).get("targetNames", []))[:had]
    old_names += [f"target{t}" for t in range(len(old_names), had)]
    all_names = old_names + list(names)
    for p, prim in enumerate(mesh["primitives"]):
        prim["targets"] = list(prim.get("targets", ())) + [{"POSITION": a} for a in targets[keys[p]]]
        prim["extras"] = {**(prim.get("extras") or {}), "targetNames": all_names}
    mesh["weights"] = list(mesh.get("weights", [0.0] * had))[:had] + [0.0] * len(names)
    mesh["extras"] = {**(mesh.get("extras") or {}), "targetNames": all_names}


def _add_rig(
    doc,
    b: _Builder,
    asset: Asset,
    result,
    conv,
    world,
    *,
    max_influences,
    animation,
    name,
    native,
    sparse=True,
    shape_animation=None,
):
    from facerig.skinning.skeleton import Skeleton, export_influences

    sk = Skeleton.of(result)
    lin = conv[:3, :3]
    joints = _joint_nodes(doc, sk, lin)
    roots = [joints[j] for j, p in enumerate(sk.parents) if p < 0]
    scene_index = doc.get("scene", 0)
    if not doc.get("scenes"):
        doc["scenes"] = [{"nodes": [i for i in range(len(doc["nodes"]) - len(sk)) if not _has_parent(doc, i)]}]
        doc["scene"] = 0
        scene_index = 0
    roots_list = doc["scenes"][scene_index].setdefault("nodes", [])
    roots_list.extend(roots)
    idx, w = export_influences(result, max_influences, multiple=4)
    jtype = np.uint8 if len(sk) <= 256 else np.uint16
    p_joint = sk.positions @ lin.T + conv[:3, 3]
    skins: dict = {}
    morphed: list[tuple[int, list[float]]] = []  # (node, weights of the targets it had) per face mesh
    scene_roots = set(roots_list)
    shapes = getattr(result, "shapes", None)
    if shapes is not None and shapes.inbetweens:
        which = sorted({n for n, _ in shapes.inbetweens})
        log.warning("glTF has no inbetween shapes: those of %s are not written (the full shapes are)", ", ".join(which))
    for i in sorted(asset.roles):
        role = asset.roles[i]
        if role == "static":
            continue
        n = asset.scene.nodes[i].key if native else i  # a made document has the scene's nodes in order
        node = doc["nodes"][n]
        m = node["mesh"]
        if len(_mesh_users(doc).get(m, ())) > 1:  # the mesh is drawn elsewhere too: skin a copy
            doc["meshes"].append(copy.deepcopy(doc["meshes"][m]))
            doc["meshes"][-1]["name"] = f"{doc['meshes'][m].get('name', f'mesh{m}')}.{node.get('name', n)}"
            m = len(doc["meshes"]) - 1
        mesh = doc["meshes"][m]
        keys = _geometry_keys(mesh)
        accessors: dict = {}
        for p, prim in enumerate(mesh["primitives"]):
            g = keys[p]
            if g not in accessors:
                count = doc["accessors"][prim["attributes"]["POSITION"]]["count"]
                gi, gw = _influences_of(asset, i, g, count, idx, w, role)
                accessors[g] = {}
                for s in range(gi.shape[1] // 4):
                    accessors[g][f"JOINTS_{s}"] = b.accessor(gi[:, 4 * s : 4 * s + 4].astype(jtype), ARRAY_BUFFER)
                    accessors[g][f"WEIGHTS_{s}"] = b.accessor(gw[:, 4 * s : 4 * s + 4], ARRAY_BUFFER)
            attrs = {k: v for k, v in prim["attributes"].items() if not k.startswith(("JOINTS_", "WEIGHTS_"))}
            prim["attributes"] = {**attrs, **accessors[g]}
        had: list[float] | None = None
        if role == "face" and shapes is not None and len(shapes):
            local = np.linalg.inv(world[i][:3, :3]) @ lin
            targets = {}
            for p, prim in enumerate(mesh["primitives"]):
                g = keys[p]
                if g not in targets:
                    count = doc["accessors"][prim["attributes"]["POSITION"]]["count"]
                    deltas = _morph_deltas(asset, i, g, count, shapes, local)
                    targets[g] = [morph_accessor(b, d, sparse) for d in deltas]
            n_had = len(mesh["primitives"][0].get("targets", ()))
            had = [float(x) for x in list(mesh.get("weights", [0.0] * n_had))[:n_had]]
            add_morph_targets(b, mesh, targets, list(shapes.names))
            if "weights" in node:
                node["weights"] = list(node["weights"]) + [0.0] * len(shapes)
        placement = world[i]
        skin = _skin(doc, b, skins, placement, joints, roots, p_joint, name)
        if n in scene_roots and _is_identity(node):  # a root without transform: skinned in place
            node["mesh"], node["skin"] = m, skin
            if had is not None:
                morphed.append((n, had))
            continue
        moved = {"name": f"{node.get('name', f'node{n}')}.skinned", "mesh": m, "skin": skin}
        if "weights" in node:
            moved["weights"] = node.pop("weights")
        for key in ("mesh", "skin"):
            node.pop(key, None)
        doc["nodes"].append(moved)
        roots_list.append(len(doc["nodes"]) - 1)
        if had is not None:
            morphed.append((len(doc["nodes"]) - 1, had))
    if animation is not None or shape_animation is not None:
        if animation is not None:
            animation.check(sk)
        if shape_animation is not None:
            shape_animation.check(shapes)
        anim = _animation(b, animation, sk, conv, joints, shape_animation, morphed)
        doc.setdefault("animations", []).append(anim)


def _has_parent(doc: dict, i: int) -> bool:
    return any(i in n.get("children", []) for n in doc["nodes"])


def _mesh_users(doc: dict) -> dict[int, list[int]]:
    users: dict[int, list[int]] = {}
    for n, node in enumerate(doc.get("nodes", [])):
        if "mesh" in node:
            users.setdefault(node["mesh"], []).append(n)
    return users


def _skin(doc, b: _Builder, skins: dict, placement, joints, roots, p_joint, name) -> int:
    """The skin for meshes placed by ``placement`` (one per distinct placement)."""
    key = tuple(np.round(placement, 12).ravel())
    if key not in skins:
        ibm = np.broadcast_to(np.eye(4), (len(joints), 4, 4)).copy()
        ibm[:, :3, 3] = -p_joint
        ibm = ibm @ placement
        acc = b.accessor(np.ascontiguousarray(np.swapaxes(ibm, 1, 2)).astype(np.float32).reshape(-1, 16), mat4=True)
        skin = {
            "name": f"{name}_skin" if not skins else f"{name}_skin{len(skins)}",
            "joints": joints,
            "inverseBindMatrices": acc,
        }
        if len(roots) == 1:
            skin["skeleton"] = roots[0]
        doc.setdefault("skins", []).append(skin)
        skins[key] = len(doc["skins"]) - 1
    return skins[key]


def _animation(
    b: _Builder,
    anim: JointAnimation | None,
    sk: Skeleton,
    conv: np.ndarray,
    joints: list[int],
    shapes: ShapeAnimation | None = None,
    morphed: list | None = None,
) -> dict:
    """One animation: translation/rotation/scale channels of the animated joints and a
    ``weights`` channel of each face mesh node (``morphed``: the node and the weights of the
    targets it had before the rig's, kept as they were); samplers of equal times share one
    input accessor."""
    from facerig.skinning.skeleton import decompose_trs

    samplers, channels = [], []
    inputs: dict = {}

    def times_accessor(times: np.ndarray) -> int:
        key = times.astype(np.float32).tobytes()
        if key not in inputs:
            inputs[key] = b.accessor(times.astype(np.float32).reshape(-1, 1), bounds=True)
        return inputs[key]

    def channel(node: int, path: str, times: int, values: np.ndarray) -> None:
        samplers.append({"input": times, "output": b.accessor(values), "interpolation": "LINEAR"})
        channels.append({"sampler": len(samplers) - 1, "target": {"node": node, "path": path}})

    if anim is not None:
        inv = np.linalg.inv(conv)
        mats = conv @ anim.local_matrices() @ inv  # local transforms in glTF's frame
        t, q, s = decompose_trs(mats)
        times = times_accessor(anim.times)
        for a, jname in enumerate(anim.joint_names):
            node = joints[sk.names.index(jname)]
            for path, values in (("translation", t[:, a]), ("rotation", q[:, a]), ("scale", s[:, a])):
                if path == "scale" and np.allclose(values, 1.0, atol=1e-7):
                    continue
                if path == "rotation" and np.allclose(values, [0, 0, 0, 1], atol=1e-9):
                    continue
                values = values.astype(np.float32)
                if path == "rotation":
                    norm = np.linalg.norm(values.astype(np.float64), axis=1, keepdims=True)
                    values = (values / norm).astype(np.float32)
                channel(node, path, times, values)
    if shapes is not None:
        times = times_accessor(shapes.times)
        for node, had in morphed or ():
            kept = np.broadcast_to(np.asarray(had, np.float64), (len(shapes.times), len(had)))
            weights = np.hstack([kept, shapes.weights]).astype(np.float32).reshape(-1, 1)
            channel(node, "weights", times, weights)
    return {"name": "animation", "samplers": samplers, "channels": channels}


def build_document(
    result,
    *,
    asset: Asset | None = None,
    max_influences: int | None = None,
    animation: JointAnimation | None = None,
    meters_per_unit: float | None = None,
    name: str | None = None,
    sparse: bool = True,
    shape_animation: ShapeAnimation | None = None,
) -> tuple[dict, bytes]:
    """The glTF document (its JSON, as a dict) and its one binary buffer for a rig.

    Parameters
    ----------
    result : RigResult
    asset : Asset, optional
        The asset the rig's mesh was read from (:func:`facerig.method.load.load_target`);
        without it the rig's mesh alone is written.
    max_influences, animation, meters_per_unit, name, shape_animation
        As :func:`facerig.outputs.export.export_rig` says.
    sparse : bool
        Write a morph target as a sparse accessor when that is smaller (default).
    """
    from facerig.io.scene import scene_of_mesh
    from facerig.outputs.export import resolve_meters_per_unit

    name = name or "face"
    asset = asset or scene_of_mesh(result.mesh, name)
    scene = asset.scene
    native = scene.format == "gltf" and scene.native is not None
    if native:  # the document is glTF already: the rig's coordinates are its own
        conv = np.eye(4)
        doc, b = _native_document(scene.native)
        world = scene.world_matrices()
    else:
        conv = conversion_matrix(result.file_up, resolve_meters_per_unit(result, meters_per_unit))
        doc, b = _model_document(scene, conv, name)
        world = conv @ scene.world_matrices() @ np.linalg.inv(conv)
    _add_rig(
        doc,
        b,
        asset,
        result,
        conv,
        world,
        max_influences=max_influences,
        animation=animation,
        name=name,
        native=native,
        sparse=sparse,
        shape_animation=shape_animation,
    )
    facts = {"reference": result.reference_name}
    if native:
        doc["asset"].setdefault("extras", {})
        if isinstance(doc["asset"]["extras"], dict):
            doc["asset"]["extras"]["facerig"] = facts
    else:
        doc["asset"]["extras"] = {
            "up_axis_source": result.file_up,
            "meters_per_unit_source": float(resolve_meters_per_unit(result, meters_per_unit)),
            **facts,
        }
    doc["buffers"] = [{"byteLength": len(b.blob)}]
    return doc, b.blob


def build_gltf(result, **options) -> tuple[pygltflib.GLTF2, bytes]:
    """:func:`build_document` as a :class:`pygltflib.GLTF2` and its binary buffer."""
    import pygltflib

    doc, blob = build_document(result, **options)
    return pygltflib.GLTF2.gltf_from_json(json.dumps(doc)), blob


def write_glb(doc: dict, blob, path) -> None:
    """Write a GLB file (glTF 2.0, section 4.4): the 12-byte header, the JSON chunk (padded with
    spaces), the BIN chunk (padded with zeros). Streamed: the buffer is written as it is, never
    copied (at scan scale it is hundreds of megabytes)."""
    text = json.dumps(doc, separators=(",", ":"), ensure_ascii=False).encode("utf-8")
    text += b" " * (-len(text) % 4)
    pad = -len(blob) % 4
    length = 12 + 8 + len(text) + (8 + len(blob) + pad if len(blob) else 0)
    with open(path, "wb") as f:
        f.write(struct.pack("<4sII", b"glTF", 2, length) + struct.pack("<II", len(text), 0x4E4F534A) + text)
        if len(blob):
            f.write(struct.pack("<II", len(blob) + pad, 0x004E4942))
            f.write(memoryview(blob))
            f.write(b"\0" * pad)


def changes(asset: Asset | None, path) -> list[str]:
    """What a glTF output must change in ``asset``'s structure (for the report)."""
    if asset is None:
        return []
    out = []
    s = asset.scene
    for i in sorted(asset.roles):
        if asset.roles[i] == "static":
            continue
        node = s.nodes[i]
        if node.parent >= 0 or not np.allclose(node.matrix, np.eye(4), atol=1e-12):
            out.append(
                f"node '{node.name}' keeps its place; its skinned mesh is drawn by the new root node "
                f"'{node.name}.skinned' (glTF ignores the transform of a skinned mesh's node)"
            )
        users = [j for j, n in enumerate(s.nodes) if n.mesh == node.mesh]
        if len(users) > 1:
            out.append(f"mesh '{s.meshes[node.mesh].name}' is drawn by several nodes: '{node.name}' skins a copy")
    return out


def losses(asset: Asset | None, path) -> list[str]:
    """What a glTF output of ``asset`` cannot carry (for the report)."""
    if asset is None:
        return []
    s = asset.scene
    if s.format == "gltf":
        return []
    out = [n for n in s.notes if "glTF outputs only" not in n and "USD outputs" in n]
    return out


class GltfExporter:
    """Writes ``.glb`` (one file) or ``.gltf`` (JSON + a ``.bin`` beside it)."""

    name = "gltf"
    suffixes = (".glb", ".gltf")

    def files(self, path) -> list[Path]:
        """The files writing ``path`` makes: a ``.glb``, or a ``.gltf`` and its ``.bin``."""
        path = Path(path)
        return [path] if path.suffix.lower() == ".glb" else [path, path.with_suffix(".bin")]

    def losses(self, asset, path) -> list[str]:
        return losses(asset, path)

    def changes(self, asset, path) -> list[str]:
        return changes(asset, path)

    def write(
        self,
        result,
        path,
        *,
        max_influences: int | None = None,
        animation: JointAnimation | None = None,
        meters_per_unit: float | None = None,
        name: str | None = None,
        asset: Asset | None = None,
        shape_animation: ShapeAnimation | None = None,
    ) -> list[Path]:
        path = Path(path)
        doc, blob = build_document(
            result,
            asset=asset,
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
        doc["buffers"][0]["uri"] = bin_path.name
        atomic_write(bin_path, lambda tmp: tmp.write_bytes(blob))
        atomic_write(path, lambda tmp: tmp.write_text(json.dumps(doc, indent=1, ensure_ascii=False) + "\n", "utf-8"))
        return [path, bin_path]


@hookimpl
def facerig_exporters() -> list[Exporter]:
    return [GltfExporter()]
