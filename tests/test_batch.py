"""`facerig batch`: sources, layout, summary, exit codes, resume (also after kill -9), local
processes, progress."""

import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pytest

from devkit.assets import command_env, write_bad, write_head, write_heads
from facerig.batch.sources import collect_assets
from facerig.errors import InputError
from facerig.ingest import ingest
from facerig.io.schemas import schema_errors
from facerig.outputs.transaction import STAGING_PREFIX

#: What these tests check is the batch (which assets are done, skipped or failed, what is written
#: and when), not the rig: no expression shapes and no dense refinement, about a third less
#: work an asset, and every rig kept (the cartoon head rigged at 128 pixels without refinement
#: reads wrong and its confidence refuses it).
LEAN = ("--shapes", "none", "--no-refine", "--min-confidence", "0")
FAST = ("--resolution", "128", *LEAN)
SOURCES = ["carl.obj", "crowd/anna.obj", "crowd/extras/ben.ply"]  # in the order found


def run(*args, **kwargs):
    return subprocess.run(
        [sys.executable, "-m", "facerig", *map(str, args)],
        capture_output=True,
        text=True,
        cwd=tempfile.gettempdir(),
        env=command_env(),
        timeout=300,
        **kwargs,
    )


def files(folder: Path) -> list[str]:
    return sorted(p.relative_to(folder).as_posix() for p in folder.rglob("*") if p.is_file())


def summary_of(dst: Path) -> dict:
    summary = json.loads((dst / "summary.json").read_text())
    assert schema_errors(summary, "batch-summary") == []
    assert [a["source"] for a in summary["assets"]] == sorted({a["source"] for a in summary["assets"]})
    return summary


def lit_share(png: Path) -> float:
    """The share of a thumbnail's pixels the face covers (not the flat background): a picture
    of the rig, not an empty frame."""
    import numpy as np
    from PIL import Image

    pixels = np.asarray(Image.open(png).convert("RGB"), dtype=np.int16)
    assert pixels.shape == (192, 192, 3)
    return float((np.abs(pixels - pixels[0, 0]).sum(axis=2) > 12).mean())


def statuses(summary: dict) -> dict:
    return {a["source"]: a["status"] for a in summary["assets"]}


def outputs_of(dst: Path, suffixes=(".glb", ".usdc")) -> dict:
    return {name: (dst / name).read_bytes() for name in files(dst) if Path(name).suffix in suffixes}


@pytest.fixture(scope="module")
def src(tmp_path_factory):
    folder = tmp_path_factory.mktemp("src")
    write_heads(folder)
    return folder


@pytest.fixture(scope="module")
def first(src, tmp_path_factory):
    """A first run over ``src``: (dst, completed process)."""
    dst = tmp_path_factory.mktemp("first") / "rigged"
    return dst, run("batch", src, "--out", dst, *FAST)


def copy_of(dst: Path, tmp_path: Path) -> Path:
    out = tmp_path / "rigged"
    shutil.copytree(dst, out)
    return out


