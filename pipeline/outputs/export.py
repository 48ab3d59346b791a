"""Step 8 -- export: write a rig through the exporter plugins, chosen by file suffix.

Built-in exporters: ``facerig.plugins.usd`` (``.usda``, ``.usdc``, ``.usdz``) and
``facerig.plugins.gltf`` (``.glb``, ``.gltf``). A third-party plugin adds a format, or takes over
a suffix, through its ``facerig_exporters`` hook: a list of :class:`facerig.hookspecs.Exporter`
(``name``, ``suffixes``, ``write(result, path, **options)``). Of two exporters claiming a suffix
the later plugin's wins (:mod:`facerig.pluginmanager`).

Units: a mesh whose file did not declare its unit (OBJ, PLY, STL, OFF) is taken to be in
centimetres (:data:`DEFAULT_METERS_PER_UNIT`), the unit of the ICT Face Model and of most face
scans and USD's own fallback for an unauthored ``metersPerUnit``; pass ``meters_per_unit`` to
say otherwise (``facerig rig --units``). :func:`unit_warning` says when that guess makes the face
smaller than any face is.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from facerig.errors import InputError, PluginError
from facerig.hookspecs import Exporter

#: Metres per mesh unit assumed when neither the mesh nor the caller says (centimetres).
DEFAULT_METERS_PER_UNIT = 0.01


#: The units ``--units`` takes by name, in metres.
UNITS = {"m": 1.0, "cm": 0.01, "mm": 0.001, "in": 0.0254, "ft": 0.3048}
#: Suffixes of the formats that declare their unit (glTF: metres; USD: ``metersPerUnit``, else
#: its fallback, centimetres): a unit given for one of them is refused.
UNIT_DECLARING_SUFFIXES = (".glb", ".gltf", ".usd", ".usda", ".usdc", ".usdz")
#: A face whose bounding-box diagonal comes to less than this in metres is taken for a wrong
#: unit: no face is 2 cm across (the smallest of the shared faces, the statue, is 16 cm; the
#: sample face 37 cm). Chosen by that margin, not tuned.
SMALLEST_FACE_M = 0.02


def parse_units(text: str) -> float:
    """Metres per unit from ``m``, ``cm``, ``mm``, ``in``, ``ft`` or a positive number.

    Raises
    ------
    InputError
        Neither a known name nor a positive finite number.
    """
    word = str(text).strip().lower()
    if word in UNITS:
        return UNITS[word]
    try:
        value = float(word)
    except ValueError:
        value = float("nan")
    if not 0 < value < float("inf"):
        raise InputError(f"unknown unit '{text}' (known: {', '.join(UNITS)}, or metres per unit as a positive number)")
    return value


def unit_warning(mesh) -> str | None:
    """The warning for a mesh that declares no unit and would be written smaller than any face
    in the centimetres assumed (:data:`SMALLEST_FACE_M`), else None."""
    if getattr(mesh, "meters_per_unit", None) is not None:
        return None
    size = mesh.diagonal * DEFAULT_METERS_PER_UNIT
    if size >= SMALLEST_FACE_M:
        return None
    return (
        f"the file declares no unit: written as centimetres, which makes the face {size * 1000:.2g} mm across; "
        "give its unit with --units (m, mm, ...) if it is not centimetres"
    )


def resolve_meters_per_unit(result, meters_per_unit: float | None = None) -> float:
    """The unit scale to write: the option, else the mesh's declared one, else centimetres."""
    for value in (meters_per_unit, getattr(result.mesh, "meters_per_unit", None)):
        if value is not None:
            value = float(value)
            if not value > 0 or value != value or value == float("inf"):
                raise InputError(f"meters_per_unit must be a positive number, not {value}")
            return value
    return DEFAULT_METERS_PER_UNIT


def known_suffixes() -> dict[str, Exporter]:
    """``{suffix: exporter}``: the exporter each lower-case suffix is written with."""
    from facerig.pluginmanager import get_registry

    return get_registry().exporters()


def _exporter_for(path: Path, table: dict[str, Exporter] | None = None) -> Exporter:
    table = known_suffixes() if table is None else table
    exp = table.get(path.suffix.lower())
    if exp is None:
        known = ", ".join(sorted(table)) or "none registered"
        raise InputError(f"unknown output format '{path.suffix or '(no suffix)'}' (known: {known})", path)
    return exp


