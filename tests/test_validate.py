"""Deliberately broken outputs: each validator must catch them (so a green result means something)."""

import json
from pathlib import Path

import numpy as np
import pytest
from pxr import Usd, UsdSkel, Vt

from devkit.clients import node_modules
from devkit.rigs import make_rig
from facerig.cli.validate import register
from facerig.errors import InputError
from facerig.io.gltf import GltfAsset
from facerig.outputs.export import export_rig
from facerig.outputs.validate import khronos, node_modules_dir, validate_file
from facerig.plugins.gltf import build_gltf


@pytest.fixture(scope="module")
def rig():
    return make_rig(subdivisions=2)


# -- glTF ---------------------------------------------------------------------------------------
def _broken_glb(rig, path, edit):
    """Write a GLB after ``edit(doc, arrays)`` changed the document or the attribute arrays."""
    doc, blob = build_gltf(rig)
    doc.set_binary_blob(blob)
    attrs = doc.meshes[0].primitives[0].attributes
    asset = GltfAsset(doc, path)
    arrays = {name: asset.accessor(getattr(attrs, name)).copy() for name in ("POSITION", "JOINTS_0", "WEIGHTS_0")}
    edit(doc, arrays)
    blob = bytearray(blob)
    for name, a in arrays.items():  # the exporter writes each attribute as one tight buffer view
        v = doc.bufferViews[doc.accessors[getattr(attrs, name)].bufferView]
        blob[v.byteOffset : v.byteOffset + v.byteLength] = a.tobytes()
    doc.set_binary_blob(bytes(blob))
    doc.save_binary(str(path))
    return path


def _scale_weights(doc, a):
    a["WEIGHTS_0"][:] *= 0.9


def _joint_out_of_range(doc, a):
    a["JOINTS_0"][0, 0] = 200


def _joint_twice(doc, a):
    a["JOINTS_0"][5, 1] = a["JOINTS_0"][5, 0]


def _bad_bounds(doc, a):
    acc = doc.accessors[doc.meshes[0].primitives[0].attributes.POSITION]
    acc.max = [acc.max[0] + 1.0] + acc.max[1:]


def _mesh_node_moved(doc, a):
    doc.nodes[0].translation = [0.0, 1.0, 0.0]


def _negative_weight(doc, a):
    w = a["WEIGHTS_0"]  # move 0.4 from the second weight to the first: the sum stays 1
    w[3, 0] += 0.4
    w[3, 1] -= 0.4
    assert w[3, 1] < 0


CASES = [
    ("weights_not_normalized", _scale_weights, "ACCESSOR_WEIGHTS_NON_NORMALIZED", "do not sum to 1"),
    ("joint_out_of_range", _joint_out_of_range, "ACCESSOR_JOINTS_INDEX_OOB", "outside"),
    ("joint_twice", _joint_twice, "ACCESSOR_JOINTS_INDEX_DUPLICATE", "twice"),
    ("position_bounds", _bad_bounds, "ACCESSOR_MAX_MISMATCH", "min/max"),
    ("skinned_node_transform", _mesh_node_moved, "NODE_SKINNED_MESH_LOCAL_TRANSFORMS", "carries a transform"),
]


@pytest.mark.parametrize("name, edit, khronos_code, own_text", CASES, ids=[c[0] for c in CASES])
def test_gltf_validators_catch_broken_files(rig, tmp_path, name, edit, khronos_code, own_text):
    node_modules()
    path = _broken_glb(rig, tmp_path / f"{name}.glb", edit)
    rep = validate_file(path)
    assert not rep.ok
    khronos = [m for m in rep.errors + rep.warnings if m.startswith("glTF-Validator")]
    own = [m for m in rep.errors if not m.startswith("glTF-Validator")]
    assert any(khronos_code in m for m in khronos), rep.summary()
    assert any(own_text in m for m in own), rep.summary()


def test_gltf_negative_weight_caught_by_own_checks(rig, tmp_path):
    path = _broken_glb(rig, tmp_path / "neg.glb", _negative_weight)
    rep = validate_file(path)
    assert any("negative" in m for m in rep.errors), rep.summary()


def test_unbroken_control_is_valid(rig, tmp_path):
    node_modules()
    path = _broken_glb(rig, tmp_path / "fine.glb", lambda doc, a: None)
    rep = validate_file(path)
    assert rep.ok, rep.summary()


