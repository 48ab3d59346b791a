"""What a rig computes once and reuses: the pose the automatic reference choice found, and the
concave/convex Laplacian of a depth image (facerig.method.headpose.head_pose, facerig.method.register.shape_image)."""

from dataclasses import replace

import numpy as np

import facerig.method.headpose as headpose_module
import facerig.method.pose as pose_module
from devkit.procedural import procedural_head
from facerig import load_reference, rig_face
from facerig.method.headpose import posed_target
from facerig.method.register import shape_image
from facerig.options import RigOptions
from facerig.references.cache import reference_depth


def test_the_rig_reuses_the_pose_the_reference_choice_found_for_the_same_target(monkeypatch):
    calls = []
    search = pose_module.find_pose

    def counted(*args, **kwargs):
        calls.append(1)
        return search(*args, **kwargs)

    monkeypatch.setattr(headpose_module, "find_pose", counted)
    headpose_module._FOUND.clear()
    target, _ = procedural_head(11, "human", subdivisions=4)
    human = load_reference("human")
    posed_target(target, RigOptions(), human)  # what `--reference auto` does first
    assert len(calls) == 1
    first = rig_face(target, human, resolution=96, shapes="none", refine=False)
    assert len(calls) == 1  # the same target, reference and pose options: not searched again
    copy = replace(target, vertices=target.vertices.copy())  # another object, the same content
    again = rig_face(copy, human, resolution=128, shapes="none", refine=False)  # the resolution is not the pose's
    assert len(calls) == 1 and np.array_equal(again.pose.rotation, first.pose.rotation)
    moved = replace(target, vertices=target.vertices + np.array([0.0, 0.0, 1e-6]))
    posed_target(moved, RigOptions(), human)  # another mesh: searched
    assert len(calls) == 2
    headpose_module._FOUND.clear()
    fresh = rig_face(target, human, resolution=96, shapes="none", refine=False)  # searched afresh: the same rig
    assert len(calls) == 3
    assert np.array_equal(fresh.pose.rotation, first.pose.rotation) and fresh.pose.facing == first.pose.facing
    assert (fresh.weights != first.weights).nnz == 0
    assert all(np.array_equal(fresh.feature_points[n], p) for n, p in first.feature_points.items())


def test_the_shape_laplacian_is_computed_once_per_image_and_read_only():
    image = reference_depth(load_reference("human"), 96, "face")
    a = shape_image(image)
    assert shape_image(image) is a and not a.flags.writeable
    assert shape_image(image, 0.03) is not a
