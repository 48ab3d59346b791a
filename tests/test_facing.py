"""Landmark pairs seen edge-on on one face only leave the 3D warp and the refinement."""

import numpy as np
import trimesh

import facerig.rig as rig_module
from facerig.mesh import FaceMesh
from facerig.method.depth import frontal_depth
from facerig.method.refine import refine
from facerig.method.register import LandmarkPairs
from facerig.rig import facing_cosines, unlike_facing_pairs


def _sphere_image(radius=2.0, centre=(0.3, -0.2, 0.5), resolution=128, flip=False):
    s = trimesh.creation.icosphere(subdivisions=5, radius=radius)
    faces = s.faces[:, ::-1] if flip else s.faces
    return frontal_depth(FaceMesh(s.vertices + np.asarray(centre), faces), resolution=resolution, framing="bbox")


def _ring(image, fraction, n=24):
    """``n`` normalised points on a circle of ``fraction`` of the sphere's imaged radius."""
    angle = np.linspace(0.0, 2 * np.pi, n, endpoint=False)
    radius_uv = 2.0 / (2 * image.framing.half_size)
    return 0.5 + fraction * radius_uv * np.column_stack([np.cos(angle), np.sin(angle)])


def _pairs(src, tgt, source_uv, target_uv):
    points = src.surface_points(source_uv), tgt.surface_points(target_uv)
    return LandmarkPairs(source_uv, target_uv, *points, np.zeros(len(source_uv), int))


def test_facing_cosine_of_a_sphere_is_its_height_over_its_radius_whatever_its_winding():
    r, c = 2.0, np.array([0.3, -0.2, 0.5])
    uv = np.random.default_rng(0).uniform(0.1, 0.9, size=(300, 2))
    for flip in (False, True):
        img = _sphere_image(r, c, flip=flip)
        xy = img.framing.uv_to_xy(uv)
        rho2 = ((xy - c[:2]) ** 2).sum(1)
        inside = rho2 < (0.95 * r) ** 2
        cos = facing_cosines(img, uv)
        assert np.isnan(cos[rho2 > (1.02 * r) ** 2]).all()  # off the sphere
        assert np.abs(cos[inside] - np.sqrt(1.0 - rho2[inside] / r**2)).max() < 0.05


def test_a_pair_grazing_on_one_face_only_is_dropped_one_grazing_on_both_is_kept():
    img = _sphere_image()
    front, rim = _ring(img, 0.3), _ring(img, 0.98)  # cosines about 0.95 and 0.2
    # 24 pairs in front on both, 24 on the rim of both, 24 on the rim of the source only
    pairs = _pairs(img, img, np.vstack([front, rim, rim]), np.vstack([front, rim, front]))
    drop = unlike_facing_pairs(pairs, img, img)
    assert not drop[:48].any()
    assert drop[48:].all()


def test_no_pair_is_dropped_when_too_few_would_remain(monkeypatch):
    img = _sphere_image()
    front, rim = _ring(img, 0.3), _ring(img, 0.98)
    pairs = _pairs(img, img, np.vstack([front[:5], rim]), np.vstack([front[:5], front]))
    monkeypatch.setattr(rig_module, "FACING_KEEP_AT_LEAST", 6)
    assert not unlike_facing_pairs(pairs, img, img).any()
    monkeypatch.setattr(rig_module, "FACING_KEEP_AT_LEAST", 5)
    assert unlike_facing_pairs(pairs, img, img).sum() == 24


def _grid(n=21):
    u = np.linspace(-0.5, 0.5, n)
    x, y = np.meshgrid(u, u, indexing="ij")
    idx = np.arange(n * n).reshape(n, n)
    a, b, c, d = idx[:-1, :-1].ravel(), idx[1:, :-1].ravel(), idx[1:, 1:].ravel(), idx[:-1, 1:].ravel()
    tris = np.vstack([np.column_stack([a, b, c]), np.column_stack([a, c, d])])
    return FaceMesh(np.column_stack([x.ravel(), y.ravel(), np.zeros(n * n)]), tris)


def test_a_landmark_of_weight_zero_in_the_refinement_is_one_left_out():
    ref = _grid()
    tgt = ref.with_vertices(ref.vertices + [0.0, 0.0, 0.05])
    g = np.linspace(-0.3, 0.3, 4)
    x, y = np.meshgrid(g, g)
    ls = np.column_stack([x.ravel(), y.ravel(), np.zeros(16)])
    lt = ls + [0.0, 0.0, 0.05]
    lt[5] += [0.005, 0.0, 0.0]  # one pair pulls sideways (not so far that it is dropped as inconsistent)
    weights = np.ones(16)
    weights[5] = 0.0
    weighted = refine(ref, ref.vertices, tgt, ls, lt, landmark_weights=weights)
    left_out = refine(ref, ref.vertices, tgt, np.delete(ls, 5, 0), np.delete(lt, 5, 0))
    pulled = refine(ref, ref.vertices, tgt, ls, lt)
    assert np.allclose(weighted.mesh.vertices, left_out.mesh.vertices, atol=1e-9)
    assert np.abs(pulled.mesh.vertices - left_out.mesh.vertices).max() > 5e-5
