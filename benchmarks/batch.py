"""Batch throughput: 20 seeded faces rigged by `facerig batch` serially, by 2 local processes and by
a local Dask cluster of 2 workers, then rerun with nothing changed.

    python benchmarks/batch.py [--faces 20] [--seeds 0,5151] [--resolution 512] [--out benchmarks/results/batch.json]

The faces are procedural heads (``devkit.procedural``, subdivision 5, about 20k triangles,
human and cartoon in turn), written as OBJ and PLY in a folder tree. Each mode runs the real
command (`python -m facerig batch`) in a subprocess on the same sources into its own output
folder; the Dask cluster is a `dask scheduler` and two one-thread `dask worker` processes on
127.0.0.1, started before the run. Measured: wall time of the first run, assets per minute,
speed-up over the serial run, the CPU time the workers spent (user + system; the serial run's
worker is the command itself), peak resident memory of each worker process (both polled every
50 ms), the best of three reruns and its share of the first run, failures, whether the GLB/USDC
outputs are byte-identical to the serial run's, and the machine's load average before each
mode (the wall-clock speed-up means little when other work shares the cores; the CPU time
does not depend on it). Goals: speed-up >= 1.7 with 2 workers, rerun < 5 % of the first run.
The faces of the tuning seed offset go through every mode, those of the held-out one (no tuning
looked at them; throughput should not depend on them) serially and on 2 processes.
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

from benchmarks.common import HELD_OUT_SEED, RESULTS, TUNING_SEED, seed_role, write_result  # noqa: E402
from devkit.assets import command_env, write_heads  # noqa: E402
from devkit.dask_cluster import LocalDaskCluster  # noqa: E402

POLL = 0.05
RERUNS = 3


class ProcessWatch:
    """Peak RSS and CPU time of the processes ``select`` keeps among ``roots()`` and their
    children, polled in a thread (a process that ends between two polls loses up to 50 ms of
    CPU time)."""

    def __init__(self, roots, select):
        self.roots, self.select = roots, select
        self.peaks: dict[int, int] = {}
        self.cpu: dict[int, float] = {}
        self.cpu_all: dict[int, float] = {}  # every process of the run, the command itself too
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
                    times = p.cpu_times()
                    self.cpu_all[p.pid] = times.user + times.system
                    if self.select(p):
                        self.peaks[p.pid] = max(self.peaks.get(p.pid, 0), p.memory_info().rss)
                        self.cpu[p.pid] = self.cpu_all[p.pid]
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
    line = " ".join(p.cmdline())
    return "multiprocessing.spawn" in line and "resource_tracker" not in line


def cpu_seconds(processes) -> dict[int, float]:
    out = {}
    for p in processes:
        try:
            out[p.pid] = sum(p.cpu_times()[:2])
        except psutil.Error:
            pass
    return out


def busy_seconds() -> float:
    """CPU seconds the whole machine has been busy (every core, every user)."""
    t = psutil.cpu_times()
    return t.user + t.nice + t.system + getattr(t, "irq", 0) + getattr(t, "softirq", 0) + getattr(t, "steal", 0)


def run_batch(src: Path, dst: Path, extra: list[str], roots, select):
    """One `facerig batch` run: ``(seconds, summary, peak RSS per worker, worker CPU seconds,
    cores busy with other work on average)``."""
    command = [sys.executable, "-m", "facerig", "batch", str(src), "--out", str(dst), "-q", *extra]
    t0, busy0 = time.perf_counter(), busy_seconds()
    proc = subprocess.Popen(command, env=command_env(), stderr=subprocess.PIPE, text=True)
    me = psutil.Process(proc.pid)
    before = cpu_seconds(p for p in roots(me) if p.pid != me.pid)  # long-lived Dask workers
    with ProcessWatch(lambda: roots(me), lambda p: select(me, p)) as watch:
        err = proc.communicate()[1]
    seconds, busy = time.perf_counter() - t0, busy_seconds() - busy0
    if proc.returncode not in (0, 3):
        raise RuntimeError(f"facerig batch exited {proc.returncode}: {err}")
    summary = json.loads((dst / "summary.json").read_text())
    cpu = sum(t - before.get(pid, 0.0) for pid, t in watch.cpu.items())
    ours = sum(t - before.get(pid, 0.0) for pid, t in watch.cpu_all.items())
    return seconds, summary, sorted(watch.peaks.values(), reverse=True), cpu, max(0.0, busy - ours) / seconds


def rig_outputs(dst: Path) -> dict:
    found = sorted(p for p in dst.rglob("*") if p.suffix in (".glb", ".usdc"))
    return {p.relative_to(dst).as_posix(): p.read_bytes() for p in found}


def measure(name: str, src: Path, dst: Path, extra, roots, select, serial: dict | None, reruns=RERUNS) -> dict:
    load = os.getloadavg()[0]
    first, summary, peaks, cpu, others = run_batch(src, dst, extra, roots, select)
    runs = [run_batch(src, dst, extra, roots, select) for _ in range(reruns)]
    rerun, again = min(((r[0], r[1]) for r in runs), key=lambda r: r[0]) if runs else (None, None)
    n = summary["counts"]["total"]
    out = rig_outputs(dst)
    return {
        "mode": name,
        "assets": n,
        "failed": summary["counts"]["failed"],
        "failures": [f"{a['source']}: {a['error']}" for a in summary["assets"] if a["status"] == "failed"],
        "load_before": load,
        "other_work_cores": others,
        "first_s": first,
        "assets_per_min": 60.0 * n / first,
        "worker_cpu_s": cpu,
        "peak_worker_mb": [round(p / 2**20, 1) for p in peaks[:2]],
        "rerun_s": rerun,
        "rerun_skipped": again["counts"]["skipped"] if again else None,
        "rerun_share": rerun / first if rerun else None,
        "identical_to_serial": None if serial is None else out == serial,
        "outputs": len(out),
    }


def print_table(seed: int, args, rows) -> None:
    seeds = f"{seed}..{seed + args.faces - 1}"
    print(
        f"\nseed offset {seed} ({seed_role(seed)}): {args.faces} procedural faces (seeds {seeds}), "
        f"--resolution {args.resolution}, {os.cpu_count()} cores"
    )
    print(
        "| mode | assets/min | first run s | speed-up | worker CPU s | serial CPU / CPU | peak MB per worker "
        "| rerun s | rerun / first | failed | same bytes as serial | cores busy with other work |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        same = "-" if r["identical_to_serial"] is None else ("yes" if r["identical_to_serial"] else "NO")
        peaks = ", ".join(f"{m:.0f}" for m in r["peak_worker_mb"])
        rerun = "- | -" if r["rerun_s"] is None else f"{r['rerun_s']:.2f} | {100 * r['rerun_share']:.1f} %"
        print(
            f"| {r['mode']} | {r['assets_per_min']:.1f} | {r['first_s']:.1f} | {r['speedup']:.2f}x "
            f"| {r['worker_cpu_s']:.1f} | {r['cpu_share']:.2f} | {peaks} | {rerun} "
            f"| {r['failed']} | {same} | {r['other_work_cores']:.2f} |"
        )
    for r in rows:
        for failure in r["failures"]:
            print(f"  {r['mode']} failed: {failure}")


def faces(work: Path, seed: int, n: int) -> Path:
    """``n`` procedural heads of seeds ``seed...``, human and cartoon in turn, in a folder tree."""
    kinds = ("human", "cartoon")
    layout = [(f"session{i % 4}/face{i:02d}.{('obj', 'ply')[i % 2]}", kinds[i % 3 == 2], seed + i) for i in range(n)]
    src = work / f"src-{seed}"
    write_heads(src, layout, subdivisions=5)
    return src


def own(me):
    return [me]


def measure_seed(work: Path, seed: int, args, dask: bool) -> list[dict]:
    """Every mode on the faces of ``seed``; Dask only when ``dask``."""
    src = faces(work, seed, args.faces)
    options = ["--resolution", str(args.resolution)]
    out = work / f"out-{seed}"
    serial = measure("serial", src, out / "serial", options, own, lambda me, p: p.pid == me.pid, None)
    reference = rig_outputs(out / "serial")
    workers = [*options, "--workers", "2"]
    pool = lambda me, p: p.pid != me.pid and is_pool_worker(p)  # noqa: E731
    rows = [serial, measure("2 processes", src, out / "processes", workers, own, pool, reference)]
    if dask:
        with LocalDaskCluster(work / f"dask-{seed}", workers=2) as cluster:
            procs = [psutil.Process(p.pid) for p in cluster.workers.values()]
            pids = {w.pid for w in procs}
            address = [*options, "--scheduler", cluster.address]
            ours = lambda me, p: p.pid in pids  # noqa: E731
            rows.append(measure("Dask, 2 workers", src, out / "dask", address, lambda me: procs, ours, reference))
            # the same cluster again: its workers warm (facerig imported, references loaded)
            warm = [*address, "--force"]
            rows.append(
                measure("Dask, 2 warm workers", src, out / "dask", warm, lambda me: procs, ours, reference, reruns=0)
            )
    for row in rows:
        row["speedup"] = serial["first_s"] / row["first_s"]
        row["cpu_share"] = serial["worker_cpu_s"] / row["worker_cpu_s"]
    return rows


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--faces", type=int, default=20)
    ap.add_argument("--seeds", default=f"{TUNING_SEED},{HELD_OUT_SEED}", help="seed offsets of the faces")
    ap.add_argument("--resolution", type=int, default=512)
    ap.add_argument("--out", default=str(RESULTS / "batch.json"))
    args = ap.parse_args(argv)

    work = Path(tempfile.mkdtemp(prefix="facerig-batch-bench-"))
    seeds = {}
    for i, seed in enumerate(int(x) for x in args.seeds.split(",") if x.strip()):
        rows = measure_seed(work, seed, args, dask=i == 0)
        print_table(seed, args, rows)
        failed = sum(r["failed"] for r in rows)
        seeds[str(seed)] = {"role": seed_role(seed), "failed": failed, "rows": rows}
    options = {"faces": args.faces, "resolution": args.resolution, "seeds": list(seeds)}
    out = write_result(args.out, {"seeds": seeds}, options)
    print(f"wrote {out}")
    shutil.rmtree(work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
