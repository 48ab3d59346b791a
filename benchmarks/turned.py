"""Heads turned about their up in their files: facing +x, -z or -x instead of +z.

A file's axes are usually the face's, but not always: a head exported from a tool whose
forward is -z or +x faces that way in a file that says nothing of it. Such a head has its
symmetry plane on a file axis, as an upright head does, but the file's frame looks at its side
or its back. Each face of the stylized corpus (``benchmarks/stylized.py``: ICT identities and
caricatures, MakeHuman heads and exaggerated ones, the cartoon, procedural creatures) is rigged
as a user would (``--reference auto``, default options, no confidence floor) upright and turned
by 90, 180 and 270 degrees about +y (its up); the truth is turned with it.

A rig is right when it is within ``benchmarks.stylized.WRONG_PCT`` of its upright rig's error
plus one point and its pose within 20 degrees of the true one; ``refused`` counts rigs the
default confidence floor (``facerig.options.RigOptions.min_confidence``) would refuse, wrong
or not.

Usage::

    python benchmarks/turned.py [--seed 0] [--per-kind 1] [--resolution 512] [--kinds ict,cartoon]
        [--turns 0,90,180,270] [--json FILE]

``--bodies`` rigs whole characters instead: each head of ``benchmarks/locate.py`` on the
procedural upright and hunched bodies (``devkit.corpus.on_body``; the error over the head's
diagonal, as there), and the shared ``ogre_body``, ``beast_body`` and ``homer_body``, which carry
no truth: their turned rigs are measured against their upright rig turned (right within
:data:`SAME_PCT` of it, the pose within :data:`POSE_TOLERANCE_DEG` of its pose).

Seeds 0 and 2 are tuning sets (the rule for these heads, ``facerig.method.pose.turned_about_up``,
was made on the shared meshes ``igea.ply`` and ``ogre_head.obj`` turned, and checked on seed 0;
the front/back cue of ``facerig.method.convention.shape_facing`` and ``body_facing`` chosen on
seeds 0 and 2 and the shared meshes), seed 1 the reported one. Prints a table and writes JSON;
asserts nothing.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks.common import RESULTS, write_result  # noqa: E402
from benchmarks.stylized import WRONG_PCT, choose, corpus, rig_one  # noqa: E402
from devkit.corpus import KINDS, transformed  # noqa: E402

TURNS = (0, 90, 180, 270)
#: A turned rig within this many points of % of its upright one, and posed within
#: :data:`POSE_TOLERANCE_DEG`, counts as right.
SAME_PCT = 1.0
POSE_TOLERANCE_DEG = 20.0


def about_up(degrees: float) -> np.ndarray:
    t = np.radians(degrees)
    return np.array([[np.cos(t), 0.0, np.sin(t)], [0.0, 1.0, 0.0], [-np.sin(t), 0.0, np.cos(t)]])


SHARED_BODIES = ("ogre_body", "beast_body", "homer_body")


def bodies(seed: int) -> list:
    """The whole characters of ``--bodies``: ``(face, head diagonal or None)`` pairs, the
    procedural ones labelled, the shared ones (None) to be labelled by their upright rig."""
    from benchmarks.locate import KINDS as HEAD_KINDS
    from benchmarks.locate import head
    from devkit.clients import shared_file
    from devkit.corpus import LabelledFace, on_body
    from facerig.method.load import load_mesh

    out = []
    for kind in HEAD_KINDS:
        face = head(kind, seed)
        out += [(on_body(face, seed, hunched=h), face.mesh.diagonal) for h in (False, True)]
    for name in SHARED_BODIES:
        out.append((LabelledFace("shared", name, load_mesh(shared_file("data", "faces", f"{name}.obj")), {}), None))
    return out


def _labelled_by(face, row: dict, result_rotation):
    """``face`` (a shared character) with its upright rig's feature points and pose as its truth."""
    from devkit.corpus import LabelledFace

    truth = {k: np.asarray(v) for k, v in row.pop("feature_points").items()}
    return LabelledFace(face.kind, face.name, face.mesh, truth, np.asarray(result_rotation))


