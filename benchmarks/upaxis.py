"""A head alone's up-axis convention: kept upright, found when exported Z up.

OBJ, PLY and STL declare no up axis and are read as Y up; a head alone exported Z up (facing -y)
is then seen from its crown unless :func:`facerig.method.convention.authored_frame` takes the
Z-up convention's frame. Each head of the stylized corpus (``benchmarks/stylized.py``: two of
each kind a seed) and the first accuracy targets of the seed (``benchmarks/accuracy.py``:
re-meshed ICT face crops and whole heads) is judged as the rig judges it (located, its symmetry
plane, judged against the built-in human), upright and turned Z up (+90 degrees about x), in a
file that declares Y up. An upright head must keep its file's frame, a turned one must be found
in the other convention. Every row carries the decision's inputs
(:class:`facerig.method.convention.AuthoredEvidence`, all of them, whether or not the rule
needed them) and the margins they leave against the rule's thresholds.

Usage::

    python benchmarks/upaxis.py                          # seeds 0, 2, 3 (tuning) and 1 (held out)
    python benchmarks/upaxis.py --seeds 0,2,3 --json tuning.json
    python benchmarks/upaxis.py --seeds 0 --per-kind 1 --accuracy-targets 2   # quick

Seeds: 0, 2 and 3 tune (as for ``benchmarks/stylized.py``); 1 is held out, reported beside
them and never chosen on. Writes ``benchmarks/results/upaxis.json``; asserts nothing.
"""

from __future__ import annotations

import argparse
import sys
import time
from dataclasses import asdict
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks.common import RESULTS, write_result  # noqa: E402
from devkit.corpus import KINDS, transformed  # noqa: E402

#: The stylized corpus's tuning seeds; :data:`HELD_OUT` is its reported one.
TUNING = (0, 2, 3)
HELD_OUT = 1
#: Y up and facing +z turned to Z up and facing -y (+90 degrees about x).
Z_UP = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])
VARIANTS = ("upright", "z_up")


def role(seed: int) -> str:
    return "tuning" if seed in TUNING else "held out" if seed == HELD_OUT else "other"


def heads(seed: int, per_kind: int, accuracy: int, kinds=KINDS) -> list:
    """The labelled heads of ``seed``: ``per_kind`` of each stylized kind, then the first
    ``accuracy`` accuracy targets."""
    from benchmarks.stylized import accuracy_targets, corpus

    return corpus(seed, per_kind, kinds) + (accuracy_targets(seed, accuracy) if accuracy else [])


def evidence(mesh, resolution: int):
    """The inputs of the rig's up-axis judgement of ``mesh`` (as :func:`facerig.method.headpose.target_pose`
    gathers them for a head alone), all of them, or None when a body was found under the head
    (its up decides)."""
    from facerig.method.convention import authored_evidence
    from facerig.method.headpose import pose_mesh, target_head
    from facerig.method.hypotheses import pose_scorer
    from facerig.method.pose import CHEAP_RESOLUTION, symmetry_planes
    from facerig.options import RigOptions
    from facerig.pluginmanager import get_registry
    from facerig.references.cache import reference_depth
    from facerig.references.registry import load_reference

    options = RigOptions(resolution=resolution)
    head = target_head(mesh, options)
    if head.up is not None:
        return None
    face = pose_mesh(head.mesh(mesh))
    restricted = face.restricted_to(options.depth_parts)
    planes = head.planes if head.is_whole and restricted is face and head.planes else symmetry_planes(restricted)
    judge = load_reference("human")
    score = pose_scorer(restricted, judge, options, get_registry().descriptors(), with_concave=True)
    coarse = reference_depth(judge, CHEAP_RESOLUTION, "face")
    return authored_evidence(restricted, mesh.up_axis, planes[0], coarse, score, complete=True)


def _finite(d: dict) -> dict:
    """``d`` with its infinite and NaN numbers as None (JSON has neither)."""
    return {k: v if not isinstance(v, float) or np.isfinite(v) else None for k, v in d.items()}


def margins(e) -> dict:
    """How far each of the rule's inputs lies from its threshold (positive: on the side that
    takes the other convention)."""
    from facerig.method.convention import (
        AUTHORED_CHEAP_RATIO,
        AUTHORED_CONCAVE_SHARE,
        AUTHORED_GAIN,
        NECK_VOTE,
        neck_vote,
    )

    return {
        "neck_vote": neck_vote(e),
        "neck_vote_threshold": NECK_VOTE,
        "gain": e.other_score - e.own_score - AUTHORED_GAIN,
        "framed_ratio": e.own_cheap / e.other_cheap if e.other_cheap > 0 else float("inf"),
        "framed_ratio_threshold": AUTHORED_CHEAP_RATIO,
        "concave_share": e.other_concave / e.own_concave if e.own_concave > 0 else float("inf"),
        "concave_share_threshold": AUTHORED_CONCAVE_SHARE,
    }


