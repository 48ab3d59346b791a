"""Export speed: a 50k-vertex rig written as GLB, glTF, USDC, USDA and USDZ (and validated).

    python benchmarks/export_speed.py [--vertices 50000] [--repeat 3] [--transfer] [--out benchmarks/results/export_speed.json]

Prints a table of the best of ``--repeat`` wall-clock times per format and writes them as JSON.
The rig is a height-field face (a grid bent into a half cylinder with a nose bump) with 21
joints and 8 smooth influences a vertex, like a transferred rig. With ``--transfer`` the
built-in procedural head (subdivision 6, about 46k vertices) is also rigged from the
procedural human reference, and its transfer time is set beside its GLB/USDC export times.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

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


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--vertices", type=int, default=50_000)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--transfer", action="store_true", help="also time rig_face on a 46k-vertex head, for comparison")
    ap.add_argument("--out", default=str(Path(__file__).resolve().parent / "results" / "export_speed.json"))
    args = ap.parse_args(argv)
    rig = grid_face(args.vertices)
    rows = []
    with tempfile.TemporaryDirectory() as d:
        for suffix, k in ((".glb", 8), (".glb", 4), (".gltf", 8), (".usdc", 8), (".usda", 8), (".usdz", 8)):
            path = Path(d) / f"face{suffix}"
            t = best_of(args.repeat, lambda path=path, k=k: export_rig(rig, path, max_influences=k))
            size = sum(p.stat().st_size for p in Path(d).glob("face.*"))
            tv = best_of(1, lambda path=path: validate_file(path))
            rep = validate_file(path)
            rows.append(
                {
                    "format": suffix,
                    "influences": k,
                    "export_s": round(t, 4),
                    "bytes": size,
                    "validate_s": round(tv, 3),
                    "valid": rep.ok,
                    "skipped": sorted(rep.skipped),
                }
            )
            for p in Path(d).glob("face.*"):
                p.unlink()
    print(f"export of a {rig.mesh.n_vertices}-vertex, {rig.mesh.n_triangles}-triangle rig with {rig.n_joints} joints")
    print(f"{'format':8} {'infl':>4} {'export s':>9} {'MB':>7} {'validate s':>10} valid")
    for r in rows:
        print(
            f"{r['format']:8} {r['influences']:>4} {r['export_s']:>9.3f} {r['bytes'] / 1e6:>7.2f} {r['validate_s']:>10.2f} {r['valid']}"
        )
    doc = {"vertices": rig.mesh.n_vertices, "triangles": rig.mesh.n_triangles, "joints": rig.n_joints, "rows": rows}
    if args.transfer:
        doc["transfer"] = transfer_comparison(args.repeat)
        t = doc["transfer"]
        print(
            f"transfer of a {t['vertices']}-vertex procedural head: rig_face {t['rig_face_s']:.2f} s, "
            f"export GLB {t['export_glb_s']:.3f} s, USDC {t['export_usdc_s']:.3f} s"
        )
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(doc, indent=1) + "\n")
    print(f"written {out}")


if __name__ == "__main__":
    main()
