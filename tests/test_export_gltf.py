import json

import numpy as np
import pytest

from devkit.clients import node_modules
from devkit.rigs import gltf_frame, make_rig
from facerig.outputs.export import export_rig
from facerig.outputs.validate import read_gltf, run_gltf_validator, validate_file
from facerig.skinning.skeleton import (
    JointAnimation,
    decompose_trs,
    linear_blend_skinning,
    random_pose,
    skinning_matrices,
    trs_matrices,
)


@pytest.fixture(scope="module")
def rig():
    return make_rig()


def node_world(doc):
    """World matrix of every node, from the file's own TRS values."""
    local = []
    for n in doc.nodes:
        if n.matrix is not None:
            local.append(np.array(n.matrix, dtype=np.float64).reshape(4, 4).T)
        else:
            local.append(trs_matrices(n.translation or [0, 0, 0], n.rotation or [0, 0, 0, 1], n.scale or [1, 1, 1]))
    parent = {c: i for i, n in enumerate(doc.nodes) for c in (n.children or [])}
    world = [None] * len(local)

    def get(i):
        if world[i] is None:
            world[i] = local[i] if i not in parent else get(parent[i]) @ local[i]
        return world[i]

    return np.stack([get(i) for i in range(len(local))])


def skin_data(path):
    asset = read_gltf(path)
    doc, acc = asset.document, asset.accessor
    (node,) = [n for n in doc.nodes if n.skin is not None]
    prim = doc.meshes[node.mesh].primitives[0]
    at = prim.attributes
    sets = [s for s in range(4) if getattr(at, f"JOINTS_{s}", None) is not None]
    idx = np.hstack([acc(getattr(at, f"JOINTS_{s}")) for s in sets]).astype(np.int64)
    w = np.hstack([acc(getattr(at, f"WEIGHTS_{s}")) for s in sets]).astype(np.float64)
    skin = doc.skins[node.skin]
    ibm = np.swapaxes(acc(skin.inverseBindMatrices).reshape(-1, 4, 4), 1, 2).astype(np.float64)
    return doc, acc, node, prim, idx, w, skin, ibm


@pytest.mark.parametrize("suffix, influences", [(".glb", 8), (".gltf", 8), (".glb", 3), (".glb", 6)])
def test_khronos_validator_reports_nothing(rig, tmp_path, suffix, influences):
    # 3 or 6 stored influences leave zero-weight slots in the sets of four
    node_modules()
    if influences != 8:
        rig = make_rig(k=influences)
    written = export_rig(rig, tmp_path / f"face{suffix}")
    assert [p.name for p in written] == (["face.glb"] if suffix == ".glb" else ["face.gltf", "face.bin"])
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(p.name for p in written)
    (report,) = run_gltf_validator([written[0]])
    issues = report["issues"]
    assert issues["numErrors"] == 0 and issues["numWarnings"] == 0, issues["messages"]
    rep = validate_file(written[0])
    assert rep.ok and not rep.skipped, rep.summary()


def test_layout_and_skin(rig, tmp_path):
    (path,) = export_rig(rig, tmp_path / "face.glb")
    doc, acc, node, prim, idx, w, skin, ibm = skin_data(path)
    assert node.matrix is None and node.translation is None and node.rotation is None and node.scale is None
    assert doc.scenes[0].nodes[0] == doc.nodes.index(node)  # a root node
    assert [doc.nodes[j].name for j in skin.joints] == list(rig.joint_names)
    assert idx.shape[1] == 8 and prim.attributes.JOINTS_1 is not None
    c = gltf_frame("+y", "+z", 0.01)  # from the specification's axes, not the exporter's matrix
    world = node_world(doc)[skin.joints]
    np.testing.assert_allclose(world @ ibm, np.broadcast_to(np.eye(4), ibm.shape), atol=1e-6)  # rest = bind
    np.testing.assert_allclose(world[:, :3, 3], rig.joint_positions * 0.01, atol=1e-7)
    pos = acc(prim.attributes.POSITION)
    np.testing.assert_allclose(pos, rig.mesh.vertices * 0.01, atol=1e-7)
    a = doc.accessors[prim.attributes.POSITION]
    assert a.min == pos.min(0).tolist() and a.max == pos.max(0).tolist()
    uv = acc(prim.attributes.TEXCOORD_0)
    np.testing.assert_allclose(uv[:, 1], 1 - rig.mesh.uv[:, 1], atol=1e-6)
    nrm = acc(prim.attributes.NORMAL)
    np.testing.assert_allclose(nrm, rig.mesh.vertex_normals @ (c[:3, :3] / 0.01).T, atol=1e-6)
    assert np.abs(w.sum(1) - 1).max() < 2e-7
    dense = np.zeros((rig.mesh.n_vertices, rig.n_joints))
    np.add.at(dense, (np.repeat(np.arange(len(idx)), idx.shape[1]), idx.ravel()), w.ravel())
    np.testing.assert_allclose(dense, rig.weights.toarray(), atol=1e-6)


