import numpy as np
import pytest
import scipy.sparse as sp

from devkit.procedural import procedural_head, procedural_reference
from facerig import rig_face
from facerig.conventions import FP_NAMES
from facerig.errors import InputError
from facerig.mesh import FaceMesh


@pytest.fixture(scope="module")
def reference():
    return procedural_reference(None, "human", subdivisions=5)


def _reindexed(mesh: FaceMesh, rng) -> tuple[FaceMesh, np.ndarray]:
    """The same surface with shuffled vertex and triangle order (indices carry nothing)."""
    perm = rng.permutation(mesh.n_vertices)
    inv = np.empty_like(perm)
    inv[perm] = np.arange(len(perm))
    tri_order = rng.permutation(mesh.n_triangles)
    part = None if mesh.part_of_triangle is None else mesh.part_of_triangle[tri_order]
    return FaceMesh(
        mesh.vertices[perm], inv[mesh.triangles[tri_order]], part_of_triangle=part, part_names=mesh.part_names
    ), perm


def _errors(result, truth, diag):
    return np.array([np.linalg.norm(result.feature_points[n] - truth[n]) for n in FP_NAMES]) / diag


def test_scaled_reindexed_copy_of_the_reference_is_rigged_within_1_percent(reference):
    rng = np.random.default_rng(0)
    mesh, perm = _reindexed(reference.mesh, rng)
    s, t = 0.021, np.array([3.0, -40.0, 12.0])
    target = mesh.with_vertices(mesh.vertices * s + t)
    truth = {n: p * s + t for n, p in reference.feature_points.items()}
    result = rig_face(target, reference, resolution=384)
    err = _errors(result, truth, target.diagonal)
    assert err.max() < 0.01, dict(zip(FP_NAMES, np.round(100 * err, 2)))
    # the weights come back too: each vertex gets (almost) the weights it had in the reference
    back = np.asarray(result.weights.todense())
    orig = reference.dense_weights[perm]
    assert np.abs(back - orig).sum(axis=1).mean() < 0.05


def test_another_face_is_rigged_well(reference):
    target, truth = procedural_head(21, "human", subdivisions=4)
    result = rig_face(target, reference, resolution=256)
    err = _errors(result, truth, target.diagonal)
    assert err.sum() < 1.17  # the paper's best face
    assert np.mean(err) < 0.03


def test_weights_are_a_valid_skin(reference):
    target, _ = procedural_head(4, "human", subdivisions=4)
    for k in (8, 4, 1):
        r = rig_face(target, reference, resolution=192, max_influences=k)
        w = r.weights
        assert isinstance(w, sp.csr_matrix) and w.shape == (target.n_vertices, len(reference.joint_names))
        assert w.data.min() >= 0
        assert np.allclose(np.asarray(w.sum(axis=1)).ravel(), 1.0, atol=1e-5)
        assert np.diff(w.indptr).max() <= k
        idx, val = r.influences()
        assert idx.shape[1] <= k and np.allclose(val.sum(1), 1, atol=1e-5)


def test_idw_and_spherical_options_give_a_valid_skin(reference):
    target, truth = procedural_head(6, "human", subdivisions=4)
    r = rig_face(target, reference, resolution=192, projection="spherical", weight_method="idw")
    assert np.allclose(np.asarray(r.weights.sum(axis=1)).ravel(), 1.0, atol=1e-5)
    assert r.options.projection == "spherical" and r.options.weight_method == "idw"


def test_result_is_deterministic(reference):
    target, _ = procedural_head(8, "human", subdivisions=4)
    a = rig_face(target, reference, resolution=192)
    b = rig_face(target, reference, resolution=192)
    for n in FP_NAMES:
        assert np.array_equal(a.feature_points[n], b.feature_points[n])
    assert (a.weights != b.weights).nnz == 0
    assert np.array_equal(a.landmarks.target_2d, b.landmarks.target_2d)


def test_pinned_feature_points_stay_where_put(reference):
    target, truth = procedural_head(9, "human", subdivisions=4)
    pin = {"chin": truth["chin"] + [0.0, -0.2, 0.0], "nose_tip": truth["nose_tip"]}
    r = rig_face(target, reference, resolution=192, pin=pin)
    assert np.array_equal(r.feature_points["chin"], pin["chin"])
    assert np.array_equal(r.feature_points["nose_tip"], pin["nose_tip"])
    assert r.options.as_dict()["pinned"] == ["chin", "nose_tip"]
    with pytest.raises(InputError, match="not feature points"):
        rig_face(target, reference, resolution=192, pin={"ear_tip": [0, 0, 0]})


def test_report_is_json_ready_and_matches_schema(reference):
    import json

    from facerig.io.schemas import schema_errors

    target, _ = procedural_head(10, "human", subdivisions=4)
    r = rig_face(target, reference, resolution=192)
    rep = json.loads(json.dumps(r.report()))
    assert schema_errors(rep, "rig-report") == []
    assert set(rep["feature_points"]) == set(FP_NAMES)
    assert rep["landmarks"]["count"] == len(r.landmarks)
    assert {"depth_target", "register", "dense_registration", "weights"} <= set(rep["timings"])


def test_cartoon_reference_rigs_a_cartoon():
    ref = procedural_reference(None, "cartoon", subdivisions=5)
    target, truth = procedural_head(12, "cartoon", subdivisions=4)
    r = rig_face(target, ref, resolution=256)
    assert _errors(r, truth, target.diagonal).sum() < 1.17
