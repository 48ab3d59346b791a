"""Import a rig into Blender (the ``bpy`` module) and write it back with Blender's own glTF exporter.

Run with the Python that has ``bpy`` (its own virtual environment)::

    python tools/blender_export.py IN.glb|IN.usd* OUT.glb

The export uses the exporter's defaults, as an artist's "File > Export > glTF 2.0" would: Blender's
own node layout (an armature node, bones with rest orientations, the mesh as its child), +Y up,
at most four influences per vertex.
"""

from __future__ import annotations

import sys
from pathlib import Path

import bpy


def main(argv):
    src, out = argv
    bpy.ops.wm.read_factory_settings(use_empty=True)
    if Path(src).suffix.lower() in (".glb", ".gltf"):
        result = bpy.ops.import_scene.gltf(filepath=src)
    else:
        result = bpy.ops.wm.usd_import(filepath=src)
    if "FINISHED" not in result:
        raise SystemExit(f"import of {src} failed: {result}")
    result = bpy.ops.export_scene.gltf(filepath=out, export_format="GLB")
    if "FINISHED" not in result:
        raise SystemExit(f"export to {out} failed: {result}")


if __name__ == "__main__":
    main(sys.argv[1:])
