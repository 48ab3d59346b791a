"""Real clients open the exported files: three.js's GLTFLoader (Node) and Blender (bpy).

Each test poses bones in the client and checks that the client deforms the mesh where our own
linear blend skinning of the rig says it should: on the synthetic sphere rigs and on a real
``rig_face`` result of a multi-part face (the ``real_rig`` fixture).
"""

import json
import subprocess

import numpy as np
import pytest
from scipy.spatial import cKDTree
from scipy.spatial.transform import Rotation

from devkit.clients import REPO, bpy_python, node_modules
from devkit.rigs import gltf_frame, make_rig
from facerig.outputs.export import export_rig
from facerig.skinning.skeleton import global_from_local, linear_blend_skinning, rest_matrices, trs_matrices

pytestmark = pytest.mark.slow


def _units(rig) -> float:
    """Metres per unit of the rig's file (the exporters' default for unknown units: cm)."""
    return rig.mesh.meters_per_unit or 0.01


# -- three.js -----------------------------------------------------------------------------------
@pytest.mark.parametrize("variant", ["sphere", "real"])
def test_three_gltfloader_poses_like_our_lbs(tmp_path, request, variant):
    nm = node_modules()
    rig = request.getfixturevalue("real_rig") if variant == "real" else make_rig(subdivisions=3)
    (path,) = export_rig(rig, tmp_path / "face.glb", max_influences=4)  # three.js reads WEIGHTS_0 only
    c = gltf_frame(rig.up, rig.facing, _units(rig))  # from the specification's axes
    local = c @ rest_matrices(rig) @ np.linalg.inv(c)  # rest locals in glTF's frame
    moves = {
        "root": Rotation.from_euler("xyz", [5, -8, 3], degrees=True),
        "nose_tip": Rotation.from_euler("xyz", [-20, 15, 10], degrees=True),
        "chin": Rotation.from_euler("xyz", [25, 0, -5], degrees=True),
    }
    size = np.linalg.norm(np.ptp(rig.mesh.vertices @ c[:3, :3].T, axis=0))
    bones = {}
    for name, rot in moves.items():
        j = rig.joint_names.index(name)
        t = local[j, :3, 3] + np.array([0.004, -0.003, 0.006]) / 0.3 * size
        local[j] = trs_matrices(t, rot.as_quat())
        bones[name] = {"translation": t.tolist(), "rotation": rot.as_quat().tolist()}
    pose_file = tmp_path / "pose.json"
    pose_file.write_text(json.dumps({"bones": bones}))
    proc = subprocess.run(
        ["node", str(REPO / "tools" / "js" / "three_pose.mjs"), str(nm), str(path), str(pose_file)],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert proc.returncode == 0, proc.stderr
    out = json.loads(proc.stdout)
    n_parts = 1 if rig.mesh.part_of_triangle is None else len(np.unique(rig.mesh.part_of_triangle))
    assert len(out["meshes"]) == n_parts  # one SkinnedMesh per part (primitive)
    world = global_from_local(local, rig.joint_parents)
    inv_bind = np.linalg.inv(c @ trs_matrices(rig.joint_positions) @ np.linalg.inv(c))
    idx, w = rig.influences(4)
    want = linear_blend_skinning(rig.mesh.vertices @ c[:3, :3].T, idx, w, world @ inv_bind)
    diag = np.linalg.norm(np.ptp(want, axis=0))
    for mesh in out["meshes"]:
        assert mesh["bones"] == rig.n_joints and mesh["boneNames"] == list(rig.joint_names)
        assert mesh["vertices"] == rig.mesh.n_vertices  # the parts share one vertex accessor
        rest = np.array(mesh["rest"])
        got = np.array(mesh["posed"])
        np.testing.assert_allclose(rest, rig.mesh.vertices @ c[:3, :3].T, atol=1e-6 * diag)
        err = np.abs(got - want).max() / diag
        print(f"three.js r{out['three']} {variant}: posed vs our LBS, max difference {err:.2e} of the diagonal")
        assert err < 1e-5, err
        assert np.abs(got - rest).max() > 0.02 * diag  # the pose moved the face visibly


# -- Blender ------------------------------------------------------------------------------------
def _to_blender(up: str, mpu: float) -> np.ndarray:
    """File coordinates -> Blender world (Z up, metres) as both importers place them."""
    m = np.eye(4)
    if up == "+y":
        m[:3, :3] = [[1, 0, 0], [0, 0, -1], [0, 1, 0]]
    m[:3, :3] *= mpu
    return m


@pytest.mark.parametrize(
    "suffix, up, variant",
    [
        (".glb", "+y", "star"),
        (".glb", "+z", "star"),
        (".glb", "+y", "parts"),
        (".glb", "+y", "tree"),
        (".usda", "+y", "star"),
        (".usdc", "+z", "star"),
        (".usdz", "+y", "parts"),
        (".usda", "+z", "tree"),
        (".glb", "+y", "real"),
        (".usdc", "+y", "real"),
    ],
)
def test_blender_imports_and_poses_like_our_lbs(tmp_path, request, suffix, up, variant):
    py = bpy_python()
    if variant == "real":
        rig = request.getfixturevalue("real_rig")
        assert rig.up == up
    else:
        hierarchy = "tree" if variant == "tree" else "star"
        rig = make_rig(subdivisions=3, up=up, parts=variant == "parts", hierarchy=hierarchy)
    parts = rig.mesh.part_of_triangle is not None and len(np.unique(rig.mesh.part_of_triangle)) > 1
    (path,) = export_rig(rig, tmp_path / f"face{suffix}")
    b = _to_blender(up, _units(rig))
    j = rig.joint_names.index("nose_tip")
    pivot = (b @ np.append(rig.joint_positions[j], 1))[:3]
    rot = Rotation.from_euler("xyz", [20, -10, 15], degrees=True).as_matrix()
    motion = np.eye(4)
    motion[:3, :3] = rot
    size = np.linalg.norm(np.ptp(rig.mesh.vertices, axis=0)) * _units(rig)
    motion[:3, 3] = pivot - rot @ pivot + np.array([0.01, -0.005, 0.02]) / 0.3 * size  # turn about the joint, then move
    spec = tmp_path / "spec.json"
    spec.write_text(json.dumps({"bone": "nose_tip", "motion": motion.tolist()}))
    out = tmp_path / "blender.json"
    proc = subprocess.run(
        [py, str(REPO / "tools" / "blender_check.py"), str(path), str(spec), str(out)],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert proc.returncode == 0, proc.stderr[-2000:] + proc.stdout[-2000:]
    d = json.loads(out.read_text())
    assert sorted(d["bones"]) == sorted(rig.joint_names)
    # match Blender's vertices to ours by rest position (importers may reorder vertices, and
    # Blender's glTF importer splits the vertices two primitives share)
    ours = rig.mesh.vertices @ b[:3, :3].T + b[:3, 3]
    diag = np.linalg.norm(np.ptp(ours, axis=0))
    rest = np.array(d["rest"])
    dist, match = cKDTree(ours).query(rest)
    assert dist.max() < 1e-6 * diag, dist.max() / diag
    assert len(np.unique(match)) == rig.mesh.n_vertices
    if not (parts and suffix == ".glb"):
        assert len(rest) == rig.mesh.n_vertices
    # vertex groups carry the weights
    col = [rig.joint_names.index(g) for g in d["groups"]]
    dense = np.zeros((len(rest), rig.n_joints))
    dense[:, col] = np.array(d["weights"])
    # (Blender's USD importer drops weights below 1e-5; its glTF importer keeps them all)
    np.testing.assert_allclose(dense, rig.weights.toarray()[match], atol=1e-6 if suffix == ".glb" else 1e-5)
    # the posed bone deforms the evaluated mesh as our LBS predicts
    skin = np.broadcast_to(np.eye(4), (rig.n_joints, 4, 4)).copy()
    moved = {j}  # the posed joint and, through the hierarchy, its descendants
    for _ in range(rig.n_joints):
        moved |= {c for c, p in enumerate(rig.joint_parents) if p in moved}
    assert variant != "tree" or len(moved) > 1
    skin[sorted(moved)] = np.linalg.inv(b) @ motion @ b  # the motion in the file's coordinates
    idx, w = rig.influences()
    want = (linear_blend_skinning(rig.mesh.vertices, idx, w, skin) @ b[:3, :3].T + b[:3, 3])[match]
    got = np.array(d["posed"])
    err = np.abs(got - want).max() / diag
    print(f"Blender {d['blender']} {suffix} {up} {variant}: posed vs our LBS, max difference {err:.2e} of the diagonal")
    assert err < 1e-5, err
    assert np.abs(got - rest).max() > 0.02 * diag
