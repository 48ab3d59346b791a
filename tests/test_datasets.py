"""Faces, feature points and stand-in references built from the ICT Face Model."""

import numpy as np
import pytest
import trimesh

from devkit.datasets import (
    CROPS,
    gaussian_fp_weights,
    ict_face,
    ict_model,
    ict_model_path,
    ict_reference,
    shared_dir,
)
from facerig.conventions import FP_NAMES, MIRROR, ROOT_JOINT
from facerig.errors import InputError


def test_shared_dir_override(monkeypatch, tmp_path):
    monkeypatch.setenv("FACERIG_SHARED", str(tmp_path))
    assert shared_dir() == tmp_path
    assert ict_model_path(__file__) == tmp_path / "data" / "ict-facekit" / "ict_face_model.npz"
    with pytest.raises(InputError, match="not found"):
        ict_model()
    monkeypatch.delenv("FACERIG_SHARED")
    (tmp_path / "repo" / "tests").mkdir(parents=True)
    (tmp_path / "shared").mkdir()
    assert shared_dir(tmp_path / "repo" / "tests" / "test_x.py") == tmp_path / "shared"


def test_gaussian_weights_are_a_partition_of_unity():
    rng = np.random.default_rng(0)
    v = rng.uniform(-5, 5, (500, 3))
    fp = {f"p{i}": p for i, p in enumerate(rng.uniform(-3, 3, (12, 3)))}
    w = gaussian_fp_weights(v, fp, max_influences=4)
    assert w.shape == (500, 13)
    assert np.allclose(np.asarray(w.sum(1)).ravel(), 1.0, atol=1e-5)
    assert np.diff(w.indptr).max() <= 4 and w.data.min() > 0
    # at an FP its own joint leads; far from all FPs the root does
    w_at = gaussian_fp_weights(np.array([fp["p3"], [100.0, 100, 100]]), fp).toarray()
    assert w_at[0].argmax() == 1 + 3
    assert w_at[1].argmax() == 0 and w_at[1, 0] == pytest.approx(1.0)


def test_crops_nest_and_name_parts(model):
    meshes = {c: ict_face(model, crop=c)[0] for c in CROPS}
    assert meshes["narrow"].n_triangles < meshes["face"].n_triangles < meshes["whole"].n_triangles
    assert meshes["face"].part_names == ("Face", "Eyeball left", "Eyeball right")
    assert "Head and Neck" in meshes["whole"].part_names
    for mesh in meshes.values():
        assert not any("lash" in n.lower() or "occlusion" in n.lower() for n in mesh.part_names)
        assert mesh.triangles.max() == mesh.n_vertices - 1  # no unused vertex
    # units and axes as the model's README states them: cm, +z forward
    fp = ict_face(model)[1]
    assert fp["nose_tip"] == pytest.approx([0.0, 0.41, 13.07], abs=0.02)
    assert np.linalg.norm(fp["eye_outer_l"] - fp["eye_outer_r"]) == pytest.approx(8.92, abs=0.02)


@pytest.mark.parametrize("crop", CROPS)
def test_feature_points_lie_on_the_skin(model, crop):
    rng = np.random.default_rng(7)
    mesh, fp = ict_face(model, identity=rng.standard_normal(100), expression={"jawOpen": 0.4}, crop=crop)
    assert list(fp) == list(FP_NAMES)
    skin, _ = mesh.submesh(mesh.part_mask("Face"))
    _, dist, _ = trimesh.proximity.closest_point(skin.trimesh, np.array(list(fp.values())))
    assert dist.max() < 1e-6


def test_neutral_feature_points_are_mirror_symmetric(model):
    fp = ict_face(model)[1]
    for name, partner in MIRROR.items():
        mirrored = fp[partner] * [-1, 1, 1]
        assert np.linalg.norm(fp[name] - mirrored) < 0.05, name


def test_identity_and_expression_move_the_face(model):
    base, fp0 = ict_face(model)
    w = np.zeros(100)
    w[0] = 2.0
    other, fp1 = ict_face(model, identity=w)
    assert other.n_vertices == base.n_vertices
    assert np.abs(other.vertices - base.vertices).max() > 0.5
    _, fp2 = ict_face(model, expression={"jawOpen": 1.0})
    assert fp0["chin"][1] - fp2["chin"][1] > 1.0  # the chin drops
    with pytest.raises(ValueError, match="no expression"):
        ict_face(model, expression={"notAShape": 1.0})


@pytest.mark.parametrize("crop", ["face", "whole"])
def test_reference_is_a_valid_rig(model, crop):
    ref = ict_reference(model, crop)
    ref.check()
    assert ref.joint_names[0] == ROOT_JOINT and ref.joint_names[1:] == FP_NAMES
    assert ref.joint_parents == (-1,) + (0,) * 20
    assert ref.weights.dtype == np.float32 and np.diff(ref.weights.indptr).max() <= 8
    for j, name in enumerate(FP_NAMES, start=1):
        assert np.allclose(ref.joint_positions[j], ref.feature_points[name])
    # the vertex nearest to each FP is led by that FP's joint
    nearest = [int(np.argmin(np.linalg.norm(ref.mesh.vertices - ref.feature_points[n], axis=1))) for n in FP_NAMES]
    lead = np.asarray(ref.weights[nearest].argmax(axis=1)).ravel()
    assert (lead == np.arange(1, 21)).mean() >= 0.9
