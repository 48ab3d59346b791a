"""Rigging in any pose: the same targets frontal and under random rotations.

Targets: seeded random ICT identities (whole heads and face crops, re-meshed; reference: the
ICT neutral face) and synthetic heads (procedural human and cartoon, from the mean procedural
head of their kind; MakeHuman heads, from the built-in ``human``), each
rigged three ways: frontal with the axes given (``facing="+z", up="+y"``), frontal with the
pose found (``auto``, the default), and turned by a seeded random rotation (full SO(3)) and
moved, with ``auto``. Errors are the mean feature-point (FP) error in % of the target's
bounding-box diagonal; ``rot err`` is the angle between the pose found and the true one.
Goals (issue 10): the rotated mean within 1.2 times the frontal one, no target more than
1 point of % worse. A rig that fails stays in the means as its target's bounding-box baseline
(what no registration gives); ``failed`` counts the targets with a failed rig.

Usage::

    python benchmarks/pose.py                   # 12 ICT + 6 synthetic targets, seeds 0 and 5151
    python benchmarks/pose.py --quick           # 4 + 2 (+ 1 MakeHuman head)
    python benchmarks/pose.py --seeds 1 --json out.json
    python benchmarks/pose.py --planes --seeds 1,2,3   # the symmetry plane alone (no rigs)

``--planes`` measures the symmetry plane (:func:`facerig.method.pose.symmetry_plane`) of the
rotated procedural cartoons and creatures of each seed: the angle between the plane found and
the true one, and its CPU time (``benchmarks/results/pose-planes.json``).

Seeds: the tuning seed (0: the pose search was tuned on it) and the held-out one (5151,
``benchmarks/common.py``). Prints a table per seed and writes ``benchmarks/results/pose.json``
(the README's ``pose`` table, ``scripts/readme_tables.py``); asserts nothing.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks.common import (  # noqa: E402
    HELD_OUT_SEED,
    RESULTS,
    TUNING_SEED,
    bbox_feature_points,
    mean_error,
    seed_role,
    write_result,
)
from devkit.corpus import LabelledFace, ict_labelled, makehuman_labelled, posed  # noqa: E402
from devkit.datasets import ict_model, ict_model_path, ict_reference  # noqa: E402
from facerig.method.orient import rotation_angle  # noqa: E402


def synthetic(seed: int, n: int) -> list[LabelledFace]:
    from devkit.procedural import procedural_head

    out = []
    for i in range(n):
        kind = ("human", "cartoon")[i % 2]
        mesh, truth = procedural_head(seed * 100 + i, kind, subdivisions=5)
        out.append(LabelledFace(f"procedural_{kind}", f"procedural-{kind}-{seed}-{i}", mesh, truth))
    try:
        from devkit.helpers import anny_wheel

        wheel = anny_wheel()
    except Exception:
        wheel = None
    if wheel is not None:
        out += [makehuman_labelled(wheel, seed * 100 + i) for i in range(max(1, n // 2))]
    return out


#: The three ways each target is rigged: frontal with the axes given, frontal with ``auto``,
#: rotated with ``auto``.
LABELS = ("given", "auto", "rotated")


def run_target(rig, face: LabelledFace, reference, seed: int, resolution: int) -> dict:
    row = {"name": face.name, "kind": face.kind, "triangles": face.mesh.n_triangles}
    turned = posed(face, seed)
    for label, target, kw in zip(LABELS, (face, face, turned), (dict(facing="+z", up="+y"), {}, {})):
        baseline = mean_error(bbox_feature_points(target.mesh, reference), target.truth, target.mesh.diagonal)
        t0 = time.perf_counter()
        try:
            result = rig(target.mesh, reference, resolution=resolution, min_confidence=0.0, **kw)
        except Exception as exc:
            row[label] = {"error": f"{type(exc).__name__}: {exc}", "baseline_pct": baseline}
            continue
        row[label] = {
            "mean_pct": mean_error(result.feature_points, target.truth, target.mesh.diagonal),
            "rotation_error_deg": rotation_angle(result.rotation, target.rotation),
            "pose_method": result.pose.method,
            "pose_confidence": result.pose.confidence,
            "confidence": result.confidence.overall,
            "seconds": time.perf_counter() - t0,
            "pose_seconds": result.timings.get("pose", 0.0) + result.timings.get("locate", 0.0),
        }
    return row


def summarize(rows: list[dict]) -> dict:
    """The means of a group of targets; a failed rig counts as its bounding-box baseline (the
    rotation errors and times are of the rigs that did not fail)."""
    ok = [r for r in rows if all("error" not in r[k] for k in ("given", "auto", "rotated"))]
    if not ok:
        return {"targets": len(rows), "failed": len(rows)}
    given, auto, rot = (np.array([r[k].get("mean_pct", r[k].get("baseline_pct")) for r in rows]) for k in LABELS)
    return {
        "targets": len(rows),
        "failed": len(rows) - len(ok),
        "frontal_given_mean_pct": float(given.mean()),
        "frontal_auto_mean_pct": float(auto.mean()),
        "rotated_mean_pct": float(rot.mean()),
        "ratio_rotated_to_frontal": float(rot.mean() / given.mean()),
        "worst_loss_points": float((rot - given).max()),
        "rotation_error_median_deg": float(np.median([r["rotated"]["rotation_error_deg"] for r in ok])),
        "rotation_error_max_deg": float(np.max([r["rotated"]["rotation_error_deg"] for r in ok])),
        "pose_seconds_mean": float(np.mean([r["rotated"]["pose_seconds"] for r in ok])),
        "goal_ratio_met": bool(rot.mean() <= 1.2 * given.mean()),
        "goal_loss_met": bool((rot - given).max() <= 1.0),
    }


def print_rows(rows):
    print(
        f"{'target':<28} {'tris':>6} {'given%':>7} {'auto%':>7} {'rot%':>7} {'loss':>6} {'rot err':>7} {'pose':>9} {'conf':>5}"
    )
    for r in rows:
        cells = []
        for k in ("given", "auto", "rotated"):
            cells.append("FAILED" if "error" in r[k] else f"{r[k]['mean_pct']:.2f}")
        if "error" in r["rotated"] or "error" in r["given"]:
            print(f"{r['name']:<28} {r['triangles']:>6} " + " ".join(f"{c:>7}" for c in cells))
            continue
        loss = r["rotated"]["mean_pct"] - r["given"]["mean_pct"]
        print(
            f"{r['name']:<28} {r['triangles']:>6} {cells[0]:>7} {cells[1]:>7} {cells[2]:>7} {loss:>+6.2f} "
            f"{r['rotated']['rotation_error_deg']:>7.1f} {r['rotated']['pose_method']:>9} {r['rotated']['confidence']:>5.2f}"
        )


def print_summary(name, s):
    if "rotated_mean_pct" not in s:
        print(f"{name}: every target failed")
        return
    print(
        f"{name:<10} n={s['targets']:<3} failed={s['failed']} frontal(given) {s['frontal_given_mean_pct']:.2f} %  "
        f"frontal(auto) {s['frontal_auto_mean_pct']:.2f} %  rotated(auto) {s['rotated_mean_pct']:.2f} %  "
        f"ratio {s['ratio_rotated_to_frontal']:.2f} (goal <= 1.2: {'met' if s['goal_ratio_met'] else 'NOT met'})  "
        f"worst loss {s['worst_loss_points']:+.2f} points (goal <= 1: {'met' if s['goal_loss_met'] else 'NOT met'})  "
        f"rotation error median {s['rotation_error_median_deg']:.1f} deg, max {s['rotation_error_max_deg']:.1f}  "
        f"pose+locate {s['pose_seconds_mean']:.2f} s"
    )


def kind_of(row: dict) -> str:
    """The target kind a row is summarised under: ``ict``, ``procedural_human``,
    ``procedural_cartoon`` or ``makehuman``."""
    return "ict" if row["kind"].startswith("ict") else row["kind"]


def plane_targets(seed: int) -> list:
    """The rotated procedural cartoons (the odd ones of :func:`synthetic`, turned as in
    :func:`run_seed`) and creatures of ``seed``."""
    from devkit.corpus import CREATURES, creature_labelled
    from devkit.procedural import procedural_head

    out = []
    for i in (1, 3, 5):
        mesh, truth = procedural_head(seed * 100 + i, "cartoon", subdivisions=5)
        face = LabelledFace("procedural_cartoon", f"procedural-cartoon-{seed}-{i}", mesh, truth)
        out.append(posed(face, seed * 1000 + 500 + i))
    for j, kind in enumerate(CREATURES):
        out.append(posed(creature_labelled(kind, seed * 100), seed * 1000 + 700 + j))
    return out


def run_planes(seeds: list[int]) -> dict:
    from facerig.method.pose import symmetry_plane

    rows = []
    for seed in seeds:
        for face in plane_targets(seed):
            t0 = time.process_time()
            plane = symmetry_plane(face.mesh)
            cpu = time.process_time() - t0
            error = float(np.degrees(np.arccos(min(1.0, abs(float(plane.normal @ face.rotation[0]))))))
            rows.append({"name": face.name, "kind": face.kind, "seed": seed, "error_deg": error, "cpu_s": cpu})
            print(f"{face.name:<28} plane error {error:6.2f} deg  cpu {cpu:.2f} s", flush=True)
    errors = np.array([r["error_deg"] for r in rows])
    summary = {
        "targets": len(rows),
        "error_median_deg": float(np.median(errors)),
        "error_max_deg": float(errors.max()),
        "over_3_deg": int((errors > 3.0).sum()),
        "cpu_mean_s": float(np.mean([r["cpu_s"] for r in rows])),
    }
    print(
        f"\n{summary['targets']} heads: plane error median {summary['error_median_deg']:.2f} deg, "
        f"max {summary['error_max_deg']:.2f}, {summary['over_3_deg']} over 3 deg; cpu {summary['cpu_mean_s']:.2f} s"
    )
    return {"rows": rows, "summary": summary}


def run_seed(seed: int, n_ict: int, n_syn: int, resolution: int, model, ict_ref, human, procedural) -> dict:
    from facerig import rig_face

    rows = []
    for i in range(n_ict):
        face = ict_labelled(model, seed, i, crop=("whole", "face")[i % 2])
        rows.append(run_target(rig_face, face, ict_ref, seed * 1000 + i, resolution))
        print(f"  {face.name} done", file=sys.stderr, flush=True)
    for j, face in enumerate(synthetic(seed, n_syn)):
        ref = procedural[face.kind.split("_")[1]] if face.kind.startswith("procedural") else human
        rows.append(run_target(rig_face, face, ref, seed * 1000 + 500 + j, resolution))
        print(f"  {face.name} done", file=sys.stderr, flush=True)
    groups = {k: summarize([r for r in rows if kind_of(r) == k]) for k in dict.fromkeys(map(kind_of, rows))}
    groups["synthetic"] = summarize([r for r in rows if kind_of(r) != "ict"])
    groups["all"] = summarize(rows)
    return {"role": seed_role(seed), "failed": groups["all"].get("failed", len(rows)), "rows": rows, "summary": groups}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--ict", type=int, default=12, help="ICT targets (default 12)")
    parser.add_argument("--synthetic", type=int, default=6, help="procedural targets (default 6)")
    parser.add_argument(
        "--seeds", default=f"{TUNING_SEED},{HELD_OUT_SEED}", help="comma-separated seeds (default: tuning, held out)"
    )
    parser.add_argument("--resolution", type=int, default=512)
    parser.add_argument("--quick", action="store_true", help="4 ICT and 2 synthetic targets")
    parser.add_argument("--json", type=Path, default=RESULTS / "pose.json")
    parser.add_argument("--planes", action="store_true", help="measure the symmetry plane only")
    parser.add_argument("--grid-starts", type=int, help="with --planes: facerig.method.pose.GRID_STARTS")
    args = parser.parse_args(argv)
    if args.planes:
        if args.grid_starts is not None:
            import facerig.method.pose as pose_module

            pose_module.GRID_STARTS = args.grid_starts
        seeds = [int(x) for x in args.seeds.split(",") if x]
        json_path = RESULTS / "pose-planes.json" if args.json == RESULTS / "pose.json" else args.json
        write_result(
            json_path,
            {"benchmark": "pose-planes", **run_planes(seeds)},
            {"seeds": seeds, "grid_starts": args.grid_starts},
        )
        print(f"wrote {json_path}")
        return 0
    n_ict, n_syn = (4, 2) if args.quick else (args.ict, args.synthetic)
    from devkit.procedural import procedural_reference
    from facerig.references.registry import load_reference

    model = ict_model(ict_model_path(__file__))
    ict_ref = ict_reference(model, "face")
    human = load_reference("human")
    procedural = {k: procedural_reference(None, k) for k in ("human", "cartoon")}
    seeds = {}
    for seed in (int(x) for x in args.seeds.split(",") if x):
        seeds[str(seed)] = run_seed(seed, n_ict, n_syn, args.resolution, model, ict_ref, human, procedural)
        print(f"\nseed {seed} ({seed_role(seed)})")
        print_rows(seeds[str(seed)]["rows"])
        print()
        for k, s in seeds[str(seed)]["summary"].items():
            print_summary(k, s)
    options = {"ict": n_ict, "synthetic": n_syn, "resolution": args.resolution}
    write_result(args.json, {"benchmark": "pose", "seeds": seeds}, options)
    print(f"\nwrote {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
