"""Run a batch: find the assets, skip the unchanged ones, rig the rest, write the summary."""

from __future__ import annotations

import json
import logging
import os
import time
from dataclasses import dataclass
from pathlib import Path

from facerig import __version__
from facerig.batch.sources import Asset, collect_assets
from facerig.batch.summary import SUMMARY_VERSION, asset_entry, counts_of
from facerig.errors import InputError

log = logging.getLogger(__name__)

SUMMARY_NAME = "summary.json"
INDEX_NAME = "index.html"


class Progress:
    """What a batch tells its caller while it runs (the command line shows a progress bar);
    every method does nothing here."""

    def planned(self, total: int, skipped: int) -> None:
        """The assets are known: ``total`` of them, ``skipped`` already up to date."""

    def started(self, asset: Asset) -> None:
        """``asset`` is being rigged (only known by the ``local`` scheduler)."""

    def finished(self, entry: dict) -> None:
        """An asset is done: its summary entry."""


@dataclass(frozen=True)
class _Plan:
    assets: list
    entries: dict  # index -> summary entry of the skipped assets
    jobs: list


def _check_options(options: dict) -> dict:
    from facerig.ingest import check_rig_options

    try:
        check_rig_options(options)
    except TypeError as exc:  # an unknown name
        raise InputError(str(exc)) from None
    return dict(options)


def _check_references(specs) -> dict:
    """``{spec: reference record}`` of every reference the batch names (a bad one: InputError)."""
    from facerig.ingest import reference_record

    return {spec: reference_record(spec) for spec in dict.fromkeys(specs)}


def _check_shapes(assets, reference, options: dict) -> None:
    """The expression shapes each asset asks for, against the reference it names (with ``auto``
    the rig checks them once it has chosen): a misspelt shape is a bad invocation, not a failure
    of every asset after its registration."""
    from facerig.ingest import check_rig_options, check_shapes, resolve

    asked = {}
    for asset in assets:
        spec = os.fspath(asset.reference or reference)
        if spec != "auto":
            asked[(spec, check_rig_options({**options, **dict(asset.options)}).shapes)] = None
    for spec, shapes in asked:
        check_shapes(shapes, resolve(spec).reference)


def _plan(assets, dst: Path, reference, formats, options, flags: dict, records: dict, progress: Progress) -> _Plan:
    from facerig.batch.schedulers import Job
    from facerig.ingest import asset_record, skipped_result, unit_of

    entries, jobs = {}, []
    for i, asset in enumerate(assets):
        spec = asset.reference or reference
        opts = {**options, **dict(asset.options)}
        skipped = None
        if not flags["force"]:
            try:
                unit = unit_of(asset.path, flags["meters_per_unit"])
                record = asset_record(asset.path, spec, opts, formats, records[spec], flags["review"], unit)
            except OSError:  # unreadable: rigging it says so
                record = None
            skipped = record and skipped_result(asset.path, asset.out_dir(dst), formats, record)
        if skipped:
            entries[i] = asset_entry(asset, skipped, dst)
        else:
            out_dir = str(asset.out_dir(dst))
            options_items = tuple(sorted(opts.items()))
            review, unit = flags["review"], flags["meters_per_unit"]
            jobs.append(Job(i, str(asset.path), out_dir, spec, tuple(formats), options_items, review, unit))
    progress.planned(len(assets), len(entries))
    for i in sorted(entries):
        progress.finished(entries[i])
    return _Plan(assets, entries, jobs)


def write_index(summary: dict, dst: Path) -> Path:
    """``DST/index.html``: every asset of the batch, sortable, linking to each asset's review page
    when it has one (:func:`facerig.outputs.review.write_batch_index`)."""
    from facerig.outputs.review import write_batch_index

    return write_batch_index(summary, dst / INDEX_NAME)


def _write_summary(summary: dict, dst: Path) -> Path:
    from facerig.io.atomic import atomic_write_text

    return atomic_write_text(dst / SUMMARY_NAME, json.dumps(summary, indent=1) + "\n")


def _destination(out) -> Path:
    dst = Path(os.path.abspath(Path(out).expanduser()))
    if dst.exists() and not dst.is_dir():
        raise InputError("the output folder is a file", dst)
    return dst


