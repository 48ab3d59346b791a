"""The built-in references are rebuilt byte for byte by scripts/build_references.py.

Two builds in one run must agree whatever the versions; the committed bytes are compared only
with the versions that made them (``.ci/constraints.txt``, which CI installs): another scipy or
pymeshlab may change a float32's last bit. With other versions installed the comparison is
skipped with the versions named (and fails in CI, where the pins are installed). On another
processor the same versions may round a float's last bit differently (:func:`assert_rebuilt`):
the committed arrays are then compared to :data:`ROUND_OFF` units of the last place.
"""

import json
from importlib import metadata
from pathlib import Path

import numpy as np
import pytest

from devkit.clients import require
from devkit.helpers import anny_wheel
from devkit.makehuman import (
    FEATURE_POINT_VERTICES,
    gnathion_vertex,
    jaw_outline_vertices,
    nostril_vertices,
    synthetic_head,
)
from facerig.io.resources import data_dir

CONSTRAINTS = Path(__file__).resolve().parents[1] / ".ci" / "constraints.txt"

pytestmark = pytest.mark.slow


def pinned_versions() -> dict:
    """``{distribution: version}`` of ``.ci/constraints.txt``."""
    pins = {}
    for line in CONSTRAINTS.read_text().splitlines():
        line = line.split("#", 1)[0].strip()
        if line:
            name, _, version = line.partition("==")
            pins[name.strip()] = version.strip()
    return pins


def require_pinned_versions() -> None:
    """Skip (fail in CI) unless the installed versions are the pinned ones."""
    other = []
    for name, version in pinned_versions().items():
        try:
            installed = metadata.version(name)
        except metadata.PackageNotFoundError:
            installed = "not installed"
        if installed != version:
            other.append(f"{name} {installed} (pinned {version})")
    require(not other, "the committed bytes were made with .ci/constraints.txt; installed: " + ", ".join(other))


def test_the_pins_name_every_library_that_shapes_the_bytes():
    assert set(pinned_versions()) >= {"numpy", "scipy", "trimesh", "embreex", "scikit-image", "pymeshlab"}


def test_rebuild_gives_identical_bytes(tmp_path):
    wheel = anny_wheel()
    from scripts import build_references

    build_references.build(wheel.path, tmp_path / "a")
    build_references.build(wheel.path, tmp_path / "b")
    for name in ("human", "cartoon"):
        files = sorted(p.name for p in (tmp_path / "a" / name).iterdir())
        assert files == sorted(p.name for p in (data_dir("references") / name).iterdir())
        for f in files:
            a = (tmp_path / "a" / name / f).read_bytes()
            assert a == (tmp_path / "b" / name / f).read_bytes(), f"{name}/{f} differs between two builds"
    require_pinned_versions()
    for name in ("human", "cartoon"):
        for f in sorted(p.name for p in (tmp_path / "a" / name).iterdir()):
            assert_rebuilt(tmp_path / "a" / name / f, data_dir("references") / name / f)


#: How far apart a rebuilt float may lie from the committed one, in units of the last place
#: (the dtype's epsilon) at the array's largest magnitude: the same pinned libraries on another
#: processor pick other BLAS kernels (OpenBLAS chooses by the CPU), which round the last bits
#: differently (seen between an Intel and an AMD machine: one of the human's 37,648 skin
#: weights 3e-11 apart, 12 of the cartoon's vertices by one ulp). A change of the build moves
#: values by far more.
ROUND_OFF = 4


def _without_digests(value):
    """A parsed JSON value without its ``rig_sha256`` entries (digests of the rig file's bytes)."""
    if isinstance(value, dict):
        return {k: _without_digests(v) for k, v in value.items() if k != "rig_sha256"}
    if isinstance(value, list):
        return [_without_digests(v) for v in value]
    return value


def assert_rebuilt(built: Path, committed: Path) -> None:
    """``built`` is the committed file: the same bytes, or, where another processor rounds
    differently, the same arrays to :data:`ROUND_OFF` units in the last place (integers exactly) and the same JSON but
    for the rig file's digest."""
    a, b = built.read_bytes(), committed.read_bytes()
    if a == b:
        return
    where = f"committed {committed.parent.name}/{committed.name} is out of date"
    if committed.suffix == ".json":
        assert _without_digests(json.loads(a)) == _without_digests(json.loads(b)), where
        return
    assert committed.suffix == ".npz", where
    with np.load(built) as x, np.load(committed) as y:
        assert sorted(x.files) == sorted(y.files), where
        for key in y.files:
            u, v = x[key], y[key]
            assert (u.dtype, u.shape) == (v.dtype, v.shape), f"{where}: {key}"
            if v.dtype.kind != "f":
                assert np.array_equal(u, v), f"{where}: {key}"
            else:
                scale = max(1.0, float(np.abs(v).max(initial=0.0)))
                atol = ROUND_OFF * float(np.finfo(v.dtype).eps) * scale
                assert np.allclose(u, v, rtol=0.0, atol=atol), f"{where}: {key}"


