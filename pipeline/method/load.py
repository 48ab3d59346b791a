"""Step 1 — load: read a face mesh file into a :class:`FaceMesh`.

Formats are one entry each in :data:`LOADERS` (suffix -> function). Multi-part files (eyes,
teeth, eyelashes as separate objects) stay multi-part: each object becomes a named part.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from facerig.errors import InputError
from facerig.io.usd import mesh_triangles
from facerig.mesh import FaceMesh


def _check(mesh: FaceMesh, path) -> FaceMesh:
    if mesh.n_triangles == 0:
        raise InputError("the mesh is empty (no triangles)", path)
    if not np.all(np.isfinite(mesh.vertices)):
        raise InputError("the mesh has non-finite vertex coordinates", path)
    if mesh.triangles.min() < 0 or mesh.triangles.max() >= mesh.n_vertices:
        raise InputError("a triangle refers to a vertex that does not exist", path)
    if mesh.diagonal <= 0:
        raise InputError("the mesh has no extent (all vertices coincide)", path)
    return mesh


def _concatenate(pieces, path, **kwargs) -> FaceMesh:
    """Join (name, vertices, triangles, uv, normals) pieces into one multi-part mesh."""
    pieces = [p for p in pieces if len(p[2])]
    if not pieces:
        raise InputError("the mesh is empty (no triangles)", path)
    verts, tris, part, uvs, normals, names = [], [], [], [], [], []
    offset = 0
    has_uv = all(p[3] is not None for p in pieces)
    has_n = all(p[4] is not None for p in pieces)
    seen: dict[str, int] = {}
    for i, (name, v, t, uv, n) in enumerate(pieces):
        base = name or f"part{i}"
        seen[base] = seen.get(base, 0) + 1
        names.append(base if seen[base] == 1 else f"{base}.{seen[base] - 1}")
        verts.append(np.asarray(v, dtype=np.float64))
        tris.append(np.asarray(t, dtype=np.int64) + offset)
        part.append(np.full(len(t), i, dtype=np.int32))
        if has_uv:
            uvs.append(np.asarray(uv, dtype=np.float64))
        if has_n:
            normals.append(np.asarray(n, dtype=np.float64))
        offset += len(v)
    return FaceMesh(
        np.concatenate(verts),
        np.concatenate(tris),
        part_of_triangle=np.concatenate(part) if len(pieces) > 1 else None,
        part_names=tuple(names) if len(pieces) > 1 else (names[0],),
        uv=np.concatenate(uvs) if has_uv else None,
        normals=np.concatenate(normals) if has_n else None,
        source=str(path),
        **kwargs,
    )


def _trimesh_piece(name, geom, transform=None):
    import trimesh

    if not isinstance(geom, trimesh.Trimesh):
        return None
    v = np.asarray(geom.vertices, dtype=np.float64)
    n = None
    if "vertex_normals" in geom._cache.cache:
        n = np.asarray(geom.vertex_normals, dtype=np.float64)
    if transform is not None and not np.allclose(transform, np.eye(4)):
        v = v @ transform[:3, :3].T + transform[:3, 3]
        if n is not None:
            n = n @ np.linalg.inv(transform[:3, :3])
            n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-30)
    uv = None
    visual = getattr(geom, "visual", None)
    if getattr(visual, "uv", None) is not None and len(visual.uv) == len(v):
        uv = np.asarray(visual.uv, dtype=np.float64)
    return (name, v, np.asarray(geom.faces), uv, n)


def load_trimesh_file(path: Path) -> FaceMesh:
    """OBJ, PLY, STL, OFF, glTF and GLB through trimesh (no processing: indices kept)."""
    import trimesh

    try:
        loaded = trimesh.load(str(path), process=False, maintain_order=True)
    except Exception as exc:
        raise InputError(f"cannot read the mesh ({exc.__class__.__name__}: {exc})", path) from None
    if isinstance(loaded, trimesh.Scene):
        pieces = []
        for node in loaded.graph.nodes_geometry:
            transform, geom_name = loaded.graph[node]
            piece = _trimesh_piece(node if node != geom_name else geom_name, loaded.geometry[geom_name], transform)
            if piece is not None:
                pieces.append(piece)
        return _concatenate(pieces, path)
    piece = _trimesh_piece(path.stem, loaded)
    if piece is None:
        raise InputError(f"the file holds no triangle mesh (found {type(loaded).__name__})", path)
    return _concatenate([piece], path)


def load_usd_file(path: Path) -> FaceMesh:
    """USD (usda/usdc/usdz) through usd-core: every Mesh prim, in world space, triangulated."""
    from pxr import Usd, UsdGeom

    try:
        stage = Usd.Stage.Open(str(path))
    except Exception as exc:
        raise InputError(f"cannot open the USD stage ({str(exc).splitlines()[0] if str(exc) else exc})", path) from None
    if stage is None:
        raise InputError("cannot open the USD stage", path)
    up = str(UsdGeom.GetStageUpAxis(stage))
    mpu = float(UsdGeom.GetStageMetersPerUnit(stage)) if stage.HasAuthoredMetadata("metersPerUnit") else None
    cache = UsdGeom.XformCache()
    pieces = [_usd_piece(prim, cache, path) for prim in stage.Traverse() if prim.IsA(UsdGeom.Mesh)]
    return _concatenate([p for p in pieces if p is not None], path, up_axis=up, meters_per_unit=mpu)


def _usd_piece(prim, cache, path: Path):
    """The (name, vertices, triangles, uv, normals) piece of a Mesh prim, in world space (None
    when it has no points or faces)."""
    from pxr import UsdGeom

    mesh = UsdGeom.Mesh(prim)
    pts = mesh.GetPointsAttr().Get()
    if pts is None:
        return None
    try:
        tris = mesh_triangles(mesh)
    except ValueError as exc:
        raise InputError(f"mesh {prim.GetPath()} has {exc}", path) from None
    if tris is None:
        return None
    m = np.asarray(cache.GetLocalToWorldTransform(prim), dtype=np.float64)  # row-vector convention
    v = np.asarray(pts, dtype=np.float64) @ m[:3, :3] + m[3, :3]
    uv = None
    st = UsdGeom.PrimvarsAPI(prim).GetPrimvar("st")
    if st and st.HasValue() and st.GetInterpolation() in (UsdGeom.Tokens.vertex, UsdGeom.Tokens.varying):
        vals = st.ComputeFlattened()
        if vals is not None and len(vals) == len(v):
            uv = np.asarray(vals, dtype=np.float64)
    normals = None
    na = mesh.GetNormalsAttr().Get()
    if (
        na is not None
        and len(na) == len(v)
        and mesh.GetNormalsInterpolation() in (UsdGeom.Tokens.vertex, UsdGeom.Tokens.varying)
    ):
        normals = np.asarray(na, dtype=np.float64) @ np.linalg.inv(m[:3, :3]).T
        normals /= np.maximum(np.linalg.norm(normals, axis=1, keepdims=True), 1e-30)
    return (prim.GetName(), v, tris, uv, normals)


#: File suffix -> loader. Adding a format is adding one entry.
LOADERS = {
    ".obj": load_trimesh_file,
    ".ply": load_trimesh_file,
    ".stl": load_trimesh_file,
    ".off": load_trimesh_file,
    ".glb": load_trimesh_file,
    ".gltf": load_trimesh_file,
    ".usd": load_usd_file,
    ".usda": load_usd_file,
    ".usdc": load_usd_file,
    ".usdz": load_usd_file,
}


def load_mesh(path: str | os.PathLike) -> FaceMesh:
    """Read a face mesh file.

    Parameters
    ----------
    path : str or PathLike
        An OBJ, PLY, STL, OFF, glTF/GLB or USD (usda/usdc/usdz) file.

    Returns
    -------
    FaceMesh
        Vertices and triangles in the file's own units and axes, with parts, UVs and normals
        when the file has them.

    Raises
    ------
    InputError
        When the file is missing, of an unknown type, unreadable, or holds no usable mesh.
    """
    from facerig.io.files import check_mesh_file

    path = check_mesh_file(path)
    return _check(LOADERS[path.suffix.lower()](path), path)
