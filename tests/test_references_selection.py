"""Nearest reference by depth signature: invariances, the stored cache, auto picks."""

import json
import shutil

import numpy as np
import pytest

from devkit.helpers import anny_wheel
from facerig.io.arrays import load_arrays, save_arrays
from facerig.io.resources import data_dir
from facerig.mesh import FaceMesh
from facerig.references.package import read_reference_package
from facerig.references.registry import resolve_reference
from facerig.references.selection import (
    choose_reference,
    depth_signature,
    nose_tip_candidates,
    own_signature,
    reference_signature,
    signature_distance,
)


def _refs():
    return [read_reference_package(data_dir("references") / n) for n in ("human", "cartoon")]


def _skin(ref):
    sub, _ = ref.mesh.submesh(ref.mesh.part_mask("skin"))
    return sub


def test_signature_ignores_scale_translation_and_resolution():
    human, cartoon = _refs()
    d_h, d_c = reference_signature(human), reference_signature(cartoon)
    gap = signature_distance(d_h, d_c)
    skin = _skin(human)
    moved = FaceMesh(skin.vertices * 3.7 + [12.0, -4.0, 30.0], skin.triangles)
    sub = skin.trimesh.subdivide()
    fine = FaceMesh(np.asarray(sub.vertices), np.asarray(sub.faces))
    for mesh in (moved, fine):
        assert signature_distance(depth_signature(mesh), d_h) < 0.15 * gap
    assert signature_distance(depth_signature(moved, resolution=224), d_h) < 0.15 * gap


def test_stored_signature_is_current():
    for ref in _refs():
        stored = np.asarray(ref.manifest["signature"]["values"])
        fresh = depth_signature(ref.mesh, facing=ref.facing, up=ref.up, depth_parts=ref.depth_parts)
        # a mismatch means the depth imaging changed: rebuild with scripts/build_references.py
        assert np.abs(stored - fresh).max() < 2e-3


def test_changed_rig_invalidates_the_cache(tmp_path):
    d = tmp_path / "h"
    shutil.copytree(data_dir("references") / "human", d)
    arrays = load_arrays(d / "rig.npz")
    arrays["vertices"] = arrays["vertices"] * [1.0, 1.4, 1.0]  # a longer face
    save_arrays(d / "rig.npz", arrays)
    ref = read_reference_package(d)
    stored = np.asarray(json.loads((d / "reference.json").read_text())["signature"]["values"])
    assert signature_distance(reference_signature(ref), stored) > 0.01


def test_auto_picks_each_reference_for_its_own_kind_of_face():
    refs = _refs()
    for ref in refs:
        skin = _skin(ref)
        target = FaceMesh(skin.vertices * 0.37 - 5.0, skin.triangles)
        sel = choose_reference(target, refs)
        assert sel.chosen == ref.name
        assert [c.name for c in sel.scores] == sorted([c.name for c in sel.scores], key=lambda n: n != ref.name)
        report = sel.as_dict()
        assert len(report["candidates"]) == 2 and report["chosen"] == ref.name


@pytest.mark.slow
@pytest.mark.parametrize("kind", ["human", "cartoon"])
def test_auto_on_seeded_synthetic_heads(kind):
    from devkit.makehuman import synthetic_head

    wheel = anny_wheel()
    picks = []
    for seed in (11, 12, 13):
        mesh, _ = synthetic_head(wheel, seed, kind)
        ref, sel = resolve_reference("auto", mesh)
        assert {c.name for c in sel.scores} >= {"human", "cartoon"}
        picks.append(ref.kind)
    assert picks == [kind] * 3


def test_nose_tip_rule_finds_each_reference_own_nose_tip():
    # the signature's own rule must land where the reference's nose_tip feature point is: a
    # rule that took the most frontal point put the built-in cartoon's window on its forehead
    for ref in _refs():
        by_rule = depth_signature(ref.mesh, facing=ref.facing, up=ref.up, depth_parts=ref.depth_parts)
        assert np.allclose(by_rule, own_signature(ref), atol=1e-9), ref.name


def test_nose_tip_candidates_skip_a_forehead_nearer_than_the_nose():
    # a dome (forehead) bulging nearer the viewer than a small narrow bump (nose) lower down
    n = 96
    rr, cc = np.mgrid[0:n, 0:n].astype(float)
    mask = (rr - 48) ** 2 / 44**2 + (cc - 48) ** 2 / 36**2 < 1
    depth = 0.6 - 0.25 * np.exp(-((rr - 30) ** 2 + (cc - 48) ** 2) / (2 * 22.0**2))  # forehead dome
    depth -= 0.08 * np.exp(-((rr - 60) ** 2 + (cc - 48) ** 2) / (2 * 3.0**2))  # nose
    depth = np.where(mask, depth, depth[mask].max())
    assert depth[30, 48] < depth[60, 48]  # the forehead is the most frontal point
    r, c = nose_tip_candidates(mask, depth, 1)[0]
    assert abs(r - 60) <= 2 and abs(c - 48) <= 2


@pytest.mark.parametrize("kind", ["human", "cartoon"])
def test_auto_on_seeded_procedural_heads(kind):
    from devkit.procedural import procedural_head

    refs = _refs()
    picks = [
        choose_reference(procedural_head(seed, kind=kind, subdivisions=4)[0], refs).chosen for seed in (31, 32, 33)
    ]
    assert [next(r.kind for r in refs if r.name == p) for p in picks] == [kind] * 3


def test_auto_picks_human_for_seeded_ict_identities(model):
    from devkit.datasets import ict_face

    refs = _refs()
    rng = np.random.default_rng(7)
    n_id = model["identity_deltas"].shape[0]
    for _ in range(3):
        mesh, _ = ict_face(model, identity=rng.standard_normal(n_id), crop="face")
        assert choose_reference(mesh, refs).chosen == "human"


def test_package_made_before_the_rename_is_read_and_restored_under_signature(tmp_path):
    from facerig.references.selection import store_signature

    d = tmp_path / "h"
    shutil.copytree(data_dir("references") / "human", d)
    manifest = json.loads((d / "reference.json").read_text())
    old = manifest.pop("signature")
    old["values"] = [v + 1.0 for v in old["values"]]  # marks the stored values
    manifest["descriptor"] = old
    (d / "reference.json").write_text(json.dumps(manifest))
    # the stored values are used as they are (the rig did not change), not recomputed
    assert np.array_equal(reference_signature(read_reference_package(d)), old["values"])
    store_signature(d)
    manifest = json.loads((d / "reference.json").read_text())
    assert "descriptor" not in manifest
    assert np.abs(np.asarray(manifest["signature"]["values"]) - (np.asarray(old["values"]) - 1.0)).max() < 1e-4
