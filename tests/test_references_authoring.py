"""Weight authoring: non-negative, normalised, at most 8 influences, lips and lids kept apart."""

import numpy as np
import pytest

from devkit.clients import ict_model_file
from devkit.helpers import anny_wheel, slit_plane
from facerig.conventions import FP_NAMES
from facerig.errors import InputError
from facerig.mesh import FaceMesh
from facerig.references.authoring import author_reference, author_weights, cotangent_laplacian
from facerig.references.registry import load_reference


def check_weights(w, n_joints):
    assert w.shape[1] == n_joints
    assert w.data.min() >= 0
    sums = np.asarray(w.sum(axis=1)).ravel()
    np.testing.assert_allclose(sums, 1.0, atol=1e-5)
    assert np.diff(w.indptr).max() <= 8


def test_cotangent_laplacian_of_plane_reproduces_linear_functions():
    v, t, _ = slit_plane(21)
    lap, mass = cotangent_laplacian(v, t)
    f = 2 * v[:, 0] - 3 * v[:, 1] + 1
    interior = np.flatnonzero(np.abs(lap @ np.ones(len(v))) < 1e-9)
    # a linear function is harmonic: L f vanishes away from the boundary
    inside = (np.abs(v[:, 0]) < 0.9) & (np.abs(v[:, 1]) < 0.9) & (np.abs(v[:, 1]) > 0.2)
    assert np.abs((lap @ f)[inside]).max() < 1e-9
    assert len(interior) == len(v)  # rows sum to zero
    assert mass.diagonal().min() > 0


@pytest.mark.parametrize("method", ["biharmonic"])
def test_slit_keeps_the_two_lips_apart(method):
    v, t, h = slit_plane(41)
    mesh = FaceMesh(v, t)
    fp = {
        "lip_upper": [0.0, 0.12, 0],
        "lip_lower": [0.0, -0.12, 0],
        "corner_r": [-0.5, 0, 0],
        "corner_l": [0.5, 0, 0],
        "nose": [0, 0.6, 0],
        "chin": [0, -0.6, 0],
    }
    aw = author_weights(mesh, fp, method)
    check_weights(aw.weights, 7)
    w = np.asarray(aw.weights.todense())
    lower = (np.abs(v[:, 0]) < 0.25) & (v[:, 1] < -h / 2) & (v[:, 1] > -0.3)
    upper = (np.abs(v[:, 0]) < 0.25) & (v[:, 1] > h / 2) & (v[:, 1] < 0.3)
    assert w[lower, 1].max() < 0.05  # lip_upper on the lower lip
    assert w[upper, 2].max() < 0.05
    assert w[upper, 1].max() > 0.5


def test_straight_line_baseline_leaks_across_the_slit():
    """The straight-line baseline does not see the opening (what authoring must avoid); the
    geodesic Gaussian sees it, and less leaks."""
    v, t, h = slit_plane(41)
    fp = {
        "lip_upper": [0.0, 0.12, 0],
        "lip_lower": [0.0, -0.12, 0],
        "corner_r": [-0.5, 0, 0],
        "corner_l": [0.5, 0, 0],
        "nose": [0, 0.6, 0],
        "chin": [0, -0.6, 0],
    }
    lower = (np.abs(v[:, 0]) < 0.25) & (v[:, 1] < -h / 2) & (v[:, 1] > -0.3)
    leak = {}
    for method in ("gaussian", "geodesic"):
        aw = author_weights(FaceMesh(v, t), fp, method)
        check_weights(aw.weights, 7)
        leak[method] = np.asarray(aw.weights.todense())[lower, 1].max()
    assert leak["gaussian"] > 0.2
    assert leak["geodesic"] < leak["gaussian"] / 2


def _jaw_side(artist):
    names, par = artist.joint_names, artist.joint_parents

    def under(j):
        while j >= 0:
            if names[j] == "jaw":
                return True
            j = par[j]
        return False

    cols = [j for j in range(len(names)) if under(j)]
    return artist.dense_weights[:, cols].sum(axis=1) > 0.5


@pytest.mark.parametrize("name", ["human", "cartoon"])
def test_builtin_weights_keep_lips_and_lids_apart(name):
    ref = load_reference(name)
    check_weights(ref.weights, len(ref.joint_names))
    w = ref.dense_weights
    j = {n: i for i, n in enumerate(ref.joint_names)}
    v = ref.mesh.vertices
    fp = ref.feature_points
    gap = np.linalg.norm(fp["lip_upper"] - fp["lip_lower"])
    # which lip a vertex belongs to, independently of the authoring: the MPFB2 artist's own
    # weights (lower-lip bones hang under the jaw); the cartoon shares the human's topology
    jaw_side = _jaw_side(load_reference("human:artist"))
    lower = (np.linalg.norm(v - fp["lip_lower"], axis=1) < 0.8 * gap) & jaw_side
    upper = (np.linalg.norm(v - fp["lip_upper"], axis=1) < 0.8 * gap) & ~jaw_side
    assert lower.sum() >= 10 and upper.sum() >= 10
    assert w[lower, j["lip_upper"]].max() < 0.05
    assert w[upper, j["lip_lower"]].max() < 0.05
    artist = load_reference("human:artist")
    aj = {n: i for i, n in enumerate(artist.joint_names)}
    for s in "lr":
        # the artist's lower-lid bone is orbicularis04, the upper-lid bone orbicularis03
        lower_lid = artist.dense_weights[:, aj[f"orbicularis04.{s.upper()}"]] > 0.5
        upper_lid = artist.dense_weights[:, aj[f"orbicularis03.{s.upper()}"]] > 0.5
        assert lower_lid.sum() >= 10
        assert w[lower_lid, j[f"eyelid_upper_{s}"]].max() < 0.05
        assert w[upper_lid, j[f"eyelid_upper_{s}"]].max() > 0.5
    # parts off the skin are rigid: the eyes follow the root, the lower teeth the chin
    eye = np.unique(ref.mesh.triangles[ref.mesh.part_mask("eye_l")])
    np.testing.assert_allclose(w[eye, 0], 1.0)
    teeth = np.unique(ref.mesh.triangles[ref.mesh.part_mask("teeth_lower")])
    np.testing.assert_allclose(w[teeth, j["chin"]], 1.0)


