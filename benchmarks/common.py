"""What every benchmark shares: its seeds, and the JSON it commits to ``benchmarks/results/``.

Each benchmark measures on the seed its defaults were tuned on (:data:`TUNING_SEED`) and, beside
it, on :data:`HELD_OUT_SEED`, a seed that no tuning has looked at: a number that only shows
how far the tuning set's results carry. Never choose or tune anything on the held-out seed;
when it has been looked at for a choice, pick a new one here and say so in ``docs/history.md``.

The JSON of a run says what was measured and where: the checkout's commit (and whether the
tree had uncommitted changes), the facerig that ran (it is the installed package: ``pip
install -e .`` measures the checkout), the options, the machine (CPU, cores, load when the run
started) and the date. ``scripts/readme_tables.py`` makes the README's tables from these files.
"""

from __future__ import annotations

import datetime
import json
import os
import platform
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "benchmarks" / "results"

#: The seed (or seed offset) the defaults of the method were tuned on.
TUNING_SEED = 0
#: A seed no tuning has looked at (see the module notes).
HELD_OUT_SEED = 5151
#: The distributions whose versions a result records (the ones that change numbers).
VERSIONED = ("numpy", "scipy", "trimesh", "embreex", "scikit-image", "pymeshlab", "usd-core", "pygltflib")


def seed_role(seed: int) -> str:
    """``"tuning"``, ``"held out"`` or ``"other"``."""
    return {TUNING_SEED: "tuning", HELD_OUT_SEED: "held out"}.get(seed, "other")


def _git(*args: str) -> str | None:
    try:
        proc = subprocess.run(["git", *args], cwd=ROOT, capture_output=True, text=True, timeout=30)
    except (OSError, subprocess.SubprocessError):
        return None
    return proc.stdout.strip() if proc.returncode == 0 else None


def _same_code(installed: Path) -> bool:
    """Whether the installed facerig's modules are the checkout's ``pipeline/`` ones, byte for byte."""
    source = ROOT / "pipeline"
    mine = sorted(p.relative_to(source) for p in source.rglob("*.py"))
    return all(
        (installed / rel).is_file() and (installed / rel).read_bytes() == (source / rel).read_bytes() for rel in mine
    )


def _cpu_model() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


#: What a result's numbers depend on: uncommitted changes here make a run "uncommitted" (but for
#: the results themselves: a run of several seeds rewrites its earlier seeds' files).
MEASURED = ("pipeline", "plugins", "references", "schemas", "samples", "devkit", "benchmarks", "pyproject.toml")
NOT_MEASURED = (":(exclude)benchmarks/results",)


def run_info(options: dict) -> dict:
    """The provenance of a benchmark run (see the module notes), taken when the benchmark
    starts (:data:`STARTED`): the commit and the tree as they were when the measuring began."""
    return {**STARTED, "options": options}


def _provenance() -> dict:
    from importlib import metadata

    import facerig

    versions = {}
    for name in VERSIONED:
        try:
            versions[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            versions[name] = None
    changed = _git("status", "--porcelain", "--untracked-files=no", "--", *MEASURED, *NOT_MEASURED)
    facerig_dir = Path(facerig.__file__).resolve().parent
    return {
        "commit": _git("rev-parse", "HEAD"),
        "uncommitted_changes": None if changed is None else bool(changed),
        "facerig": {
            "version": facerig.__version__,
            "from_checkout": facerig_dir == ROOT / "pipeline",
            "same_code_as_checkout": _same_code(facerig_dir),
        },
        "machine": {
            "cpu": _cpu_model(),
            "cores": len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count(),
            "load_average_at_start": [round(x, 2) for x in os.getloadavg()] if hasattr(os, "getloadavg") else None,
            "system": platform.system(),
            "python": platform.python_version(),
        },
        "versions": versions,
        "date": datetime.datetime.now(datetime.UTC).replace(microsecond=0).isoformat(),
    }


def write_result(path: str | os.PathLike, doc: dict, options: dict) -> Path:
    """Write ``doc`` with its ``run`` provenance to ``path`` (atomically), compact but readable."""
    from facerig.io.atomic import atomic_write_text

    doc = {"run": run_info(options), **doc}
    return atomic_write_text(Path(path), dumps(_rounded(doc)) + "\n")


def dumps(x, indent: str = "") -> str:
    """JSON with one line per dictionary entry, except that a list of rows (dictionaries) and a
    dictionary of numbers are written one compact line per row: the files stay short."""
    inner = indent + " "
    if isinstance(x, dict) and x and not all(isinstance(v, int | float | str | None) for v in x.values()):
        items = [f"{inner}{json.dumps(str(k))}: {dumps(v, inner)}" for k, v in x.items()]
        return "{\n" + ",\n".join(items) + "\n" + indent + "}"
    if isinstance(x, list) and x and any(isinstance(v, dict | list) for v in x):
        return "[\n" + ",\n".join(inner + json.dumps(v, separators=(",", ":")) for v in x) + "\n" + indent + "]"
    return json.dumps(x, separators=(", ", ": "))


def _rounded(x, digits: int = 5):
    """Floats rounded to ``digits`` significant decimals (the files stay small and diff well)."""
    if isinstance(x, float):
        return float(f"{x:.{digits}g}")
    if isinstance(x, dict):
        return {k: _rounded(v, digits) for k, v in x.items()}
    if isinstance(x, list | tuple):
        return [_rounded(v, digits) for v in x]
    return x


def bbox_feature_points(mesh, reference) -> dict:
    """The reference's feature points moved by the map of its bounding box onto ``mesh``'s.

    Not a method: the floor any registration has to beat (the paper's step 0 uses the same
    bounding boxes), and what a run that fails counts as in a benchmark's means.
    """
    import numpy as np

    rl, rh = reference.mesh.bounds
    tl, th = mesh.bounds
    return {n: tl + (np.asarray(p) - rl) / (rh - rl) * (th - tl) for n, p in reference.feature_points.items()}


def mean_counting_failures(rows, key: str = "mean_pct", baseline: str = "baseline_pct") -> float | None:
    """The mean of ``row[key]`` over ``rows``, a failed run (a row without ``key``) counted as its
    target's bounding-box baseline ``row[baseline]``: failures stay in the means."""
    values = [r[key] if key in r else r[baseline] for r in rows]
    return float(sum(values) / len(values)) if values else None


#: The provenance of this run, taken when the benchmark imported this module.
STARTED = _provenance()


def mean_error(found: dict, truth: dict, diagonal: float) -> float:
    """The mean distance of the 20 feature points ``found`` from their ``truth``, in % of
    ``diagonal``."""
    import numpy as np

    from facerig.conventions import FP_NAMES

    return float(np.mean([np.linalg.norm(np.asarray(found[n]) - truth[n]) for n in FP_NAMES]) / diagonal * 100)
