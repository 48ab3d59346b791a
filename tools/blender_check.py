"""Import a skinned asset into Blender (the ``bpy`` module), pose one bone, report the mesh.

Run with the Python that has ``bpy`` (its own virtual environment)::

    python tools/blender_check.py FILE SPEC.json OUT.json

``FILE`` is a ``.glb``/``.gltf`` (``import_scene.gltf``) or ``.usd*`` (``wm.usd_import``).
``SPEC.json``: ``{"bone": NAME, "motion": 4x4 nested list}`` -- a rigid motion in Blender's world
coordinates applied to the named bone (the bone's posed world matrix becomes
``motion @ rest``); optional ``"shape_keys": {NAME: value}`` set before the pose.
``OUT.json`` receives, for the skinned mesh object: the armature's bone
names, the vertex group names and per-vertex weights, and the evaluated vertex positions in
world coordinates before and after the pose.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import bpy
from mathutils import Matrix


def main(argv):
    path, spec_path, out_path = argv
    spec = json.loads(Path(spec_path).read_text())
    bpy.ops.wm.read_factory_settings(use_empty=True)
    suffix = Path(path).suffix.lower()
    if suffix in (".glb", ".gltf"):
        result = bpy.ops.import_scene.gltf(filepath=path)
    else:
        result = bpy.ops.wm.usd_import(filepath=path)
    if "FINISHED" not in result:
        raise SystemExit(f"import of {path} failed: {result}")
    arms = [o for o in bpy.context.scene.objects if o.type == "ARMATURE"]
    meshes = [o for o in bpy.context.scene.objects if o.type == "MESH"]
    if len(arms) != 1 or not meshes:
        raise SystemExit(f"expected one armature and a mesh, found {len(arms)} armatures, {len(meshes)} meshes")
    arm = arms[0]
    mesh = meshes[0]
    depsgraph = bpy.context.evaluated_depsgraph_get()

    def world_vertices():
        bpy.context.view_layer.update()
        dg = bpy.context.evaluated_depsgraph_get()
        ev = mesh.evaluated_get(dg)
        m = ev.to_mesh()
        mw = mesh.matrix_world
        out = [list(mw @ v.co) for v in m.vertices]
        ev.to_mesh_clear()
        return out

    rest = world_vertices()
    names = [g.name for g in mesh.vertex_groups]
    weights = [[0.0] * len(names) for _ in mesh.data.vertices]
    for v in mesh.data.vertices:
        for g in v.groups:
            weights[v.index][g.group] = g.weight
    pb = arm.pose.bones.get(spec["bone"])
    if pb is None:
        raise SystemExit(f"no bone named {spec['bone']}")
    keys = mesh.data.shape_keys
    key_names = [k.name for k in keys.key_blocks[1:]] if keys else []  # [0] is the basis
    for name, value in spec.get("shape_keys", {}).items():
        if name not in key_names:
            raise SystemExit(f"no shape key named {name} (has {key_names})")
        keys.key_blocks[name].value = value
    motion = Matrix(spec["motion"])
    aw = arm.matrix_world
    pb.matrix = aw.inverted() @ motion @ aw @ pb.bone.matrix_local
    posed = world_vertices()
    modifiers = [(m.type, getattr(m.object, "name", None)) for m in mesh.modifiers]
    Path(out_path).write_text(
        json.dumps(
            {
                "blender": bpy.app.version_string,
                "armature": arm.name,
                "bones": [b.name for b in arm.data.bones],
                "mesh": mesh.name,
                "modifiers": modifiers,
                "shape_keys": key_names,
                "groups": names,
                "weights": weights,
                "rest": rest,
                "posed": posed,
            }
        )
    )
    del depsgraph


if __name__ == "__main__":
    main(sys.argv[1:])
