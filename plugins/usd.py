"""OpenUSD exporter: the asset with its face skinned through UsdSkel, as ``.usda``, ``.usdc`` or
``.usdz``.

* **From a USD input** the output is a *copy of the input's root layer* with the rig authored
  into it: every prim, property, material, binding, variant set, composition arc
  (sublayers, references, payloads) and piece of metadata is kept as the input has it; asset
  paths (textures, referenced files) are re-anchored to the output's folder, so the copy finds
  what the input found (a ``.usdz`` output packages them). The top prim above the face becomes
  a ``SkelRoot`` (its type changes, nothing else; a face mesh at the top of the stage is moved
  under a new ``SkelRoot`` named ``<name>_Rig``, and the report says so).
* **From any other input** a stage is made from the scene (:mod:`facerig.io.scene`): a
  ``SkelRoot`` default prim ``/<Name>`` holding an ``Xform`` per node (a node with one mesh and no
  children is the ``Mesh`` itself), a ``Mesh`` per mesh with a ``GeomSubset`` per material
  (family ``materialBind``; per part, family ``part``, when there are no materials), normals,
  ``primvars:st`` and ``primvars:displayColor``, and a ``UsdPreviewSurface`` material per
  material under ``/<Name>/Looks`` whose textures are the input's image files, referenced
  (images embedded in a glTF input are written beside the output, ``<output stem>.<image>``, or
  into the ``.usdz`` package). ``upAxis`` and ``metersPerUnit`` are the input's (glTF: Y and
  metres; OBJ, PLY, STL, OFF: the rig's up axis, and centimetres unless said otherwise, see
  :mod:`facerig.outputs.export`).

What is added in both cases::

    <SkelRoot>/Skeleton            Skeleton: joints "root", "root/nose_tip", ...; bindTransforms
                                   and restTransforms in the skeleton's space
    <SkelRoot>/Skeleton/Animation  SkelAnimation (only with an animation: joint tracks and/or
                                   blendShapes / blendShapeWeights)
    every face Mesh                SkelBindingAPI: skel:skeleton, primvars:skel:jointIndices and
                                   jointWeights (vertex, elementSize K), geomBindTransform (the
                                   mesh's world transform, in the skeleton's space)
    every rigidly bound Mesh       the same, with constant interpolation: joint "root", weight 1
    <face Mesh>/<shape>            BlendShape per expression shape (offsets of the moved points,
                                   pointIndices, inbetweens:inbetween<k> with their weights),
                                   bound by skel:blendShapes / blendShapeTargets

so UsdSkel puts every vertex where it was. Joints are written parents first (UsdSkel requires
it); the joint indices are remapped when the rig's own order differs. A rig written without
an asset is the stage ``/Face`` (SkelRoot) with ``/Face/Skeleton`` and ``/Face/Mesh``.
"""

from __future__ import annotations

import os
import re
import tempfile
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from facerig.errors import InputError
from facerig.hookspecs import Exporter, hookimpl
from facerig.io.atomic import atomic_write
from facerig.io.usd import load_pxr
from facerig.method.orient import rows_times

if TYPE_CHECKING:
    from facerig.io.scene import Asset
    from facerig.skinning.animation import ShapeAnimation
    from facerig.skinning.skeleton import JointAnimation, Skeleton

#: Time codes per second of an exported animation (when the stage does not say).
TIME_CODES_PER_SECOND = 24.0


def _identifier(name: str, fallback: str) -> str:
    load_pxr()
    from pxr import Tf

    ident = Tf.MakeValidIdentifier(str(name)) if name else fallback
    return ident or fallback


def joint_tokens(sk: Skeleton) -> list[str]:
    """UsdSkel joint paths of a skeleton, with each name made a valid path element."""
    from facerig.skinning.skeleton import Skeleton

    names = [_identifier(n, f"joint{j}") for j, n in enumerate(sk.names)]
    seen: dict = {}
    for j, n in enumerate(names):  # distinct names among siblings
        key = (sk.parents[j], n)
        if key in seen:
            names[j] = f"{n}_{j}"
        seen[key] = j
    return list(Skeleton(tuple(names), sk.parents, sk.positions).paths)


def _gf(m: np.ndarray):
    from pxr import Gf

    return Gf.Matrix4d(*np.asarray(m, dtype=np.float64).T.ravel())  # USD's row-vector convention


def _world(stage, path: str) -> np.ndarray:
    from pxr import Usd, UsdGeom

    cache = UsdGeom.XformCache(Usd.TimeCode.EarliestTime())
    return np.asarray(cache.GetLocalToWorldTransform(stage.GetPrimAtPath(path)), dtype=np.float64).T


# -- the stage: a copy of the input's, or one made from the scene -------------------------------
def _absolute(source_layer, asset_path: str) -> str:
    """An asset path of ``source_layer`` anchored: an absolute file (or package) path."""
    if not asset_path or os.path.isabs(asset_path) or re.match(r"^[A-Za-z][A-Za-z0-9+.-]*:", asset_path):
        return asset_path
    return source_layer.ComputeAbsolutePath(asset_path)


