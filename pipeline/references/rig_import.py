"""Reference import: an existing skinned rig becomes a reference, the artist's work kept as is.

Reads a skinned glTF 2.0 / GLB (through pygltflib) or a UsdSkel asset (through usd-core): the
mesh, the skeleton's joints at their rest (bind) positions and the skin weights. Nothing is
re-weighted: joints and weights are kept exactly, only re-indexed.

Joints map to the standard feature point (FP) names by their own name (``nose_tip``, matched
without regard to case) or through a joint map ``{"joint name": "fp name"}``; a joint mapped to
``"root"`` becomes the root joint (else an unweighted root is added as joint 0). Joints with no
standard name are kept under their own names as extra FPs and are transferred too. Each FP sits
on the surface point nearest its joint (or where ``feature_points`` puts it).
"""

from __future__ import annotations

import base64
import os
from pathlib import Path

import numpy as np

from facerig.conventions import FP_NAMES, ROOT_JOINT
from facerig.errors import InputError
from facerig.io.schemas import read_json
from facerig.mesh import FaceMesh
from facerig.references.package import Reference, influences_to_csr, top_k_influences

_COMPONENT = {5120: np.int8, 5121: np.uint8, 5122: np.int16, 5123: np.uint16, 5125: np.uint32, 5126: np.float32}
_NCOMP = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}


def read_joint_map(path: str | os.PathLike | None) -> dict:
    """A joint map file: ``{"joint name": "fp name", ...}`` (optionally under ``"joints"``)."""
    if path is None:
        return {}
    doc = read_json(path, "joint map")
    doc = doc.get("joints", doc) if isinstance(doc, dict) else doc
    if not isinstance(doc, dict) or not all(isinstance(k, str) and isinstance(v, str) for k, v in doc.items()):
        raise InputError('joint map must be {"joint name": "feature point name", ...}', path)
    return doc


# -- glTF -----------------------------------------------------------------------------------


def _node_matrix(node) -> np.ndarray:
    if node.matrix is not None and len(node.matrix) == 16:
        return np.asarray(node.matrix, dtype=np.float64).reshape(4, 4).T  # column-major
    t = np.asarray(node.translation or (0, 0, 0), dtype=np.float64)
    x, y, z, w = node.rotation or (0, 0, 0, 1)
    r = np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )
    s = np.asarray(node.scale or (1, 1, 1), dtype=np.float64)
    m = np.eye(4)
    m[:3, :3] = r * s
    m[:3, 3] = t
    return m


def _world_matrices(gltf) -> list:
    n = len(gltf.nodes)
    parent = [-1] * n
    for i, node in enumerate(gltf.nodes):
        for c in node.children or []:
            parent[c] = i
    world = [None] * n

    def get(i):
        if world[i] is None:
            local = _node_matrix(gltf.nodes[i])
            world[i] = local if parent[i] < 0 else get(parent[i]) @ local
        return world[i]

    for i in range(n):
        get(i)
    return world, parent


def _buffer_bytes(gltf, path: Path, index: int) -> bytes:
    buf = gltf.buffers[index]
    if buf.uri is None:
        blob = gltf.binary_blob()
        if blob is None:
            raise InputError("GLB has no binary chunk", path)
        return blob
    if buf.uri.startswith("data:"):
        return base64.b64decode(buf.uri.split(",", 1)[1])
    f = path.parent / buf.uri
    if not f.is_file():
        raise InputError(f"buffer file {buf.uri} not found", path)
    return f.read_bytes()


def _accessor(gltf, path: Path, index: int, cache: dict) -> np.ndarray:
    acc = gltf.accessors[index]
    if acc.bufferView is None:
        return np.zeros((acc.count, _NCOMP[acc.type]), dtype=_COMPONENT[acc.componentType])
    view = gltf.bufferViews[acc.bufferView]
    if view.buffer not in cache:
        cache[view.buffer] = _buffer_bytes(gltf, path, view.buffer)
    data = cache[view.buffer]
    dtype = np.dtype(_COMPONENT[acc.componentType])
    ncomp = _NCOMP[acc.type]
    start = (view.byteOffset or 0) + (acc.byteOffset or 0)
    stride = view.byteStride or dtype.itemsize * ncomp
    raw = np.frombuffer(data, dtype=np.uint8, count=stride * (acc.count - 1) + dtype.itemsize * ncomp, offset=start)
    rows = np.lib.stride_tricks.as_strided(raw, shape=(acc.count, dtype.itemsize * ncomp), strides=(stride, 1))
    out = np.ascontiguousarray(rows).view(dtype).reshape(acc.count, ncomp)
    if acc.normalized and dtype.kind in "ui":
        out = out.astype(np.float64) / np.iinfo(dtype).max
    return out


