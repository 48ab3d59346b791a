"""Finding the external clients the exporter tests run (Node packages, Blender's bpy).

Outside CI a missing client skips the test with the reason; in CI (``CI=true``) it fails.
"""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import pytest

from facerig.outputs.validate import node_modules_dir

REPO = Path(__file__).resolve().parents[1]
IN_CI = os.environ.get("CI", "").lower() == "true"


def require(ok: bool, reason: str) -> None:
    if ok:
        return
    if IN_CI:
        pytest.fail(f"{reason} (CI must run every client: see .ci/clients.sh)")
    pytest.skip(reason)


def node_modules() -> Path:
    """The npm folder with gltf-validator and three (skips/fails when missing)."""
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


def require_module(name: str, install: str) -> None:
    """Skip (fail in CI) unless the Python module ``name`` is importable; ``install`` says how."""
    import importlib.util

    require(importlib.util.find_spec(name) is not None, f"Python module {name} is not installed ({install})")
