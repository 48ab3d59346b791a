"""Reading a rig facerig wrote (GLB/glTF or UsdSkel) back as a :class:`~facerig.result.RigResult`.

What ``facerig animate`` starts from: the mesh (in the rig's own coordinates and units again: a
facerig glTF file records the up axis and unit it was converted from in ``asset.extras``), the
skeleton at rest, the skin weights, the expression shapes (glTF morph targets, USD BlendShapes
with their inbetweens), texture coordinates and normals. Writing the result again gives the same
rig, so an animated file is the rig plus its animation.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from facerig.conventions import FP_NAMES
from facerig.errors import InputError
from facerig.io.usd import load_pxr

#: Rig files facerig reads back.
RIG_SUFFIXES = (".glb", ".gltf", ".usd", ".usda", ".usdc", ".usdz")


def read_rig(path: str | os.PathLike):
    """The rig in ``path`` as a :class:`~facerig.result.RigResult`.

    Raises
    ------
    InputError
        The file is missing, of another kind, or holds no skinned mesh.
    """
    return read_rig_and_others(path)[0]


def read_rig_and_others(path: str | os.PathLike):
    """``(rig, others)``: :func:`read_rig`'s rig, and the names of the file's meshes other than
    its face (eyes, teeth, a body, props), which the rig leaves out: glTF mesh nodes by name,
    USD mesh prims by path.

    Raises
    ------
    InputError
        As :func:`read_rig`.
    """
    path = checked_rig_path(path)
    return _read_gltf(path) if path.suffix.lower() in (".glb", ".gltf") else _read_usd(path)


def checked_rig_path(path: str | os.PathLike) -> Path:
    """``path`` as a :class:`~pathlib.Path`, once it is known to be a rig file that exists.

    Raises
    ------
    InputError
        Another kind of file, or none: missing, a directory, a FIFO or device, unreadable or
        empty (:func:`facerig.io.files.check_input_file`).
    """
    path = Path(path)
    if path.suffix.lower() not in RIG_SUFFIXES:
        raise InputError(f"not a rig file: expected one of {', '.join(RIG_SUFFIXES)}", path)
    from facerig.io.files import check_input_file

    return check_input_file(path, "rig file")


def _result(rig: dict, mesh, up: str, reference: str, shapes):
    from facerig.method.register import LandmarkPairs
    from facerig.result import RigResult
    from facerig.skinning.weights import influences_to_csr

    names = tuple(str(n) for n in rig["joint_names"])
    positions = np.asarray(rig["joint_positions"], dtype=np.float64)
    z2, z3 = np.zeros((0, 2)), np.zeros((0, 3))
    inf_j = np.asarray(rig["influence_joints"], dtype=np.int64)
    inf_w = np.asarray(rig["influence_weights"], dtype=np.float64)
    inf_j = np.where(inf_w > 0, inf_j, 0)
    return RigResult(
        mesh=mesh,
        reference_name=reference,
        feature_points={n: positions[names.index(n)] for n in FP_NAMES if n in names},
        joint_names=names,
        joint_parents=tuple(int(p) for p in rig["joint_parents"]),
        joint_positions=positions,
        weights=influences_to_csr(inf_j, inf_w, len(names)),
        landmarks=LandmarkPairs(z2, z2, z3, z3, np.zeros(0, dtype=np.int32)),
        up=up,
        facing="-y" if up == "+z" else "+z",
        shapes=shapes,
    )


def _read_gltf(path: Path):
    from dataclasses import replace

    from facerig.io.gltf import conversion_matrix, read_gltf
    from facerig.mesh import FaceMesh
    from facerig.references.rig_import import face_node, gltf_skin, rig_shapes

    asset = read_gltf(path)  # read once: the skin and the rest of the file come from it
    rig = gltf_skin(asset, path)
    doc = asset.document
    extras = doc.asset.extras if isinstance(doc.asset.extras, dict) else {}
    up = extras.get("up_axis_source") if extras.get("up_axis_source") in ("+y", "+z") else "+y"
    mpu = extras.get("meters_per_unit_source")
    mpu = float(mpu) if isinstance(mpu, (int, float)) and mpu > 0 else 1.0
    lin = conversion_matrix(up, mpu)[:3, :3]
    back = np.linalg.inv(lin)  # glTF's frame -> the rig's
    node = face_node(doc)
    gmesh = doc.meshes[node.mesh]
    first = gmesh.primitives[0].attributes
    n = len(rig["vertices"])
    uv = normals = None
    if first.TEXCOORD_0 is not None and len(gmesh.primitives) >= 1:
        t = asset.accessor(first.TEXCOORD_0).astype(np.float64)
        uv = np.column_stack([t[:, 0], 1.0 - t[:, 1]]) if len(t) == n else None
    if first.NORMAL is not None:
        nn = asset.accessor(first.NORMAL).astype(np.float64)
        normals = nn @ (back * mpu).T if len(nn) == n else None
    parts = (gmesh.extras or {}).get("parts") if isinstance(gmesh.extras, dict) else None
    part_names = tuple(parts) if parts and len(parts) == len(gmesh.primitives) else rig["part_names"]
    distinct = len(part_names) > 1 and len(set(part_names)) == len(part_names)
    mesh = FaceMesh(
        rig["vertices"] @ back.T,
        rig["triangles"],
        part_of_triangle=rig["part_of_triangle"] if distinct else None,
        part_names=part_names if distinct else ("mesh",),
        uv=uv,
        normals=normals,
        up_axis=up[1].upper(),
        meters_per_unit=mpu,
        source=str(path),
    )
    rig = rig | {"joint_positions": np.asarray(rig["joint_positions"]) @ back.T}
    shapes = rig_shapes(rig, path)
    if shapes is not None:
        shapes = replace(shapes, deltas=shapes.deltas.astype(np.float64) @ back.T, method="")
    others = [str(n.name or f"node {i}") for i, n in enumerate(doc.nodes) if n.mesh is not None and n is not node]
    return _result(rig, mesh, up, str(extras.get("reference", "")), shapes), others


def _read_usd(path: Path):
    from facerig.references.rig_import import open_usd_stage

    return usd_rig(open_usd_stage(path), path)


def usd_rig(stage, path: Path):
    """:func:`read_rig_and_others` of a UsdSkel stage already open (``path`` is its file), for a
    caller that reads more of it (the review page: its animation)."""
    load_pxr()
    from pxr import UsdGeom

    from facerig.mesh import FaceMesh
    from facerig.references.rig_import import rig_shapes, usd_skin

    rig = usd_skin(stage, path)
    up = "+z" if str(UsdGeom.GetStageUpAxis(stage)) == "Z" else "+y"
    mpu = float(UsdGeom.GetStageMetersPerUnit(stage)) if stage.HasAuthoredMetadata("metersPerUnit") else None
    geom = UsdGeom.Mesh(stage.GetPrimAtPath(rig["prim_path"]))
    n = len(rig["vertices"])
    normals = geom.GetNormalsAttr().Get()
    normals = np.asarray(normals, dtype=np.float64) if normals is not None and len(normals) == n else None
    st = UsdGeom.PrimvarsAPI(geom).GetPrimvar("st")
    uv = np.asarray(st.Get(), dtype=np.float64) if st and st.Get() is not None and len(st.Get()) == n else None
    parts, part_of = _usd_parts(geom, len(rig["triangles"]))
    mesh = FaceMesh(
        rig["vertices"],
        rig["triangles"],
        part_of_triangle=part_of,
        part_names=parts,
        uv=uv,
        normals=normals,
        up_axis=up[1].upper(),
        meters_per_unit=mpu,
        source=str(path),
    )
    reference = str((stage.GetRootLayer().customLayerData or {}).get("reference", ""))
    face = str(rig["prim_path"])
    others = [str(p.GetPath()) for p in stage.Traverse() if p.IsA(UsdGeom.Mesh) and str(p.GetPath()) != face]
    return _result(rig, mesh, up, reference, rig_shapes(rig, path)), others


def _usd_parts(geom, n_triangles: int):
    """Part names and the part of each triangle from the mesh's ``part`` GeomSubsets (facerig
    writes triangles only, so face indices are triangle indices)."""
    from pxr import UsdGeom

    subsets = UsdGeom.Subset.GetGeomSubsets(geom, UsdGeom.Tokens.face, "part")
    counts = geom.GetFaceVertexCountsAttr().Get()
    if not subsets or counts is None or len(counts) != n_triangles or any(c != 3 for c in counts):
        return ("mesh",), None
    part_of = np.full(n_triangles, -1, dtype=np.int32)
    for k, subset in enumerate(subsets):
        part_of[np.asarray(subset.GetIndicesAttr().Get(), dtype=np.int64)] = k
    if (part_of < 0).any():
        return ("mesh",), None
    return tuple(s.GetPrim().GetName() for s in subsets), part_of
