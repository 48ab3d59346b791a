"""Reference import: an existing skinned rig becomes a reference, the artist's work kept as is.

Reads a skinned glTF 2.0 / GLB (through pygltflib) or a UsdSkel asset (through usd-core): the
mesh, the skeleton's joints at their rest (bind) positions and the skin weights. Nothing is
re-weighted: joints and weights are kept exactly, only re-indexed.

Expression shapes come along: a glTF mesh's morph targets (``POSITION`` deltas, named by
``mesh.extras.targetNames`` or by the primitives' extras) and a UsdSkel mesh's bound
``BlendShape`` prims (offsets with their ``pointIndices``; inbetweens kept).

Joints map to the standard feature point (FP) names by their own name (``nose_tip``, matched
without regard to case) or through a joint map ``{"joint name": "fp name"}``; a joint mapped to
``"root"`` becomes the root joint (else an unweighted root is added as joint 0). Joints with no
standard name are kept under their own names as extra FPs and are transferred too. Each FP sits
on the surface point nearest its joint (or where ``feature_points`` puts it).
"""

from __future__ import annotations

import logging
import os
from pathlib import Path

import numpy as np
import pygltflib

from facerig.conventions import FP_NAMES, ROOT_JOINT
from facerig.errors import InputError
from facerig.io.gltf import read_gltf
from facerig.io.schemas import read_json
from facerig.io.usd import load_pxr, mesh_triangles
from facerig.mesh import FaceMesh
from facerig.method.shapes import ExpressionShapes
from facerig.method.transfer import snap_to_surface
from facerig.references.package import Reference
from facerig.skinning.skeleton import Skeleton, trs_matrices
from facerig.skinning.weights import influences_to_csr, sparse_top_k

log = logging.getLogger(__name__)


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


def _node_transforms(doc) -> tuple[list, list]:
    """World matrix (column-vector) and parent index (-1: none) of every node."""
    parent = [-1] * len(doc.nodes)
    for i, node in enumerate(doc.nodes):
        for c in node.children or []:
            parent[c] = i
    world = [None] * len(doc.nodes)

    def local(node) -> np.ndarray:
        if node.matrix is not None and len(node.matrix) == 16:
            return np.asarray(node.matrix, dtype=np.float64).reshape(4, 4).T  # column-major
        return trs_matrices(node.translation or (0, 0, 0), node.rotation or (0, 0, 0, 1), node.scale or (1, 1, 1))

    def get(i):
        if world[i] is None:
            world[i] = local(doc.nodes[i]) if parent[i] < 0 else get(parent[i]) @ local(doc.nodes[i])
        return world[i]

    return [get(i) for i in range(len(doc.nodes))], parent


