import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest
import trimesh

import facerig
from devkit.procedural import procedural_head, procedural_reference
from facerig.io.schemas import schema_errors
from facerig.references.package import save_reference


def run(*args):
    # the command runs the very package these tests import (installed, or a source tree)
    env = {**os.environ, "PYTHONPATH": str(Path(facerig.__file__).resolve().parent.parent)}
    return subprocess.run(
        [sys.executable, "-m", "facerig", *map(str, args)],
        capture_output=True,
        text=True,
        cwd=tempfile.gettempdir(),
        env=env,
    )


@pytest.fixture(scope="module")
def ref_dir(tmp_path_factory):
    d = tmp_path_factory.mktemp("ref") / "proc"
    save_reference(procedural_reference(None, "human", subdivisions=4, name="proc"), d)
    return d


@pytest.fixture(scope="module")
def target_obj(tmp_path_factory):
    mesh, _ = procedural_head(3, "human", subdivisions=4)
    p = tmp_path_factory.mktemp("t") / "face.obj"
    trimesh.Trimesh(mesh.vertices, mesh.triangles, process=False).export(p)
    return p


def test_rig_writes_a_report_that_matches_the_schema(tmp_path, ref_dir, target_obj):
    rep = tmp_path / "out" / "report.json"
    r = run("rig", target_obj, "--reference", ref_dir, "--report", rep, "--resolution", 192)
    assert r.returncode == 0, r.stderr
    data = json.loads(rep.read_text())
    assert schema_errors(data, "rig-report") == []
    assert data["reference"]["name"] == "proc"
    assert data["target"]["path"] == str(target_obj)
    assert len(data["feature_points"]) == 20


@pytest.mark.parametrize(
    "make,problem",
    [
        (lambda d: d / "nope.obj", "file not found"),
        (lambda d: (d / "bad.obj").write_bytes(b"v 1 2\nf 1 2 9\n") and d / "bad.obj", ""),
        (lambda d: (d / "empty.obj").write_text("# no faces\nv 0 0 0\n") and d / "empty.obj", "empty"),
    ],
)
def test_bad_target_exits_2_with_one_line_and_writes_nothing(tmp_path, ref_dir, make, problem):
    target = make(tmp_path)
    rep = tmp_path / "report.json"
    r = run("rig", target, "--reference", ref_dir, "--report", rep)
    assert r.returncode == 2, (r.returncode, r.stderr)
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and str(target) in lines[0] and problem in lines[0]
    assert not rep.exists()
    assert sorted(p.name for p in tmp_path.iterdir() if p.name.startswith(".")) == []


def test_missing_reference_exits_2(tmp_path, target_obj):
    rep = tmp_path / "report.json"
    r = run("rig", target_obj, "--reference", tmp_path / "no-such-ref", "--report", rep)
    assert r.returncode == 2
    assert len(r.stderr.strip().splitlines()) == 1 and "reference not found" in r.stderr
    assert not rep.exists()


def test_broken_reference_manifest_exits_2(tmp_path, target_obj):
    d = tmp_path / "broken"
    d.mkdir()
    (d / "reference.json").write_text('{"name": "x"}')
    r = run("rig", target_obj, "--reference", d, "--report", tmp_path / "r.json")
    assert r.returncode == 2 and "reference.json" in r.stderr and "bad reference manifest" in r.stderr


def test_pin_file(tmp_path, ref_dir, target_obj):
    pin = tmp_path / "pin.json"
    pin.write_text(json.dumps({"feature_points": {"chin": [0.0, -7.9, 8.0]}}))
    rep = tmp_path / "r.json"
    r = run("rig", target_obj, "--reference", ref_dir, "--report", rep, "--pin", pin, "--resolution", 160)
    assert r.returncode == 0, r.stderr
    assert json.loads(rep.read_text())["feature_points"]["chin"] == [0.0, -7.9, 8.0]
    bad = tmp_path / "bad.json"
    bad.write_text("[1, 2]")
    r = run("rig", target_obj, "--reference", ref_dir, "--report", rep, "--pin", bad)
    assert r.returncode == 2 and str(bad) in r.stderr


def test_help_lists_the_commands():
    r = run("--help")
    assert r.returncode == 0 and "rig" in r.stdout and "demo" in r.stdout


def test_animation_tracks_go_into_the_outputs(tmp_path, ref_dir, target_obj):
    import numpy as np
    import pygltflib

    from facerig.references.package import read_reference_package
    from facerig.skinning.animation import save_animation
    from facerig.skinning.skeleton import JointAnimation

    ref = read_reference_package(ref_dir)
    chin = ref.joint_names.index("chin")
    rest = ref.joint_positions[chin] - ref.joint_positions[0]
    times = np.array([0.0, 0.5, 1.0])
    tracks = rest[None, None, :] + np.array([[[0, 0, 0]], [[0, -0.8, 0.2]], [[0, 0, 0]]])
    anim = tmp_path / "anim.json"
    save_animation(JointAnimation(("chin",), times, tracks), anim)
    glb, usd = tmp_path / "face.glb", tmp_path / "face.usda"
    r = run(
        "rig", target_obj, "--reference", ref_dir, "--out", glb, "--out", usd, "--animation", anim, "--resolution", 160
    )
    assert r.returncode == 0, r.stderr
    doc = pygltflib.GLTF2().load(str(glb))
    assert len(doc.animations) == 1
    assert "SkelAnimation" in usd.read_text()
    # an animation of a joint the rig does not have is bad input, and nothing is written
    bad = tmp_path / "bad.json"
    save_animation(JointAnimation(("ear",), times, tracks), bad)
    out = tmp_path / "never.glb"
    r = run("rig", target_obj, "--reference", ref_dir, "--out", out, "--animation", bad)
    assert r.returncode == 2 and "ear" in r.stderr and not out.exists()


def test_auto_reference_reports_every_candidate(tmp_path, target_obj):
    rep = tmp_path / "r.json"
    r = run("rig", target_obj, "--report", rep, "--resolution", 160)  # --reference defaults to auto
    assert r.returncode == 0, r.stderr
    data = json.loads(rep.read_text())
    names = {c["name"] for c in data["reference_candidates"]}
    assert {"human", "cartoon"} <= names
    assert data["reference"]["name"] in names
    assert schema_errors(data, "rig-report") == []


def test_demo_writes_every_format_and_a_preview(tmp_path):
    out = tmp_path / "demo"
    r = run("demo", "--out", out, "--resolution", 256)
    assert r.returncode == 0, r.stderr
    names = sorted(p.name for p in out.iterdir())
    assert {"face.glb", "face.usda", "face.usdc", "preview.png", "report.json"} <= set(names)
    data = json.loads((out / "report.json").read_text())
    assert data["reference"]["name"] == "human" and schema_errors(data, "rig-report") == []
    assert data["target"]["path"].startswith("built-in sample face") and data["target"]["meters_per_unit"] == 1.0
    # a real rig (sparse authored weights, so sets of four with unused slots) validates too
    for name in ("face.glb", "face.usdc"):
        v = run("validate", out / name)
        assert v.returncode == 0 and ": valid (" in v.stdout, v.stdout + v.stderr


def test_a_closed_pipe_is_not_an_internal_error(tmp_path):
    # `facerig references list | head -1`: the reader leaves early
    import subprocess
    import sys

    p = subprocess.Popen(
        [sys.executable, "-m", "facerig", "references", "list"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        cwd=Path(__file__).resolve().parents[1],
    )
    p.stdout.close()
    err = p.stderr.read().decode()
    assert p.wait() in (0, 141) and "internal error" not in err, err
