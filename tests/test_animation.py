import json

import numpy as np
import pytest

from devkit.rigs import make_rig
from facerig.errors import InputError
from facerig.io.schemas import schema_errors
from facerig.skinning.animation import animation_document, load_animation, save_animation
from facerig.skinning.skeleton import JointAnimation, random_pose


def test_round_trip_through_the_schema(tmp_path):
    rig = make_rig(subdivisions=1)
    rng = np.random.default_rng(0)
    poses = np.stack([random_pose(rig, rng) for _ in range(3)])
    anim = JointAnimation.from_matrices(rig.joint_names, [0.0, 0.04, 0.08], poses)
    path = save_animation(anim, tmp_path / "anim.json", name="test")
    assert schema_errors(json.loads(path.read_text()), "animation") == []
    back = load_animation(path)
    assert back.joint_names == anim.joint_names
    np.testing.assert_allclose(back.local_matrices(), anim.local_matrices(), atol=1e-8)
    assert save_animation(anim, tmp_path / "again.json", name="test").read_bytes() == path.read_bytes()


def test_translation_only_tracks_omit_rotations():
    rig = make_rig(subdivisions=1)
    anim = JointAnimation.from_offsets(rig, [0, 1], {"chin": [[0, 0, 0], [0, -1, 0]]})
    doc = animation_document(anim)
    assert "rotations" not in doc and "scales" not in doc


@pytest.mark.parametrize(
    "doc, message",
    [
        ({"format_version": 1, "joints": ["a"], "times": [0], "translations": [[[0, 0]]]}, "animation.schema.json"),
        ({"format_version": 1, "joints": ["a"], "times": [0, 1], "translations": [[[0, 0, 0]]]}, "2 frames"),
        (
            {"format_version": 1, "joints": ["a"], "times": [1, 0], "translations": [[[0, 0, 0]], [[0, 0, 0]]]},
            "increasing",
        ),
        (
            {
                "format_version": 1,
                "joints": ["a"],
                "times": [0],
                "translations": [[[0, 0, 0]]],
                "rotations": [[[0, 0, 0, 0]]],
            },
            "zero quaternion",
        ),
    ],
)
def test_malformed_tracks_are_input_errors(tmp_path, doc, message):
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(doc))
    with pytest.raises(InputError, match=message):
        load_animation(path)
