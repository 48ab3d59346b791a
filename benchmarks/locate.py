"""The head found on a whole character: labelled heads on procedural bodies, upright and hunched.

Each labelled head (procedural human and cartoon, procedural creatures with a snout, an ogre's
long lower face and a monkey's muzzle: :mod:`devkit.corpus`) is rigged alone and on two
procedural bodies (:func:`devkit.corpus.on_body`): an upright one (a neck under the head, arms
in T-pose) and a hunched one (the head thrust forward and sunk between the shoulders, the
trapezius rising behind the cheeks: the Beast's posture). Per target the table gives how the
head was found (:func:`facerig.method.locate.locate_head`): the share of the head's own
triangles in the region and of the body's, the true feature points (FP) whose surface lies in
the region, and the mean FP error of the rig in % of the head's bounding-box diagonal (the
same measure alone and on a body, so the columns compare). A rig that fails stays in the
means: it counts as the bounding-box baseline (the reference's feature points mapped by the
whole target's bounding box, what no registration gives), and the ``failed`` count says how
many there were.

Usage::

    python benchmarks/locate.py                 # 5 heads, seeds 0 and 5151, resolution 512
    python benchmarks/locate.py --quick         # 3 heads, seed 0, resolution 256
    python benchmarks/locate.py --seeds 1 --json out.json
    python benchmarks/locate.py --z-up          # every target turned Z up (facing -y), as a
                                                # Z-up export in a format that declares no axis

Seeds: the tuning seed (0) and the held-out one (5151, ``benchmarks/common.py``), reported
beside it and never tuned on. Writes ``benchmarks/results/locate.json``; asserts nothing.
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
    mean_counting_failures,
    mean_error,
    seed_role,
    write_result,
)
from devkit.corpus import LabelledFace, creature_labelled, on_body, transformed  # noqa: E402
from facerig.conventions import FP_NAMES  # noqa: E402

KINDS = ("procedural_human", "procedural_cartoon", "creature_snout", "creature_ogre", "creature_monkey")
QUICK_KINDS = ("procedural_human", "creature_snout", "creature_ogre")
BODIES = ("alone", "body", "hunched")
#: ``--z-up``: Y up and facing +z turned to Z up and facing -y (+90 degrees about x).
Z_UP = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])


def head(kind: str, seed: int) -> LabelledFace:
    from devkit.procedural import procedural_head

    if kind.startswith("procedural_"):
        mesh, truth = procedural_head(seed, kind.split("_")[1], subdivisions=5)
        return LabelledFace(kind, f"{kind}-{seed}", mesh, truth)
    return creature_labelled(kind, seed)


def measure(face: LabelledFace, body: str, reference, resolution: int, seed: int, z_up: bool = False) -> dict:
    from facerig.method.locate import locate_head
    from facerig.rig import rig_face

    target = face if body == "alone" else on_body(face, seed, hunched=body == "hunched")
    if z_up:  # the head's truth turned with it (the errors are distances: the same measure)
        target, face = transformed(target, Z_UP, np.zeros(3)), transformed(face, Z_UP, np.zeros(3))
    row = {"name": face.name, "kind": face.kind, "body": body}
    t0 = time.perf_counter()
    region = locate_head(target.mesh)
    n = face.mesh.n_triangles
    _, nearest = face.mesh.centroid_tree.query(np.array([face.truth[k] for k in FP_NAMES]))
    row.update(
        method=region.method,
        head_found=float(region.triangles[:n].mean()),
        body_found=float(region.triangles[n:].mean()) if target.mesh.n_triangles > n else 0.0,
        fp_in_region=int(region.triangles[nearest].sum()),
        locate_seconds=time.perf_counter() - t0,
    )
    row["baseline_pct"] = mean_error(bbox_feature_points(target.mesh, reference), face.truth, face.mesh.diagonal)
    try:
        result = rig_face(
            target.mesh, reference, resolution=resolution, min_confidence=0.0, require_face=False, shapes="none"
        )
    except Exception as exc:  # a failure is reported, never dropped
        row["error"] = f"{type(exc).__name__}: {' '.join(str(exc).split())[:120]}"
        return row
    row["mean_pct"] = mean_error(result.feature_points, face.truth, face.mesh.diagonal)
    row["confidence"] = result.confidence.overall
    row["seconds"] = time.perf_counter() - t0
    return row


def summarize(rows: list[dict]) -> dict:
    out = {}
    for body in BODIES:
        sel = [r for r in rows if r["body"] == body]
        ok = [r for r in sel if "mean_pct" in r]
        out[body] = {
            "targets": len(sel),
            "failed": len(sel) - len(ok),
            "mean_pct": mean_counting_failures(sel),
            "head_found_min": float(min(r["head_found"] for r in sel)) if sel else None,
            "body_found_max": float(max(r["body_found"] for r in sel)) if sel else None,
            "fp_in_region_min": int(min(r["fp_in_region"] for r in sel)) if sel else None,
        }
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", default=f"{TUNING_SEED},{HELD_OUT_SEED}")
    ap.add_argument("--resolution", type=int, default=512)
    ap.add_argument("--reference", default="human", help="a reference name or folder, or 'procedural'")
    ap.add_argument("--quick", action="store_true", help="3 heads, the tuning seed, resolution 256")
    ap.add_argument("--json", default=None, help=f"default {RESULTS / 'locate.json'}")
    ap.add_argument("--z-up", action="store_true", help="turn every target Z up (facing -y) before rigging")
    a = ap.parse_args(argv)
    seeds = [TUNING_SEED] if a.quick else [int(s) for s in a.seeds.split(",")]
    resolution = 256 if a.quick else a.resolution
    kinds = QUICK_KINDS if a.quick else KINDS
    if a.reference == "procedural":
        from devkit.procedural import procedural_reference

        reference = procedural_reference(None, "human", subdivisions=4, name="procedural")
    else:
        from facerig import load_reference

        reference = load_reference(a.reference)
    doc = {"benchmark": "locate", "resolution": resolution, "reference": a.reference, "z_up": a.z_up, "seeds": {}}
    for seed in seeds:
        rows = [measure(head(k, seed), b, reference, resolution, seed, a.z_up) for k in kinds for b in BODIES]
        turned = ", turned Z up" if a.z_up else ""
        print(f"seed {seed} ({seed_role(seed)}), reference {a.reference}, resolution {resolution}{turned}")
        print(
            f"{'target':24} {'body':8} {'method':10} {'head':>5} {'body':>5} {'FP in':>5} {'FP err %':>8} {'conf':>5}"
        )
        for r in rows:
            err = f"{r['mean_pct']:8.2f}" if "mean_pct" in r else f"{'failed':>8}"
            conf = f"{r['confidence']:5.2f}" if "confidence" in r else f"{'-':>5}"
            print(
                f"{r['name']:24} {r['body']:8} {r['method']:10} {r['head_found']:5.2f} {r['body_found']:5.2f} "
                f"{r['fp_in_region']:5d} {err} {conf}"
            )
        summary = summarize(rows)
        for body, s in summary.items():
            mean = "-" if s["mean_pct"] is None else f"{s['mean_pct']:.2f} %"
            print(
                f"  {body:8} mean FP error {mean} ({s['failed']} failed of {s['targets']}); head found >= "
                f"{s['head_found_min']:.2f}, body <= {s['body_found_max']:.2f}, FP in region >= {s['fp_in_region_min']}"
            )
        doc["seeds"][str(seed)] = {"role": seed_role(seed), "summary": summary, "rows": rows}
    options = {"seeds": seeds, "resolution": resolution, "reference": a.reference, "kinds": list(kinds), "z_up": a.z_up}
    print(f"wrote {write_result(a.json or RESULTS / 'locate.json', doc, options)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