def test_the_output_mirrors_the_sources_and_the_summary_lists_every_asset(src, first):
    dst, r = first
    assert r.returncode == 0, r.stderr
    stems = [s.rsplit(".", 1)[0] for s in SOURCES]
    assert files(dst) == sorted(
        [
            "index.html",
            "summary.json",
            *(
                f"{s}{ext}"
                for s in stems
                for ext in (".glb", ".usdc", ".report.json", ".thumbnail.png", ".facerig-hash")
            ),
        ]
    )
    summary = summary_of(dst)
    assert summary["counts"] == {"total": 3, "ok": 3, "skipped": 0, "failed": 0}
    assert summary["destination"] == str(dst) and summary["sources"] == [str(src)]
    for entry, source in zip(summary["assets"], SOURCES):
        stem = source.rsplit(".", 1)[0]
        assert entry["source"] == source and entry["root"] == str(src) and entry["status"] == "ok"
        assert entry["error"] is None
        assert entry["confidence"] == json.loads((dst / entry["report"]).read_text())["confidence"]["overall"]
        assert 0 < entry["confidence"] <= 1
        assert entry["outputs"] == [f"{stem}.glb", f"{stem}.usdc"] and entry["report"] == f"{stem}.report.json"
        assert entry["thumbnail"] == f"{stem}.thumbnail.png" and lit_share(dst / entry["thumbnail"]) > 0.2
        stamp = json.loads((dst / f"{stem}.facerig-hash").read_text())
        assert entry["thumbnail"].rsplit("/", 1)[-1] in stamp["outputs"]  # written with the rig, and checked
        report = json.loads((dst / entry["report"]).read_text())
        assert schema_errors(report, "rig-report") == []
        assert entry["reference"] == report["reference"]["name"]
        assert entry["quality"]["landmarks"] == report["landmarks"]["count"] > 0
        assert entry["quality"]["framing"] == report["quality"]["framing"]["target"]
        assert entry["warnings"] == report["warnings"] and report["target"]["path"] == str(src / source)
        assert (entry["meters_per_unit"], entry["unit_from"]) == (0.01, "default")  # OBJ, PLY: none declared
    lines = r.stdout.splitlines()
    assert [line.split()[:3] for line in lines[:3]] == [[f"[{i}/3]", "ok", s] for i, s in enumerate(SOURCES, 1)]
    assert lines[3].split() == ["source", "status", "reference", "landmarks", "seconds", "error"]
    assert [line.split()[:2] for line in lines[4:7]] == [[s, "ok"] for s in SOURCES]
    assert lines[-2].startswith("3 assets: 3 ok, 0 skipped, 0 failed in ")
    assert lines[-1] == f"summary: {dst}/summary.json, index: {dst}/index.html"


@pytest.fixture(scope="module")
def with_bad(src, tmp_path_factory):
    """One run over ``src`` and a file that is not a mesh, with review pages, for the test of
    the failure and for that of the index page: (sources, the bad file, dst, completed process).
    Tests that run again do it on a copy of dst."""
    root = tmp_path_factory.mktemp("bad")
    shutil.copytree(src, root / "src")
    bad = write_bad(root / "src" / "crowd" / "broken.obj")
    dst = root / "rigged"
    return root / "src", bad, dst, run("batch", root / "src", "--out", dst, *FAST, "--format", "glb", "--review")


def test_a_bad_asset_fails_alone_with_one_line_and_exit_3(with_bad):
    _, bad, dst, r = with_bad
    assert r.returncode == 3, r.stderr
    summary = summary_of(dst)
    assert statuses(summary) == {**dict.fromkeys(SOURCES, "ok"), "crowd/broken.obj": "failed"}
    failed = next(a for a in summary["assets"] if a["status"] == "failed")
    assert failed["error"].startswith(f"{bad}: ") and failed["outputs"] == [] and failed["reference"] is None
    assert failed["thumbnail"] is failed["meters_per_unit"] is failed["unit_from"] is None
    assert not any(name.startswith("crowd/broken") for name in files(dst))  # no partial output
    assert f"failed  crowd/broken.obj: {bad}: " in r.stdout and "Traceback" not in r.stderr
    assert "1 failed" in r.stdout.splitlines()[-2]