def _relative(folder: Path, asset_path: str) -> str:
    """An absolute file path as a path relative to ``folder`` (``./`` or ``../``: anchored to
    the layer, not a search path); others unchanged."""
    if not asset_path or not os.path.isabs(asset_path) or "[" in asset_path:
        return asset_path
    rel = os.path.relpath(asset_path, folder).replace(os.sep, "/")
    return rel if rel.startswith("../") else f"./{rel}"


def _native_stage(source):
    """A stage on an anonymous copy of the input's root layer, asset paths made absolute."""
    from pxr import Sdf, Usd, UsdUtils

    src = Sdf.Layer.FindOrOpen(str(source.path))
    layer = Sdf.Layer.CreateAnonymous(".usda")
    layer.TransferContent(src)
    UsdUtils.ModifyAssetPaths(layer, lambda p: _absolute(src, p))
    return Usd.Stage.Open(layer, Usd.Stage.LoadAll)


def _made_stage(asset: Asset, result, meters_per_unit, name: str, image_paths: dict):
    """A stage made from the scene; ``image_paths`` gives each image's file (absolute)."""
    from pxr import Kind, Usd, UsdGeom, UsdSkel

    from facerig.outputs.export import resolve_meters_per_unit

    scene = asset.scene
    stage = Usd.Stage.CreateInMemory()
    up = scene.up_axis or {"+y": "Y", "+z": "Z"}.get(result.file_up)
    if up not in ("Y", "Z"):
        raise InputError(f"USD stages are Y-up or Z-up; this rig's up axis is {result.file_up}")
    UsdGeom.SetStageUpAxis(stage, up)
    UsdGeom.SetStageMetersPerUnit(stage, resolve_meters_per_unit(result, meters_per_unit))
    root = UsdSkel.Root.Define(stage, f"/{_identifier(name, 'Face')}")
    stage.SetDefaultPrim(root.GetPrim())
    Usd.ModelAPI(root.GetPrim()).SetKind(Kind.Tokens.component)
    materials = _materials(stage, root.GetPath(), scene, image_paths)
    paths: dict[int, str] = {}
    children: dict[int, int] = {}
    for node in scene.nodes:
        if node.parent >= 0:
            children[node.parent] = children.get(node.parent, 0) + 1
    taken: dict[str, set] = {}
    for i, node in enumerate(scene.nodes):
        parent = str(root.GetPath()) if node.parent < 0 else paths[node.parent]
        prim_name = _unique(taken.setdefault(parent, {"Skeleton", "Looks"}), _identifier(node.name, f"node{i}"))
        path = f"{parent}/{prim_name}"
        mesh = scene.meshes[node.mesh] if node.mesh is not None else None
        single = mesh is not None and len(mesh.geometries) == 1 and not children.get(i) and mesh.n_triangles
        if single:
            prim = UsdGeom.Mesh.Define(stage, path)
            _write_mesh(prim, mesh, 0, materials)
        else:
            prim = UsdGeom.Xform.Define(stage, path)
            if mesh is not None:
                names = taken.setdefault(path, set())
                for g in range(len(mesh.geometries)):
                    label = mesh.name if len(mesh.geometries) == 1 else f"{mesh.name}_{g}"
                    sub = UsdGeom.Mesh.Define(stage, f"{path}/{_unique(names, _identifier(label, f'mesh{g}'))}")
                    _write_mesh(sub, mesh, g, materials)
        if not np.allclose(node.matrix, np.eye(4), atol=1e-12):
            UsdGeom.Xformable(prim).AddTransformOp().Set(_gf(node.matrix))
        paths[i] = path
    return stage, paths, root.GetPath()


def _unique(taken: set, name: str) -> str:
    out, k = name, 1
    while out in taken:
        out = f"{name}_{k}"
        k += 1
    taken.add(out)
    return out


