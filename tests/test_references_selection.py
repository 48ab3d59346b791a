"""Nearest reference by depth descriptor: invariances, the stored cache, auto picks."""

import json
import shutil

import numpy as np
import pytest

from pipeline.arrays import load_arrays, save_arrays
from pipeline.mesh import FaceMesh
from pipeline.reference import load_reference
from pipeline.registry import resolve_reference
from pipeline.resources import data_dir
from pipeline.selection import choose_reference, depth_descriptor, descriptor_distance, reference_descriptor

from _references_helpers import anny_wheel


def _refs():
    return [load_reference(data_dir("references") / n) for n in ("human", "cartoon")]


def _skin(ref):
    sub, _ = ref.mesh.submesh(ref.mesh.part_mask("skin"))
    return sub


def test_descriptor_ignores_scale_translation_and_resolution():
    human, cartoon = _refs()
    d_h, d_c = reference_descriptor(human), reference_descriptor(cartoon)
    gap = descriptor_distance(d_h, d_c)
    skin = _skin(human)
    moved = FaceMesh(skin.vertices * 3.7 + [12.0, -4.0, 30.0], skin.triangles)
    sub = skin.trimesh.subdivide()
    fine = FaceMesh(np.asarray(sub.vertices), np.asarray(sub.faces))
    for mesh in (moved, fine):
        assert descriptor_distance(depth_descriptor(mesh), d_h) < 0.15 * gap
    assert descriptor_distance(depth_descriptor(moved, resolution=224), d_h) < 0.15 * gap


def test_stored_descriptor_is_current():
    for ref in _refs():
        stored = np.asarray(ref.manifest["descriptor"]["values"])
        fresh = depth_descriptor(ref.mesh, facing=ref.facing, up=ref.up, skin_parts=ref.skin_parts)
        # a mismatch means the depth imaging changed: rebuild with scripts/build_references.py
        assert np.abs(stored - fresh).max() < 2e-3


def test_changed_rig_invalidates_the_cache(tmp_path):
    d = tmp_path / "h"
    shutil.copytree(data_dir("references") / "human", d)
    arrays = load_arrays(d / "rig.npz")
    arrays["vertices"] = arrays["vertices"] * [1.0, 1.4, 1.0]  # a longer face
    save_arrays(d / "rig.npz", arrays)
    ref = load_reference(d)
    stored = np.asarray(json.loads((d / "reference.json").read_text())["descriptor"]["values"])
    assert descriptor_distance(reference_descriptor(ref), stored) > 0.01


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


@pytest.mark.parametrize("kind", ["human", "cartoon"])
def test_auto_on_seeded_synthetic_heads(kind):
    from pipeline.makehuman import synthetic_head

    wheel = anny_wheel()
    picks = []
    for seed in (11, 12, 13):
        mesh, _ = synthetic_head(wheel, seed, kind)
        ref, sel = resolve_reference("auto", mesh)
        assert {c.name for c in sel.scores} >= {"human", "cartoon"}
        picks.append(ref.kind)
    assert picks == [kind] * 3
