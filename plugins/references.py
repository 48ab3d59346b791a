"""Built-in reference rigs: the packages under ``references/`` (``human``, ``cartoon``).

Registered through the ``facerig.references`` entry point exactly like a third-party package
that ships its own references would be.
"""

from __future__ import annotations

from facerig.hookspecs import hookimpl
from facerig.io.resources import data_dir
from facerig.references.package import MANIFEST


@hookimpl
def facerig_references():
    root = data_dir("references")
    return sorted(p for p in root.iterdir() if (p / MANIFEST).is_file())
