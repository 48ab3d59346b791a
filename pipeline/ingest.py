"""Rig one mesh file into its outputs, all or nothing: the single-file command and the ingest hook.

:func:`rig_file` is what ``facerig rig`` runs: read the target, resolve the reference (``auto``
chooses one), rig, and write every output, the report and the preview through one
:class:`~facerig.io.atomic.Transaction`, so that they appear together or not at all
and a failure leaves every existing file as it was.

:func:`ingest` is the hook a studio's ingest or publish step calls (and what ``facerig batch``
runs for each asset): it writes ``<stem>.<format>`` for each format, ``<stem>.report.json``
(with ``thumbnail=True``, as a batch asks, ``<stem>.thumbnail.png``) and ``<stem>.facerig-hash``
(the content hash of the inputs, see :mod:`facerig.io.hashing`) into a folder, and it never
raises for a bad asset: the :class:`IngestResult` says what happened.

>>> from facerig import ingest                                        # doctest: +SKIP
>>> result = ingest("scans/head.obj", "rigged/", formats=("glb",))   # doctest: +SKIP
>>> result.status, result.outputs, result.error                      # doctest: +SKIP
('ok', (PosixPath('rigged/head.glb'),), None)
"""

from __future__ import annotations

import dataclasses
import json
import logging
import os
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from pathlib import Path

from facerig import interrupts
from facerig.errors import InputError

log = logging.getLogger(__name__)

#: What ``ingest`` writes beside the outputs: the report and the record of the inputs' hash.
REPORT_SUFFIX = ".report.json"
STAMP_SUFFIX = ".facerig-hash"
#: The review page's suffix (``facerig.outputs.review.batch.REVIEW_SUFFIX``: the batch index links it).
REVIEW_SUFFIX = ".review.html"
PREVIEW_SUFFIX = ".png"
#: The small front view with the weights painted on that a batch's index page shows.
THUMBNAIL_SUFFIX = ".thumbnail.png"

STATUSES = ("ok", "skipped", "failed")


# -- the reference -------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class ResolvedReference:
    """The reference a rig uses: the package, where it came from, and how ``auto`` chose it.

    ``candidates`` lists every reference's score when ``auto`` chose (empty otherwise).
    """

    reference: object
    path: str | None
    candidates: tuple = ()


#: References loaded by this process, by identity and package content: the rigs of a batch
#: share one object per reference, and with it the reference's cached depth images.
_LOADED: dict[tuple, object] = {}


def _package_fingerprint(directory: Path | None) -> tuple:
    if directory is None:
        return ()
    try:
        files = sorted(p for p in Path(directory).rglob("*") if p.is_file())
        return tuple((str(p), p.stat().st_size, p.stat().st_mtime_ns) for p in files)
    except OSError:
        return (time.monotonic(),)  # unreadable now: never reuse


def _shared(reference):
    """The object this process already holds for ``reference`` (same package, unchanged)."""
    w = reference.weights
    key = (reference.name, reference.kind, w.shape, w.nnz, _package_fingerprint(reference.path))
    return _LOADED.setdefault(key, reference)


def resolve(spec="auto", target=None, facing=None, up=None) -> ResolvedReference:
    """The reference for ``spec``: a package path, a registered name (``human``,
    ``human:artist``) or ``auto`` (chosen for ``target``, which is then needed; with ``auto``
    axes, for the target turned into its pose, :func:`facerig.method.headpose.posed_target`).

    See :func:`facerig.references.registry.resolve_reference`; raises its :class:`InputError`.
    """
    from facerig.references.registry import resolve_reference

    if target is not None and str(spec) == "auto" and (facing == "auto" or up == "auto"):
        from facerig.method.headpose import posed_target
        from facerig.options import RigOptions

        target = posed_target(target, RigOptions(facing=facing, up=up))
        facing, up = "+z", "+y"
    reference, selection = resolve_reference(str(spec), target, facing=facing, up=up)
    reference = _shared(reference)
    path = str(reference.path) if reference.path is not None else None
    log.info("reference '%s' (%s)", reference.name, path or "built-in")
    if selection is None:
        return ResolvedReference(reference, path)
    candidates = tuple(selection.as_dict()["candidates"])
    log.info("chosen among %d references: %s", len(candidates), ", ".join(c["name"] for c in candidates))
    return ResolvedReference(reference, path, candidates)