def test_round_off_is_told_from_a_change(tmp_path):
    weights = np.linspace(0.0, 1.0, 40, dtype=np.float32).reshape(10, 4)
    np.savez(tmp_path / "committed.npz", weights=weights)
    np.savez(tmp_path / "rounded.npz", weights=np.nextafter(weights, np.float32(2.0)))
    assert_rebuilt(tmp_path / "rounded.npz", tmp_path / "committed.npz")
    changed = weights.copy()
    changed[3, 1] += 1e-4
    np.savez(tmp_path / "changed.npz", weights=changed)
    with pytest.raises(AssertionError, match="out of date"):
        assert_rebuilt(tmp_path / "changed.npz", tmp_path / "committed.npz")
    (tmp_path / "committed.json").write_text('{"rig_sha256": "ab", "values": [0.1]}')
    (tmp_path / "rounded.json").write_text('{"rig_sha256": "cd", "values": [0.1]}')
    assert_rebuilt(tmp_path / "rounded.json", tmp_path / "committed.json")
    (tmp_path / "changed.json").write_text('{"rig_sha256": "cd", "values": [0.2]}')
    with pytest.raises(AssertionError, match="out of date"):
        assert_rebuilt(tmp_path / "changed.json", tmp_path / "committed.json")


def test_synthetic_heads_carry_no_base_mesh_indices():
    wheel = anny_wheel()
    base = wheel.base_mesh.vertices
    mesh, fp = synthetic_head(wheel, 5, "human")
    mesh2, _ = synthetic_head(wheel, 5, "human")
    np.testing.assert_array_equal(mesh.vertices, mesh2.vertices)  # seeded
    assert mesh.n_vertices != 4706
    assert set(fp) == set(FEATURE_POINT_VERTICES)
    # ground truth lies on the surface, near (not at) the varied base-mesh vertex
    closest, dist, _ = mesh.trimesh.nearest.on_surface(np.array(list(fp.values())))
    assert dist.max() < 1e-6
    assert np.linalg.norm(fp["nose_tip"] - base[FEATURE_POINT_VERTICES["nose_tip"]]) < 0.3


def test_sample_face_rebuilds_identically_and_is_not_a_reference(tmp_path):
    wheel = anny_wheel()
    from scripts import build_sample

    built = build_sample.build(wheel.path, tmp_path / "face.ply").read_bytes()
    assert built == build_sample.build(wheel.path, tmp_path / "again.ply").read_bytes()
    require_pinned_versions()
    assert built == (data_dir("samples") / "face.ply").read_bytes(), "committed samples/face.ply is out of date"
    # another identity on another topology than the human reference it is rigged from
    from facerig.method.load import load_mesh
    from facerig.references.package import read_reference_package

    sample = load_mesh(data_dir("samples") / "face.ply")
    human = read_reference_package(data_dir("references") / "human")
    assert sample.n_vertices != human.mesh.n_vertices


def test_jaw_points_are_the_outline_vertices_of_the_rule():
    # the authored jaw vertices are what the geometric rule finds on the base mesh
    found = jaw_outline_vertices(anny_wheel().base_mesh)
    assert found == {n: FEATURE_POINT_VERTICES[n] for n in ("jaw_r", "jaw_l")}


def test_chin_is_the_gnathion_vertex_of_the_rule():
    # the authored chin vertex is what the geometric rule finds on the base mesh
    assert gnathion_vertex(anny_wheel().base_mesh) == FEATURE_POINT_VERTICES["chin"]


def test_nostrils_are_the_crease_vertices_of_the_rule():
    # the authored nostril vertices are what the geometric rule finds on the base mesh
    found = nostril_vertices(anny_wheel().base_mesh)
    assert found == {n: FEATURE_POINT_VERTICES[n] for n in ("nostril_r", "nostril_l")}