# -- USD ----------------------------------------------------------------------------------------
def _broken_usd(rig, path, edit):
    export_rig(rig, path)
    stage = Usd.Stage.Open(str(path))
    edit(stage, UsdSkel.BindingAPI(stage.GetPrimAtPath("/Face/Mesh")))
    stage.GetRootLayer().Save()
    return path


def _usd_scale_weights(stage, api):
    pv = api.GetJointWeightsPrimvar()
    pv.Set(Vt.FloatArray.FromNumpy(np.array(pv.Get(), dtype=np.float32) * 0.9))


def _usd_index_out_of_range(stage, api):
    pv = api.GetJointIndicesPrimvar()
    a = np.array(pv.Get(), dtype=np.int32)
    a[0] = 99
    pv.Set(Vt.IntArray.FromNumpy(a))


def _usd_negative_weight(stage, api):
    pv = api.GetJointWeightsPrimvar()
    a = np.array(pv.Get(), dtype=np.float32).reshape(-1, 8)
    a[2, 0] += 0.5
    a[2, 1] -= 0.5
    pv.Set(Vt.FloatArray.FromNumpy(a.ravel()))


def _usd_element_size(stage, api):
    api.GetJointIndicesPrimvar().SetElementSize(3)


def _usd_no_up_axis(stage, api):
    stage.ClearMetadata("upAxis")


def _usd_uniform_interpolation(stage, api):
    api.GetJointWeightsPrimvar().SetInterpolation("uniform")


USD_CASES = [
    ("weights_not_normalized", _usd_scale_weights, "do not sum to 1"),
    ("joint_out_of_range", _usd_index_out_of_range, "outside"),
    ("negative_weight", _usd_negative_weight, "negative"),
    ("element_size", _usd_element_size, "elementSize"),
    ("no_up_axis", _usd_no_up_axis, "MissingUpAxisMetadata"),
    ("interpolation", _usd_uniform_interpolation, "interpolation"),
]


@pytest.mark.parametrize("name, edit, text", USD_CASES, ids=[c[0] for c in USD_CASES])
def test_usd_validation_catches_broken_files(rig, tmp_path, name, edit, text):
    path = _broken_usd(rig, tmp_path / f"{name}.usda", edit)
    rep = validate_file(path)
    assert not rep.ok
    assert any(text in m for m in rep.errors + rep.warnings), rep.summary()


def test_usd_skinning_check_compares_for_real(rig, tmp_path, monkeypatch):
    """A linear blend skinning that disagrees with UsdSkel by 0.1 % must be reported."""
    import facerig.outputs.validate.usd as v

    path = export_rig(rig, tmp_path / "face.usdc")[0]
    assert validate_file(path).ok
    real = v.linear_blend_skinning
    monkeypatch.setattr(v, "linear_blend_skinning", lambda *a, **k: real(*a, **k) * 1.001)
    rep = validate_file(path)
    assert any("UsdSkel skinning differs" in m for m in rep.errors), rep.summary()


def test_usd_diagnostics_count_as_failures(rig, tmp_path):
    """UsdSkel warns (and does not fail) on a skeleton whose bindTransforms are too few."""
    path = export_rig(rig, tmp_path / "face.usda")[0]
    stage = Usd.Stage.Open(str(path))
    skel = UsdSkel.Skeleton(stage.GetPrimAtPath("/Face/Skeleton"))
    skel.GetBindTransformsAttr().Set(skel.GetBindTransformsAttr().Get()[:-1])
    stage.GetRootLayer().Save()
    rep = validate_file(path)
    assert not rep.ok and rep.errors + rep.warnings, rep.summary()


def test_unreadable_usd_is_an_error(tmp_path):
    path = tmp_path / "junk.usda"
    path.write_text("#usda 1.0\n(\n this is not usd\n")
    rep = validate_file(path)
    assert not rep.ok


# -- the command --------------------------------------------------------------------------------
def _cli(argv):
    import argparse

    parser = argparse.ArgumentParser(prog="facerig")
    register(parser.add_subparsers(dest="command"))
    args = parser.parse_args(argv)
    return args.func(args)