def read_gltf_skin(path: str | os.PathLike) -> dict:
    """Mesh, joints and weights of the first skinned mesh node of a glTF / GLB file."""
    import pygltflib

    path = Path(path)
    if not path.is_file():
        raise InputError("rig file not found", path)
    try:
        gltf = pygltflib.GLTF2().load(str(path))
    except Exception as exc:
        raise InputError(f"not a readable glTF file ({exc.__class__.__name__}: {exc})", path) from None
    if gltf is None:
        raise InputError("not a readable glTF file", path)
    world, parent = _world_matrices(gltf)
    node_i = next((i for i, n in enumerate(gltf.nodes) if n.mesh is not None and n.skin is not None), None)
    if node_i is None:
        raise InputError("glTF file has no skinned mesh (no node with both mesh and skin)", path)
    node = gltf.nodes[node_i]
    skin = gltf.skins[node.skin]
    cache = {}
    verts, tris, joints, weights, parts, part_names = [], [], [], [], [], []
    offset = 0
    seen = {}  # primitives that share their vertex accessors share their vertices
    for k, prim in enumerate(gltf.meshes[node.mesh].primitives):
        attrs = prim.attributes
        if attrs.POSITION is None or attrs.JOINTS_0 is None or attrs.WEIGHTS_0 is None:
            raise InputError("a skinned primitive lacks POSITION, JOINTS_0 or WEIGHTS_0", path)
        if prim.mode not in (None, 4):
            raise InputError(f"primitive mode {prim.mode} is not triangles", path)
        key = (
            attrs.POSITION,
            attrs.JOINTS_0,
            attrs.WEIGHTS_0,
            getattr(attrs, "JOINTS_1", None),
            getattr(attrs, "WEIGHTS_1", None),
        )
        if key not in seen:
            p = _accessor(gltf, path, attrs.POSITION, cache).astype(np.float64)
            j = [_accessor(gltf, path, attrs.JOINTS_0, cache)]
            w = [_accessor(gltf, path, attrs.WEIGHTS_0, cache)]
            if key[3] is not None and key[4] is not None:
                j.append(_accessor(gltf, path, key[3], cache))
                w.append(_accessor(gltf, path, key[4], cache))
            seen[key] = (offset, len(p))
            verts.append(p)
            joints.append(np.hstack(j).astype(np.int64))
            weights.append(np.hstack(w).astype(np.float64))
            offset += len(p)
        start, count = seen[key]
        idx = (
            _accessor(gltf, path, prim.indices, cache).ravel().astype(np.int64)
            if prim.indices is not None
            else np.arange(count)
        )
        tris.append(idx.reshape(-1, 3) + start)
        material = gltf.materials[prim.material].name if prim.material is not None and gltf.materials else None
        part_names.append(material or f"primitive{k}")
        parts.append(np.full(len(tris[-1]), k, dtype=np.int32))
    v = np.vstack(verts)
    m = world[node_i]  # glTF skinning ignores the mesh node's transform; the bind pose is in world space
    joint_nodes = list(skin.joints)
    ibm = (
        _accessor(gltf, path, skin.inverseBindMatrices, cache).astype(np.float64).reshape(-1, 4, 4).transpose(0, 2, 1)
        if skin.inverseBindMatrices is not None
        else None
    )
    if ibm is not None:
        pos = np.array([np.linalg.inv(b)[:3, 3] for b in ibm])
    else:
        pos = np.array([world[n][:3, 3] for n in joint_nodes])
    names = [gltf.nodes[n].name or f"joint{i}" for i, n in enumerate(joint_nodes)]
    jparent = []
    for n in joint_nodes:
        p = parent[n]
        jparent.append(joint_nodes.index(p) if p in joint_nodes else -1)
    del m
    return {
        "vertices": v,
        "triangles": np.vstack(tris),
        "joint_names": names,
        "joint_parents": jparent,
        "joint_positions": pos,
        "influence_joints": np.vstack(joints),
        "influence_weights": np.vstack(weights),
        "part_of_triangle": np.concatenate(parts),
        "part_names": tuple(part_names),
    }


# -- UsdSkel --------------------------------------------------------------------------------


