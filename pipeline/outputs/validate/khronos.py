"""The Khronos glTF-Validator: finding Node and the npm package ``gltf-validator``, and running
it on files (through ``validate.mjs``, a script shipped with facerig)."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
from pathlib import Path


def node_modules_dir(explicit=None) -> Path | None:
    """The npm folder holding ``gltf-validator`` (None when it is not installed).

    Looked for, in order: ``explicit``; ``$FACERIG_NODE_MODULES``; ``.tools/node/node_modules``
    of the working directory (a development checkout, see ``.ci/clients.sh``); the global npm
    folder (``npm root -g``, where ``npm install -g gltf-validator`` puts it).
    """
    for cand in (
        explicit,
        os.environ.get("FACERIG_NODE_MODULES"),
        Path.cwd() / ".tools" / "node" / "node_modules",
        _npm_global_root(),
    ):
        if cand and (Path(cand) / "gltf-validator").is_dir():
            return Path(cand)
    return None


def _npm_global_root() -> Path | None:
    npm = shutil.which("npm")
    if npm is None:
        return None
    try:
        proc = subprocess.run([npm, "root", "-g"], capture_output=True, text=True, timeout=30)
    except (OSError, subprocess.SubprocessError):
        return None
    root = proc.stdout.strip()
    return Path(root) if proc.returncode == 0 and root else None


def js_script(name: str) -> Path:
    """A Node script shipped with facerig (package data; ``tools/js`` in the source tree)."""
    from facerig.io.resources import data_dir

    script = data_dir("js") / name
    if not script.is_file():
        raise FileNotFoundError(f"facerig's Node script {name} is missing from this installation")
    return script


def run_gltf_validator(paths, node_modules=None) -> list[dict]:
    """The Khronos glTF-Validator's JSON report of each file (Node and the npm package needed).

    Raises
    ------
    FileNotFoundError
        When Node or the ``gltf-validator`` package is missing.
    """
    node = shutil.which("node")
    nm = node_modules_dir(node_modules)
    if node is None:
        raise FileNotFoundError("node is not on PATH")
    if nm is None:
        raise FileNotFoundError(
            "npm package gltf-validator not installed (run .ci/clients.sh or set FACERIG_NODE_MODULES)"
        )
    script = js_script("validate.mjs")
    proc = subprocess.run([node, str(script), str(nm), *map(str, paths)], capture_output=True, text=True, timeout=300)
    try:
        reports = json.loads(proc.stdout)
    except json.JSONDecodeError:
        raise RuntimeError(f"gltf-validator failed: {proc.stderr.strip()[-500:]}") from None
    return reports
