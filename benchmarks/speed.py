"""Speed and memory at scan scale: ``facerig rig`` per stage, against the I/O floor.

    python benchmarks/speed.py [--quick] [--sizes 2k,10k,25k,100k,300k,1500k]
                               [--resolutions 256,512,1024] [--repeat 3] [--out PATH]

The targets are one real scan, ``../shared/data/faces/igea.ply`` (268k triangles), brought to
each size with MeshLab's quadric edge-collapse decimation (through pymeshlab) and, above the
scan's own count, 1-to-4 midpoint subdivision of a decimated copy (trimesh): 300k is 75k
subdivided once, 1.5M is 94k subdivided twice. They are made once into a temporary folder
(never into the repository).

Each case runs in a fresh Python process (its peak RSS is its own): ``rig_file`` of the target
with the built-in human reference into a GLB, every stage timed by the exclusive time of the
functions it is made of (reference: the reference's resolution, with the first imports of the
libraries it needs; load: the asset read by ``load_target``; repair; orient; pose: the head's
region and the pose search; depth, descriptors, watershed, register, refine when the method has
it, transfer, shapes; rules: the feature-point rules after the registration; export; report,
with the signals of its confidence; ``other`` is the rest: mostly the imports no stage makes,
``facerig.rig``'s and the outputs' libraries, and the checks of the plan). The I/O floor, in its own fresh process, loads the same file with trimesh and
writes the same GLB with pygltflib and nothing else: positions, normals, indices, the same
number of joints and influences, the same morph targets as sparse accessors of the same sizes
(zeros). Times are the median of ``--repeat`` runs; peak RSS the largest. The table gives the
ratio of the rig to the floor and the log-log slope of the rig's time against the triangle
count from 100k to 1.5M (a least-squares line through the sizes in that range). Sizes above
``--large-above`` (default 300k) run ``--large-repeat`` times (default 1): a 1.5M-triangle case
takes minutes.

Writes ``benchmarks/results/speed.json`` with the provenance of :mod:`benchmarks.common` (its
options say which sizes and resolutions ran). ``--before OLD.json`` keeps the rows of an earlier
run (another checkout's, say) beside the new ones, for the README's before/after columns.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

SCAN = ROOT.parent / "shared" / "data" / "faces" / "igea.ply"
SIZES = (2_000, 10_000, 25_000, 100_000, 300_000, 1_500_000)
RESOLUTIONS = (256, 512, 1024)
QUICK_SIZES = (25_000, 100_000, 1_500_000)
QUICK_RESOLUTIONS = (512,)
#: Above the scan's own triangle count a target is a decimated copy subdivided this many times.
SUBDIVIDED = {300_000: (75_000, 1), 1_500_000: (94_000, 2)}
STAGES = (
    "reference",
    "load",
    "repair",
    "orient",
    "pose",
    "depth",
    "descriptors",
    "watershed",
    "register",
    "refine",
    "transfer",
    "shapes",
    "rules",
    "export",
    "report",
    "other",
)
#: The rules that move single feature points after the registration (:mod:`facerig.method.rules`).
RULES = (
    "eyes_on_opening",
    "jaw_on_outline",
    "jaw_off_front",
    "corners_on_mouth_line",
    "nose_tip_on_peak",
    "brows_on_crest",
    "brows_off_front",
    "chin_on_front",
)
#: The issue's targets: the rig within this many times the I/O floor, per size.
RATIO_TARGETS = {25_000: 3.0, 100_000: 3.0, 1_500_000: 4.0}
RSS_TARGET_MB = {1_500_000: 1536.0}
SLOPE_RANGE = (100_000, 1_500_000)
SLOPE_TARGET = 1.0


def size_label(n: int) -> str:
    return f"{n / 1e6:g}M" if n >= 1_000_000 else f"{n // 1000}k"


def parse_size(text: str) -> int:
    text = text.strip().lower()
    scale = {"k": 1_000, "m": 1_000_000}.get(text[-1:], 1)
    return int(float(text[:-1] if scale > 1 else text) * scale)


# -- targets ---------------------------------------------------------------------------------


def target_path(n: int, folder: Path) -> Path:
    """The scan at ``n`` triangles (made once into ``folder``)."""
    path = folder / f"igea_{size_label(n)}.ply"
    if path.exists():
        return path
    import pymeshlab
    import trimesh

    base, times = SUBDIVIDED.get(n, (n, 0))
    ms = pymeshlab.MeshSet()
    ms.load_new_mesh(str(SCAN))
    ms.meshing_decimation_quadric_edge_collapse(
        targetfacenum=base, preservetopology=False, optimalplacement=True, autoclean=True
    )
    m = ms.current_mesh()
    v, f = m.vertex_matrix(), m.face_matrix()
    for _ in range(times):
        v, f = trimesh.remesh.subdivide(v, f)
    tmp = path.with_suffix(".tmp.ply")
    trimesh.Trimesh(v, f, process=False).export(str(tmp))
    os.replace(tmp, path)
    return path


# -- one case, in its own process --------------------------------------------------------------


def peak_rss_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def cpu_seconds() -> float:
    r = resource.getrusage(resource.RUSAGE_SELF)
    return r.ru_utime + r.ru_stime


class StageClock:
    """Exclusive time per stage: a wrapped function's time, less that of the wrapped functions
    it calls, goes to its stage."""

    def __init__(self):
        self.seconds = dict.fromkeys(STAGES, 0.0)
        self.rss_mb = dict.fromkeys(STAGES, 0.0)
        self.stack: list[list] = []

    def wrap(self, module, name: str, stage: str) -> None:
        fn = getattr(module, name, None)
        if fn is None:
            return

        def timed(*args, **kwargs):
            frame = [stage, time.perf_counter(), 0.0]
            self.stack.append(frame)
            try:
                return fn(*args, **kwargs)
            finally:
                self.stack.pop()
                spent = time.perf_counter() - frame[1]
                self.seconds[stage] += spent - frame[2]
                self.rss_mb[stage] = max(self.rss_mb[stage], peak_rss_mb())
                if self.stack:
                    self.stack[-1][2] += spent

        setattr(module, name, timed)

    def wrap_all(self, modules, name: str, stage: str) -> None:
        for module in modules:
            self.wrap(module, name, stage)


def instrument() -> StageClock:
    import importlib

    import facerig.method.framing as framing
    import facerig.method.headpose as headpose
    import facerig.method.hypotheses as hypotheses
    import facerig.method.load as load
    import facerig.method.register as register
    import facerig.method.repair as repair
    import facerig.method.rig_transfer as rig_transfer
    import facerig.method.shape_transfer as shape_transfer
    import facerig.method.symmetry as symmetry
    import facerig.method.weight_transfer as weights
    import facerig.outputs.export as export
    import facerig.quality as quality
    import facerig.report as report
    import facerig.rig as rig

    ingest = importlib.import_module("facerig.ingest")  # the module: the package's attribute of that name is a function
    clock = StageClock()
    # the rig's stages and the modules they call from: a name is looked up where it is called
    rig_modules = (rig, hypotheses, headpose, framing, symmetry, rig_transfer, weights, shape_transfer, quality)
    clock.wrap(ingest, "resolve", "reference")  # the reference's package (and the first imports of scipy, trimesh)
    clock.wrap(repair, "repair_mesh", "repair")
    for name in ("load_target", "load_mesh"):  # rig_file reads the whole asset (load_target)
        clock.wrap(load, name, "load")
    for name in ("orientation", "canonical_mesh"):
        clock.wrap_all(rig_modules, name, "orient")
    for name in ("target_head", "head_pose", "posed_target"):  # the head's region and its pose search
        clock.wrap_all(rig_modules, name, "pose")
    for name in ("reference_depth", "frame_candidates", "render_depth", "frontal_depth"):
        clock.wrap_all(rig_modules, name, "depth")
    clock.wrap(register, "segmented", "descriptors")
    clock.wrap(register, "watershed_basins", "watershed")
    for name in ("register", "eye_pit_landmarks"):
        clock.wrap_all(rig_modules, name, "register")
    for name in ("refine", "refine_registration", "dense_refinement"):
        clock.wrap_all(rig_modules, name, "refine")
    transfer = ("fit_warp", "transfer_rig", "dense_registration", "refined_dense_registration", "refined_rig")
    for name in (*transfer, "transfer_weights", "measure_quality"):
        clock.wrap_all(rig_modules, name, "transfer")
    clock.wrap_all(rig_modules, "transfer_reference_shapes", "shapes")
    for name in RULES:
        clock.wrap_all(rig_modules, name, "rules")
    clock.wrap(export, "export_rig", "export")
    clock.wrap(report, "build_report", "report")
    clock.wrap_all(rig_modules, "face_signals", "report")  # the signals of the report's confidence
    return clock


def run_rig(path: Path, resolution: int, out_dir: Path) -> dict:
    clock = instrument()
    from facerig.ingest import rig_file

    t0, c0 = time.perf_counter(), cpu_seconds()
    rigged = rig_file(path, [out_dir / "rig.glb"], reference="human", resolution=resolution)
    total, cpu = time.perf_counter() - t0, cpu_seconds() - c0
    seconds = clock.seconds
    seconds["other"] += total - sum(seconds.values())
    result = rigged.result
    if "refine" in result.timings and seconds["refine"] == 0.0:
        # a refinement this harness does not know by name: the method's own timing
        seconds["refine"] = result.timings["refine"]
        seconds["transfer"] -= min(seconds["transfer"], result.timings["refine"])
    shapes = result.shapes
    moved = [] if shapes is None else [int(np.any(d != 0, axis=1).sum()) for d in shapes.deltas]
    return {
        "total": total,
        "cpu": cpu,
        "stages": seconds,
        "peak_rss_mb_by_stage_end": clock.rss_mb,
        "vertices": result.mesh.n_vertices,
        "triangles": result.mesh.n_triangles,
        "joints": len(result.joint_names),
        "influences": int(np.diff(result.weights.indptr).max()),
        "moved": moved,
        "fp": {k: [float(x) for x in v] for k, v in result.feature_points.items()},
    }


def run_floor(path: Path, layout: dict, out_dir: Path) -> dict:
    """Load with trimesh and write the rig's GLB layout with pygltflib: nothing else."""
    import pygltflib as gl
    import trimesh

    t0, c0 = time.perf_counter(), cpu_seconds()
    mesh = trimesh.load(str(path), process=False)
    v = np.asarray(mesh.vertices, dtype=np.float32)
    n = np.asarray(mesh.vertex_normals, dtype=np.float32)
    f = np.asarray(mesh.faces, dtype=np.uint32)
    blob = bytearray()
    views, accessors = [], []

    def add(data: bytes, count: int, kind: str, component: int) -> int:
        blob.extend(b"\0" * (-len(blob) % 4))
        views.append(gl.BufferView(buffer=0, byteOffset=len(blob), byteLength=len(data)))
        blob.extend(data)
        accessors.append(gl.Accessor(bufferView=len(views) - 1, componentType=component, count=count, type=kind))
        return len(accessors) - 1

    attrs = {
        "POSITION": add(v.tobytes(), len(v), gl.VEC3, gl.FLOAT),
        "NORMAL": add(n.tobytes(), len(v), gl.VEC3, gl.FLOAT),
    }
    accessors[0].min, accessors[0].max = v.min(0).tolist(), v.max(0).tolist()
    for s in range(-(-layout["influences"] // 4)):
        attrs[f"JOINTS_{s}"] = add(np.zeros((len(v), 4), np.uint8).tobytes(), len(v), gl.VEC4, gl.UNSIGNED_BYTE)
        w = np.zeros((len(v), 4), np.float32)
        w[:, 0] = 1.0 if s == 0 else 0.0
        attrs[f"WEIGHTS_{s}"] = add(w.tobytes(), len(v), gl.VEC4, gl.FLOAT)
    ind = add(f.tobytes(), f.size, gl.SCALAR, gl.UNSIGNED_INT)
    targets = []
    for count in layout["moved"]:
        count = max(int(count), 1)
        iv = len(views)
        blob.extend(b"\0" * (-len(blob) % 4))
        views.append(gl.BufferView(buffer=0, byteOffset=len(blob), byteLength=4 * count))
        blob.extend(np.arange(count, dtype=np.uint32).tobytes())
        views.append(gl.BufferView(buffer=0, byteOffset=len(blob), byteLength=12 * count))
        blob.extend(np.zeros((count, 3), np.float32).tobytes())
        acc = gl.Accessor(componentType=gl.FLOAT, count=len(v), type=gl.VEC3, min=[0.0] * 3, max=[0.0] * 3)
        acc.sparse = gl.Sparse(
            count=count,
            indices=gl.AccessorSparseIndices(bufferView=iv, componentType=gl.UNSIGNED_INT),
            values=gl.AccessorSparseValues(bufferView=iv + 1),
        )
        accessors.append(acc)
        targets.append(gl.Attributes(POSITION=len(accessors) - 1))
    joints = layout["joints"]
    ibm = np.tile(np.eye(4, dtype=np.float32).ravel(), joints)
    ibm_acc = add(ibm.tobytes(), joints, gl.MAT4, gl.FLOAT)
    prim = gl.Primitive(attributes=gl.Attributes(**attrs), indices=ind, targets=targets or None)
    doc = gl.GLTF2(
        scene=0,
        scenes=[gl.Scene(nodes=[0, 1])],
        nodes=[gl.Node(mesh=0, skin=0)] + [gl.Node(name=f"j{j}") for j in range(joints)],
        meshes=[gl.Mesh(primitives=[prim], weights=[0.0] * len(targets) or None)],
        skins=[gl.Skin(joints=list(range(1, joints + 1)), inverseBindMatrices=ibm_acc)],
        accessors=accessors,
        bufferViews=views,
        buffers=[gl.Buffer(byteLength=len(blob))],
    )
    doc.set_binary_blob(bytes(blob))
    doc.save_binary(str(out_dir / "floor.glb"))
    return {"total": time.perf_counter() - t0, "cpu": cpu_seconds() - c0}


def case_main(args) -> None:
    with tempfile.TemporaryDirectory() as tmp:
        if args.case == "floor":
            out = run_floor(Path(args.target), json.loads(args.layout), Path(tmp))
        else:
            out = run_rig(Path(args.target), args.resolution, Path(tmp))
    out["peak_rss_mb"] = peak_rss_mb()
    print(json.dumps(out))


def in_subprocess(*argv: str) -> dict:
    env = {**os.environ, "PYTHONHASHSEED": "0"}
    proc = subprocess.run([sys.executable, __file__, *argv], capture_output=True, text=True, env=env)
    if proc.returncode != 0:
        raise RuntimeError(f"case {argv} failed:\n{proc.stderr[-3000:]}")
    return json.loads(proc.stdout.strip().splitlines()[-1])


# -- the whole run -------------------------------------------------------------------------------


def median_case(runs: list[dict]) -> dict:
    out = {"total": float(np.median([r["total"] for r in runs])), "runs": [r["total"] for r in runs]}
    out["cpu"] = float(np.median([r["cpu"] for r in runs]))
    out["peak_rss_mb"] = float(max(r["peak_rss_mb"] for r in runs))
    if "stages" in runs[0]:
        out["stages"] = {s: float(np.median([r["stages"][s] for r in runs])) for s in STAGES}
        out["peak_rss_mb_by_stage_end"] = runs[0]["peak_rss_mb_by_stage_end"]
    return out


def slope(rows: list[dict], resolution: int) -> float | None:
    lo, hi = SLOPE_RANGE
    pts = [(r["triangles"], r["rig"]["total"]) for r in rows if r["resolution"] == resolution]
    pts = [(n, t) for n, t in pts if lo <= n <= hi * 1.01]
    if len(pts) < 2 or max(n for n, _ in pts) < hi:
        return None
    x, y = np.log([p[0] for p in pts]), np.log([p[1] for p in pts])
    return float(np.polyfit(x, y, 1)[0])


def measure(sizes, resolutions, repeat: int, folder: Path, large_above=None, large_repeat: int = 1) -> list[dict]:
    rows = []
    for n in sizes:
        path = target_path(n, folder)
        runs_of = repeat if large_above is None or n <= large_above else max(1, min(repeat, large_repeat))
        for res in resolutions if not isinstance(resolutions, dict) else resolutions.get(n, ()):
            runs = [
                in_subprocess("--case", "rig", "--target", str(path), "--resolution", str(res)) for _ in range(runs_of)
            ]
            layout = {k: runs[0][k] for k in ("joints", "influences", "moved")}
            floors = [in_subprocess("--case", "floor", "--target", str(path), "--layout", json.dumps(layout))]
            floors += [
                in_subprocess("--case", "floor", "--target", str(path), "--layout", json.dumps(layout))
                for _ in range(runs_of - 1)
            ]
            rig, floor = median_case(runs), median_case(floors)
            row = {
                "size": size_label(n),
                "triangles": runs[0]["triangles"],
                "vertices": runs[0]["vertices"],
                "resolution": res,
                "rig": rig,
                "floor": floor,
                "runs": runs_of,
                "ratio": rig["total"] / floor["total"],
                "cpu_ratio": rig["cpu"] / floor["cpu"],
                "fp": runs[0]["fp"],
            }
            rows.append(row)
            print(format_row(row), flush=True)
    return rows


HEADER = (
    f"{'size':>6} {'res':>5} {'rig s':>7} {'floor s':>8} {'ratio':>6} {'cpu x':>6} {'RSS MB':>7} {'floor MB':>8}  "
    + " ".join(f"{s[:8]:>8}" for s in STAGES)
)


def format_row(row: dict) -> str:
    st = row["rig"]["stages"]
    return (
        f"{row['size']:>6} {row['resolution']:>5} {row['rig']['total']:7.2f} {row['floor']['total']:8.2f} "
        f"{row['ratio']:6.1f} {row['cpu_ratio']:6.1f} {row['rig']['peak_rss_mb']:7.0f} {row['floor']['peak_rss_mb']:8.0f}  "
        + " ".join(f"{st[s]:8.2f}" for s in STAGES)
    )


def targets_met(rows: list[dict], slopes: dict) -> dict:
    out = {}
    for row in rows:
        n = parse_size(row["size"])
        if n in RATIO_TARGETS:
            out[f"ratio {row['size']} @{row['resolution']} <= {RATIO_TARGETS[n]:g}"] = row["ratio"] <= RATIO_TARGETS[n]
        if n in RSS_TARGET_MB:
            ok = row["rig"]["peak_rss_mb"] <= RSS_TARGET_MB[n]
            out[f"peak RSS {row['size']} @{row['resolution']} <= {RSS_TARGET_MB[n]:g} MB"] = ok
    for res, s in slopes.items():
        if s is not None:
            out[f"slope 100k-1.5M @{res} <= {SLOPE_TARGET:g}"] = s <= SLOPE_TARGET
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="25k, 100k and 1.5M at 512, one run each")
    ap.add_argument("--sizes", help="comma-separated triangle counts (2k,10k,1.5M, ...)")
    ap.add_argument("--resolutions", help="comma-separated depth resolutions")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--large-above", default="300k", help="sizes above this run --large-repeat times")
    ap.add_argument("--large-repeat", type=int, default=1)
    ap.add_argument(
        "--extra-resolutions",
        help="more resolutions for some sizes only: SIZE:RES[+RES...],... (e.g. 25k:256+1024)",
    )
    ap.add_argument("--folder", default=str(Path(tempfile.gettempdir()) / "facerig-speed-targets"))
    ap.add_argument("--out")
    ap.add_argument("--before", help="an earlier speed.json whose rows to keep as 'before'")
    ap.add_argument("--before-source", default="an earlier run", help="what the --before run measured")
    ap.add_argument("--case", choices=("rig", "floor"), help=argparse.SUPPRESS)
    ap.add_argument("--target", help=argparse.SUPPRESS)
    ap.add_argument("--resolution", type=int, default=512, help=argparse.SUPPRESS)
    ap.add_argument("--layout", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.case:
        case_main(args)
        return 0
    sizes = tuple(parse_size(s) for s in args.sizes.split(",")) if args.sizes else QUICK_SIZES if args.quick else SIZES
    resolutions = (
        tuple(int(r) for r in args.resolutions.split(","))
        if args.resolutions
        else QUICK_RESOLUTIONS
        if args.quick
        else RESOLUTIONS
    )
    repeat = 1 if args.quick and args.repeat == 3 else max(1, args.repeat)
    folder = Path(args.folder)
    folder.mkdir(parents=True, exist_ok=True)
    from benchmarks.common import RESULTS, write_result

    large_above = parse_size(args.large_above)
    plan = {n: list(resolutions) for n in sizes}
    for item in (args.extra_resolutions or "").split(","):
        if item.strip():
            size, more = item.split(":")
            plan.setdefault(parse_size(size), []).extend(int(r) for r in more.split("+"))
    plan = {n: sorted(set(r)) for n, r in plan.items()}
    print(HEADER, flush=True)
    rows = measure(sorted(plan), plan, repeat, folder, large_above, args.large_repeat)
    slopes = {str(r): slope(rows, r) for r in sorted({r for rs in plan.values() for r in rs})}
    for res, s in slopes.items():
        if s is not None:
            print(f"log-log slope of the rig's time against triangles, 100k-1.5M @{res}: {s:.2f}")
    met = targets_met(rows, slopes)
    for name, ok in met.items():
        print(f"{'met' if ok else 'NOT met'}: {name}")
    options = {"sizes": [size_label(n) for n in sorted(plan)], "resolutions": list(resolutions), "repeat": repeat}
    options["large_above"], options["large_repeat"] = size_label(large_above), args.large_repeat
    options["extra_resolutions"] = args.extra_resolutions
    options["scan"] = "../shared/data/faces/igea.ply"
    options["reference"] = "human"
    out = Path(args.out) if args.out else RESULTS / "speed.json"
    doc = {"rows": rows, "slopes": slopes, "targets": met}
    if args.before:
        old = json.loads(Path(args.before).read_text())
        doc["before"] = {"source": args.before_source, "run": old["run"], "rows": old["rows"], "slopes": old["slopes"]}
    write_result(out, doc, options)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
