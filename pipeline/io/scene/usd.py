"""OpenUSD (``.usd``, ``.usda``, ``.usdc``, ``.usdz``) into a :class:`~facerig.io.scene.Scene`.

The stage is composed (references, payloads, the selected variants) and its Xformable prims of
``default`` or ``render`` purpose become the nodes (``proxy`` and ``guide`` geometry is left
out: it doubles the render geometry), its Mesh prims the meshes (polygons fanned into
triangles; texture coordinates ``primvars:st``, normals and ``displayColor``, per point or per
face corner, a vertex per distinct corner), their bound UsdPreviewSurface materials the
materials, the textures' files the images. Values are read at the earliest time code.

The scene's native document is the input file itself: a USD output copies the input's root
layer and adds the rig to it (see :mod:`facerig.plugins.usd`).
"""

from __future__ import annotations

import contextlib
import logging
import os
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from facerig.errors import InputError
from facerig.io.scene import Geometry, Image, Material, Node, Primitive, Scene, SceneMesh, TextureRef
from facerig.io.usd import load_pxr

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class UsdSource:
    """The native document of a USD scene: the file, and where its prims are."""

    path: Path


def _reason(exc: Exception) -> str:
    """What USD's error says, in a few words (its C++ names left out)."""
    try:
        text = str(exc)
    except Exception:  # USD quotes the bad bytes of a damaged file, which may not decode
        return ""
    m = re.search(r":(\d+):(\d+): parse error", text)
    if m:
        return f" (a syntax error at line {m.group(1)}, column {m.group(2)})"
    m = re.search(r"crate file version mismatch -- file is ([0-9.]+)", text)
    if m:
        return f" (a binary USD file of version {m.group(1)}, newer than this usd-core reads)"
    return ""


@contextlib.contextmanager
def _usd_stderr_to_log():
    """While inside, what USD's C++ code writes to the process's stderr (file descriptor 2:
    a damaged crate file makes it print memory-mapping failures and boost.python messages)
    goes to the debug log instead of the user's terminal."""
    import sys
    import tempfile

    try:
        sys.stderr.flush()
        saved = os.dup(2)
    except OSError:  # no file descriptor 2 to redirect
        yield
        return
    with tempfile.TemporaryFile() as capture:
        os.dup2(capture.fileno(), 2)
        try:
            yield
        finally:
            os.dup2(saved, 2)
            os.close(saved)
            capture.seek(0)
            text = capture.read().decode("utf-8", "replace").strip()
            if text:
                log.debug("USD said: %s", " | ".join(text.splitlines()[:20]))


def open_stage(path: Path):
    """The composed stage of ``path``; a file USD cannot read is an :class:`InputError` that
    says so in a line (USD's own diagnostic is kept for ``--debug``)."""
    load_pxr()
    from pxr import Sdf, Usd, UsdUtils

    delegate = UsdUtils.CoalescingDiagnosticDelegate()
    layer = Sdf.Layer.Find(str(path))
    if layer is not None:
        layer.Reload(force=True)
    try:
        stage = Usd.Stage.Open(str(path), Usd.Stage.LoadAll)
    except Exception as exc:
        raise InputError(f"cannot read the USD file: it is damaged or not USD{_reason(exc)}", path) from None
    finally:
        delegate.TakeUncoalescedDiagnostics()
    if stage is None:
        raise InputError("cannot read the USD file: it is damaged or not USD", path)
    return stage


def _matrix(m) -> np.ndarray:
    """A Gf matrix (row vectors) as a column-vector numpy matrix."""
    return np.asarray(m, dtype=np.float64).T


def _flattened(primvar, time):
    value = primvar.ComputeFlattened(time)
    return None if value is None else np.asarray(value, dtype=np.float64)


