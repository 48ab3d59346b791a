"""Validating exported rigs with the validators a machine has, plus facerig's own checks.

USD (``.usda``, ``.usdc``, ``.usdz``)
    * every validator registered with ``pxr.UsdValidation``;
    * facerig's skin checks (UsdSkel checks neither weight sums nor signs): joint indices in
      range, weights finite, non-negative, summing to 1, no joint twice in one vertex,
      vertex interpolation and a matching element size;
    * a skinning check: a random pose is authored in the session layer and UsdSkel's
      ``SkinningQuery.ComputeSkinnedPoints`` must agree with facerig's own linear blend
      skinning (:func:`facerig.skinning.skeleton.linear_blend_skinning`) of the data read from the file
      within ``tolerance`` times the bounding-box diagonal.

    UsdSkel reports most problems as warnings on the diagnostic stream: they are captured
    (``UsdUtils.CoalescingDiagnosticDelegate``) and every one counts as a failure.

glTF (``.glb``, ``.gltf``)
    * the Khronos glTF-Validator (npm package ``gltf-validator``, run by Node), found in
      ``$FACERIG_NODE_MODULES`` or the repository's ``.tools/node/node_modules``; skipped with
      the reason when Node or the package is missing;
    * facerig's own checks: weights sum to 1 and are non-negative, joint indices in range and
      not repeated in one vertex, POSITION min/max equal to the data, the skinned mesh node
      carries no transform, one inverse-bind matrix per joint.

A report is ``ok`` when nothing failed: errors and warnings both count.
"""

from __future__ import annotations

import base64
import json
import os
import shutil
import subprocess
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from facerig.errors import InputError
from facerig.skinning.skeleton import (
    Skeleton,
    decompose_trs,
    global_from_local,
    linear_blend_skinning,
    random_pose,
    trs_matrices,
)

USD_SUFFIXES = (".usda", ".usdc", ".usdz", ".usd")
GLTF_SUFFIXES = (".glb", ".gltf")
#: Largest allowed distance of a weight sum from 1.
WEIGHT_SUM_TOLERANCE = 1e-5


@dataclass
class ValidationReport:
    """What :func:`validate_file` found.

    Attributes
    ----------
    path : str
    format : str
        ``"usd"`` or ``"gltf"``.
    validators : list of str
        The validators that ran.
    skipped : dict of str to str
        Validators that could not run, with the reason.
    errors, warnings : list of str
        Both make the file invalid.
    measures : dict
        Numbers the checks measured (e.g. the skinning difference).
    """

    path: str
    format: str
    validators: list = field(default_factory=list)
    skipped: dict = field(default_factory=dict)
    errors: list = field(default_factory=list)
    warnings: list = field(default_factory=list)
    measures: dict = field(default_factory=dict)

    @property
    def ok(self) -> bool:
        return not self.errors and not self.warnings

    def to_dict(self) -> dict:
        d = asdict(self)
        d["ok"] = self.ok
        return d

    def summary(self) -> str:
        lines = [f"{self.path}: {'valid' if self.ok else 'INVALID'} ({self.format})"]
        lines += [f"  ran: {v}" for v in self.validators]
        lines += [f"  skipped: {k} ({why})" for k, why in self.skipped.items()]
        lines += [f"  error: {e}" for e in self.errors]
        lines += [f"  warning: {w}" for w in self.warnings]
        lines += [f"  {k}: {v}" for k, v in self.measures.items()]
        return "\n".join(lines)


def validate_file(
    path: str | os.PathLike, *, tolerance: float = 1e-5, seed: int = 0, node_modules: str | os.PathLike | None = None
) -> ValidationReport:
    """Validate an exported rig (see the module notes for what runs).

    Parameters
    ----------
    path : path-like
        ``.usda``/``.usdc``/``.usdz`` or ``.glb``/``.gltf``.
    tolerance : float
        Skinning check: largest allowed difference, as a fraction of the bbox diagonal.
    seed : int
        Seed of the random pose of the skinning check.
    node_modules : path-like, optional
        Folder holding the ``gltf-validator`` npm package.

    Raises
    ------
    InputError
        The file does not exist or its suffix is not one of the formats above.
    """
    path = Path(path)
    if not path.is_file():
        raise InputError("no such file", path)
    suffix = path.suffix.lower()
    if suffix in USD_SUFFIXES:
        return _validate_usd(path, tolerance, seed)
    if suffix in GLTF_SUFFIXES:
        return _validate_gltf(path, node_modules)
    raise InputError(
        f"cannot validate '{suffix or '(no suffix)'}' files (known: {', '.join(USD_SUFFIXES + GLTF_SUFFIXES)})", path
    )


