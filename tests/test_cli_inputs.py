"""The input files of every command besides ``facerig rig`` (a rig, a capture, a report): one
that is a folder, a FIFO, a device or empty is exit 2 with one line saying so, the way ``facerig
rig`` says it of a mesh, never "not found", an internal error, or a read that blocks; and the
package folder of ``facerig references author`` and ``add`` is checked before any work."""

import json
import os
import subprocess
import sys

import pytest

import facerig.method.load
import facerig.references.rig_import
from devkit.captures import performance, write_live_link_csv
from devkit.rigs import make_rig
from facerig.cli.main import main
from facerig.outputs.export import export_rig


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    d = tmp_path_factory.mktemp("inputs")
    glb = export_rig(make_rig(subdivisions=1), d / "face.glb")[0]
    times, curves = performance(duration=0.5, fps=30.0)
    return glb, write_live_link_csv(d / "take.csv", times, curves, fps=30.0)


def _not_regular(d, suffix: str, kind: str):
    """A path ending in ``suffix`` that is ``kind``: a folder, a FIFO, an empty file or a device
    (a link to the null device)."""
    path = d / f"bad{suffix}"
    if kind == "device":
        path.symlink_to(os.devnull)
    elif kind == "folder":
        path.mkdir()
    elif kind == "FIFO":
        os.mkfifo(path)
    else:
        path.write_bytes(b"")
    return path


KINDS = {"folder": "is a directory", "FIFO": "is a FIFO", "empty": "is empty (0 bytes)", "device": "is a device"}


def _commands(glb, take, bad, out):
    """Each command with one of its input files replaced by ``bad`` (a rig, a capture, a report)."""
    return {
        "validate": (["validate", bad], ".glb"),
        "review rig": (["review", bad, "--out", out / "page.html"], ".glb"),
        "review report": (["review", glb, "--report", bad, "--out", out / "page.html"], ".json"),
        "animate rig": (["animate", bad, take, "--out", out / "anim.glb"], ".glb"),
        "animate capture": (["animate", glb, bad, "--out", out / "anim.glb"], ".csv"),
        "references add": (["references", "add", bad, "--name", "x", "--out", out / "ref"], ".glb"),
    }


@pytest.mark.parametrize("kind", sorted(KINDS))
@pytest.mark.parametrize(
    "command", ["validate", "review rig", "review report", "animate rig", "animate capture", "references add"]
)
def test_an_input_that_is_no_regular_file_is_named_so(files, tmp_path, command, kind):
    glb, take = files
    out = tmp_path / "out"
    out.mkdir()
    suffix = _commands(glb, take, None, out)[command][1]
    bad = _not_regular(tmp_path, suffix, kind)
    argv = [str(a) for a in _commands(glb, take, bad, out)[command][0]]
    # a subprocess with a timeout: reading a FIFO that no one writes would block this test forever
    r = subprocess.run([sys.executable, "-m", "facerig", *argv], capture_output=True, text=True, timeout=60)
    lines = r.stderr.strip().splitlines()
    assert r.returncode == 2 and len(lines) == 1, r.stderr
    assert str(bad) in lines[0] and KINDS[kind] in lines[0] and "not found" not in lines[0], lines[0]
    assert list(out.iterdir()) == []


def test_a_missing_input_is_still_not_found(files, tmp_path, capsys):
    glb, take = files
    assert main(["animate", str(glb), str(tmp_path / "nope.csv"), "--out", str(tmp_path / "a.glb")]) == 2
    assert capsys.readouterr().err.strip() == f"facerig: error: {tmp_path / 'nope.csv'}: file not found"


@pytest.fixture
def no_work(monkeypatch):
    """Reading the mesh or the rig fails the test: the checks must come first."""

    def read(*args, **kwargs):
        raise AssertionError("the work started before the arguments were checked")

    monkeypatch.setattr(facerig.method.load, "load_mesh", read)
    monkeypatch.setattr(facerig.references.rig_import, "import_rig", read)


@pytest.mark.parametrize("command", ["author", "add"])
@pytest.mark.parametrize("out_is", ["a file", "a folder with files"])
def test_a_package_folder_that_cannot_be_written_is_refused_first(files, tmp_path, capsys, no_work, command, out_is):
    glb, _ = files
    fps = tmp_path / "fp.json"
    fps.write_text('{"feature_points": {"nose_tip": [0, 0, 1]}}')
    out = tmp_path / "ref"
    if out_is == "a file":
        out.write_text("keep me")
    else:
        out.mkdir()
        (out / "keep.txt").write_text("keep me")
    argv = ["references", command, str(glb), "--name", "x", "--out", str(out)]
    argv += ["--feature-points", str(fps)]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    message = "is not a directory" if out_is == "a file" else "exists and is not empty"
    assert len(err) == 1 and str(out) in err[0] and message in err[0], err


def test_authoring_names_the_feature_point_file_that_lacks_points(files, tmp_path, capsys, no_work):
    glb, _ = files
    fps = tmp_path / "fp.json"
    fps.write_text('{"feature_points": {"nose_tip": [0, 0, 1]}}')
    argv = ["references", "author", str(glb), "--feature-points", str(fps), "--name", "x", "--out", str(tmp_path / "r")]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(f"facerig: error: {fps}: lacks the standard feature points ["), err


def test_a_fifo_among_a_batchs_sources_fails_alone_without_blocking(tmp_path):
    src = tmp_path / "src"
    src.mkdir()
    os.mkfifo(src / "pipe.obj")
    (src / "empty.obj").write_bytes(b"")
    dst = tmp_path / "dst"
    # a subprocess with a timeout: hashing the FIFO to resume the batch blocked for ever
    argv = [sys.executable, "-m", "facerig", "batch", str(src), "--out", str(dst), "--format", "glb"]
    r = subprocess.run(argv, capture_output=True, text=True, timeout=90)
    assert r.returncode == 3, r.stderr
    summary = json.loads((dst / "summary.json").read_text())
    errors = {a["source"]: a["error"] for a in summary["assets"]}
    assert [a["status"] for a in summary["assets"]] == ["failed", "failed"]
    assert "is a FIFO" in errors["pipe.obj"] and "is empty" in errors["empty.obj"], errors