def _corner_values(primvar, n_points: int, face_vertex_indices: np.ndarray, time, where: str, path: Path):
    """A primvar as one value per face corner (None when absent or of another interpolation)."""
    from pxr import UsdGeom

    if not primvar or not primvar.HasValue():
        return None
    values = _flattened(primvar, time)
    if values is None:
        return None
    interp = primvar.GetInterpolation()
    values = values.reshape(len(values), -1)
    if interp in (UsdGeom.Tokens.vertex, UsdGeom.Tokens.varying):
        if len(values) != n_points:
            raise InputError(f"{where}: {primvar.GetName()} has {len(values)} values for {n_points} points", path)
        return values[face_vertex_indices]
    if interp == UsdGeom.Tokens.faceVarying:
        if len(values) != len(face_vertex_indices):
            raise InputError(
                f"{where}: {primvar.GetName()} has {len(values)} face-varying values for "
                f"{len(face_vertex_indices)} face corners",
                path,
            )
        return values
    if interp == UsdGeom.Tokens.constant and len(values) >= 1:
        return np.repeat(values[:1], len(face_vertex_indices), axis=0)
    return None


def _mesh(prim, time, path: Path, notes: list) -> tuple[Geometry, np.ndarray] | None:
    """The geometry and triangles of a Mesh prim (None without points or faces)."""
    from pxr import UsdGeom

    from facerig.io.usd import fan_triangles

    where = str(prim.GetPath())
    mesh = UsdGeom.Mesh(prim)
    pts = mesh.GetPointsAttr().Get(time)
    counts = mesh.GetFaceVertexCountsAttr().Get(time)
    indices = mesh.GetFaceVertexIndicesAttr().Get(time)
    if pts is None or counts is None or indices is None or len(counts) == 0:
        return None
    points = np.asarray(pts, dtype=np.float64).reshape(-1, 3)
    if not np.all(np.isfinite(points)):
        raise InputError(f"{where} has NaN or infinite point coordinates", path)
    fvi = np.asarray(indices, dtype=np.int64)
    fvc = np.asarray(counts, dtype=np.int64)
    bad = fvi[(fvi < 0) | (fvi >= len(points))]
    if len(bad):
        raise InputError(f"{where}: a face refers to point {int(bad[0])}, but it has {len(points)} points", path)
    left = mesh.GetOrientationAttr().Get() == UsdGeom.Tokens.leftHanded
    try:
        corners = fan_triangles(fvc, np.arange(len(fvi)), left_handed=left)  # triangle corners
    except ValueError:
        raise InputError(f"{where} has malformed faceVertexCounts (a face of fewer than 3 points, or counts "
                         "that do not add up to the indices)", path) from None  # fmt: skip
    pv = UsdGeom.PrimvarsAPI(prim)
    st = _corner_values(pv.GetPrimvar("st"), len(points), fvi, time, where, path)
    colour = _corner_values(pv.GetPrimvar("displayColor"), len(points), fvi, time, where, path)
    normals = None
    na = mesh.GetNormalsAttr()
    if na and na.HasValue():
        nv = np.asarray(na.Get(time), dtype=np.float64).reshape(-1, 3)
        interp = mesh.GetNormalsInterpolation()
        if interp in (UsdGeom.Tokens.vertex, UsdGeom.Tokens.varying) and len(nv) == len(points):
            normals = nv[fvi]
        elif interp == UsdGeom.Tokens.faceVarying and len(nv) == len(fvi):
            normals = nv
    # one vertex per distinct (point, st, normal, colour) corner
    columns = [fvi[:, None].astype(np.float64)]
    for a in (st, normals, colour):
        if a is not None:
            columns.append(a)
    key = np.hstack(columns)
    # np.unique sorts by point first: without a split the vertices are the points, in order
    _, first, inverse = np.unique(key, axis=0, return_index=True, return_inverse=True)
    vertex_of_corner = inverse.ravel()
    point_of_vertex = fvi[first]
    split = len(first) != len(points) or not np.array_equal(point_of_vertex, np.arange(len(points)))
    pick = first
    geom = Geometry(
        points[point_of_vertex],
        None if normals is None else normals[pick],
        () if st is None else (st[pick, :2],),
        None if colour is None else np.column_stack([colour[pick, :3], np.ones(len(pick))]),
        point_of_vertex=point_of_vertex if split else None,
        n_points=len(points),
    )
    if split and st is not None:
        notes.append(f"{where}: face-varying primvars: vertices split per face corner in glTF outputs")
    return geom, vertex_of_corner[corners]


