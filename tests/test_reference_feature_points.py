"""The built-in human's feature points sit where the convention defines them."""

import numpy as np
import pytest

from facerig.references.registry import resolve_reference


@pytest.fixture(scope="module")
def human():
    return resolve_reference("human")[0]


def _midline(ref, tol=1e-3):
    skin = np.unique(ref.mesh.triangles[ref.mesh.part_mask(("skin",))])
    v = ref.mesh.vertices
    return skin[np.abs(v[skin, 0]) < tol]


def test_nose_tip_is_the_noses_most_protruding_point(human):
    # MPEG-4 9.3, Multi-PIE 30: the pronasale (the reference faces +z)
    mid = _midline(human)
    tip = human.mesh.vertices[mid[np.argmax(human.mesh.vertices[mid, 2])]]
    np.testing.assert_allclose(human.feature_points["nose_tip"], tip, atol=1e-6)


@pytest.mark.parametrize("side", ["r", "l"])
def test_brow_tail_lies_beyond_the_eye_corner_on_the_nostril_eye_line(human, side):
    fp = {k: np.asarray(p)[:2] for k, p in human.feature_points.items()}  # the frontal view
    nostril, eye, brow = fp[f"nostril_{side}"], fp[f"eye_outer_{side}"], fp[f"brow_outer_{side}"]
    assert abs(brow[0]) > abs(eye[0]) + 0.05 * np.linalg.norm(fp["eye_outer_l"] - fp["eye_outer_r"])
    d = (eye - nostril) / np.linalg.norm(eye - nostril)
    off_line = abs(d[0] * (brow - nostril)[1] - d[1] * (brow - nostril)[0])
    # the mesh's vertices lie 0.3 cm (3.5 % of the eye span) apart at the brow's tail
    assert off_line < 0.04 * np.linalg.norm(fp["eye_outer_l"] - fp["eye_outer_r"])


def _fissure(ref, side, step=0.001):
    """The palpebral fissure of one eye on a frontal ray-cast image of the reference: the
    eyeball and the pocket of the lids round it (skin more than 0.3 mm behind the surface
    smoothed over 4 mm), as the 3D points the rays hit."""
    import trimesh
    from scipy.ndimage import label, uniform_filter

    m = ref.mesh
    names = list(m.part_names)
    eye = np.unique(m.triangles[m.part_mask((f"eye_{side}",))])
    lo, hi = m.vertices[eye].min(axis=0), m.vertices[eye].max(axis=0)
    xs = np.arange(lo[0] - 0.1, hi[0] + 0.1, step)
    ys = np.arange(hi[1] + 0.08, lo[1] - 0.08, -step)
    gx, gy = np.meshgrid(xs, ys)
    origins = np.column_stack([gx.ravel(), gy.ravel(), np.full(gx.size, m.vertices[:, 2].max() + 1.0)])
    mesh = trimesh.Trimesh(m.vertices, m.triangles, process=False)
    loc, ray, tri = mesh.ray.intersects_location(origins, np.tile([0.0, 0.0, -1.0], (len(origins), 1)), False)
    z = np.full(len(origins), np.nan)
    z[ray] = loc[:, 2]
    points = np.full((len(origins), 3), np.nan)
    points[ray] = loc
    part = np.full(len(origins), -1)
    part[ray] = m.part_of_triangle[tri]
    z = z.reshape(gx.shape)
    ball = (part == names.index(f"eye_{side}")).reshape(gx.shape)
    smooth = uniform_filter(np.nan_to_num(z, nan=np.nanmin(z)), int(round(0.04 / step)) | 1)
    labels, _ = label(ball | (z - smooth < -0.003))
    inside = np.isin(labels, np.unique(labels[ball]))
    return points.reshape(gx.shape + (3,))[inside]


@pytest.mark.parametrize("side", ["r", "l"])
def test_eye_corners_are_the_ends_of_the_palpebral_fissure(human, side):
    # MPEG-4 3.7-3.12, Multi-PIE 36/39/42/45: the corners of the eye, where the lids meet
    p = _fissure(human, side)
    medial, lateral = p[np.argmin(np.abs(p[:, 0]))], p[np.argmax(np.abs(p[:, 0]))]
    span = np.linalg.norm(human.feature_points["eye_outer_l"] - human.feature_points["eye_outer_r"])
    assert np.linalg.norm(human.feature_points[f"eye_inner_{side}"] - medial) < 0.01 * span
    assert np.linalg.norm(human.feature_points[f"eye_outer_{side}"] - lateral) < 0.01 * span


