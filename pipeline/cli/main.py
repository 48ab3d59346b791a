"""The ``facerig`` command line.

Exit codes: 0 success (``validate``: the file is valid), 1 internal error (``validate``: the
file is invalid), 2 bad input (one line naming the file and the problem, nothing written), 130
interrupted (Ctrl-C), 143 terminated (SIGTERM), 141 the reader of the output went away. An
interrupted or terminated run leaves every existing file as it was (see
:class:`facerig.io.atomic.Transaction`).

Messages: a command's summary goes to stdout (``-q`` silences it); warnings, errors and the log
go to stderr. The library logs through ``logging.getLogger("facerig")`` and never prints;
:func:`main` shows that logger's records on stderr from WARNING on (ERROR with ``-q``, INFO with
``-v``, DEBUG with ``-vv``).
"""

from __future__ import annotations

import argparse
import contextlib
import dataclasses
import logging
import os
import sys
import time
import traceback
from pathlib import Path

from facerig import __version__, interrupts
from facerig.cli import animate, batch, references, review, validate
from facerig.cli.common import AXIS_HELP, CommandParser, positive_int, say, unit_float
from facerig.confidence import MIN_CONFIDENCE, WARN_CONFIDENCE
from facerig.errors import FacerigError, InputError

#: :data:`facerig.method.load.DEFAULT_MAX_TRIANGLES` (not imported: the loaders load numpy and
#: trimesh, and the command line checks its arguments before it loads anything heavy).
DEFAULT_MAX_TRIANGLES = 5_000_000

log = logging.getLogger(__name__)

#: ``--method``: the defaults, or the paper's variant of the method.
METHODS = ("default", "paper")

#: The rig files ``facerig demo`` writes (those of them whose exporter the installation has).
DEMO_SUFFIXES = (".glb", ".usda", ".usdc")


def _add_rig_options(p: CommandParser) -> None:
    g = p.add_argument_group("method options")
    g.add_argument(
        "--resolution", type=positive_int, default=512, metavar="N", help="depth image size in pixels (at least 32)"
    )
    g.add_argument(
        "--facing",
        default="auto",
        metavar="AXIS",
        help=f"axis the target face looks along: {AXIS_HELP}, or auto: the pose (any rotation) is found from the "
        "geometry",
    )
    g.add_argument(
        "--up",
        default="auto",
        metavar="AXIS",
        help="the target's up axis, or auto (with one axis given, the other follows the file's up axis)",
    )
    g.add_argument(
        "--min-confidence",
        type=unit_float,
        default=MIN_CONFIDENCE,
        metavar="C",
        help="refuse a rig whose overall confidence is below C (0 to 1; 0 keeps every rig); below "
        f"{WARN_CONFIDENCE} it is kept with a warning",
    )
    g.add_argument(
        "--max-influences",
        type=positive_int,
        default=8,
        metavar="N",
        help="joints per vertex at most; 4 for engines that read one JOINTS/WEIGHTS set",
    )
    g.add_argument(
        "--method",
        choices=METHODS,
        default="default",
        help="default: face framing, 3D RBF feature points and dense refinement; paper: the paper's "
        "variant (bounding-box framing, 2D RBF feature points, no refinement)",
    )
    g.add_argument(
        "--refine",
        action=argparse.BooleanOptionalAction,
        default=None,
        help="refine the registration densely by non-rigid ICP (default: on, off with --method paper)",
    )
    g.add_argument(
        "--framing",
        choices=("face", "bbox"),
        default=None,
        help="frame the depth images by the face found in them (default), or by the bounding box "
        "(the paper; the default with --method paper)",
    )
    g.add_argument(
        "--projection",
        choices=("closest", "spherical"),
        default="closest",
        help="how target vertices land on the reference in the dense step",
    )
    g.add_argument(
        "--weights",
        dest="weight_method",
        default="barycentric",
        metavar="METHOD",
        help="weight interpolation: barycentric, idw, or a plugin's method",
    )
    g.add_argument(
        "--sequence",
        default=None,
        metavar="SPEC",
        help="descriptor sequence, e.g. 'gaussian:0.1,laplacian_gaussian:0.03' (default: the built-in one)",
    )
    g.add_argument(
        "--shapes",
        default="all",
        metavar="all|none|LIST",
        help="expression shapes to transfer: all (default), none, or names such as jawOpen,eyeBlinkLeft",
    )
    g.add_argument(
        "--shape-method",
        choices=("deformation", "copy"),
        default="deformation",
        help="deformation transfer (default) or plain barycentric delta copy",
    )