def output_files(path: str | os.PathLike, table: dict[str, Exporter] | None = None) -> list[Path]:
    """Every file writing ``path`` makes: ``path`` and what its exporter writes beside it (a
    ``.gltf``'s ``.bin``), as the exporter's optional ``files(path)`` says.

    Raises
    ------
    InputError
        Unknown suffix.
    """
    path = Path(path)
    exp = _exporter_for(path, table)
    files = getattr(exp, "files", None)
    return [Path(p) for p in files(path)] if callable(files) else [path]


def check_output_plan(outputs=(), *, report=None, preview=None, inputs=()) -> list[Path]:
    """Check every file a run will write, before the run does any work.

    Parameters
    ----------
    outputs : iterable of path-like
        The rig files (the suffix picks the exporter).
    report : path-like, optional
        The rig report (``.json``).
    preview : path-like, optional
        The preview picture (``.png``).
    inputs : iterable of path-like
        Files the run reads: no output may replace one of them.

    Returns
    -------
    list of Path
        Every file the run will write (a ``.gltf`` with its ``.bin``).

    Raises
    ------
    InputError
        An unknown output suffix, a report that is not ``.json``, a preview that is not
        ``.png``, a file written twice or over an input, or a file that cannot be written
        (:func:`facerig.io.atomic.check_writable`).
    """
    from facerig.io.atomic import check_writable

    table = known_suffixes()
    planned: list[Path] = []
    for out in outputs:
        planned.extend(output_files(out, table))
    if report is not None:
        if Path(report).suffix.lower() != ".json":
            raise InputError("the report is JSON: give a .json file name", report)
        planned.append(Path(report))
    if preview is not None:
        if Path(preview).suffix.lower() != ".png":
            raise InputError("the preview is a PNG picture: give a .png file name", preview)
        planned.append(Path(preview))
    seen: dict[str, Path] = {}
    read = {os.path.realpath(p) for p in inputs}
    for path in planned:
        key = os.path.realpath(path)
        if key in seen:
            raise InputError(f"is written twice by this run (also as {seen[key]})", path)
        if key in read:
            raise InputError("would replace an input file of this run: give another name", path)
        seen[key] = path
        check_writable(path)
    return planned


def export_rig(result, path: str | os.PathLike, **options) -> list[Path]:
    """Write ``result`` to ``path`` with the exporter registered for its suffix.

    Parameters
    ----------
    result : RigResult
    path : path-like
        ``.glb``/``.gltf``/``.usda``/``.usdc``/``.usdz``, or any suffix a plugin adds.
    **options
        Passed to the exporter: ``max_influences`` (int, or ``None`` for all stored),
        ``animation`` (:class:`facerig.skinning.skeleton.JointAnimation` or ``None``),
        ``shape_animation`` (:class:`facerig.skinning.animation.ShapeAnimation` or ``None``:
        weights of the rig's shapes over time), ``meters_per_unit`` (float or ``None``),
        ``name`` (name of the asset's root), ``asset`` (the :class:`facerig.io.scene.Asset` the
        rig's mesh was read from, so that the whole asset is written back; given only to
        exporters whose ``write`` takes it).

    Returns
    -------
    list of Path
        The files written (a ``.gltf`` also writes its ``.bin``; a USD file of a glTF input
        the images it embedded).

    Raises
    ------
    InputError
        Unknown suffix, or an option out of range.
    """
    path = Path(path)
    exp = _exporter_for(path)
    mi = options.get("max_influences")
    if mi is not None and not (isinstance(mi, (int, np.integer)) and not isinstance(mi, bool) and mi >= 1):
        raise InputError(f"max_influences must be a positive integer, not {mi!r}", path)
    anim = options.get("animation")
    if anim is not None:
        try:
            anim.check(result)
        except ValueError as exc:
            raise InputError(str(exc), path) from None
    shape_anim = options.get("shape_animation")
    if shape_anim is not None:
        try:
            shape_anim.check(getattr(result, "shapes", None))
        except ValueError as exc:
            raise InputError(str(exc), path) from None
    if "asset" in options and not _takes(exp.write, "asset"):
        options = {k: v for k, v in options.items() if k != "asset"}
    plugin = _third_party_plugin(path)
    if plugin is None:  # a built-in exporter: what it raises is facerig's own
        written = exp.write(result, path, **options)
        return [Path(p) for p in (written or [path])]
    return _plugin_write(exp, plugin, result, path, options)