# -- shared checks ----------------------------------------------------------------------------
def check_influences(joint_indices: np.ndarray, weights: np.ndarray, n_joints: int) -> list[str]:
    """Problems of ``(V, K)`` skin influences, one line each (empty when fine)."""
    problems = []
    idx = np.asarray(joint_indices)
    w = np.asarray(weights, dtype=np.float64)
    if not np.isfinite(w).all():
        problems.append(f"{int((~np.isfinite(w)).any(1).sum())} vertices have non-finite weights")
        w = np.nan_to_num(w)
    bad = (idx < 0) | (idx >= n_joints)
    if bad.any():
        problems.append(
            f"{int(bad.any(1).sum())} vertices name a joint index outside 0..{n_joints - 1} (e.g. {int(idx[bad][0])})"
        )
    neg = w < 0
    if neg.any():
        problems.append(f"{int(neg.any(1).sum())} vertices have negative weights (min {float(w.min()):.3g})")
    sums = w.sum(axis=1)
    off = np.abs(sums - 1.0) > WEIGHT_SUM_TOLERANCE
    if off.any():
        worst = int(np.argmax(np.abs(sums - 1.0)))
        problems.append(f"weights of {int(off.sum())} vertices do not sum to 1 (vertex {worst}: {sums[worst]:.7g})")
    live = w != 0
    s = np.sort(np.where(live, idx, -1 - np.arange(idx.shape[1])), axis=1)  # dead slots never collide
    dup = (s[:, 1:] == s[:, :-1]) & (s[:, 1:] >= 0)
    if dup.any():
        problems.append(f"{int(dup.any(1).sum())} vertices name one joint twice with non-zero weights")
    return problems


# -- USD --------------------------------------------------------------------------------------
def _validate_usd(path: Path, tolerance: float, seed: int) -> ValidationReport:
    from pxr import Sdf, Usd, UsdUtils, UsdValidation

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
        rep.validators.append("facerig UsdSkel checks (weights, joint indices, skinning vs own LBS)")
        try:
            _usd_skin_checks(stage, rep, tolerance, seed)
        except Exception as exc:  # a malformed file can break reads in many ways
            rep.errors.append(f"skin check failed: {exc.__class__.__name__}: {exc}")
    for diag in delegate.TakeUncoalescedDiagnostics():
        text = " ".join(diag.commentary.split())
        rep.warnings.append(f"USD diagnostic: {text}")
    return rep


def _usd_skin_checks(stage, rep: ValidationReport, tolerance: float, seed: int) -> None:
    from pxr import Usd, UsdGeom, UsdSkel, Vt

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
        for binding in bindings:
            skel = binding.GetSkeleton()
            tokens = list(skel.GetJointsAttr().Get() or [])
            n_joints = len(tokens)
            if n_joints == 0:
                rep.errors.append(f"{skel.GetPath()}: skeleton has no joints")
                continue
            index = {t: i for i, t in enumerate(tokens)}
            parents = tuple(index.get(t.rsplit("/", 1)[0], -1) if "/" in t else -1 for t in tokens)
            bind = np.swapaxes(np.array(skel.GetBindTransformsAttr().Get(), dtype=np.float64), -1, -2)
            rest = np.swapaxes(np.array(skel.GetRestTransformsAttr().Get(), dtype=np.float64), -1, -2)
            if bind.shape != (n_joints, 4, 4) or rest.shape != (n_joints, 4, 4):
                rep.errors.append(f"{skel.GetPath()}: bindTransforms/restTransforms do not have one matrix per joint")
                continue
            # a random pose in the session layer: rest transforms times a small motion
            sk = Skeleton(tuple(tokens), parents, bind[:, :3, 3])
            pose = rest @ _small_motions(sk, rng)
            t, q, s = decompose_trs(pose)
            t32, q32 = t.astype(np.float32), q.astype(np.float32)
            s16 = s.astype(np.float16)
            pose_q = trs_matrices(t32.astype(np.float64), q32.astype(np.float64), s16.astype(np.float64))
            skin_mats = global_from_local(pose_q, parents) @ np.linalg.inv(bind)
            with Usd.EditContext(stage, stage.GetSessionLayer()):
                anim = UsdSkel.Animation.Define(stage, skel.GetPath().AppendChild("FacerigValidationPose"))
                anim.CreateJointsAttr(Vt.TokenArray(tokens))
                anim.CreateTranslationsAttr(Vt.Vec3fArray.FromNumpy(t32))
                anim.CreateRotationsAttr(Vt.QuatfArray.FromNumpy(q32))
                anim.CreateScalesAttr(Vt.Vec3hArray.FromNumpy(s16))
                UsdSkel.BindingAPI.Apply(skel.GetPrim()).CreateAnimationSourceRel().SetTargets([anim.GetPath()])
            pcache = UsdSkel.Cache()
            pcache.Populate(root, Usd.TraverseInstanceProxies())
            query = pcache.GetSkelQuery(skel)
            time = Usd.TimeCode.Default()
            xforms = query.ComputeSkinningTransforms(time)
            for target in binding.GetSkinningTargets():
                prim = target.GetPrim()
                if not prim.IsA(UsdGeom.Mesh):
                    continue
                n_meshes += 1
                where = str(prim.GetPath())
                problems, diff = _usd_mesh_checks(prim, pcache.GetSkinningQuery(prim), tokens, skin_mats, xforms, time)
                rep.errors.extend(f"{where}: {p}" for p in problems)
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


