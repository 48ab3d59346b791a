"""Step 8 — export: write a rig through the exporter plugins, chosen by file suffix."""

from __future__ import annotations

from pathlib import Path

from .errors import InputError
from .registry import get_registry


def known_suffixes() -> dict:
    """``{suffix: exporter}`` of every registered exporter."""
    out = {}
    for e in get_registry().exporters():
        for s in e.suffixes:
            out.setdefault(s.lower(), e)
    return out


def export_rig(result, path, **options) -> Path:
    """Write ``result`` to ``path`` with the exporter registered for its suffix."""
    path = Path(path)
    table = known_suffixes()
    exporter = table.get(path.suffix.lower())
    if exporter is None:
        known = ", ".join(sorted(table)) or "none installed"
        raise InputError(f"no exporter for '{path.suffix}' (known: {known})", path)
    exporter.write(result, path, **options)
    return path
