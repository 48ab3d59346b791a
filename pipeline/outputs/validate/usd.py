"""Validating a UsdSkel asset: the ``pxr.UsdValidation`` validators, facerig's skin checks and a
skinning check of UsdSkel against facerig's own linear blend skinning under a random pose."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from facerig.io.usd import load_pxr
from facerig.outputs.validate import ValidationReport, check_influences
from facerig.skinning.skeleton import (
    Skeleton,
    decompose_trs,
    global_from_local,
    linear_blend_skinning,
    random_pose,
    trs_matrices,
)


def validate_usd(path: Path, tolerance: float = 1e-5, seed: int = 0) -> ValidationReport:
    """The report of a ``.usda``/``.usdc``/``.usdz`` file (see :mod:`facerig.outputs.validate`)."""
    load_pxr()
    from pxr import Sdf, Usd, UsdUtils

    rep = ValidationReport(str(path), "usd")
    delegate = UsdUtils.CoalescingDiagnosticDelegate()
    loaded = Sdf.Layer.Find(str(path))
    if loaded is not None:  # a layer this process already holds: read the file as it is now
        loaded.Reload(force=True)
    try:
        stage = Usd.Stage.Open(str(path))
    except Exception as exc:
        stage = None
        rep.errors.append(f"USD cannot open the file: {str(exc).strip().splitlines()[-1] if str(exc).strip() else exc}")
    if stage is not None:
        _usd_validation(stage, rep)
        rep.validators.append("facerig UsdSkel checks (weights, joint indices, skinning vs own LBS)")
        try:
            _usd_skin_checks(stage, rep, tolerance, seed)
        except Exception as exc:  # a malformed file can break reads in many ways
            rep.errors.append(f"skin check failed: {exc.__class__.__name__}: {exc}")
    for diag in delegate.TakeUncoalescedDiagnostics():
        text = " ".join(diag.commentary.split())
        rep.warnings.append(f"USD diagnostic: {text}")
    return rep


def _usd_validation(stage, rep: ValidationReport) -> None:
    """Run every validator registered with ``pxr.UsdValidation``."""
    from pxr import UsdValidation

    validators = UsdValidation.ValidationRegistry().GetOrLoadAllValidators()
    rep.validators.append(f"UsdValidation ({len(validators)} validators)")
    for err in UsdValidation.ValidationContext(validators).Validate(stage):
        kind = err.GetType()
        name = err.GetValidator().GetMetadata().name if err.GetValidator() else "?"
        text = f"{name}: {err.GetName()}: {err.GetMessage()}"
        if kind == UsdValidation.ValidationErrorType.Error:
            rep.errors.append(text)
        elif kind == UsdValidation.ValidationErrorType.Warn:
            rep.warnings.append(text)


def _usd_skin_checks(stage, rep: ValidationReport, tolerance: float, seed: int) -> None:
    from pxr import Usd, UsdSkel

    roots = [UsdSkel.Root(p) for p in stage.Traverse() if p.IsA(UsdSkel.Root)]
    if not roots:
        rep.errors.append("no SkelRoot prim")
        return
    rng = np.random.default_rng(seed)
    n_meshes = 0
    worst = 0.0
    for root in roots:
        cache = UsdSkel.Cache()
        cache.Populate(root, Usd.TraverseInstanceProxies())
        bindings = cache.ComputeSkelBindings(root, Usd.TraverseInstanceProxies())
        if not bindings:
            rep.errors.append(f"{root.GetPath()}: no mesh is bound to a skeleton")
        rep.errors.extend(_unskinned_bound_meshes(root, bindings))
        for binding in bindings:
            skin_mats = _author_validation_pose(stage, binding.GetSkeleton(), rep, rng)
            if skin_mats is None:
                continue
            for where, diff in _skinning_differences(stage, root, binding, skin_mats, rep):
                n_meshes += 1
                if diff is not None:
                    worst = max(worst, diff)
                    if diff > tolerance:
                        rep.errors.append(
                            f"{where}: UsdSkel skinning differs from linear blend skinning by "
                            f"{diff:.3g} of the bbox diagonal (tolerance {tolerance:g})"
                        )
            stage.GetSessionLayer().Clear()
    if n_meshes == 0:
        rep.errors.append("no skinned Mesh prim")
    rep.measures["skinned_meshes"] = n_meshes
    rep.measures["usdskel_vs_lbs_max_diff_over_diagonal"] = float(worst)


def _unskinned_bound_meshes(root, bindings) -> list[str]:
    """An error for each Mesh below ``root`` that has joint influences but that UsdSkel skins not
    (below a prim of no type, which UsdSkel does not look under, it stays in its rest pose)."""
    from pxr import Usd, UsdGeom, UsdSkel

    skinned = {t.GetPrim().GetPath() for b in bindings for t in b.GetSkinningTargets()}
    out = []
    for prim in Usd.PrimRange(root.GetPrim(), Usd.TraverseInstanceProxies()):
        if not prim.IsA(UsdGeom.Mesh) or prim.GetPath() in skinned:
            continue
        if not UsdSkel.BindingAPI(prim).GetJointIndicesPrimvar().HasAuthoredValue():
            continue
        typeless = [str(a.GetPath()) for a in _ancestors(prim, root.GetPrim()) if not a.GetTypeName()]
        why = f": {typeless[0]} above it has no type, and UsdSkel looks under no such prim" if typeless else ""
        out.append(f"{prim.GetPath()}: has joint influences but UsdSkel does not skin it{why}")
    return out


def _ancestors(prim, top) -> list:
    """The prims between ``top`` and ``prim`` (neither included)."""
    out = []
    prim = prim.GetParent()
    while prim and prim != top:
        out.append(prim)
        prim = prim.GetParent()
    return out[::-1]


def _author_validation_pose(stage, skel, rep: ValidationReport, rng) -> np.ndarray | None:
    """Author a random pose of ``skel`` in the session layer (rest transforms times a small
    motion, as the file stores it: float translations and rotations, half scales) and return
    the skinning matrices facerig computes for it (None when the skeleton is unusable)."""
    from pxr import Usd, UsdSkel, Vt

    tokens = list(skel.GetJointsAttr().Get() or [])
    n_joints = len(tokens)
    if n_joints == 0:
        rep.errors.append(f"{skel.GetPath()}: skeleton has no joints")
        return None
    index = {t: i for i, t in enumerate(tokens)}
    parents = tuple(index.get(t.rsplit("/", 1)[0], -1) if "/" in t else -1 for t in tokens)
    bind = np.swapaxes(np.array(skel.GetBindTransformsAttr().Get(), dtype=np.float64), -1, -2)
    rest = np.swapaxes(np.array(skel.GetRestTransformsAttr().Get(), dtype=np.float64), -1, -2)
    if bind.shape != (n_joints, 4, 4) or rest.shape != (n_joints, 4, 4):
        rep.errors.append(f"{skel.GetPath()}: bindTransforms/restTransforms do not have one matrix per joint")
        return None
    pose = rest @ _small_motions(Skeleton(tuple(tokens), parents, bind[:, :3, 3]), rng)
    t, q, s = decompose_trs(pose)
    t32, q32, s16 = t.astype(np.float32), q.astype(np.float32), s.astype(np.float16)
    with Usd.EditContext(stage, stage.GetSessionLayer()):
        anim = UsdSkel.Animation.Define(stage, skel.GetPath().AppendChild("FacerigValidationPose"))
        anim.CreateJointsAttr(Vt.TokenArray(tokens))
        anim.CreateTranslationsAttr(Vt.Vec3fArray.FromNumpy(t32))
        anim.CreateRotationsAttr(Vt.QuatfArray.FromNumpy(q32))
        anim.CreateScalesAttr(Vt.Vec3hArray.FromNumpy(s16))
        UsdSkel.BindingAPI.Apply(skel.GetPrim()).CreateAnimationSourceRel().SetTargets([anim.GetPath()])
    pose_q = trs_matrices(t32.astype(np.float64), q32.astype(np.float64), s16.astype(np.float64))
    return global_from_local(pose_q, parents) @ np.linalg.inv(bind)


def _skinning_differences(stage, root, binding, skin_mats: np.ndarray, rep: ValidationReport) -> list:
    """``(mesh path, difference or None)`` of each Mesh the binding skins, under the authored
    pose; the meshes' problems go to ``rep``."""
    from pxr import Usd, UsdGeom, UsdSkel

    skel = binding.GetSkeleton()
    tokens = list(skel.GetJointsAttr().Get())
    cache = UsdSkel.Cache()
    cache.Populate(root, Usd.TraverseInstanceProxies())
    time = Usd.TimeCode.Default()
    xforms = cache.GetSkelQuery(skel).ComputeSkinningTransforms(time)
    out = []
    for target in binding.GetSkinningTargets():
        prim = target.GetPrim()
        if not prim.IsA(UsdGeom.Mesh):
            continue
        where = str(prim.GetPath())
        problems, diff = _usd_mesh_checks(prim, cache.GetSkinningQuery(prim), tokens, skin_mats, xforms, time)
        rep.errors.extend(f"{where}: {p}" for p in problems)
        out.append((where, diff))
    return out


