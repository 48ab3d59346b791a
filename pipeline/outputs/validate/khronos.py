"""The Khronos glTF-Validator: finding Node and the npm package ``gltf-validator``, and running
it on files (through ``validate.mjs``, a script shipped with facerig).

facerig does not ship the validator itself: it runs only under Node, whoever has Node has npm,
and ``npm install -g gltf-validator`` is one command, while a bundled copy would be a second
copy of 0.4 MB of compiled third-party code beside the version that ``tools/js/package-lock.json``
pins for development, to keep in step by hand. It is looked for where users and
developers have it (:func:`node_modules_candidates`), and a file that it could not check says
so (:data:`NOT_CHECKED`).
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
from pathlib import Path

#: What a glTF report says, prominently, when the Khronos glTF-Validator could not run.
NOT_CHECKED = "NOT checked by the Khronos glTF-Validator"
#: How to get it, as the skip reason says.
INSTALL_HINT = (
    "install it with `npm install -g gltf-validator`, or set FACERIG_NODE_MODULES to the node_modules holding it"
)
#: The npm package.
PACKAGE = "gltf-validator"


def node_modules_candidates(explicit=None):
    """Where the npm folder holding ``gltf-validator`` is looked for, in order, as
    ``(what, folder)`` pairs (a generator: the global npm folder is asked for last, and only
    when the others did not have it).

    1. ``explicit`` (the ``node_modules`` argument of the API);
    2. ``$FACERIG_NODE_MODULES``;
    3. every folder of ``$NODE_PATH`` (where Node itself resolves global modules);
    4. ``.tools/node/node_modules`` of the source checkout this package runs from (an editable
       install; ``.ci/clients.sh`` fills it with the version ``tools/js`` pins), then of the
       working directory;
    5. the global npm folder (``npm root -g``: where ``npm install -g gltf-validator`` puts it).
    """
    if explicit:
        yield "node_modules argument", Path(explicit)
    env = os.environ.get("FACERIG_NODE_MODULES")
    if env:
        yield "$FACERIG_NODE_MODULES", Path(env)
    for part in os.environ.get("NODE_PATH", "").split(os.pathsep):
        if part:
            yield "$NODE_PATH", Path(part)
    checkout = Path(__file__).resolve().parents[3]  # <checkout>/pipeline/outputs/validate/khronos.py
    if (checkout / "pyproject.toml").is_file() and (checkout / "pipeline").is_dir():
        yield "the source checkout's .tools", checkout / ".tools" / "node" / "node_modules"
    yield "the working directory's .tools", Path.cwd() / ".tools" / "node" / "node_modules"
    root = _npm_global_root()
    if root is not None:
        yield "npm root -g", root


def node_modules_dir(explicit=None) -> Path | None:
    """The first folder of :func:`node_modules_candidates` that holds ``gltf-validator`` (None
    when none does)."""
    for _, folder in node_modules_candidates(explicit):
        if (folder / PACKAGE).is_dir():
            return folder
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


def missing_reason(node_modules=None) -> str | None:
    """Why the validator cannot run here (None when it can): Node or the npm package missing,
    with where it was looked for and how to install it."""
    if shutil.which("node") is None:
        return "node is not on PATH (install Node.js, then `npm install -g gltf-validator`)"
    if node_modules_dir(node_modules) is None:
        looked = [f"{what}: {folder}" for what, folder in node_modules_candidates(node_modules)]
        if shutil.which("npm") is None:
            looked.append("npm root -g: npm is not on PATH")
        looked = "; ".join(looked)
        return f"npm package {PACKAGE} not found (looked in {looked}); {INSTALL_HINT}"
    return None


def run_gltf_validator(paths, node_modules=None) -> list[dict]:
    """The Khronos glTF-Validator's JSON report of each file (Node and the npm package needed).

    Raises
    ------
    FileNotFoundError
        When Node or the ``gltf-validator`` package is missing (the message says why and how
        to install it).
    """
    reason = missing_reason(node_modules)
    if reason is not None:
        raise FileNotFoundError(reason)
    node, nm = shutil.which("node"), node_modules_dir(node_modules)
    script = js_script("validate.mjs")
    proc = subprocess.run([node, str(script), str(nm), *map(str, paths)], capture_output=True, text=True, timeout=300)
    try:
        reports = json.loads(proc.stdout)
    except json.JSONDecodeError:
        raise RuntimeError(f"gltf-validator failed: {proc.stderr.strip()[-500:]}") from None
    return reports
