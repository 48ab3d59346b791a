"""Batch throughput: 20 seeded faces rigged by `facerig batch` serially, by 2 local processes and by
a local Dask cluster of 2 workers, then rerun with nothing changed.

    python benchmarks/batch.py [--faces 20] [--seed-offset 0] [--resolution 512] [--out benchmarks/results/batch.json]

The faces are procedural heads (``devkit.procedural``, subdivision 5, about 20k triangles,
human and cartoon in turn), written as OBJ and PLY in a folder tree. Each mode runs the real
command (`python -m facerig batch`) in a subprocess on the same sources into its own output
folder; the Dask cluster is a `dask scheduler` and two one-thread `dask worker` processes on
127.0.0.1. Measured: wall time of the first run, assets per minute, speed-up over the serial
run, peak resident memory of each worker process (polled every 50 ms; the serial run's worker
is the command itself), the rerun's wall time and its share of the first run, failures, and
whether the GLB/USDC outputs are byte-identical to the serial run's. Goals: speed-up >= 1.7
with 2 workers, rerun < 5 % of the first run.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import psutil  # noqa: E402  (installed with distributed, facerig[dask])

from devkit.assets import command_env, write_heads  # noqa: E402
from devkit.dask_cluster import LocalDaskCluster  # noqa: E402

POLL = 0.05


class PeakMemory:
    """The peak RSS of each process that ``select(process)`` keeps, polled in a thread."""

    def __init__(self, roots, select):
        self.roots, self.select = roots, select
        self.peaks: dict[int, int] = {}
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)

    def _processes(self):
        for root in self.roots():
            try:
                yield root
                yield from root.children(recursive=True)
            except psutil.Error:
                continue

    def _run(self):
        while not self._stop.is_set():
            for p in self._processes():
                try:
                    if self.select(p):
                        self.peaks[p.pid] = max(self.peaks.get(p.pid, 0), p.memory_info().rss)
                except psutil.Error:
                    pass
            time.sleep(POLL)

    def __enter__(self):
        self._thread.start()
        return self

    def __exit__(self, *exc):
        self._stop.set()
        self._thread.join()


def is_pool_worker(p: psutil.Process) -> bool:
    return "multiprocessing.spawn" in " ".join(p.cmdline()) and "resource_tracker" not in " ".join(p.cmdline())


def run_batch(src: Path, dst: Path, extra: list[str], roots, select) -> tuple[float, dict, list[int]]:
    command = [sys.executable, "-m", "facerig", "batch", str(src), "--out", str(dst), "-q", *extra]
    t0 = time.perf_counter()
    proc = subprocess.Popen(command, env=command_env(), stderr=subprocess.PIPE, text=True)
    me = psutil.Process(proc.pid)
    with PeakMemory(lambda: roots(me), lambda p: select(me, p)) as memory:
        err = proc.communicate()[1]
    seconds = time.perf_counter() - t0
    if proc.returncode not in (0, 3):
        raise RuntimeError(f"facerig batch exited {proc.returncode}: {err}")
    summary = json.loads((dst / "summary.json").read_text())
    return seconds, summary, sorted(memory.peaks.values(), reverse=True)


def rig_outputs(dst: Path) -> dict:
    return {
        p.relative_to(dst).as_posix(): p.read_bytes() for p in sorted(dst.rglob("*")) if p.suffix in (".glb", ".usdc")
    }


def measure(name: str, src: Path, dst: Path, extra, roots, select, serial: dict | None) -> dict:
    first, summary, peaks = run_batch(src, dst, extra, roots, select)
    rerun, again, _ = run_batch(src, dst, extra, roots, select)
    n = summary["counts"]["total"]
    out = rig_outputs(dst)
    return {
        "mode": name,
        "assets": n,
        "failed": summary["counts"]["failed"],
        "failures": [f"{a['source']}: {a['error']}" for a in summary["assets"] if a["status"] == "failed"],
        "first_s": first,
        "assets_per_min": 60.0 * n / first,
        "peak_worker_mb": [round(p / 2**20, 1) for p in peaks[:2]],
        "rerun_s": rerun,
        "rerun_skipped": again["counts"]["skipped"],
        "rerun_share": rerun / first,
        "identical_to_serial": None if serial is None else out == serial,
        "outputs": len(out),
    }


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--faces", type=int, default=20)
    ap.add_argument("--seed-offset", type=int, default=0)
    ap.add_argument("--resolution", type=int, default=512)
    ap.add_argument("--out", default=str(Path(__file__).parent / "results" / "batch.json"))
    args = ap.parse_args(argv)

    work = Path(tempfile.mkdtemp(prefix="facerig-batch-bench-"))
    layout = [
        (f"session{i % 4}/face{i:02d}.{('obj', 'ply')[i % 2]}", ("human", "cartoon")[i % 3 == 2], args.seed_offset + i)
        for i in range(args.faces)
    ]
    src = work / "src"
    write_heads(src, layout, subdivisions=5)
    options = ["--resolution", str(args.resolution)]
    rows = []

    def own(me):
        return [me]

    serial = measure("serial", src, work / "serial", options, own, lambda me, p: p.pid == me.pid, None)
    rows.append(serial)
    reference = rig_outputs(work / "serial")
    rows.append(
        measure(
            "2 processes",
            src,
            work / "processes",
            [*options, "--workers", "2"],
            own,
            lambda me, p: p.pid != me.pid and is_pool_worker(p),
            reference,
        )
    )
    with LocalDaskCluster(work / "dask", workers=2) as cluster:
        workers = [psutil.Process(p.pid) for p in cluster.workers.values()]
        rows.append(
            measure(
                "Dask, 2 workers",
                src,
                work / "dask-out",
                [*options, "--scheduler", cluster.address],
                lambda me: workers,
                lambda me, p: p.pid in {w.pid for w in workers},
                reference,
            )
        )
    for row in rows:
        row["speedup"] = serial["first_s"] / row["first_s"]

    print(
        f"\n{args.faces} procedural faces (seeds {args.seed_offset}..{args.seed_offset + args.faces - 1}), "
        f"--resolution {args.resolution}, {os.cpu_count()} cores"
    )
    print(
        "| mode | assets/min | first run s | speed-up | peak MB per worker | rerun s | rerun / first | failed | identical to serial |"
    )
    print("|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        same = "-" if r["identical_to_serial"] is None else ("yes" if r["identical_to_serial"] else "NO")
        print(
            f"| {r['mode']} | {r['assets_per_min']:.1f} | {r['first_s']:.1f} | {r['speedup']:.2f}x | "
            f"{', '.join(f'{m:.0f}' for m in r['peak_worker_mb'])} | {r['rerun_s']:.2f} | {100 * r['rerun_share']:.1f} % | "
            f"{r['failed']} | {same} |"
        )
    for r in rows:
        for failure in r["failures"]:
            print(f"  {r['mode']} failed: {failure}")
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(
        json.dumps(
            {
                "faces": args.faces,
                "seed_offset": args.seed_offset,
                "resolution": args.resolution,
                "cores": os.cpu_count(),
                "rows": rows,
            },
            indent=1,
        )
        + "\n"
    )
    print(f"wrote {out}")
    shutil.rmtree(work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
