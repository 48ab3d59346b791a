"""The built-in references are rebuilt byte for byte by scripts/build_references.py.

Two builds in one run must agree whatever the versions; the committed bytes are compared only
with the versions that made them (``.ci/constraints.txt``, which CI installs): another scipy or
pymeshlab may change a float32's last bit. With other versions installed the comparison is
skipped with the versions named (and fails in CI, where the pins are installed).
"""

from importlib import metadata
from pathlib import Path

import numpy as np
import pytest

from devkit.clients import require
from devkit.helpers import anny_wheel
from devkit.makehuman import FEATURE_POINT_VERTICES, jaw_outline_vertices, synthetic_head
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
            a = (tmp_path / "a" / name / f).read_bytes()
            assert a == (data_dir("references") / name / f).read_bytes(), f"committed {name}/{f} is out of date"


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
