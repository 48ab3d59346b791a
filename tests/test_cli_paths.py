"""Command-line paths one test each, with the real command: input formats, axes, options and
the exit-2 paths that no other test takes."""

import json
import os
import subprocess
import sys
import tempfile

import numpy as np
import pygltflib
import pytest
import trimesh

from devkit.clients import node_modules
from devkit.procedural import procedural_head
from facerig.io.schemas import schema_errors

pytestmark = pytest.mark.slow


def run(*args, env=None):
    """``python -m facerig *args`` from a temporary directory, as a user would run it."""
    return subprocess.run(
        [sys.executable, "-m", "facerig", *map(str, args)],
        capture_output=True,
        text=True,
        cwd=tempfile.gettempdir(),
        env=env or os.environ,
    )


@pytest.fixture(scope="module")
def head():
    """A procedural head in three parts (skin and two eyeballs) and its true feature points."""
    return procedural_head(3, "human", subdivisions=4)


RIG = ("--resolution", 160)


def _report(path):
    data = json.loads(path.read_text())
    assert schema_errors(data, "rig-report") == []
    return data


def _one_line(r):
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1, r.stderr
    return lines[0]


# -- input formats ------------------------------------------------------------------------------
def _usd_stage(path, mesh, up="Y", rotation=None):
    """One Mesh prim per part, as DCCs write multi-part heads."""
    from pxr import Usd, UsdGeom, Vt

    stage = Usd.Stage.CreateNew(str(path))
    UsdGeom.SetStageUpAxis(stage, up)
    UsdGeom.SetStageMetersPerUnit(stage, 0.01)
    UsdGeom.Xform.Define(stage, "/Head")
    for i, name in enumerate(mesh.part_names):
        sub, _ = mesh.submesh(mesh.part_of_triangle == i)
        v = sub.vertices if rotation is None else sub.vertices @ rotation.T
        prim = UsdGeom.Mesh.Define(stage, f"/Head/{name}")
        prim.GetPointsAttr().Set(Vt.Vec3fArray.FromNumpy(v.astype(np.float32)))
        prim.GetFaceVertexCountsAttr().Set([3] * sub.n_triangles)
        prim.GetFaceVertexIndicesAttr().Set(Vt.IntArray.FromNumpy(sub.triangles.ravel().astype(np.int32)))
    stage.GetRootLayer().Save()
    return path


def _write(path, mesh):
    suffix = path.suffix
    if suffix == ".usdc":
        return _usd_stage(path, mesh)
    if suffix == ".usdz":
        from pxr import UsdUtils

        usdc = _usd_stage(path.with_name("for_usdz.usdc"), mesh)
        assert UsdUtils.CreateNewUsdzPackage(str(usdc), str(path))
        usdc.unlink()
        return path
    if suffix == ".gltf":  # a .gltf and its external .bin buffers, one node per part
        scene = trimesh.Scene()
        for i, name in enumerate(mesh.part_names):
            sub, _ = mesh.submesh(mesh.part_of_triangle == i)
            part = trimesh.Trimesh(sub.vertices, sub.triangles, process=False)
            scene.add_geometry(part, node_name=name, geom_name=name)
        for name, data in scene.export(file_type="gltf").items():
            (path.parent / name).write_bytes(data)
        return path.parent / "model.gltf"
    if suffix == ".obj":  # one object per part
        lines, offset = [], 1
        for i, name in enumerate(mesh.part_names):
            sub, _ = mesh.submesh(mesh.part_of_triangle == i)
            lines.append(f"o {name}")
            lines += [f"v {x:.6f} {y:.6f} {z:.6f}" for x, y, z in sub.vertices]
            lines += [f"f {a + offset} {b + offset} {c + offset}" for a, b, c in sub.triangles]
            offset += sub.n_vertices
        path.write_text("\n".join(lines) + "\n")
        return path
    raise ValueError(suffix)


@pytest.mark.parametrize("suffix", [".usdc", ".usdz", ".gltf"])
def test_usdc_usdz_and_gltf_inputs_keep_their_parts(tmp_path, ref_dir, head, suffix):
    mesh, _ = head
    path = _write(tmp_path / f"head{suffix}", mesh)
    rep = tmp_path / "report.json"
    r = run("rig", path, "--reference", ref_dir, "--report", rep, *RIG)
    assert r.returncode == 0, r.stderr
    target = _report(rep)["target"]
    assert sorted(target["parts"]) == sorted(mesh.part_names)
    assert (target["vertices"], target["triangles"]) == (mesh.n_vertices, mesh.n_triangles)


