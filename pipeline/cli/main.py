"""The ``facerig`` command line.

Exit codes: 0 success (``validate``: the file is valid), 1 internal error (``validate``: the
file is invalid), 2 bad input (one line naming the file and the problem, nothing written), 130
interrupted, 141 the reader of the output went away.

Messages: a command's summary goes to stdout (``-q`` silences it); warnings, errors and the log
go to stderr. The library logs through ``logging.getLogger("facerig")`` and never prints;
:func:`main` shows that logger's records on stderr from WARNING on (ERROR with ``-q``, INFO with
``-v``, DEBUG with ``-vv``).
"""

from __future__ import annotations

import contextlib
import dataclasses
import json
import logging
import os
import sys
import time
import traceback
from pathlib import Path

from facerig import __version__
from facerig.cli import references, review, validate
from facerig.cli.common import AXIS_HELP, CommandParser, positive_int, say, unit_float
from facerig.confidence import MIN_CONFIDENCE, WARN_CONFIDENCE
from facerig.errors import FacerigError, InputError

log = logging.getLogger(__name__)


def _add_rig_options(p: CommandParser) -> None:
    g = p.add_argument_group("method options")
    g.add_argument("--resolution", type=positive_int, default=512, metavar="N", help="depth image size in pixels")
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
        "--framing",
        choices=("face", "bbox"),
        default="face",
        help="frame the depth images by the face found in them, or by the bounding box (the paper)",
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
    kw = dict(
        resolution=args.resolution,
        facing=args.facing,
        up=args.up,
        min_confidence=args.min_confidence,
        warn_confidence=max(WARN_CONFIDENCE, args.min_confidence),
        max_influences=args.max_influences,
        framing=args.framing,
        projection=args.projection,
        weight_method=args.weight_method,
        shapes=args.shapes,
        shape_method=args.shape_method,
    )
    if args.sequence:
        kw["sequence"] = args.sequence
    return kw


def _reference_for(spec: str, target=None, facing=None, up=None):
    """The reference for ``--reference spec``: a package path, a registered name (``human``,
    ``human:artist``) or ``auto`` (chosen for ``target``; with ``auto`` axes, for the target
    turned into its pose, :func:`facerig.rig.posed_target`).

    Returns ``(reference, path_or_None, candidates)``; ``candidates`` lists every reference's
    score when ``auto`` chose (see :func:`facerig.references.registry.resolve_reference`).
    """
    from facerig.references.registry import resolve_reference

    if target is not None and str(spec) == "auto" and (facing == "auto" or up == "auto"):
        from facerig.options import RigOptions
        from facerig.rig import posed_target

        target = posed_target(target, RigOptions(facing=facing, up=up))
        facing, up = "+z", "+y"
    reference, selection = resolve_reference(str(spec), target, facing=facing, up=up)
    path = str(reference.path) if reference.path is not None else None
    log.info("reference '%s' (%s)", reference.name, path or "built-in")
    if selection is None:
        return reference, path, []
    candidates = selection.as_dict()["candidates"]
    log.info("chosen among %d references: %s", len(candidates), ", ".join(c["name"] for c in candidates))
    return reference, path, candidates


def _read_animation(path, reference, outputs):
    """The joint animation in ``path``, checked against the reference and the outputs."""
    from facerig.skinning.animation import load_animation

    animation = load_animation(path)
    unknown = sorted(set(animation.joint_names) - set(reference.joint_names))
    if unknown:
        raise InputError(f"animates joints the reference does not have: {unknown}", path)
    if not outputs:
        raise InputError("an animation is written into the --out files: give at least one --out", path)
    return animation


def _log_result(result) -> None:
    """The rig's warnings, how long each step took (``-v``) and the options used (``-vv``)."""
    for warning in result.warnings:
        log.warning("%s", warning)
    log.info("steps: %s", ", ".join(f"{step} {s:.2f} s" for step, s in result.timings.items()))
    log.debug("options: %s", result.options)


def _write_outputs(
    result, outputs, report_path, report_extra: dict, max_influences=None, animation=None, review=None
) -> list:
    """Write every output, then the report and the review page (``review``: ``(PAGE, reference)``);
    on any failure remove what this run wrote."""
    from facerig.io.atomic import atomic_write_text
    from facerig.outputs.export import export_rig
    from facerig.report import build_report

    written = []
    try:
        for out in outputs:
            written.extend(Path(w) for w in export_rig(result, out, max_influences=max_influences, animation=animation))
        report = build_report(result, outputs=[str(o) for o in outputs], **report_extra)
        if report_path:
            atomic_write_text(report_path, json.dumps(report, indent=1) + "\n")
            written.append(Path(report_path))
        if review:
            from facerig.outputs.review import write_review

            page, reference = review
            kw = dict(report=report, reference=reference, max_influences=max_influences, animation=animation)
            written.append(write_review(result, page, **kw))
    except BaseException:
        for w in written:
            w.unlink(missing_ok=True)
        raise
    for w in written:
        log.info("wrote %s", w)
    return written


