"""RigOptions: frozen, checked when made, the report's options; how rig_face takes them."""

import dataclasses
import json

import numpy as np
import pytest

from devkit.procedural import procedural_head, procedural_reference
from facerig import RigOptions, rig_face
from facerig.errors import InputError
from facerig.method.descriptors import DEFAULT_SEQUENCE, Step
from facerig.method.register import RegisterOptions

#: The report's options keys before RigOptions existed (kept, with the same meaning).
REPORT_KEYS = {
    "resolution",
    "facing",
    "up",
    "framing",
    "sequence",
    "max_influences",
    "projection",
    "weight_method",
    "rbf_smoothing",
    "fp_transfer",
    "pinned",
}


@pytest.fixture(scope="module")
def reference():
    return procedural_reference(None, "human", subdivisions=4)


@pytest.fixture(scope="module")
def target():
    return procedural_head(3, "human", subdivisions=3)[0]


def test_defaults_are_the_method_defaults():
    o = RigOptions()
    assert (o.resolution, o.framing, o.max_influences, o.projection) == (512, "face", 8, "closest")
    assert (o.weight_method, o.rbf_smoothing, o.fp_transfer) == ("barycentric", 0.3, "rbf3d")
    assert o.sequence == DEFAULT_SEQUENCE and o.facing == o.up == "auto" and dict(o.pin) == {}
    assert o.register_options == RegisterOptions()


def test_options_are_frozen_and_replace_checks_again():
    o = RigOptions()
    with pytest.raises(dataclasses.FrozenInstanceError):
        o.resolution = 256
    assert dataclasses.replace(o, resolution=256).resolution == 256
    with pytest.raises(InputError, match="resolution must be at least 32"):
        dataclasses.replace(o, resolution=16)
    pinned = RigOptions(pin={"chin": [0, 1, 2]})
    with pytest.raises(TypeError):
        pinned.pin["chin"] = (0.0, 0.0, 0.0)
    assert hash(pinned) == hash(RigOptions(pin={"chin": (0.0, 1.0, 2.0)}))


def test_a_sequence_is_steps_however_it_is_given():
    steps = (Step("gaussian", 0.1), Step("laplacian_gaussian", 0.03))
    assert RigOptions(sequence="gaussian:0.1,laplacian_gaussian:0.03").sequence == steps
    assert RigOptions(sequence=[("gaussian", 0.1), ("laplacian_gaussian", 0.03)]).sequence == steps
    assert RigOptions(sequence=steps).register_options.sequence == steps


@pytest.mark.parametrize(
    "field, value, message",
    [
        ("resolution", 16, "resolution must be at least 32"),
        ("resolution", 256.5, "resolution must be a whole number"),
        ("max_influences", 0, "max_influences must be at least 1"),
        ("facing", "+w", "bad facing axis"),
        ("up", "sideways", "bad up axis"),
        ("framing", "chin", "unknown framing 'chin'"),
        ("projection", "cylindrical", "unknown projection"),
        ("fp_transfer", "rbf4d", "unknown fp_transfer"),
        ("weight_method", "magic", r"unknown weight method 'magic' \(known: .*barycentric"),
        ("sequence", "gaussian:0.1,blur:0.2", r"unknown descriptor 'blur' \(known: .*gaussian"),
        ("sequence", "gaussian:-0.1", "must be a positive number"),
        ("sequence", "", "empty descriptor sequence"),
        ("rbf_smoothing", float("nan"), "rbf_smoothing must be a finite number"),
        ("max_shift", -1.0, "max_shift must be a finite number, zero or more"),
        ("pin", {"chin": [0.0, 1.0]}, "pinned feature point 'chin' must be three finite numbers"),
        ("pin", {"chin": [0.0, np.inf, 1.0]}, "pinned feature point 'chin' must be three finite numbers"),
        ("depth_parts", ["skin", 3], "depth_parts must be part names"),
    ],
)
def test_a_bad_option_is_refused_in_library_terms(field, value, message):
    with pytest.raises(InputError, match=message) as err:
        RigOptions(**{field: value})
    assert "--" not in str(err.value)  # no command-line flag names


def test_facing_and_up_must_be_perpendicular():
    with pytest.raises(InputError, match="perpendicular"):
        RigOptions(facing="+z", up="-z")
    assert RigOptions(facing="-y", up="+z").facing == "-y"


def test_axes_are_held_by_their_canonical_names():
    # the report's axes are schema values: "+z", never "z" or "+Z"
    assert (RigOptions(facing="z", up="Y").facing, RigOptions(facing="z", up="Y").up) == ("+z", "+y")
    assert RigOptions(facing=" -Z").facing == "-z"


def test_one_part_name_is_a_part_not_its_letters():
    assert RigOptions(depth_parts="skin").depth_parts == ("skin",)


def test_as_dict_keeps_the_report_keys_and_is_json():
    o = RigOptions(resolution=256, sequence="gaussian:0.1", pin={"nose_tip": [0, 0, 1], "chin": [0, -1, 0]})
    d = json.loads(json.dumps(o.as_dict()))
    assert REPORT_KEYS <= set(d)
    assert d["sequence"] == ["gaussian(0.1)"] and d["pinned"] == ["chin", "nose_tip"] and d["resolution"] == 256


def test_rig_face_applies_overrides_to_the_options_and_reports_them(reference, target):
    base = RigOptions(resolution=160, max_influences=4)
    sequence = "gaussian:0.1,laplacian_gaussian:0.06,laplacian_gaussian:0.03"
    labels = ["gaussian(0.1)", "laplacian_gaussian(0.06)", "laplacian_gaussian(0.03)"]
    # three steps register too little to pass the face check (facerig.method.facecheck.check_face) or the
    # confidence, which is not what this test is about
    result = rig_face(
        target, reference, base, max_influences=2, sequence=sequence, require_face=False, min_confidence=0.0
    )
    used = result.options
    assert (used.resolution, used.max_influences) == (160, 2)
    assert [s.label for s in used.sequence] == labels
    # the report's facing and up are the target's axes as resolved, here the defaults
    assert (used.facing, used.up) == ("+z", "+y") == (result.facing, result.up)
    assert result.report()["options"] == used.as_dict()
    assert np.diff(result.weights.indptr).max() <= 2
    assert [s.step for s in result.quality.steps] == labels


def test_rig_face_refuses_unknown_options_before_any_work(reference, target):
    with pytest.raises(TypeError, match="unknown options: register_options, resolutoin"):
        rig_face(target, reference, resolutoin=128, register_options=None)
    with pytest.raises(TypeError, match="RigOptions"):
        rig_face(target, reference, {"resolution": 160})


def test_the_result_is_frozen_and_takes_the_candidates_by_replace(reference, target):
    result = rig_face(target, reference, resolution=160, min_confidence=0.0)
    with pytest.raises(dataclasses.FrozenInstanceError):
        result.reference_candidates = ()
    candidates = ({"name": "human", "kind": "human", "distance": 0.1, "similarity": 0.67},)
    chosen = dataclasses.replace(result, reference_candidates=candidates)
    assert chosen.report()["reference_candidates"] == list(candidates)
    assert result.report()["reference_candidates"] == []
    assert chosen.weights is result.weights
