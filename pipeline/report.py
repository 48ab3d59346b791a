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
    mesh = result.mesh
    w = result.weights
    per_vertex = np.diff(w.indptr)
    sums = np.asarray(w.sum(axis=1)).ravel()
    report = {
        "report_version": REPORT_VERSION,
        "facerig_version": __version__,
        "target": {
            "path": target_path or mesh.source,
            "vertices": int(mesh.n_vertices),
            "triangles": int(mesh.n_triangles),
            "parts": list(mesh.part_names),
            "bbox_min": _vec(mesh.bounds[0]),
            "bbox_max": _vec(mesh.bounds[1]),
            "bbox_diagonal": float(mesh.diagonal),
            "meters_per_unit": mesh.meters_per_unit,
            "facing": result.facing,
            "up": result.up,
        },
        "reference": {"name": result.reference_name, "kind": result.reference_kind, "path": reference_path},
        "reference_candidates": list(result.reference_candidates),
        "feature_points": {name: _vec(p) for name, p in result.feature_points.items()},
        "joints": [
            {"name": n, "parent": None if p < 0 else result.joint_names[p], "position": _vec(result.joint_positions[i])}
            for i, (n, p) in enumerate(zip(result.joint_names, result.joint_parents))
        ],
        "landmarks": {
            "count": int(len(result.landmarks)),
            "on_surface": int(result.quality.get("landmarks_on_surface", 0)),
            "per_step": list(result.quality.get("steps", [])),
        },
        "weights": {
            "joints": int(result.n_joints),
            "max_influences": int(per_vertex.max(initial=0)),
            "mean_influences": float(per_vertex.mean()) if len(per_vertex) else 0.0,
            "max_sum_error": float(np.abs(sums - 1.0).max(initial=0.0)),
        },
        "quality": {k: v for k, v in result.quality.items() if k not in ("steps",)},
        "timings": {k: float(v) for k, v in result.timings.items()},
        "warnings": list(result.warnings),
        "options": dict(result.options),
        "outputs": [str(o) for o in outputs],
    }
    report["timings"]["total"] = float(sum(v for k, v in result.timings.items() if k != "total"))
    return report
