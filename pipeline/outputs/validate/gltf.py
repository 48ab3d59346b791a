"""Validating a glTF skin: the Khronos glTF-Validator when the machine has it, then facerig's own
checks (weights, joint indices, POSITION bounds, the skinned node's transform, inverse-bind
matrices), which read the file through :mod:`facerig.io.gltf`."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from facerig.io.gltf import GltfAsset, read_gltf
from facerig.outputs.validate import KHRONOS, ValidationReport, check_influences
from facerig.outputs.validate.khronos import run_gltf_validator


def validate_gltf(path: Path, node_modules=None) -> ValidationReport:
    """The report of a ``.glb``/``.gltf`` file (see :mod:`facerig.outputs.validate`)."""
    rep = ValidationReport(str(path), "gltf")
    khronos_checks(path, rep, node_modules)
    rep.validators.append("facerig glTF skin checks (weights, joints, bounds, node transforms)")
    try:
        own_checks(read_gltf(path), rep)
    except Exception as exc:  # a malformed file can break reads in many ways
        rep.errors.append(f"facerig glTF checks could not read the file: {exc.__class__.__name__}: {exc}")
    return rep


def khronos_checks(path: Path, rep: ValidationReport, node_modules=None) -> None:
    """Add the Khronos glTF-Validator's errors and warnings to ``rep`` (or why it was skipped)."""
    try:
        (report,) = run_gltf_validator([path], node_modules)
    except FileNotFoundError as exc:
        rep.skipped[KHRONOS] = str(exc)
        return
    if "error" in report:
        rep.errors.append(f"glTF-Validator could not read the file: {report['error']}")
        return
    rep.validators.append(f"{KHRONOS} {report.get('validatorVersion', '?')}")
    issues = report["issues"]
    for m in issues["messages"]:
        text = f"glTF-Validator {m['code']}: {m['message']} ({m.get('pointer', '')})"
        if m["severity"] == 0:
            rep.errors.append(text)
        elif m["severity"] == 1:
            rep.warnings.append(text)
    rep.measures["gltf_validator"] = {k: issues[k] for k in ("numErrors", "numWarnings", "numInfos", "numHints")}


def own_checks(asset: GltfAsset, rep: ValidationReport) -> None:
    """Add the problems of every skinned node of ``asset`` to ``rep``."""
    doc = asset.document
    skinned = [(i, n) for i, n in enumerate(doc.nodes) if n.skin is not None]
    if not skinned:
        rep.errors.append("no node has a skin")
    for i, node in skinned:
        rep.errors.extend(_node_problems(asset, node, f"node {i} ({node.name})"))
    rep.measures["skinned_nodes"] = len(skinned)


def _is_identity_transform(node) -> bool:
    def unset_or(value, identity):
        return value is None or np.allclose(value, identity)

    return (
        unset_or(node.matrix, np.eye(4).ravel())
        and unset_or(node.translation, [0, 0, 0])
        and unset_or(node.rotation, [0, 0, 0, 1])
        and unset_or(node.scale, [1, 1, 1])
    )


def _node_problems(asset: GltfAsset, node, where: str) -> list[str]:
    problems = []
    if not _is_identity_transform(node):
        problems.append(f"{where}: the skinned mesh node carries a transform")
    skin = asset.document.skins[node.skin]
    n_joints = len(skin.joints)
    if skin.inverseBindMatrices is not None:
        n_ibm = len(asset.accessor(skin.inverseBindMatrices))
        if n_ibm != n_joints:
            problems.append(f"{where}: {n_ibm} inverse-bind matrices for {n_joints} joints")
    if node.mesh is None:
        return problems + [f"{where}: has a skin but no mesh"]
    for p, prim in enumerate(asset.document.meshes[node.mesh].primitives):
        problems.extend(f"{where} primitive {p}: {msg}" for msg in _primitive_problems(asset, prim, n_joints))
    return problems


def _primitive_problems(asset: GltfAsset, prim, n_joints: int) -> list[str]:
    at = prim.attributes
    sets = [s for s in range(8) if getattr(at, f"JOINTS_{s}", None) is not None]
    if not sets:
        return ["no JOINTS_0/WEIGHTS_0"]
    if any(getattr(at, f"WEIGHTS_{s}", None) is None for s in sets):
        return ["a JOINTS_n set has no WEIGHTS_n"]
    idx = np.hstack([asset.accessor(getattr(at, f"JOINTS_{s}")) for s in sets]).astype(np.int64)
    w = np.hstack([asset.accessor(getattr(at, f"WEIGHTS_{s}")) for s in sets]).astype(np.float64)
    if prim.indices is not None:  # only the vertices this primitive draws
        used = np.unique(asset.accessor(prim.indices).ravel())
        used = used[used < len(idx)]
        idx, w = idx[used], w[used]
    problems = check_influences(idx, w, n_joints)
    if at.POSITION is not None:
        acc = asset.document.accessors[at.POSITION]
        pos = asset.accessor(at.POSITION)
        if acc.min is None or acc.max is None:
            problems.append("POSITION has no min/max")
        elif not (np.array_equal(np.float32(acc.min), pos.min(0)) and np.array_equal(np.float32(acc.max), pos.max(0))):
            problems.append("POSITION min/max differ from the data")
    return problems
