"""Rig import: a skinned GLB / UsdSkel written here comes back as a reference, weights intact."""

import json

import numpy as np
import pytest

from devkit.rigs import EXTRA
from devkit.rigs import sphere_rig_arrays as _rig
from devkit.rigs import write_skinned_glb as write_glb
from facerig.conventions import FP_NAMES
from facerig.errors import InputError
from facerig.references.package import read_reference_package
from facerig.references.rig_import import import_rig


def dense(n_vertices, n_joints, joints, w):
    out = np.zeros((n_vertices, n_joints))
    np.add.at(out, (np.repeat(np.arange(n_vertices), joints.shape[1]), joints.ravel().astype(int)), w.ravel())
    return out


def test_glb_roundtrip_keeps_every_weight(tmp_path):
    v, t, names, pos, joints, w = _rig()
    glb = tmp_path / "rig.glb"
    write_glb(glb, v, t, names, pos, joints, w)
    ref = import_rig(glb, "studio", "human")
    assert ref.joint_names == tuple(names)
    np.testing.assert_allclose(ref.mesh.vertices, v, atol=1e-6)
    np.testing.assert_allclose(ref.joint_positions, pos, atol=1e-5)
    expect = dense(len(v), len(names), joints, w)
    assert np.abs(ref.dense_weights - expect).max() <= 1e-6
    for e in EXTRA:  # joints with no standard name are kept as extra feature points
        assert e in ref.feature_points
    # and the package written from it reads back with the same weights
    from facerig.references.package import save_reference

    save_reference(ref, tmp_path / "pkg")
    back = read_reference_package(tmp_path / "pkg")
    assert np.abs(back.dense_weights - expect).max() <= 1e-6
    assert back.joint_names == tuple(names)


def test_primitives_sharing_vertices_stay_one_vertex_set(tmp_path):
    v, t, names, pos, joints, w = _rig(4)
    glb = tmp_path / "parts.glb"
    write_glb(glb, v, t, names, pos, joints, w, split=True)
    ref = import_rig(glb, "parts")
    assert ref.mesh.n_vertices == len(v) and ref.mesh.n_triangles == len(t)
    assert ref.mesh.part_names == ("primitive0", "primitive1")
    assert np.abs(ref.dense_weights - dense(len(v), len(names), joints, w)).max() <= 1e-6


def test_joint_map_and_added_root(tmp_path):
    artist = ["Head", *[f"bone{i}" for i in range(20)], "extra_a"]
    v, t, names, pos, joints, w = _rig(1, artist)
    glb = tmp_path / "rig.glb"
    write_glb(glb, v, t, names, pos, joints, w)
    with pytest.raises(InputError, match="standard feature points"):
        import_rig(glb, "x")
    mapping = {f"bone{i}": n for i, n in enumerate(FP_NAMES)}
    ref = import_rig(glb, "mapped", joint_map=mapping)
    # no joint was mapped to root: an unweighted root joint is added in front
    assert ref.joint_names[0] == "root" and ref.joint_names[1] == "Head"
    assert set(FP_NAMES) <= set(ref.joint_names)
    expect = dense(len(v), len(names), joints, w)
    assert np.abs(ref.dense_weights[:, 1:] - expect).max() <= 1e-6
    assert ref.dense_weights[:, 0].max() == 0
    with pytest.raises(InputError, match="not in the rig"):
        import_rig(glb, "x", joint_map={"nope": "chin"})


def test_usdskel_roundtrip(tmp_path):
    from pxr import Gf, Usd, UsdGeom, UsdSkel, Vt

    v, t, names, pos, joints, w = _rig(2)
    path = tmp_path / "rig.usda"
    stage = Usd.Stage.CreateNew(str(path))
    UsdGeom.SetStageUpAxis(stage, UsdGeom.Tokens.y)
    root = UsdSkel.Root.Define(stage, "/Rig")
    skel = UsdSkel.Skeleton.Define(stage, "/Rig/Skel")
    tokens = ["root"] + [f"root/{n}" for n in names[1:]]
    skel.CreateJointsAttr(tokens)
    bind = [Gf.Matrix4d(1.0).SetTranslate(Gf.Vec3d(*map(float, p))) for p in pos]
    skel.CreateBindTransformsAttr(Vt.Matrix4dArray(bind))
    rest = [bind[0]] + [Gf.Matrix4d(1.0).SetTranslate(Gf.Vec3d(*map(float, p - pos[0]))) for p in pos[1:]]
    skel.CreateRestTransformsAttr(Vt.Matrix4dArray(rest))
    mesh = UsdGeom.Mesh.Define(stage, "/Rig/Head")
    mesh.CreatePointsAttr(Vt.Vec3fArray.FromNumpy(v))
    mesh.CreateFaceVertexCountsAttr([3] * len(t))
    mesh.CreateFaceVertexIndicesAttr(Vt.IntArray.FromNumpy(t.ravel().astype(np.int32)))
    binding = UsdSkel.BindingAPI.Apply(mesh.GetPrim())
    binding.CreateSkeletonRel().SetTargets([skel.GetPath()])
    binding.CreateJointIndicesPrimvar(False, 4).Set(Vt.IntArray.FromNumpy(joints.ravel().astype(np.int32)))
    binding.CreateJointWeightsPrimvar(False, 4).Set(Vt.FloatArray.FromNumpy(w.ravel()))
    binding.CreateGeomBindTransformAttr(Gf.Matrix4d(1.0))
    UsdSkel.BindingAPI.Apply(root.GetPrim())
    stage.GetRootLayer().Save()
    ref = import_rig(path, "usd")
    assert ref.joint_names == tuple(names)
    expect = dense(len(v), len(names), joints, w)
    assert np.abs(ref.dense_weights - expect).max() <= 1e-6
    np.testing.assert_allclose(ref.joint_positions, pos, atol=1e-5)
    assert ref.joint_parents[1] == 0


def test_cli_add(tmp_path):
    import argparse

    from facerig.cli.references import register

    v, t, names, pos, joints, w = _rig(3)
    glb = tmp_path / "rig.glb"
    write_glb(glb, v, t, names, pos, joints, w)
    ap = argparse.ArgumentParser()
    register(ap.add_subparsers())
    out = tmp_path / "pkg"
    args = ap.parse_args(["references", "add", str(glb), "--name", "studio", "--out", str(out)])
    assert args.func(args) == 0
    ref = read_reference_package(out)
    assert ref.name == "studio"
    assert "signature" in json.loads((out / "reference.json").read_text())
    args = ap.parse_args(
        ["references", "add", str(tmp_path / "missing.glb"), "--name", "x", "--out", str(tmp_path / "none")]
    )
    with pytest.raises(InputError, match="not found"):
        args.func(args)
    assert not (tmp_path / "none").exists()


def test_bad_files(tmp_path):
    bad = tmp_path / "bad.glb"
    bad.write_bytes(b"not a glb at all")
    with pytest.raises(InputError):
        import_rig(bad, "x")
    with pytest.raises(InputError, match="cannot import"):
        import_rig(tmp_path / "rig.fbx", "x")