def _write_mesh(prim, mesh, g: int, materials: dict) -> None:
    from pxr import Sdf, UsdGeom, UsdShade, Vt

    geom = mesh.geometries[g]
    prims = [p for p in mesh.primitives if p.geometry == g and len(p.triangles)]
    tris = np.concatenate([p.triangles for p in prims]) if prims else np.zeros((0, 3), np.int64)
    pts = geom.positions.astype(np.float32)
    prim.CreatePointsAttr(Vt.Vec3fArray.FromNumpy(pts))
    prim.CreateFaceVertexCountsAttr(Vt.IntArray.FromNumpy(np.full(len(tris), 3, dtype=np.int32)))
    prim.CreateFaceVertexIndicesAttr(Vt.IntArray.FromNumpy(tris.astype(np.int32).ravel()))
    prim.CreateExtentAttr(Vt.Vec3fArray.FromNumpy(np.stack([pts.min(0), pts.max(0)])))
    prim.CreateSubdivisionSchemeAttr(UsdGeom.Tokens.none)
    if geom.normals is not None:
        prim.CreateNormalsAttr(Vt.Vec3fArray.FromNumpy(geom.normals.astype(np.float32)))
        prim.SetNormalsInterpolation(UsdGeom.Tokens.vertex)
    api = UsdGeom.PrimvarsAPI(prim)
    for s, uv in enumerate(geom.uvs):
        name = "st" if s == 0 else f"st{s}"
        pv = api.CreatePrimvar(name, Sdf.ValueTypeNames.TexCoord2fArray, UsdGeom.Tokens.vertex)
        pv.Set(Vt.Vec2fArray.FromNumpy(uv.astype(np.float32)))
    if geom.colors is not None:
        pv = api.CreatePrimvar("displayColor", Sdf.ValueTypeNames.Color3fArray, UsdGeom.Tokens.vertex)
        pv.Set(Vt.Vec3fArray.FromNumpy(geom.colors[:, :3].astype(np.float32)))
        if not np.allclose(geom.colors[:, 3], 1.0):
            pv = api.CreatePrimvar("displayOpacity", Sdf.ValueTypeNames.FloatArray, UsdGeom.Tokens.vertex)
            pv.Set(Vt.FloatArray.FromNumpy(geom.colors[:, 3].astype(np.float32)))
    with_material = any(p.material is not None for p in prims)
    if len(prims) == 1:
        if prims[0].material is not None:
            UsdShade.MaterialBindingAPI.Apply(prim.GetPrim()).Bind(materials[prims[0].material])
        return
    start = 0
    family = "materialBind" if with_material else "part"
    names: set = set()
    for k, p in enumerate(prims):
        faces = np.arange(start, start + len(p.triangles), dtype=np.int32)
        start += len(p.triangles)
        sub = UsdGeom.Subset.CreateGeomSubset(
            prim,
            _unique(names, _identifier(p.name, f"part{k}")),
            UsdGeom.Tokens.face,
            Vt.IntArray.FromNumpy(faces),
            family,
            UsdGeom.Tokens.partition if family == "part" else UsdGeom.Tokens.nonOverlapping,
        )
        if p.material is not None:
            UsdShade.MaterialBindingAPI.Apply(sub.GetPrim()).Bind(materials[p.material])
    if with_material:
        UsdShade.MaterialBindingAPI.Apply(prim.GetPrim())


def _materials(stage, root_path, scene, image_paths: dict) -> dict:
    """A UsdPreviewSurface material per scene material, under ``<root>/Looks``."""
    from pxr import Gf, Sdf, UsdGeom, UsdShade

    if not scene.materials:
        return {}
    looks = UsdGeom.Scope.Define(stage, root_path.AppendChild("Looks")).GetPath()
    out, taken = {}, set()
    for i, m in enumerate(scene.materials):
        mat = UsdShade.Material.Define(stage, looks.AppendChild(_unique(taken, _identifier(m.name, f"material{i}"))))
        shader = UsdShade.Shader.Define(stage, mat.GetPath().AppendChild("PreviewSurface"))
        shader.CreateIdAttr("UsdPreviewSurface")
        surface = shader.CreateOutput("surface", Sdf.ValueTypeNames.Token)
        mat.CreateSurfaceOutput().ConnectToSource(surface)
        shader.CreateInput("diffuseColor", Sdf.ValueTypeNames.Color3f).Set(Gf.Vec3f(*m.base_color[:3]))
        shader.CreateInput("metallic", Sdf.ValueTypeNames.Float).Set(float(m.metallic))
        shader.CreateInput("roughness", Sdf.ValueTypeNames.Float).Set(float(m.roughness))
        if m.base_color[3] < 1.0:
            shader.CreateInput("opacity", Sdf.ValueTypeNames.Float).Set(float(m.base_color[3]))
        if any(m.emissive):
            shader.CreateInput("emissiveColor", Sdf.ValueTypeNames.Color3f).Set(Gf.Vec3f(*m.emissive))
        reader = None
        for key, input_name, kind, channel in (
            ("base_color", "diffuseColor", Sdf.ValueTypeNames.Color3f, "rgb"),
            ("normal", "normal", Sdf.ValueTypeNames.Normal3f, "rgb"),
            ("emissive", "emissiveColor", Sdf.ValueTypeNames.Color3f, "rgb"),
        ):
            ref = getattr(m, f"{key}_texture")
            if ref is None or ref.image not in image_paths:
                continue
            if reader is None:
                reader = UsdShade.Shader.Define(stage, mat.GetPath().AppendChild("stReader"))
                reader.CreateIdAttr("UsdPrimvarReader_float2")
                reader.CreateInput("varname", Sdf.ValueTypeNames.String).Set("st")
                reader_out = reader.CreateOutput("result", Sdf.ValueTypeNames.Float2)
            tex = UsdShade.Shader.Define(stage, mat.GetPath().AppendChild(f"{key}Texture"))
            tex.CreateIdAttr("UsdUVTexture")
            tex.CreateInput("file", Sdf.ValueTypeNames.Asset).Set(Sdf.AssetPath(str(image_paths[ref.image])))
            tex.CreateInput("st", Sdf.ValueTypeNames.Float2).ConnectToSource(reader_out)
            if key == "normal":
                tex.CreateInput("scale", Sdf.ValueTypeNames.Float4).Set(Gf.Vec4f(2, 2, 2, 1))
                tex.CreateInput("bias", Sdf.ValueTypeNames.Float4).Set(Gf.Vec4f(-1, -1, -1, 0))
            output = tex.CreateOutput(channel, Sdf.ValueTypeNames.Float3)
            shader.CreateInput(input_name, kind).ConnectToSource(output)
        out[i] = mat
    return out