def test_a_rerun_skips_what_did_not_change_and_force_redoes_all(src, first, tmp_path):
    dst = copy_of(first[0], tmp_path)
    before = {n: (dst / n).stat().st_mtime_ns for n in files(dst) if n not in ("summary.json", "index.html")}
    t0 = time.perf_counter()
    r = run("batch", src, "--out", dst, *FAST)
    rerun = time.perf_counter() - t0
    assert r.returncode == 0, r.stderr
    summary = summary_of(dst)
    assert statuses(summary) == dict.fromkeys(SOURCES, "skipped")
    assert {name: (dst / name).stat().st_mtime_ns for name in before} == before  # nothing rewritten
    first_summary = json.loads((first[0] / "summary.json").read_text())
    for again, was in zip(summary["assets"], first_summary["assets"]):  # what the summary says is kept
        assert {k: v for k, v in again.items() if k not in ("status", "seconds")} == {
            k: v for k, v in was.items() if k not in ("status", "seconds")
        }
    assert rerun < 30
    r = run("batch", src, "--out", dst, *FAST, "--force", "-q")
    assert r.returncode == 0 and r.stdout == "", r.stderr
    assert statuses(summary_of(dst)) == dict.fromkeys(SOURCES, "ok")


def test_what_changed_is_done_again(src, first, tmp_path):
    shutil.copytree(src, tmp_path / "src")
    dst = copy_of(first[0], tmp_path)
    write_head(tmp_path / "src" / "carl.obj", "human", seed=30)  # an asset changed
    r = run("batch", tmp_path / "src", "--out", dst, *FAST)
    assert r.returncode == 0, r.stderr
    assert statuses(summary_of(dst)) == {**dict.fromkeys(SOURCES, "skipped"), "carl.obj": "ok"}
    (dst / "crowd" / "anna.glb").unlink()  # an output was removed
    r = run("batch", tmp_path / "src", "--out", dst, *FAST)
    assert statuses(summary_of(dst)) == {**dict.fromkeys(SOURCES, "skipped"), "crowd/anna.obj": "ok"}
    r = run("batch", tmp_path / "src", "--out", dst, "--resolution", "144", *LEAN)  # other options: all again
    assert statuses(summary_of(dst)) == dict.fromkeys(SOURCES, "ok")


def test_manifests_list_assets_and_a_json_manifest_sets_options_per_asset(src, tmp_path):
    shutil.copytree(src, tmp_path / "heads")
    heads, lists = tmp_path / "heads", tmp_path / "lists"
    lists.mkdir()
    (lists / "heads.txt").write_text(f"# two heads\n{heads / 'carl.obj'}\n\n../heads/crowd/anna.obj\n")
    entries = [
        {"path": "../heads/crowd/extras/ben.ply", "reference": "cartoon", "resolution": 144, "max_influences": 4},
        str(tmp_path / "missing.obj"),
    ]
    (lists / "more.json").write_text(json.dumps(entries))
    dst = tmp_path / "rigged"
    r = run("batch", lists / "heads.txt", lists / "more.json", "--out", dst, *FAST, "--format", "glb")
    assert r.returncode == 3, r.stderr  # the missing file fails alone
    summary = summary_of(dst)  # the root of a manifest's assets: the folder holding it and all of them
    assert statuses(summary) == {
        "heads/carl.obj": "ok",
        "heads/crowd/anna.obj": "ok",
        "heads/crowd/extras/ben.ply": "ok",
        "missing.obj": "failed",
    }
    assert {a["root"] for a in summary["assets"]} == {str(tmp_path)}
    ben = json.loads((dst / "heads/crowd/extras/ben.report.json").read_text())
    assert ben["reference"]["name"] == "cartoon" and ben["options"]["resolution"] == 144
    assert ben["weights"]["max_influences"] <= 4
    carl = json.loads((dst / "heads/carl.report.json").read_text())
    assert carl["options"]["resolution"] == 128


