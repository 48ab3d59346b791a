"""The rig report: a JSON-ready summary of a :class:`RigResult` (``facerig rig --report``).

Fields are a public contract (``schemas/rig-report.schema.json``); add, never rename.
"""

from __future__ import annotations

import numpy as np

from facerig import __version__

REPORT_VERSION = 1


def _vec(a) -> list:
    return [float(x) for x in np.asarray(a, dtype=np.float64).ravel()]


def build_report(result, target_path: str | None = None, reference_path: str | None = None, outputs=()) -> dict:
    """The report dict of ``result`` (see ``schemas/rig-report.schema.json``)."""
    quality = result.quality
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
        "shapes": _shapes(result),
        "quality": quality.as_dict() if quality else {},
        "timings": _timings(result.timings),
        "pose": result.pose.as_dict() if result.pose is not None else None,
        "confidence": result.confidence.as_dict() if result.confidence is not None else None,
        "head": result.head.as_dict(result.mesh) if result.head is not None else None,
        "warnings": list(result.warnings),
        "options": result.options.as_dict() if result.options else {},
        "outputs": [str(o) for o in outputs],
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


def _shapes(result) -> dict:
    """The transferred expression shapes: names, method, timing, largest motion."""
    shapes = result.shapes
    if shapes is None:
        return {"names": [], "method": None, "seconds": 0.0, "factorise_seconds": 0.0, "max_delta": 0.0}
    return {
        "names": list(shapes.names),
        "method": shapes.method,
        "seconds": float(result.timings.get("shapes", 0.0)),
        "factorise_seconds": float(result.shape_timings.get("factorise", 0.0)),
        "max_delta": max((float(np.linalg.norm(d, axis=1).max(initial=0.0)) for d in shapes.deltas), default=0.0),
    }


def _timings(timings: dict) -> dict:
    """Seconds per stage, and their ``total``."""
    out = {k: float(v) for k, v in timings.items()}
    out["total"] = float(sum(v for k, v in timings.items() if k != "total"))
    return out