def _check_preview_path(path) -> None:
    if Path(path).suffix.lower() != ".png":
        raise InputError("the preview is a PNG picture: give a .png file name", path)


def _write_preview(result, path) -> None:
    from facerig.io.atomic import atomic_write
    from facerig.outputs.preview import preview_rig

    picture = preview_rig(result)
    atomic_write(path, lambda tmp: picture.save(tmp, format="PNG"))
    log.info("wrote %s", path)


def cmd_rig(args) -> int:
    from facerig.method.load import load_mesh
    from facerig.rig import rig_face

    if not args.report and not args.out and not args.review:
        raise InputError("nothing to write: give --report FILE, --out FILE and/or --review PAGE.html")
    if args.preview:
        _check_preview_path(args.preview)
    if args.review:
        from facerig.outputs.review import check_page_path

        check_page_path(args.review)
    target = load_mesh(args.target)
    log.info("target %s: %d vertices, %d triangles", args.target, target.n_vertices, target.n_triangles)
    reference, ref_path, candidates = _reference_for(args.reference, target, args.facing, args.up)
    pin = references.read_feature_points(args.pin) if args.pin else None
    animation = _read_animation(args.animation, reference, args.out) if args.animation else None
    result = rig_face(target, reference, pin=pin, **_rig_kwargs(args))
    if candidates:
        result = dataclasses.replace(result, reference_candidates=tuple(candidates))
    _log_result(result)
    _write_outputs(
        result,
        args.out or [],
        args.report,
        {"target_path": str(args.target), "reference_path": ref_path},
        max_influences=args.max_influences,
        animation=animation,
        review=(args.review, reference) if args.review else None,
    )
    if args.preview:
        _write_preview(result, args.preview)
    say(
        args,
        f"rigged {args.target}: {len(result.feature_points)} feature points, {len(result.landmarks)} landmarks, "
        f"{sum(result.timings.values()):.2f} s",
    )
    return 0


def cmd_demo(args) -> int:
    from facerig.io.resources import data_dir
    from facerig.method.load import load_mesh
    from facerig.outputs.export import known_suffixes
    from facerig.rig import rig_face

    out = Path(args.out)
    t0 = time.perf_counter()
    reference, ref_path, _ = _reference_for(args.reference)
    sample = data_dir("samples") / "face.ply"
    target = dataclasses.replace(
        load_mesh(sample), meters_per_unit=1.0, source="built-in sample face (MakeHuman, CC0, re-meshed)"
    )
    result = rig_face(target, reference, **_rig_kwargs(args))
    _log_result(result)
    outputs = [out / f"face{s}" for s in (".glb", ".usda", ".usdc") if s in known_suffixes()]
    _write_outputs(
        result,
        outputs,
        out / "report.json",
        {"target_path": None, "reference_path": ref_path},
        max_influences=args.max_influences,
        review=(out / "review.html", reference),
    )
    _write_preview(result, out / "preview.png")
    say(
        args,
        f"facerig demo: rigged the built-in sample face ({target.n_vertices} vertices) from reference "
        f"'{reference.name}' in {time.perf_counter() - t0:.2f} s",
        f"  {len(result.landmarks)} landmarks, {len(result.feature_points)} feature points, {result.n_joints} joints",
        *(f"  wrote {o}" for o in [*outputs, out / "preview.png", out / "report.json", out / "review.html"]),
    )
    return 0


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
    _add_rig_options(p)
    p.set_defaults(func=cmd_rig)


def _register_demo(sub) -> None:
    p = sub.add_parser(
        "demo",
        help="rig the built-in sample face with the built-in reference",
        description="Rig the built-in sample face with the built-in reference and write every output format, "
        "the report and a preview into DIR.",
    )
    p.add_argument("--out", default="facerig-demo", metavar="DIR", help="output directory")
    p.add_argument(
        "--reference",
        default="human",
        metavar="NAME|PATH",
        help="reference rig: a registered name (see `facerig references list`) or a package directory",
    )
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
    review.register(sub)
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
    with _log_to_stderr(_log_level(args)):
        return _run(args)


if __name__ == "__main__":
    sys.exit(main())
