"""What a test needs from outside the repository, found or else skipped -- or, in CI, failed.

Every test that needs a dataset (the ICT Face Model, the real meshes of ``../shared``), the
anny wheel or an outside client (Node and its npm packages, Blender's bpy) asks for it here.
Locally a missing one skips the test with the reason (``pytest -rs`` lists them); in CI
(``CI=true``, which ``.ci/run`` exports) it fails the test with the same reason, because CI
installs everything and a skip there would hide a test that never ran.
"""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import pytest

from facerig.outputs.validate import node_modules_dir

REPO = Path(__file__).resolve().parents[1]


def in_ci() -> bool:
    """True when ``$CI`` says so (``true``, ``1`` or ``yes``, in any case)."""
    return os.environ.get("CI", "").strip().lower() in ("true", "1", "yes")


def require(ok: bool, reason: str) -> None:
    """Skip the calling test with ``reason`` unless ``ok``; in CI, fail it instead."""
    if ok:
        return
    if in_ci():
        pytest.fail(f"{reason} -- CI installs everything the suite uses, so this is a failure (CI=true)", pytrace=False)
    pytest.skip(reason)


def shared_file(*parts: str) -> Path:
    """A file of the shared data folder (``../shared`` beside the clone, or ``$FACERIG_SHARED``)."""
    from devkit.datasets import shared_dir

    path = shared_dir(__file__).joinpath(*parts)
    require(path.is_file(), f"{path} not found (the shared data sits beside the clone, or set FACERIG_SHARED)")
    return path


def ict_model_file() -> Path:
    """The ICT Face Model npz of the shared data."""
    from devkit.datasets import ICT_FILE

    return shared_file("data", "ict-facekit", ICT_FILE)


def anny_wheel_path() -> Path:
    """The anny 0.6.2 wheel (``$FACERIG_ANNY_WHEEL``, else ``.cache/anny/`` of this clone or of
    the working directory: :func:`devkit.makehuman.default_wheel_path`)."""
    from devkit import makehuman

    path = makehuman.default_wheel_path()
    require(path is not None, "anny 0.6.2 wheel not in .cache/anny/ (run `bash .ci/anny.sh` or set FACERIG_ANNY_WHEEL)")
    return Path(path)


def node_modules() -> Path:
    """The npm folder with gltf-validator and three."""
    nm = node_modules_dir()
    require(shutil.which("node") is not None, "node is not on PATH")
    require(
        nm is not None and (nm / "three").is_dir(), "npm packages gltf-validator/three not installed (.ci/clients.sh)"
    )
    return nm


def bpy_python() -> str:
    """The Python interpreter that has Blender's bpy module."""
    cand = os.environ.get("FACERIG_BPY_PYTHON") or str(REPO / ".tools" / "bpy-venv" / "bin" / "python")
    require(Path(cand).is_file(), f"no Python with bpy at {cand} (.ci/clients.sh, or set FACERIG_BPY_PYTHON)")
    return cand
