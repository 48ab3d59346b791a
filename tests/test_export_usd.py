import numpy as np
import pytest
from pxr import Usd, UsdGeom, UsdSkel, UsdUtils

from devkit.rigs import make_rig
from facerig.errors import InputError
from facerig.outputs.export import export_rig
from facerig.outputs.validate import validate_file
from facerig.skinning.skeleton import (
    JointAnimation,
    Skeleton,
    bind_matrices,
    linear_blend_skinning,
    random_pose,
    rest_matrices,
    skinning_matrices,
)


@pytest.fixture(scope="module")
def rig():
    return make_rig()


def _skinned_points(stage, mesh_path, time):
    root = UsdSkel.Root(stage.GetDefaultPrim())
    cache = UsdSkel.Cache()
    assert cache.Populate(root, Usd.TraverseInstanceProxies())
    (binding,) = cache.ComputeSkelBindings(root, Usd.TraverseInstanceProxies())
    xforms = cache.GetSkelQuery(binding.GetSkeleton()).ComputeSkinningTransforms(time)
    mesh = stage.GetPrimAtPath(mesh_path)
    pts = UsdGeom.Mesh(mesh).GetPointsAttr().Get(time)
    assert cache.GetSkinningQuery(mesh).ComputeSkinnedPoints(xforms, pts, time)
    return np.array(pts, dtype=np.float64)


@pytest.mark.parametrize("suffix", [".usda", ".usdc", ".usdz"])
def test_each_usd_format_validates(rig, tmp_path, suffix):
    (path,) = export_rig(rig, tmp_path / f"face{suffix}")
    rep = validate_file(path)
    assert rep.ok, rep.summary()
    assert rep.measures["skinned_meshes"] == 1
    assert rep.measures["usdskel_vs_lbs_max_diff_over_diagonal"] < 1e-6
    assert [p.name for p in tmp_path.iterdir()] == [f"face{suffix}"]  # no temporary left behind


def test_stage_layout(rig, tmp_path):
    (path,) = export_rig(rig, tmp_path / "face.usda")
    stage = Usd.Stage.Open(str(path))
    assert UsdGeom.GetStageUpAxis(stage) == "Y"
    assert UsdGeom.GetStageMetersPerUnit(stage) == pytest.approx(0.01)
    root = stage.GetDefaultPrim()
    assert root.IsA(UsdSkel.Root)
    skel = UsdSkel.Skeleton(stage.GetPrimAtPath(root.GetPath().AppendChild("Skeleton")))
    joints = list(skel.GetJointsAttr().Get())
    assert joints[0] == "root" and joints[1:] == [f"root/{n}" for n in rig.joint_names[1:]]
    bind = np.swapaxes(np.array(skel.GetBindTransformsAttr().Get()), 1, 2)
    rest = np.swapaxes(np.array(skel.GetRestTransformsAttr().Get()), 1, 2)
    np.testing.assert_allclose(bind, bind_matrices(rig), atol=1e-12)
    np.testing.assert_allclose(rest, rest_matrices(rig), atol=1e-12)
    mesh = stage.GetPrimAtPath(root.GetPath().AppendChild("Mesh"))
    api = UsdSkel.BindingAPI(mesh)
    assert api.GetSkeletonRel().GetTargets() == [skel.GetPath()]
    ji, jw = api.GetJointIndicesPrimvar(), api.GetJointWeightsPrimvar()
    assert ji.GetInterpolation() == "vertex" and jw.GetInterpolation() == "vertex"
    assert ji.GetElementSize() == 8 and jw.GetElementSize() == 8
    idx, w = rig.influences()
    np.testing.assert_allclose(np.array(jw.Get()).reshape(-1, 8).sum(1), 1, atol=2e-7)
    dense = np.zeros((rig.mesh.n_vertices, rig.n_joints))
    np.add.at(dense, (np.repeat(np.arange(len(idx)), 8), np.array(ji.Get())), np.array(jw.Get()))
    np.testing.assert_allclose(dense, rig.weights.toarray(), atol=1e-6)
    assert api.GetGeomBindTransformAttr().Get() == np.eye(4).tolist() or np.allclose(
        np.array(api.GetGeomBindTransformAttr().Get()), np.eye(4)
    )
    g = UsdGeom.Mesh(mesh)
    np.testing.assert_allclose(np.array(g.GetPointsAttr().Get()), rig.mesh.vertices, atol=1e-5)
    np.testing.assert_allclose(np.array(g.GetNormalsAttr().Get()), rig.mesh.vertex_normals, atol=1e-6)
    assert g.GetNormalsInterpolation() == "vertex"
    st = UsdGeom.PrimvarsAPI(g).GetPrimvar("st")
    assert st.GetInterpolation() == "vertex"
    np.testing.assert_allclose(np.array(st.Get()), rig.mesh.uv, atol=1e-6)


def test_z_up_units_and_parts(tmp_path):
    rig = make_rig(subdivisions=2, up="+z", parts=True, meters_per_unit=None)
    (path,) = export_rig(rig, tmp_path / "face.usdc")
    stage = Usd.Stage.Open(str(path))
    assert UsdGeom.GetStageUpAxis(stage) == "Z"
    assert UsdGeom.GetStageMetersPerUnit(stage) == pytest.approx(0.01)  # unknown: centimetres
    mesh = UsdGeom.Mesh(stage.GetPrimAtPath("/Face/Mesh"))
    subsets = UsdGeom.Subset.GetGeomSubsets(mesh, "face", "part")
    assert sorted(s.GetPrim().GetName() for s in subsets) == ["neck", "skin"]
    faces = np.sort(np.concatenate([np.array(s.GetIndicesAttr().Get()) for s in subsets]))
    np.testing.assert_array_equal(faces, np.arange(rig.mesh.n_triangles))
    assert validate_file(path).ok
    export_rig(rig, tmp_path / "m.usda", meters_per_unit=1.0)
    assert UsdGeom.GetStageMetersPerUnit(Usd.Stage.Open(str(tmp_path / "m.usda"))) == 1.0


