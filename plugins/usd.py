"""OpenUSD exporter: a UsdSkel skinned face as ``.usda``, ``.usdc`` or ``.usdz``.

Layout of the written stage (the SkelRoot is the default prim)::

    /<Name>                      SkelRoot
    /<Name>/Skeleton             Skeleton: joints "root", "root/nose_tip", ...;
                                 bindTransforms (world), restTransforms (local)
    /<Name>/Skeleton/Animation   SkelAnimation (only with an animation)
    /<Name>/Mesh                 Mesh + SkelBindingAPI: skel:skeleton,
                                 primvars:skel:jointIndices / jointWeights (vertex, elementSize K),
                                 primvars:skel:geomBindTransform (identity),
                                 skel:blendShapes / skel:blendShapeTargets (with shapes)
    /<Name>/Mesh/<shape>         BlendShape: offsets of the moved points, pointIndices,
                                 inbetweens:inbetween<k> (the shape's inbetweens, with weights)

The rig's coordinates and units are kept and declared: ``upAxis`` from the rig's up axis
(+y -> "Y", +z -> "Z") and ``metersPerUnit`` from the mesh (centimetres when unknown, see
:mod:`facerig.outputs.export`). Per-vertex normals and texture coordinates (``primvars:st``) are
kept. A mesh of several parts stays one Mesh prim (the rig's vertex order is kept, so every
per-vertex array maps 1:1) with one ``GeomSubset`` per part in the family ``part``
(familyType ``partition``, element type ``face``). Joints are written parents first (UsdSkel
requires it); the joint indices are remapped when the rig's own order differs.
"""

from __future__ import annotations

import re
import tempfile
from pathlib import Path

import numpy as np

from facerig.errors import InputError
from facerig.hookspecs import Exporter, hookimpl
from facerig.io.atomic import atomic_write
from facerig.skinning.animation import ShapeAnimation
from facerig.skinning.skeleton import (
    JointAnimation,
    Skeleton,
    bind_matrices,
    export_influences,
    rest_matrices,
    to_row_vector,
)

#: Time codes per second of an exported animation.
TIME_CODES_PER_SECOND = 24.0


def _identifier(name: str, fallback: str) -> str:
    from pxr import Tf

    ident = Tf.MakeValidIdentifier(str(name)) if name else fallback
    return ident or fallback


def joint_tokens(sk: Skeleton) -> list[str]:
    """UsdSkel joint paths of a skeleton, with each name made a valid path element."""
    names = [_identifier(n, f"joint{j}") for j, n in enumerate(sk.names)]
    seen: dict = {}
    for j, n in enumerate(names):  # distinct names among siblings
        key = (sk.parents[j], n)
        if key in seen:
            names[j] = f"{n}_{j}"
        seen[key] = j
    return list(Skeleton(tuple(names), sk.parents, sk.positions).paths)