# -- glTF -------------------------------------------------------------------------------------
def node_modules_dir(explicit=None) -> Path | None:
    """The npm folder holding ``gltf-validator`` (None when it is not installed).

    Looked for, in order: ``explicit``; ``$FACERIG_NODE_MODULES``; ``.tools/node/node_modules``
    of the working directory (a development checkout, see ``.ci/clients.sh``); the global npm
    folder (``npm root -g``, where ``npm install -g gltf-validator`` puts it).
    """
    for cand in (
        explicit,
        os.environ.get("FACERIG_NODE_MODULES"),
        Path.cwd() / ".tools" / "node" / "node_modules",
        _npm_global_root(),
    ):
        if cand and (Path(cand) / "gltf-validator").is_dir():
            return Path(cand)
    return None


def _npm_global_root() -> Path | None:
    npm = shutil.which("npm")
    if npm is None:
        return None
    try:
        proc = subprocess.run([npm, "root", "-g"], capture_output=True, text=True, timeout=30)
    except (OSError, subprocess.SubprocessError):
        return None
    root = proc.stdout.strip()
    return Path(root) if proc.returncode == 0 and root else None


def js_script(name: str) -> Path:
    """A Node script shipped with facerig (package data; ``tools/js`` in the source tree)."""
    from facerig.io.resources import data_dir

    script = data_dir("js") / name
    if not script.is_file():
        raise FileNotFoundError(f"facerig's Node script {name} is missing from this installation")
    return script


def run_gltf_validator(paths, node_modules=None) -> list[dict]:
    """The Khronos glTF-Validator's JSON report of each file (Node and the npm package needed).

    Raises
    ------
    FileNotFoundError
        When Node or the ``gltf-validator`` package is missing.
    """
    node = shutil.which("node")
    nm = node_modules_dir(node_modules)
    if node is None:
        raise FileNotFoundError("node is not on PATH")
    if nm is None:
        raise FileNotFoundError(
            "npm package gltf-validator not installed (run .ci/clients.sh or set FACERIG_NODE_MODULES)"
        )
    script = js_script("validate.mjs")
    proc = subprocess.run([node, str(script), str(nm), *map(str, paths)], capture_output=True, text=True, timeout=300)
    try:
        reports = json.loads(proc.stdout)
    except json.JSONDecodeError:
        raise RuntimeError(f"gltf-validator failed: {proc.stderr.strip()[-500:]}") from None
    return reports


def _validate_gltf(path: Path, node_modules) -> ValidationReport:
    rep = ValidationReport(str(path), "gltf")
    try:
        (report,) = run_gltf_validator([path], node_modules)
    except FileNotFoundError as exc:
        rep.skipped["Khronos glTF-Validator"] = str(exc)
    else:
        if "error" in report:
            rep.errors.append(f"glTF-Validator could not read the file: {report['error']}")
        else:
            info = report.get("validatorVersion", "?")
            rep.validators.append(f"Khronos glTF-Validator {info}")
            issues = report["issues"]
            for m in issues["messages"]:
                text = f"glTF-Validator {m['code']}: {m['message']} ({m.get('pointer', '')})"
                if m["severity"] == 0:
                    rep.errors.append(text)
                elif m["severity"] == 1:
                    rep.warnings.append(text)
            rep.measures["gltf_validator"] = {
                k: issues[k] for k in ("numErrors", "numWarnings", "numInfos", "numHints")
            }
    rep.validators.append("facerig glTF skin checks (weights, joints, bounds, node transforms)")
    try:
        _gltf_own_checks(path, rep)
    except Exception as exc:
        rep.errors.append(f"facerig glTF checks could not read the file: {exc.__class__.__name__}: {exc}")
    return rep


_COMPONENTS = {5120: np.int8, 5121: np.uint8, 5122: np.int16, 5123: np.uint16, 5125: np.uint32, 5126: np.float32}
_SIZES = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT2": 4, "MAT3": 9, "MAT4": 16}