def read_usd_skin(path: str | os.PathLike) -> dict:
    """Mesh, joints and weights of the first skinned mesh of a UsdSkel asset."""
    from pxr import Usd, UsdGeom, UsdSkel

    path = Path(path)
    if not path.is_file():
        raise InputError("rig file not found", path)
    try:
        stage = Usd.Stage.Open(str(path))
    except Exception as exc:
        raise InputError(f"not a readable USD file ({exc.__class__.__name__})", path) from None
    cache = UsdSkel.Cache()
    for prim in stage.Traverse():
        if not prim.IsA(UsdSkel.Root):
            continue
        root = UsdSkel.Root(prim)
        cache.Populate(root, Usd.PrimDefaultPredicate)
        bindings = cache.ComputeSkelBindings(root, Usd.PrimDefaultPredicate)
        for binding in bindings:
            skel = binding.GetSkeleton()
            sq = cache.GetSkelQuery(skel)
            names_tok = list(sq.GetJointOrder())
            for skinning in binding.GetSkinningTargets():
                mesh_prim = skinning.GetPrim()
                if not mesh_prim.IsA(UsdGeom.Mesh):
                    continue
                mesh = UsdGeom.Mesh(mesh_prim)
                pts = np.asarray(mesh.GetPointsAttr().Get(), dtype=np.float64)
                counts = np.asarray(mesh.GetFaceVertexCountsAttr().Get(), dtype=np.int64)
                idx = np.asarray(mesh.GetFaceVertexIndicesAttr().Get(), dtype=np.int64)
                starts = np.concatenate([[0], np.cumsum(counts)[:-1]])
                # fan triangulation of each polygon
                fan = [
                    np.stack(
                        [idx[starts[c >= k + 3]], idx[starts[c >= k + 3] + k + 1], idx[starts[c >= k + 3] + k + 2]], 1
                    )
                    for k in range(int(counts.max()) - 2)
                    for c in [counts]
                ]
                tris = np.vstack(fan)
                geom_bind = np.asarray(skinning.GetGeomBindTransform(), dtype=np.float64).T
                pts = pts @ geom_bind[:3, :3].T + geom_bind[:3, 3]
                ji, jw = skinning.ComputeJointInfluences()
                k = skinning.GetNumInfluencesPerComponent()
                ji = np.asarray(ji, dtype=np.int64).reshape(-1, k)
                jw = np.asarray(jw, dtype=np.float64).reshape(-1, k)
                if skinning.IsRigidlyDeformed():
                    ji, jw = np.repeat(ji, len(pts), 0), np.repeat(jw, len(pts), 0)
                mapper = skinning.GetJointMapper()
                if mapper is not None and not mapper.IsNull() and not mapper.IsIdentity():
                    order = list(skinning.GetJointOrder())
                    ji = np.asarray([names_tok.index(order[i]) for i in ji.ravel()], dtype=np.int64).reshape(ji.shape)
                bind = np.asarray(skel.GetBindTransformsAttr().Get(), dtype=np.float64).transpose(0, 2, 1)
                topo = sq.GetTopology()
                parents = [int(topo.GetParent(i)) for i in range(len(names_tok))]
                return {
                    "vertices": pts,
                    "triangles": tris,
                    "joint_names": [str(t).split("/")[-1] for t in names_tok],
                    "joint_parents": parents,
                    "joint_positions": bind[:, :3, 3],
                    "influence_joints": ji,
                    "influence_weights": jw,
                }
    raise InputError("USD file has no mesh bound to a UsdSkel skeleton", path)


# -- the reference --------------------------------------------------------------------------