# -- the rig added to the stage -----------------------------------------------------------------
def _skel_root(stage, prim_paths: list[str], notes: list[str], name: str) -> str:
    """The SkelRoot above the face meshes: the top prim they are under, made a SkelRoot (a
    face mesh at the top is moved under a new one first)."""
    from pxr import Sdf

    tops = {Sdf.Path(p).GetPrefixes()[0] for p in prim_paths}
    layer = stage.GetRootLayer()
    if any(str(t) in prim_paths for t in tops) or len(tops) > 1:
        new = Sdf.Path(f"/{_identifier(name, 'Face')}_Rig")
        Sdf.CreatePrimInLayer(layer, new)
        spec = layer.GetPrimAtPath(new)
        spec.specifier, spec.typeName = Sdf.SpecifierDef, "SkelRoot"
        edit = Sdf.BatchNamespaceEdit()
        for t in sorted(tops):
            if layer.GetPrimAtPath(t) is None:
                raise ValueError(
                    f"the face mesh {t} is not defined in the input's root layer: cannot put it under a SkelRoot"
                )
            edit.Add(t, new.AppendChild(t.name))
        if not layer.Apply(edit):
            raise ValueError("could not move the face meshes under a SkelRoot")
        if layer.defaultPrim in {t.name for t in tops}:
            layer.defaultPrim = new.name
        moved = ", ".join(map(str, sorted(tops)))
        notes.append(f"moved {moved} under the new SkelRoot {new} (UsdSkel needs one above a skinned mesh)")
        return str(new)
    (top,) = tops
    prim = stage.GetPrimAtPath(top)
    if prim.GetTypeName() != "SkelRoot":
        prim.SetTypeName("SkelRoot")
    return str(top)


def _author_rig(
    stage, root_path: str, asset: Asset, mesh_paths: dict, result, *, max_influences, animation, shape_animation=None
):
    from pxr import UsdSkel, Vt

    from facerig.skinning.skeleton import Skeleton, export_influences, translation_matrices

    sk = Skeleton.of(result)
    order = np.asarray(sk.order)  # file joint f is rig joint order[f]
    file_of_rig = np.empty_like(order)
    file_of_rig[order] = np.arange(len(order))
    tokens = joint_tokens(sk)
    s_world = _world(stage, root_path)  # the skeleton's space is its SkelRoot's
    s_inv = np.linalg.inv(s_world)
    q = sk.positions @ s_inv[:3, :3].T + s_inv[:3, 3]  # joint positions in the skeleton's space
    bind = translation_matrices(q)
    rest = bind.copy()
    for j, p in enumerate(sk.parents):
        if p >= 0:
            rest[j] = translation_matrices((q[j] - q[p])[None])[0]
    root = stage.GetPrimAtPath(root_path)
    skel_name = "Skeleton" if not root.GetChild("Skeleton") else "FaceSkeleton"
    skel = UsdSkel.Skeleton.Define(stage, root.GetPath().AppendChild(skel_name))
    skel.CreateJointsAttr(Vt.TokenArray([tokens[j] for j in order]))
    skel.CreateJointNamesAttr(Vt.TokenArray([sk.names[j] for j in order]))
    skel.CreateBindTransformsAttr(Vt.Matrix4dArray.FromNumpy(np.ascontiguousarray(np.swapaxes(bind[order], 1, 2))))
    skel.CreateRestTransformsAttr(Vt.Matrix4dArray.FromNumpy(np.ascontiguousarray(np.swapaxes(rest[order], 1, 2))))
    idx, w = export_influences(result, max_influences)
    root_file = int(file_of_rig[0])
    shape_tokens: list[str] = []
    for i in sorted(asset.roles):
        role = asset.roles[i]
        if role == "static" or i not in mesh_paths:
            continue
        for g, path in mesh_paths[i]:
            prim = stage.GetPrimAtPath(path)
            binding = UsdSkel.BindingAPI.Apply(prim)
            binding.CreateSkeletonRel().SetTargets([skel.GetPath()])
            binding.CreateGeomBindTransformAttr(_gf(s_inv @ _world(stage, path)))
            geom = asset.scene.meshes[asset.scene.nodes[i].mesh].geometries[g]
            if role == "face" and (i, g) in asset.face_vertices:
                a, z = asset.face_vertices[(i, g)]
                gi, gw = _per_point(geom, idx[a:z], w[a:z])
                k = gi.shape[1]
                binding.CreateJointIndicesPrimvar(False, k).Set(
                    Vt.IntArray.FromNumpy(file_of_rig[gi].astype(np.int32).ravel())
                )
                binding.CreateJointWeightsPrimvar(False, k).Set(Vt.FloatArray.FromNumpy(gw.ravel()))
                shapes = getattr(result, "shapes", None)
                if shapes is not None and len(shapes):
                    local = np.linalg.inv(_world(stage, path)[:3, :3])
                    inbetweens = [[(wt, _points(geom, d[a:z], local)) for wt, d in shapes.of(n)] for n in shapes.names]
                    deltas = _point_deltas(geom, shapes, a, z, local)
                    tokens_here = add_blend_shapes(stage, prim, shapes.names, deltas, inbetweens)
                    shape_tokens = shape_tokens or tokens_here
            else:  # rigid: the whole mesh follows the root joint
                binding.CreateJointIndicesPrimvar(True, 1).Set(Vt.IntArray([root_file]))
                binding.CreateJointWeightsPrimvar(True, 1).Set(Vt.FloatArray([1.0]))
    if animation is not None or shape_animation is not None:
        if shape_animation is not None:
            shape_animation.check(getattr(result, "shapes", None))
        _author_animation(stage, skel, sk, animation, tokens, s_world, shape_animation, shape_tokens)
    return skel


