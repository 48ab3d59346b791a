"""`facerig batch --scheduler tcp://...` on a real Dask cluster: a `dask scheduler` and two
`dask worker` processes on 127.0.0.1."""

import json
import subprocess
import sys
import time

import pytest

from devkit.assets import command_env, write_heads
from devkit.clients import require_module
from devkit.dask_cluster import LocalDaskCluster
from facerig.io.schemas import schema_errors

#: The scheduler is what is tested, not the rig: no expression shapes, no dense refinement.
FAST = ("--resolution", "128", "--shapes", "none", "--no-refine")
# four heads: both file formats, both kinds of face, two assets for each of the two workers
LAYOUT = [
    (f"crowd/p{i}/head{i}.{'obj' if i % 2 else 'ply'}", "human" if i % 3 else "cartoon", 60 + i) for i in range(4)
]
SOURCES = sorted(rel for rel, _, _ in LAYOUT)


def batch(*args, timeout=300):
    command = [sys.executable, "-m", "facerig", "batch", *map(str, args)]
    return subprocess.run(command, capture_output=True, text=True, env=command_env(), timeout=timeout)


def summary_of(dst):
    summary = json.loads((dst / "summary.json").read_text())
    assert schema_errors(summary, "batch-summary") == []
    return summary


def rig_outputs(dst):
    return {
        p.relative_to(dst).as_posix(): p.read_bytes() for p in sorted(dst.rglob("*")) if p.suffix in (".glb", ".usdc")
    }


def without_timings(report: dict) -> dict:
    """A report without what depends on the clock or on where it was written: ``timings``,
    ``outputs`` and any ``*_seconds`` field."""

    def strip(value):
        if isinstance(value, dict):
            return {k: strip(v) for k, v in value.items() if not k.endswith("seconds")}
        return [strip(v) for v in value] if isinstance(value, list) else value

    return strip({k: v for k, v in report.items() if k not in ("timings", "outputs")})


@pytest.fixture(scope="module")
def src(tmp_path_factory):
    folder = tmp_path_factory.mktemp("src")
    write_heads(folder, LAYOUT, subdivisions=3)
    return folder


@pytest.fixture(scope="module")
def serial(src, tmp_path_factory):
    dst = tmp_path_factory.mktemp("serial") / "rigged"
    r = batch(src, "--out", dst, *FAST)
    assert r.returncode == 0, r.stderr
    return dst


@pytest.fixture(scope="module")
def cluster(tmp_path_factory):
    """One cluster for the module (the last test kills a worker)."""
    require_module("distributed", "pip install 'facerig[dask]', part of the test extra")
    with LocalDaskCluster(tmp_path_factory.mktemp("dask"), workers=2) as c:
        yield c


def test_a_batch_on_a_dask_cluster_writes_the_same_bytes_as_one_process(src, serial, cluster, tmp_path):
    dst = tmp_path / "rigged"
    r = batch(src, "--out", dst, *FAST, "--scheduler", cluster.address)
    assert r.returncode == 0, r.stderr
    summary = summary_of(dst)
    assert (summary["scheduler"], summary["workers"]) == (cluster.address, 2)
    assert [(a["source"], a["status"]) for a in summary["assets"]] == [(s, "ok") for s in SOURCES]
    assert rig_outputs(dst) == rig_outputs(serial) and len(rig_outputs(dst)) == 2 * len(SOURCES)
    for source in SOURCES:  # the reports too, but for where they were written and how long it took
        stem = source.rsplit(".", 1)[0]
        here, there = (without_timings(json.loads((d / f"{stem}.report.json").read_text())) for d in (dst, serial))
        assert here == there
    again = batch(src, "--out", dst, *FAST, "--scheduler", cluster.address)  # nothing changed: nothing sent
    assert again.returncode == 0 and {a["status"] for a in summary_of(dst)["assets"]} == {"skipped"}


def test_a_worker_killed_mid_batch_has_its_asset_done_by_the_other_exactly_once(src, serial, cluster, tmp_path):
    dst = tmp_path / "rigged"
    command = [sys.executable, "-m", "facerig", "batch", str(src), "--out", str(dst), *FAST]
    proc = subprocess.Popen(
        [*command, "--scheduler", cluster.address],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=command_env(),
    )
    with cluster.client() as client:
        victim = None
        deadline = time.monotonic() + 120
        while victim is None and time.monotonic() < deadline and proc.poll() is None:
            for address, keys in client.processing().items():
                info = client.scheduler_info()["workers"].get(address, {})
                if keys and info.get("name") == "w0":
                    victim = keys[0]
            time.sleep(0.02)
        assert victim is not None, "worker w0 was never given an asset"
        cluster.kill_worker("w0")  # with the asset it was given (a rig takes far longer than this poll)
        out, err = proc.communicate(timeout=300)
        assert proc.returncode == 0, err
        assert len(client.scheduler_info()["workers"]) == 1  # w1 alone finished the batch
        # the scheduler's own record of the killed worker's asset: sent to w0, given back when w0
        # died, sent to w1, done once
        story = [entry for entry in client.story(victim) if entry[0] == "scheduler"]
        assert [entry[3] for entry in story].count("processing") == 2
        assert [entry[3] for entry in story].count("memory") == 1
    summary = summary_of(dst)
    assert [(a["source"], a["status"]) for a in summary["assets"]] == [(s, "ok") for s in SOURCES]
    lines = [line.split()[:3] for line in out.splitlines() if line.startswith("[")]
    n = len(SOURCES)
    assert [line[0] for line in lines] == [f"[{i}/{n}]" for i in range(1, n + 1)]  # each done once
    assert sorted(line[2] for line in lines) == SOURCES and {line[1] for line in lines} == {"ok"}
    assert rig_outputs(dst) == rig_outputs(serial)
    assert not [p for p in dst.rglob("*") if p.name.startswith(".")]  # nothing half-written left behind