def test_a_json_manifest_sets_refine_and_min_confidence_per_asset(src, tmp_path):
    # `"refine": false` was refused as "must be a number", and `min_confidence`, a method option of
    # `facerig batch --min-confidence`, was an unknown option in a manifest
    entries = [
        {"path": str(src / "carl.obj"), "refine": False, "min_confidence": 0, "resolution": 128, "shapes": "none"},
        {"path": str(src / "crowd/anna.obj"), "min_confidence": 0.5},
    ]
    (tmp_path / "heads.json").write_text(json.dumps(entries))
    carl, anna = collect_assets([tmp_path / "heads.json"])
    assert dict(carl.options)["refine"] is False and dict(carl.options)["min_confidence"] == 0
    assert dict(anna.options) == {"min_confidence": 0.5}
    dst = tmp_path / "rigged"
    result = ingest(carl.path, dst, "human", ("glb",), **dict(carl.options))
    assert result.status == "ok", result.error
    report = json.loads((dst / "carl.report.json").read_text())
    assert report["options"]["refine"] is False and report["options"]["min_confidence"] == 0
    for value, message in [(1, "'refine' must be true or false, not 1"), ("yes", "'refine' must be true or false")]:
        (tmp_path / "bad.json").write_text(json.dumps([{"path": str(src / "carl.obj"), "refine": value}]))
        with pytest.raises(InputError, match=message):
            collect_assets([tmp_path / "bad.json"])
    (tmp_path / "bad.json").write_text(json.dumps([{"path": str(src / "carl.obj"), "min_confidence": 2}]))
    with pytest.raises(InputError, match="entry 1: min_confidence must be between 0 and 1"):
        collect_assets([tmp_path / "bad.json"])


@pytest.mark.parametrize(
    "args,message",
    [
        ((), "no sources given"),
        (("{src}", "--format", "glb,fbx"), "unknown output format 'fbx'"),
        (("{src}", "--format", ","), "no output format given"),
        (("{tmp}/nowhere",), "nowhere: not found"),
        (("{tmp}/notes.md",), "notes.md: not a mesh file"),
        (("{src}", "--scheduler", "local", "--workers", "2"), "the local scheduler rigs one asset at a time"),
        (("{src}", "--scheduler", "ftp://host"), "unknown scheduler 'ftp://host'"),
        (("{src}", "--reference", "nobody"), "unknown reference 'nobody'"),
        (("{tmp}/bad.json",), "bad.json: entry 1: unknown option 'resolutin'"),
        (("{src}/carl.obj", "{tmp}/carl.obj"), "would both be written as carl.*"),
        (("{tmp}/empty",), "no mesh files"),
        (("{src}", "--sequence", "gaussian:-1"), "radius"),
        (("{tmp}/bad-value.json",), "bad-value.json: entry 1: unknown framing 'nose'"),
    ],
)
def test_a_bad_invocation_exits_2_with_one_line_before_anything_is_written(src, tmp_path, capsys, args, message):
    from facerig.cli.main import main  # in this process: these fail before any work

    (tmp_path / "notes.md").write_text("hello")
    (tmp_path / "bad.json").write_text(json.dumps([{"path": str(src / "carl.obj"), "resolutin": 128}]))
    (tmp_path / "bad-value.json").write_text(json.dumps([{"path": str(src / "carl.obj"), "framing": "nose"}]))
    shutil.copy(src / "carl.obj", tmp_path / "carl.obj")
    (tmp_path / "empty").mkdir()
    dst = tmp_path / "rigged"
    code = main(["batch", *(a.format(src=src, tmp=tmp_path) for a in args), "--out", str(dst)])
    out, err = capsys.readouterr()
    assert code == 2, (out, err)
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("facerig: error: ") and message in lines[0], lines
    assert out == "" and not dst.exists()


