"""The unit of a file that declares none (OBJ, PLY, STL, OFF): centimetres unless ``--units``
says otherwise, with a warning when centimetres make the face smaller than any face."""

import json
import subprocess
import sys
import tempfile

import numpy as np
import pygltflib
import pytest
import trimesh

from devkit.procedural import procedural_head
from facerig.errors import InputError
from facerig.outputs.export import SMALLEST_FACE_M, parse_units, unit_warning


def run(*args):
    """``python -m facerig *args``, as a user runs it."""
    return subprocess.run(
        [sys.executable, "-m", "facerig", *map(str, args)], capture_output=True, text=True, cwd=tempfile.gettempdir()
    )


@pytest.fixture(scope="module")
def metres_obj(tmp_path_factory):
    """A head about 0.3 m across, written in metres (as Blender writes an OBJ)."""
    mesh, _ = procedural_head(3, "human", subdivisions=4)
    p = tmp_path_factory.mktemp("t") / "head_in_metres.obj"
    trimesh.Trimesh(mesh.vertices * 0.01, mesh.triangles, process=False).export(p)
    return p


def _positions(glb):
    doc = pygltflib.GLTF2().load(str(glb))
    acc = doc.accessors[doc.meshes[0].primitives[0].attributes.POSITION]
    return np.array(acc.min), np.array(acc.max)


def _rig(path, out, *flags, reference):
    return run(
        "rig", path, "--reference", reference, "--out", out, "--report", out.with_suffix(".json"),
        "--resolution", 128, "--shapes", "none", *flags,
    )  # fmt: skip


def test_a_file_in_metres_is_written_its_size_with_units_m_and_warned_without(tmp_path, ref_dir, metres_obj):
    source = trimesh.load(metres_obj, process=False).bounds
    r = _rig(metres_obj, tmp_path / "cm.glb", reference=ref_dir)
    assert r.returncode == 0, r.stderr
    assert "declares no unit: written as centimetres" in r.stderr and "--units" in r.stderr
    assert any("declares no unit" in w for w in json.loads((tmp_path / "cm.json").read_text())["warnings"])
    assert np.allclose(_positions(tmp_path / "cm.glb"), source * 0.01, rtol=1e-5, atol=1e-9)

    r = _rig(metres_obj, tmp_path / "m.glb", "--units", "m", reference=ref_dir)
    assert r.returncode == 0, r.stderr
    assert "declares no unit" not in r.stderr
    report = json.loads((tmp_path / "m.json").read_text())
    assert report["target"]["meters_per_unit"] == 1.0
    assert not any("declares no unit" in w for w in report["warnings"])
    assert np.allclose(_positions(tmp_path / "m.glb"), source, rtol=1e-5, atol=1e-7)


@pytest.mark.parametrize("units", ["furlong", "0", "-1", "nan"])
def test_an_unknown_unit_is_one_line_and_nothing_is_written(tmp_path, ref_dir, metres_obj, units):
    r = _rig(metres_obj, tmp_path / "a.glb", "--units", units, reference=ref_dir)
    assert r.returncode == 2 and r.stderr.count("\n") == 1 and "unknown unit" in r.stderr, r.stderr
    assert list(tmp_path.iterdir()) == []


def test_a_unit_for_a_file_that_declares_its_own_is_refused_before_any_work(tmp_path, ref_dir):
    glb = tmp_path / "in.glb"
    trimesh.creation.icosphere().export(glb)
    r = _rig(glb, tmp_path / "a.glb", "--units", "cm", reference=ref_dir)
    assert r.returncode == 2 and r.stderr.count("\n") == 1, r.stderr
    assert "in.glb: declares its own unit" in r.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["in.glb"]


def test_units_by_name_and_number():
    assert [parse_units(u) for u in ("m", "CM", " mm ", "in", "ft", "0.5")] == [1.0, 0.01, 0.001, 0.0254, 0.3048, 0.5]
    for bad in ("", "inf", "-0.01", "metre"):
        with pytest.raises(InputError):
            parse_units(bad)


def test_the_warning_only_for_an_undeclared_unit_that_makes_the_face_too_small():
    mesh, _ = procedural_head(3, "human", subdivisions=3)  # about 31 units across: 31 cm
    assert mesh.meters_per_unit is None and unit_warning(mesh) is None
    small = type(mesh)(mesh.vertices * 0.01, mesh.triangles)
    assert small.diagonal * 0.01 < SMALLEST_FACE_M and "3.1 mm across" in unit_warning(small)
    declared = type(mesh)(mesh.vertices * 0.01, mesh.triangles, meters_per_unit=1.0)
    assert unit_warning(declared) is None


def test_a_directory_given_as_the_target_is_named_a_directory(tmp_path):
    r = run("rig", tmp_path, "--out", tmp_path / "a.glb")
    assert r.returncode == 2 and r.stderr.strip() == f"facerig: error: {tmp_path}: is a directory, expected a mesh file"


def test_a_batch_gives_the_unit_to_the_files_that_declare_none_and_reruns_on_a_new_one(tmp_path, ref_dir, metres_obj):
    src = tmp_path / "src"
    src.mkdir()
    (src / "head.obj").write_bytes(metres_obj.read_bytes())
    trimesh.load(metres_obj, process=False).export(src / "same.glb")  # glTF: metres already
    args = ("batch", src, "--out", tmp_path / "out", "--reference", ref_dir, "--format", "glb", "--resolution", 128)
    r = run(*args, "--units", "m", "--shapes", "none")
    assert r.returncode == 0, r.stdout + r.stderr
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert [a["status"] for a in summary["assets"]] == ["ok", "ok"] and summary["meters_per_unit"] == 1.0
    units = {a["source"]: (a["meters_per_unit"], a["unit_from"]) for a in summary["assets"]}
    assert units == {"head.obj": (1.0, "given"), "same.glb": (1.0, "file")}  # each asset's own
    source = trimesh.load(metres_obj, process=False).bounds
    for name in ("head.glb", "same.glb"):
        assert np.allclose(_positions(tmp_path / "out" / name), source, rtol=1e-5, atol=1e-7), name
    r = run(*args, "--units", "m", "--shapes", "none")
    assert [a["status"] for a in json.loads((tmp_path / "out" / "summary.json").read_text())["assets"]] == [
        "skipped",
        "skipped",
    ]
    r = run(*args, "--shapes", "none")  # centimetres again: the OBJ's rig changes, the glTF's does not
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    statuses = {a["source"]: a["status"] for a in summary["assets"]}
    assert statuses == {"head.obj": "ok", "same.glb": "skipped"} and "meters_per_unit" not in summary
    units = {a["source"]: (a["meters_per_unit"], a["unit_from"]) for a in summary["assets"]}
    assert units == {"head.obj": (0.01, "default"), "same.glb": (1.0, "file")}
    assert np.allclose(_positions(tmp_path / "out" / "head.glb"), source * 0.01, rtol=1e-5, atol=1e-9)