def measure(
    seed: int, per_kind: int, resolution: int, kinds, turns=TURNS, log=print, with_bodies: bool = False
) -> list[dict]:
    from facerig.options import RigOptions
    from facerig.references.registry import load_reference

    floor = RigOptions().min_confidence
    references = {n: load_reference(n) for n in ("human", "cartoon")}
    rows = []
    faces = bodies(seed) if with_bodies else [(f, f.mesh.diagonal) for f in corpus(seed, per_kind, kinds)]
    for face, head_diagonal in faces:
        upright = None
        for turn in (0, *[t for t in turns if t]):
            target = transformed(face, about_up(turn), np.zeros(3)) if turn else face
            keep = head_diagonal is None and turn == 0
            row = rig_one(target, choose(target.mesh, references), f"turned {turn}", resolution, keep_points=keep)
            if keep and "feature_points" in row:
                face = target = _labelled_by(face, row, row.pop("rotation"))
                row["mean_pct"], row["rotation_error_deg"] = 0.0, 0.0
            elif head_diagonal is not None and "mean_pct" in row:  # over the head's diagonal
                row["mean_pct"] *= target.mesh.diagonal / head_diagonal
            row["turn"] = turn
            if turn == 0:
                upright = row.get("mean_pct")
            pose_ok = row.get("rotation_error_deg", 180.0) <= POSE_TOLERANCE_DEG
            same = upright is not None and row.get("mean_pct", np.inf) <= max(upright + SAME_PCT, WRONG_PCT)
            row["right"] = bool(pose_ok and same and "error" not in row)
            row["refused"] = "error" in row or row.get("confidence", 0.0) < floor
            for bulky in ("fp_error", "signals", "fp_confidence"):  # the files stay short
                row.pop(bulky, None)
            rows.append(row)
            log(
                f"  {face.name:<32} {turn:>4} {row.get('mean_pct', float('nan')):6.2f} % "
                f"pose off {row.get('rotation_error_deg', float('nan')):6.1f} deg conf {row.get('confidence', float('nan')):.2f}"
                f"{'' if row['right'] else '  WRONG'}{'  refused' if row['refused'] else ''}"
            )
    return rows


def table(rows: list[dict], turns=TURNS) -> dict:
    out = {}
    for turn in turns:
        sel = [r for r in rows if r["turn"] == turn]
        out[str(turn)] = {
            "rigs": len(sel),
            "right": sum(r["right"] for r in sel),
            "wrong passed": sum(not r["right"] and not r["refused"] for r in sel),
            "refused": sum(r["refused"] for r in sel),
            "mean_pct": float(np.mean([r.get("mean_pct", r.get("baseline_pct", np.nan)) for r in sel]))
            if sel
            else None,
        }
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--per-kind", type=int, default=1)
    ap.add_argument("--resolution", type=int, default=512)
    ap.add_argument("--kinds", default=",".join(KINDS), help="comma separated (default: every kind)")
    ap.add_argument("--turns", default="0,90,180,270", help="degrees about +y, comma separated (0 is always rigged)")
    ap.add_argument("--bodies", action="store_true", help="whole characters instead of heads")
    ap.add_argument("--json", type=Path, help="default: benchmarks/results/turned[-bodies]-seed<SEED>.json")
    a = ap.parse_args(argv)
    kinds = tuple(k for k in a.kinds.split(",") if k)
    t0 = time.perf_counter()
    turns = tuple(sorted({0, *(int(t) for t in a.turns.split(",") if t)}))
    rows = measure(a.seed, a.per_kind, a.resolution, kinds, turns, with_bodies=a.bodies)
    summary = table(rows, turns)
    what = "whole characters" if a.bodies else "heads"
    print(f"\nseed {a.seed}, {a.resolution} px: {what} turned about their up in their files")
    print("| turn | rigs | right | wrong, passed | refused | mean FP error, % |")
    print("|---|---|---|---|---|---|")
    for turn, s in summary.items():
        print(f"| {turn} | {s['rigs']} | {s['right']} | {s['wrong passed']} | {s['refused']} | {s['mean_pct']:.2f} |")
    doc = {"benchmark": "turned", "seed": a.seed, "summary": summary, "rows": rows, "seconds": time.perf_counter() - t0}
    options = {
        "seed": a.seed,
        "per_kind": a.per_kind,
        "resolution": a.resolution,
        "kinds": list(kinds),
        "turns": list(turns),
        "bodies": a.bodies,
    }
    default = RESULTS / f"turned{'-bodies' if a.bodies else ''}-seed{a.seed}.json"
    write_result(a.json or default, doc, options)
    return 0


if __name__ == "__main__":
    sys.exit(main())
