"""Is a reference's feature-point error a bias or scatter? Per FP, on the accuracy benchmark's
targets.

Every target of :mod:`benchmarks.accuracy` (re-meshed ICT identities, scaled and translated,
never rotated) is rigged from one reference, and each FP's error vector (found less true) is
taken back to the ICT model's own frame and units (cm; x the subject's left, y up, z forward)
by undoing the target's scale. Over the targets of one group (face-only or whole head) the
table gives each FP's mean error vector (the bias: the same offset on every target, which is
what a feature point authored elsewhere than the convention puts it gives) and the spread
around it (the root-mean-square distance to the mean: what the registration adds target by
target). ``bias`` > ``spread`` marks a consistent offset.

Usage::

    python benchmarks/fp_bias.py --reference human --targets 12        # seed 0, JSON in results/
    python benchmarks/fp_bias.py --reference human --seeds 0,5151 --targets 24

Needs the ICT Face Model (as :mod:`benchmarks.accuracy`). Prints tables and writes a JSON file
(default ``benchmarks/results/fp_bias-REFERENCE.json``); it asserts nothing.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks.accuracy import TARGET_GROUPS, make_target, parse_seeds  # noqa: E402
from benchmarks.common import TUNING_SEED, seed_role, write_result  # noqa: E402
from devkit.datasets import ict_model, ict_model_path, ict_reference  # noqa: E402
from facerig.conventions import FP_NAMES  # noqa: E402


def offsets(rig, model, reference, seed: int, n: int, resolution: int, log=print) -> list[dict]:
    """Each target's FP error vectors in the ICT frame (cm), and its diagonal in cm."""
    rows = []
    for i in range(n):
        t = make_target(model, seed, i)
        try:
            result = rig(t.mesh, reference, resolution=resolution)
        except Exception as exc:  # a failure is reported, not raised
            log(f"  target {i}: FAILED {type(exc).__name__}: {exc}")
            continue
        off = {f: ((np.asarray(result.feature_points[f], float) - t.truth[f]) / t.scale).tolist() for f in FP_NAMES}
        rows.append(
            {"target": i, "group": t.group, "crop": t.crop, "diagonal_cm": t.mesh.diagonal / t.scale, "offset_cm": off}
        )
        log(f"  target {i} ({t.crop}) rigged")
    return rows


def bias_table(rows: list[dict]) -> dict:
    """Per FP: mean error vector (cm), its length, the spread around it and the mean error
    (cm and % of the mean diagonal), and which of bias and spread is larger."""
    diagonal = float(np.mean([r["diagonal_cm"] for r in rows]))
    out = {}
    for f in FP_NAMES:
        o = np.array([r["offset_cm"][f] for r in rows])
        m = o.mean(axis=0)
        spread = float(np.sqrt(((o - m) ** 2).sum(axis=1).mean()))
        bias = float(np.linalg.norm(m))
        err = float(np.linalg.norm(o, axis=1).mean())
        out[f] = {
            "mean_offset_cm": m.tolist(),
            "bias_cm": bias,
            "spread_cm": spread,
            "error_cm": err,
            "bias_pct": 100 * bias / diagonal,
            "spread_pct": 100 * spread / diagonal,
            "error_pct": 100 * err / diagonal,
            "kind": "bias" if bias > spread else "scatter",
        }
    return {"targets": len(rows), "diagonal_cm": diagonal, "fp": out}


def print_table(title: str, table: dict) -> None:
    print(f"\n{title} ({table['targets']} targets; cm of the ICT frame: x subject's left, y up, z forward)")
    print(
        f"{'FP':<15} {'dx':>6} {'dy':>6} {'dz':>6} {'bias':>6} {'spread':>6} {'bias%':>6} {'sprd%':>6} {'err%':>6}  kind"
    )
    for f, r in table["fp"].items():
        dx, dy, dz = r["mean_offset_cm"]
        print(
            f"{f:<15} {dx:>6.2f} {dy:>6.2f} {dz:>6.2f} {r['bias_cm']:>6.2f} {r['spread_cm']:>6.2f} "
            f"{r['bias_pct']:>6.2f} {r['spread_pct']:>6.2f} {r['error_pct']:>6.2f}  {r['kind']}"
        )


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--reference", default="human", help="a built-in name, a package, or ict:face / ict:whole")
    parser.add_argument("--targets", type=int, default=12, help="targets of each seed (default 12)")
    parser.add_argument("--seeds", type=parse_seeds, default=[TUNING_SEED])
    parser.add_argument("--resolution", type=int, default=512)
    parser.add_argument("--json", type=Path, default=None)
    args = parser.parse_args(argv)
    from facerig import rig_face
    from facerig.references.registry import resolve_reference

    model = ict_model(ict_model_path(__file__))
    if args.reference.startswith("ict:"):
        reference = ict_reference(model, args.reference.split(":", 1)[1])
    else:
        reference = resolve_reference(args.reference)[0]
    seeds = {}
    for seed in args.seeds:
        print(f"seed {seed} ({seed_role(seed)}):", file=sys.stderr)
        rows = offsets(
            rig_face, model, reference, seed, args.targets, args.resolution, log=lambda m: print(m, file=sys.stderr)
        )
        groups = {
            g: bias_table([r for r in rows if r["group"] == g])
            for g in TARGET_GROUPS
            if any(r["group"] == g for r in rows)
        }
        for g, table in groups.items():
            print_table(f"seed {seed}: {reference.name} -> {g}", table)
        seeds[str(seed)] = {"role": seed_role(seed), "groups": groups, "failed": args.targets - len(rows)}
    name = args.reference.replace(":", "-").replace("/", "_")
    path = args.json or Path(__file__).resolve().parent / "results" / f"fp_bias-{name}.json"
    config = {"reference": args.reference, "targets": args.targets, "seeds": args.seeds, "resolution": args.resolution}
    write_result(path, {"benchmark": "fp_bias", "seeds": seeds}, config)
    print(f"\nwrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