def _texture(shader_input, images: list[Image], path: Path) -> TextureRef | None:
    """The image of a UsdUVTexture connected to a UsdPreviewSurface input, if any."""
    from pxr import Sdf, UsdShade

    if not shader_input or not shader_input.HasConnectedSource():
        return None
    source = shader_input.GetConnectedSource()[0]
    shader = UsdShade.Shader(source.GetPrim())
    if shader.GetIdAttr().Get() != "UsdUVTexture":
        return None
    file_input = shader.GetInput("file")
    value = file_input.Get() if file_input else None
    if not isinstance(value, Sdf.AssetPath) or not value.resolvedPath:
        return None
    target = Path(value.resolvedPath)
    for i, im in enumerate(images):
        if im.path == target:
            return TextureRef(i)
    try:
        from pxr import Ar

        data = bytes(Ar.GetResolver().OpenAsset(Ar.ResolvedPath(value.resolvedPath)).GetBuffer())
    except Exception:
        return None
    from facerig.io.scene.gltf import _sniff

    images.append(Image(Path(value.path).stem, data, _sniff(data), target if target.is_file() else None))
    return TextureRef(len(images) - 1)


def _material(material, images: list[Image], path: Path) -> Material:
    """A UsdPreviewSurface material as the model's (other shaders: its name only)."""
    from pxr import UsdShade

    name = material.GetPrim().GetName()
    surface = material.ComputeSurfaceSource()[0]
    shader = UsdShade.Shader(surface.GetPrim()) if surface else None
    if not shader or shader.GetIdAttr().Get() != "UsdPreviewSurface":
        return Material(name, metallic=0.0)

    def value(input_name, default):
        i = shader.GetInput(input_name)
        v = i.Get() if i else None
        return default if v is None else v

    diffuse = tuple(float(x) for x in value("diffuseColor", (0.18, 0.18, 0.18)))
    opacity = float(value("opacity", 1.0))
    return Material(
        name,
        base_color=(*diffuse, opacity),
        metallic=float(value("metallic", 0.0)),
        roughness=float(value("roughness", 0.5)),
        emissive=tuple(float(x) for x in value("emissiveColor", (0.0, 0.0, 0.0))),
        base_color_texture=_texture(shader.GetInput("diffuseColor"), images, path),
        normal_texture=_texture(shader.GetInput("normal"), images, path),
        alpha_mode="BLEND" if opacity < 1.0 else "OPAQUE",
    )


def _primitives(prim, triangles: np.ndarray, counts: np.ndarray, materials: dict, images, path) -> list[Primitive]:
    """One primitive per bound material: the mesh's own, or its ``materialBind`` subsets'."""
    from pxr import UsdGeom, UsdShade

    def bound(p):
        m = UsdShade.MaterialBindingAPI(p).ComputeBoundMaterial()[0]
        if not m:
            return None
        key = str(m.GetPath())
        if key not in materials:
            materials[key] = (len(materials), _material(m, images, path))
        return materials[key][0]

    tri_face = np.repeat(np.arange(len(counts)), np.maximum(np.asarray(counts) - 2, 0))
    subsets = UsdGeom.Subset.GetGeomSubsets(UsdGeom.Imageable(prim), UsdGeom.Tokens.face, "materialBind")
    out, covered = [], np.zeros(len(counts), bool)
    for sub in subsets:
        faces = np.asarray(sub.GetIndicesAttr().Get() or [], dtype=np.int64)
        faces = faces[(faces >= 0) & (faces < len(counts))]
        covered[faces] = True
        sel = np.isin(tri_face, faces)
        if sel.any():
            out.append(Primitive(0, triangles[sel], bound(sub.GetPrim()), name=sub.GetPrim().GetName()))
    rest = ~covered[tri_face]
    if rest.any():
        out.append(Primitive(0, triangles[rest], bound(prim), name=prim.GetName()))
    return out