def _rig_kwargs(args) -> dict:
    """The :class:`facerig.RigOptions` fields the method options set (the sequence only when
    given: its default is the method's)."""
    paper = args.method == "paper"
    kw = dict(
        resolution=args.resolution,
        facing=args.facing,
        up=args.up,
        min_confidence=args.min_confidence,
        warn_confidence=max(WARN_CONFIDENCE, args.min_confidence),
        max_influences=args.max_influences,
        framing=args.framing or ("bbox" if paper else "face"),
        refine=(not paper) if args.refine is None else args.refine,
        projection=args.projection,
        weight_method=args.weight_method,
        shapes=args.shapes,
        shape_method=args.shape_method,
    )
    if not getattr(args, "require_face", True):
        kw["require_face"] = False
    if args.sequence:
        kw["sequence"] = args.sequence
    if paper:
        kw["fp_transfer"] = "rbf2d"
    return kw


def cmd_rig(args) -> int:
    """``facerig rig``: every argument is checked before the work starts, and every file is
    written in one transaction (:func:`facerig.ingest.rig_file`)."""
    from facerig.ingest import rig_file
    from facerig.outputs.export import parse_units

    t0 = time.perf_counter()
    if not args.report and not args.out and not args.review:
        raise InputError("nothing to write: give --report FILE, --out FILE and/or --review PAGE.html")
    if args.animation and not args.out:
        raise InputError("an animation is written into the --out files: give at least one --out", args.animation)
    units = None if args.units is None else parse_units(args.units)
    rigged = rig_file(
        args.target,
        args.out or [],
        args.report,
        reference=args.reference,
        pin=args.pin,
        animation=args.animation,
        preview=args.preview,
        review=args.review,
        max_triangles=args.max_triangles,
        timings=not args.no_timings,
        meters_per_unit=units,
        **_rig_kwargs(args),
    )
    result = rigged.result
    say(
        args,
        f"rigged {args.target}: {len(result.feature_points)} feature points, {len(result.landmarks)} landmarks, "
        f"{time.perf_counter() - t0:.2f} s",  # from the check of the arguments to the files in place
    )
    return 0


def cmd_demo(args) -> int:
    from facerig.ingest import rig_file
    from facerig.io.resources import data_dir
    from facerig.method.load import load_mesh
    from facerig.outputs.export import known_suffixes

    out = Path(args.out)
    t0 = time.perf_counter()
    if out.exists() and not out.is_dir():
        raise InputError("exists and is not a directory: give a folder for the demo's files", out)
    sample = data_dir("samples") / "face.ply"
    target = dataclasses.replace(
        load_mesh(sample), meters_per_unit=1.0, source="built-in sample face (MakeHuman, CC0, re-meshed)"
    )
    outputs = [out / f"face{s}" for s in DEMO_SUFFIXES if s in known_suffixes()]
    rigged = rig_file(
        target,
        outputs,
        out / "report.json",
        reference=args.reference,
        preview=out / "preview.png",
        review=out / "review.html",
        timings=not args.no_timings,
        **_rig_kwargs(args),
    )
    result = rigged.result
    say(
        args,
        f"facerig demo: rigged the built-in sample face ({target.n_vertices} vertices) from reference "
        f"'{rigged.reference.reference.name}' in {time.perf_counter() - t0:.2f} s",
        f"  {len(result.landmarks)} landmarks, {len(result.feature_points)} feature points, {result.n_joints} joints",
        *(f"  wrote {o}" for o in [*outputs, out / "preview.png", out / "report.json", out / "review.html"]),
    )
    return 0


def _add_no_timings(p: CommandParser) -> None:
    p.add_argument(
        "--no-timings",
        action="store_true",
        help="write the report's timings as {} (and the shapes' seconds as 0): the same inputs and options then "
        "give the same report, byte for byte",
    )


def _register_rig(sub) -> None:
    p = sub.add_parser(
        "rig",
        help="rig a target face from a reference",
        description="Rig TARGET from a reference rig and write the rigged face, its report and a preview.",
    )
    p.add_argument(
        "target", metavar="TARGET", help="target face mesh: OBJ, PLY, STL, OFF, glTF/GLB or USD (usda/usdc/usdz)"
    )
    references.add_reference_argument(p)
    p.add_argument("--report", metavar="FILE", help="write the rig report (JSON) here")
    p.add_argument(
        "--out",
        action="append",
        metavar="FILE",
        help="write the rigged face here (repeatable; the suffix picks the format: .glb, .gltf, .usda, .usdc, .usdz)",
    )
    p.add_argument(
        "--pin", metavar="FILE", help='JSON {"feature_points": {name: [x, y, z]}}: feature points fixed where given'
    )
    p.add_argument(
        "--animation",
        metavar="FILE",
        help="joint animation tracks (animation.json, schemas/animation.schema.json) to write into the outputs",
    )
    p.add_argument(
        "--preview", metavar="FILE", help="write a preview picture (PNG: front and side, feature points and weights)"
    )
    p.add_argument(
        "--review", metavar="PAGE.html", help="write the rig's review page (one HTML file: 3D viewer, report)"
    )
    p.add_argument(
        "--no-face-check",
        dest="require_face",
        action="store_false",
        help="rig the target even when the registration finds no face in it (see 'no face found' in the README)",
    )
    p.add_argument(
        "--units",
        metavar="UNIT",
        help="the unit of a TARGET that declares none (OBJ, PLY, STL, OFF): m, cm, mm, in, ft or metres per unit "
        "(default: cm; glTF is in metres and USD says its own); the GLB is written in metres from it, the USD "
        "keeps the unit",
    )
    p.add_argument(
        "--max-triangles",
        type=positive_int,
        default=DEFAULT_MAX_TRIANGLES,
        metavar="N",
        help="refuse an asset of more triangles (peak memory grows by about 0.6 kB a triangle, 1.4 GB at 1.5M "
        "triangles: about 4 GB at the default, by that slope)",
    )
    _add_no_timings(p)
    _add_rig_options(p)
    p.set_defaults(func=cmd_rig)


