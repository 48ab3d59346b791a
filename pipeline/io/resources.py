"""Where the data that ships with facerig lives.

In an installed wheel the source tree's ``schemas/``, ``references/``, ``samples/`` and
``tools/js/`` folders are packaged as ``facerig/_data/schemas``, ``references``, ``samples`` and
``js`` (``pyproject.toml``, package-dir); an editable install reads them in place.
"""

from __future__ import annotations

from pathlib import Path

_PKG = Path(__file__).resolve().parents[1]


#: Where a data folder lies in the source tree, when not under its own name.
_SOURCE_FOLDERS = {"js": "tools/js"}


def data_dir(name: str) -> Path:
    """The directory of shipped data ``name``: ``"schemas"``, ``"references"``, ``"samples"`` or
    ``"js"``."""
    installed = _PKG / "_data" / name
    if installed.is_dir():
        return installed
    source = _PKG.parent / _SOURCE_FOLDERS.get(name, name)
    if source.is_dir():
        return source
    raise FileNotFoundError(f"facerig data folder '{name}' is missing from this installation")
