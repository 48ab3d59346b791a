"""The reference's depth images and basins kept on disk (facerig.references.cache): a rig from
the cache is the rig computed afresh, a damaged entry is computed again, other parameters or
another reference never read an entry that is not theirs."""

from dataclasses import replace

import numpy as np
import pytest

from devkit.procedural import procedural_head, procedural_reference
from facerig import rig_face
from facerig.references.cache import CACHE_ENV, cache_dir, image_key

RES = 128


@pytest.fixture(scope="module")
def target():
    return procedural_head(8, "human", subdivisions=4)[0]


def rigged(target, monkeypatch, folder):
    """A rig from a new reference object (nothing of it in memory yet) with the cache in ``folder``."""
    monkeypatch.setenv(CACHE_ENV, str(folder))
    reference = procedural_reference(None, "human", subdivisions=4)
    result = rig_face(target, reference, resolution=RES, facing="+z", up="+y", shapes="none")
    return result, reference


def same_rig(a, b):
    assert a.feature_points.keys() == b.feature_points.keys()
    for name in a.feature_points:
        assert np.array_equal(a.feature_points[name], b.feature_points[name])
    assert (a.weights != b.weights).nnz == 0 and np.array_equal(a.joint_positions, b.joint_positions)
    assert np.array_equal(a.landmarks.target_2d, b.landmarks.target_2d)


def test_a_rig_from_the_cache_is_the_rig_computed_afresh(target, monkeypatch, tmp_path):
    fresh, _ = rigged(target, monkeypatch, "off")
    assert cache_dir() is None
    cold, reference = rigged(target, monkeypatch, tmp_path)  # computes and writes
    entry = tmp_path / "reference-images" / image_key(reference, RES, "face")
    assert (entry / "image.npz").is_file() and len(list(entry.glob("basins-*.npz"))) == 8  # one per step
    written = {p: p.stat().st_mtime_ns for p in entry.iterdir()}
    warm, _ = rigged(target, monkeypatch, tmp_path)  # reads
    assert {p: p.stat().st_mtime_ns for p in entry.iterdir()} == written  # read, not written again
    same_rig(fresh, cold)
    same_rig(fresh, warm)


def test_a_damaged_entry_is_computed_again(target, monkeypatch, tmp_path):
    fresh, reference = rigged(target, monkeypatch, tmp_path)
    entry = tmp_path / "reference-images" / image_key(reference, RES, "face")
    (entry / "image.npz").write_bytes(b"not an archive")
    for basins in entry.glob("basins-*.npz"):
        basins.write_bytes(basins.read_bytes()[:100])  # torn
    again, _ = rigged(target, monkeypatch, tmp_path)
    same_rig(fresh, again)
    assert np.load(entry / "image.npz")["depth"].shape == (RES, RES)  # rewritten whole


def test_an_entry_is_named_by_everything_it_depends_on():
    ref = procedural_reference(None, "human", subdivisions=4)
    key = image_key(ref, RES, "face")
    assert image_key(procedural_reference(None, "human", subdivisions=4), RES, "face") == key  # same content
    assert image_key(ref, RES + 32, "face") != key and image_key(ref, RES, "bbox") != key
    assert image_key(procedural_reference(3, "human", subdivisions=4), RES, "face") != key  # another face
    moved = dict(ref.feature_points, nose_tip=ref.feature_points["nose_tip"] + 1e-3)
    assert image_key(replace(ref, feature_points=moved), RES, "face") != key


def test_an_entry_keeps_the_whole_framing(monkeypatch):
    from facerig.references.cache import _image_arrays, _image_from, reference_depth

    monkeypatch.setenv(CACHE_ENV, "off")
    reference = procedural_reference(None, "human", subdivisions=4)
    image = reference_depth(reference, 32, "face")
    stretched = replace(image, framing=replace(image.framing, stretch=1.3, width_from="silhouette"))
    read = _image_from({k: np.asarray(v) for k, v in _image_arrays(stretched).items()}, reference)
    assert read.framing == stretched.framing
