"""Rig import: a skinned GLB / UsdSkel written here comes back as a reference, weights intact."""

import json

import numpy as np
import pygltflib
import pytest
import trimesh

from facerig.conventions import FP_NAMES
from facerig.errors import InputError
from facerig.references.package import read_reference_package
from facerig.references.rig_import import import_rig

EXTRA = ("cheek_puff_l", "cheek_puff_r")


def _rig(seed=0, names=None):
    """A sphere 'head' with joints at 20 FP-like places plus two extras, 4 random weights each."""
    rng = np.random.default_rng(seed)
    s = trimesh.creation.icosphere(3)
    v = np.asarray(s.vertices, dtype=np.float32)
    t = np.asarray(s.faces, dtype=np.uint32)
    names = list(names or ("root", *FP_NAMES, *EXTRA))
    front = v[v[:, 2] > 0.3]
    pos = np.vstack([[0, 0, 0], front[rng.choice(len(front), len(names) - 1, replace=False)] * 0.97]).astype(np.float32)
    joints = np.stack([rng.choice(len(names), 4, replace=False) for _ in range(len(v))]).astype(np.uint16)
    w = rng.random((len(v), 4)).astype(np.float32) + 0.05
    w /= w.sum(axis=1, keepdims=True)
    return v, t, names, pos, joints, w


def write_glb(path, v, t, names, pos, joints, w, split=False):
    blobs, views, accessors = [], [], []

    def add(arr, target, comp, typ, minmax=False):
        data = np.ascontiguousarray(arr).tobytes()
        offset = sum(len(b) for b in blobs)
        blobs.append(data + b"\0" * (-len(data) % 4))
        views.append(pygltflib.BufferView(buffer=0, byteOffset=offset, byteLength=len(data), target=target))
        acc = pygltflib.Accessor(bufferView=len(views) - 1, componentType=comp, count=len(arr), type=typ)
        if minmax:
            acc.min, acc.max = arr.min(0).tolist(), arr.max(0).tolist()
        accessors.append(acc)
        return len(accessors) - 1

    a_pos = add(v, pygltflib.ARRAY_BUFFER, pygltflib.FLOAT, pygltflib.VEC3, True)
    half = len(t) // 2 if split else len(t)
    a_idx = add(t[:half].ravel(), pygltflib.ELEMENT_ARRAY_BUFFER, pygltflib.UNSIGNED_INT, pygltflib.SCALAR)
    a_idx2 = (
        add(t[half:].ravel(), pygltflib.ELEMENT_ARRAY_BUFFER, pygltflib.UNSIGNED_INT, pygltflib.SCALAR)
        if split
        else None
    )
    a_j = add(joints, pygltflib.ARRAY_BUFFER, pygltflib.UNSIGNED_SHORT, pygltflib.VEC4)
    a_w = add(w, pygltflib.ARRAY_BUFFER, pygltflib.FLOAT, pygltflib.VEC4)
    ibm = np.tile(np.eye(4, dtype=np.float32), (len(names), 1, 1))
    ibm[:, :3, 3] = -pos
    a_ibm = add(ibm.transpose(0, 2, 1).reshape(len(names), 16), None, pygltflib.FLOAT, pygltflib.MAT4)
    # joint nodes: root at 0, every other joint its child, translations relative to the root
    nodes = [pygltflib.Node(name=names[0], translation=pos[0].tolist(), children=list(range(1, len(names))))]
    nodes += [pygltflib.Node(name=n, translation=(pos[i] - pos[0]).tolist()) for i, n in enumerate(names) if i]
    mesh_node = len(nodes)
    nodes.append(pygltflib.Node(name="head", mesh=0, skin=0))
    attrs = dict(POSITION=a_pos, JOINTS_0=a_j, WEIGHTS_0=a_w)
    prims = [pygltflib.Primitive(attributes=pygltflib.Attributes(**attrs), indices=a_idx)]
    if split:  # a second primitive (another part) on the same vertices, as exporters write parts
        prims.append(pygltflib.Primitive(attributes=pygltflib.Attributes(**attrs), indices=a_idx2))
    gltf = pygltflib.GLTF2(
        scene=0,
        scenes=[pygltflib.Scene(nodes=[0, mesh_node])],
        nodes=nodes,
        meshes=[pygltflib.Mesh(primitives=prims)],
        skins=[pygltflib.Skin(joints=list(range(len(names))), inverseBindMatrices=a_ibm, skeleton=0)],
        accessors=accessors,
        bufferViews=views,
        buffers=[pygltflib.Buffer(byteLength=sum(len(b) for b in blobs))],
    )
    gltf.set_binary_blob(b"".join(blobs))
    gltf.save_binary(str(path))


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