def reference_record(spec) -> dict:
    """``{"spec": ..., "packages": {name: sha256}}``: every package ``spec`` may rig from (the
    one named; with ``auto`` every registered one, as adding one may change the choice).

    Raises
    ------
    InputError
        An unknown reference name or a broken package.
    """
    from facerig.io.hashing import package_digest
    from facerig.references.registry import list_references

    spec = os.fspath(spec)
    if spec == "auto":
        packages = {e.name: package_digest(e.path) for e in list_references()}
    else:
        ref = resolve(spec).reference
        packages = {ref.name: package_digest(ref.path) if ref.path is not None else None}
    return {"spec": spec, "packages": dict(sorted(packages.items()))}


# -- checks done before any work ------------------------------------------------------------


def rig_option_names() -> frozenset[str]:
    """The method options :func:`facerig.ingest` takes: the fields of :class:`facerig.RigOptions`
    (but ``pin``, which is one asset's)."""
    from facerig.options import RigOptions

    return frozenset(f.name for f in dataclasses.fields(RigOptions)) - {"pin"}


def check_rig_options(options: dict):
    """``RigOptions(**options)``: raises :class:`TypeError` for an unknown name and
    :class:`InputError` for a bad value, before any work."""
    from facerig.options import RigOptions

    unknown = sorted(set(options) - rig_option_names())
    if unknown:
        raise TypeError(f"unknown method options {unknown} (known: {', '.join(sorted(rig_option_names()))})")
    return RigOptions(**options)


def check_formats(formats: Iterable[str]) -> tuple[str, ...]:
    """``formats`` as lower-case suffixes without the dot (``"glb"``, ``".USDC"`` -> ``"usdc"``).

    Raises
    ------
    InputError
        No format, or one no exporter writes.
    """
    from facerig.outputs.export import known_suffixes

    if isinstance(formats, str):
        formats = formats.split(",")
    out = tuple(dict.fromkeys(f.strip().lstrip(".").lower() for f in formats if f.strip()))
    if not out:
        raise InputError("no output format given")
    known = sorted(s.lstrip(".") for s in known_suffixes())
    unknown = [f for f in out if f not in known]
    if unknown:
        raise InputError(f"unknown output format {', '.join(map(repr, unknown))} (known: {', '.join(known)})")
    return out


def check_outputs(outputs: Iterable, preview=None) -> None:
    """Raise :class:`InputError` for an output no exporter writes, a file asked for twice or a
    preview that is not a PNG: before the work starts."""
    from facerig.outputs.export import known_suffixes

    known = known_suffixes()
    seen = set()
    for out in outputs:
        suffix = Path(out).suffix.lower()
        if suffix not in known:
            names = ", ".join(sorted(known)) or "none registered"
            raise InputError(f"unknown output format '{Path(out).suffix or '(no suffix)'}' (known: {names})", out)
        if Path(out).resolve() in seen:
            raise InputError("the same output file is given twice", out)
        seen.add(Path(out).resolve())
    if preview is not None and Path(preview).suffix.lower() != PREVIEW_SUFFIX:
        raise InputError("the preview is a PNG picture: give a .png file name", preview)


# -- one file, all or nothing ----------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class RiggedFile:
    """What :func:`rig_file` did: the rig, the reference, the report and the files written."""

    result: object
    reference: ResolvedReference
    report: dict
    written: tuple[Path, ...]


def _log_result(result) -> None:
    """The rig's warnings, how long each step took (INFO) and the options used (DEBUG)."""
    for warning in result.warnings:
        log.warning("%s", warning)
    log.info("steps: %s", ", ".join(f"{step} {s:.2f} s" for step, s in result.timings.items()))
    log.debug("options: %s", result.options)