def build_stage(
    result,
    *,
    max_influences: int | None = None,
    animation: JointAnimation | None = None,
    meters_per_unit: float | None = None,
    name: str | None = None,
    shape_animation: ShapeAnimation | None = None,
):
    """An in-memory :class:`pxr.Usd.Stage` holding the skinned rig."""
    from pxr import Gf, Kind, Sdf, Usd, UsdGeom, UsdSkel, Vt

    from facerig.outputs.export import resolve_meters_per_unit

    mesh = result.mesh
    sk = Skeleton.of(result)
    order = np.asarray(sk.order)  # file joint f is rig joint order[f]
    file_of_rig = np.empty_like(order)
    file_of_rig[order] = np.arange(len(order))
    tokens = [joint_tokens(sk)[j] for j in order]

    stage = Usd.Stage.CreateInMemory()
    up = {"+y": UsdGeom.Tokens.y, "+z": UsdGeom.Tokens.z}.get(result.file_up)
    if up is None:
        raise InputError(f"USD stages are Y-up or Z-up; this rig's up axis is {result.file_up}")
    UsdGeom.SetStageUpAxis(stage, up)
    UsdGeom.SetStageMetersPerUnit(stage, resolve_meters_per_unit(result, meters_per_unit))
    stage.GetRootLayer().customLayerData = {
        "generator": "facerig USD exporter",
        "reference": str(result.reference_name),
    }

    root_name = _identifier(name or "Face", "Face")
    root = UsdSkel.Root.Define(stage, f"/{root_name}")
    stage.SetDefaultPrim(root.GetPrim())
    Usd.ModelAPI(root.GetPrim()).SetKind(Kind.Tokens.component)

    skel = UsdSkel.Skeleton.Define(stage, root.GetPath().AppendChild("Skeleton"))
    skel.CreateJointsAttr(Vt.TokenArray(tokens))
    skel.CreateJointNamesAttr(Vt.TokenArray([sk.names[j] for j in order]))
    skel.CreateBindTransformsAttr(Vt.Matrix4dArray.FromNumpy(to_row_vector(bind_matrices(sk)[order])))
    skel.CreateRestTransformsAttr(Vt.Matrix4dArray.FromNumpy(to_row_vector(rest_matrices(sk)[order])))

    geom = UsdGeom.Mesh.Define(stage, root.GetPath().AppendChild("Mesh"))
    pts = mesh.vertices.astype(np.float32)
    geom.CreatePointsAttr(Vt.Vec3fArray.FromNumpy(pts))
    geom.CreateFaceVertexCountsAttr(Vt.IntArray.FromNumpy(np.full(mesh.n_triangles, 3, dtype=np.int32)))
    geom.CreateFaceVertexIndicesAttr(Vt.IntArray.FromNumpy(mesh.triangles.astype(np.int32).ravel()))
    geom.CreateExtentAttr(Vt.Vec3fArray.FromNumpy(np.stack([pts.min(0), pts.max(0)])))
    geom.CreateSubdivisionSchemeAttr(UsdGeom.Tokens.none)
    nrm = mesh.vertex_normals
    geom.CreateNormalsAttr(Vt.Vec3fArray.FromNumpy(nrm.astype(np.float32)))
    geom.SetNormalsInterpolation(UsdGeom.Tokens.vertex)
    if mesh.uv is not None:
        st = UsdGeom.PrimvarsAPI(geom).CreatePrimvar("st", Sdf.ValueTypeNames.TexCoord2fArray, UsdGeom.Tokens.vertex)
        st.Set(Vt.Vec2fArray.FromNumpy(mesh.uv.astype(np.float32)))
    if mesh.part_of_triangle is not None and len(mesh.part_names) > 1:
        for p, part in enumerate(mesh.part_names):
            faces = np.flatnonzero(mesh.part_of_triangle == p).astype(np.int32)
            if len(faces):
                UsdGeom.Subset.CreateGeomSubset(
                    geom,
                    _identifier(part, f"part{p}"),
                    UsdGeom.Tokens.face,
                    Vt.IntArray.FromNumpy(faces),
                    "part",
                    UsdGeom.Tokens.partition,
                )

    idx, w = export_influences(result, max_influences)
    binding = UsdSkel.BindingAPI.Apply(geom.GetPrim())
    binding.CreateSkeletonRel().SetTargets([skel.GetPath()])
    k = idx.shape[1]
    binding.CreateJointIndicesPrimvar(False, k).Set(Vt.IntArray.FromNumpy(file_of_rig[idx].astype(np.int32).ravel()))
    binding.CreateJointWeightsPrimvar(False, k).Set(Vt.FloatArray.FromNumpy(w.ravel()))
    binding.CreateGeomBindTransformAttr(Gf.Matrix4d(1.0))
    shape_tokens = add_blend_shapes(stage, geom.GetPrim(), getattr(result, "shapes", None))

    if animation is not None or shape_animation is not None:
        _add_animation(stage, skel, sk, animation, shape_animation, shape_tokens, result)
    return stage


def _add_animation(stage, skel, sk: Skeleton, animation, shape_animation, shape_tokens, result) -> None:
    """A ``SkelAnimation`` under the skeleton, bound as its animation source: joint tracks
    and/or blend shape weights, one time sample per frame (time code = seconds x 24)."""
    from pxr import Usd, UsdSkel, Vt

    anim = UsdSkel.Animation.Define(stage, skel.GetPath().AppendChild("Animation"))
    all_tokens = joint_tokens(sk)
    times = []
    if animation is not None:
        animation.check(sk)
        anim.CreateJointsAttr(Vt.TokenArray([all_tokens[sk.names.index(n)] for n in animation.joint_names]))
        tr, ro, sc = anim.CreateTranslationsAttr(), anim.CreateRotationsAttr(), anim.CreateScalesAttr()
        codes = animation.times * TIME_CODES_PER_SECOND
        for f, code in enumerate(codes):
            time = Usd.TimeCode(float(code))
            tr.Set(Vt.Vec3fArray.FromNumpy(animation.translations[f].astype(np.float32)), time)
            ro.Set(Vt.QuatfArray.FromNumpy(animation.rotations[f].astype(np.float32)), time)
            sc.Set(Vt.Vec3hArray.FromNumpy(animation.scales[f].astype(np.float16)), time)
        times.extend(codes)
    else:
        anim.CreateJointsAttr(Vt.TokenArray([]))
    if shape_animation is not None:
        shape_animation.check(getattr(result, "shapes", None))
        anim.CreateBlendShapesAttr(Vt.TokenArray(shape_tokens))
        bw = anim.CreateBlendShapeWeightsAttr()
        codes = shape_animation.times * TIME_CODES_PER_SECOND
        for f, code in enumerate(codes):
            bw.Set(Vt.FloatArray.FromNumpy(shape_animation.weights[f].astype(np.float32)), Usd.TimeCode(float(code)))
        times.extend(codes)
    UsdSkel.BindingAPI.Apply(skel.GetPrim()).CreateAnimationSourceRel().SetTargets([anim.GetPath()])
    stage.SetTimeCodesPerSecond(TIME_CODES_PER_SECOND)
    stage.SetStartTimeCode(float(min(times)))
    stage.SetEndTimeCode(float(max(times)))