def add_blend_shapes(stage, mesh_prim, names, deltas, inbetweens=None) -> list[str]:
    """One ``UsdSkel.BlendShape`` per shape under ``mesh_prim`` (``deltas``: each shape's (points, 3), in
    the mesh's own frame), offsets of the moved points only (with ``pointIndices``), bound
    through ``skel:blendShapes`` and ``skel:blendShapeTargets``; ``inbetweens`` (per shape, a
    list of ``(weight, (points, 3) deltas)``) become the shape's ``inbetween<k>``. Returns the
    shapes' tokens."""
    load_pxr()
    from pxr import UsdSkel, Vt

    if not len(names):
        return []
    inbetweens = inbetweens or [[] for _ in names]
    binding = UsdSkel.BindingAPI.Apply(mesh_prim)
    tokens, paths, used = [], [], {c.GetName() for c in mesh_prim.GetChildren()}
    for name, d, steps in zip(names, deltas, inbetweens):
        token = _identifier(name, "shape")
        while token in used:
            token += "_"
        used.add(token)
        shape = UsdSkel.BlendShape.Define(stage, mesh_prim.GetPath().AppendChild(token))
        moving = np.any(d != 0, axis=1)
        for _, step in steps:
            moving |= np.any(step != 0, axis=1)
        moved = np.flatnonzero(moving).astype(np.int32)
        if not len(moved):
            moved = np.zeros(1, np.int32)
        shape.CreateOffsetsAttr(Vt.Vec3fArray.FromNumpy(np.ascontiguousarray(d[moved], dtype=np.float32)))
        shape.CreatePointIndicesAttr(Vt.IntArray.FromNumpy(moved))
        for k, (weight, step) in enumerate(steps):
            inbetween = shape.CreateInbetween(f"inbetween{k}")
            inbetween.SetWeight(float(weight))
            inbetween.SetOffsets(Vt.Vec3fArray.FromNumpy(np.ascontiguousarray(step[moved], dtype=np.float32)))
        tokens.append(token)
        paths.append(shape.GetPath())
    binding.CreateBlendShapesAttr(Vt.TokenArray(tokens))
    binding.CreateBlendShapeTargetsRel().SetTargets(paths)
    return tokens


def _point_deltas(geom, shapes, a: int, z: int, local: np.ndarray):
    """The shapes' (points, 3) deltas of the rig vertices ``a:z`` on one mesh's points, in its
    own frame (``local``: the linear map from the rig's frame), one shape at a time (a
    generator: a scan's float64 deltas of every shape at once would be gigabytes)."""
    for s in range(len(shapes)):
        yield _points(geom, shapes.deltas[s, a:z], local)


def _points(geom, deltas: np.ndarray, local: np.ndarray) -> np.ndarray:
    """``(..., points, 3)``: per-vertex ``deltas`` (``(..., V, 3)``) on one mesh's points, in its
    own frame (``local``: the linear map from the rig's frame)."""
    d = rows_times(deltas, local.T)  # in blocks of rows: no BLAS threads for three columns
    if geom.point_of_vertex is None:
        return d
    out = np.zeros(d.shape[:-2] + (geom.n_points, 3))
    out[..., geom.point_of_vertex, :] = d
    return out


def _per_point(geom, idx: np.ndarray, w: np.ndarray):
    """Influences per mesh point: a USD mesh split per face corner gets each point's from one
    of its vertices (they share the point's position, hence its weights); a point no face uses
    follows the root joint."""
    if geom.point_of_vertex is None:
        return idx, w
    n = geom.n_points
    pi = np.zeros((n, idx.shape[1]), idx.dtype)
    pw = np.zeros((n, w.shape[1]), w.dtype)
    pw[:, 0] = 1.0
    pi[geom.point_of_vertex] = idx
    pw[geom.point_of_vertex] = w
    return pi, pw


