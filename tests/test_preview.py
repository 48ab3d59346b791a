import numpy as np
import pytest

from devkit.procedural import procedural_head, procedural_reference
from facerig.conventions import FP_NAMES
from facerig.outputs.preview import (
    NEUTRAL_POINT_COLOR,
    depth_picture,
    feature_point_confidence,
    joint_colors,
    joint_palette,
    point_colors,
    preview_rig,
    render_view,
    segmentation_picture,
    weight_colors,
)
from facerig.rig import rig_face


@pytest.fixture(scope="module")
def rigged():
    ref = procedural_reference(None, "human", subdivisions=4)
    target, _ = procedural_head(5, "human", subdivisions=4)
    return rig_face(target, ref, resolution=160)


def _pixels_of(pic, rgb, tol=20):
    a = np.asarray(pic).astype(int)
    return int((np.abs(a - np.asarray(rgb)).max(axis=2) <= tol).sum())


def test_render_view_shows_the_face_and_its_points():
    mesh, fps = procedural_head(2, "human", subdivisions=4)
    pic = np.asarray(render_view(mesh, size=128, points={"nose_tip": fps["nose_tip"]}, background=(0, 0, 0)))
    assert pic.shape == (128, 128, 3)
    lit = (pic.sum(axis=2) > 0).mean()
    assert 0.3 < lit < 0.9  # the head fills the middle, background around it
    red = (pic[..., 0] > 200) & (pic[..., 1] < 60) & (pic[..., 2] < 60)
    rows, cols = np.nonzero(red)
    assert len(rows) > 0 and abs(cols.mean() - 64) < 6  # the nose tip is drawn on the midline


def test_points_behind_the_surface_are_hidden():
    mesh, fps = procedural_head(2, "human", subdivisions=4)
    colours = {"eye_outer_l": (255, 0, 255), "eye_outer_r": (0, 255, 255), "nose_tip": (255, 0, 0)}
    pts = {n: fps[n] for n in colours}
    front = render_view(mesh, size=256, points=pts, point_colors=colours, background=(0, 0, 0))
    side = render_view(mesh, size=256, points=pts, point_colors=colours, view="side", background=(0, 0, 0))
    assert all(_pixels_of(front, c) > 4 for c in colours.values())  # all three face the camera
    assert _pixels_of(side, colours["eye_outer_l"]) > 4 and _pixels_of(side, colours["nose_tip"]) > 4
    assert _pixels_of(side, colours["eye_outer_r"]) == 0  # the far eye is behind the head


def test_points_on_a_steep_side_facing_the_view_are_shown():
    """Surface points of the front half whose normal leans 80 to 85 degrees off the view (the
    jaw's sides seen from the front) are drawn: a neighbouring pixel nearer the viewer does not
    hide them."""
    import trimesh

    mesh, fps = procedural_head(2, "human", subdivisions=4)
    normals = trimesh.Trimesh(mesh.vertices, mesh.triangles, process=False).vertex_normals
    v = mesh.vertices
    steep = (normals[:, 2] > 0.08) & (normals[:, 2] < 0.17) & (v[:, 2] > v[:, 2].mean())
    steep &= np.abs(v[:, 1] - fps["jaw_l"][1]) < 0.05 * np.ptp(v[:, 1])
    picked = np.flatnonzero(steep)[::2]
    assert len(picked) >= 4
    for i in picked:
        pic = render_view(mesh, size=256, points={"p": v[i]}, point_colors={"p": (255, 0, 255)}, background=(0, 0, 0))
        assert _pixels_of(pic, (255, 0, 255)) > 4, v[i]


def test_every_joint_has_a_distinct_colour_and_none_looks_like_bare_skin():
    names = ["root", *FP_NAMES, *(f"extra{k}" for k in range(15))]  # as many as an artist's rig
    pal = joint_palette(names)
    assert np.allclose(pal[0], 0.78)  # the root: grey, like skin no joint moves
    rest = pal[1:]
    gap = np.linalg.norm(rest[:, None] - rest[None], axis=2) + np.eye(len(rest)) * 9
    assert gap.min() > 0.08
    saturation = rest.max(axis=1) - rest.min(axis=1)
    assert saturation.min() > 0.2  # no grey, no white
    # the two joints the old palette painted grey and near-white
    j = {n: i for i, n in enumerate(names)}
    for n in ("jaw_l", "mouth_corner_r"):
        assert saturation[j[n] - 1] > 0.3