def _stage_rig(stage, result, outputs, report_path, report_extra, files: dict, options: dict) -> dict:
    """Write every output, the preview, the report and the review page into the transaction
    ``stage``; return the report (``files``: ``preview``, ``review`` paths and the
    ``reference`` object; ``options``: the exporters' ``max_influences``, ``animation`` and
    ``asset``)."""
    from facerig.io.atomic import atomic_write, atomic_write_text
    from facerig.outputs.export import export_rig, output_notes
    from facerig.report import build_report

    asset = options.get("asset")
    notes = {str(o): output_notes(asset, o) for o in outputs}
    for out, n in notes.items():
        for what in n["not_carried"]:
            log.warning("%s: not carried: %s", out, what)
    for out in outputs:
        log.info("writing %s", out)
        export_rig(result, out, **options)
    report = build_report(result, outputs=[str(o) for o in outputs], output_notes=notes, asset=asset, **report_extra)
    if report_path:
        log.info("writing %s", report_path)
        atomic_write_text(report_path, json.dumps(report, indent=1) + "\n")
    if files.get("preview") is not None:
        from facerig.outputs.preview import preview_rig

        log.info("rendering the preview %s", files["preview"])
        picture = preview_rig(result)
        atomic_write(files["preview"], lambda tmp: picture.save(tmp, format="PNG"))
    if files.get("review") is not None:
        from facerig.outputs.review import write_review

        log.info("writing the review page %s", files["review"])
        page = dict(report=report, reference=files["reference"], **options)
        page.pop("asset", None)
        write_review(result, files["review"], **page)
    return report


def _check_plan(target, outputs, report, preview, review, pin, animation, meters_per_unit=None) -> None:
    """Every name the run writes and every file it reads, checked before any work (nothing heavy
    is imported: a typo fails in well under a second)."""
    from facerig.io.files import check_input_file, check_mesh_file
    from facerig.outputs.export import UNIT_DECLARING_SUFFIXES, check_output_plan

    reads = [p for p in (pin, animation) if isinstance(p, (str, os.PathLike))]
    if isinstance(target, (str, os.PathLike)):
        check_mesh_file(target)
        reads.insert(0, target)
        if meters_per_unit is not None and Path(target).suffix.lower() in UNIT_DECLARING_SUFFIXES:
            raise InputError(
                "declares its own unit (glTF: metres; USD: its metersPerUnit): a unit is given only for OBJ, PLY, "
                "STL and OFF files",
                target,
            )
    check_output_plan(outputs, report=report, preview=preview, inputs=reads)
    if review is not None:
        from facerig.outputs.review import check_page_path

        check_page_path(review)
    if isinstance(pin, (str, os.PathLike)):
        check_input_file(pin, "pin file")
    if isinstance(animation, (str, os.PathLike)):
        check_input_file(animation, "animation file")


def _with_unit(mesh, meters_per_unit: float | None, where):
    """``mesh`` with the unit given for a file that declares none (unchanged without one)."""
    if meters_per_unit is None:
        return mesh
    declared = mesh.meters_per_unit
    if declared is not None and abs(declared - meters_per_unit) > 1e-9 * declared:
        raise InputError(
            f"declares its own unit ({declared:g} m): a unit is given only for files that declare none", where
        )
    return dataclasses.replace(mesh, meters_per_unit=float(meters_per_unit))


def _check_pin(pin: dict | None, reference, where=None) -> dict | None:
    unknown = sorted(set(pin or ()) - set(reference.feature_points))
    if unknown:
        raise InputError(f"pins feature points that reference '{reference.name}' does not have: {unknown}", where)
    return pin


def check_shapes(choice, reference) -> None:
    """The expression shapes asked for, against the reference's, before the rig (the rule of
    :func:`facerig.method.shape_transfer.chosen_shapes`): a misspelt name fails at once, not after the
    registration."""
    from facerig.method.shape_transfer import chosen_shapes

    chosen_shapes(reference, choice)


def _check_animation(animation, reference, where) -> None:
    unknown = sorted(set(animation.joint_names) - set(reference.joint_names))
    if unknown:
        raise InputError(f"animates joints the reference does not have: {unknown}", where)