def test_cli_exit_codes(rig, tmp_path, capsys):
    good = export_rig(rig, tmp_path / "good.usda")[0]
    bad = _broken_usd(rig, tmp_path / "bad.usda", _usd_scale_weights)
    assert _cli(["validate", str(good)]) == 0
    assert "valid" in capsys.readouterr().out
    assert _cli(["validate", str(bad), "--json"]) == 1
    doc = json.loads(capsys.readouterr().out)
    assert doc["ok"] is False and doc["errors"]
    with pytest.raises(InputError, match="file not found"):
        _cli(["validate", str(tmp_path / "missing.glb")])
    (tmp_path / "x.obj").write_text("v 0 0 0\n")
    with pytest.raises(InputError, match="cannot validate"):
        _cli(["validate", str(tmp_path / "x.obj")])


def test_missing_validator_is_reported_as_skipped(rig, tmp_path, monkeypatch):
    monkeypatch.setenv("PATH", "/nonexistent")
    path = export_rig(rig, tmp_path / "face.glb")[0]
    rep = validate_file(path)
    assert "Khronos glTF-Validator" in rep.skipped
    assert rep.ok  # facerig's own checks still ran and passed
    # ... but the first line says the strongest validator did not look at the file
    assert rep.summary().splitlines()[0] == f"{path}: valid (gltf), NOT checked by the Khronos glTF-Validator"
    strict = validate_file(path, strict=True)
    assert not strict.ok and strict.errors == ["Khronos glTF-Validator did not run (strict)"]
    assert strict.to_dict()["strict"] is True and validate_file(path).to_dict()["strict"] is False


def test_the_validator_is_found_where_users_install_it(tmp_path, monkeypatch):
    """npm install -g (found through the real npm's `npm root -g`), NODE_PATH, FACERIG_NODE_MODULES."""
    import shutil

    from devkit.clients import require
    from facerig.outputs.validate.khronos import missing_reason

    installed = node_modules()
    require(shutil.which("npm") is not None, "npm is not on PATH")
    monkeypatch.delenv("FACERIG_NODE_MODULES", raising=False)
    monkeypatch.delenv("NODE_PATH", raising=False)
    monkeypatch.chdir(tmp_path)  # no .tools here
    monkeypatch.setenv("NPM_CONFIG_PREFIX", str(tmp_path / "empty-prefix"))
    checkout = Path(khronos.__file__).resolve().parents[3]
    if (checkout / "pipeline").is_dir():  # an editable install finds the checkout's .tools
        assert node_modules_dir() == checkout / ".tools" / "node" / "node_modules"
        return
    assert node_modules_dir() is None and "npm root -g" in missing_reason()
    prefix = tmp_path / "prefix"
    (prefix / "lib" / "node_modules").mkdir(parents=True)
    (prefix / "lib" / "node_modules" / "gltf-validator").symlink_to(installed / "gltf-validator")
    monkeypatch.setenv("NPM_CONFIG_PREFIX", str(prefix))
    assert node_modules_dir() == prefix / "lib" / "node_modules"
    monkeypatch.setenv("NPM_CONFIG_PREFIX", str(tmp_path / "empty-prefix"))
    monkeypatch.setenv("NODE_PATH", f"{tmp_path / 'nothing'}:{installed}")
    assert node_modules_dir() == installed
    monkeypatch.setenv("FACERIG_NODE_MODULES", str(prefix / "lib" / "node_modules"))
    assert node_modules_dir() == prefix / "lib" / "node_modules"  # the variable comes first


def test_gltf_without_its_bin_is_invalid(rig, tmp_path):
    gltf, bin_path = export_rig(rig, tmp_path / "face.gltf")
    bin_path.unlink()
    rep = validate_file(gltf)
    assert not rep.ok and rep.errors, rep.summary()


def test_the_package_keeps_its_public_names():
    import facerig.outputs.validate as v
    from facerig.io.gltf import read_gltf
    from facerig.outputs.validate import gltf, khronos, usd

    assert v.read_gltf is read_gltf
    for name in ("node_modules_dir", "run_gltf_validator", "js_script"):
        assert getattr(v, name) is getattr(khronos, name)
    assert usd.ValidationReport is gltf.ValidationReport is v.ValidationReport
    assert not hasattr(v, "register_cli")  # the command line lives in facerig.cli.validate
