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
    # measured: metric 0.342, worst FP 0.041 of the diagonal; bounds 1.5 times that
    assert err.sum() < 0.51, err.sum()
    assert err.max() < 0.062, dict(zip(FP_NAMES, np.round(100 * err, 2)))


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


def test_idw_and_spherical_options_rig_as_well_with_other_weights(reference):
    target, truth = procedural_head(6, "human", subdivisions=4)
    r = rig_face(target, reference, resolution=192, projection="spherical", weight_method="idw")
    default = rig_face(target, reference, resolution=192)
    assert np.allclose(np.asarray(r.weights.sum(axis=1)).ravel(), 1.0, atol=1e-5)
    assert r.options.projection == "spherical" and r.options.weight_method == "idw"
    # the feature points do not depend on the dense step (measured: metric 0.667 both ways) ...
    err = _errors(r, truth, target.diagonal)
    assert err.sum() < 1.0, err.sum()
    np.testing.assert_allclose(err, _errors(default, truth, target.diagonal), atol=1e-12)
    # ... the weights do: another projection and interpolation (measured: mean L1 0.068 a vertex
    # from the registration alone, 0.019 on the refined surface, which lies on the target)
    change = np.abs((r.weights - default.weights).toarray()).sum(axis=1)
    assert 0.01 < change.mean() < 0.3, change.mean()
    # and they stay a skin of the same face: each joint's weight sits around its feature point
    # (the centre of the chin's weights lies above the chin, inside the face: measured 9.9 % of
    # the diagonal from it with four refinement iterations a level, 10.3 % with converged levels,
    # with either projection; a weight centred on the mouth or the nose would be 20 % away)
    for name in ("nose_tip", "chin", "mouth_corner_l"):
        j = reference.joint_names.index(name)
        w = r.weights[:, j].toarray().ravel()
        centre = (w[:, None] * target.vertices).sum(0) / w.sum()
        assert np.linalg.norm(centre - truth[name]) < 0.12 * target.diagonal, name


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


def test_a_pin_moves_the_dense_result_near_it_and_not_far_from_it(reference):
    """A pin is a landmark of the 3D RBF too: the chin joint and the skin it moves follow it."""
    from facerig.method.transfer import snap_to_surface

    target, truth = procedural_head(9, "human", subdivisions=4)
    free = rig_face(target, reference, resolution=192)
    pin = snap_to_surface(target, (truth["chin"] + [1.5, 0.0, 0.0])[None])[0]  # the chin put 1.5 to the left
    pinned = rig_face(target, reference, resolution=192, pin={"chin": pin})
    move = pin - free.feature_points["chin"]
    j = reference.joint_names.index("chin")
    assert np.allclose(pinned.joint_positions[j], pin)

    def chin_centre(result):
        w = result.weights[:, j].toarray().ravel()
        return (w[:, None] * target.vertices).sum(0) / w.sum()

    # the skin weighted to the chin follows the pin (measured: 24 % of the pin's move, along it)
    shift = chin_centre(pinned) - chin_centre(free)
    assert shift @ move / (move @ move) > 0.12, shift
    # the neighbouring lower lip moves a little (measured 0.51-0.55 of the pin's 1.5), the nose
    # tip hardly (0.029 with four refinement iterations a level, 0.034 with converged levels and
    # the smoother start: 0.1 % of the diagonal)
    lip = np.linalg.norm(pinned.feature_points["lip_lower"] - free.feature_points["lip_lower"])
    nose = np.linalg.norm(pinned.feature_points["nose_tip"] - free.feature_points["nose_tip"])
    assert lip > 0.05 and nose < 0.05 and nose < lip / 4, (lip, nose)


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
    err = _errors(r, truth, target.diagonal)
    assert err.sum() < 0.29, err.sum()  # measured 0.191; the bound is 1.5 times that
    assert err.max() < 0.05, err.max()  # measured 0.034