def import_rig(
    path: str | os.PathLike,
    name: str,
    kind: str = "human",
    joint_map: dict | None = None,
    feature_points: dict | None = None,
    facing: str = "+z",
    up: str = "+y",
) -> Reference:
    """A skinned glTF/GLB or UsdSkel rig as a :class:`~facerig.references.package.Reference`.

    Parameters
    ----------
    path : str or os.PathLike
        ``.glb`` / ``.gltf`` or ``.usd`` / ``.usda`` / ``.usdc`` / ``.usdz``.
    name, kind : str
        Registry name and family of the new reference.
    joint_map : dict, optional
        Joint name -> standard FP name (or ``"root"``); joints named like an FP map by themselves.
    feature_points : dict, optional
        FP positions that override (or supply) those taken from the joints.

    Raises
    ------
    InputError
        Unreadable file, no skin, a standard FP neither mapped nor given, a map naming a joint
        that does not exist.
    """
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix in (".glb", ".gltf"):
        rig = read_gltf_skin(path)
    elif suffix in (".usd", ".usda", ".usdc", ".usdz"):
        rig = read_usd_skin(path)
    else:
        raise InputError(f"cannot import rigs from '{suffix}' files (glTF/GLB or UsdSkel)", path)
    joint_map = dict(joint_map or {})
    src_names = rig["joint_names"]
    unknown = [j for j in joint_map if j not in src_names]
    if unknown:
        raise InputError(f"joint map names joints that are not in the rig: {unknown}", path)
    lower_fp = {n.lower(): n for n in (*FP_NAMES, ROOT_JOINT)}
    names = []
    for j in src_names:
        target = joint_map.get(j) or lower_fp.get(j.lower()) or j
        names.append(target)
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise InputError(f"several joints map to the same name: {dup}", path)
    positions = np.asarray(rig["joint_positions"], dtype=np.float64)
    parents = list(rig["joint_parents"])
    inf_j = np.asarray(rig["influence_joints"], dtype=np.int64)
    inf_w = np.asarray(rig["influence_weights"], dtype=np.float64)
    nj = len(names)
    if inf_j.size and (inf_j.min() < 0 or inf_j.max() >= nj):
        raise InputError("a weight names a joint index outside the skin", path)
    # joint 0 must be the root: move the root joint first, or add an unweighted one
    if ROOT_JOINT in names:
        r = names.index(ROOT_JOINT)
        order = [r] + [i for i in range(nj) if i != r]
    else:
        order = [-1] + list(range(nj))
    new_index = {old: new for new, old in enumerate(order)}
    names = [ROOT_JOINT if o < 0 else names[o] for o in order]
    positions = np.vstack([positions.mean(axis=0) if o < 0 else positions[o] for o in order])
    new_parents = []
    for new, o in enumerate(order):
        if new == 0:
            new_parents.append(-1)
        elif parents[o] >= 0 and parents[o] in new_index:
            new_parents.append(new_index[parents[o]])
        else:
            new_parents.append(0)  # a top joint hangs under the root
    parents = new_parents
    remap = np.array([new_index[i] for i in range(nj)], dtype=np.int64)
    dense = np.zeros((len(rig["vertices"]), len(names)))
    np.add.at(dense, (np.repeat(np.arange(len(inf_j)), inf_j.shape[1]), remap[inf_j.ravel()]), inf_w.ravel())
    sums = dense.sum(axis=1)
    if np.any(sums <= 0):
        dense[sums <= 0, 0] = 1.0  # a vertex no joint holds follows the root
        sums = dense.sum(axis=1)
    dense /= sums[:, None]
    k = max(int((dense > 0).sum(axis=1).max()), 1)
    idx, val = top_k_influences(dense, k)
    part_names = tuple(rig.get("part_names", ("mesh",)))
    part = rig.get("part_of_triangle") if len(part_names) > 1 and len(set(part_names)) == len(part_names) else None
    mesh = FaceMesh(
        rig["vertices"],
        rig["triangles"],
        part_of_triangle=part,
        part_names=part_names if part is not None else ("mesh",),
        source=str(path),
    )
    # feature points: the surface point nearest each non-root joint, unless given
    fps = {}
    nearest, *_ = mesh.trimesh.nearest.on_surface(positions[1:])
    for n, p in zip(names[1:], nearest):
        fps[n] = np.asarray(p, dtype=np.float64)
    for n, p in (feature_points or {}).items():
        fps[n] = np.asarray(p, dtype=np.float64)
    missing = [n for n in FP_NAMES if n not in fps]
    if missing:
        raise InputError(f"no joint maps to the standard feature points {missing} (give a joint map)", path)
    ref = Reference(
        name=name,
        kind=kind,
        mesh=mesh,
        feature_points=fps,
        joint_names=tuple(names),
        joint_parents=tuple(parents),
        joint_positions=positions,
        weights=influences_to_csr(idx, val, len(names)),
        facing=facing,
        up=up,
        description=f"imported from {path.name}",
    )
    ref.check()
    return ref


def artist_reference(ref: Reference) -> Reference:
    """The reference with the artist's own skin of its package (``artist_skin`` in the manifest,
    e.g. the MPFB2 facial bones of ``human``) in place of the authored FP skin.

    Its joints are the root and the artist's bones; its feature points stay the package's own.
    """
    from dataclasses import replace

    from facerig.io.arrays import load_arrays

    spec = ref.manifest.get("artist_skin")
    if not spec or ref.path is None:
        raise InputError("reference has no artist skin", ref.path or ref.name)
    arrays = load_arrays(Path(ref.path) / spec["file"])
    joints = spec["joints"]
    names = tuple(j["name"] for j in joints)
    index = {n: i for i, n in enumerate(names)}
    parents = tuple(-1 if j.get("parent") is None else index[j["parent"]] for j in joints)
    w = influences_to_csr(arrays["influence_joints"], arrays["influence_weights"], len(names))
    out = replace(
        ref,
        name=f"{ref.name}:artist",
        joint_names=names,
        joint_parents=parents,
        joint_positions=np.asarray([j["position"] for j in joints], dtype=np.float64),
        weights=w,
    )
    out.check()
    return out