@pytest.mark.parametrize("side", ["r", "l"])
def test_nostril_is_on_the_noses_lower_outline(human, side):
    # MPEG-4 9.1/9.2, Multi-PIE 31/35: the outer ends of the nose's lower outline, well below
    # the nose tip (not on the wing's side at the tip's height) and behind it
    fp = human.feature_points
    nose, lip = fp["nose_tip"], fp["lip_upper"]
    nostril = fp[f"nostril_{side}"]
    assert nostril[1] < nose[1] - 0.3 * (nose[1] - lip[1])
    assert nostril[1] > lip[1]
    assert nostril[2] < nose[2] - 0.5 * (nose[2] - lip[2])


@pytest.mark.parametrize("side", ["r", "l"])
def test_nostril_is_on_the_crease_below_the_nostrils_outer_end(human, side):
    # Multi-PIE 31/35 end the nose's lower outline where the nose's underside meets the upper
    # lip, below the outer end of the nostril's opening (the ICT Face Model's landmarks do), not
    # at the wing's outer edge 0.7 cm farther out
    from devkit.makehuman import nose_base_crease, nostril_opening_ends

    fp, m = human.feature_points, human.mesh
    skin = m.triangles[m.part_mask(("skin",))]
    span = np.linalg.norm(fp["eye_outer_l"] - fp["eye_outer_r"])
    end = nostril_opening_ends(m.vertices, skin, fp["nose_tip"], span)[side]
    nostril = np.asarray(fp[f"nostril_{side}"])
    assert abs(nostril[0] - end[0]) < 0.02 * span  # a vertex spacing of the base mesh there
    crease = nose_base_crease(m.vertices, skin, fp["nose_tip"], fp["lip_upper"], float(end[0]))
    assert np.linalg.norm(nostril - crease) < 0.02 * span


def test_chin_is_the_gnathion(human):
    # MPEG-4 2.1 "bottom of the chin", Multi-PIE 8: the soft-tissue gnathion, the chin's most
    # forward and downward point, where its profile turns from facing forward to facing down;
    # not the chin's front (pogonion), which faces forward
    fp, v = human.feature_points, human.mesh.vertices
    mid = _midline(human)
    below = mid[v[mid, 1] < fp["lip_lower"][1]]
    gnathion = v[below[np.argmax(v[below] @ (np.array([0.0, -1.0, 1.0]) / np.sqrt(2.0)))]]
    np.testing.assert_allclose(fp["chin"], gnathion, atol=1e-6)
    front = v[below[np.argmax(v[below, 2])]]
    assert fp["chin"][1] < front[1] and fp["chin"][2] < front[2]


def _frontal_z(ref, xy):
    """Depth of the first hit of frontal rays (along -z) through the (N, 2) points ``xy``."""
    import trimesh

    m = ref.mesh
    mesh = trimesh.Trimesh(m.vertices, m.triangles[m.part_mask(("skin",))], process=False)
    origins = np.column_stack([xy, np.full(len(xy), m.vertices[:, 2].max() + 1.0)])
    loc, ray, _ = mesh.ray.intersects_location(origins, np.tile([0.0, 0.0, -1.0], (len(xy), 1)), False)
    z = np.full(len(xy), np.nan)
    z[ray] = loc[:, 2]
    return z


@pytest.mark.parametrize("side", ["r", "l"])
def test_jaw_point_is_on_the_frontal_outline_at_the_chin_crease(human, side):
    # MPEG-4 2.14/2.13, Multi-PIE 4/12: on the face's outline in a frontal view, on the lower
    # jaw's contour, about level with the chin crease (the mentolabial sulcus)
    fp = human.feature_points
    jaw, lip, chin = (np.asarray(fp[n]) for n in (f"jaw_{side}", "lip_lower", "chin"))
    ys = np.arange(chin[1], lip[1], 0.001)
    z = _frontal_z(human, np.column_stack([np.zeros(len(ys)), ys]))
    line = chin[2] + (ys - chin[1]) * (lip[2] - chin[2]) / (lip[1] - chin[1])
    crease = ys[np.nanargmax(line - z)]
    assert chin[1] + 0.2 * (lip[1] - chin[1]) < crease < lip[1] - 0.2 * (lip[1] - chin[1])
    assert abs(jaw[1] - crease) < 0.03  # one vertex spacing (0.3 cm) of the base mesh there
    # the outline on the frontal depth image's row through the point: followed outward from the
    # midline, the last surface point before the depth jumps back by 5 mm (the neck) or the rays miss
    xs = np.sign(jaw[0]) * np.arange(0.0, 1.0, 0.0002)
    row = _frontal_z(human, np.column_stack([xs, np.full(len(xs), jaw[1])]))
    last = np.flatnonzero(~(np.abs(np.diff(row)) < 0.05))[0]
    outline = np.array([xs[last], jaw[1], row[last]])
    assert abs(abs(jaw[0]) - abs(outline[0])) < 0.01
    assert np.linalg.norm(jaw - outline) < 0.03