def test_author_reference_roundtrip(tmp_path):
    from facerig.references.package import read_reference_package, save_reference

    src = load_reference("cartoon")
    ref = author_reference(src.mesh, src.feature_points, "again", "cartoon", skin_parts=("skin",))
    save_reference(ref, tmp_path / "again")
    back = read_reference_package(tmp_path / "again")
    assert back.joint_names == ("root", *FP_NAMES)
    np.testing.assert_allclose(back.dense_weights, ref.dense_weights, atol=1e-6)


def test_author_errors():
    src = load_reference("human")
    fp = dict(src.feature_points)
    del fp["chin"]
    with pytest.raises(InputError, match="chin"):
        author_reference(src.mesh, fp, "x")
    with pytest.raises(InputError, match="unknown authoring method"):
        author_weights(src.mesh, src.feature_points, "magic")
    same = dict(src.feature_points, chin=src.feature_points["lip_lower"])
    with pytest.raises(InputError, match="same vertex"):
        author_weights(src.mesh, same)


def test_biharmonic_beats_baseline_on_ict_expressions():
    path = ict_model_file()
    from benchmarks.authoring import ict_narrow_face, reproduction

    mesh, fp, names, deltas = ict_narrow_face(path)
    shares = {}
    for method in ("gaussian", "biharmonic"):
        motion, resid = reproduction(author_weights(mesh, fp, method).weights, deltas)
        shares[method] = 1 - resid.mean() / motion.mean()
    assert shares["biharmonic"] > shares["gaussian"] + 0.05
    assert shares["biharmonic"] > 0.64


def test_per_fp_reach_helps_on_makehuman_face_units():
    """The per-FP reach (FP_REACH) must help on the MakeHuman head's own ARKit face units, not
    only on the ICT expressions. It was chosen looking at both faces, so this guards the choice
    and holds nothing out (benchmarks/authoring.py measures on a held-out half of the
    expressions: 56.1 % with the shipped reach, measured 52.0 % with every FP alike)."""
    from benchmarks.authoring import makehuman_head_skin, reproduction

    mesh, fp, names, deltas = makehuman_head_skin(anny_wheel().path)
    assert len(names) == 51 and deltas.shape == (51, mesh.n_vertices, 3)
    shares = {}
    for label, options in (("gaussian", {"method": "gaussian"}), ("uniform", {"fp_reach": {}}), ("default", {})):
        aw = author_weights(mesh, fp, **options)
        check_weights(aw.weights, 21)
        motion, resid = reproduction(aw.weights, deltas)
        shares[label] = 1 - resid.mean() / motion.mean()
    # with the jaw points on the frontal outline (devkit.makehuman) the margin over every FP
    # alike fell from over 1 point to 0.8 (53.6 against 52.8 %)
    assert shares["default"] > shares["uniform"] + 0.005
    assert shares["default"] > shares["gaussian"] + 0.05


def test_cli_author(tmp_path):
    import argparse
    import json

    from facerig.cli.references import register
    from facerig.references.package import read_reference_package

    src = load_reference("cartoon")
    skin, _ = src.mesh.submesh(src.mesh.part_mask("skin"))
    obj = tmp_path / "toon.obj"
    skin.trimesh.export(obj)
    fp_file = tmp_path / "fp.json"
    fp_file.write_text(json.dumps({"feature_points": {k: v.tolist() for k, v in src.feature_points.items()}}))
    ap = argparse.ArgumentParser()
    register(ap.add_subparsers())
    out = tmp_path / "toon"
    args = ap.parse_args(
        [
            "references",
            "author",
            str(obj),
            "--feature-points",
            str(fp_file),
            "--name",
            "toon",
            "--kind",
            "cartoon",
            "--out",
            str(out),
        ]
    )
    assert args.func(args) == 0
    ref = read_reference_package(out)
    assert ref.kind == "cartoon" and ref.joint_names[0] == "root"
    check_weights(ref.weights, 21)
    # a second run refuses to overwrite; a bad FP file leaves nothing behind
    with pytest.raises(InputError, match="not empty"):
        args.func(args)
    fp_file.write_text('{"feature_points": {"nose_tip": [1, 2]}}')
    args = ap.parse_args(
        [
            "references",
            "author",
            str(obj),
            "--feature-points",
            str(fp_file),
            "--name",
            "t2",
            "--out",
            str(tmp_path / "t2"),
        ]
    )
    with pytest.raises(InputError, match="nose_tip"):
        args.func(args)
    assert not (tmp_path / "t2").exists()