def _gltf_mesh(asset, mesh, path: Path) -> dict:
    """Vertices, triangles, influences and parts of a skinned glTF mesh, one part a primitive
    (primitives that share their vertex accessors share their vertices)."""
    out = {k: [] for k in ("vertices", "triangles", "influence_joints", "influence_weights", "part_of_triangle")}
    part_names = []
    seen = {}
    targets = []  # per vertex set: the morph target accessors of its first primitive
    for k, prim in enumerate(mesh.primitives):
        attrs = prim.attributes
        if attrs.POSITION is None or attrs.JOINTS_0 is None or attrs.WEIGHTS_0 is None:
            raise InputError("a skinned primitive lacks POSITION, JOINTS_0 or WEIGHTS_0", path)
        if prim.mode not in (None, pygltflib.TRIANGLES):
            raise InputError(f"primitive mode {prim.mode} is not triangles", path)
        sets = [(attrs.JOINTS_0, attrs.WEIGHTS_0)]
        if getattr(attrs, "JOINTS_1", None) is not None and getattr(attrs, "WEIGHTS_1", None) is not None:
            sets.append((attrs.JOINTS_1, attrs.WEIGHTS_1))
        key = (attrs.POSITION, *sets)
        if key not in seen:
            p = asset.accessor(attrs.POSITION).astype(np.float64)
            seen[key] = (sum(len(v) for v in out["vertices"]), len(p))
            out["vertices"].append(p)
            out["influence_joints"].append(np.hstack([asset.accessor(j) for j, _ in sets]).astype(np.int64))
            out["influence_weights"].append(np.hstack([asset.accessor(w) for _, w in sets]).astype(np.float64))
            targets.append((len(p), [_position(t) for t in (prim.targets or [])]))
        start, count = seen[key]
        idx = asset.accessor(prim.indices).ravel().astype(np.int64) if prim.indices is not None else np.arange(count)
        out["triangles"].append(idx.reshape(-1, 3) + start)
        out["part_of_triangle"].append(np.full(len(idx) // 3, k, dtype=np.int32))
        materials = asset.document.materials
        material = materials[prim.material].name if prim.material is not None and materials else None
        part_names.append(material or f"primitive{k}")
    rig = {k: np.concatenate(v) for k, v in out.items()} | {"part_names": tuple(part_names)}
    return rig | _gltf_shapes(asset, mesh, targets, path)


def _position(target) -> int | None:
    """The ``POSITION`` accessor of a morph target (pygltflib gives a dict or Attributes)."""
    return target.get("POSITION") if isinstance(target, dict) else getattr(target, "POSITION", None)


def _gltf_shapes(asset, mesh, targets: list, path: Path) -> dict:
    """``shape_names`` and ``shape_deltas`` (S, V, 3) of a mesh's morph targets (none when its
    vertex sets disagree on their number of targets)."""
    counts = {len(t) for _, t in targets}
    if counts == {0} or not targets:
        return {}
    if len(counts) != 1:
        log.warning("%s: primitives have different numbers of morph targets; the shapes are not kept", path)
        return {}
    (n,) = counts
    names = None
    for extras in [mesh.extras, *(p.extras for p in mesh.primitives)]:
        if isinstance(extras, dict) and isinstance(extras.get("targetNames"), list):
            if len(extras["targetNames"]) == n:
                names = [str(x) for x in extras["targetNames"]]
                break
    if names is None or len(set(names)) != n:
        names = [f"target{k}" for k in range(n)]
    deltas = []
    for k in range(n):
        parts = []
        for count, accs in targets:
            a = accs[k]
            parts.append(np.zeros((count, 3)) if a is None else asset.accessor(a).astype(np.float64))
        deltas.append(np.concatenate(parts))
    return {"shape_names": names, "shape_deltas": np.stack(deltas)}


def face_node(doc):
    """The skinned mesh node of a glTF document that is the face, or None when none is skinned.

    An asset's other meshes are skinned too (eyes, teeth and hats bound rigidly to the root
    joint), in any order: the face is the skinned mesh with morph targets (the expression
    shapes), else the one of most vertices; of equals, the first.
    """

    def rank(node) -> tuple[bool, int]:
        prims = doc.meshes[node.mesh].primitives
        count = sum(doc.accessors[p.attributes.POSITION].count for p in prims if p.attributes.POSITION is not None)
        return bool(prims and prims[0].targets), count

    skinned = [n for n in doc.nodes if n.mesh is not None and n.skin is not None]
    return max(skinned, key=rank) if skinned else None


def read_gltf_skin(path: str | os.PathLike) -> dict:
    """Mesh, joints and weights of the face's skinned mesh node of a glTF / GLB file
    (:func:`face_node`)."""
    return gltf_skin(read_gltf(path), path)


def gltf_skin(asset, path: str | os.PathLike) -> dict:
    """:func:`read_gltf_skin` of a file already read (a :class:`facerig.io.gltf.GltfAsset` of
    ``path``), for a caller that reads more of it."""
    doc = asset.document
    node = face_node(doc)
    if node is None:
        raise InputError("glTF file has no skinned mesh (no node with both mesh and skin)", path)
    # glTF skinning ignores the mesh node's transform: the bind pose is in world space
    rig = _gltf_mesh(asset, doc.meshes[node.mesh], Path(path))
    skin = doc.skins[node.skin]
    joint_nodes = list(skin.joints)
    world, parent = _node_transforms(doc)
    if skin.inverseBindMatrices is not None:
        ibm = asset.accessor(skin.inverseBindMatrices).astype(np.float64).reshape(-1, 4, 4).transpose(0, 2, 1)
        positions = np.array([np.linalg.inv(b)[:3, 3] for b in ibm])
    else:
        positions = np.array([world[n][:3, 3] for n in joint_nodes])
    return rig | {
        "joint_names": [doc.nodes[n].name or f"joint{i}" for i, n in enumerate(joint_nodes)],
        "joint_parents": [joint_nodes.index(parent[n]) if parent[n] in joint_nodes else -1 for n in joint_nodes],
        "joint_positions": positions,
    }


# -- UsdSkel --------------------------------------------------------------------------------


def _usd_skinned_meshes(binding):
    """``(Mesh, skinning query)`` of every Mesh a UsdSkel binding skins."""
    from pxr import UsdGeom

    return [(UsdGeom.Mesh(s.GetPrim()), s) for s in binding.GetSkinningTargets() if s.GetPrim().IsA(UsdGeom.Mesh)]


def _usd_face_rank(mesh, skinning) -> tuple[bool, bool, int]:
    """How surely a skinned Mesh is the face: skinned per vertex (the other meshes of an asset
    are bound rigidly, eyes and hats to the root joint), with blend shapes, of most points."""
    from pxr import UsdSkel

    shapes = UsdSkel.BindingAPI(mesh.GetPrim()).GetBlendShapesAttr().Get()
    return not skinning.IsRigidlyDeformed(), bool(shapes), len(mesh.GetPointsAttr().Get() or ())


def _usd_influences(skinning, n_points: int, joint_order: list) -> tuple[np.ndarray, np.ndarray]:
    """``(V, K)`` joint indices (in ``joint_order``) and weights of a skinning query."""
    ji, jw = skinning.ComputeJointInfluences()
    k = skinning.GetNumInfluencesPerComponent()
    ji = np.asarray(ji, dtype=np.int64).reshape(-1, k)
    jw = np.asarray(jw, dtype=np.float64).reshape(-1, k)
    if skinning.IsRigidlyDeformed():
        ji, jw = np.repeat(ji, n_points, 0), np.repeat(jw, n_points, 0)
    mapper = skinning.GetJointMapper()
    if mapper is not None and not mapper.IsNull() and not mapper.IsIdentity():
        order = list(skinning.GetJointOrder())
        ji = np.asarray([joint_order.index(order[i]) for i in ji.ravel()], dtype=np.int64).reshape(ji.shape)
    return ji, jw


def open_usd_stage(path: str | os.PathLike):
    """The USD stage of ``path``; :class:`InputError` when it cannot be opened."""
    load_pxr()
    from pxr import Usd

    try:
        return Usd.Stage.Open(str(path))
    except Exception as exc:
        raise InputError(f"not a readable USD file ({exc.__class__.__name__})", path) from None


def read_usd_skin(path: str | os.PathLike) -> dict:
    """Mesh, joints and weights of the face's skinned mesh of a UsdSkel asset: of the Meshes
    bound to a skeleton, the one skinned per vertex, with blend shapes, of most points (an
    asset's eyes, teeth and hats are bound rigidly beside it); ``prim_path`` names it."""
    return usd_skin(open_usd_stage(path), path)


def usd_skin(stage, path: str | os.PathLike) -> dict:
    """:func:`read_usd_skin` of a stage already open (:func:`open_usd_stage` of ``path``), for a
    caller that reads more of it."""
    load_pxr()
    from pxr import Usd, UsdSkel

    cache = UsdSkel.Cache()
    found = []
    for prim in stage.Traverse():
        if not prim.IsA(UsdSkel.Root):
            continue
        root = UsdSkel.Root(prim)
        cache.Populate(root, Usd.PrimDefaultPredicate)
        for binding in cache.ComputeSkelBindings(root, Usd.PrimDefaultPredicate):
            found += [(_usd_face_rank(m, s), len(found), binding, m, s) for m, s in _usd_skinned_meshes(binding)]
    if not found:
        raise InputError("USD file has no mesh bound to a UsdSkel skeleton", path)
    _, _, binding, mesh, skinning = max(found, key=lambda f: (f[0], -f[1]))
    try:
        tris = mesh_triangles(mesh)
    except ValueError as exc:
        raise InputError(f"mesh {mesh.GetPath()} has {exc}", path) from None
    if tris is None:
        raise InputError(f"mesh {mesh.GetPath()} has no faces", path)
    skel = binding.GetSkeleton()
    sq = cache.GetSkelQuery(skel)
    tokens = list(sq.GetJointOrder())
    geom_bind = np.asarray(skinning.GetGeomBindTransform(), dtype=np.float64).T
    pts = np.asarray(mesh.GetPointsAttr().Get(), dtype=np.float64)
    ji, jw = _usd_influences(skinning, len(pts), tokens)
    bind = np.asarray(skel.GetBindTransformsAttr().Get(), dtype=np.float64).transpose(0, 2, 1)
    try:
        shapes = usd_blend_shapes(mesh.GetPrim(), len(pts))
    except ValueError as exc:
        raise InputError(str(exc), path) from None
    return shapes | {
        "prim_path": str(mesh.GetPath()),
        "vertices": pts @ geom_bind[:3, :3].T + geom_bind[:3, 3],
        "triangles": tris,
        "joint_names": [str(t).split("/")[-1] for t in tokens],
        "joint_parents": [int(sq.GetTopology().GetParent(i)) for i in range(len(tokens))],
        "joint_positions": bind[:, :3, 3],
        "influence_joints": ji,
        "influence_weights": jw,
    }


def _dense_offsets(offsets, indices: np.ndarray, n_points: int) -> np.ndarray:
    """(V, 3) offsets of the points ``indices`` names, zero elsewhere."""
    out = np.zeros((n_points, 3))
    values = np.asarray(offsets, dtype=np.float64).reshape(-1, 3)
    if len(values) != len(indices):
        raise ValueError(f"a blend shape has {len(values)} offsets for {len(indices)} points")
    out[indices] = values
    return out


def usd_blend_shapes(mesh_prim, n_points: int) -> dict:
    """``shape_names``, ``shape_deltas`` (S, V, 3) and ``shape_inbetweens`` (name -> list of
    ``(weight, (V, 3) deltas)``) of the BlendShapes bound to a mesh (``{}`` when none)."""
    load_pxr()
    from pxr import UsdSkel

    binding = UsdSkel.BindingAPI(mesh_prim)
    tokens = binding.GetBlendShapesAttr().Get() if binding.GetBlendShapesAttr() else None
    targets = binding.GetBlendShapeTargetsRel().GetTargets() if binding.GetBlendShapeTargetsRel() else []
    if not tokens or len(tokens) != len(targets):
        return {}
    stage = mesh_prim.GetStage()
    names, deltas, inbetweens = [], [], {}
    for token, target in zip(tokens, targets):
        shape = UsdSkel.BlendShape(stage.GetPrimAtPath(target))
        if not shape:
            continue
        indices = shape.GetPointIndicesAttr().Get()
        idx = np.arange(n_points) if not indices else np.asarray(indices, dtype=np.int64)

        names.append(str(token))
        deltas.append(_dense_offsets(shape.GetOffsetsAttr().Get(), idx, n_points))
        steps = []
        for ib in shape.GetInbetweens():
            offsets = ib.GetOffsets()
            if offsets is not None and len(offsets):
                steps.append((float(ib.GetWeight()), _dense_offsets(offsets, idx, n_points)))
        if steps:
            inbetweens[str(token)] = sorted(steps, key=lambda s: s[0])
    if not names:
        return {}
    return {"shape_names": names, "shape_deltas": np.stack(deltas), "shape_inbetweens": inbetweens}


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
    facing, up : str
        The rig's facing and up axes.

    Raises
    ------
    InputError
        Unreadable file, no skin, a standard FP neither mapped nor given, a map naming a joint
        that does not exist.
    """
    path = Path(path)
    rig = _read_rig(path)
    names = _mapped_names(rig["joint_names"], dict(joint_map or {}), path)
    inf_j = np.asarray(rig["influence_joints"], dtype=np.int64)
    if inf_j.size and (inf_j.min() < 0 or inf_j.max() >= len(names)):
        raise InputError("a weight names a joint index outside the skin", path)
    skeleton, new_index = _root_first(names, rig["joint_parents"], rig["joint_positions"])
    dense = _dense_weights(new_index[inf_j], rig["influence_weights"], len(skeleton))
    mesh = _rig_mesh(rig, path)
    # feature points: the surface point nearest each non-root joint, unless given
    fps = dict(zip(skeleton.names[1:], snap_to_surface(mesh, skeleton.positions[1:])))
    fps.update({n: np.asarray(p, dtype=np.float64) for n, p in (feature_points or {}).items()})
    missing = [n for n in FP_NAMES if n not in fps]
    if missing:
        raise InputError(f"no joint maps to the standard feature points {missing} (give a joint map)", path)
    ref = Reference(
        name=name,
        kind=kind,
        mesh=mesh,
        feature_points=fps,
        joint_names=skeleton.names,
        joint_parents=skeleton.parents,
        joint_positions=skeleton.positions,
        weights=sparse_top_k(dense, max(int((dense > 0).sum(axis=1).max()), 1)),
        facing=facing,
        up=up,
        description=f"imported from {path.name}",
        shapes=rig_shapes(rig, path),
    )
    ref.check()
    return ref


def rig_shapes(rig: dict, path) -> ExpressionShapes | None:
    """The expression shapes a read rig carries (``None``: none), inbetweens included."""
    if "shape_names" not in rig:
        return None
    names = list(rig["shape_names"])
    inbetweens, ib_deltas = [], []
    for name, steps in rig.get("shape_inbetweens", {}).items():
        for weight, deltas in steps:
            if 0.0 < weight < 1.0:
                inbetweens.append((name, weight))
                ib_deltas.append(deltas)
    try:
        return ExpressionShapes(
            tuple(names),
            rig["shape_deltas"],
            "imported",
            tuple(inbetweens),
            np.stack(ib_deltas) if ib_deltas else None,
        )
    except ValueError as exc:
        raise InputError(f"bad expression shapes: {exc}", path) from None


def _read_rig(path: Path) -> dict:
    suffix = path.suffix.lower()
    gltf, usd = suffix in (".glb", ".gltf"), suffix in (".usd", ".usda", ".usdc", ".usdz")
    if not (gltf or usd):
        raise InputError(f"cannot import rigs from '{suffix}' files (glTF/GLB or UsdSkel)", path)
    from facerig.io.files import check_input_file

    check_input_file(path, "rig file")
    return read_gltf_skin(path) if gltf else read_usd_skin(path)


def _mapped_names(joint_names: list, joint_map: dict, path: Path) -> list:
    """The facerig name of each joint: its mapped name, its FP name (any case) or its own."""
    unknown = [j for j in joint_map if j not in joint_names]
    if unknown:
        raise InputError(f"joint map names joints that are not in the rig: {unknown}", path)
    lower_fp = {n.lower(): n for n in (*FP_NAMES, ROOT_JOINT)}
    names = [joint_map.get(j) or lower_fp.get(j.lower()) or j for j in joint_names]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise InputError(f"several joints map to the same name: {dup}", path)
    return names


def _root_first(names: list, parents, positions) -> tuple[Skeleton, np.ndarray]:
    """The skeleton with the root joint first (an unweighted one added at the joints' centre
    when no joint is the root; joints without a parent hang under it) and the new index of
    each old joint."""
    positions = np.asarray(positions, dtype=np.float64)
    nj = len(names)
    if ROOT_JOINT in names:
        r = names.index(ROOT_JOINT)
        order = [r] + [i for i in range(nj) if i != r]
    else:
        order = [-1] + list(range(nj))
    new_index = {old: new for new, old in enumerate(order)}
    new_parents = [-1] + [new_index.get(parents[o], 0) if parents[o] >= 0 else 0 for o in order[1:]]
    skeleton = Skeleton(
        [ROOT_JOINT if o < 0 else names[o] for o in order],
        new_parents,
        np.vstack([positions.mean(axis=0) if o < 0 else positions[o] for o in order]),
    )
    return skeleton, np.array([new_index[i] for i in range(nj)], dtype=np.int64)


def _dense_weights(joints: np.ndarray, weights, n_joints: int) -> np.ndarray:
    """``(V, J)`` weights of ``(V, K)`` influences, each row normalised (a vertex no joint holds
    follows the root)."""
    weights = np.asarray(weights, dtype=np.float64)
    dense = np.zeros((len(joints), n_joints))
    np.add.at(dense, (np.repeat(np.arange(len(joints)), joints.shape[1]), joints.ravel()), weights.ravel())
    sums = dense.sum(axis=1)
    if np.any(sums <= 0):
        dense[sums <= 0, 0] = 1.0
        sums = dense.sum(axis=1)
    return dense / sums[:, None]


def _rig_mesh(rig: dict, path: Path) -> FaceMesh:
    """The rig's mesh, with its parts when they have distinct names."""
    part_names = tuple(rig.get("part_names", ("mesh",)))
    distinct = len(part_names) > 1 and len(set(part_names)) == len(part_names)
    return FaceMesh(
        rig["vertices"],
        rig["triangles"],
        part_of_triangle=rig.get("part_of_triangle") if distinct else None,
        part_names=part_names if distinct else ("mesh",),
        source=str(path),
    )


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
