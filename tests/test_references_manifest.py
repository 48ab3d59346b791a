"""Reference manifests: the built-in ones validate; broken ones are refused with one line."""

import copy
import json
import shutil

import pytest

from facerig.errors import InputError
from facerig.io.resources import data_dir
from facerig.io.schemas import schema_errors
from facerig.references.package import read_reference_package

BUILTIN = ("human", "cartoon")


@pytest.mark.parametrize("name", BUILTIN)
def test_builtin_manifest_is_valid(name):
    manifest = json.loads((data_dir("references") / name / "reference.json").read_text())
    assert schema_errors(manifest, "reference") == []
    ref = read_reference_package(data_dir("references") / name)
    assert ref.name == name and ref.kind == name
    assert len(ref.feature_points) == 20
    assert ref.joint_names[0] == "root"
    assert manifest["signature"]["method"].startswith("depth-grid")


def _broken(manifest, how):
    m = copy.deepcopy(manifest)
    if how == "missing_fp":
        del m["feature_points"]["nose_tip"]
    elif how == "bad_name":
        m["name"] = "has spaces"
    elif how == "bad_version":
        m["format_version"] = 7
    elif how == "bad_vec":
        m["feature_points"]["chin"] = [0, 1]
    elif how == "no_files":
        del m["files"]
    elif how == "bad_facing":
        m["facing"] = "forward"
    return m


@pytest.mark.parametrize("how", ["missing_fp", "bad_name", "bad_version", "bad_vec", "no_files", "bad_facing"])
def test_bad_manifest_is_refused(tmp_path, how):
    src = data_dir("references") / "human"
    manifest = json.loads((src / "reference.json").read_text())
    bad = _broken(manifest, how)
    assert schema_errors(bad, "reference"), how
    d = tmp_path / "bad"
    shutil.copytree(src, d)
    (d / "reference.json").write_text(json.dumps(bad))
    with pytest.raises(InputError) as err:
        read_reference_package(d)
    assert "\n" not in str(err.value) and "reference.json" in str(err.value)


def test_not_json_and_missing(tmp_path):
    d = tmp_path / "r"
    d.mkdir()
    with pytest.raises(InputError, match="no reference.json"):
        read_reference_package(d)
    (d / "reference.json").write_text("{not json")
    with pytest.raises(InputError, match="invalid JSON"):
        read_reference_package(d)
