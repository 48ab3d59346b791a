"""Expression shapes as glTF morph targets: valid with the skin, named for every importer,
sparse when that is smaller, and read back as written."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from devkit.clients import node_modules
from devkit.rigs import make_rig
from facerig.method.shapes import ExpressionShapes
from facerig.outputs.export import export_rig
from facerig.outputs.validate import read_gltf, run_gltf_validator
from facerig.plugins.gltf import build_gltf, conversion_matrix


def position(target) -> int:
    """The ``POSITION`` accessor of a morph target as read back (a dict or Attributes)."""
    return target["POSITION"] if isinstance(target, dict) else target.POSITION


def shaped_rig(parts=False, up="+y"):
    rig = make_rig(parts=parts, up=up)
    v = rig.mesh.vertices
    rng = np.random.default_rng(1)
    local = np.where((v[:, 0] > v[:, 0].mean())[:, None], rng.normal(size=v.shape), 0.0)  # half the head
    broad = 0.1 * (v - v.mean(axis=0))  # every vertex
    none = np.zeros_like(v)
    shapes = ExpressionShapes(("jawOpen", "cheekPuff", "tongueOut"), np.stack([local, broad, none]), "test")
    return dataclasses.replace(rig, shapes=shapes)


@pytest.mark.parametrize("parts, up, influences", [(False, "+y", 8), (True, "+z", 4)])
def test_morph_targets_pass_the_khronos_validator_with_the_skin(tmp_path, parts, up, influences):
    node_modules()
    rig = shaped_rig(parts, up)
    (path,) = export_rig(rig, tmp_path / "face.glb", max_influences=influences)
    (report,) = run_gltf_validator([path])
    issues = report["issues"]
    assert issues["numErrors"] == 0 and issues["numWarnings"] == 0, issues["messages"]
    asset = read_gltf(path)
    mesh = asset.document.meshes[0]
    names = ["jawOpen", "cheekPuff", "tongueOut"]
    assert mesh.extras["targetNames"] == names and mesh.weights == [0.0, 0.0, 0.0]
    lin = conversion_matrix(rig.up, asset.document.asset.extras["meters_per_unit_source"])[:3, :3]
    for prim in mesh.primitives:
        assert prim.extras["targetNames"] == names and len(prim.targets) == 3
        for s, target in enumerate(prim.targets):
            got = asset.accessor(position(target))
            np.testing.assert_allclose(got, rig.shapes.deltas[s] @ lin.T, atol=1e-6)
    kinds = [asset.document.accessors[position(t)].sparse is not None for t in mesh.primitives[0].targets]
    assert kinds == [True, False, True]  # half the vertices: sparse; all: dense; none: one zero


def test_sparse_accessors_make_the_file_smaller_and_no_shapes_write_no_targets():
    rig = shaped_rig()
    _, sparse_blob = build_gltf(rig)
    _, dense_blob = build_gltf(rig, sparse=False)
    assert len(sparse_blob) < len(dense_blob)
    doc, _ = build_gltf(dataclasses.replace(rig, shapes=None))
    assert not doc.meshes[0].primitives[0].targets and not doc.meshes[0].weights


@pytest.mark.parametrize("suffix", [".usda", ".usdc"])
def test_usd_blend_shapes_validate_and_deform_like_the_shapes(tmp_path, suffix):
    from pxr import Usd, UsdSkel, Vt

    from facerig.outputs.validate import validate_file

    rig = shaped_rig(parts=True)
    (path,) = export_rig(rig, tmp_path / f"face{suffix}")
    rep = validate_file(path)
    assert rep.ok, rep.summary()
    stage = Usd.Stage.Open(str(path))
    mesh = stage.GetPrimAtPath("/Face/Mesh")
    binding = UsdSkel.BindingAPI(mesh)
    assert list(binding.GetBlendShapesAttr().Get()) == ["jawOpen", "cheekPuff", "tongueOut"]
    assert [str(p) for p in binding.GetBlendShapeTargetsRel().GetTargets()][0] == "/Face/Mesh/jawOpen"
    query = UsdSkel.BlendShapeQuery(binding)
    rest = np.array(mesh.GetAttribute("points").Get(), dtype=np.float64)
    for s in range(3):
        weights = Vt.FloatArray([1.0 if i == s else 0.0 for i in range(3)])
        sub_weights, shape_idx, sub_idx = query.ComputeSubShapeWeights(weights)
        points = Vt.Vec3fArray.FromNumpy(rest.astype(np.float32))
        assert query.ComputeDeformedPoints(
            sub_weights,
            shape_idx,
            sub_idx,
            query.ComputeBlendShapePointIndices(),
            query.ComputeSubShapePointOffsets(),
            points,
        )
        np.testing.assert_allclose(np.array(points) - rest, rig.shapes.deltas[s], atol=1e-5)


def test_three_js_loads_skin_and_morphs_with_four_influences(tmp_path):
    import json
    import subprocess

    from devkit.clients import REPO
    from facerig.skinning.skeleton import global_from_local, linear_blend_skinning, rest_matrices, trs_matrices

    nm = node_modules()
    rig = shaped_rig()
    (path,) = export_rig(rig, tmp_path / "face.glb", max_influences=4)
    c = conversion_matrix(rig.up, 0.01)
    local = c @ rest_matrices(rig) @ np.linalg.inv(c)
    j = rig.joint_names.index("chin")
    t = local[j, :3, 3] + [0.0, -0.01, 0.005]
    local[j] = trs_matrices(t)
    pose = {"bones": {"chin": {"translation": t.tolist()}}, "morphs": {"jawOpen": 0.7, "cheekPuff": 0.25}}
    (tmp_path / "pose.json").write_text(json.dumps(pose))
    script = REPO / "tools" / "js" / "three_pose.mjs"
    proc = subprocess.run(
        ["node", str(script), str(nm), str(path), str(tmp_path / "pose.json")], capture_output=True, text=True
    )
    assert proc.returncode == 0, proc.stderr
    (mesh,) = json.loads(proc.stdout)["meshes"]
    assert mesh["morphNames"] == ["jawOpen", "cheekPuff", "tongueOut"]
    morphed = rig.mesh.vertices + 0.7 * rig.shapes.deltas[0] + 0.25 * rig.shapes.deltas[1]
    world = global_from_local(local, rig.joint_parents)
    inv_bind = np.linalg.inv(c @ trs_matrices(rig.joint_positions) @ np.linalg.inv(c))
    idx, w = rig.influences(4)
    want = linear_blend_skinning(morphed @ c[:3, :3].T, idx, w, world @ inv_bind)
    diag = np.linalg.norm(np.ptp(want, axis=0))
    assert np.abs(np.array(mesh["posed"]) - want).max() < 1e-5 * diag


@pytest.mark.parametrize("suffix", [".glb", ".usda"])
def test_blender_imports_morphs_as_shape_keys_with_four_influences(tmp_path, suffix):
    import json
    import subprocess

    from scipy.spatial import cKDTree

    from devkit.clients import REPO, bpy_python
    from facerig.skinning.skeleton import linear_blend_skinning

    py = bpy_python()
    rig = shaped_rig()
    (path,) = export_rig(rig, tmp_path / f"face{suffix}", max_influences=4)
    b = np.eye(4)
    b[:3, :3] = np.array([[1, 0, 0], [0, 0, -1], [0, 1, 0]]) * 0.01  # Y-up centimetres -> Blender
    motion = np.eye(4)
    motion[:3, 3] = [0.0, 0.0, -0.01]
    spec = {"bone": "chin", "motion": motion.tolist(), "shape_keys": {"jawOpen": 0.7, "cheekPuff": 0.25}}
    (tmp_path / "spec.json").write_text(json.dumps(spec))
    out = tmp_path / "blender.json"
    script = REPO / "tools" / "blender_check.py"
    proc = subprocess.run(
        [py, str(script), str(path), str(tmp_path / "spec.json"), str(out)], capture_output=True, text=True
    )
    assert proc.returncode == 0, proc.stderr[-2000:] + proc.stdout[-2000:]
    d = json.loads(out.read_text())
    assert d["shape_keys"] == ["jawOpen", "cheekPuff", "tongueOut"]
    ours = rig.mesh.vertices @ b[:3, :3].T + b[:3, 3]
    _, match = cKDTree(ours).query(np.array(d["rest"]))
    skin = np.broadcast_to(np.eye(4), (rig.n_joints, 4, 4)).copy()
    skin[rig.joint_names.index("chin")] = np.linalg.inv(b) @ motion @ b
    idx, w = rig.influences(4)
    morphed = rig.mesh.vertices + 0.7 * rig.shapes.deltas[0] + 0.25 * rig.shapes.deltas[1]
    want = (linear_blend_skinning(morphed, idx, w, skin) @ b[:3, :3].T + b[:3, 3])[match]
    diag = np.linalg.norm(np.ptp(ours, axis=0))
    assert np.abs(np.array(d["posed"]) - want).max() < 1e-5 * diag
