"""Import an animated GLB into Blender (the ``bpy`` module) and report its shape keys over time.

Run with the Python that has ``bpy``::

    python tools/blender_animation.py FILE.glb SPEC.json OUT.json

``SPEC.json``: ``{"times": [seconds, ...]}``. ``OUT.json`` receives the shape key names of the
skinned mesh, the actions Blender made (name and the data blocks they animate), the scene's frame
rate and, for each time, every shape key's evaluated value and the world matrix of each pose
bone.
"""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path

import bpy


def main(argv):
    path, spec_path, out_path = argv
    spec = json.loads(Path(spec_path).read_text())
    bpy.ops.wm.read_factory_settings(use_empty=True)
    result = bpy.ops.import_scene.gltf(filepath=path)
    if "FINISHED" not in result:
        raise SystemExit(f"import of {path} failed: {result}")
    scene = bpy.context.scene
    meshes = [o for o in scene.objects if o.type == "MESH" and o.data.shape_keys]
    arms = [o for o in scene.objects if o.type == "ARMATURE"]
    if not meshes or len(arms) != 1:
        raise SystemExit(f"expected a mesh with shape keys and one armature, found {len(meshes)} and {len(arms)}")
    mesh, arm = meshes[0], arms[0]
    keys = mesh.data.shape_keys
    names = [k.name for k in keys.key_blocks[1:]]  # [0] is the basis
    fps = scene.render.fps / scene.render.fps_base
    actions = {}
    for owner, label in ((keys, "shape_keys"), (arm, "armature")):
        ad = owner.animation_data
        actions[label] = ad.action.name if ad and ad.action else None
    frames = []
    for t in spec["times"]:
        frame = t * fps
        whole = math.floor(frame + 1e-6)
        scene.frame_set(int(whole), subframe=max(frame - whole, 0.0))
        bpy.context.view_layer.update()
        frames.append(
            {
                "time": t,
                "values": {k.name: k.value for k in keys.key_blocks[1:]},
                "bones": {b.name: [list(r) for r in (arm.matrix_world @ b.matrix)] for b in arm.pose.bones},
            }
        )
    Path(out_path).write_text(
        json.dumps(
            {
                "blender": bpy.app.version_string,
                "shape_keys": names,
                "actions": actions,
                "fps": fps,
                "frame_range": [scene.frame_start, scene.frame_end],
                "frames": frames,
            }
        )
    )


if __name__ == "__main__":
    main(sys.argv[sys.argv.index("--") + 1 :] if "--" in sys.argv else sys.argv[1:])
