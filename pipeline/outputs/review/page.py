"""The review page of one rig: a self-contained HTML file with the rigged face in a WebGL
viewer (three.js, bundled), its report and the pictures of its registration.

The page needs no network and no other file: three.js (``three.bundle.js``, built from the
npm package by ``tools/js/build_review.mjs``), the viewer (``viewer.js``), the rig as a GLB
(base64) and the page's data (JSON) are all inlined into ``page.html``. The GLB is the very
file under review (a ``.glb`` as it is; a ``.gltf`` packed into one; a UsdSkel asset written
as glTF by facerig's exporter), so the viewer poses the skin that was exported.
"""

from __future__ import annotations

import base64
import json
import logging
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from facerig import __version__
from facerig.conventions import FP_NAMES
from facerig.errors import InputError
from facerig.io.usd import load_pxr

log = logging.getLogger(__name__)

HERE = Path(__file__).resolve().parent
#: Suffixes ``facerig review`` reads.
PAGE_SUFFIXES = (".html", ".htm")


@dataclass(frozen=True, eq=False)
class RigFile:
    """A rig ready for the page: its GLB bytes and, when known, the mesh in its own coordinates.

    ``mesh`` (target coordinates and units) is what the registration pictures are made from;
    ``up`` and ``meters_per_unit`` are the conversion the GLB went through.
    """

    glb: bytes
    name: str
    mesh: object = None
    up: str | None = None
    meters_per_unit: float | None = None


def check_page_path(path) -> None:
    """:class:`InputError` unless ``path`` names an HTML file."""
    if Path(path).suffix.lower() not in PAGE_SUFFIXES:
        raise InputError("the review page is an HTML file: give a .html file name", path)


def glb_bytes(doc, blob: bytes) -> bytes:
    """One GLB file of a pygltflib document and its binary buffer."""
    doc.set_binary_blob(blob)
    out = doc.save_to_bytes()
    return b"".join(out) if isinstance(out, list | tuple) else bytes(out)


def _export_glb(result, **options) -> bytes:
    """The bytes of ``result`` written by the exporter of ``.glb`` (``--out face.glb``)."""
    import tempfile

    from facerig.io.atomic import outside_transaction
    from facerig.outputs.export import export_rig

    with tempfile.TemporaryDirectory(prefix="facerig-review-") as tmp, outside_transaction():
        (path, *_) = export_rig(result, Path(tmp) / "face.glb", **options)
        return Path(path).read_bytes()


def result_glb(result, *, max_influences=None, animation=None) -> RigFile:
    """The GLB facerig's exporter writes for ``result`` (the same bytes as ``--out face.glb``)."""
    from facerig.outputs.export import resolve_meters_per_unit

    glb = _export_glb(result, max_influences=max_influences, animation=animation)
    mpu = resolve_meters_per_unit(result)
    return RigFile(glb, result.mesh.source or "face", result.mesh, result.file_up, mpu)


def read_rig_file(path) -> RigFile:
    """A ``.glb``, ``.gltf`` (+ ``.bin``) or UsdSkel file as a :class:`RigFile`.

    Raises
    ------
    InputError
        The file is missing, of another kind, or holds no skinned mesh.
    """
    from facerig.outputs.readback import checked_rig_path

    path = checked_rig_path(path)
    if path.suffix.lower() in (".glb", ".gltf"):
        return _read_gltf(path)
    return _read_usd(path)


def _read_gltf(path: Path) -> RigFile:
    import pygltflib

    from facerig.outputs.review.registration import mesh_from_glb

    try:
        doc = pygltflib.GLTF2().load(str(path))
    except Exception as exc:
        raise InputError(f"not a readable glTF file ({exc.__class__.__name__}: {exc})", path) from None
    if doc is None or not doc.meshes:
        raise InputError("the glTF file holds no mesh", path)
    if path.suffix.lower() == ".glb":
        glb = path.read_bytes()
    else:
        try:
            doc.convert_buffers(pygltflib.BufferFormat.BINARYBLOB)
        except Exception as exc:
            raise InputError(f"cannot read the glTF file's buffers ({exc})", path) from None
        glb = glb_bytes(doc, doc.binary_blob() or b"")
        doc = pygltflib.GLTF2.load_from_bytes(glb)
    try:
        mesh = mesh_from_glb(doc, path)
    except (KeyError, IndexError, ValueError, TypeError, InputError):
        mesh = None
    extras = doc.asset.extras or {}
    return RigFile(glb, path.name, mesh, extras.get("up_axis_source"), extras.get("meters_per_unit_source"))