def test_confidence_colours_the_points_when_the_rig_has_one():
    assert feature_point_confidence({"feature_points": {}}) is None
    report = {"confidence": {"overall": 0.7, "feature_points": {"chin": 0.1, "nose_tip": 0.95}}}
    conf = feature_point_confidence(report)
    assert conf == {"chin": 0.1, "nose_tip": 0.95}
    assert feature_point_confidence({"feature_point_confidence": {"chin": 0.5}}) == {"chin": 0.5}
    cols = point_colors(["chin", "nose_tip", "jaw_l"], conf)
    assert cols["chin"][0] > cols["chin"][1]  # low: red
    assert cols["nose_tip"][1] > cols["nose_tip"][0]  # high: green
    assert cols["jaw_l"] == tuple(round(255 * v) for v in NEUTRAL_POINT_COLOR)  # none: neutral


def test_preview_of_a_rig_paints_the_weights_with_titles_and_a_legend(rigged):
    pic = preview_rig(rigged, size=96)
    assert pic.size[0] == 4 * 96 and pic.size[1] > 96 + 40  # the views, their titles, the legend
    bar = 14  # title bar of a 96-pixel view
    weights_view = np.asarray(pic)[bar : bar + 96, 2 * 96 : 3 * 96].astype(float)
    saturation = weights_view.max(axis=2) - weights_view.min(axis=2)
    assert (saturation > 40).mean() > 0.05  # joints' colours show on the face
    cols = weight_colors(rigged.weights, rigged.joint_names)
    assert cols.shape == (rigged.mesh.n_vertices, 3) and cols.min() >= 0 and cols.max() <= 1
    ramp = joint_colors(np.array([0.0, 0.5, 1.0]))
    assert ramp[0, 2] > ramp[0, 0] and ramp[2, 0] > ramp[2, 2]  # blue at 0, red at 1 (the paper's)
    # points coloured by a confidence given to the preview
    low = {n: 0.0 for n in rigged.feature_points}
    red = np.asarray(preview_rig(rigged, size=96, confidence=low))[bar : bar + 96, :96].astype(int)
    assert ((red[..., 0] > 180) & (red[..., 1] < 80)).sum() > 10


def test_depth_and_segmentation_pictures(rigged):
    from facerig.method.depth import canonical_mesh, render_depth
    from facerig.method.descriptors import DEFAULT_SEQUENCE
    from facerig.method.orient import orientation
    from facerig.method.register import RegisterOptions, segmented
    from facerig.outputs.review.registration import target_framing
    from facerig.pluginmanager import get_registry

    report = rigged.report()
    o = orientation(rigged.facing, rigged.up)
    mesh_c = canonical_mesh(rigged.mesh, o)
    image = render_depth(mesh_c, target_framing(mesh_c, report, 160), o)
    d = np.asarray(depth_picture(image)).astype(float)
    assert d.shape == (160, 160, 3) and d[image.mask].std() > 10 and (d[~image.mask].std(axis=0) == 0).all()
    assert d[image.mask].mean() > d[~image.mask].mean()  # the face is bright on a dark ground
    s = DEFAULT_SEQUENCE[2]
    basins = segmented(image, get_registry().descriptors()[s.descriptor], s, RegisterOptions().min_distance)
    pic = np.asarray(segmentation_picture(basins, image, 160))
    assert pic.shape == (160, 160, 3)
    colours = {tuple(c) for c in pic[image.mask].reshape(-1, 3)[::7]}
    assert len(colours) > min(len(basins), 5)  # one colour per basin, shaded
    assert report["landmarks"]["per_step"][2]["target_basins"] == len(basins)  # the registration's own


def test_render_view_puts_the_mesh_where_it_is():
    """A small ball up and to the right of a big one shows in the picture's upper right."""
    import trimesh

    from facerig.mesh import FaceMesh

    big = trimesh.creation.icosphere(4, radius=1.0)
    small = trimesh.creation.icosphere(3, radius=0.25)
    small.apply_translation([1.5, 1.5, 0.0])
    both = trimesh.util.concatenate([big, small])
    pic = np.asarray(render_view(FaceMesh(both.vertices, both.faces), size=100, background=(0, 0, 0)))
    lit = pic.sum(axis=2) > 0
    rows, cols = np.nonzero(lit)
    assert cols[rows == rows.min()].mean() > 70  # the top row is the small ball's, right of centre
    assert cols[rows == rows.max()].mean() < 50  # the bottom row is the big ball's, left of centre
