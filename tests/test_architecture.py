"""The package's shape: one import name, a cheap import, data flowing one way between steps."""

from __future__ import annotations

import ast
import subprocess
import sys
import tomllib
import zipfile
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]

#: Layers in data-flow order: a module may import from its own layer and the ones above it in
#: this list, never from a later one (imports under ``if TYPE_CHECKING:`` are annotations only).
LAYERS = (
    ("facerig._version", "facerig.errors", "facerig.interrupts", "facerig.conventions", "facerig.hookspecs"),
    ("facerig.io",),
    ("facerig.pluginmanager",),
    ("facerig.mesh",),
    ("facerig.io.scene",),
    ("facerig.method", "facerig.method.load"),
    ("facerig.method.orient",),
    ("facerig.method.depth",),
    ("facerig.method.descriptors",),
    ("facerig.method.watershed",),
    ("facerig.method.register",),
    ("facerig.method.facecheck",),
    ("facerig.method.pose",),
    ("facerig.method.convention",),
    ("facerig.method.locate",),
    ("facerig.method.transfer",),
    ("facerig.method.proxy",),
    ("facerig.method.refine",),
    ("facerig.method.rig_transfer",),
    ("facerig.method.correspond",),
    ("facerig.method.rules",),
    ("facerig.confidence",),
    ("facerig.method.symmetry",),
    ("facerig.method.shapes",),
    ("facerig.method.shape_transfer",),
    ("facerig.skinning",),
    ("facerig.method.weight_transfer",),
    ("facerig.capture",),
    ("facerig.references",),
    ("facerig.method.hypotheses",),
    ("facerig.options", "facerig.result", "facerig.report"),
    ("facerig.method.headpose", "facerig.method.framing", "facerig.quality"),
    ("facerig.rig",),
    ("facerig.outputs",),
    ("facerig.plugins",),
    ("facerig.ingest", "facerig.animate"),
    ("facerig.batch", "facerig.pyblish"),
    ("facerig.cli", "facerig.__main__"),
)

HEAVY = ("numpy", "scipy", "trimesh", "pxr", "skimage", "pygltflib", "PIL", "jsonschema")


def module_name(path: Path) -> str:
    rel = path.relative_to(REPO).with_suffix("")
    parts = list(rel.parts)
    parts = ["facerig", *parts[1:]] if parts[0] == "pipeline" else ["facerig", "plugins", *parts[1:]]
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def layer_of(name: str) -> int | None:
    if name == "facerig.__version__":
        name = "facerig._version"
    best = None
    for i, prefixes in enumerate(LAYERS):
        for prefix in prefixes:
            if (name == prefix or name.startswith(prefix + ".")) and (best is None or len(prefix) > best[1]):
                best = (i, len(prefix))
    return None if best is None else best[0]


def imported_names(tree: ast.Module):
    """``(line, module)`` of every facerig import, outside ``if TYPE_CHECKING:`` blocks."""
    skip = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test):
            skip.update(id(n) for n in ast.walk(node))
    for node in ast.walk(tree):
        if id(node) in skip:
            continue
        if isinstance(node, ast.ImportFrom) and (node.module or "").startswith("facerig"):
            if node.module == "facerig":
                yield from ((node.lineno, f"facerig.{a.name}") for a in node.names)
            else:
                yield node.lineno, node.module
        elif isinstance(node, ast.Import):
            yield from ((node.lineno, a.name) for a in node.names if a.name.startswith("facerig"))


def library_files():
    return sorted([*(REPO / "pipeline").rglob("*.py"), *(REPO / "plugins").rglob("*.py")])


def test_no_step_imports_a_later_one():
    wrong = []
    for path in library_files():
        name = module_name(path)
        if name == "facerig":  # the lazy public table names everything
            continue
        own = layer_of(name)
        assert own is not None, f"{name} is in no layer of LAYERS: add it where it belongs"
        for line, target in imported_names(ast.parse(path.read_text())):
            other = layer_of(target)
            if other is not None and other > own:
                wrong.append(f"{path.relative_to(REPO)}:{line} {name} imports the later {target}")
    assert not wrong, "\n".join(wrong)


def test_import_facerig_loads_no_heavy_library():
    code = "import sys, facerig; print(sorted({m.split('.')[0] for m in sys.modules}))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    loaded = set(ast.literal_eval(out.strip()))
    assert not loaded & set(HEAVY), f"import facerig loaded {sorted(loaded & set(HEAVY))}"


def test_nothing_imports_the_source_folders_by_their_own_names():
    # pipeline/ and plugins/ are importable from the checkout only by accident (pytest puts the
    # repository root on sys.path for devkit/); users only ever have `facerig`
    wrong = []
    for folder in ("tests", "devkit", "benchmarks", "scripts", "pipeline", "plugins", "tools"):
        for path in (REPO / folder).rglob("*.py"):
            for node in ast.walk(ast.parse(path.read_text())):
                names = (
                    [a.name for a in node.names]
                    if isinstance(node, ast.Import)
                    else [node.module or ""]
                    if isinstance(node, ast.ImportFrom) and not node.level
                    else []
                )
                wrong += [
                    f"{path.relative_to(REPO)}:{node.lineno} {n}"
                    for n in names
                    if n.split(".")[0] in ("pipeline", "plugins")
                ]
    assert not wrong, "\n".join(wrong)


def test_every_subpackage_is_listed_for_the_wheel():
    listed = set(tomllib.loads((REPO / "pyproject.toml").read_text())["tool"]["setuptools"]["packages"])
    found = {module_name(p) for p in library_files() if p.name == "__init__.py"}
    assert found <= listed, f"missing from [tool.setuptools] packages: {sorted(found - listed)}"


@pytest.mark.slow
def test_the_wheel_installs_one_package(tmp_path):
    subprocess.run(
        [
            sys.executable,
            "-m",
            "pip",
            "wheel",
            "--quiet",
            "--no-deps",
            "-w",
            str(tmp_path),
            str(REPO),
        ],
        check=True,
        capture_output=True,
    )
    (wheel,) = tmp_path.glob("facerig-*.whl")
    names = zipfile.ZipFile(wheel).namelist()
    tops = {n.split("/")[0] for n in names}
    dist_info = {t for t in tops if t.endswith(".dist-info")}
    assert tops - dist_info == {"facerig"}, sorted(tops)
    (info,) = dist_info
    assert zipfile.ZipFile(wheel).read(f"{info}/top_level.txt").decode().split() == ["facerig"]
    assert f"{info}/licenses/LICENSE" in names
    for data in ("facerig/_data/references/human/rig.npz", "facerig/_data/schemas/rig-report.schema.json"):
        assert data in names
    assert not [n for n in names if n.startswith("facerig/") and ("devkit" in n or "/tests/" in n)]
