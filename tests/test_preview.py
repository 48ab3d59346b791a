import numpy as np

from devkit.procedural import procedural_head, procedural_reference
from facerig.outputs.preview import joint_colors, preview_rig, render_view, weight_colors
from facerig.rig import rig_face


def test_render_view_shows_the_face_and_its_points():
    mesh, fps = procedural_head(2, "human", subdivisions=4)
    pic = np.asarray(render_view(mesh, size=128, points={"nose_tip": fps["nose_tip"]}, background=(0, 0, 0)))
    assert pic.shape == (128, 128, 3)
    lit = (pic.sum(axis=2) > 0).mean()
    assert 0.3 < lit < 0.9  # the head fills the middle, background around it
    red = (pic[..., 0] > 200) & (pic[..., 1] < 60) & (pic[..., 2] < 60)
    rows, cols = np.nonzero(red)
    assert len(rows) > 0 and abs(cols.mean() - 64) < 6  # the nose tip is drawn on the midline


def test_preview_of_a_rig_paints_the_weights():
    ref = procedural_reference(None, "human", subdivisions=4)
    target, _ = procedural_head(5, "human", subdivisions=4)
    result = rig_face(target, ref, resolution=160)
    pic = preview_rig(result, size=96)
    assert pic.size == (4 * 96, 96)
    weights_view = np.asarray(pic)[:, 2 * 96 : 3 * 96].astype(float)
    saturation = weights_view.max(axis=2) - weights_view.min(axis=2)
    assert (saturation > 40).mean() > 0.05  # joints' colours show on the face
    cols = weight_colors(result.weights)
    assert cols.shape == (target.n_vertices, 3) and cols.min() >= 0 and cols.max() <= 1
    ramp = joint_colors(np.array([0.0, 0.5, 1.0]))
    assert ramp[2, 0] > ramp[2, 2] and ramp[1, 2] > ramp[1, 0]  # red at 1, blue at 0.5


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