def rig_file(
    target,
    outputs: Iterable = (),
    report=None,
    *,
    reference="auto",
    pin=None,
    animation=None,
    preview=None,
    review=None,
    also: Callable | None = None,
    max_triangles: int | None = None,
    timings: bool = True,
    meters_per_unit: float | None = None,
    **options,
) -> RiggedFile:
    """Rig the mesh file ``target`` into ``outputs``, ``report`` and ``preview``: all or nothing.

    Parameters
    ----------
    target : path-like or FaceMesh
        The asset file (see :func:`facerig.method.load.load_target`: the whole scene is read,
        its face rigged and everything else written back), or a mesh already read.
    outputs : iterable of path-like
        The rigged asset, one file per output; the suffix picks the format.
    report, preview, review : path-like, optional
        The rig report (JSON), a preview picture (PNG) and the review page (HTML, see
        :func:`facerig.outputs.review.write_review`).
    reference : str or path-like
        What :func:`resolve` takes (default ``"auto"``).
    pin : dict or path-like, optional
        ``{fp_name: xyz}`` feature points fixed where given, or a pin file (JSON).
    animation : path-like, optional
        Joint animation tracks (``animation.json``) to write into the outputs.
    also : callable, optional
        ``also(stage, rigged)`` stages more files in the same transaction, after the others
        (``rigged`` is the :class:`RiggedFile` so far); they are renamed into place last.
    max_triangles : int, optional
        Refuse an asset of more triangles (default
        :data:`facerig.method.load.DEFAULT_MAX_TRIANGLES`).
    timings : bool
        False writes the report's timings as ``{}`` (the same inputs then give the same bytes).
    meters_per_unit : float, optional
        The unit of a file that declares none (OBJ, PLY, STL, OFF), in metres; without it such a
        file is taken as centimetres (:data:`facerig.outputs.export.DEFAULT_METERS_PER_UNIT`),
        with a warning when that makes the face smaller than any face is.
    **options
        The method options of :func:`facerig.rig_face` (``resolution``, ``facing``, ...).

    Returns
    -------
    RiggedFile

    Raises
    ------
    InputError
        A bad target, reference, option or output name. Every name is checked before the work
        starts; nothing is written then, and no existing file changes: every file is written
        in one :class:`facerig.io.atomic.Transaction` (hidden staging beside each destination,
        all renamed into place only once every one was written; an exception or Ctrl-C
        removes only the run's own staging).
    """
    from facerig.io.atomic import Transaction

    t0 = time.perf_counter()
    outputs = [Path(o) for o in outputs]
    _check_plan(target, outputs, report, preview, review, pin, animation, meters_per_unit)
    checked = check_rig_options(options)  # a bad weight method, descriptor or resolution: before any work
    pin_file = pin if isinstance(pin, (str, os.PathLike)) else None
    if pin_file is not None:
        from facerig.references.pins import read_feature_points

        pin = read_feature_points(pin_file)
    motion = None
    if animation is not None:
        from facerig.skinning.animation import load_animation

        if not outputs:
            raise InputError("an animation is written into the outputs: give at least one output file", animation)
        motion = load_animation(animation)
    chosen = None
    if not isinstance(reference, (str, os.PathLike)) or os.fspath(reference) != "auto":
        chosen = resolve(reference)
        _check_pin(pin, chosen.reference, pin_file)
        check_shapes(checked.shapes, chosen.reference)
        if motion is not None:
            _check_animation(motion, chosen.reference, animation)
    given = not isinstance(target, (str, os.PathLike))  # a FaceMesh (importing it loads trimesh)
    log.info("checked the arguments in %.2f s; loading %s", time.perf_counter() - t0, target)
    from facerig.method.load import DEFAULT_MAX_TRIANGLES, load_target
    from facerig.method.repair import repair_mesh
    from facerig.rig import _timed, rig_face

    asset = None
    before: dict = {}  # the seconds of the steps before the rig: what the report adds to its own
    if given:
        mesh = target
    else:
        limit = DEFAULT_MAX_TRIANGLES if max_triangles is None else max_triangles
        with _timed(before, "load"):
            loaded = load_target(target, max_triangles=limit)
        mesh, asset = loaded.mesh, loaded.asset
        for note in asset.scene.notes:
            log.info("%s: %s", target, note)
    interrupts.check()  # a Ctrl-C that a library swallowed while it was imported stops here
    mesh = _with_unit(mesh, meters_per_unit, target)
    log.info("target %s: %d vertices, %d triangles", mesh.source, mesh.n_vertices, mesh.n_triangles)
    if chosen is None:
        with _timed(before, "choose_reference"):  # with auto axes, the head's region and its pose too
            chosen = resolve(reference, mesh, options.get("facing", "auto"), options.get("up", "auto"))
        _check_pin(pin, chosen.reference, pin_file)
        check_shapes(checked.shapes, chosen.reference)
        if motion is not None:
            _check_animation(motion, chosen.reference, animation)
    with _timed(before, "repair"):
        repaired = repair_mesh(mesh)
    for r in repaired.repairs:
        log.warning("%s: repaired: %s", mesh.source or target, r.message)
    log.info("rigging %s from reference '%s'", mesh.source or "the mesh", chosen.reference.name)
    result = repaired.restore(rig_face(repaired.mesh, chosen.reference, **({"pin": pin} if pin else {}), **options))
    result = dataclasses.replace(result, timings={**before, **result.timings})
    from facerig.outputs.export import unit_warning

    if (unit := unit_warning(mesh)) is not None:
        result = dataclasses.replace(result, warnings=(*result.warnings, unit))
    if chosen.candidates:
        result = dataclasses.replace(result, reference_candidates=type(result.reference_candidates)(chosen.candidates))
    _log_result(result)
    extra = {
        "target_path": None if given else str(target),
        "reference_path": chosen.path,
        "repairs": repaired.repairs,
        "timings": timings,
    }
    export = {"max_influences": options.get("max_influences"), "animation": motion, "asset": asset}
    with Transaction() as stage:
        files = {"preview": preview, "review": review, "reference": chosen.reference}
        doc = _stage_rig(stage, result, outputs, report, extra, files, export)
        rigged = RiggedFile(result, chosen, doc, ())
        if also is not None:
            also(stage, rigged)
        log.info("putting %d files in place", len(stage.paths))
        written = stage.commit()
    for path in written:
        log.info("wrote %s", path)
    return dataclasses.replace(rigged, written=tuple(written))


