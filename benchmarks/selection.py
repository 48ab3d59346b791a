"""Automatic reference selection on a labelled set: confusion table of human vs cartoon picks.

The labelled set (seeded, so every run is the same):

- human: MakeHuman heads varied by random face-shape targets and expressions, re-meshed
  (needs the anny wheel, ``bash .ci/anny.sh``); ICT Face Model identities (random identity
  weights, the face part; needs ``../shared``); procedural human heads (``devkit.procedural``).
- cartoon: the same MakeHuman heads pushed into cartoons at a random strength (0.7-1.3);
  caricatures of ICT identities (eyes enlarged, nose shrunk, skull inflated by space warps);
  procedural cartoon heads.

    python benchmarks/selection.py [--n 40] [--seed-offset 0] [--json benchmarks/results/selection.json]

``--seed-offset`` adds to every seed, to check a result on faces other than the default set.

The three real meshes of ``../shared/data/faces`` (no ground truth; their kind as the folder's
README gives it) are picked too and listed with their scores, outside the confusion table.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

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


#: The real meshes and the kind of face each shows (from ../shared/data/faces/README.md).
REAL_FACES = {"igea.ply": "human", "ogre_head.obj": "cartoon", "homer_head.obj": "cartoon"}


def real_faces():
    from facerig.method.load import load_mesh

    folder = shared_dir(__file__) / "data" / "faces"
    return [(REAL_FACES[name], load_mesh(folder / name)) for name in REAL_FACES if (folder / name).is_file()]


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
    """The reference ``auto`` picks for ``mesh``, its kind and every candidate's score."""
    sel = choose_reference(mesh, refs)
    kind = next(c.kind for c in sel.scores if c.name == sel.chosen)
    return {"picked": sel.chosen, "picked_kind": kind, "scores": sel.as_dict()["candidates"]}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=40, help="faces of each source and kind")
    ap.add_argument("--seed-offset", type=int, default=0, help="added to every seed (0: the default set)")
    ap.add_argument("--json", default="benchmarks/results/selection.json")
    a = ap.parse_args(argv)
    o = a.seed_offset
    refs = [read_reference_package(e.path) for e in list_references()]
    sets = {
        ("human", "makehuman"): lambda: makehuman_faces(a.n, 1000 + o, "human"),
        ("cartoon", "makehuman"): lambda: makehuman_faces(a.n, 2000 + o, "cartoon"),
        ("human", "ict"): lambda: ict_faces(a.n // 2, 3000 + o),
        ("cartoon", "ict caricature"): lambda: ict_faces(a.n // 2, 4000 + o, caricature=True),
        ("human", "procedural"): lambda: procedural_faces(a.n // 2, 5000 + o, "human"),
        ("cartoon", "procedural"): lambda: procedural_faces(a.n // 2, 6000 + o, "cartoon"),
    }
    kinds = sorted({r.kind for r in refs})
    rows = []
    t0 = time.perf_counter()
    for (label, source), make in sets.items():
        for mesh in make():
            rows.append({"source": source, "label": label, "mesh": mesh.source, **pick(mesh, refs)})
    dt = time.perf_counter() - t0
    if not rows:
        print("no labelled faces could be made (anny wheel, ../shared and devkit.procedural all missing)")
        return 0
    labels = sorted({r["label"] for r in rows})
    print(f"{len(rows)} faces, references: {', '.join(f'{r.name} ({r.kind})' for r in refs)}; {dt:.1f} s")
    print("\nconfusion (rows: true kind, columns: kind of the picked reference)")
    print(f"{'':<10}" + "".join(f"{k:>10}" for k in kinds))
    for lab in labels:
        print(
            f"{lab:<10}"
            + "".join(f"{sum(1 for r in rows if r['label'] == lab and r['picked_kind'] == k):>10}" for k in kinds)
        )
    print("\nper source")
    by = {}
    for r in rows:
        by.setdefault((r["label"], r["source"]), []).append(r["picked_kind"] == r["label"])
    for (lab, src), ok in by.items():
        print(f"  {lab:<8} {src:<16} {sum(ok):>3}/{len(ok)} correct")
    acc = float(np.mean([r["picked_kind"] == r["label"] for r in rows]))
    print(f"\naccuracy {100 * acc:.1f} %")
    real = []
    for label, mesh in real_faces():
        real.append({"mesh": Path(mesh.source).name, "label": label, **pick(mesh, refs)})
    if real:
        print("\nreal meshes (not in the table above)")
        for r in real:
            scores = ", ".join(f"{c['name']} {c['similarity']:.3f}" for c in r["scores"])
            print(
                f"  {r['mesh']:<16} {r['label']:<8} picked {r['picked']:<8} {'ok' if r['picked_kind'] == r['label'] else 'WRONG':<6} similarity: {scores}"
            )
    out = Path(a.json)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(
        json.dumps(
            {
                "accuracy": acc,
                "n": len(rows),
                "seed_offset": o,
                "seconds": round(dt, 1),
                "rows": rows,
                "real_meshes": real,
            },
            indent=1,
        )
        + "\n"
    )
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
