"""Automatic reference selection on labelled sets: confusion table of human vs cartoon picks.

The labelled set (seeded, so every run is the same), measured at two seed offsets side by side:
0, the set the signature was tuned on, and :data:`benchmarks.common.HELD_OUT_SEED`, faces no
tuning has looked at:

- human: MakeHuman heads varied by random face-shape targets and expressions, re-meshed
  (needs the anny wheel, ``bash .ci/anny.sh``); ICT Face Model identities (random identity
  weights, the face part; needs ``../shared``); procedural human heads (``devkit.procedural``).
- cartoon: the same MakeHuman heads pushed into cartoons at a random strength (0.7-1.3);
  caricatures of ICT identities (eyes enlarged, nose shrunk, skull inflated by space warps);
  procedural cartoon heads. The first two are made by the very recipe of the built-in cartoon
  reference, so on their own they measure separation inside that generator.

Two checks outside that generator (held out, never tuned on):

- toon heads (``devkit.toon``): cartoons sculpted from primitives (skull, eyeballs, ball nose,
  snouts, ears) by a signed distance field, sharing no code, mesh or parameter with the
  cartoon reference's recipe;
- every real mesh of ``../shared/data/faces`` with the kind its README gives (a creature counts
  as a cartoon: the references are human and cartoon). The three whole characters are listed
  apart: finding the head on a whole body is not what selection does yet.

A face whose selection fails (an error instead of a pick) counts as a wrong pick; the
``failed`` columns say how many there were.

    python benchmarks/selection.py [--n 40] [--seed-offsets 0,5151] [--json benchmarks/results/selection.json]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks.common import HELD_OUT_SEED, TUNING_SEED, seed_role, write_result  # noqa: E402
from devkit.datasets import ict_model_path, shared_dir  # noqa: E402
from facerig.mesh import FaceMesh  # noqa: E402
from facerig.references.package import read_reference_package  # noqa: E402
from facerig.references.registry import list_references  # noqa: E402
from facerig.references.selection import choose_reference  # noqa: E402


def _warp(v, centre, amount, radius):
    d = v - centre
    g = np.exp(-0.5 * (d * d).sum(axis=1) / radius**2)
    return centre + d * (1.0 + np.outer(g, np.broadcast_to(amount, 3)))


def ict_faces(n, seed, caricature=False):
    """ICT identities (face + head parts), optionally pushed into caricatures."""
    path = ict_model_path(__file__)
    if not path.is_file():
        return []
    m = dict(np.load(path))
    a, b = m["part_tri_ranges"][0]  # the Face part (face, forehead, ears, front of the neck)
    tris = m["faces_tri"][a:b]
    lm = m["landmarks68"]
    rng = np.random.default_rng(seed)
    out = []
    for k in range(n):
        v = m["neutral"] + np.tensordot(rng.standard_normal(100), m["identity_deltas"], 1)
        v = v.astype(np.float64)
        if caricature:
            # the cartoon recipe of the built-in cartoon, on ICT's centimetres: big round eyes,
            # a small nose, an inflated skull, a small lower face
            s = rng.uniform(0.8, 1.2)
            for eye in (lm[36:42], lm[42:48]):
                v = _warp(v, v[eye].mean(0) - [0, 0, 0.8], s * np.array([0.6, 1.4, 0.5]), 2.0)
            v = _warp(v, v[lm[30]] - [0, 0.5, 1.5], -0.4 * s, 1.7)
            c = np.array([0.0, 3.4, 2.0])
            x = np.clip((v[:, 1] - 1.0) / 9.0, 0, 1)
            v = c + (v - c) * (1 + 0.16 * s * x * x * (3 - 2 * x))[:, None]
            pivot = np.array([0.0, 0.4, 6.0])
            x = np.clip((0.4 - v[:, 1]) / 4.5, 0, 1)
            v = pivot + (v - pivot) * (1 - np.outer(0.14 * s * x * x * (3 - 2 * x), [1.0, 0.6, 0.5]))
        keep = np.unique(tris)
        remap = np.full(len(v), -1)
        remap[keep] = np.arange(len(keep))
        out.append(FaceMesh(v[keep], remap[tris], source=f"ict-{'caricature' if caricature else 'identity'}-{k}"))
    return out


#: The real meshes: the kind of face each shows (../shared/data/faces/README.md; a creature
#: counts as a cartoon) and whether it is a whole character rather than a head.
REAL_FACES = {
    "igea.ply": ("human", False),
    "ogre_head.obj": ("cartoon", False),
    "homer_head.obj": ("cartoon", False),
    "ogre_body.obj": ("cartoon", True),
    "homer_body.obj": ("cartoon", True),
    "beast_body.obj": ("cartoon", True),
}


def real_faces():
    """``(file name, kind, whole body, mesh)`` of every real mesh present."""
    from facerig.method.load import load_mesh

    folder = shared_dir(__file__) / "data" / "faces"
    return [
        (name, kind, body, load_mesh(folder / name))
        for name, (kind, body) in REAL_FACES.items()
        if (folder / name).is_file()
    ]


def toon_faces(n, seed):
    from devkit.toon import toon_head

    return [toon_head(seed + k) for k in range(n)]


def makehuman_faces(n, seed, kind):
    from devkit.makehuman import AnnyWheel, default_wheel_path, synthetic_head

    wheel_path = default_wheel_path()
    if wheel_path is None:
        return []
    wheel = AnnyWheel(wheel_path)
    return [synthetic_head(wheel, seed + k, kind)[0] for k in range(n)]


def procedural_faces(n, seed, kind):
    try:
        from devkit.procedural import procedural_head
    except ImportError:
        return []
    return [procedural_head(seed + k, kind=kind, subdivisions=4)[0] for k in range(n)]


def pick(mesh, refs) -> dict:
    """The reference ``auto`` picks for ``mesh``, its kind and every candidate's similarity
    (``error`` instead when the selection fails)."""
    try:
        sel = choose_reference(mesh, refs)
    except Exception as exc:  # a failure is a result of the benchmark too
        return {"picked": None, "picked_kind": None, "error": f"{type(exc).__name__}: {exc}"}
    kind = next(c.kind for c in sel.scores if c.name == sel.chosen)
    return {"picked": sel.chosen, "picked_kind": kind, "similarity": {c.name: c.similarity for c in sel.scores}}


def labelled_sets(n: int, o: int) -> dict:
    """The labelled sources at seed offset ``o``: ``(label, source) -> maker``."""
    return {
        ("human", "makehuman"): lambda: makehuman_faces(n, 1000 + o, "human"),
        ("cartoon", "makehuman"): lambda: makehuman_faces(n, 2000 + o, "cartoon"),
        ("human", "ict"): lambda: ict_faces(n // 2, 3000 + o),
        ("cartoon", "ict caricature"): lambda: ict_faces(n // 2, 4000 + o, caricature=True),
        ("human", "procedural"): lambda: procedural_faces(n // 2, 5000 + o, "human"),
        ("cartoon", "procedural"): lambda: procedural_faces(n // 2, 6000 + o, "cartoon"),
    }


def score(rows: list[dict]) -> dict:
    """Correct picks, failures and accuracy (a failure counts as wrong) of labelled rows."""
    correct = sum(r["picked_kind"] == r["label"] for r in rows)
    failed = sum("error" in r for r in rows)
    return {"n": len(rows), "correct": correct, "failed": failed, "accuracy": correct / len(rows) if rows else None}


def measure_offset(n: int, o: int, refs, kinds) -> dict:
    rows = []
    t0 = time.perf_counter()
    for (label, source), make in labelled_sets(n, o).items():
        for mesh in make():
            rows.append({"source": source, "label": label, "mesh": mesh.source, **pick(mesh, refs)})
    dt = time.perf_counter() - t0
    by_source = {}
    for r in rows:
        by_source.setdefault(f"{r['label']} / {r['source']}", []).append(r)
    confusion = {
        lab: {k: sum(1 for r in rows if r["label"] == lab and r["picked_kind"] == k) for k in kinds}
        for lab in sorted({r["label"] for r in rows})
    }
    out = {"role": seed_role(o), "seconds": dt, **score(rows), "confusion": confusion}
    out["by_source"] = {k: score(v) for k, v in by_source.items()}
    out["rows"] = rows
    return out


def _pct(s: dict) -> str:
    return "-" if s.get("accuracy") is None else f"{100 * s['accuracy']:.1f} %"


def print_offset(o: int, m: dict, kinds) -> None:
    print(f"\n== seed offset {o} ({m['role']}): {m['n']} faces, {m['seconds']:.1f} s ==")
    print("confusion (rows: true kind, columns: kind of the picked reference)")
    print(f"{'':<10}" + "".join(f"{k:>10}" for k in kinds))
    for lab, row in m["confusion"].items():
        print(f"{lab:<10}" + "".join(f"{row[k]:>10}" for k in kinds))
    for src, sc in m["by_source"].items():
        print(f"  {src:<26} {sc['correct']:>3}/{sc['n']} correct, {sc['failed']} failed")
    print(f"accuracy {_pct(m)} ({m['failed']} failed, counted as wrong)")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=40, help="faces of each source and kind")
    ap.add_argument(
        "--seed-offsets",
        "--seed-offset",
        default=f"{TUNING_SEED},{HELD_OUT_SEED}",
        help=f"seed offsets of the labelled set, comma-separated (default {TUNING_SEED},{HELD_OUT_SEED}: the "
        "tuning set and the held-out one)",
    )
    ap.add_argument("--toons", type=int, default=40, help="toon heads (the independent cartoon set; 0: none)")
    ap.add_argument("--json", default=str(Path(__file__).resolve().parent / "results" / "selection.json"))
    a = ap.parse_args(argv)
    offsets = [int(x) for x in a.seed_offsets.split(",") if x.strip()]
    refs = [read_reference_package(e.path) for e in list_references()]
    kinds = sorted({r.kind for r in refs})
    print(f"references: {', '.join(f'{r.name} ({r.kind})' for r in refs)}")
    seeds = {}
    for o in offsets:
        seeds[str(o)] = measure_offset(a.n, o, refs, kinds)
        print_offset(o, seeds[str(o)], kinds)
    toon_rows = [
        {"source": "toon", "label": "cartoon", "mesh": m.source, **pick(m, refs)}
        for m in toon_faces(a.toons, HELD_OUT_SEED)
    ]
    toons = {**score(toon_rows), "rows": toon_rows}
    if toon_rows:
        print(
            f"\ntoon heads (devkit.toon, held out): {toons['correct']}/{toons['n']} picked a cartoon, {toons['failed']} failed"
        )
    real = []
    for name, label, body, mesh in real_faces():
        real.append({"mesh": name, "label": label, "whole_body": body, **pick(mesh, refs)})
    if real:
        print("\nreal meshes (../shared/data/faces; the whole bodies are listed, not counted)")
        for r in real:
            verdict = "FAILED" if "error" in r else ("ok" if r["picked_kind"] == r["label"] else "WRONG")
            scores = ", ".join(f"{k} {v:.3f}" for k, v in r.get("similarity", {}).items()) or r.get("error", "")
            body = " (whole body)" if r["whole_body"] else ""
            print(f"  {r['mesh']:<16} {r['label']:<8} picked {str(r['picked']):<8} {verdict:<6} {scores}{body}")
    heads = [r for r in real if not r["whole_body"]]
    doc = {
        "benchmark": "selection",
        "references": [{"name": r.name, "kind": r.kind} for r in refs],
        "failed_faces_count_as": "a wrong pick",
        "seeds": seeds,
        "toon_heads": toons,
        "real_meshes": {"heads": score(heads), "rows": real},
    }
    options = {"n": a.n, "seed_offsets": offsets, "toons": a.toons}
    out = write_result(a.json, doc, options)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