def add_blend_shapes(stage, mesh_prim, shapes) -> list[str]:
    """One ``UsdSkel.BlendShape`` per shape of ``shapes`` (:class:`~facerig.method.shapes.
    ExpressionShapes` or ``None``) under ``mesh_prim``, offsets of the moved points only (with
    ``pointIndices``), bound through ``skel:blendShapes`` and ``skel:blendShapeTargets``;
    returns the shapes' tokens."""
    from pxr import UsdSkel, Vt

    if shapes is None or not len(shapes):
        return []
    binding = UsdSkel.BindingAPI.Apply(mesh_prim)
    tokens, paths, used = [], [], set()
    for name, deltas in zip(shapes.names, shapes.deltas):
        token = _identifier(name, "shape")
        while token in used:
            token += "_"
        used.add(token)
        shape = UsdSkel.BlendShape.Define(stage, mesh_prim.GetPath().AppendChild(token))
        steps = shapes.of(name)
        moving = np.any(deltas != 0, axis=1)
        for _, d in steps:
            moving |= np.any(d != 0, axis=1)
        moved = np.flatnonzero(moving).astype(np.int32)
        if not len(moved):
            moved = np.zeros(1, np.int32)
        shape.CreateOffsetsAttr(Vt.Vec3fArray.FromNumpy(np.ascontiguousarray(deltas[moved], dtype=np.float32)))
        shape.CreatePointIndicesAttr(Vt.IntArray.FromNumpy(moved))
        for k, (weight, d) in enumerate(steps):
            inbetween = shape.CreateInbetween(f"inbetween{k}")
            inbetween.SetWeight(float(weight))
            inbetween.SetOffsets(Vt.Vec3fArray.FromNumpy(np.ascontiguousarray(d[moved], dtype=np.float32)))
        tokens.append(token)
        paths.append(shape.GetPath())
    binding.CreateBlendShapesAttr(Vt.TokenArray(tokens))
    binding.CreateBlendShapeTargetsRel().SetTargets(paths)
    return tokens


class UsdExporter:
    """Writes ``.usda`` (text), ``.usdc`` (crate) or ``.usdz`` (a package of one crate layer)."""

    name = "usd"
    suffixes = (".usda", ".usdc", ".usdz")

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
        stage = build_stage(
            result,
            max_influences=max_influences,
            animation=animation,
            meters_per_unit=meters_per_unit,
            name=name,
            shape_animation=shape_animation,
        )
        layer = stage.GetRootLayer()
        suffix = path.suffix.lower()

        def write(tmp: Path) -> None:
            if suffix == ".usdz":
                _write_usdz(layer, tmp, re.sub(r"[^A-Za-z0-9_.-]", "_", path.stem) or "face")
            elif not layer.Export(str(tmp)):
                raise OSError(f"USD could not write {path}")

        atomic_write(path, write)
        return [path]


def _write_usdz(layer, tmp: Path, stem: str) -> None:
    from pxr import Sdf, UsdUtils

    with tempfile.TemporaryDirectory(prefix="facerig-usdz-") as d:
        inner = Path(d) / f"{stem}.usdc"
        if not layer.Export(str(inner)):
            raise OSError(f"USD could not write {inner}")
        tmp.unlink(missing_ok=True)
        if not UsdUtils.CreateNewUsdzPackage(Sdf.AssetPath(str(inner)), str(tmp)):
            raise OSError(f"USD could not package {tmp}")


@hookimpl
def facerig_exporters() -> list[Exporter]:
    return [UsdExporter()]