@pytest.mark.parametrize("hierarchy", ["star", "tree"])
def test_usdskel_skins_an_animation_like_our_lbs(tmp_path, hierarchy):
    """The exported SkelAnimation, posed by UsdSkel, lands where our own LBS of the rig puts it."""
    rig = make_rig(hierarchy=hierarchy)
    rng = np.random.default_rng(7)
    poses = np.stack([rest_matrices(rig), random_pose(rig, rng), random_pose(rig, rng)])
    anim = JointAnimation.from_matrices(rig.joint_names, [0.0, 0.5, 1.0], poses)
    (path,) = export_rig(rig, tmp_path / "anim.usdc", animation=anim)
    delegate = UsdUtils.CoalescingDiagnosticDelegate()
    stage = Usd.Stage.Open(str(path))
    assert stage.GetEndTimeCode() == pytest.approx(24.0)
    idx, w = rig.influences()
    diag = rig.mesh.diagonal
    worst = 0.0
    for f, code in enumerate([0.0, 12.0, 24.0]):
        got = _skinned_points(stage, "/Face/Mesh", Usd.TimeCode(code))
        want = linear_blend_skinning(rig.mesh.vertices, idx, w, skinning_matrices(anim.pose(rig, f), rig))
        worst = max(worst, np.abs(got - want).max() / diag)
        if f:
            assert np.abs(got - rig.mesh.vertices).max() > 0.01 * diag  # the pose really moves the mesh
    assert worst < 1e-5, worst
    assert not delegate.TakeUncoalescedDiagnostics()
    rep = validate_file(path)
    assert rep.ok, rep.summary()


def test_four_influences_and_joint_order_remapped(tmp_path):
    base = make_rig(subdivisions=2)
    # the same rig with the root listed last: USD needs parents first, so the file reorders
    perm = np.r_[1 : base.n_joints, 0]
    from dataclasses import replace

    inv = np.argsort(perm)
    rig = replace(
        base,
        joint_names=tuple(base.joint_names[i] for i in perm),
        joint_parents=tuple(-1 if base.joint_parents[i] < 0 else int(inv[base.joint_parents[i]]) for i in perm),
        joint_positions=base.joint_positions[perm],
        weights=base.weights[:, perm].tocsr(),
    )
    (path,) = export_rig(rig, tmp_path / "r.usda", max_influences=4)
    stage = Usd.Stage.Open(str(path))
    joints = list(UsdSkel.Skeleton(stage.GetPrimAtPath("/Face/Skeleton")).GetJointsAttr().Get())
    assert joints[0] == "root"
    api = UsdSkel.BindingAPI(stage.GetPrimAtPath("/Face/Mesh"))
    assert api.GetJointIndicesPrimvar().GetElementSize() == 4
    rep = validate_file(path)
    assert rep.ok, rep.summary()
    # a pose of the reordered rig, skinned by UsdSkel through the file's own joint order
    pose = random_pose(rig, 5)
    order = list(Skeleton.of(rig).order)
    anim = JointAnimation.from_matrices(rig.joint_names, [0.0], pose[None])
    export_rig(rig, tmp_path / "ra.usda", max_influences=4, animation=anim)
    got = _skinned_points(Usd.Stage.Open(str(tmp_path / "ra.usda")), "/Face/Mesh", Usd.TimeCode(0))
    idx, w = rig.influences(4)
    want = linear_blend_skinning(rig.mesh.vertices, idx, w, skinning_matrices(pose, rig))
    assert np.abs(got - want).max() / rig.mesh.diagonal < 1e-5
    assert order[0] == rig.n_joints - 1


def test_same_input_same_bytes(rig, tmp_path):
    for suffix in (".usda", ".usdc", ".usdz"):
        a = export_rig(rig, tmp_path / "a" / f"face{suffix}")[0].read_bytes()
        b = export_rig(rig, tmp_path / "b" / f"face{suffix}")[0].read_bytes()
        assert a == b, suffix


def test_failed_write_leaves_nothing(rig, tmp_path, monkeypatch):
    import facerig.plugins.usd

    def broken(layer, tmp, stem):
        tmp.write_bytes(b"partial")
        raise OSError("disk full")

    monkeypatch.setattr(facerig.plugins.usd, "_write_usdz", broken)
    with pytest.raises(OSError):
        export_rig(rig, tmp_path / "face.usdz")
    assert list(tmp_path.iterdir()) == []


def test_bad_requests_are_input_errors(rig, tmp_path):
    with pytest.raises(InputError, match=r"known: .*\.glb.*\.usda"):
        export_rig(rig, tmp_path / "face.fbx")
    with pytest.raises(InputError, match="max_influences"):
        export_rig(rig, tmp_path / "face.usda", max_influences=0)
    anim = JointAnimation(("not_a_joint",), [0.0], np.zeros((1, 1, 3)))
    with pytest.raises(InputError, match="not_a_joint"):
        export_rig(rig, tmp_path / "face.usda", animation=anim)
    assert list(tmp_path.iterdir()) == []
