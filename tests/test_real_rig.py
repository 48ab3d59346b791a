"""A real ``rig_face`` result of a multi-part face (the ``real_rig`` fixture) through every
exporter, validated strictly by the command a user runs, animated by UsdSkel, and a rig that
Blender's own glTF exporter wrote imported back.

The synthetic sphere rigs of the other exporter tests carry eight non-zero weights on every
vertex and one part; a transferred rig has sparse weights (unused influence slots), parts and
real proportions, which is what hid the zero-weight joint bug until the demo was validated.
"""

import json
import os
import subprocess
import sys
import tempfile

import numpy as np
import pytest
from pxr import Usd, UsdGeom, UsdSkel
from scipy.spatial import cKDTree

from devkit.clients import REPO, bpy_python, node_modules
from facerig.outputs.export import export_rig
from facerig.references.rig_import import import_rig
from facerig.skinning.skeleton import JointAnimation, linear_blend_skinning, random_pose, skinning_matrices

pytestmark = pytest.mark.slow


def test_the_real_rig_has_parts_and_unused_influence_slots(real_rig):
    mesh = real_rig.mesh
    assert mesh.part_names == ("skin", "eyes") and set(np.unique(mesh.part_of_triangle)) == {0, 1}
    per_vertex = np.diff(real_rig.weights.indptr)
    assert per_vertex.min() >= 1 and per_vertex.max() <= 8 and (per_vertex < 8).mean() > 0.5


@pytest.mark.parametrize(
    "suffix, influences", [(".glb", 8), (".glb", 4), (".gltf", 8), (".usda", 8), (".usdc", 4), (".usdz", 8)]
)
def test_every_output_validates_strictly_through_the_cli(real_rig, tmp_path, suffix, influences):
    if suffix in (".glb", ".gltf"):
        node_modules()  # the Khronos validator must be there: --strict fails without it
    path = export_rig(real_rig, tmp_path / f"face{suffix}", max_influences=influences)[0]
    # as a user runs it: the installed command, from another directory
    r = subprocess.run(
        [sys.executable, "-m", "facerig", "validate", "--strict", "--json", str(path)],
        capture_output=True,
        text=True,
        cwd=tempfile.gettempdir(),
        env=os.environ,
    )
    report = json.loads(r.stdout)
    assert r.returncode == 0 and report["ok"] and report["strict"], r.stdout + r.stderr
    assert report["skipped"] == {}
    if suffix in (".glb", ".gltf"):
        assert any(v.startswith("Khronos glTF-Validator") for v in report["validators"])
        assert report["measures"]["skinned_nodes"] == 1
    else:
        assert report["measures"]["usdskel_vs_lbs_max_diff_over_diagonal"] < 1e-5


def test_usdskel_animates_the_real_rig_like_our_lbs(real_rig, tmp_path):
    rng = np.random.default_rng(3)
    poses = np.stack([random_pose(real_rig, rng) for _ in range(3)])
    anim = JointAnimation.from_matrices(real_rig.joint_names, [0.0, 0.5, 1.0], poses)
    (path,) = export_rig(real_rig, tmp_path / "anim.usdc", animation=anim)
    stage = Usd.Stage.Open(str(path))
    root = UsdSkel.Root(stage.GetDefaultPrim())
    cache = UsdSkel.Cache()
    assert cache.Populate(root, Usd.TraverseInstanceProxies())
    (binding,) = cache.ComputeSkelBindings(root, Usd.TraverseInstanceProxies())
    skel_query = cache.GetSkelQuery(binding.GetSkeleton())
    (target,) = binding.GetSkinningTargets()
    mesh = target.GetPrim()
    idx, w = real_rig.influences()
    diag = real_rig.mesh.diagonal
    for frame, code in enumerate([0.0, 12.0, 24.0]):
        time = Usd.TimeCode(code)
        points = UsdGeom.Mesh(mesh).GetPointsAttr().Get(time)
        assert target.ComputeSkinnedPoints(skel_query.ComputeSkinningTransforms(time), points, time)
        skin = skinning_matrices(anim.pose(real_rig, frame), real_rig)
        want = linear_blend_skinning(real_rig.mesh.vertices, idx, w, skin)
        assert np.abs(np.array(points) - want).max() / diag < 1e-5
        assert np.abs(want - real_rig.mesh.vertices).max() > 0.01 * diag


