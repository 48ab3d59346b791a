"""Animation from capture: time to animate a rig and the size of what is written.

    python benchmarks/animate.py [--rig FACE.glb] [--seconds 10] [--fps 60] [--repeat 3] [--seeds 0,5151]

Without ``--rig``, the built-in sample face is rigged first (``facerig demo``'s face, from the
``human`` reference: 52 ARKit shapes). For each seed a Live Link Face CSV of ``--seconds`` at
``--fps`` is written (blinks, jaw, smiles, a head turn, and seeded noise on every curve, as a
phone's tracking has), and ``facerig animate`` is timed (best of ``--repeat``) into GLB and
USDC; each output is validated (Khronos glTF-Validator, UsdValidation and facerig's checks).
The animated GLB's size is given with sparse morph targets (what facerig writes) and with dense
ones, beside the rig's own GLB. Prints a table and writes
``benchmarks/results/animate.json``.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
_NODE_MODULES = Path(__file__).resolve().parents[1] / ".tools" / "node" / "node_modules"
if "FACERIG_NODE_MODULES" not in os.environ and _NODE_MODULES.is_dir():  # as the tests find it
    os.environ["FACERIG_NODE_MODULES"] = str(_NODE_MODULES)

from benchmarks.common import HELD_OUT_SEED, TUNING_SEED, seed_role, write_result  # noqa: E402
from devkit.captures import performance, write_live_link_csv  # noqa: E402
from facerig.animate import animate_file  # noqa: E402
from facerig.capture import read_capture  # noqa: E402
from facerig.capture.retarget import retarget  # noqa: E402
from facerig.outputs.readback import read_rig  # noqa: E402
from facerig.outputs.validate import validate_file  # noqa: E402
from facerig.plugins.gltf import build_gltf  # noqa: E402


def sample_rig(folder: Path) -> Path:
    """The built-in sample face rigged from ``human`` (as ``facerig demo`` does), as a GLB."""
    import dataclasses

    from facerig import load_reference, rig_face
    from facerig.io.resources import data_dir
    from facerig.method.load import load_mesh
    from facerig.outputs.export import export_rig

    mesh = dataclasses.replace(load_mesh(data_dir("samples") / "face.ply"), meters_per_unit=1.0)
    result = rig_face(mesh, load_reference("human"), resolution=256)
    return export_rig(result, folder / "face.glb")[0]


def take(path: Path, seconds: float, fps: float, seed: int) -> Path:
    """A Live Link CSV: the devkit's performance repeated over ``seconds``, with noise."""
    times, base = performance(duration=2.0, fps=fps)
    n = int(round(seconds * fps)) + 1
    t = np.arange(n) / fps
    rng = np.random.default_rng(seed)
    from facerig.capture.curves import ARKIT_NAMES

    curves = {
        name: np.interp(t % 2.0, times, base.get(name, np.zeros_like(times))) for name in (*ARKIT_NAMES, "headYaw")
    }
    for name in ARKIT_NAMES:
        curves[name] = np.clip(curves[name] + np.abs(rng.normal(0, 0.02, n)), 0.0, 1.0)
    return write_live_link_csv(path, t, curves, fps=fps)


def best_of(repeat: int, fn) -> float:
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def measure(rig_path: Path, capture: Path, folder: Path, repeat: int) -> dict:
    rows = []
    for suffix in (".glb", ".usdc"):
        out = folder / f"anim{suffix}"
        row = {"format": suffix}
        try:
            row["animate_s"] = best_of(repeat, lambda out=out: animate_file(rig_path, capture, out))
            row["bytes"] = out.stat().st_size
            rep = validate_file(out, strict=True)
            row.update(valid=rep.ok, validators=rep.validators, problems=(rep.errors + rep.warnings)[:3])
            if not rep.ok:
                row["error"] = "invalid: " + "; ".join(row["problems"])
        except Exception as exc:  # a failure is a result of the benchmark too
            row["error"] = f"{type(exc).__name__}: {exc}"
        rows.append(row)
    rig = read_rig(rig_path)
    drive = retarget(read_capture(capture), rig)
    sizes = {}
    for sparse in (True, False):
        _, blob = build_gltf(rig, animation=drive.joints, shape_animation=drive.shapes, sparse=sparse)
        _, still = build_gltf(rig, sparse=sparse)
        sizes["sparse" if sparse else "dense"] = {"animated_buffer_bytes": len(blob), "rig_buffer_bytes": len(still)}
    failed = sum("error" in r for r in rows)
    return {"failed": failed, "rows": rows, "gltf_buffers": sizes, "frames": int(read_capture(capture).n_frames)}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rig", help="a rig facerig wrote (default: the built-in sample face, rigged)")
    ap.add_argument("--seconds", type=float, default=10.0)
    ap.add_argument("--fps", type=float, default=60.0)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--seeds", default=f"{TUNING_SEED},{HELD_OUT_SEED}", help="seeds of the take's noise")
    ap.add_argument("--out", default=str(Path(__file__).resolve().parent / "results" / "animate.json"))
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory(prefix="facerig-bench-") as d:
        d = Path(d)
        rig_path = Path(args.rig) if args.rig else sample_rig(d)
        rig = read_rig(rig_path)
        seeds = {}
        for seed in (int(x) for x in args.seeds.split(",") if x.strip()):
            capture = take(d / f"take{seed}.csv", args.seconds, args.fps, seed)
            result = measure(rig_path, capture, d, args.repeat)
            seeds[str(seed)] = {"role": seed_role(seed), **result}
            print(
                f"\nseed {seed} ({seed_role(seed)}): {result['frames']} frames, {len(rig.shapes)} shapes, "
                f"{rig.mesh.n_vertices} vertices"
            )
            print(f"{'format':7} {'animate s':>9} {'MB':>7} valid")
            for r in result["rows"]:
                if "error" in r and "animate_s" not in r:
                    print(f"{r['format']:7} FAILED {r['error']}")
                    continue
                print(f"{r['format']:7} {r['animate_s']:>9.2f} {r['bytes'] / 1e6:>7.2f} {r['valid']}")
            for kind, s in result["gltf_buffers"].items():
                print(
                    f"glTF buffer, {kind} morph targets: rig {s['rig_buffer_bytes'] / 1e6:.2f} MB, "
                    f"animated {s['animated_buffer_bytes'] / 1e6:.2f} MB"
                )
    doc = {
        "benchmark": "animate",
        "rig": str(args.rig or "built-in sample face rigged from human at resolution 256"),
        "vertices": rig.mesh.n_vertices,
        "triangles": rig.mesh.n_triangles,
        "shapes": len(rig.shapes),
        "seconds": args.seconds,
        "fps": args.fps,
        "failed_count_as": "a failure in the failed column (no time)",
        "seeds": seeds,
    }
    path = write_result(args.out, doc, vars(args))
    print(f"\nwrote {path}")


if __name__ == "__main__":
    main()