def _author_animation(stage, skel, sk, animation, tokens, s_world, shape_animation=None, shape_tokens=()):
    """A ``SkelAnimation`` under the skeleton, bound as its animation source: joint tracks
    (``animation``, in the rig's frame, turned into the skeleton's) and/or blend shape weights
    (``shape_animation``, on the shapes ``shape_tokens``), a time sample per frame."""
    from pxr import Usd, UsdSkel, Vt

    anim = UsdSkel.Animation.Define(stage, skel.GetPath().AppendChild("Animation"))
    tcps = stage.GetTimeCodesPerSecond() if stage.HasAuthoredMetadata("timeCodesPerSecond") else TIME_CODES_PER_SECOND
    codes = []
    if animation is not None:
        codes.extend(_joint_tracks(anim, sk, animation, tokens, s_world, tcps))
    else:
        anim.CreateJointsAttr(Vt.TokenArray([]))
    if shape_animation is not None:
        anim.CreateBlendShapesAttr(Vt.TokenArray(list(shape_tokens)))
        bw = anim.CreateBlendShapeWeightsAttr()
        times = shape_animation.times * tcps
        for f, code in enumerate(times):
            bw.Set(Vt.FloatArray.FromNumpy(shape_animation.weights[f].astype(np.float32)), Usd.TimeCode(float(code)))
        codes.extend(times)
    UsdSkel.BindingAPI.Apply(skel.GetPrim()).CreateAnimationSourceRel().SetTargets([anim.GetPath()])
    stage.SetTimeCodesPerSecond(tcps)
    lo, hi = float(min(codes)), float(max(codes))
    if stage.HasAuthoredTimeCodeRange():
        lo, hi = min(lo, stage.GetStartTimeCode()), max(hi, stage.GetEndTimeCode())
    stage.SetStartTimeCode(lo)
    stage.SetEndTimeCode(hi)


def _joint_tracks(anim, sk, animation, tokens, s_world, tcps) -> np.ndarray:
    """The joint tracks of ``animation`` on ``anim``; returns their time codes."""
    from pxr import Usd, Vt

    from facerig.skinning.skeleton import decompose_trs

    animation.check(sk)
    anim.CreateJointsAttr(Vt.TokenArray([tokens[sk.names.index(n)] for n in animation.joint_names]))
    local = animation.local_matrices()
    lin = np.eye(4)
    lin[:3, :3] = s_world[:3, :3]
    s_inv, lin_inv = np.linalg.inv(s_world), np.linalg.inv(lin)
    for a, n in enumerate(animation.joint_names):  # the rig's frame to the skeleton's
        left = s_inv if sk.parents[sk.names.index(n)] < 0 else lin_inv
        local[:, a] = left @ local[:, a] @ lin
    t, r, s = decompose_trs(local)
    tr, ro, sc = anim.CreateTranslationsAttr(), anim.CreateRotationsAttr(), anim.CreateScalesAttr()
    codes = animation.times * tcps
    for f, code in enumerate(codes):
        time = Usd.TimeCode(float(code))
        tr.Set(Vt.Vec3fArray.FromNumpy(t[f].astype(np.float32)), time)
        ro.Set(Vt.QuatfArray.FromNumpy(r[f].astype(np.float32)), time)
        sc.Set(Vt.Vec3hArray.FromNumpy(s[f].astype(np.float16)), time)
    return codes


def _native_mesh_paths(stage, asset: Asset, notes: list[str]) -> dict:
    """``{node: [(geometry, prim path)]}`` of the meshes to bind in a copy of a USD input."""
    out = {}
    for i, role in asset.roles.items():
        if role == "static":
            continue
        key = asset.scene.nodes[i].key
        prim = stage.GetPrimAtPath(key)
        if not prim or prim.IsInstanceProxy():
            if role == "face":
                raise ValueError(f"the face mesh {key} is inside an instance: make it not instanceable to rig it")
            notes.append(f"{key} is inside an instance: kept static")
            continue
        out[i] = [(0, key)]
    return out