def _make_destination(dst: Path) -> Path:
    try:
        dst.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError(f"cannot make the output folder ({exc.strerror or exc})", dst) from None
    if not os.access(dst, os.W_OK | os.X_OK):
        raise InputError("the output folder is not writable", dst)
    return dst


def run_batch(
    sources,
    out,
    *,
    reference: str = "auto",
    formats=("glb", "usdc"),
    workers: int = 1,
    scheduler: str | None = None,
    force: bool = False,
    review: bool = False,
    options: dict | None = None,
    progress: Progress | None = None,
    meters_per_unit: float | None = None,
) -> dict:
    """Rig every asset of ``sources`` into ``out``; return the summary (also ``out/summary.json``).

    Parameters
    ----------
    sources : iterable of path-like
        Mesh files, folders (searched recursively) and manifests (see
        :mod:`facerig.batch.sources`).
    out : path-like
        The output folder; it mirrors the sources' layout: ``<relative folder>/<stem>.<format>``,
        ``<stem>.report.json`` and ``<stem>.facerig-hash`` for each asset.
    reference : str
        The reference of every asset a manifest does not give one: a name, a package path or
        ``"auto"``.
    formats : iterable of str or str
        Output formats (``("glb", "usdc")`` or ``"glb,usdc"``).
    workers : int
        Processes to rig with (``scheduler`` ``"processes"``, the default for more than one).
    scheduler : {"local", "processes", "tcp://HOST:PORT"}, optional
        Where to rig (see :mod:`facerig.batch.schedulers`).
    force : bool
        Rig every asset again, even the unchanged ones.
    review : bool
        Also write each asset's review page (``<stem>.review.html``), linked from
        ``out/index.html``.
    options : dict, optional
        Method options for every asset (a JSON manifest's own options win).
    progress : Progress, optional
        Told about each asset as it finishes.
    meters_per_unit : float, optional
        The unit of the assets whose files declare none (OBJ, PLY, STL, OFF; see
        :func:`facerig.ingest.rig_file`); a glTF or USD asset keeps its own.

    Returns
    -------
    dict
        The summary (``schemas/batch-summary.schema.json``).

    Raises
    ------
    InputError
        A bad invocation, found before any asset is rigged: no or unknown sources, a bad
        manifest, an unknown format, option or reference, an output folder that cannot be
        written, a Dask scheduler that cannot be reached.
    """
    from facerig.batch.schedulers import make_scheduler
    from facerig.ingest import check_formats

    t0 = time.perf_counter()
    progress = progress or Progress()
    formats = check_formats(formats)
    options = _check_options(options or {})
    engine = make_scheduler(scheduler, workers)
    dst = _destination(out)
    assets = collect_assets(sources, dst)
    records = _check_references(a.reference or reference for a in assets)
    _check_shapes(assets, reference, options)
    with engine:
        _make_destination(dst)
        flags = {"force": bool(force), "review": bool(review), "meters_per_unit": meters_per_unit}
        plan = _plan(assets, dst, reference, formats, options, flags, records, progress)
        entries = dict(plan.entries)
        started = (lambda job: progress.started(assets[job.index])) if plan.jobs else None
        for job, result in engine.run(plan.jobs, started):
            entries[job.index] = asset_entry(assets[job.index], result, dst)
            progress.finished(entries[job.index])
    ordered = [entries[i] for i in range(len(assets))]
    summary = {
        "summary_version": SUMMARY_VERSION,
        "facerig_version": __version__,
        "destination": str(dst),
        "sources": [str(Path(os.path.abspath(s))) for s in sources],
        "reference": str(reference),
        "formats": list(formats),
        "options": options,
        "scheduler": engine.name,
        "workers": engine.workers,
        "force": bool(force),
        "review": bool(review),
        **({} if meters_per_unit is None else {"meters_per_unit": float(meters_per_unit)}),
        "counts": counts_of(ordered),
        "seconds": round(time.perf_counter() - t0, 3),
        "assets": ordered,
    }
    _write_summary(summary, dst)
    write_index(summary, dst)
    return summary