def _small_motions(sk: Skeleton, rng) -> np.ndarray:
    """Random rigid motions about each joint's own origin (rotation up to 20 degrees and a
    translation up to 5 % of the skeleton's extent)."""
    pose = random_pose(Skeleton(sk.names, tuple(-1 for _ in sk.parents), np.zeros_like(sk.positions)), rng)
    extent = float(np.linalg.norm(np.ptp(sk.positions, axis=0))) or 1.0
    pose[:, :3, 3] = rng.uniform(-1, 1, size=(len(sk), 3)) * 0.05 * extent
    return pose


def _usd_mesh_checks(prim, query, skel_tokens, skin_mats, xforms, time):
    from pxr import UsdGeom, UsdSkel

    problems = []
    mesh = UsdGeom.Mesh(prim)
    points = np.array(mesh.GetPointsAttr().Get(time), dtype=np.float64)
    n = len(points)
    api = UsdSkel.BindingAPI(prim)
    ji, jw = api.GetJointIndicesPrimvar(), api.GetJointWeightsPrimvar()
    if not (ji and ji.HasAuthoredValue() and jw and jw.HasAuthoredValue()):
        return ["no primvars:skel:jointIndices/jointWeights"], None
    for pv in (ji, jw):
        if pv.GetInterpolation() not in (UsdGeom.Tokens.vertex, UsdGeom.Tokens.constant):
            problems.append(f"{pv.GetName()} has interpolation '{pv.GetInterpolation()}' (vertex or constant)")
    k = ji.GetElementSize()
    if jw.GetElementSize() != k:
        problems.append(f"jointIndices elementSize {k} differs from jointWeights elementSize {jw.GetElementSize()}")
    idx = np.array(ji.Get(time), dtype=np.int64)
    w = np.array(jw.Get(time), dtype=np.float64)
    rows = n if ji.GetInterpolation() == UsdGeom.Tokens.vertex else 1
    if len(idx) != rows * k or len(w) != rows * k:
        problems.append(f"jointIndices has {len(idx)} and jointWeights {len(w)} values, expected {rows} x {k}")
        return problems, None
    idx, w = idx.reshape(rows, k), w.reshape(rows, k)
    mesh_joints = api.GetJointsAttr().Get() if api.GetJointsAttr() else None
    order = list(mesh_joints) if mesh_joints else list(skel_tokens)
    problems += check_influences(idx, w, len(order))
    if problems:
        return problems, None
    remap = np.array([list(skel_tokens).index(t) if t in skel_tokens else -1 for t in order])
    if (remap < 0).any():
        return problems + ["skel:joints names joints the skeleton lacks"], None
    idx = remap[idx]
    if rows == 1:
        idx, w = np.repeat(idx, n, 0), np.repeat(w, n, 0)
    geom_bind = np.array(
        api.GetGeomBindTransformAttr().Get(time) if api.GetGeomBindTransformAttr().HasAuthoredValue() else np.eye(4)
    ).T
    expected = linear_blend_skinning(points @ geom_bind[:3, :3].T + geom_bind[:3, 3], idx, w, skin_mats)
    from pxr import Vt

    skinned = Vt.Vec3fArray.FromNumpy(points.astype(np.float32))
    if not query.ComputeSkinnedPoints(xforms, skinned, time):
        return problems + ["UsdSkel could not skin the points"], None
    got = np.array(skinned, dtype=np.float64)
    diag = float(np.linalg.norm(np.ptp(points, axis=0))) or 1.0
    moved = float(np.abs(got - points).max() / diag)
    if moved < 1e-3:  # a pose that moves nothing proves nothing
        problems.append(f"the validation pose moved the mesh by only {moved:.3g} of its diagonal")
    return problems, float(np.abs(got - expected).max() / diag)