def test_killed_with_sigkill_the_same_command_completes_the_rest_and_nothing_is_half_written(tmp_path):
    src, dst = tmp_path / "src", tmp_path / "rigged"
    layout = [(f"take{i}/head{i}.obj", "human", 40 + i) for i in range(5)]
    write_heads(src, layout)
    # the heads' pose given and every rig kept whatever its confidence: this is about the kill and
    # the resume, not the pose search (which takes one of these small heads the wrong way)
    command = [sys.executable, "-m", "facerig", "batch", str(src), "--out", str(dst), "--resolution", "160"]
    command += ["--facing", "+z", "--up", "+y", "--min-confidence", "0"]
    proc = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=command_env())
    deadline = time.monotonic() + 120
    while not list(dst.rglob("*.facerig-hash")) and time.monotonic() < deadline and proc.poll() is None:
        time.sleep(0.02)
    time.sleep(0.3)  # into the next asset
    proc.send_signal(signal.SIGKILL)
    proc.wait(timeout=30)
    done = sorted(p.relative_to(dst).parent.as_posix() for p in dst.rglob("*.facerig-hash"))
    assert 1 <= len(done) < 5, "the run was not killed in the middle"
    import trimesh
    from pxr import Usd

    for path in dst.rglob("*"):  # every visible file is whole: written under a hidden name, renamed
        hidden = any(part.startswith(STAGING_PREFIX) for part in path.relative_to(dst).parts)
        if path.is_file() and not hidden:
            if path.suffix == ".glb":
                assert len(trimesh.load(path, force="mesh").faces) > 0
            elif path.suffix == ".usdc":
                assert Usd.Stage.Open(str(path)) is not None
            elif path.suffix == ".png":
                assert lit_share(path) > 0.2  # the thumbnail: decodes whole
            else:
                json.loads(path.read_text())
    r = subprocess.run(command, capture_output=True, text=True, env=command_env(), timeout=300)
    assert r.returncode == 0, r.stderr
    summary = summary_of(dst)
    assert statuses(summary) == {f"take{i}/head{i}.obj": "skipped" if f"take{i}" in done else "ok" for i in range(5)}
    assert not [p for p in dst.rglob("*") if p.name.startswith(".")]  # the killed run's staging is gone
    assert len(list(dst.rglob("*.glb"))) == len(list(dst.rglob("*.facerig-hash"))) == 5


def test_local_processes_write_the_same_bytes_as_one_process(src, first, tmp_path):
    dst = tmp_path / "rigged"
    r = run("batch", src, "--out", dst, *FAST, "--workers", "2")
    assert r.returncode == 0, r.stderr
    summary = summary_of(dst)
    assert (summary["scheduler"], summary["workers"]) == ("processes", 2)
    assert statuses(summary) == dict.fromkeys(SOURCES, "ok")
    assert outputs_of(dst) == outputs_of(first[0]) and len(outputs_of(dst)) == 6


def test_on_a_terminal_a_progress_bar_shows_the_counts_and_the_asset(src, first, tmp_path):
    import fcntl
    import pty
    import struct
    import termios

    dst = copy_of(first[0], tmp_path)
    (dst / "carl.facerig-hash").unlink()  # one to do, two to skip
    main, secondary = pty.openpty()
    fcntl.ioctl(secondary, termios.TIOCSWINSZ, struct.pack("HHHH", 40, 120, 0, 0))  # a terminal of 120 columns
    proc = subprocess.Popen(
        [sys.executable, "-m", "facerig", "batch", str(src), "--out", str(dst), *FAST],
        stdout=secondary,
        stderr=subprocess.PIPE,
        env=command_env(),
    )
    os.close(secondary)
    chunks = []
    while True:
        try:
            chunk = os.read(main, 4096)
        except OSError:  # the other end closed
            break
        if not chunk:
            break
        chunks.append(chunk)
    assert proc.wait(timeout=120) == 0, proc.stderr.read()
    os.close(main)
    screen = b"".join(chunks).decode()
    assert "\r" in screen and "3/3" in screen and "ok 1 skipped 2 failed 0" in screen and "carl.obj" in screen
    assert "[1/3]" not in screen  # no plain lines on a terminal
    assert "3 assets: 1 ok, 2 skipped, 0 failed" in screen


