"""Landmark pairs on surfaces seen edge-on are left out of the 3D warp and the refinement."""

import numpy as np
import pytest
import trimesh

import facerig.rig as rig_module
from facerig.mesh import FaceMesh
from facerig.method.depth import frontal_depth
from facerig.method.register import LandmarkPairs
from facerig.rig import facing_cosines, grazing_pairs


def _sphere_image(radius=2.0, centre=(0.3, -0.2, 0.5), resolution=128):
    s = trimesh.creation.icosphere(subdivisions=5, radius=radius)
    return frontal_depth(FaceMesh(s.vertices + np.asarray(centre), s.faces), resolution=resolution, framing="bbox")


def _pairs_at(image, uv):
    p = image.surface_points(uv)
    return LandmarkPairs(uv, uv, p, p, np.zeros(len(uv), np.int64))


def test_facing_cosine_of_a_sphere_is_its_height_over_its_radius():
    r, c = 2.0, np.array([0.3, -0.2, 0.5])
    img = _sphere_image(r, c)
    uv = np.random.default_rng(0).uniform(0.1, 0.9, size=(300, 2))
    xy = img.framing.uv_to_xy(uv)
    rho2 = ((xy - c[:2]) ** 2).sum(1)
    inside = rho2 < (0.95 * r) ** 2
    cos = facing_cosines(img, uv)
    assert np.isnan(cos[rho2 > (1.02 * r) ** 2]).all()  # off the sphere
    expected = np.sqrt(1.0 - rho2[inside] / r**2)
    assert np.abs(cos[inside] - expected).max() < 0.05  # the facets of 5 subdivisions


def test_pairs_near_the_rim_are_grazing_and_those_in_front_are_not():
    img = _sphere_image()
    angle = np.linspace(0.0, 2 * np.pi, 24, endpoint=False)
    centre = np.array([0.5, 0.5])
    radius_uv = 2.0 / (2 * img.framing.half_size)  # the sphere's radius in image units
    front = centre + 0.3 * radius_uv * np.column_stack([np.cos(angle), np.sin(angle)])  # cosine ~0.95
    rim = centre + 0.98 * radius_uv * np.column_stack([np.cos(angle), np.sin(angle)])  # cosine ~0.2
    pairs = _pairs_at(img, np.vstack([front, rim]))
    drop = grazing_pairs(pairs, img, img, threshold=0.3)
    assert not drop[:24].any()
    assert drop[24:].all()
    assert not grazing_pairs(pairs, img, img, threshold=0.0).any()


def test_no_pair_is_dropped_when_too_few_would_remain(monkeypatch):
    img = _sphere_image()
    angle = np.linspace(0.0, 2 * np.pi, 24, endpoint=False)
    radius_uv = 2.0 / (2 * img.framing.half_size)
    front = 0.5 + 0.3 * radius_uv * np.column_stack([np.cos(angle), np.sin(angle)])
    rim = 0.5 + 0.98 * radius_uv * np.column_stack([np.cos(angle), np.sin(angle)])
    pairs = _pairs_at(img, np.vstack([front[:5], rim]))
    monkeypatch.setattr(rig_module, "GRAZING_KEEP_AT_LEAST", 6)
    assert not grazing_pairs(pairs, img, img, threshold=0.3).any()
    monkeypatch.setattr(rig_module, "GRAZING_KEEP_AT_LEAST", 5)
    assert grazing_pairs(pairs, img, img, threshold=0.3).sum() == 24


@pytest.mark.slow
def test_the_jaw_of_a_narrow_crop_no_longer_follows_its_grazing_landmarks(model, monkeypatch):
    from devkit.datasets import ict_face, ict_reference
    from devkit.remesh import remesh
    from facerig import rig_face

    ref = ict_reference(model, "face")
    identity = np.random.default_rng([0, 22]).standard_normal(100)
    face, truth = ict_face(model, identity, None, "narrow")
    mesh = remesh(face, 8000, seed=22)

    def jaw_error(result):
        return max(np.linalg.norm(result.feature_points[n] - truth[n]) for n in ("jaw_r", "jaw_l")) / mesh.diagonal

    kept = rig_face(mesh, ref, resolution=256, shapes="none")
    monkeypatch.setattr(rig_module, "GRAZING_COS", 0.0)
    all_pairs = rig_face(mesh, ref, resolution=256, shapes="none")
    assert jaw_error(kept) < 0.8 * jaw_error(all_pairs)
