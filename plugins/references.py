"""Built-in reference rigs: the packages under ``references/`` (``cartoon``, ``human``)."""

from __future__ import annotations

from pathlib import Path

from facerig.hookspecs import hookimpl
from facerig.io.resources import data_dir

#: :data:`facerig.references.package.MANIFEST` (not imported: the registry loads this module
#: whenever it is built, and the package module loads numpy, scipy and trimesh).
MANIFEST = "reference.json"


@hookimpl
def facerig_references() -> list[Path]:
    root = data_dir("references")
    return sorted(p for p in root.iterdir() if (p / MANIFEST).is_file())
