"""Validating exported rigs with the validators a machine has, plus facerig's own checks.

USD (``.usda``, ``.usdc``, ``.usdz``; :mod:`facerig.outputs.validate.usd`)
    * every validator registered with ``pxr.UsdValidation``;
    * facerig's skin checks (UsdSkel checks neither weight sums nor signs): joint indices in
      range, weights finite, non-negative, summing to 1, no joint twice in one vertex,
      vertex interpolation and a matching element size;
    * a skinning check: a random pose is authored in the session layer and UsdSkel's
      ``SkinningQuery.ComputeSkinnedPoints`` must agree with facerig's own linear blend
      skinning (:func:`facerig.skinning.skeleton.linear_blend_skinning`) of the data read from
      the file within ``tolerance`` times the bounding-box diagonal.

    UsdSkel reports most problems as warnings on the diagnostic stream: they are captured
    (``UsdUtils.CoalescingDiagnosticDelegate``) and every one counts as a failure.

glTF (``.glb``, ``.gltf``; :mod:`facerig.outputs.validate.gltf`)
    * the Khronos glTF-Validator (npm package ``gltf-validator``, run by Node; found as
      :func:`~facerig.outputs.validate.khronos.node_modules_candidates` says); when Node or the
      package is missing it is skipped with the reason, and the summary's first line says the
      file was NOT checked by it (``strict=True``: a failure);
    * facerig's own checks: weights sum to 1 and are non-negative, joint indices in range and
      not repeated in one vertex, POSITION min/max equal to the data, the skinned mesh node
      carries no transform, one inverse-bind matrix per joint.

A report is ``ok`` when nothing failed: errors and warnings both count. With ``strict=True``
a validator that could not run is a failure too.
"""

from __future__ import annotations

import os
from dataclasses import asdict, dataclass, field

import numpy as np

from facerig.errors import InputError
from facerig.io.gltf import read_gltf
from facerig.outputs.validate.khronos import NOT_CHECKED, js_script, node_modules_dir, run_gltf_validator

__all__ = [
    "GLTF_SUFFIXES",
    "KHRONOS",
    "USD_SUFFIXES",
    "WEIGHT_SUM_TOLERANCE",
    "ValidationReport",
    "check_influences",
    "js_script",
    "node_modules_dir",
    "read_gltf",
    "run_gltf_validator",
    "validate_file",
]

USD_SUFFIXES = (".usda", ".usdc", ".usdz", ".usd")
GLTF_SUFFIXES = (".glb", ".gltf")
#: Largest allowed distance of a weight sum from 1.
WEIGHT_SUM_TOLERANCE = 1e-5
#: The name under which the Khronos glTF-Validator is listed in ``validators`` or ``skipped``.
KHRONOS = "Khronos glTF-Validator"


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
    strict : bool
        Whether a skipped validator counts as a failure (it is then also listed in ``errors``).
    """

    path: str
    format: str
    validators: list = field(default_factory=list)
    skipped: dict = field(default_factory=dict)
    errors: list = field(default_factory=list)
    warnings: list = field(default_factory=list)
    measures: dict = field(default_factory=dict)
    strict: bool = False

    @property
    def ok(self) -> bool:
        return not self.errors and not self.warnings

    def to_dict(self) -> dict:
        d = asdict(self)
        d["ok"] = self.ok
        return d

    def summary(self) -> str:
        head = f"{self.path}: {'valid' if self.ok else 'INVALID'} ({self.format})"
        if KHRONOS in self.skipped:  # said first, where nobody reads past it
            head += f", {NOT_CHECKED}"
        lines = [head]
        if KHRONOS in self.skipped:
            lines.append(f"  {NOT_CHECKED}: {self.skipped[KHRONOS]}")
        lines += [f"  ran: {v}" for v in self.validators]
        lines += [f"  skipped: {k} ({why})" for k, why in self.skipped.items() if k != KHRONOS]
        lines += [f"  error: {e}" for e in self.errors]
        lines += [f"  warning: {w}" for w in self.warnings]
        lines += [f"  {k}: {v}" for k, v in self.measures.items()]
        return "\n".join(lines)


def validate_file(
    path: str | os.PathLike,
    *,
    tolerance: float = 1e-5,
    seed: int = 0,
    node_modules: str | os.PathLike | None = None,
    strict: bool = False,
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
    strict : bool
        A validator that could not run (the Khronos glTF-Validator without Node or its npm
        package) makes the file invalid, instead of being listed as skipped only.

    Raises
    ------
    InputError
        The file is missing, a directory, a FIFO or device, unreadable or empty, or its suffix
        is not one of the formats above.
    """
    from facerig.io.files import check_input_file

    path = check_input_file(path, "file")
    suffix = path.suffix.lower()
    if suffix in USD_SUFFIXES:
        # the format modules import the report and the checks from here: imported when used
        from facerig.outputs.validate.usd import validate_usd

        rep = validate_usd(path, tolerance, seed)
    elif suffix in GLTF_SUFFIXES:
        from facerig.outputs.validate.gltf import validate_gltf

        rep = validate_gltf(path, node_modules)
    else:
        raise InputError(
            f"cannot validate '{suffix or '(no suffix)'}' files (known: {', '.join(USD_SUFFIXES + GLTF_SUFFIXES)})",
            path,
        )
    if strict:
        rep.strict = True
        rep.errors.extend(f"{name} did not run (strict)" for name in rep.skipped)
    return rep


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
