"""The ingest hook (facerig.ingest), the one-file transaction it shares with `facerig rig`, and
the content hashes that decide what a rerun skips."""

import json
import os

import pytest

import facerig
from devkit.assets import write_bad, write_head
from facerig.errors import InputError
from facerig.ingest import IngestResult, asset_record, ingest, rig_file
from facerig.io.hashing import asset_files, referenced_files
from facerig.io.schemas import schema_errors
from facerig.outputs.transaction import STAGING_PREFIX, StagedOutputs, remove_stale_staging

#: What is tested is the ingest (outputs, stamps, failures, resume), not the rig: no expression
#: shapes, no dense refinement.
LEAN = {"shapes": "none", "refine": False}
FAST = {"resolution": 128, **LEAN}


@pytest.fixture(scope="module")
def head(tmp_path_factory):
    return write_head(tmp_path_factory.mktemp("src") / "head.obj", "human", seed=3)


def listing(folder):
    return sorted(p.relative_to(folder).as_posix() for p in folder.rglob("*"))


def test_facerig_ingest_is_the_function_even_once_its_module_is_imported():
    import facerig.ingest as imported  # binds the submodule to the package: the name stays the function

    assert facerig.ingest is ingest is imported and callable(facerig.ingest)
    assert facerig.IngestResult is IngestResult and "ingest" in dir(facerig)


def test_ingest_writes_the_formats_the_report_and_the_stamp(tmp_path, head):
    out = tmp_path / "out"
    result = ingest(head, out, formats=("glb", ".USDC"), **FAST)
    assert result.status == "ok" and result.ok and result.error is None
    assert result.outputs == (out / "head.glb", out / "head.usdc")
    assert listing(out) == ["head.facerig-hash", "head.glb", "head.report.json", "head.usdc"]
    report = json.loads((out / "head.report.json").read_text())
    assert report == result.report and schema_errors(report, "rig-report") == []
    assert result.reference == report["reference"]["name"] in ("human", "cartoon")
    assert report["outputs"] == [str(out / "head.glb"), str(out / "head.usdc")]
    assert result.warnings == tuple(report["warnings"])
    stamp = json.loads((out / "head.facerig-hash").read_text())
    assert result.review_path is None
    assert stamp["inputs"] == result.inputs_hash and sorted(stamp["outputs"]) == [
        "head.glb",
        "head.report.json",
        "head.usdc",
    ]


@pytest.mark.parametrize(
    "make,problem",
    [
        (lambda d: d / "missing.obj", "file not found"),
        (lambda d: write_bad(d / "bad.obj"), "cannot read the mesh"),
        (lambda d: (d / "empty.ply").touch() or d / "empty.ply", "empty"),
    ],
)
def test_a_bad_asset_is_a_failed_result_and_writes_nothing(tmp_path, make, problem):
    asset = make(tmp_path)
    out = tmp_path / "out"
    result = ingest(asset, out, **FAST)
    assert result.status == "failed" and not result.ok
    assert result.error.startswith(f"{asset}: ") and problem in result.error and "\n" not in result.error
    assert result.outputs == () and result.report is None
    assert not out.exists() or listing(out) == []


def test_a_bug_the_asset_triggers_is_a_failed_result_too(tmp_path, head, monkeypatch):
    import facerig.outputs.export

    def broken(*args, **kwargs):
        raise ZeroDivisionError("float division by zero")

    monkeypatch.setattr(facerig.outputs.export, "export_rig", broken)
    result = ingest(head, tmp_path / "out", **FAST)
    assert result.status == "failed"
    assert result.error == f"{head}: internal error: ZeroDivisionError: float division by zero"
    assert not (tmp_path / "out").exists()  # the folder the run made is removed with its staging


def test_the_callers_mistakes_raise_before_the_asset_is_read(tmp_path):
    nowhere = tmp_path / "not-read.obj"
    with pytest.raises(TypeError, match="resolutin"):
        ingest(nowhere, tmp_path, resolutin=128)
    with pytest.raises(InputError, match="unknown output format 'fbx'"):
        ingest(nowhere, tmp_path, formats=("glb", "fbx"))
    with pytest.raises(InputError, match="unknown reference 'nobody'"):
        ingest(nowhere, tmp_path, reference="nobody")
    (tmp_path / "file").write_text("")
    with pytest.raises(InputError, match="the output folder is a file"):
        ingest(nowhere, tmp_path / "file")


@pytest.mark.parametrize("interruption", [RuntimeError("the disk is full"), KeyboardInterrupt()])
def test_a_failure_at_the_last_moment_leaves_existing_outputs_as_they_were(tmp_path, head, interruption):
    out = tmp_path / "out"
    glb, report = out / "head.glb", out / "head.report.json"
    out.mkdir()
    glb.write_bytes(b"earlier good output")
    staged = []

    def fail(stage, rigged):
        staged.extend(tmp for tmp, _ in stage.staged())
        raise interruption

    with pytest.raises(type(interruption)):
        rig_file(head, [glb, out / "head.usda"], report, also=fail, **FAST)
    assert len(staged) == 3 and all(STAGING_PREFIX in str(p) for p in staged)  # everything was written ...
    assert glb.read_bytes() == b"earlier good output"  # ... and nothing replaced or added
    assert listing(out) == ["head.glb"]


