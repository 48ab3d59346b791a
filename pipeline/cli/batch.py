"""``facerig batch``: rig many faces, resume where a run stopped, spread the work over processes
or a Dask cluster (see :mod:`facerig.batch`).

Exit codes: 0 every asset ``ok`` or ``skipped``; 3 the batch ran but some assets failed (each
in ``DST/summary.json``); 2 a bad invocation (no sources, an unknown format, ...), found before
any asset is rigged; 1 an internal error.

On a terminal a progress bar (tqdm) shows the counts, the current asset and the time left;
when stdout is not a terminal, one plain line per asset. At the end, a table of every asset.
``-q`` prints nothing but errors.
"""

from __future__ import annotations

import contextlib
import logging
import sys

from facerig.batch.runner import Progress
from facerig.cli.common import positive_int, say

log = logging.getLogger(__name__)

DEFAULT_FORMATS = "glb,usdc"


def _entry_line(entry: dict, done: int, total: int) -> str:
    width = len(str(total))
    head = f"[{done:>{width}}/{total}] {entry['status']:<7} {entry['source']}"
    if entry["status"] == "failed":
        return f"{head}: {entry['error']}"
    q = entry["quality"] or {}
    notes = [entry["reference"] or "?", f"{q.get('landmarks')} landmarks", f"{entry['seconds']:.2f} s"]
    warnings = entry["warnings"]
    if warnings:
        notes.append(f"{len(warnings)} warning{'s' * (len(warnings) > 1)}: {'; '.join(warnings)}")
    return f"{head} ({', '.join(notes)})"


class CommandLineProgress(Progress):
    """A tqdm progress bar on a terminal, else one line per asset; nothing with ``quiet``."""

    def __init__(self, quiet: bool = False, stream=None):
        self.stream = stream or sys.stdout
        self.quiet = quiet
        self.tty = bool(getattr(self.stream, "isatty", lambda: False)())
        self.bar = None
        self.total = self.done = 0
        self.counts = {"ok": 0, "skipped": 0, "failed": 0}

    def planned(self, total: int, skipped: int) -> None:
        self.total = total
        if self.tty and not self.quiet:
            from tqdm import tqdm

            self.bar = tqdm(total=total, initial=skipped, unit="asset", file=self.stream, dynamic_ncols=True)
            self._describe()

    def _describe(self) -> None:
        c = self.counts
        self.bar.set_description_str(f"ok {c['ok']} skipped {c['skipped']} failed {c['failed']}", refresh=False)

    def started(self, asset) -> None:
        if self.bar is not None:
            self.bar.set_postfix_str(asset.source)

    def finished(self, entry: dict) -> None:
        self.done += 1
        self.counts[entry["status"]] += 1
        if self.quiet:
            return
        if self.bar is None:
            print(_entry_line(entry, self.done, self.total), file=self.stream, flush=True)
            return
        if entry["status"] == "failed":
            self.bar.write(_entry_line(entry, self.done, self.total), file=self.stream)
        self._describe()
        self.bar.set_postfix_str(entry["source"], refresh=False)
        if entry["status"] != "skipped":  # the skipped ones are the bar's starting count
            self.bar.update(1)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()
            self.bar = None


@contextlib.contextmanager
def _rig_warnings_in_the_lines(args):
    """Each asset's rig warnings are shown with the asset (in its line and the summary), not
    as log records that do not say which asset they are about; ``-v`` shows the records too."""
    logger = logging.getLogger("facerig.ingest")
    old = logger.level
    if not args.verbose:
        logger.setLevel(logging.ERROR)
    try:
        yield
    finally:
        logger.setLevel(old)


def cmd_batch(args) -> int:
    from facerig.batch.runner import INDEX_NAME, SUMMARY_NAME, run_batch
    from facerig.batch.summary import exit_code, table_lines
    from facerig.cli.main import _rig_kwargs
    from facerig.outputs.export import parse_units

    progress = CommandLineProgress(quiet=args.quiet)
    try:
        with _rig_warnings_in_the_lines(args):
            summary = run_batch(
                args.sources,
                args.out,
                reference=args.reference,
                formats=args.format,
                workers=args.workers,
                scheduler=args.scheduler,
                force=args.force,
                review=args.review,
                options=_rig_kwargs(args),
                progress=progress,
                meters_per_unit=None if args.units is None else parse_units(args.units),
            )
    finally:
        progress.close()
    dst = summary["destination"]
    say(args, *table_lines(summary), f"summary: {dst}/{SUMMARY_NAME}, index: {dst}/{INDEX_NAME}")
    return exit_code(summary)


def register(sub) -> None:
    """Add the ``batch`` command to ``sub``."""
    from facerig.cli.main import _add_rig_options
    from facerig.cli.references import add_reference_argument

    p = sub.add_parser(
        "batch",
        help="rig many faces (files, folders, manifests); a rerun skips what did not change",
        description="Rig every face of SRC (mesh files, folders searched recursively, manifests: a .txt list of "
        "paths or a .json list with per-asset options) into DST, which mirrors the sources' layout: "
        "DST/<folder>/<stem>.<format> and <stem>.report.json, and DST/summary.json for the whole batch. "
        "An asset whose inputs did not change since its outputs were written is skipped. "
        "Exit 0: every asset ok or skipped; 3: some failed; 2: bad invocation; 1: internal error.",
    )
    p.add_argument("sources", nargs="*", metavar="SRC", help="mesh files, folders and manifests (.txt, .json)")
    p.add_argument("--out", required=True, metavar="DST", help="output folder")
    add_reference_argument(p)
    p.add_argument(
        "--format",
        default=DEFAULT_FORMATS,
        metavar="LIST",
        help="output formats, comma separated (glb, gltf, usda, usdc, usdz, or a plugin's)",
    )
    p.add_argument(
        "--workers", type=positive_int, default=1, metavar="N", help="assets rigged at once (processes by default)"
    )
    p.add_argument(
        "--scheduler",
        default=None,
        metavar="local|processes|tcp://HOST:PORT",
        help="where to rig: this process, local processes (the default for --workers N > 1), or the Dask "
        "scheduler at HOST:PORT (pip install 'facerig[dask]'; the workers must see SRC and DST at the same paths)",
    )
    p.add_argument("--force", action="store_true", help="rig every asset again, even the unchanged ones")
    p.add_argument(
        "--units",
        metavar="UNIT",
        help="the unit of the assets whose files declare none (OBJ, PLY, STL, OFF): m, cm, mm, in, ft or metres "
        "per unit (default: cm); glTF and USD assets keep their own",
    )
    p.add_argument(
        "--review",
        action="store_true",
        help="also write each asset's review page (<stem>.review.html, a 3D viewer), linked from DST/index.html",
    )
    _add_rig_options(p)
    p.set_defaults(func=cmd_batch)
