"""Fixtures shared by several test modules."""

import os
import tempfile
from pathlib import Path

import pytest

from devkit.clients import ict_model_file
from devkit.datasets import ict_model
from devkit.procedural import procedural_reference

REPO = Path(__file__).resolve().parents[1]

# the Node packages .ci/clients.sh installs into the checkout, unless the caller chose others
_NODE_MODULES = REPO / ".tools" / "node" / "node_modules"
if "FACERIG_NODE_MODULES" not in os.environ and _NODE_MODULES.is_dir():
    os.environ["FACERIG_NODE_MODULES"] = str(_NODE_MODULES)


# the reference cache (facerig.references.cache) in a folder of this run's own, never the user's:
# the suite starts cold wherever it runs, and its rigs (in-process and subprocesses) share it
if "FACERIG_CACHE_DIR" not in os.environ:
    os.environ["FACERIG_CACHE_DIR"] = tempfile.mkdtemp(prefix="facerig-test-cache-")


def pytest_xdist_auto_num_workers(config):
    """``-n auto`` (the suite's default): one test process per core this run may use, at most 8
    (each takes up to about 0.8 GB). pytest-xdist would count psutil's physical cores, which a
    two-vCPU machine can report as one; ``PYTEST_XDIST_AUTO_NUM_WORKERS`` still overrides."""
    if os.environ.get("PYTEST_XDIST_AUTO_NUM_WORKERS"):
        return None  # pytest-xdist's own rule reads it
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1
    return max(1, min(8, cores))


@pytest.fixture(scope="module")
def ref_dir(tmp_path_factory):
    """A small procedural human reference saved as a package (the command-line tests' own)."""
    from facerig.references.package import save_reference

    d = tmp_path_factory.mktemp("ref") / "proc"
    save_reference(procedural_reference(None, "human", subdivisions=4, name="proc"), d)
    return d


@pytest.fixture(scope="session")
def model():
    """The ICT Face Model arrays (../shared beside the checkout, or $FACERIG_SHARED)."""
    return ict_model(ict_model_file())


@pytest.fixture(scope="session")
def real_rig():
    """A ``rig_face`` result of a multi-part face, for the exporter and client tests: a MakeHuman
    head of another identity than the built-in human reference (re-meshed skin and eyeballs, two
    parts, decimetres), rigged from that reference. Its sparse authored weights leave unused
    influence slots, which the synthetic test rigs never do."""
    from devkit.helpers import anny_wheel
    from devkit.makehuman import synthetic_head
    from facerig import load_reference, rig_face

    mesh, _ = synthetic_head(anny_wheel(), 1, "human")
    return rig_face(mesh, load_reference("human"), resolution=256)
