"""The registration's pictures for the review page: both faces' depth images and, for every
step of the descriptor sequence, both watershed segmentations.

They are made again from what the rig report records (resolution, framing, the framing
hypothesis chosen for the target, the descriptor sequence), the target mesh and the reference,
through the very functions the registration used (:func:`facerig.method.depth.render_depth`,
:func:`facerig.method.register.segmented`), and drawn by :mod:`facerig.outputs.preview`. Nothing
of the rig itself is recomputed or changed.
"""

from __future__ import annotations

import base64
import io
import logging
import re

import numpy as np

log = logging.getLogger(__name__)

_LABEL = re.compile(r"^\s*([A-Za-z_][\w.-]*)\(([^)]*)\)\s*$")


def _steps(labels):
    from facerig.method.descriptors import Step

    out = []
    for label in labels:
        m = _LABEL.match(str(label))
        if m is None:
            raise ValueError(f"descriptor step {label!r} is not of the form name(radius)")
        out.append(Step(m.group(1), float(m.group(2))))
    return tuple(out)


def target_framing(mesh_c, report: dict, resolution: int):
    """The framing the registration used for the target, from the report's chosen hypothesis."""
    from facerig.method.depth import Framing, bbox_framing

    framing = report.get("quality", {}).get("framing", {})
    if framing.get("target") == "bbox" or report.get("options", {}).get("framing") == "bbox":
        return bbox_framing(mesh_c, resolution)
    chosen = [h for h in framing.get("target_hypotheses") or [] if h.get("chosen")]
    if not chosen:
        return None
    h = chosen[0]
    z_top = mesh_c.bounds[1][2] + 0.05 * mesh_c.diagonal  # as facerig.method.depth frames a face
    return Framing(tuple(float(x) for x in h["center"]), float(h["half_size"]), float(z_top), int(resolution))


def _png(picture) -> str:
    buf = io.BytesIO()
    picture.save(buf, format="PNG")
    return "data:image/png;base64," + base64.b64encode(buf.getvalue()).decode("ascii")


def registration_pictures(mesh, report: dict, reference=None, size: int = 256) -> list[dict]:
    """Pictures of the registration of ``mesh`` (target coordinates) as ``report`` records it.

    Parameters
    ----------
    mesh : FaceMesh
        The target, in the coordinates and units the rig was made in.
    report : dict
        The rig report (``options``, ``target``, ``quality.framing``).
    reference : Reference, optional
        The reference; without it only the target's pictures are made.
    size : int
        Width of each picture in pixels.

    Returns
    -------
    list of dict
        ``{"title", "face" ("reference" or "target"), "step" (label or None), "src"}`` with
        ``src`` a ``data:image/png`` URI, in sequence order, the depth images first.
    """
    from facerig.method.depth import canonical_mesh, render_depth
    from facerig.method.orient import orientation
    from facerig.method.register import RegisterOptions, segmented
    from facerig.outputs.preview import depth_picture, segmentation_picture
    from facerig.pluginmanager import get_registry
    from facerig.references.cache import reference_depth

    options = report.get("options", {})
    target = report.get("target", {})
    resolution = int(options.get("resolution", 512))
    orient = orientation(options.get("facing") or target.get("facing"), options.get("up") or target.get("up"))
    mesh_c = canonical_mesh(mesh, orient)
    framing = target_framing(mesh_c, report, resolution)
    if framing is None:
        return []
    images = {"target": render_depth(mesh_c, framing, orient)}
    if reference is not None:
        images["reference"] = reference_depth(reference, resolution, options.get("framing", "face"))
    faces = [f for f in ("reference", "target") if f in images]
    out = [{"title": f"{f} depth", "face": f, "step": None, "src": _png(depth_picture(images[f], size))} for f in faces]
    labels = options.get("sequence") or [s["step"] for s in report.get("landmarks", {}).get("per_step", [])]
    descriptors = get_registry().descriptors()
    min_distance = float(options.get("min_distance", RegisterOptions().min_distance))
    for step in _steps(labels):
        fn = descriptors.get(step.descriptor)
        if fn is None:
            log.warning("descriptor '%s' is not installed: its segmentation is not shown", step.descriptor)
            continue
        for f in faces:
            basins = segmented(images[f], fn, step, min_distance)
            pic = segmentation_picture(basins, images[f], size)
            out.append(
                {"title": f"{f} {step.label}: {len(basins)} basins", "face": f, "step": step.label, "src": _png(pic)}
            )
    return out


def mesh_from_glb(doc, path=None):
    """The skinned mesh of a facerig glTF in the coordinates and units it was rigged in (the
    inverse of the exporter's conversion, from ``asset.extras``), or None for another glTF."""
    from pathlib import Path

    from facerig.io.gltf import GltfAsset, conversion_matrix
    from facerig.mesh import FaceMesh

    extras = doc.asset.extras or {}
    up, mpu = extras.get("up_axis_source"), extras.get("meters_per_unit_source")
    if up is None and mpu is None and isinstance(extras.get("facerig"), dict):
        up, mpu = "+y", 1.0  # a glTF rigged as it was read: the rig's coordinates are the file's
    if up not in ("+y", "+z") or not mpu:
        return None
    from facerig.references.rig_import import face_node

    node = face_node(doc)
    if node is None:
        return None
    asset = GltfAsset(doc, Path(path or "."))
    prims = doc.meshes[node.mesh].primitives
    if len({p.attributes.POSITION for p in prims}) != 1:  # primitives of their own vertices
        return None
    pos = asset.accessor(prims[0].attributes.POSITION).astype(np.float64)
    tris = np.vstack([asset.accessor(p.indices).reshape(-1, 3) for p in prims]).astype(np.int64)
    lin = conversion_matrix(up, float(mpu))[:3, :3]
    return FaceMesh(pos @ np.linalg.inv(lin).T, tris, up_axis=up[1].upper())