def read_gltf(path: str | os.PathLike):
    """A glTF document (pygltflib) and a function reading an accessor into a ``(count, n)``
    float64 or integer array (normalised integers are scaled to 0..1)."""
    import pygltflib as gl

    path = Path(path)
    doc = gl.GLTF2().load(str(path))
    buffers = []
    for buf in doc.buffers:
        if buf.uri is None:
            buffers.append(bytes(doc.binary_blob() or b""))
        elif buf.uri.startswith("data:"):
            buffers.append(base64.b64decode(buf.uri.split(",", 1)[1]))
        else:
            buffers.append((path.parent / buf.uri).read_bytes())

    def accessor(i: int) -> np.ndarray:
        acc = doc.accessors[i]
        dtype = np.dtype(_COMPONENTS[acc.componentType])
        n = _SIZES[acc.type]
        if acc.bufferView is None:
            return np.zeros((acc.count, n), dtype=dtype)
        view = doc.bufferViews[acc.bufferView]
        data = buffers[view.buffer]
        start = (view.byteOffset or 0) + (acc.byteOffset or 0)
        stride = view.byteStride or dtype.itemsize * n
        raw = np.frombuffer(
            data, dtype=np.uint8, count=stride * (acc.count - 1) + dtype.itemsize * n if acc.count else 0, offset=start
        )
        if stride == dtype.itemsize * n:
            arr = raw.view(dtype).reshape(acc.count, n)
        else:
            arr = (
                np.lib.stride_tricks.as_strided(raw, (acc.count, n * dtype.itemsize), (stride, 1))
                .copy()
                .view(dtype)
                .reshape(acc.count, n)
            )
        if acc.normalized and dtype.kind in "ui":
            return arr.astype(np.float64) / np.iinfo(dtype).max
        return arr

    return doc, accessor


def _gltf_own_checks(path: Path, rep: ValidationReport) -> None:
    doc, accessor = read_gltf(path)
    skinned = [(i, n) for i, n in enumerate(doc.nodes) if n.skin is not None]
    if not skinned:
        rep.errors.append("no node has a skin")
    for i, node in skinned:
        where = f"node {i} ({node.name})"
        if any(v is not None for v in (node.matrix, node.translation, node.rotation, node.scale)):

            def identity(v, ident):
                return v is None or np.allclose(v, ident)

            if not (
                identity(node.matrix, np.eye(4).ravel())
                and identity(node.translation, [0, 0, 0])
                and identity(node.rotation, [0, 0, 0, 1])
                and identity(node.scale, [1, 1, 1])
            ):
                rep.errors.append(f"{where}: the skinned mesh node carries a transform")
        skin = doc.skins[node.skin]
        n_joints = len(skin.joints)
        if skin.inverseBindMatrices is not None:
            ibm = accessor(skin.inverseBindMatrices)
            if len(ibm) != n_joints:
                rep.errors.append(f"{where}: {len(ibm)} inverse-bind matrices for {n_joints} joints")
        if node.mesh is None:
            rep.errors.append(f"{where}: has a skin but no mesh")
            continue
        for p, prim in enumerate(doc.meshes[node.mesh].primitives):
            at = prim.attributes
            pw = f"{where} primitive {p}"
            sets = [s for s in range(8) if getattr(at, f"JOINTS_{s}", None) is not None]
            if not sets:
                rep.errors.append(f"{pw}: no JOINTS_0/WEIGHTS_0")
                continue
            if any(getattr(at, f"WEIGHTS_{s}", None) is None for s in sets):
                rep.errors.append(f"{pw}: a JOINTS_n set has no WEIGHTS_n")
                continue
            idx = np.hstack([accessor(getattr(at, f"JOINTS_{s}")) for s in sets]).astype(np.int64)
            w = np.hstack([accessor(getattr(at, f"WEIGHTS_{s}")) for s in sets]).astype(np.float64)
            if prim.indices is not None:  # only the vertices this primitive draws
                used = np.unique(accessor(prim.indices).ravel())
                used = used[used < len(idx)]
                idx, w = idx[used], w[used]
            rep.errors.extend(f"{pw}: {msg}" for msg in check_influences(idx, w, n_joints))
            if at.POSITION is not None:
                acc = doc.accessors[at.POSITION]
                pos = accessor(at.POSITION)
                if acc.min is None or acc.max is None:
                    rep.errors.append(f"{pw}: POSITION has no min/max")
                elif not (
                    np.array_equal(np.float32(acc.min), pos.min(0)) and np.array_equal(np.float32(acc.max), pos.max(0))
                ):
                    rep.errors.append(f"{pw}: POSITION min/max differ from the data")
    rep.measures["skinned_nodes"] = len(skinned)