def measure(face, variant: str, resolution: int, seed: int) -> dict:
    from facerig.method.convention import takes_other_convention

    target = face if variant == "upright" else transformed(face, Z_UP, np.zeros(3))
    row = {"seed": seed, "role": role(seed), "name": face.name, "kind": face.kind, "variant": variant}
    t0 = time.perf_counter()
    try:
        e = evidence(target.mesh, resolution)
    except Exception as exc:  # a failure is reported, never dropped
        row["error"] = f"{type(exc).__name__}: {' '.join(str(exc).split())[:120]}"
        return row
    if e is None:
        row.update(decided="body", right=False)
        return row
    other = bool(takes_other_convention(e))
    row.update(
        decided="Z" if other else "Y",
        right=other == (variant == "z_up"),
        evidence=_finite({k: v for k, v in asdict(e).items() if k != "axis"}),
        margins=_finite(margins(e)),
        seconds=time.perf_counter() - t0,
    )
    return row


def summarize(rows: list[dict]) -> dict:
    out = {}
    for variant in VARIANTS:
        sel = [r for r in rows if r["variant"] == variant]
        out[variant] = {
            "n": len(sel),
            "right": sum(bool(r.get("right")) for r in sel),
            "failed": sum("error" in r for r in sel),
            "wrong": [r["name"] for r in sel if not r.get("right")],
        }
    return out


def print_table(doc: dict) -> None:
    print(f"\n{'seeds':<14} {'role':<9} {'upright kept':>13} {'Z-up found':>11}   missed")
    for label, cell in doc["summary"].items():
        up, z = cell["upright"], cell["z_up"]
        missed = [f"{n} (upright)" for n in up["wrong"]] + [f"{n} (Z up)" for n in z["wrong"]]
        print(
            f"{label:<14} {cell['role']:<9} {up['right']:>6} of {up['n']:<4} {z['right']:>4} of {z['n']:<4}   "
            + (", ".join(missed) or "-")
        )


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", default=",".join(str(s) for s in (*TUNING, HELD_OUT)))
    ap.add_argument("--resolution", type=int, default=512)
    ap.add_argument("--per-kind", type=int, default=2, help="heads of each stylized kind (default 2)")
    ap.add_argument("--accuracy-targets", type=int, default=6, help="accuracy targets of each seed (default 6)")
    ap.add_argument("--kinds", default=",".join(KINDS), help="comma-separated stylized kinds (default: all)")
    ap.add_argument("--json", type=Path, default=RESULTS / "upaxis.json")
    a = ap.parse_args(argv)
    seeds = [int(s) for s in a.seeds.split(",") if s]
    kinds = tuple(k for k in a.kinds.split(",") if k)
    rows = []
    for seed in seeds:
        for face in heads(seed, a.per_kind, a.accuracy_targets, kinds):
            for variant in VARIANTS:
                row = measure(face, variant, a.resolution, seed)
                rows.append(row)
                g = {k: float("nan") if v is None else v for k, v in row.get("margins", {}).items()}
                print(
                    f"  seed {seed} {face.name:<34} {variant:<8} -> {row.get('decided', row.get('error'))}"
                    f"{'' if row.get('right') else '  WRONG'}  gain {g.get('gain', float('nan')):+.3f} "
                    f"framed x{g.get('framed_ratio', float('nan')):.2f} concave x{g.get('concave_share', float('nan')):.2f} "
                    f"neck {g.get('neck_vote', float('nan')):+.2f}",
                    file=sys.stderr,
                    flush=True,
                )
    groups = {f"seed {s}": [s] for s in seeds}
    for label, members in (("tuning", TUNING), ("held out", (HELD_OUT,))):
        chosen = [s for s in seeds if s in members]
        if len(chosen) > 1:
            groups[f"{label} " + ",".join(map(str, chosen))] = chosen
    doc = {"benchmark": "upaxis", "resolution": a.resolution, "per_kind": a.per_kind}
    doc["accuracy_targets"] = a.accuracy_targets
    doc["summary"] = {
        label: {"role": role(members[0]), **summarize([r for r in rows if r["seed"] in members])}
        for label, members in groups.items()
    }
    doc["rows"] = rows
    print_table(doc)
    options = {"seeds": seeds, "resolution": a.resolution, "per_kind": a.per_kind, "kinds": list(kinds)}
    path = write_result(a.json, doc, {**options, "accuracy_targets": a.accuracy_targets})
    print(f"\nwrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