def _register_demo(sub) -> None:
    p = sub.add_parser(
        "demo",
        help="rig the built-in sample face with the built-in reference",
        description="Rig the built-in sample face with the built-in reference and write it into DIR as "
        f"{', '.join(s[1:].upper() for s in DEMO_SUFFIXES)} (those the installation exports), with the report "
        "(report.json), a preview (preview.png) and the review page (review.html).",
    )
    p.add_argument("--out", default="facerig-demo", metavar="DIR", help="output directory")
    p.add_argument(
        "--reference",
        default="human",
        metavar="NAME|PATH",
        help="reference rig: a registered name (see `facerig references list`) or a package directory",
    )
    _add_no_timings(p)
    _add_rig_options(p)
    p.set_defaults(func=cmd_demo)


def build_parser() -> CommandParser:
    """The ``facerig`` parser with every command."""
    parser = CommandParser(
        prog="facerig",
        top=True,
        description="Rig a face mesh automatically by transferring a rigged reference face (feature points as joints "
        "plus linear-blend-skinning weights), and write UsdSkel / glTF skins.",
        epilog="`facerig COMMAND --help` shows a command's options. The global options may also follow the command.",
    )
    parser.add_argument("--version", action="version", version=f"facerig {__version__}")
    parser.set_defaults(func=None)
    sub = parser.add_subparsers(dest="command", title="commands", metavar="COMMAND")
    _register_rig(sub)
    _register_demo(sub)
    references.register(sub)
    validate.register(sub)
    batch.register(sub)
    review.register(sub)
    animate.register(sub)
    return parser


def _log_level(args) -> int:
    if args.quiet:
        return logging.ERROR
    return {0: logging.WARNING, 1: logging.INFO}.get(args.verbose, logging.DEBUG)


class _StderrFormatter(logging.Formatter):
    """``facerig: warning: text``: the level in lower case, as argparse writes ``error:``."""

    def format(self, record: logging.LogRecord) -> str:
        return f"facerig: {record.levelname.lower()}: {super().format(record)}"


@contextlib.contextmanager
def _log_to_stderr(level: int):
    """Show the records of the ``facerig`` logger from ``level`` on, on stderr, while inside."""
    logger = logging.getLogger("facerig")
    handler = logging.StreamHandler(sys.stderr)
    handler.setFormatter(_StderrFormatter())
    old_level = logger.level
    logger.addHandler(handler)
    logger.setLevel(level)
    try:
        yield
    finally:
        logger.removeHandler(handler)
        logger.setLevel(old_level)


def _print_error(args, line: str) -> None:
    """``line`` on stderr; with ``--debug``, after the traceback of the exception being handled."""
    if args.debug:
        traceback.print_exc()
    print(line, file=sys.stderr)


def _run(args) -> int:
    """Call the command; turn what it raises into one line on stderr and an exit code."""
    try:
        code = int(args.func(args) or 0)
        sys.stdout.flush()  # a closed pipe shows here, inside the handlers below
        return code
    except FacerigError as exc:  # InputError among them: bad input
        _print_error(args, f"facerig: error: {exc}")
        return 2
    except interrupts.Terminated:
        return 143
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:
        # the reader of our output went away (``facerig ... | head``): stop quietly, like other
        # command-line tools; the outputs themselves were already written atomically
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 141
    except Exception as exc:  # a bug: say so on one line, exit 1
        message = " ".join(f"{exc.__class__.__name__}: {exc}".split())
        hint = "" if args.debug else " (--debug shows the traceback)"
        _print_error(args, f"facerig: internal error: {message}{hint}")
        return 1


def main(argv: list[str] | None = None) -> int:
    """Run ``facerig`` on ``argv`` (default: ``sys.argv[1:]``) and return the exit code."""
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.func is None:
        parser.print_help()
        return 2
    with _log_to_stderr(_log_level(args)), interrupts.raising_on_signals():
        return _run(args)


if __name__ == "__main__":
    sys.exit(main())