def build_stage(
    result,
    *,
    asset: Asset | None = None,
    max_influences: int | None = None,
    animation: JointAnimation | None = None,
    meters_per_unit: float | None = None,
    name: str | None = None,
    image_paths: dict | None = None,
    notes: list | None = None,
    shape_animation: ShapeAnimation | None = None,
):
    """An in-memory :class:`pxr.Usd.Stage` of the asset (or of the rig's mesh alone) with the
    rig added (see the module's docstring). ``image_paths`` gives the file of each embedded
    image of a made stage; ``notes`` collects what the report should say."""
    load_pxr()
    from pxr import Sdf

    from facerig.io.scene import scene_of_mesh

    notes = [] if notes is None else notes
    asset = asset or scene_of_mesh(result.mesh, "Mesh")
    scene = asset.scene
    name = name or "Face"
    if scene.format == "usd" and scene.native is not None:
        stage = _native_stage(scene.native)
        paths = _native_mesh_paths(stage, asset, notes)
        faces = [p for i, v in paths.items() if asset.roles[i] == "face" for _, p in v]
        root = _skel_root(stage, faces, notes, name)
        if not root_is_prefix(root, faces):  # the face meshes moved under a new SkelRoot
            moved = {str(t) for t in {Sdf.Path(p).GetPrefixes()[0] for p in faces}}
            paths = {
                i: [(g, _moved(p, root) if str(Sdf.Path(p).GetPrefixes()[0]) in moved else p) for g, p in v]
                for i, v in paths.items()
            }
        for i, v in list(paths.items()):  # a rigid part outside the SkelRoot cannot be bound
            if asset.roles[i] == "rigid" and not root_is_prefix(root, [p for _, p in v]):
                notes.append(f"{asset.scene.nodes[i].key} is outside the SkelRoot {root}: kept static")
                del paths[i]
        _typed_ancestors(stage, root, [p for v in paths.values() for _, p in v], notes)
    else:
        images = {i: p for i, p in (image_paths or {}).items()}
        for i, im in enumerate(scene.images):
            if i not in images and im.path is not None:
                images[i] = im.path
        stage, node_paths, root_path = _made_stage(asset, result, meters_per_unit, name, images)
        root = str(root_path)
        paths = {}
        for i in asset.roles:
            mesh = scene.meshes[scene.nodes[i].mesh]
            base = node_paths[i]
            prim = stage.GetPrimAtPath(base)
            if prim.GetTypeName() == "Mesh":
                paths[i] = [(0, base)]
            else:
                meshes = [c for c in prim.GetChildren() if c.GetTypeName() == "Mesh"]
                paths[i] = [(g, str(meshes[g].GetPath())) for g in range(len(mesh.geometries))]
    stage.GetRootLayer().customLayerData = {
        **dict(stage.GetRootLayer().customLayerData or {}),
        "generator": "facerig USD exporter",
        "reference": str(result.reference_name),
    }
    _author_rig(
        stage,
        root,
        asset,
        paths,
        result,
        max_influences=max_influences,
        animation=animation,
        shape_animation=shape_animation,
    )
    return stage


def _typed_ancestors(stage, root: str, mesh_paths: list[str], notes: list[str]) -> None:
    """Give a type to every prim of no type between the SkelRoot and a mesh it binds: UsdSkel
    finds no skinned mesh below a prim that is not imageable, so a face under a typeless
    ``def "Head"`` (what ``UsdGeom.Mesh.Define("/Root/Head/face")`` leaves) was written bound and
    was skinned by nothing. ``Scope`` is the imageable type that, like no type, holds no
    transform."""
    for path in _ancestors_of(mesh_paths):
        prim = stage.GetPrimAtPath(path)
        if root_is_prefix(root, [path]) and path != root and prim and not prim.GetTypeName():
            prim.SetTypeName("Scope")
            notes.append(_made_scope(path))


def _ancestors_of(mesh_paths: list[str]) -> list[str]:
    """Every prim path above one of ``mesh_paths``, sorted (the meshes themselves left out)."""
    from pxr import Sdf

    return sorted({str(a) for p in mesh_paths for a in Sdf.Path(p).GetPrefixes()[:-1]})


def _made_scope(path: str) -> str:
    """What the report says of a prim of no type given the type ``Scope``."""
    return f"{path} (a prim of no type) is made a Scope: UsdSkel skins no mesh below one"


def root_is_prefix(root: str, paths) -> bool:
    return all(p == root or p.startswith(root + "/") for p in paths)


def _moved(path: str, root: str) -> str:
    return f"{root}{path}"


def changes(asset: Asset | None, path) -> list[str]:
    """What a USD output must change in a USD input's structure (for the report)."""
    if asset is None or asset.scene.format != "usd":
        return []
    nodes = asset.scene.nodes
    faces = [nodes[i].key for i in asset.nodes_with("face")]
    tops = sorted({"/" + p.strip("/").split("/")[0] for p in faces})
    if len(tops) > 1 or any(t in faces for t in tops):
        root = f"/{_identifier('Face', 'Face')}_Rig"
        out = [f"moved {', '.join(tops)} under the new SkelRoot {root} (UsdSkel needs one above a skinned mesh)"]
    else:
        root = tops[0]
        out = [f"{root} is made a SkelRoot (UsdSkel needs one above a skinned mesh)"]
    bound = list(faces)
    for i in asset.nodes_with("rigid"):
        key = nodes[i].key
        if not root_is_prefix(root, [key]) and not any(key.startswith(t + "/") or key == t for t in tops):
            out.append(f"{key} is outside the SkelRoot {root}: kept static, not bound to the root joint")
        else:
            bound.append(key)
    return out + [_made_scope(p) for p in _typeless(asset, root, bound)]


def _typeless(asset: Asset, root: str, mesh_paths: list[str]) -> list[str]:
    """The prims of no type above ``mesh_paths`` and below ``root`` in the input (a top prim
    moved under a new SkelRoot counts as below it): :func:`_typed_ancestors` gives them one."""
    load_pxr()
    from pxr import Usd

    stage = Usd.Stage.Open(str(asset.scene.native.path), Usd.Stage.LoadNone)
    return [
        a
        for a in _ancestors_of(mesh_paths)
        if a != root
        and (root_is_prefix(root, [a]) or not root_is_prefix(root, mesh_paths))
        and (prim := stage.GetPrimAtPath(a))
        and not prim.GetTypeName()
    ]


