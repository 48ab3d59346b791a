"""facerig.pyblish.ExtractFaceRig run by pyblish's own engine."""

import json
import shutil

import pytest

from devkit.assets import write_bad, write_head
from devkit.clients import require_module
from facerig.io.schemas import schema_errors

require_module("pyblish", "pip install 'facerig[pyblish]', part of the test extra")

import pyblish.api  # noqa: E402
import pyblish.util  # noqa: E402

from facerig.pyblish import ExtractFaceRig  # noqa: E402


@pytest.fixture()
def extractor(monkeypatch):
    monkeypatch.setattr(ExtractFaceRig, "options", {"resolution": 128})
    return ExtractFaceRig


def face_instance(context, name, path, **data):
    instance = context.create_instance(name, family="face")
    instance.data.update(path=str(path), **data)
    return instance


def test_a_good_instance_publishes_its_rig_and_a_bad_one_fails_alone(tmp_path, extractor):
    head = write_head(tmp_path / "src" / "head.obj", "human", seed=2)
    bad = write_bad(tmp_path / "src" / "broken.obj")
    context = pyblish.api.Context()
    good = face_instance(context, "head", head, stagingDir=str(tmp_path / "stage" / "head"))
    broken = face_instance(context, "broken", bad, stagingDir=str(tmp_path / "stage" / "broken"))
    other = context.create_instance("prop", family="model")  # not a face: left alone
    other.data["path"] = str(bad)

    pyblish.util.publish(context, plugins=[extractor])

    results = {r["instance"].name: r for r in context.data["results"] if r["plugin"] is extractor}
    assert sorted(results) == ["broken", "head"]
    assert results["head"]["success"] and results["head"]["error"] is None
    assert not results["broken"]["success"]
    assert str(results["broken"]["error"]).startswith(f"{bad}: cannot read the mesh")
    staging = tmp_path / "stage" / "head"
    assert good.data["representations"] == [
        {"name": "glb", "ext": "glb", "files": "head.glb", "stagingDir": str(staging)},
        {"name": "usdc", "ext": "usdc", "files": "head.usdc", "stagingDir": str(staging)},
    ]
    for rep in good.data["representations"]:
        assert (staging / rep["files"]).stat().st_size > 0
    report = good.data["facerigReport"]
    assert schema_errors(report, "rig-report") == []
    assert report == json.loads((staging / "head.report.json").read_text())
    assert broken.data["facerigReport"] is None and "representations" not in broken.data
    assert not (tmp_path / "stage" / "broken").exists() or not any((tmp_path / "stage" / "broken").iterdir())
    assert "representations" not in other.data


def test_per_instance_formats_a_gltf_with_its_bin_and_a_staging_dir_made_when_missing(tmp_path, extractor):
    head = write_head(tmp_path / "head.ply", "cartoon", seed=9)
    context = pyblish.api.Context()
    instance = face_instance(
        context, "toon", head, facerigFormats=["gltf"], facerigReference="cartoon", facerigOptions={"max_influences": 4}
    )
    pyblish.util.publish(context, plugins=[extractor])
    assert all(r["success"] for r in context.data["results"]), [r["error"] for r in context.data["results"]]
    staging = instance.data["stagingDir"]
    assert instance.data["representations"] == [
        {"name": "gltf", "ext": "gltf", "files": ["head.gltf", "head.bin"], "stagingDir": staging}
    ]
    report = instance.data["facerigReport"]
    assert report["reference"]["name"] == "cartoon" and report["weights"]["max_influences"] <= 4
    shutil.rmtree(staging)


def test_the_extractor_is_an_instance_plugin_at_extractor_order_for_faces():
    assert issubclass(ExtractFaceRig, pyblish.api.InstancePlugin)
    assert ExtractFaceRig.order == pyblish.api.ExtractorOrder and ExtractFaceRig.families == ["face"]
    assert ExtractFaceRig in pyblish.api.plugins_by_family([ExtractFaceRig], "face")