def _read_usd(path: Path) -> RigFile:
    """A UsdSkel rig as :func:`facerig.outputs.readback.read_rig` reads it back (the stage opened
    once), with its bound animation, written as a GLB by facerig's exporter."""
    from facerig.outputs.export import DEFAULT_METERS_PER_UNIT
    from facerig.outputs.readback import usd_rig
    from facerig.references.rig_import import open_usd_stage

    stage = open_usd_stage(path)
    result, _ = usd_rig(stage, path)
    try:
        glb = _export_glb(result, animation=_usd_animation(stage, result.joint_names))
    except ValueError as exc:
        raise InputError(f"cannot show this rig: {exc}", path) from None
    return RigFile(glb, path.name, result.mesh, result.up, result.mesh.meters_per_unit or DEFAULT_METERS_PER_UNIT)


def _usd_animation(stage, joint_names):
    """The stage's bound SkelAnimation as a JointAnimation, or None."""
    load_pxr()
    from pxr import Usd, UsdSkel

    from facerig.skinning.skeleton import JointAnimation

    cache = UsdSkel.Cache()
    for prim in stage.Traverse():
        if not prim.IsA(UsdSkel.Root):
            continue
        cache.Populate(UsdSkel.Root(prim), Usd.PrimDefaultPredicate)
        for binding in cache.ComputeSkelBindings(UsdSkel.Root(prim), Usd.PrimDefaultPredicate):
            query = cache.GetSkelQuery(binding.GetSkeleton())
            anim = query.GetAnimQuery()
            times = list(anim.GetJointTransformTimeSamples()) if anim else []
            if len(times) < 1:
                return None
            mats = np.array([np.asarray(query.ComputeJointLocalTransforms(t), dtype=np.float64) for t in times])
            seconds = np.asarray(times, dtype=np.float64) / float(stage.GetTimeCodesPerSecond() or 24.0)
            return JointAnimation.from_matrices(tuple(joint_names), seconds, mats.transpose(0, 1, 3, 2))
    return None


# -- the page's data ------------------------------------------------------------------------


def _axis(name: str | None, default) -> np.ndarray:
    if not name or len(name) != 2 or name[1] not in "xyz":
        return np.asarray(default, dtype=np.float64)
    v = np.zeros(3)
    v["xyz".index(name[1])] = -1.0 if name[0] == "-" else 1.0
    return v


def page_data(rig: RigFile, report: dict | None = None, pictures=(), confidence=None, title=None) -> dict:
    """The JSON the viewer reads: joints and their colours, feature points (glTF frame), the
    report, the registration pictures."""
    import pygltflib

    from facerig.io.gltf import conversion_matrix
    from facerig.outputs.preview import (
        CONFIDENCE_STOPS,
        HEAT_STOPS,
        NEUTRAL_POINT_COLOR,
        feature_point_confidence,
        joint_palette,
    )

    doc = pygltflib.GLTF2.load_from_bytes(rig.glb)
    skin = doc.skins[0] if doc.skins else None
    joint_names = [doc.nodes[n].name or f"joint{i}" for i, n in enumerate(skin.joints)] if skin else []
    palette = joint_palette(joint_names)
    report = report or {}
    conf = confidence if confidence is not None else feature_point_confidence(report)
    target = report.get("target", {})
    up = rig.up or target.get("up")
    mpu = rig.meters_per_unit or target.get("meters_per_unit") or 0.01
    lin = conversion_matrix(up, float(mpu))[:3, :3] if up in ("+y", "+z") else None
    fps = report.get("feature_points") or {}
    names = list(fps) or [n for n in FP_NAMES if n in joint_names]
    points = []
    for name in names:
        pos = None
        if name in fps and lin is not None:
            pos = [float(x) for x in lin @ np.asarray(fps[name], dtype=np.float64)]
        c = None if conf is None else conf.get(name)
        points.append({"name": name, "position": pos, "joint": name in joint_names, "confidence": c})
    rot = lin / float(mpu) if lin is not None else np.eye(3)
    front = rot @ _axis(report.get("options", {}).get("facing") or target.get("facing"), (0, 0, 1))
    upv = rot @ _axis(up, (0, 1, 0))
    return {
        "title": title or rig.name,
        "facerig_version": __version__,
        "joints": [{"name": n, "color": [float(x) for x in palette[j]]} for j, n in enumerate(joint_names)],
        "feature_points": points,
        "confidence": conf is not None,
        "heat_stops": [[p, list(c)] for p, c in HEAT_STOPS],
        "confidence_stops": [[p, list(c)] for p, c in CONFIDENCE_STOPS],
        "neutral_point_color": list(NEUTRAL_POINT_COLOR),
        "front": [float(x) for x in front],
        "up": [float(x) for x in upv],
        "report": report or None,
        "pictures": list(pictures),
    }