def test_multi_part_obj_end_to_end(tmp_path, ref_dir, head):
    """OBJ objects in, the same objects out (the whole asset: each a glTF node and mesh, a USD
    mesh), every one skinned, both outputs valid (strictly)."""
    node_modules()
    mesh, _ = head
    obj = _write(tmp_path / "head.obj", mesh)
    glb, usd, rep = tmp_path / "head.glb", tmp_path / "head.usda", tmp_path / "report.json"
    r = run("rig", obj, "--reference", ref_dir, "--out", glb, "--out", usd, "--report", rep, *RIG)
    assert r.returncode == 0, r.stderr
    parts = _report(rep)["target"]["parts"]
    assert _report(rep)["target"]["triangles"] == mesh.n_triangles
    doc = pygltflib.GLTF2().load(str(glb))
    drawn = [n for n in doc.nodes if n.mesh is not None]
    assert sorted(doc.meshes[n.mesh].name for n in drawn) == sorted(parts) and all(n.skin is not None for n in drawn)
    from pxr import Usd, UsdGeom, UsdSkel

    stage = Usd.Stage.Open(str(usd))
    meshes = [p for p in stage.Traverse() if p.IsA(UsdGeom.Mesh)]
    assert sorted(p.GetName() for p in meshes) == sorted(parts)
    assert all(UsdSkel.BindingAPI(p).GetSkeletonRel().GetTargets() for p in meshes)
    for out in (glb, usd):
        v = run("validate", "--strict", out)
        assert v.returncode == 0 and v.stdout.startswith(f"{out}: valid ("), v.stdout + v.stderr


def test_an_obj_keeps_its_objects_as_parts(tmp_path, head):
    from facerig.method.load import load_mesh

    mesh, _ = head
    loaded = load_mesh(_write(tmp_path / "head.obj", mesh))
    assert loaded.part_names == mesh.part_names
    assert np.bincount(loaded.part_of_triangle).tolist() == np.bincount(mesh.part_of_triangle).tolist()


def test_a_z_up_usd_defaults_to_facing_minus_y(tmp_path, ref_dir, head):
    """README: a USD file that declares Z up looks along -y unless told otherwise."""
    mesh, _ = head
    upright = _usd_stage(tmp_path / "upright.usda", mesh)
    lying = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])  # +y up -> +z up, +z front -> -y
    z_up = _usd_stage(tmp_path / "z_up.usda", mesh, up="Z", rotation=lying)
    for path in (upright, z_up):
        r = run("rig", path, "--reference", ref_dir, "--report", path.with_suffix(".json"), *RIG)
        assert r.returncode == 0, r.stderr
    a, b = (_report(p.with_suffix(".json")) for p in (upright, z_up))
    assert (b["target"]["facing"], b["target"]["up"]) == ("-y", "+z")
    assert (a["target"]["facing"], a["target"]["up"]) == ("+z", "+y")
    diag = a["target"]["bbox_diagonal"]
    for name, p in a["feature_points"].items():
        np.testing.assert_allclose(b["feature_points"][name], lying @ np.array(p), atol=1e-3 * diag)


# -- options ------------------------------------------------------------------------------------
def test_sequence_is_the_one_used_and_a_bad_one_exits_2(tmp_path, ref_dir, head):
    mesh, _ = head
    obj = _write(tmp_path / "head.obj", mesh)
    rep = tmp_path / "r.json"
    seq = "gaussian:0.08,laplacian_gaussian:0.04,gaussian:0.03"
    # this sequence registers the head weakly (5 landmarks), which the face check refuses: the
    # test is about the sequence being the one used
    r = run("rig", obj, "--reference", ref_dir, "--report", rep, "--sequence", seq, "--no-face-check", *RIG)
    assert r.returncode == 0, r.stderr
    data = _report(rep)
    assert data["options"]["sequence"] == ["gaussian(0.08)", "laplacian_gaussian(0.04)", "gaussian(0.03)"]
    assert [s["step"] for s in data["landmarks"]["per_step"]] == data["options"]["sequence"]
    bad = tmp_path / "bad.json"
    r = run("rig", obj, "--reference", ref_dir, "--report", bad, "--sequence", "no_such_filter:0.1", *RIG)
    assert r.returncode == 2 and "no_such_filter" in _one_line(r) and not bad.exists()


def test_axes_that_are_not_perpendicular_exit_2_before_any_work(tmp_path, ref_dir, head):
    mesh, _ = head
    obj = _write(tmp_path / "head.obj", mesh)
    rep = tmp_path / "r.json"
    r = run("rig", obj, "--reference", ref_dir, "--report", rep, "--facing", "+z", "--up", "-z")
    assert r.returncode == 2 and "perpendicular" in _one_line(r)
    assert not rep.exists()


