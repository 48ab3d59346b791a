import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from devkit.rigs import make_rig
from facerig.skinning.skeleton import (
    JointAnimation,
    Skeleton,
    bind_matrices,
    decompose_trs,
    export_influences,
    global_from_local,
    linear_blend_skinning,
    random_pose,
    rest_matrices,
    skinning_matrices,
    trs_matrices,
)


def test_lbs_matches_a_per_vertex_sum():
    rng = np.random.default_rng(1)
    pts = rng.normal(size=(50, 3))
    mats = np.stack([trs_matrices(rng.normal(size=3), Rotation.random(random_state=i).as_quat()) for i in range(5)])
    idx = rng.integers(0, 5, size=(50, 3))
    w = rng.random((50, 3))
    got = linear_blend_skinning(pts, idx, w, mats)
    for v in range(50):
        want = sum(w[v, k] * (mats[idx[v, k]] @ np.append(pts[v], 1))[:3] for k in range(3))
        np.testing.assert_allclose(got[v], want, atol=1e-12)


def test_rest_pose_skins_to_identity_and_rest_composes_to_bind():
    rig = make_rig(subdivisions=1)
    local = rest_matrices(rig)
    np.testing.assert_allclose(global_from_local(local, rig.joint_parents), bind_matrices(rig), atol=1e-12)
    np.testing.assert_allclose(skinning_matrices(local, rig), np.broadcast_to(np.eye(4), local.shape), atol=1e-12)
    idx, w = rig.influences()
    np.testing.assert_allclose(
        linear_blend_skinning(rig.mesh.vertices, idx, w, skinning_matrices(local, rig)), rig.mesh.vertices, atol=1e-9
    )


def test_random_pose_keeps_rest_offsets_and_moves_joints():
    rig = make_rig(subdivisions=1)
    pose = random_pose(rig, 3, max_angle=10, max_translation=0.02)
    rest = rest_matrices(rig)
    rot = pose[:, :3, :3]
    np.testing.assert_allclose(rot @ np.swapaxes(rot, 1, 2), np.broadcast_to(np.eye(3), rot.shape), atol=1e-12)
    angles = np.degrees(Rotation.from_matrix(rot).magnitude())
    assert angles.max() <= 10 + 1e-9 and angles.min() > 0
    extent = np.linalg.norm(np.ptp(rig.joint_positions, axis=0))
    shift = pose[:, :3, 3] - rest[:, :3, 3]
    assert np.abs(shift).max() <= 0.02 * extent + 1e-12 and np.abs(shift).max() > 0
    np.testing.assert_array_equal(random_pose(rig, 3), random_pose(rig, 3))


def test_decompose_trs_round_trip():
    rng = np.random.default_rng(2)
    m = trs_matrices(rng.normal(size=(6, 3)), Rotation.random(6, random_state=3).as_quat(), rng.uniform(0.5, 2, (6, 3)))
    t, q, s = decompose_trs(m)
    np.testing.assert_allclose(trs_matrices(t, q, s), m, atol=1e-12)
    assert (q[:, 3] >= 0).all()


def test_joint_order_and_paths_follow_parents():
    sk = Skeleton(("a", "root", "b"), (2, -1, 1), np.zeros((3, 3)))
    assert list(sk.order) == [1, 2, 0]
    assert sk.paths == ("root/b/a", "root", "root/b")
    with pytest.raises(ValueError):
        Skeleton(("a", "b"), (1, 0), np.zeros((2, 3)))


def test_joint_animation_from_offsets_and_pose():
    rig = make_rig(subdivisions=1)
    anim = JointAnimation.from_offsets(rig, [0.0, 0.5], {"nose_tip": [[0, 0, 0], [0, 0, 1.0]]})
    j = rig.joint_names.index("nose_tip")
    p0, p1 = anim.pose(rig, 0), anim.pose(rig, 1)
    np.testing.assert_allclose(p0, rest_matrices(rig), atol=1e-12)
    np.testing.assert_allclose(global_from_local(p1, rig.joint_parents)[j, :3, 3], rig.joint_positions[j] + [0, 0, 1])
    with pytest.raises(ValueError):
        JointAnimation(("a",), [1.0, 0.5], np.zeros((2, 1, 3)))
    with pytest.raises(ValueError):
        JointAnimation.from_offsets(rig, [0.0], {"no_such_joint": [[0, 0, 0]]})


@pytest.mark.parametrize(
    "k, multiple, stored", [(None, 4, 8), (4, 4, 8), (3, 4, 8), (8, 1, 8), (2, 1, 8), (None, 4, 3), (None, 4, 6)]
)
def test_export_influences_sum_to_one_without_repeated_joints(k, multiple, stored):
    rig = make_rig(subdivisions=2, k=stored)
    idx, w = export_influences(rig, k, multiple)
    kk = stored if k is None else min(k, stored)
    assert idx.shape[1] == -(-kk // multiple) * multiple
    assert w.dtype == np.float32
    assert np.abs(w.astype(np.float64).sum(1) - 1).max() < 2e-7
    live = np.where(w > 0, idx, -1 - np.arange(idx.shape[1]))  # zero slots never collide
    s = np.sort(live, axis=1)
    assert not (s[:, 1:] == s[:, :-1]).any()  # no joint twice with weight
    assert (idx[w == 0] == 0).all()  # unused slots name joint 0 (glTF)
    assert idx.min() >= 0 and idx.max() < rig.n_joints