# -- the ingest hook -------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class IngestResult:
    """What :func:`ingest` did with one asset.

    Attributes
    ----------
    path : Path
        The asset (the mesh file).
    status : {"ok", "skipped", "failed"}
        Rigged; left as it was because its inputs did not change since the outputs were written
        (``resume=True``); or not rigged (``error`` says why).
    outputs : tuple of Path
        The rigged face files (a ``.gltf`` with its ``.bin``); empty on failure.
    report : dict or None
        The rig report (``schemas/rig-report.schema.json``); None on failure.
    warnings : tuple of str
        What went less well than it should (the report's warnings).
    error : str or None
        On failure, one line naming the file and the problem.
    report_path, stamp_path : Path or None
        ``<stem>.report.json`` and ``<stem>.facerig-hash`` beside the outputs.
    review_path : Path or None
        ``<stem>.review.html`` when a review page was asked for.
    thumbnail_path : Path or None
        ``<stem>.thumbnail.png`` when a thumbnail was asked for and written (a skipped asset:
        when the run that wrote its outputs wrote one).
    inputs_hash : str or None
        The content hash of the inputs (mesh and every file it references, reference
        packages, options, formats, facerig's version).
    seconds : float
        Wall time spent on the asset.
    """

    path: Path
    status: str
    outputs: tuple[Path, ...] = ()
    report: dict | None = None
    warnings: tuple[str, ...] = ()
    error: str | None = None
    report_path: Path | None = None
    stamp_path: Path | None = None
    inputs_hash: str | None = None
    seconds: float = 0.0
    review_path: Path | None = None
    thumbnail_path: Path | None = None

    @property
    def ok(self) -> bool:
        """True unless the asset failed."""
        return self.status != "failed"

    @property
    def reference(self) -> str | None:
        """The name of the reference the rig came from."""
        return (self.report or {}).get("reference", {}).get("name")


def output_paths(path, out_dir, formats) -> tuple[list[Path], Path, Path]:
    """``(outputs, report, stamp)``: where :func:`ingest` writes the asset ``path``."""
    stem, out_dir = Path(path).stem, Path(out_dir)
    outputs = [out_dir / f"{stem}.{f}" for f in formats]
    return outputs, out_dir / f"{stem}{REPORT_SUFFIX}", out_dir / f"{stem}{STAMP_SUFFIX}"


def unit_of(path, meters_per_unit: float | None) -> float | None:
    """The unit an asset of a batch is given: ``meters_per_unit`` for a file that declares none,
    None for a glTF or USD file (they keep their own)."""
    from facerig.outputs.export import UNIT_DECLARING_SUFFIXES

    return None if Path(path).suffix.lower() in UNIT_DECLARING_SUFFIXES else meters_per_unit


