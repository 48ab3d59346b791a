"""The input files of every command besides ``facerig rig`` (a rig, a capture, a report): one
that is a folder, a FIFO, a device or empty is exit 2 with one line saying so, the way ``facerig
rig`` says it of a mesh, never "not found", an internal error, or a read that blocks."""

import os
import subprocess
import sys

import pytest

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
