"""The rig report: a JSON-ready summary of a :class:`RigResult` (``facerig rig --report``).

Fields are a public contract (``schemas/rig-report.schema.json``); add, never rename.
"""

from __future__ import annotations

import numpy as np

from facerig import __version__

REPORT_VERSION = 1


def _vec(a) -> list:
    return [float(x) for x in np.asarray(a, dtype=np.float64).ravel()]


def build_report(
    result,
    target_path: str | None = None,
    reference_path: str | None = None,
    outputs=(),
    timings: bool = True,
    asset=None,
    repairs=(),
    output_notes: dict | None = None,
) -> dict:
    """The report dict of ``result`` (see ``schemas/rig-report.schema.json``).

    Every field but ``timings`` (and the seconds of ``shapes``) is the same for the same inputs
    and options; ``timings=False`` writes ``timings`` as ``{}`` and those seconds as 0, so that
    the whole report is (the documented rule: timings are the only clock-dependent fields).

    Parameters
    ----------
    asset : facerig.io.scene.Asset, optional
        The asset the target was read from: its meshes and their roles (``asset``), those bound
        rigidly to the root joint (``bound_rigidly``).
    repairs : sequence of facerig.method.repair.Repair
        What was repaired in the target before it was rigged (``repairs``).
    output_notes : dict, optional
        ``{output: {"not_carried": [...], "changed": [...]}}``
        (:func:`facerig.outputs.export.output_notes`).
    """
    quality = result.quality
    notes = output_notes or {}
    not_carried = [{"output": o, "what": w} for o, n in notes.items() for w in n.get("not_carried", [])]
    changed = [{"output": o, "what": w} for o, n in notes.items() for w in n.get("changed", [])]
    warnings = list(result.warnings)
    warnings += [f"repaired: {r.message}" for r in repairs]
    warnings += [f"{n['output']}: not carried: {n['what']}" for n in not_carried]
    return {
        "report_version": REPORT_VERSION,
        "facerig_version": __version__,
        "target": _target(result, target_path),
        "reference": {"name": result.reference_name, "kind": result.reference_kind, "path": reference_path},
        "reference_candidates": list(result.reference_candidates),
        "feature_points": {name: _vec(p) for name, p in result.feature_points.items()},
        "joints": _joints(result),
        "landmarks": {
            "count": int(len(result.landmarks)),
            "on_surface": quality.landmarks_on_surface if quality else 0,
            "per_step": [s.as_dict() for s in quality.steps] if quality else [],
        },
        "weights": _weights(result),
        "shapes": _shapes(result, timings),
        "quality": quality.as_dict() if quality else {},
        "timings": _timings(result.timings) if timings else {},
        "pose": result.pose.as_dict() if result.pose is not None else None,
        "confidence": result.confidence.as_dict() if result.confidence is not None else None,
        "head": result.head.as_dict(result.mesh) if result.head is not None else None,
        "warnings": warnings,
        "options": result.options.as_dict() if result.options else {},
        "outputs": [str(o) for o in outputs],
        "asset": asset.summary() if asset is not None else None,
        "bound_rigidly": [asset.node_name(i) for i in asset.nodes_with("rigid")] if asset is not None else [],
        "repairs": [r.as_dict() for r in repairs],
        "not_carried": not_carried,
        "changed": changed,
    }


def _target(result, path: str | None) -> dict:
    mesh = result.mesh
    return {
        "path": path or mesh.source,
        "vertices": int(mesh.n_vertices),
        "triangles": int(mesh.n_triangles),
        "parts": list(mesh.part_names),
        "bbox_min": _vec(mesh.bounds[0]),
        "bbox_max": _vec(mesh.bounds[1]),
        "bbox_diagonal": float(mesh.diagonal),
        "meters_per_unit": mesh.meters_per_unit,
        "facing": result.facing,
        "up": result.up,
    }


def _joints(result) -> list:
    return [
        {"name": n, "parent": None if p < 0 else result.joint_names[p], "position": _vec(result.joint_positions[i])}
        for i, (n, p) in enumerate(zip(result.joint_names, result.joint_parents))
    ]


def _weights(result) -> dict:
    w = result.weights
    per_vertex = np.diff(w.indptr)
    sums = np.asarray(w.sum(axis=1)).ravel()
    return {
        "joints": int(result.n_joints),
        "max_influences": int(per_vertex.max(initial=0)),
        "mean_influences": float(per_vertex.mean()) if len(per_vertex) else 0.0,
        "max_sum_error": float(np.abs(sums - 1.0).max(initial=0.0)),
    }


def _shapes(result, timings: bool = True) -> dict:
    """The transferred expression shapes: names, method, timing (0 with ``timings=False``),
    largest motion."""
    shapes = result.shapes
    if shapes is None:
        return {"names": [], "method": None, "seconds": 0.0, "factorise_seconds": 0.0, "max_delta": 0.0}
    return {
        "names": list(shapes.names),
        "method": shapes.method,
        "seconds": float(result.timings.get("shapes", 0.0)) if timings else 0.0,
        "factorise_seconds": float(result.shape_timings.get("factorise", 0.0)) if timings else 0.0,
        "max_delta": max((_longest(d) for d in shapes.deltas), default=0.0),
    }


def _longest(deltas: np.ndarray) -> float:
    """The longest row of (V, 3) ``deltas``: the square root of the largest sum of squares
    (summed in the order x, y, z, as ``np.linalg.norm(axis=1)`` does; one square root, not V)."""
    if not len(deltas):
        return 0.0
    s = deltas[:, 0] * deltas[:, 0]
    s += deltas[:, 1] * deltas[:, 1]
    s += deltas[:, 2] * deltas[:, 2]
    return float(np.sqrt(s.max()))


def _timings(timings: dict) -> dict:
    """Seconds per stage, and their ``total``."""
    out = {k: float(v) for k, v in timings.items()}
    out["total"] = float(sum(v for k, v in timings.items() if k != "total"))
    return out