def test_a_worker_process_that_dies_fails_its_asset_after_one_retry_and_the_batch_goes_on(src, tmp_path):
    site = tmp_path / "site"  # a plugin whose ".die" exporter kills the process that writes it
    site.mkdir()
    (site / "dying_exporter.py").write_text(
        "import os, signal\n"
        "from facerig.hookspecs import hookimpl\n\n"
        "class Dying:\n"
        "    name, suffixes = 'dying', ('.die',)\n\n"
        "    def write(self, result, path, **options):\n"
        "        if 'anna' in str(path):\n"
        "            os.kill(os.getpid(), signal.SIGKILL)\n"
        "        path.write_bytes(b'fine')\n\n"
        "@hookimpl\n"
        "def facerig_exporters():\n"
        "    return [Dying()]\n"
    )
    dist = site / "dying_exporter-1.0.dist-info"
    dist.mkdir()
    (dist / "METADATA").write_text("Metadata-Version: 2.1\nName: dying-exporter\nVersion: 1.0\n")
    (dist / "entry_points.txt").write_text("[facerig]\ndying = dying_exporter\n")
    dst = tmp_path / "rigged"
    command = [sys.executable, "-m", "facerig", "batch", str(src), "--out", str(dst), *FAST, "--format", "glb,die"]
    r = subprocess.run(
        [*command, "--workers", "2"], capture_output=True, text=True, env=command_env([site]), timeout=300
    )
    assert r.returncode == 3, r.stderr
    summary = summary_of(dst)
    assert statuses(summary) == {**dict.fromkeys(SOURCES, "ok"), "crowd/anna.obj": "failed"}
    anna = next(a for a in summary["assets"] if a["status"] == "failed")
    assert anna["error"].endswith("crowd/anna.obj: the worker process died while rigging it (out of memory?)")
    assert "rigged again, each in a process of its own" in r.stderr  # the others were only unlucky
    visible = [p for p in dst.rglob("anna.*") if not any(x.startswith(".") for x in p.relative_to(dst).parts)]
    assert visible == []  # nothing of it but the hidden staging of the killed process


def test_the_index_page_lists_every_asset_and_with_review_links_each_page(with_bad, tmp_path):
    from devkit.browser import browser, open_page

    sources, _, dst, r = with_bad
    assert r.returncode == 3, r.stderr
    summary = summary_of(dst)
    pages = {a["source"]: a["review"] for a in summary["assets"]}
    assert pages == {**{s: f"{s.rsplit('.', 1)[0]}.review.html" for s in SOURCES}, "crowd/broken.obj": None}
    assert all((dst / p).stat().st_size > 0 for p in pages.values() if p)
    assert json.loads((dst / "carl.facerig-hash").read_text())["record"]["review"] is True
    with browser() as b:
        page, log = open_page(b, (dst / "index.html").as_uri())
        rows = page.eval_on_selector_all("#assets tbody tr", "rs => rs.map(r => r.dataset.source)")
        links = page.eval_on_selector_all("a.review", "as => as.map(a => a.getAttribute('href'))")
        text = page.inner_text("#assets")
        pictures = page.eval_on_selector_all(
            "img.thumb", "is => is.map(i => [i.closest('tr').dataset.source, i.complete && i.naturalWidth])"
        )
        assert log.problems() == []
    assert sorted(pictures) == [[s, 192] for s in SOURCES]  # each rigged asset's thumbnail, loaded
    assert sorted(rows) == sorted([*SOURCES, "crowd/broken.obj"])  # every asset, the failed one too
    assert sorted(links) == sorted(p for p in pages.values() if p)  # each rigged asset's page
    assert "cannot read the mesh" in text
    dst = copy_of(dst, tmp_path)
    again = run("batch", sources, "--out", dst, *FAST, "--format", "glb", "--review")
    assert statuses(summary_of(dst)) == {**dict.fromkeys(SOURCES, "skipped"), "crowd/broken.obj": "failed"}
    assert {a["source"]: a["review"] for a in summary_of(dst)["assets"]} == pages and again.returncode == 3