def losses(asset: Asset | None, path) -> list[str]:
    """What a USD output of ``asset`` cannot carry (for the report)."""
    if asset is None or asset.scene.format == "usd":
        return []
    return [n for n in asset.scene.notes if "kept in glTF outputs only" in n or "not carried" in n]


class UsdExporter:
    """Writes ``.usda`` (text), ``.usdc`` (crate) or ``.usdz`` (a package of one crate layer and
    the files it uses)."""

    name = "usd"
    suffixes = (".usda", ".usdc", ".usdz")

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
        load_pxr()
        from pxr import UsdUtils

        path = Path(path)
        suffix = path.suffix.lower()
        folder = Path(os.path.abspath(path)).parent
        sidecars = {}
        if asset is not None and asset.scene.format != "usd":
            stem = re.sub(r"[^A-Za-z0-9_.-]", "_", path.stem) or "face"
            for i, im in enumerate(asset.scene.images):
                if im.path is None or suffix == ".usdz":
                    label = re.sub(r"[^A-Za-z0-9_.-]", "_", im.name) or f"image{i}"
                    sidecars[i] = (folder / f"{stem}.{label}{im.suffix}", im.data)
        delegate = UsdUtils.CoalescingDiagnosticDelegate()
        try:
            stage = build_stage(
                result,
                asset=asset,
                max_influences=max_influences,
                animation=animation,
                meters_per_unit=meters_per_unit,
                name=name,
                image_paths={i: p for i, (p, _) in sidecars.items()},
                shape_animation=shape_animation,
            )
        finally:
            delegate.TakeUncoalescedDiagnostics()
        layer = stage.GetRootLayer()
        written = [path]

        if suffix == ".usdz":
            stem = re.sub(r"[^A-Za-z0-9_.-]", "_", path.stem) or "face"
            extra = (sidecars,) if sidecars else ()
            atomic_write(path, lambda tmp: _write_usdz(layer, tmp, stem, *extra))
            return written
        for p, data in sidecars.values():
            atomic_write(p, lambda tmp, data=data: tmp.write_bytes(data))
            written.append(p)
        atomic_write(path, lambda tmp: _export(layer, tmp, folder))
        return written


def _export(layer, tmp: Path, folder: Path) -> None:
    """Write ``layer`` to ``tmp`` (format by suffix) with its asset paths relative to ``folder``."""
    from pxr import Sdf, UsdUtils

    out = Sdf.Layer.CreateAnonymous(tmp.suffix)
    out.TransferContent(layer)
    UsdUtils.ModifyAssetPaths(out, lambda p: _relative(folder, p))
    if not out.Export(str(tmp)):
        raise OSError(f"USD could not write {tmp}")


def _write_usdz(layer, tmp: Path, stem: str, sidecars: dict | None = None) -> None:
    from pxr import Sdf, UsdUtils

    with tempfile.TemporaryDirectory(prefix="facerig-usdz-") as d:
        inner = Path(d) / f"{stem}.usdc"
        moved = {}
        for p, data in (sidecars or {}).values():
            target = Path(d) / p.name
            target.write_bytes(data)
            moved[str(p)] = str(target)
        out = Sdf.Layer.CreateAnonymous(".usdc")
        out.TransferContent(layer)
        UsdUtils.ModifyAssetPaths(out, lambda a: _relative(Path(d), moved.get(a, a)))
        if not out.Export(str(inner)):
            raise OSError(f"USD could not write {inner}")
        tmp.unlink(missing_ok=True)
        if not UsdUtils.CreateNewUsdzPackage(Sdf.AssetPath(str(inner)), str(tmp)):
            raise OSError(f"USD could not package {tmp}")
    _fix_zip_times(tmp)


#: The DOS date and time every entry of a written package gets (1980-01-01 00:00, the zip
#: format's epoch), so that the same rig gives the same bytes.
_ZIP_DATE, _ZIP_TIME = 0x0021, 0x0000


def _fix_zip_times(path: Path) -> None:
    """Set the modification time of every entry of the zip file ``path`` to the zip epoch (a
    package's bytes then depend on its content only); sizes and offsets do not change."""
    import struct

    data = bytearray(path.read_bytes())
    end = data.rfind(b"PK\x05\x06")
    if end < 0:
        raise OSError(f"{path} is not a zip package")
    count, _, offset = struct.unpack_from("<HII", data, end + 10)
    at = offset
    for _ in range(count):
        if data[at : at + 4] != b"PK\x01\x02":
            raise OSError(f"{path}: unexpected zip central directory")
        struct.pack_into("<HH", data, at + 12, _ZIP_TIME, _ZIP_DATE)
        name_len, extra_len, comment_len = struct.unpack_from("<HHH", data, at + 28)
        (local,) = struct.unpack_from("<I", data, at + 42)
        if data[local : local + 4] != b"PK\x03\x04":
            raise OSError(f"{path}: unexpected zip entry")
        struct.pack_into("<HH", data, local + 10, _ZIP_TIME, _ZIP_DATE)
        at += 46 + name_len + extra_len + comment_len
    path.write_bytes(bytes(data))


@hookimpl
def facerig_exporters() -> list[Exporter]:
    return [UsdExporter()]