def _script_json(obj) -> str:
    """JSON safe inside a ``<script>`` element (no ``</script>``, no ``<!--``)."""
    text = json.dumps(obj, separators=(",", ":"), allow_nan=False, default=_json_default)
    return text.replace("<", "\\u003c").replace(">", "\\u003e").replace("&", "\\u0026")


def _json_default(obj):
    if isinstance(obj, np.generic):
        return obj.item()
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    return str(obj)


def _asset(name: str) -> str:
    try:
        return (HERE / name).read_text(encoding="utf-8")
    except FileNotFoundError:
        raise FileNotFoundError(f"facerig's review page file {name} is missing from this installation") from None


def review_page(rig: RigFile, report: dict | None = None, pictures=(), confidence=None, title=None) -> str:
    """The review page's HTML (one string, no outside reference)."""
    import html

    data = page_data(rig, report, pictures, confidence, title)
    parts = {
        "<!--FACERIG:TITLE-->": html.escape(f"{data['title']} - facerig review"),
        "/*FACERIG:THREE*/": _asset("three.bundle.js"),
        "/*FACERIG:VIEWER*/": _asset("viewer.js"),
        "/*FACERIG:DATA*/": _script_json(data),
        "/*FACERIG:GLB*/": base64.b64encode(rig.glb).decode("ascii"),
    }
    rest = _asset("page.html")
    missing = [m for m in parts if m not in rest]
    if missing:
        raise RuntimeError(f"the page template lacks {', '.join(missing)}")
    out = []
    for marker in sorted(parts, key=rest.index):  # one pass: inserted text is never searched
        head, _, rest = rest.partition(marker)
        out += [head, parts[marker]]
    return "".join(out) + rest


def read_report(path) -> dict:
    """A rig report (JSON object); :class:`InputError` when it is not one."""
    from facerig.io.files import check_input_file

    path = check_input_file(path, "rig report")
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise InputError(f"not a rig report: invalid JSON ({exc})", path) from None
    if not isinstance(doc, dict) or "feature_points" not in doc:
        raise InputError("not a rig report (no 'feature_points'): give the file of facerig rig --report", path)
    return doc


def write_review(
    rig,
    path: str | os.PathLike,
    *,
    report: dict | None = None,
    reference=None,
    max_influences=None,
    animation=None,
    pictures: bool = True,
    title: str | None = None,
) -> Path:
    """Write the review page of a rig.

    Parameters
    ----------
    rig : RigResult, RigFile, or path-like
        A rig just made (its GLB is built as ``--out face.glb`` would write it), or a
        ``.glb``/``.gltf``/``.usd*`` file.
    path : path-like
        The page (``.html``), written atomically.
    report : dict or path-like, optional
        The rig report (``facerig rig --report``, or its file); a result's own report when not
        given.
    reference : Reference, str or path-like, optional
        The reference the rig came from (or its name or package directory, as
        :func:`facerig.load_reference` takes); with it the page shows its depth image and
        segmentations beside the target's.
    max_influences, animation
        As for the exporters, when ``rig`` is a result.
    pictures : bool
        Make the registration pictures (needs the report and the target mesh).
    title : str, optional
        The page's title (default: the rig's file name).

    Returns
    -------
    Path
    """
    from facerig.io.atomic import atomic_write_text
    from facerig.outputs.preview import feature_point_confidence

    check_page_path(path)
    if isinstance(report, str | os.PathLike):
        report = read_report(report)
    if isinstance(reference, str | os.PathLike):
        from facerig.references.registry import load_reference

        reference = load_reference(reference)
    confidence = None
    if isinstance(rig, RigFile):
        rig_file = rig
    elif isinstance(rig, str | os.PathLike):
        rig_file = read_rig_file(rig)
    else:
        if report is None:
            report = rig.report()
        confidence = feature_point_confidence(rig)
        rig_file = result_glb(rig, max_influences=max_influences, animation=animation)
    pics = []
    if pictures and report and rig_file.mesh is not None:
        from facerig.outputs.review.registration import registration_pictures

        try:
            pics = registration_pictures(rig_file.mesh, report, reference)
        except (ValueError, KeyError, TypeError, InputError) as exc:
            log.warning("registration pictures left out: %s", exc)
    text = review_page(rig_file, report, pics, confidence, title)
    return atomic_write_text(path, text)