def test_resume_skips_what_did_not_change_and_redoes_what_did(tmp_path):
    src, out = tmp_path / "src", tmp_path / "out"
    head = write_head(src / "head.obj", "human", seed=5)
    first = ingest(head, out, formats="glb", resume=True, **FAST)
    assert first.status == "ok"
    glb_time = (out / "head.glb").stat().st_mtime_ns
    again = ingest(head, out, formats="glb", resume=True, **FAST)
    assert again.status == "skipped" and again.outputs == first.outputs and again.inputs_hash == first.inputs_hash
    assert again.report == first.report and (out / "head.glb").stat().st_mtime_ns == glb_time
    assert ingest(head, out, formats="glb", resume=True, resolution=144, **LEAN).status == "ok"  # other options
    assert ingest(head, out, formats="glb", resume=True, resolution=144, **LEAN).status == "skipped"
    assert ingest(head, out, formats="glb", resume=False, resolution=144, **LEAN).status == "ok"  # not asked to resume
    (out / "head.glb").write_bytes(b"edited by hand")  # an output changed since: done again
    assert ingest(head, out, formats="glb", resume=True, resolution=144, **LEAN).status == "ok"
    write_head(head, "human", seed=6)  # the asset changed
    assert ingest(head, out, formats="glb", resume=True, resolution=144, **LEAN).status == "ok"


def test_the_hash_covers_every_file_an_obj_refers_to(tmp_path):
    head = write_head(tmp_path / "head.obj")
    (tmp_path / "skin.mtl").write_text("newmtl skin\nmap_Kd -s 1 1 1 textures/skin albedo.png\nbump normal.png\n")
    (tmp_path / "textures").mkdir()
    (tmp_path / "textures" / "skin albedo.png").write_bytes(b"png 1")
    head.write_text("mtllib skin.mtl\n" + head.read_text())
    assert referenced_files(head) == [
        tmp_path / "skin.mtl",
        tmp_path / "textures/skin albedo.png",
        tmp_path / "normal.png",
    ]
    files = asset_files(head)
    assert list(files) == ["head.obj", "skin.mtl", "textures/skin albedo.png", "normal.png"]
    assert files["normal.png"] is None  # missing: adding it later changes the hash
    before = asset_record(head, "auto", {}, ("glb",))["hash"]
    (tmp_path / "textures" / "skin albedo.png").write_bytes(b"png 2")
    changed = asset_record(head, "auto", {}, ("glb",))["hash"]
    (tmp_path / "normal.png").write_bytes(b"png")
    added = asset_record(head, "auto", {}, ("glb",))["hash"]
    assert len({before, changed, added}) == 3
    assert asset_record(head, "auto", {}, ("glb", "usdc"))["hash"] != added  # formats count
    assert asset_record(head, "human", {}, ("glb",))["hash"] != added  # so does the reference
    assert asset_record(head, "auto", {"resolution": 256}, ("glb",))["hash"] != added  # and the options
    assert asset_record(head, "auto", {"facing": "auto", "resolution": 512}, ("glb",))["hash"] == added  # defaults


def test_the_hash_covers_gltf_buffers_and_images_ply_textures_and_usd_layers(tmp_path):
    gltf = tmp_path / "head.gltf"
    doc = {
        "asset": {"version": "2.0"},
        "buffers": [{"uri": "head%20data.bin", "byteLength": 4}, {"uri": "data:application/octet-stream;base64,AAAA"}],
        "images": [{"uri": "tex/albedo.png"}],
    }
    gltf.write_text(json.dumps(doc))
    assert referenced_files(gltf) == [tmp_path / "head data.bin", tmp_path / "tex/albedo.png"]
    ply = tmp_path / "head.ply"
    ply.write_bytes(b"ply\nformat ascii 1.0\ncomment TextureFile skin.png\nelement vertex 0\nend_header\n")
    assert referenced_files(ply) == [tmp_path / "skin.png"]
    (tmp_path / "sub.usda").write_text("#usda 1.0\n")
    usda = tmp_path / "head.usda"
    usda.write_text("#usda 1.0\n(\n    subLayers = [@./sub.usda@]\n)\n")
    assert referenced_files(usda) == [tmp_path / "sub.usda"]
    assert referenced_files(tmp_path / "head.stl") == []


def test_staged_outputs_appear_together_the_writers_extra_files_first_and_the_last_asked_last(tmp_path):
    a, b = tmp_path / "x" / "a.gltf", tmp_path / "y" / "b.json"
    with StagedOutputs() as stage:
        tmp = stage.path(a)
        tmp.write_text("gltf")
        (tmp.parent / "a.bin").write_bytes(b"bin")  # what a .gltf writer adds beside it
        stage.path(b).write_text("{}")
        for folder in ("x", "y"):  # nothing but one hidden staging folder each, so far
            assert [p.name[: len(STAGING_PREFIX)] for p in (tmp_path / folder).iterdir()] == [STAGING_PREFIX]
        assert not a.exists() and not b.exists()
        assert stage.commit() == [tmp_path / "x" / "a.bin", a, b]
    assert listing(tmp_path) == ["x", "x/a.bin", "x/a.gltf", "y", "y/b.json"]


def test_staging_left_by_a_dead_process_is_removed_and_a_live_ones_kept(tmp_path):
    import socket
    import subprocess
    import sys

    host = socket.gethostname().replace("-", "_")
    gone = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"], capture_output=True, text=True)
    dead = tmp_path / f"{STAGING_PREFIX}{host}-{int(gone.stdout)}-abc"
    alive = tmp_path / f"{STAGING_PREFIX}{host}-{os.getpid()}-def"
    other = tmp_path / f"{STAGING_PREFIX}elsewhere-{int(gone.stdout)}-ghi"
    for d in (dead, alive, other):
        d.mkdir()
        (d / "head.glb").write_bytes(b"partial")
    assert remove_stale_staging(tmp_path) == [dead]
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted([alive.name, other.name])