def test_a_face_that_cannot_be_registered_exits_2_and_writes_nothing(tmp_path, ref_dir):
    """A flat sheet has no features for the watershed steps to match."""
    n = 40
    x, y = np.meshgrid(np.linspace(-1, 1, n), np.linspace(-1, 1, n))
    ij = np.arange(n * n).reshape(n, n)
    a, b, c, d = ij[:-1, :-1].ravel(), ij[:-1, 1:].ravel(), ij[1:, :-1].ravel(), ij[1:, 1:].ravel()
    sheet = trimesh.Trimesh(
        np.column_stack([x.ravel(), y.ravel(), np.zeros(n * n)]), np.r_[np.c_[a, b, d], np.c_[a, d, c]]
    )
    path = tmp_path / "sheet.obj"
    sheet.export(path)
    out, rep = tmp_path / "sheet.glb", tmp_path / "r.json"
    r = run("rig", path, "--reference", ref_dir, "--out", out, "--report", rep, "--sequence", "gaussian:0.3", *RIG)
    assert r.returncode == 2 and ("could not be registered" in _one_line(r) or "no face found" in _one_line(r)), (
        r.stderr
    )
    assert sorted(p.name for p in tmp_path.iterdir()) == ["sheet.obj"]


def test_references_add_with_a_joint_map(tmp_path):
    """An artist's rig with its own bone names, mapped to the standard feature points."""
    from devkit.rigs import sphere_rig_arrays, write_skinned_glb
    from facerig.conventions import FP_NAMES
    from facerig.references.package import read_reference_package

    artist = ["Head", *[f"bone{i}" for i in range(20)], "extra_a"]
    v, t, names, pos, joints, w = sphere_rig_arrays(1, artist)
    glb = tmp_path / "artist.glb"
    write_skinned_glb(glb, v, t, names, pos, joints, w)
    out = tmp_path / "pkg"
    r = run("references", "add", glb, "--name", "artist", "--out", out)
    assert r.returncode == 2 and "standard feature points" in _one_line(r) and not out.exists()
    joint_map = tmp_path / "map.json"
    joint_map.write_text(json.dumps({f"bone{i}": n for i, n in enumerate(FP_NAMES)}))
    r = run("references", "add", glb, "--name", "artist", "--out", out, "--joint-map", joint_map)
    assert r.returncode == 0, r.stderr
    ref = read_reference_package(out)
    assert set(FP_NAMES) <= set(ref.joint_names) and "extra_a" in ref.feature_points
    # the artist's bone17 became the chin: its joint, and the chin feature point beside it
    chin = ref.joint_names.index("chin")
    np.testing.assert_allclose(ref.joint_positions[chin], pos[names.index("bone17")], atol=1e-5)
    assert np.linalg.norm(ref.feature_points["chin"] - pos[names.index("bone17")]) < 0.05
    joint_map.write_text(json.dumps({"nope": "chin"}))
    r = run("references", "add", glb, "--name", "x", "--out", tmp_path / "x", "--joint-map", joint_map)
    assert r.returncode == 2 and "not in the rig" in _one_line(r)


# -- validate -----------------------------------------------------------------------------------
def test_validate_strict_fails_a_glb_the_khronos_validator_could_not_check(tmp_path, ref_dir, head):
    mesh, _ = head
    obj = _write(tmp_path / "head.obj", mesh)
    glb = tmp_path / "head.glb"
    assert run("rig", obj, "--reference", ref_dir, "--out", glb, *RIG).returncode == 0
    # no Node on PATH and no npm package anywhere: what a pip user without Node meets
    bare = {k: v for k, v in os.environ.items() if k not in ("FACERIG_NODE_MODULES", "NODE_PATH")}
    bare["PATH"] = os.path.dirname(sys.executable)
    r = run("validate", glb, env=bare)
    first = r.stdout.splitlines()[0]
    assert r.returncode == 0 and first == f"{glb}: valid (gltf), NOT checked by the Khronos glTF-Validator", r.stdout
    assert "node is not on PATH" in r.stdout.splitlines()[1]
    r = run("validate", "--strict", glb, env=bare)
    assert r.returncode == 1 and r.stdout.startswith(f"{glb}: INVALID (gltf), NOT checked by the Khronos")
    assert "error: Khronos glTF-Validator did not run (strict)" in r.stdout
    r = run("validate", "--strict", "--json", glb, env=bare)
    doc = json.loads(r.stdout)
    assert r.returncode == 1 and doc["strict"] and not doc["ok"] and "Khronos glTF-Validator" in doc["skipped"]