def _third_party_plugin(path: Path):
    """The installed plugin whose exporter writes ``path`` (None when it is a built-in one)."""
    from facerig.pluginmanager import get_registry

    plugin = get_registry().exporter_plugin(path.suffix.lower())
    return None if plugin is None or plugin.distribution is None else plugin


def _plugin_write(exp, plugin, result, path: Path, options: dict) -> list[Path]:
    """``exp.write`` of a third-party plugin: what it raises or returns wrong is a
    :class:`PluginError` that names the plugin (the user's installation, not facerig, is at fault)."""
    from facerig.pluginmanager import call_plugin

    what = f"exporter '{exp.name}' of {plugin.label}"
    written = call_plugin(what, exp.write, result, path, where=path, **options)
    listed = isinstance(written, (list, tuple)) and all(isinstance(p, (str, os.PathLike)) for p in written)
    if written is not None and not listed:
        raise PluginError(f"{what} returned {written!r}, not the list of files it wrote", path)
    return [Path(p) for p in (written or [path])]


def _takes(function, keyword: str) -> bool:
    import inspect

    try:
        params = inspect.signature(function).parameters.values()
    except (TypeError, ValueError):
        return False
    return any(p.name == keyword or p.kind is inspect.Parameter.VAR_KEYWORD for p in params)


def output_notes(asset, path) -> dict[str, list[str]]:
    """What writing ``asset`` to ``path`` cannot carry (``"not_carried"``: a format limit) and
    what it must change (``"changed"``), as the exporter's optional ``losses(asset, path)`` and
    ``changes(asset, path)`` say."""
    exp = _exporter_for(Path(path))
    out = {}
    for key, method in (("not_carried", "losses"), ("changed", "changes")):
        fn = getattr(exp, method, None)
        out[key] = list(fn(asset, Path(path))) if callable(fn) and asset is not None else []
    return out


def write_rig_files(
    result,
    outputs=(),
    *,
    report=None,
    report_fields: dict | None = None,
    preview=None,
    timings: bool = True,
    **options,
) -> list[Path]:
    """Write every file of one rig in one :class:`facerig.io.atomic.Transaction`: the rig
    files, then the report, then the preview; all are renamed into place together at the end.

    A failure or an interrupt anywhere leaves every file that existed exactly as it was and
    removes only this call's temporaries. Called inside a transaction, the files join it (and
    are put in place at its commit). Check the names first with
    :func:`check_output_plan` (that is what makes a typo fail before the work).

    Parameters
    ----------
    result : RigResult
    outputs : iterable of path-like
        The rig files (:func:`export_rig`).
    report : path-like, optional
        The rig report (:func:`facerig.report.build_report`).
    report_fields : dict, optional
        Keywords of :func:`facerig.report.build_report` (``target_path``, ``reference_path``).
    preview : path-like, optional
        The preview picture (:func:`facerig.outputs.preview.preview_rig`).
    timings : bool
        False writes the report's ``timings`` as ``{}`` (a report reproducible byte for byte).
    **options
        Passed to every exporter (:func:`export_rig`).

    Returns
    -------
    list of Path
        Every file written.
    """
    import contextlib
    import json
    import logging

    from facerig.io.atomic import Transaction, atomic_write, current_transaction
    from facerig.report import build_report

    log = logging.getLogger("facerig.outputs")
    outputs = [Path(o) for o in outputs]
    notes = {str(o): output_notes(options.get("asset"), o) for o in outputs}
    for out, n in notes.items():
        for what in n["not_carried"]:
            log.warning("%s: not carried: %s", out, what)
    joined = current_transaction()
    with contextlib.nullcontext(joined) if joined is not None else Transaction() as tx:
        for out in outputs:
            log.info("writing %s", out)
            export_rig(result, out, **options)
        if report is not None:
            log.info("writing %s", report)
            fields = {"asset": options.get("asset"), "output_notes": notes, **(report_fields or {})}
            doc = build_report(result, outputs=[str(o) for o in outputs], timings=timings, **fields)
            tx.write_text(report, json.dumps(doc, indent=1) + "\n")
        if preview is not None:
            from facerig.outputs.preview import preview_rig

            log.info("rendering the preview %s", preview)
            picture = preview_rig(result)
            atomic_write(preview, lambda tmp: picture.save(tmp, format="PNG"))
        log.info("putting %d files in place", len(tx.paths))
    written = tx.paths
    for w in written:
        log.info("wrote %s", w)
    return written
