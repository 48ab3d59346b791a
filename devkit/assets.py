"""Small face assets on disk for the batch, ingest and publish tests and the batch benchmark:
seeded procedural heads written as mesh files, in a folder layout."""

from __future__ import annotations

from pathlib import Path

import trimesh

from devkit.procedural import procedural_head

#: A small studio-like layout: (relative path, kind, seed).
LAYOUT = (
    ("crowd/anna.obj", "human", 1),
    ("crowd/extras/ben.ply", "cartoon", 2),
    ("carl.obj", "human", 3),
)


def write_head(path: str | Path, kind: str = "human", seed: int = 0, subdivisions: int = 4) -> Path:
    """A seeded procedural head written to ``path`` (the suffix picks the format)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    mesh, _ = procedural_head(seed, kind, subdivisions=subdivisions)
    trimesh.Trimesh(mesh.vertices, mesh.triangles, process=False).export(path)
    return path


def write_heads(folder: str | Path, layout=LAYOUT, subdivisions: int = 4) -> list[Path]:
    """Write every head of ``layout`` under ``folder``; returns their paths in order."""
    return [write_head(Path(folder) / rel, kind, seed, subdivisions) for rel, kind, seed in layout]


def write_bad(path: str | Path) -> Path:
    """A file with a mesh suffix that is not a mesh (a triangle refers to missing vertices)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("v 1 2\nf 1 2 9\n")
    return path


def command_env(extra_path=()) -> dict:
    """The environment for running ``python -m facerig`` on the very package the tests import."""
    import os

    import facerig

    path = [*map(str, extra_path), str(Path(facerig.__file__).resolve().parent.parent)]
    return {**os.environ, "PYTHONPATH": os.pathsep.join(path)}
