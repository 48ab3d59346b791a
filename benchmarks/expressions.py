"""Expression fidelity: how faithfully the reference's expression shapes carry over.

Reference: the ICT Face Model neutral (``face`` crop) with its 53 expressions as shapes and
stand-in Gaussian weights. Targets: seeded random ICT identities, re-meshed, scaled and moved.
The truth is the target identity's own expression deltas (ICT's expression deltas apply to
every identity), carried to the re-meshed vertices through their closest points on the
identity's face and scaled with it. Methods:

- ``deformation``: facerig's deformation transfer (``--shape-method deformation``);
- ``copy``: barycentric delta copy through the same dense registration (``--shape-method copy``);
- ``bbox-nearest``: the target's bounding box aligned on the reference's, each target vertex
  takes the delta of its nearest reference vertex, scaled by the boxes' size ratio.

Per expression and overall: the mean vertex error over the mean true motion (mean relative
error) and the 95th percentile of the vertex error over the mean true motion (p95).

    python benchmarks/expressions.py [--targets 3] [--triangles 20000] [--out expressions.json] [--no-refine]

Needs the ICT Face Model (``../shared``). Prints a table and writes JSON; it asserts nothing.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
import time
from pathlib import Path

import numpy as np
from scipy.spatial import cKDTree

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from devkit.datasets import ict_face, ict_model, ict_reference, ict_vertex_ids  # noqa: E402
from devkit.remesh import remesh  # noqa: E402
from facerig import rig_face  # noqa: E402
from facerig.io.atomic import atomic_write_text  # noqa: E402
from facerig.method.shapes import ExpressionShapes  # noqa: E402
from facerig.method.transfer import closest_points  # noqa: E402

METHODS = ("deformation", "copy", "bbox-nearest")
CROP = "face"


def reference_with_shapes(model):
    ref = ict_reference(model, CROP)
    ids = ict_vertex_ids(model, CROP)
    names = tuple(str(n) for n in model["expression_names"])
    deltas = model["expression_deltas"][:, ids].astype(np.float32)
    return dataclasses.replace(ref, shapes=ExpressionShapes(names, deltas, "ICT expressions")), ids


def make_target(model, ids, seed: int, index: int, triangles: int):
    """A re-meshed, scaled, moved ICT identity and the true deltas of its vertices."""
    rng = np.random.default_rng([seed, index])
    identity = rng.standard_normal(100)
    face, _ = ict_face(model, identity, None, CROP)
    mesh = remesh(face, triangles, seed=seed * 1000 + index)
    scale = float(10 ** rng.uniform(-1.0, 1.0))
    offset = rng.uniform(-1.0, 1.0, 3) * 50.0 * scale
    hits = closest_points(face, mesh.vertices)
    corners = face.triangles[hits.triangles]
    deltas = model["expression_deltas"][:, ids].astype(np.float64)
    truth = np.einsum("snkc,nk->snc", deltas[:, corners], hits.barycentric) * scale
    placed = dataclasses.replace(mesh, vertices=mesh.vertices * scale + offset, normals=None, meters_per_unit=None)
    return placed, truth


def bbox_nearest(reference, target) -> np.ndarray:
    """(S, V, 3) deltas of the nearest reference vertex once the bounding boxes are aligned."""
    rb, tb = reference.mesh.bounds, target.bounds
    ratio = (tb[1] - tb[0]) / (rb[1] - rb[0])
    moved = (target.vertices - tb[0]) / ratio + rb[0]
    _, nearest = cKDTree(reference.mesh.vertices).query(moved)
    return reference.shapes.deltas[:, nearest].astype(np.float64) * ratio


def errors(found: np.ndarray, truth: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per expression: mean and p95 vertex error over the mean true motion."""
    motion = np.linalg.norm(truth, axis=2).mean(axis=1)
    err = np.linalg.norm(found - truth, axis=2)
    motion = np.where(motion > 0, motion, np.nan)
    return err.mean(axis=1) / motion, np.percentile(err, 95, axis=1) / motion


def run(model, n_targets: int, triangles: int, seed: int, resolution: int, refine: bool = True) -> dict:
    reference, ids = reference_with_shapes(model)
    names = reference.shapes.names
    rows = {m: {"mean": [], "p95": []} for m in METHODS}
    timings = []
    for i in range(n_targets):
        target, truth = make_target(model, ids, seed, i, triangles)
        for method in METHODS:
            if method == "bbox-nearest":
                found = bbox_nearest(reference, target)
            else:
                r = rig_face(target, reference, resolution=resolution, shape_method=method, refine=refine)
                found = r.shapes.deltas.astype(np.float64)
                if method == "deformation":
                    timings.append({"triangles": target.n_triangles, "seconds": r.timings["shapes"]})
            mean, p95 = errors(found, truth)
            rows[method]["mean"].append(mean)
            rows[method]["p95"].append(p95)
        print(f"target {i}: {target.n_triangles} triangles done", file=sys.stderr, flush=True)
    out = {"names": list(names), "targets": n_targets, "triangles": triangles, "seed": seed, "refine": refine}
    out["timings"] = timings
    for m in METHODS:
        mean = np.nanmean(np.stack(rows[m]["mean"]), axis=0)
        p95 = np.nanmean(np.stack(rows[m]["p95"]), axis=0)
        out[m] = {
            "per_expression_mean": mean.tolist(),
            "per_expression_p95": p95.tolist(),
            "mean": float(np.nanmean(mean)),
            "p95": float(np.nanmean(p95)),
        }
    return out


def print_table(res: dict) -> None:
    head = f"{'expression':24s}" + "".join(f"{m + ' mean':>20s}{'p95':>8s}" for m in METHODS)
    print(head)
    for i, n in enumerate(res["names"]):
        cells = "".join(
            f"{100 * res[m]['per_expression_mean'][i]:19.1f}%{100 * res[m]['per_expression_p95'][i]:7.0f}%"
            for m in METHODS
        )
        print(f"{n:24s}{cells}")
    print(f"{'overall':24s}" + "".join(f"{100 * res[m]['mean']:19.1f}%{100 * res[m]['p95']:7.0f}%" for m in METHODS))
    for t in res["timings"]:
        print(f"deformation transfer of {len(res['names'])} shapes on {t['triangles']} triangles: {t['seconds']:.2f} s")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--targets", type=int, default=3)
    ap.add_argument("--triangles", type=int, default=20000)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--resolution", type=int, default=320)
    ap.add_argument("--out", type=Path, default=Path("expressions.json"))
    ap.add_argument(
        "--refine",
        action=argparse.BooleanOptionalAction,
        default=True,
        help="refine the registration densely (the default), or not (--no-refine: the registration alone)",
    )
    a = ap.parse_args(argv)
    t0 = time.perf_counter()
    res = run(ict_model(), a.targets, a.triangles, a.seed, a.resolution, a.refine)
    res["seconds"] = time.perf_counter() - t0
    print_table(res)
    atomic_write_text(a.out, json.dumps(res, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