def read_usd_scene(path: str | Path) -> Scene:
    """Read a USD file as a :class:`Scene` (see the module's docstring).

    Raises
    ------
    InputError
        A file USD cannot open, or whose values cannot be read (a damaged binary file).
    """
    load_pxr()
    from pxr import Tf, UsdUtils

    path = Path(path)
    with _usd_stderr_to_log():
        stage = open_stage(path)
        delegate = UsdUtils.CoalescingDiagnosticDelegate()
        try:
            return _read_stage(stage, path)
        except (Tf.ErrorException, TypeError, RuntimeError) as exc:  # a value a damaged file cannot give
            raise InputError(f"the USD file is damaged: a value in it cannot be read{_reason(exc)}", path) from None
        finally:
            delegate.TakeUncoalescedDiagnostics()


def _read_stage(stage, path: Path) -> Scene:
    from pxr import Usd, UsdGeom

    time = Usd.TimeCode.EarliestTime()
    cache = UsdGeom.XformCache(time)
    nodes: list[Node] = []
    meshes: list[SceneMesh] = []
    materials: dict = {}
    images: list[Image] = []
    notes: list[str] = []
    index_of: dict = {}
    world_of: list[np.ndarray] = []
    for prim in stage.Traverse(Usd.TraverseInstanceProxies(Usd.PrimDefaultPredicate)):
        if not prim.IsA(UsdGeom.Xformable):
            continue
        purpose = UsdGeom.Imageable(prim).ComputePurpose()
        if purpose in (UsdGeom.Tokens.proxy, UsdGeom.Tokens.guide):
            continue
        parent = prim.GetParent()
        while parent and parent.GetPath() not in index_of and not parent.IsPseudoRoot():
            parent = parent.GetParent()
        p = index_of.get(parent.GetPath(), -1) if parent else -1
        world = _matrix(cache.GetLocalToWorldTransform(prim))
        local = world if p < 0 else np.linalg.solve(world_of[p], world)
        mesh_index = None
        if prim.IsA(UsdGeom.Mesh):
            read = _mesh(prim, time, path, notes)
            if read is not None:
                geom, tris = read
                counts = np.asarray(UsdGeom.Mesh(prim).GetFaceVertexCountsAttr().Get(time))
                prims = _primitives(prim, tris, counts, materials, images, path)
                meshes.append(SceneMesh(prim.GetName(), (geom,), tuple(prims)))
                mesh_index = len(meshes) - 1
        index_of[prim.GetPath()] = len(nodes)
        world_of.append(world)
        nodes.append(Node(prim.GetName(), p, local, mesh_index, key=str(prim.GetPath())))
    up = str(UsdGeom.GetStageUpAxis(stage))
    mpu = float(UsdGeom.GetStageMetersPerUnit(stage)) if stage.HasAuthoredMetadata("metersPerUnit") else None
    variants = [
        f"{p.GetPath()}:{name}"
        for p in stage.Traverse()
        for name in p.GetVariantSets().GetNames()
        if len(p.GetVariantSets().GetVariantSet(name).GetVariantNames()) > 1
    ]
    if variants:
        notes.append(f"variant sets {', '.join(variants)}: kept in USD outputs, their selection only in glTF outputs")
    ordered = [m for _, m in sorted(materials.values(), key=lambda x: x[0])]
    return Scene(
        tuple(nodes),
        tuple(meshes),
        tuple(ordered),
        tuple(images),
        "usd",
        path,
        up_axis=up if up in ("Y", "Z") else None,
        meters_per_unit=mpu,
        native=UsdSource(path),
        notes=tuple(notes),
    )