def test_a_rig_written_by_blenders_gltf_exporter_imports_with_its_weights(real_rig, tmp_path):
    """Blender's exporter writes its own layout: an armature node with the mesh as its child,
    bones with rest orientations, primitives merged, vertices split at seams."""
    py = bpy_python()
    ours = export_rig(real_rig, tmp_path / "ours.glb", max_influences=4)[0]  # Blender writes four
    blender = tmp_path / "blender.glb"
    proc = subprocess.run(
        [py, str(REPO / "tools" / "blender_export.py"), str(ours), str(blender)],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert proc.returncode == 0 and blender.is_file(), proc.stderr[-2000:]
    ref = import_rig(blender, "from-blender", "human")
    assert sorted(ref.joint_names) == sorted(real_rig.joint_names) and ref.joint_names[0] == "root"
    # glTF is metres, +Y up: the rig's decimetres times 0.1
    mpu = real_rig.mesh.meters_per_unit
    dist, match = cKDTree(real_rig.mesh.vertices * mpu).query(ref.mesh.vertices)
    diag = real_rig.mesh.diagonal * mpu
    assert dist.max() < 1e-6 * diag and len(np.unique(match)) == real_rig.mesh.n_vertices
    order = [real_rig.joint_names.index(n) for n in ref.joint_names]
    np.testing.assert_allclose(ref.joint_positions, real_rig.joint_positions[order] * mpu, atol=1e-6 * diag)
    idx, w = real_rig.influences(4)
    dense = np.zeros((real_rig.mesh.n_vertices, real_rig.n_joints))
    np.add.at(dense, (np.repeat(np.arange(len(idx)), idx.shape[1]), idx.ravel()), w.ravel())
    # Blender keeps weights as float32 and renormalises them (measured: 1.7e-4 at most)
    np.testing.assert_allclose(ref.dense_weights, dense[match][:, order], atol=1e-3)
    assert set(real_rig.feature_points) <= set(ref.feature_points)


# -- skin-weight transfer accuracy ---------------------------------------------------------------
def _true_weights(mesh, reference, seed, kind):
    """The reference's weights carried by the true correspondence: each target vertex's closest
    point on the same head before re-meshing (on the reference's own topology), interpolated."""
    from devkit.helpers import anny_wheel
    from devkit.makehuman import synthetic_head_on_base_topology
    from facerig.method.transfer import closest_points

    base = synthetic_head_on_base_topology(anny_wheel(), seed, kind)
    assert base.n_vertices == reference.mesh.n_vertices
    np.testing.assert_array_equal(base.triangles, reference.mesh.triangles)
    hits = closest_points(base, mesh.vertices)
    corners = reference.dense_weights[base.triangles[hits.triangles]]
    return np.einsum("nk,nkj->nj", hits.barycentric, corners)


def _bbox_nearest(mesh, reference):
    """The baseline: each target vertex takes the weights of the reference vertex nearest to it
    once the reference's bounding box is mapped onto the target's."""
    lo, hi = reference.mesh.bounds
    t_lo, t_hi = mesh.bounds
    mapped = (mesh.vertices - t_lo) / (t_hi - t_lo) * (hi - lo) + lo
    return reference.dense_weights[cKDTree(reference.mesh.vertices).query(mapped)[1]]


@pytest.mark.parametrize(
    "kind, bound, dominant",
    # measured (L1 per vertex, share of vertices whose strongest joint is the true one):
    # human 0.080 (bounding-box baseline 0.101), 0.962; cartoon 0.307 (baseline 0.404), 0.838
    [("human", 0.12, 0.94), ("cartoon", 0.46, 0.8)],
)
def test_transferred_weights_match_the_true_correspondence(real_rig, kind, bound, dominant):
    """Another identity (and a cartoon of it) rigged from the built-in human: the weights must be
    close to the reference's own carried by the known correspondence, and closer than a
    bounding-box nearest-vertex copy."""
    from devkit.helpers import anny_wheel
    from devkit.makehuman import synthetic_head
    from facerig import load_reference, rig_face

    reference = load_reference("human")
    if kind == "human":
        result, seed = real_rig, 1
    else:
        seed = 2
        mesh, _ = synthetic_head(anny_wheel(), seed, kind)
        result = rig_face(mesh, reference, resolution=256)
    truth = _true_weights(result.mesh, reference, seed, kind)
    got = result.weights.toarray()
    error = np.abs(got - truth).sum(axis=1).mean()
    baseline = np.abs(_bbox_nearest(result.mesh, reference) - truth).sum(axis=1).mean()
    assert error < bound and error < 0.9 * baseline, (error, baseline)
    assert (got.argmax(axis=1) == truth.argmax(axis=1)).mean() > dominant
