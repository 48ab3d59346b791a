"""Accuracy of the feature-point transfer on re-meshed random ICT faces.

Reference: the ICT Face Model neutral (face-only or whole-head crop) with its 20 feature points
(FP) and stand-in Gaussian weights. Targets: seeded random ICT identities (identity weights
drawn from N(0, 1)), some with up to three expressions (weights 0.2..0.7), each re-meshed to
another topology and density (2k to 50k triangles), scaled by 0.01 to 100 and translated; half
are face-only (the full face area or the narrow, mask-like area), half whole heads. Ground
truth: the FP of the target before re-meshing, moved by the same scale and translation.

Every target is rigged from both references, which gives the four crop combinations
(reference face / whole x target face / whole); ``--reference`` adds built-in or packaged
references. The metric is the paper's: the sum over the 20 FP of the distance between the
transferred and the true FP, divided by the diagonal of the target's bounding box (the paper's
best face scores 1.17). Errors are also given per FP, in % of the diagonal and in cm of the ICT
model (the distance divided by the applied scale). Column ``bbox`` gives the metric of a
baseline that only maps the reference's bounding box onto the target's. A self-transfer table
(each reference onto re-meshed, scaled copies of itself) gives the method's noise floor, and a
speed line the per-stage times of a 25k-triangle target.

Two target sets are measured, each of its own seed: the one the method's defaults were tuned
on (seed 0) and one that no tuning has looked at (:data:`benchmarks.common.HELD_OUT_SEED`);
both are reported side by side. A run that fails (an error instead of a rig) stays in the
means: it counts as the bounding-box baseline of its target (what no registration at all
gives), and the ``failed`` column says how many there were.

Usage::

    python benchmarks/accuracy.py --reference human   # the README's table: JSON in benchmarks/results/
    python benchmarks/accuracy.py --quick             # 8 targets of each seed, one speed run
    python benchmarks/accuracy.py --targets 40 --seeds 3 --resolution 384 --json out.json
    python benchmarks/accuracy.py --set fp_transfer=rbf2d --set rbf_smoothing=0.01   # rig_face options
    python benchmarks/accuracy.py --variant registration --reference human   # no refinement
    python benchmarks/accuracy.py --variant paper --reference human          # the paper's variant
    python benchmarks/accuracy.py --variant meshmonk --reference human --targets 8 --no-extras
    python benchmarks/accuracy.py --reference human --no-ict-references --no-extras   # the human alone
    python benchmarks/accuracy.py --invariance-only   # the re-meshing invariance line alone

``--variant`` picks the method: ``refined`` (the defaults), ``registration`` (the defaults
without the dense refinement, ``refine=False``) or ``paper`` (the paper's variant: bounding-box
framing, feature points through the 2D RBF, no refinement); each writes its own JSON
(``accuracy.json``, ``accuracy-registration.json``, ``accuracy-paper.json``), and the README's
tables show the three side by side. ``meshmonk`` is not facerig: MeshMonk's own pipeline
(``meshmonk`` on PyPI: rigid pre-alignment, then pyramid non-rigid ICP of the reference onto the
target) on the same pairs, for comparison (``accuracy-meshmonk.json``; it needs ``meshmonk``
installed, which facerig itself never imports). A re-meshing invariance line rigs a few targets re-meshed
three ways each and reports how far each FP moves between them, beside its floor: how far the
true FP, projected onto each re-meshed surface, moves (``--invariance-only``: that line alone,
``accuracy-invariance.json``).

Needs the ICT Face Model (``../shared/data/ict-facekit`` beside the checkout, or
``$FACERIG_SHARED``). Prints tables and writes a JSON file; it asserts nothing.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

# devkit/ from this checkout; facerig is the installed package (`pip install -e .` to measure
# the checkout's own code)
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks.common import HELD_OUT_SEED, TUNING_SEED, bbox_feature_points, seed_role, write_result  # noqa: E402
from devkit.datasets import ict_face, ict_model, ict_model_path, ict_reference  # noqa: E402
from devkit.remesh import remesh  # noqa: E402
from facerig.conventions import FP_NAMES  # noqa: E402
from facerig.errors import InputError  # noqa: E402
from facerig.mesh import FaceMesh  # noqa: E402

#: The paper's best face (Fig. 3e): sum of the 20 FP errors over the bounding-box diagonal.
PAPER_BEST = 1.17
REFERENCE_CROPS = ("face", "whole")
TARGET_GROUPS = ("face", "whole")
TRIANGLE_RANGE = (2000, 50000)
SCALE_RANGE = (0.01, 100.0)
SPEED_TRIANGLES = 25000
#: ``--variant``: the rig_face options of each variant of the method.
VARIANTS = {
    "refined": {},
    "registration": {"refine": False},
    "paper": {"framing": "bbox", "fp_transfer": "rbf2d", "refine": False},
}
#: ``--variant meshmonk``: not facerig; MeshMonk's pyramid non-rigid ICP of the reference onto
#: the target after its own rigid pre-alignment (:func:`meshmonk_rig`), for comparison.
EXTERNAL_VARIANTS = ("meshmonk",)
#: MeshMonk's defaults are set for faces in millimetres: the pair is registered with the
#: reference's diagonal scaled to this many units.
MESHMONK_DIAGONAL = 250.0
#: Re-meshing invariance: this many targets of each seed, each re-meshed to these triangle counts.
INVARIANCE_TARGETS = 4
INVARIANCE_TRIANGLES = (4000, 12000, 30000)

#: Expressions never drawn alone: mouthClose is a corrective shape meant on top of jawOpen.
SKIPPED_EXPRESSIONS = ("mouthClose",)


@dataclass(frozen=True, eq=False)
class Target:
    """One benchmark target: a re-meshed, scaled, translated ICT face and its true FP."""

    index: int
    group: str  # "face" or "whole"
    crop: str  # "narrow", "face" or "whole"
    expression: dict
    requested_triangles: int
    scale: float
    translation: np.ndarray
    mesh: FaceMesh
    truth: dict

    def describe(self) -> dict:
        return {
            "index": self.index,
            "group": self.group,
            "crop": self.crop,
            "expression": {k: round(v, 4) for k, v in self.expression.items()},
            "requested_triangles": self.requested_triangles,
            "triangles": self.mesh.n_triangles,
            "vertices": self.mesh.n_vertices,
            "scale": self.scale,
            "translation": [float(x) for x in self.translation],
            "diagonal": self.mesh.diagonal,
        }


def place(mesh: FaceMesh, points: dict, scale: float, translation) -> tuple[FaceMesh, dict]:
    """Scale then translate a mesh and its points (the target's own units)."""
    t = np.asarray(translation, dtype=np.float64)
    moved = replace(mesh, vertices=mesh.vertices * scale + t, normals=None, meters_per_unit=None)
    return moved, {k: np.asarray(v) * scale + t for k, v in points.items()}


def make_target(
    model: dict,
    seed: int,
    index: int,
    *,
    group: str | None = None,
    triangles: int | None = None,
    crop: str | None = None,
) -> Target:
    """Target ``index`` of the seeded set (every draw comes from ``default_rng([seed, index])``)."""
    rng = np.random.default_rng([seed, index])
    identity = rng.standard_normal(100)
    has_expression = rng.random() < 0.4
    k = int(rng.integers(1, 4))
    pool = [str(n) for n in model["expression_names"] if str(n) not in SKIPPED_EXPRESSIONS]
    names = rng.choice(pool, size=k, replace=False)
    weights = rng.uniform(0.2, 0.7, size=k)
    n_tri = int(round(np.exp(rng.uniform(*np.log(TRIANGLE_RANGE)))))
    scale = float(10 ** rng.uniform(*np.log10(SCALE_RANGE)))
    offset = rng.uniform(-1.0, 1.0, 3) * 50.0
    group = group or TARGET_GROUPS[index % 2]
    if crop is None:
        crop = "whole" if group == "whole" else ("face", "narrow")[(index // 2) % 2]
    expression = {str(n): float(w) for n, w in zip(names, weights)} if has_expression else {}
    face, truth = ict_face(model, identity, expression or None, crop)
    n_tri = triangles or n_tri
    mesh = remesh(face, n_tri, seed=seed * 100003 + index)
    mesh, truth = place(mesh, truth, scale, offset * scale)
    return Target(index, group, crop, expression, n_tri, scale, offset * scale, mesh, truth)


@dataclass(frozen=True)
class ExternalRig:
    """What :func:`run_one` reads of a rig, from a method other than facerig's."""

    feature_points: dict
    landmarks: tuple = ()
    timings: dict | None = None
    warnings: tuple = ()


def _meshmonk_features(vertices: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    import trimesh

    normals = trimesh.Trimesh(vertices, triangles, process=False).vertex_normals
    return np.hstack([vertices, normals]).astype(np.float32)


def meshmonk_rig(target: FaceMesh, reference, resolution: int | None = None) -> ExternalRig:
    """The reference's feature points carried onto ``target`` by MeshMonk (``meshmonk`` on PyPI).

    MeshMonk's own pipeline: a rigid pre-alignment (the bounding-box centres and diagonals
    matched, then its rigid ICP with scaling), then its pyramid non-rigid registration of the
    reference (floating) onto the target, all with its default parameters, in a frame where the
    reference's diagonal is :data:`MESHMONK_DIAGONAL`. Each feature point rides on its closest
    point of the reference surface and is snapped to the target. ``resolution`` is ignored.
    """
    import meshmonk

    from facerig.method.transfer import closest_points, snap_to_surface

    t0 = time.perf_counter()
    ref = reference.mesh
    s = MESHMONK_DIAGONAL / ref.diagonal
    r_center, t_center = ref.bounds.mean(axis=0), target.bounds.mean(axis=0)
    k = target.diagonal / ref.diagonal  # target units per reference unit
    floating = (ref.vertices - r_center) * s
    tgt = (target.vertices - t_center) / k * s
    ft = _meshmonk_features(tgt, target.triangles)
    ff = _meshmonk_features(floating, ref.triangles)
    faces_f, faces_t = ref.triangles.astype(np.int32), target.triangles.astype(np.int32)
    rigid = meshmonk.rigid_register(
        floating_features=ff, target_features=ft, floating_faces=faces_f, target_faces=faces_t, use_scaling=True
    )
    t1 = time.perf_counter()
    ff = _meshmonk_features(np.asarray(rigid.aligned_vertices, dtype=np.float64), ref.triangles)
    result = meshmonk.pyramid_register(
        floating_features=ff, target_features=ft, floating_faces=faces_f, target_faces=faces_t
    )
    t2 = time.perf_counter()
    moved = np.asarray(result.aligned_vertices, dtype=np.float64) / s * k + t_center
    names = list(reference.feature_points)
    hits = closest_points(ref, np.array([reference.feature_points[n] for n in names]))
    corners = ref.triangles[hits.triangles]
    carried = np.einsum("ij,ijk->ik", hits.barycentric, moved[corners])
    snapped = snap_to_surface(target, carried)
    timings = {"rigid": t1 - t0, "nonrigid": t2 - t1, "project": time.perf_counter() - t2}
    return ExternalRig(dict(zip(names, snapped)), timings=timings)


def fp_errors(found: dict, truth: dict, diagonal: float, scale: float) -> dict:
    """The paper's metric and per-FP errors of one rigged target."""
    d = np.array([np.linalg.norm(np.asarray(found[n], float) - truth[n]) for n in FP_NAMES])
    pct = 100.0 * d / diagonal
    worst = int(np.argmax(d))
    return {
        "metric": float(d.sum() / diagonal),
        "mean_pct": float(pct.mean()),
        "worst_pct": float(pct[worst]),
        "worst_fp": FP_NAMES[worst],
        "mean_cm": float((d / scale).mean()),
        "worst_cm": float(d[worst] / scale),
        "fp_pct": dict(zip(FP_NAMES, pct.tolist())),
        "fp_cm": dict(zip(FP_NAMES, (d / scale).tolist())),
    }


def run_one(rig, target: Target, reference, resolution: int) -> dict:
    """Rig one target from one reference and measure it (a failure is recorded, not raised)."""
    row = {"target": target.index, "reference": reference.name, "combination": None}
    base = fp_errors(bbox_feature_points(target.mesh, reference), target.truth, target.mesh.diagonal, target.scale)
    row["baseline"] = {k: base[k] for k in ("metric", "mean_pct", "mean_cm", "fp_pct", "fp_cm")}
    t0 = time.perf_counter()
    try:
        result = rig(target.mesh, reference, resolution=resolution)
    except Exception as exc:  # a failing target is a result of the benchmark too
        row.update(error=f"{type(exc).__name__}: {exc}", seconds=time.perf_counter() - t0)
        return row
    row["seconds"] = time.perf_counter() - t0
    row.update(fp_errors(result.feature_points, target.truth, target.mesh.diagonal, target.scale))
    row["landmarks"] = len(result.landmarks)
    row["timings"] = {k: float(v) for k, v in (result.timings or {}).items()}
    row["warnings"] = list(result.warnings)
    return row


def _mean(xs):
    xs = [x for x in xs if x is not None]
    return float(np.mean(xs)) if xs else None


def _counted(row: dict, key: str):
    """A run's ``key``; a failed run counts with its target's bounding-box baseline value."""
    return row["baseline"][key] if "error" in row else row[key]


def summarize(rows: list[dict], targets: dict) -> dict:
    """Means (failed runs counted as the bounding-box baseline), worst target, per-FP means and
    per-stage times of a list of runs."""
    ok = [r for r in rows if "error" not in r]
    out = {"runs": len(rows), "failed": len(rows) - len(ok)}
    if not rows:
        return out
    metric = [_counted(r, "metric") for r in rows]
    worst = rows[int(np.argmax(metric))]
    stages = sorted({s for r in ok for s in r["timings"]})
    out.update(
        metric_mean=_mean(metric),
        metric_mean_of_rigged=_mean([r["metric"] for r in ok]),
        metric_median=float(np.median(metric)),
        metric_max=float(max(metric)),
        baseline_metric_mean=_mean([r["baseline"]["metric"] for r in rows]),
        worst_target=worst["target"],
        worst_target_crop=targets[worst["target"]].crop,
        mean_pct=_mean([_counted(r, "mean_pct") for r in rows]),
        worst_pct=max(r["worst_pct"] for r in ok) if ok else None,
        mean_cm=_mean([_counted(r, "mean_cm") for r in rows]),
        worst_cm=max(r["worst_cm"] for r in ok) if ok else None,
        landmarks_mean=_mean([r["landmarks"] for r in ok]),
        seconds_mean=_mean([r["seconds"] for r in ok]),
        fp_pct={n: _mean([_counted(r, "fp_pct")[n] for r in rows]) for n in FP_NAMES},
        stages={s: _mean([r["timings"].get(s) for r in ok]) for s in stages},
        beats_paper=bool(_mean(metric) < PAPER_BEST),
    )
    return out


#: What each run keeps in the JSON (the per-FP errors and stage times are in the summaries: a
#: committed result stays under 100 kB).
RUN_FIELDS = ("target", "reference", "combination", "metric", "mean_pct", "worst_pct", "worst_fp", "mean_cm")
RUN_FIELDS += ("landmarks", "seconds", "warnings", "error")


def compact_run(row: dict) -> dict:
    out = {k: row[k] for k in RUN_FIELDS if k in row}
    out["baseline_metric"] = row["baseline"]["metric"]
    return out


SELF_TRIANGLES = (3000, 10000, 25000)


def self_transfer(rig, references: dict, seed: int, resolution: int) -> list[dict]:
    """Each reference rigged onto re-meshed, scaled copies of itself: the method's noise floor.

    The truth is the reference's own FP, so every error here comes from the method (landmark
    localisation, the RBF, the snap to the surface) and from the re-meshing alone.
    """
    rows = []
    for crop, ref in references.items():
        for k, n in enumerate(SELF_TRIANGLES):
            scale = 10.0 ** (k - 1)
            mesh, truth = place(remesh(ref.mesh, n, seed=seed * 7919 + k), ref.feature_points, scale, [3.0, -2.0, 1.0])
            t0 = time.perf_counter()
            try:
                result = rig(mesh, ref, resolution=resolution)
            except Exception as exc:
                rows.append({"reference": crop, "triangles": mesh.n_triangles, "error": f"{type(exc).__name__}: {exc}"})
                continue
            row = {
                "reference": crop,
                "triangles": mesh.n_triangles,
                "scale": scale,
                "seconds": time.perf_counter() - t0,
                "landmarks": len(result.landmarks),
            }
            errors = fp_errors(result.feature_points, truth, mesh.diagonal, scale)
            row.update({k: v for k, v in errors.items() if k not in ("fp_pct", "fp_cm")})
            rows.append(row)
    return rows


def print_self(rows):
    print("\nself-transfer (each reference onto a re-meshed, scaled copy of itself; goal: every FP < 1 %)")
    print(f"{'ref':>7} {'tris':>6} {'metric':>6} {'mean%':>6} {'worst%':>6} {'worst FP':<15} {'lmk':>4}")
    for r in rows:
        if "error" in r:
            print(f"{r['reference']:>7} {r['triangles']:>6} FAILED {r['error']}")
            continue
        print(
            f"{r['reference']:>7} {r['triangles']:>6} {r['metric']:>6.3f} {r['mean_pct']:>6.2f} {r['worst_pct']:>6.2f} "
            f"{r['worst_fp']:<15} {r['landmarks']:>4}"
        )


def remesh_invariance(rig, model: dict, reference, seed: int, resolution: int, n: int = INVARIANCE_TARGETS) -> dict:
    """The same face re-meshed three ways (:data:`INVARIANCE_TRIANGLES`), each rigged: how far
    each FP moves between the three rigs (the largest pairwise distance, % of the diagonal).

    ``floor_*`` is the same measure for the true FP projected onto each re-meshed surface (its
    closest point): how far the re-meshed surfaces themselves move a point that stays on them,
    which no method that puts its FP on the target's surface can go below."""
    from facerig.method.transfer import closest_points

    spreads, floors, failed = [], [], 0
    for i in range(n):
        face, fp = ict_face(model, np.random.default_rng([seed, 20_000 + i]).standard_normal(100), None, "face")
        truth = np.array([fp[f] for f in FP_NAMES])
        found, projected = [], []
        for k, tri in enumerate(INVARIANCE_TRIANGLES):
            mesh = remesh(face, tri, seed=seed * 31 + 1000 * i + k)
            projected.append(closest_points(mesh, truth, candidates=32).points)
            try:
                result = rig(mesh, reference, resolution=resolution)
            except Exception:
                failed += 1
                continue
            found.append(np.array([result.feature_points[f] for f in FP_NAMES]))
        floors.append(_largest_move(projected, face.diagonal))
        if len(found) >= 2:
            spreads.append(_largest_move(found, face.diagonal))
    if not spreads:
        return {"targets": n, "failed": failed}
    s, g = np.stack(spreads), np.stack(floors)
    return {
        "targets": n,
        "triangles": list(INVARIANCE_TRIANGLES),
        "failed": failed,
        "fp_max_pct_mean": float(s.max(axis=1).mean()),
        "fp_max_pct_worst": float(s.max()),
        "fp_mean_pct": float(s.mean()),
        "share_under_0_2_pct": float((s < 0.2).mean()),
        "fp_max_pct": dict(zip(FP_NAMES, s.max(axis=0).tolist())),
        "floor_fp_max_pct_mean": float(g.max(axis=1).mean()),
        "floor_fp_max_pct_worst": float(g.max()),
        "floor_fp_mean_pct": float(g.mean()),
        "floor_share_under_0_2_pct": float((g < 0.2).mean()),
        "floor_fp_max_pct": dict(zip(FP_NAMES, g.max(axis=0).tolist())),
    }


def _largest_move(points: list, diagonal: float) -> np.ndarray:
    """(F,) the largest pairwise distance of each FP over the runs, % of ``diagonal``."""
    f = np.stack(points)
    return 100.0 * np.linalg.norm(f[:, None] - f[None], axis=3).max(axis=(0, 1)) / diagonal


WEIGHT_TARGETS = 4
WEIGHT_TRIANGLES = 10000


def weight_error(rig, model: dict, reference, seed: int, resolution: int, n: int = WEIGHT_TARGETS) -> dict:
    """Skin-weight error against the truth on re-meshed face-crop ICT identities.

    The truth is the reference's own weights carried by the true correspondence: each target
    vertex's closest point on the face before re-meshing, whose topology is the reference's.
    The error of a vertex is the share of its weight on the wrong joints (half the L1 distance
    of the two weight rows, 0 to 1).
    """
    from facerig.method.transfer import closest_points
    from facerig.skinning.weights import sparse_top_k

    dense = reference.dense_weights.astype(np.float64)
    errors = []
    for i in range(n):
        face, _ = ict_face(model, np.random.default_rng([seed, 30_000 + i]).standard_normal(100), None, "face")
        if face.n_vertices != reference.mesh.n_vertices:
            return {"error": "the reference's topology is not the target's"}
        mesh = remesh(face, WEIGHT_TRIANGLES, seed=seed * 37 + i)
        hits = closest_points(face, mesh.vertices)
        corners = face.triangles[hits.triangles]
        truth = sparse_top_k(np.einsum("ij,ijk->ik", hits.barycentric, dense[corners]), 8).toarray()
        try:
            result = rig(mesh, reference, resolution=resolution)
        except Exception:
            continue
        if not hasattr(result, "weights"):
            return {"error": "the method gives no skin weights"}
        errors.append(0.5 * np.abs(result.weights.toarray() - truth).sum(axis=1))
    if not errors:
        return {"targets": n, "failed": n}
    e = np.concatenate(errors)
    return {
        "targets": n,
        "triangles": WEIGHT_TRIANGLES,
        "failed": n - len(errors),
        "mean": float(e.mean()),
        "p95": float(np.percentile(e, 95)),
        "share_over_0_2": float((e > 0.2).mean()),
    }


def print_weight_error(row: dict) -> None:
    if "mean" not in row:
        print(f"\nweight error: no runs ({row})")
        return
    print(
        f"\nweight error ({row['targets']} face crops of {row['triangles']} triangles, against the reference's "
        f"weights at the true correspondence): mean {row['mean']:.4f}, p95 {row['p95']:.4f}, "
        f"{100 * row['share_over_0_2']:.2f} % of the vertices over 0.2"
    )


def print_invariance(row: dict) -> None:
    if "fp_max_pct_mean" not in row:
        print(f"\nre-meshing invariance: no runs ({row.get('failed', 0)} failed)")
        return
    print(
        f"\nre-meshing invariance ({row['targets']} faces x {row['triangles']} triangles): FP moves by "
        f"{row['fp_mean_pct']:.3f} % of the diagonal on average, the most-moving FP of a face "
        f"{row['fp_max_pct_mean']:.3f} % (worst {row['fp_max_pct_worst']:.3f} %); "
        f"{100 * row['share_under_0_2_pct']:.0f} % of the FP move by < 0.2 %"
    )
    if "floor_fp_max_pct_mean" in row:
        print(
            f"  floor (the true FP projected onto each re-meshed surface): the most-moving FP of a face "
            f"{row['floor_fp_max_pct_mean']:.3f} % (worst {row['floor_fp_max_pct_worst']:.3f} %); "
            f"{100 * row['floor_share_under_0_2_pct']:.0f} % of the FP move by < 0.2 %"
        )


def speed(rig, model: dict, reference, seed: int, resolution: int, repeats: int) -> dict:
    """Median per-stage and total time of ``rig`` on a 25k-triangle face-only target."""
    target = make_target(model, seed, 10_000, group="face", crop="face", triangles=SPEED_TRIANGLES)
    totals, per_stage = [], {}
    for _ in range(repeats):
        t0 = time.perf_counter()
        result = rig(target.mesh, reference, resolution=resolution)
        totals.append(time.perf_counter() - t0)
        for k, v in result.timings.items():
            per_stage.setdefault(k, []).append(float(v))
    return {
        "triangles": target.mesh.n_triangles,
        "resolution": resolution,
        "repeats": repeats,
        "reference": reference.name,
        "total_median": statistics.median(totals),
        "total_first": totals[0],
        "total_min": min(totals),
        "stages_median": {k: statistics.median(v) for k, v in per_stage.items()},
        "landmarks": len(result.landmarks),
    }


# -- printing ---------------------------------------------------------------------------------
def _f(x, fmt="{:.3f}"):
    return "-" if x is None else fmt.format(x)


def print_targets(rows, targets):
    print(
        f"{'tgt':>3} {'ref':>7} {'crop':>6} {'tris':>6} {'scale':>8} {'expr':<22} {'metric':>6} "
        f"{'mean%':>6} {'worst%':>6} {'worst FP':<15} {'mean cm':>7} {'lmk':>4} {'sec':>5} {'bbox':>6}"
    )
    for r in rows:
        t = targets[r["target"]]
        expr = ",".join(t.expression)[:22] or "-"
        ref = r["combination"].split("/")[0]
        if "error" in r:
            print(
                f"{t.index:>3} {ref:>7} {t.crop:>6} {t.mesh.n_triangles:>6} {t.scale:>8.3g} {expr:<22} FAILED {r['error']}"
            )
            continue
        print(
            f"{t.index:>3} {ref:>7} {t.crop:>6} {t.mesh.n_triangles:>6} {t.scale:>8.3g} {expr:<22} "
            f"{r['metric']:>6.3f} {r['mean_pct']:>6.2f} {r['worst_pct']:>6.2f} {r['worst_fp']:<15} "
            f"{r['mean_cm']:>7.3f} {r['landmarks']:>4} {r['seconds']:>5.2f} {r['baseline']['metric']:>6.3f}"
        )


def print_combinations(combos):
    print(
        f"\n{'ref/target':<14} {'n':>3} {'fail':>4} {'metric':>7} {'median':>7} {'max':>6} {'worst':>5} "
        f"{'mean%':>6} {'worst%':>6} {'mean cm':>7} {'worst cm':>8} {'lmk':>5} {'sec':>5} {'bbox':>6}  vs {PAPER_BEST}"
    )
    for name, s in combos.items():
        if "metric_mean" not in s:
            print(f"{name:<14} {s['runs']:>3} {s['failed']:>4}  no runs")
            continue
        if s["failed"] == s["runs"]:
            print(f"{name:<14} {s['runs']:>3} {s['failed']:>4}  all failed (baseline {s['metric_mean']:.3f})")
            continue
        verdict = "beats" if s["beats_paper"] else "does not beat"
        print(
            f"{name:<14} {s['runs']:>3} {s['failed']:>4} {s['metric_mean']:>7.3f} {s['metric_median']:>7.3f} "
            f"{s['metric_max']:>6.2f} {s['worst_target']:>5} {s['mean_pct']:>6.2f} {s['worst_pct']:>6.2f} "
            f"{s['mean_cm']:>7.3f} {s['worst_cm']:>8.3f} {s['landmarks_mean']:>5.0f} {s['seconds_mean']:>5.2f} "
            f"{s['baseline_metric_mean']:>6.3f}  {verdict}"
        )


def print_fp(combos):
    names = [n for n, s in combos.items() if "fp_pct" in s]
    print("\nper-FP mean error, % of diagonal")
    print(f"{'FP':<15}" + "".join(f"{n:>18}" for n in names))
    for fp in FP_NAMES:
        print(f"{fp:<15}" + "".join(f"{combos[n]['fp_pct'][fp]:>18.2f}" for n in names))


def print_stages(combos, speed_row):
    s = combos.get("all", {}).get("stages", {})
    if s:
        print("\nmean seconds per stage (all runs): " + ", ".join(f"{k} {v:.3f}" for k, v in s.items()))
    if speed_row:
        if "error" in speed_row:
            print(f"\nspeed: FAILED {speed_row['error']}")
            return
        stages = ", ".join(f"{k} {v:.3f}" for k, v in speed_row["stages_median"].items())
        print(
            f"\nspeed: {speed_row['triangles']} triangles at {speed_row['resolution']}^2, rig_face median "
            f"{speed_row['total_median']:.2f} s over {speed_row['repeats']} runs (first {speed_row['total_first']:.2f} s, "
            f"fastest {speed_row['total_min']:.2f} s); "
            f"{stages}"
        )


def _progress(msg):
    print(msg, file=sys.stderr, flush=True)


def run(
    rig,
    *,
    n_targets: int = 24,
    seed: int = 0,
    resolution: int = 512,
    ict_path=None,
    extra_references: dict | None = None,
    log=_progress,
    extras: bool = True,
    only=None,
    ict_references: bool = True,
) -> dict:
    """Build the targets of one seed, rig each from every reference and summarise (returns the
    seed's part of the JSON). ``extras=False`` leaves out the self-transfer, re-meshing
    invariance and skin-weight lines (``--no-extras``); ``only``: these target indices of the
    seed's set instead of the first ``n_targets`` (``--only``: the same pairs, to re-measure a
    few)."""
    ict_path = ict_path or ict_model_path(__file__)
    model = ict_model(ict_path)
    references = {crop: ict_reference(model, crop) for crop in REFERENCE_CROPS} if ict_references else {}
    references.update(extra_references or {})
    t0 = time.perf_counter()
    targets = {}
    for i in only if only is not None else range(n_targets):
        targets[i] = make_target(model, seed, i)
    log(f"seed {seed}: built {n_targets} targets in {time.perf_counter() - t0:.1f} s")
    rows = []
    for i, tgt in targets.items():
        for crop, ref in references.items():
            row = run_one(rig, tgt, ref, resolution)
            row["combination"] = f"{crop}/{tgt.group}"
            rows.append(row)
            done = f"metric {row['metric']:.3f}" if "metric" in row else f"FAILED: {row['error']}"
            log(f"  target {i:>3} ({tgt.crop}, {tgt.mesh.n_triangles} triangles) from {crop}: {done}")
    combos = {
        f"{r}/{g}": summarize([x for x in rows if x["combination"] == f"{r}/{g}"], targets)
        for r in references
        for g in TARGET_GROUPS
    }
    combos["all"] = summarize(rows, targets)
    by_crop = {
        c: summarize([x for x in rows if targets[x["target"]].crop == c], targets)
        for c in sorted({t.crop for t in targets.values()})
    }
    if extras:
        log(f"seed {seed}: self-transfer")
        self_rows = self_transfer(rig, references, seed, resolution)
        log(f"seed {seed}: re-meshing invariance")
        invariance = remesh_invariance(rig, model, references["face"], seed, resolution)
        log(f"seed {seed}: weight error")
        weights = weight_error(rig, model, references["face"], seed, resolution)
    else:
        self_rows, invariance, weights = [], {"targets": 0, "failed": 0}, {"error": "not measured"}
    print(f"\n== seed {seed} ({seed_role(seed)}) ==")
    print_targets(rows, targets)
    print_combinations(combos)
    print("\nby target crop:")
    print_combinations(by_crop)
    print_fp(combos)
    print_self(self_rows)
    print_invariance(invariance)
    print_weight_error(weights)
    print_stages(combos, None)
    return {
        "remesh_invariance": invariance,
        "weight_error": weights,
        "role": seed_role(seed),
        "targets": [t.describe() for t in targets.values()],
        "combinations": combos,
        "by_target_crop": by_crop,
        "self_transfer": self_rows,
        "runs": [compact_run(r) for r in rows],
    }


def print_seeds(seeds: dict) -> None:
    """The combinations of every seed side by side: mean metric (failed runs counted) and failures."""
    names = list(next(iter(seeds.values()))["combinations"])
    head = "".join(f"{'seed ' + s + ' (' + d['role'] + ')':>26}" for s, d in seeds.items())
    print(f"\n{'ref/target':<24}{head}")
    for name in names:
        cells = ""
        for d in seeds.values():
            c = d["combinations"].get(name, {})
            cells += f"{_f(c.get('metric_mean')):>14} ({c.get('failed', 0)} failed)" if c else f"{'-':>26}"
        print(f"{name:<24}{cells}")


def parse_seeds(text: str) -> list[int]:
    return [int(x) for x in text.split(",") if x.strip()]


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--targets", type=int, default=24, help="number of random targets of each seed (default 24)")
    parser.add_argument(
        "--seeds",
        type=parse_seeds,
        default=[TUNING_SEED, HELD_OUT_SEED],
        help=f"seeds of the target sets, comma-separated (default {TUNING_SEED},{HELD_OUT_SEED}: the tuning seed "
        "and the held-out one)",
    )
    parser.add_argument("--resolution", type=int, default=512, help="depth-image resolution (default 512)")
    parser.add_argument(
        "--json",
        type=Path,
        default=None,
        help="where to write the JSON results (default benchmarks/results/accuracy[-VARIANT].json)",
    )
    parser.add_argument("--quick", action="store_true", help="8 targets of each seed and a single speed run")
    parser.add_argument(
        "--set",
        dest="options",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="an option passed to rig_face (repeatable), e.g. --set fp_transfer=rbf2d",
    )
    parser.add_argument(
        "--reference",
        dest="references",
        action="append",
        default=[],
        metavar="NAME|PATH",
        help="also rig every target from this reference (a built-in name or a package)",
    )
    parser.add_argument(
        "--variant",
        choices=(*VARIANTS, *EXTERNAL_VARIANTS),
        default="refined",
        help="the method: refined (the defaults), registration (no dense refinement), paper (the paper's "
        "variant) or meshmonk (MeshMonk's registration, for comparison); each writes its own JSON",
    )
    parser.add_argument("--speed-only", action="store_true", help="only the 25k-triangle speed line")
    parser.add_argument(
        "--invariance-only",
        action="store_true",
        help="only the re-meshing invariance line of each seed (default JSON: accuracy-invariance.json)",
    )
    parser.add_argument(
        "--only",
        type=parse_seeds,
        default=None,
        metavar="I,J,...",
        help="rig only these targets of each seed's set (the same targets as in a full run)",
    )
    parser.add_argument(
        "--no-extras",
        action="store_true",
        help="only the targets: no self-transfer, re-meshing invariance or skin-weight lines (a slow method)",
    )
    parser.add_argument(
        "--no-ict-references",
        action="store_true",
        help="rig only from the --reference references, not from the two ICT ones (re-measuring a built-in "
        "reference alone; needs --no-extras, whose lines use the ICT face reference)",
    )
    parser.add_argument("--ict", type=Path, default=None, help="the ICT Face Model npz (default: shared data)")
    args = parser.parse_args(argv)
    n = min(args.targets, 8) if args.quick else args.targets
    from facerig import rig_face

    if args.json is None and args.invariance_only:
        args.json = Path(__file__).resolve().parent / "results" / "accuracy-invariance.json"
    if args.json is None:
        suffix = "" if args.variant == "refined" else f"-{args.variant}"
        args.json = Path(__file__).resolve().parent / "results" / f"accuracy{suffix}.json"
    options = dict(VARIANTS.get(args.variant, {}))
    for item in args.options:
        key, sep, value = item.partition("=")
        if not sep or not key:
            parser.error(f"--set wants KEY=VALUE, not {item!r}")
        try:
            options[key] = json.loads(value)
        except json.JSONDecodeError:
            options[key] = value
    if args.variant == "meshmonk":
        try:
            import meshmonk  # noqa: F401
        except ImportError as exc:
            print(f"error: --variant meshmonk needs the meshmonk package ({exc})", file=sys.stderr)
            return 2
        rig_face = meshmonk_rig
    elif options:
        base_rig = rig_face

        def rig_face(target, reference, **kwargs):
            return base_rig(target, reference, **{**kwargs, **options})

    ict_path = args.ict or ict_model_path(__file__)
    config = {
        "targets": n,
        "seeds": args.seeds,
        "resolution": args.resolution,
        "quick": args.quick,
        "references": ["ICT face", "ICT whole head", *args.references],
        "variant": args.variant,
        "extras": not args.no_extras,
        "invariance_only": args.invariance_only,
        "only": args.only,
        "ict_references": not args.no_ict_references,
        "rig_options": options,
        "ict_model": Path(ict_path).name,
    }
    if args.no_ict_references and not (args.references and args.no_extras):
        parser.error("--no-ict-references needs a --reference and --no-extras")
    if args.invariance_only:
        model = ict_model(ict_path)
        reference = ict_reference(model, "face")
        seeds = {}
        for seed in args.seeds:
            row = remesh_invariance(rig_face, model, reference, seed, args.resolution)
            print(f"\n== seed {seed} ({seed_role(seed)}) ==")
            print_invariance(row)
            seeds[str(seed)] = {"role": seed_role(seed), "remesh_invariance": row}
        write_result(args.json, {"benchmark": "accuracy-invariance", "seeds": seeds}, config)
        print(f"\nwrote {args.json}")
        return 0
    if args.speed_only:
        model = ict_model(ict_path)
        row = speed(
            rig_face, model, ict_reference(model, "face"), args.seeds[0], args.resolution, 1 if args.quick else 5
        )
        print_stages({}, row)
        write_result(args.json, {"benchmark": "accuracy-speed", "speed": row}, config)
        print(f"\nwrote {args.json}")
        return 0
    try:
        from facerig.references.registry import resolve_reference

        extra = {}
        for spec in args.references:
            ref = resolve_reference(spec)[0]
            extra[ref.name] = ref
        seeds = {
            str(seed): run(
                rig_face,
                n_targets=n,
                seed=seed,
                resolution=args.resolution,
                ict_path=ict_path,
                extra_references=extra,
                extras=not args.no_extras,
                only=args.only,
                ict_references=not args.no_ict_references,
            )
            for seed in args.seeds
        }
        model = ict_model(ict_path)
        try:
            if args.no_ict_references:
                raise LookupError("not measured (--no-ict-references)")
            speed_row = speed(
                rig_face, model, ict_reference(model, "face"), args.seeds[0], args.resolution, 1 if args.quick else 3
            )
        except Exception as exc:
            speed_row = {"error": f"{type(exc).__name__}: {exc}"}
    except InputError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    print_seeds(seeds)
    print_stages({}, speed_row)
    doc = {
        "benchmark": "accuracy",
        "paper_best": PAPER_BEST,
        "failed_runs_count_as": "the bounding-box baseline of their target",
        "seeds": seeds,
        "speed": speed_row,
    }
    write_result(args.json, doc, config)
    print(f"\nwrote {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