def _check_call(path, out_dir, reference, formats, options) -> tuple[str, ...]:
    """The caller's mistakes, raised before the asset is touched."""
    if not isinstance(path, (str, os.PathLike)) or not isinstance(out_dir, (str, os.PathLike)):
        raise TypeError("ingest(path, out_dir, ...) takes a file path and a folder path")
    checked = check_rig_options(options)
    formats = check_formats(formats)
    if Path(out_dir).exists() and not Path(out_dir).is_dir():
        raise InputError("the output folder is a file", out_dir)
    if os.fspath(reference) != "auto":
        # an unknown name, a broken package or a shape it lacks: the same for every asset
        check_shapes(checked.shapes, resolve(reference).reference)
    return formats


def asset_record(
    path,
    reference,
    options: dict,
    formats,
    reference_info: dict | None = None,
    review: bool = False,
    meters_per_unit: float | None = None,
) -> dict:
    """The inputs record of an asset (see :mod:`facerig.io.hashing`): its files, the reference
    packages it may be rigged from, the method options (as :class:`facerig.RigOptions` holds
    them, so that a default given or left out is the same), the formats, whether a review page
    is written, the unit given for a file that declares none (only when given: the records of
    earlier runs stay current) and facerig's version.

    ``reference_info`` is :func:`reference_record` of ``reference`` when the caller has it
    already (a batch computes it once for all its assets).

    Raises
    ------
    OSError
        The mesh file cannot be read.
    InputError
        An unknown reference or a bad option.
    """
    from facerig import __version__
    from facerig.io.hashing import inputs_record

    unit = {} if meters_per_unit is None else {"meters_per_unit": float(meters_per_unit)}
    return inputs_record(
        path,
        facerig_version=__version__,
        reference=reference_info if reference_info is not None else reference_record(reference),
        options=check_rig_options(options).as_dict(),
        formats=list(formats),
        review=bool(review),
        **unit,
    )


def _failure(path, exc: BaseException, stamp, t0: float, inputs_hash=None) -> IngestResult:
    if isinstance(exc, InputError):
        message = str(exc)
    else:
        log.debug("internal error on %s", path, exc_info=exc)
        message = f"{path}: internal error: " + " ".join(f"{exc.__class__.__name__}: {exc}".split())
    seconds = time.perf_counter() - t0
    return IngestResult(Path(path), "failed", error=message, stamp_path=stamp, inputs_hash=inputs_hash, seconds=seconds)