@pytest.mark.parametrize("hierarchy", ["star", "tree"])
def test_file_skins_like_the_rig(tmp_path, hierarchy):
    """LBS of the file's own data (node transforms, inverse binds, weights) = LBS of the rig,
    once converted to glTF's frame (+Y up, metres)."""
    rigz = make_rig(subdivisions=2, up="+z", hierarchy=hierarchy)
    (path,) = export_rig(rigz, tmp_path / "z.glb", max_influences=4)
    doc, acc, node, prim, idx, w, skin, ibm = skin_data(path)
    assert idx.shape[1] == 4 and getattr(prim.attributes, "JOINTS_1", None) is None
    c = gltf_frame(rigz.up, rigz.facing, 0.01)  # from the specification's axes, not the exporter's matrix
    pos = acc(prim.attributes.POSITION)
    np.testing.assert_allclose(pos, rigz.mesh.vertices @ c[:3, :3].T, atol=1e-6)
    # glTF's +Y is the head's up and +Z its front: the top of the head is the file's highest z,
    # the nose tip the file's lowest y (the face looks along -y)
    top, front = np.argmax(rigz.mesh.vertices[:, 2]), np.argmin(rigz.mesh.vertices[:, 1])
    assert np.argmax(pos[:, 1]) == top and np.argmax(pos[:, 2]) == front
    pose = random_pose(rigz, 11)
    # pose the file's joints: replace each joint node's TRS with the pose, in glTF's frame
    local_gltf = c @ pose @ np.linalg.inv(c)
    for k, j in enumerate(skin.joints):
        m = local_gltf[k]
        doc.nodes[j].translation = m[:3, 3].tolist()
        _, q, _ = decompose_trs(m)
        doc.nodes[j].rotation = q.tolist()
    world = node_world(doc)[skin.joints]
    got = linear_blend_skinning(acc(prim.attributes.POSITION), idx, w, world @ ibm)
    i4, w4 = rigz.influences(4)
    want = linear_blend_skinning(rigz.mesh.vertices, i4, w4, skinning_matrices(pose, rigz)) @ c[:3, :3].T
    diag = np.linalg.norm(np.ptp(want, axis=0))
    assert np.abs(got - want).max() / diag < 1e-5
    assert np.abs(want - rigz.mesh.vertices @ c[:3, :3].T).max() > 0.01 * diag


def test_animation_and_parts_validate(tmp_path):
    node_modules()
    rig = make_rig(subdivisions=2, parts=True, uv=False)
    rng = np.random.default_rng(3)
    poses = np.stack([random_pose(rig, rng) for _ in range(4)])
    anim = JointAnimation.from_matrices(rig.joint_names, [0.0, 0.1, 0.2, 0.4], poses)
    (path,) = export_rig(rig, tmp_path / "anim.glb", animation=anim)
    asset = read_gltf(path)
    doc, acc = asset.document, asset.accessor
    assert len(doc.meshes[0].primitives) == 2
    assert doc.meshes[0].primitives[0].attributes.TEXCOORD_0 is None
    (a,) = doc.animations
    paths = {(ch.target.node, ch.target.path) for ch in a.channels}
    assert len(paths) == 2 * rig.n_joints  # translation + rotation of every joint
    times = acc(a.samplers[0].input).ravel()
    np.testing.assert_allclose(times, [0, 0.1, 0.2, 0.4], atol=1e-7)
    rep = validate_file(path)
    assert rep.ok, rep.summary()


def test_same_input_same_bytes(rig, tmp_path):
    a = export_rig(rig, tmp_path / "a" / "face.glb")[0].read_bytes()
    b = export_rig(rig, tmp_path / "b" / "face.glb")[0].read_bytes()
    assert a == b
    ga = export_rig(rig, tmp_path / "a" / "face.gltf")
    gb = export_rig(rig, tmp_path / "b" / "face.gltf")
    assert [p.read_bytes() for p in ga] == [p.read_bytes() for p in gb]
    assert json.loads(ga[0].read_text())["buffers"][0]["uri"] == "face.bin"
