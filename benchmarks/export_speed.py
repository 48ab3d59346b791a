"""Export speed: a 50k-vertex rig written as GLB, glTF, USDC, USDA and USDZ (and validated).

    python benchmarks/export_speed.py [--vertices 50000] [--repeat 3] [--transfer] [--seeds 0,5151]

Prints a table of the best of ``--repeat`` wall-clock times per format and writes them as JSON
(``benchmarks/results/export_speed.json``). The rig is a height-field face (a grid bent into a
half cylinder with a nose bump) with 21 joints and 8 smooth influences a vertex, like a
transferred rig; its joints are placed at random, once for each seed (the tuning seed and the
held-out one of :mod:`benchmarks.common`). An export that raises or writes a file that does not
validate counts as a failure (column ``failed``). With ``--transfer`` the built-in procedural
head (subdivision 6, about 46k vertices) is also rigged from the procedural human reference,
and its transfer time is set beside its GLB/USDC export times.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks.common import HELD_OUT_SEED, TUNING_SEED, seed_role, write_result  # noqa: E402
from facerig.conventions import FP_NAMES  # noqa: E402
from facerig.mesh import FaceMesh  # noqa: E402
from facerig.outputs.export import export_rig  # noqa: E402
from facerig.outputs.validate import validate_file  # noqa: E402
from facerig.result import LandmarkPairs, RigResult  # noqa: E402
from facerig.skinning.skeleton import star_skeleton  # noqa: E402
from facerig.skinning.weights import sparse_top_k  # noqa: E402


def grid_face(n_vertices: int, seed: int = 0) -> RigResult:
    side = int(np.ceil(np.sqrt(n_vertices)))
    u, v = np.meshgrid(np.linspace(-1, 1, side), np.linspace(-1, 1, side))
    x = 8 * np.sin(u * 1.3)
    y = 11 * v
    z = 8 * np.cos(u * 1.3) + 2.5 * np.exp(-(u**2 + (v + 0.1) ** 2) / 0.02)
    verts = np.column_stack([x.ravel(), y.ravel(), z.ravel()])
    ij = np.arange(side * side).reshape(side, side)
    a, b, c, d = ij[:-1, :-1].ravel(), ij[:-1, 1:].ravel(), ij[1:, :-1].ravel(), ij[1:, 1:].ravel()
    tris = np.concatenate([np.column_stack([a, b, d]), np.column_stack([a, d, c])])
    uv = np.column_stack([(u.ravel() + 1) / 2, (v.ravel() + 1) / 2])
    rng = np.random.default_rng(seed)
    fps = verts[rng.choice(len(verts), len(FP_NAMES), replace=False)]
    skeleton = star_skeleton([0, 0, 0], dict(zip(FP_NAMES, fps)))
    dist = np.linalg.norm(verts[:, None, :] - fps[None], axis=2)
    dense = np.column_stack([np.full(len(verts), 0.02), np.exp(-((dist / 4.0) ** 2))])
    z2, z3 = np.zeros((0, 2)), np.zeros((0, 3))
    return RigResult(
        mesh=FaceMesh(verts, tris, uv=uv, meters_per_unit=0.01),
        reference_name="benchmark",
        feature_points=dict(zip(FP_NAMES, fps)),
        joint_names=skeleton.names,
        joint_parents=skeleton.parents,
        joint_positions=skeleton.positions,
        weights=sparse_top_k(dense, 8),
        landmarks=LandmarkPairs(z2, z2, z3, z3, np.zeros(0, dtype=np.int32)),
    )


def best_of(repeat, fn):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def transfer_comparison(repeat: int) -> dict:
    from devkit.procedural import procedural_head, procedural_reference
    from facerig.rig import rig_face

    reference = procedural_reference(None, "human")
    head, _ = procedural_head(seed=3, subdivisions=6)
    t0 = time.perf_counter()
    result = rig_face(head, reference)
    t_rig = time.perf_counter() - t0
    with tempfile.TemporaryDirectory() as d:
        t_glb = best_of(repeat, lambda: export_rig(result, Path(d) / "face.glb"))
        t_usdc = best_of(repeat, lambda: export_rig(result, Path(d) / "face.usdc"))
    return {
        "vertices": head.n_vertices,
        "rig_face_s": round(t_rig, 3),
        "export_glb_s": round(t_glb, 4),
        "export_usdc_s": round(t_usdc, 4),
    }


FORMATS = ((".glb", 8), (".glb", 4), (".gltf", 8), (".usdc", 8), (".usda", 8), (".usdz", 8))


def measure_formats(rig, repeat: int) -> list[dict]:
    """Best-of-``repeat`` export time, size and validation of every format (failures kept)."""
    rows = []
    with tempfile.TemporaryDirectory() as d:
        for suffix, k in FORMATS:
            path = Path(d) / f"face{suffix}"
            row = {"format": suffix, "influences": k}
            try:
                row["export_s"] = best_of(repeat, lambda path=path, k=k: export_rig(rig, path, max_influences=k))
                row["bytes"] = sum(p.stat().st_size for p in Path(d).glob("face.*"))
                t0 = time.perf_counter()
                rep = validate_file(path)
                row.update(validate_s=time.perf_counter() - t0, valid=rep.ok, skipped=sorted(rep.skipped))
                if not rep.ok:
                    row["error"] = "invalid: " + "; ".join((rep.errors + rep.warnings)[:3])
            except Exception as exc:  # a failure is a result of the benchmark too
                row["error"] = f"{type(exc).__name__}: {exc}"
            rows.append(row)
            for p in Path(d).glob("face.*"):
                p.unlink()
    return rows


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--vertices", type=int, default=50_000)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--seeds", default=f"{TUNING_SEED},{HELD_OUT_SEED}", help="seeds of the joint placement")
    ap.add_argument("--transfer", action="store_true", help="also time rig_face on a 46k-vertex head, for comparison")
    ap.add_argument("--out", default=str(Path(__file__).resolve().parent / "results" / "export_speed.json"))
    args = ap.parse_args(argv)
    seeds = {}
    for seed in (int(x) for x in args.seeds.split(",") if x.strip()):
        rig = grid_face(args.vertices, seed)
        rows = measure_formats(rig, args.repeat)
        failed = sum("error" in r for r in rows)
        seeds[str(seed)] = {"role": seed_role(seed), "failed": failed, "rows": rows}
        print(
            f"\nseed {seed} ({seed_role(seed)}): export of a {rig.mesh.n_vertices}-vertex, "
            f"{rig.mesh.n_triangles}-triangle rig with {rig.n_joints} joints; {failed} failed"
        )
        print(f"{'format':8} {'infl':>4} {'export s':>9} {'MB':>7} {'validate s':>10} valid")
        for r in rows:
            if "export_s" not in r:
                print(f"{r['format']:8} {r['influences']:>4} FAILED {r['error']}")
                continue
            print(
                f"{r['format']:8} {r['influences']:>4} {r['export_s']:>9.3f} {r['bytes'] / 1e6:>7.2f} "
                f"{r.get('validate_s', float('nan')):>10.2f} {r.get('valid')}"
            )
    doc = {
        "benchmark": "export_speed",
        "vertices": rig.mesh.n_vertices,
        "triangles": rig.mesh.n_triangles,
        "joints": rig.n_joints,
        "failed_count_as": "a failure in the failed column (no time)",
        "seeds": seeds,
    }
    if args.transfer:
        doc["transfer"] = transfer_comparison(args.repeat)
        t = doc["transfer"]
        print(
            f"transfer of a {t['vertices']}-vertex procedural head: rig_face {t['rig_face_s']:.2f} s, "
            f"export GLB {t['export_glb_s']:.3f} s, USDC {t['export_usdc_s']:.3f} s"
        )
    options = {"vertices": args.vertices, "repeat": args.repeat, "transfer": args.transfer}
    out = write_result(args.out, doc, options)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