def skipped_result(path, out_dir, formats, record: dict, t0: float | None = None) -> IngestResult | None:
    """The ``"skipped"`` result of ``path`` when its outputs in ``out_dir`` are those of the
    inputs ``record`` (see :func:`asset_record`), else None."""
    from facerig.io.hashing import read_stamp, stamp_is_current

    t0 = time.perf_counter() if t0 is None else t0
    outputs, report_path, stamp = output_paths(path, out_dir, formats)
    if not stamp_is_current(stamp, record):
        return None
    try:
        report = json.loads(report_path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    written = [stamp.parent / name for name in read_stamp(stamp)["outputs"]]
    page, thumb = (stamp.parent / f"{Path(path).stem}{suffix}" for suffix in (REVIEW_SUFFIX, THUMBNAIL_SUFFIX))
    rig_files = (*outputs, *(p for p in written if p not in (*outputs, report_path, page, thumb)))
    warnings = tuple(report.get("warnings", ()))
    seconds = time.perf_counter() - t0
    page, thumb = (p if p in written else None for p in (page, thumb))
    return IngestResult(
        Path(path),
        "skipped",
        rig_files,
        report,
        warnings,
        None,
        report_path,
        stamp,
        record["hash"],
        seconds,
        page,
        thumb,
    )


def stage_thumbnail(stage, path, result) -> Path:
    """Stage ``path``, the thumbnail of the rig ``result`` (:func:`facerig.outputs.preview.thumbnail`),
    in the transaction ``stage``."""
    from facerig.outputs.preview import thumbnail

    picture = thumbnail(result)
    return stage.write(path, lambda tmp: picture.save(tmp, format="PNG"))


def _stage_last(stage, rigged, thumb: Path | None, stamp: Path, record: dict) -> None:
    """What :func:`ingest` adds to the rig's transaction: the thumbnail when asked, then the stamp
    (last: it records every file before it)."""
    from facerig.io.hashing import stage_stamp

    if thumb is not None:
        stage_thumbnail(stage, thumb, rigged.result)
    stage_stamp(stage, stamp, record)


def ingest(
    path,
    out_dir,
    reference="auto",
    formats=("glb", "usdc"),
    *,
    resume: bool = False,
    review: bool = False,
    thumbnail: bool = False,
    meters_per_unit: float | None = None,
    **options,
) -> IngestResult:
    """Rig the asset ``path`` into the folder ``out_dir``; never raises for a bad asset.

    Writes ``<stem>.<format>`` for each of ``formats``, ``<stem>.report.json`` (the rig report)
    and, last, ``<stem>.facerig-hash`` (a JSON record of the content hash of every input and
    of the files written), all through one transaction: on a failure nothing in ``out_dir``
    changes.

    Parameters
    ----------
    path : path-like
        The mesh file (OBJ, PLY, STL, OFF, glTF/GLB, USD).
    out_dir : path-like
        The folder to write into (made if needed).
    reference : str or path-like
        A registered name, a package directory, or ``"auto"`` (default).
    formats : iterable of str or str
        Output formats by suffix (``("glb", "usdc")``, or ``"glb,usdc"``).
    resume : bool
        When True, an asset whose inputs did not change since the outputs in ``out_dir`` were
        written (and whose outputs are still as written) is not rigged again: status
        ``"skipped"``.
    review : bool
        Also write ``<stem>.review.html``, the rig's review page
        (:func:`facerig.outputs.review.write_review`).
    thumbnail : bool
        Also write ``<stem>.thumbnail.png``, a small front view with the weights painted on
        (:func:`facerig.outputs.preview.thumbnail`; what a batch's index page shows). It is no
        input of the rig: a resumed asset is skipped whether or not its outputs have one.
    meters_per_unit : float, optional
        The unit of a file that declares none (:func:`rig_file`); a glTF or USD file keeps its
        own (a batch of mixed formats gives one unit for its OBJ, PLY, STL and OFF files).
    **options
        Method options of :func:`facerig.rig_face` (``resolution``, ``facing``, ``up``,
        ``max_influences``, ``framing``, ...).

    Returns
    -------
    IngestResult
        ``status`` ``"ok"``, ``"skipped"`` or ``"failed"`` (then ``error`` names the file and
        the problem). Anything the asset causes, even a bug of facerig's, is a failed result.

    Raises
    ------
    TypeError
        An unknown method option, or paths of the wrong type.
    InputError
        An unknown format, a reference that cannot be loaded, or ``out_dir`` is a file: the
        call itself is wrong, whatever the asset.
    """
    t0 = time.perf_counter()
    formats = _check_call(path, out_dir, reference, formats, options)
    meters_per_unit = unit_of(path, meters_per_unit)
    outputs, report_path, stamp = output_paths(path, out_dir, formats)
    page = Path(out_dir) / f"{Path(path).stem}{REVIEW_SUFFIX}" if review else None
    thumb = Path(out_dir) / f"{Path(path).stem}{THUMBNAIL_SUFFIX}" if thumbnail else None
    record = None
    try:
        record = asset_record(path, reference, options, formats, review=review, meters_per_unit=meters_per_unit)
        skipped = skipped_result(path, out_dir, formats, record, t0) if resume else None
        if skipped is not None:
            return skipped
        rigged = rig_file(
            path,
            outputs,
            report_path,
            reference=reference,
            review=page,
            also=lambda stage, rigged: _stage_last(stage, rigged, thumb, stamp, record),
            meters_per_unit=meters_per_unit,
            **options,
        )
    except Exception as exc:  # a bad asset, or a bug it triggers: that asset fails, the caller goes on
        return _failure(path, exc, stamp, t0, record and record["hash"])
    extras = [p for p in rigged.written if p not in (*outputs, report_path, stamp, page, thumb)]  # a .gltf's .bin
    rig_files = tuple(p for p in [*outputs, *extras] if p in rigged.written)
    return IngestResult(
        Path(path),
        "ok",
        rig_files,
        rigged.report,
        tuple(rigged.result.warnings),
        None,
        report_path,
        stamp,
        record["hash"],
        time.perf_counter() - t0,
        page,
        thumb,
    )
