"""The ``facerig`` command line.

Exit codes: 0 success, 2 bad input (one line naming the file and the problem, nothing
written), 1 internal error.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import os
import sys
import time
from pathlib import Path

from facerig import __version__
from facerig.errors import FacerigError, InputError


def _add_rig_options(p: argparse.ArgumentParser) -> None:
    g = p.add_argument_group("method options")
    g.add_argument("--resolution", type=int, default=512, help="depth image size in pixels (default 512)")
    g.add_argument(
        "--facing",
        default=None,
        help="axis the target face looks along: +z (default), -z, +x, -x, +y, -y; "
        "a USD file that declares Z up defaults to -y",
    )
    g.add_argument("--up", default=None, help="the target's up axis (default +y, or +z for Z-up USD files)")
    g.add_argument(
        "--max-influences",
        type=int,
        default=8,
        help="joints per vertex at most (default 8; 4 for engines that read one JOINTS/WEIGHTS set)",
    )
    g.add_argument(
        "--framing",
        choices=("face", "bbox"),
        default="face",
        help="frame the depth images by the face found in them (default) or by the bounding box (the paper)",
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
        help="weight interpolation: barycentric (default) or idw",
    )
    g.add_argument("--sequence", default=None, help="descriptor sequence, e.g. 'gaussian:0.1,laplacian_gaussian:0.03'")


def _rig_kwargs(args) -> dict:
    kw = dict(
        resolution=args.resolution,
        facing=args.facing,
        up=args.up,
        max_influences=args.max_influences,
        framing=args.framing,
        projection=args.projection,
        weight_method=args.weight_method,
    )
    if args.sequence:
        kw["sequence"] = args.sequence
    return kw


def resolve_reference(spec: str, target=None, facing=None, up=None):
    """A reference from a package path, a registered name (``human``, ``human:artist``), or
    ``auto``.

    Returns ``(reference, path_or_None, candidates)``; ``candidates`` lists every reference's
    score when ``auto`` chose.
    """
    from facerig.references.registry import resolve_reference as registry_resolve

    spec = str(spec)
    reference, selection = registry_resolve(spec, target, facing=facing, up=up)
    path = str(reference.path) if reference.path is not None else None
    return reference, path, ([] if selection is None else selection.as_dict()["candidates"])


def _write_outputs(result, outputs, report_path, report_extra: dict, max_influences=None, animation=None) -> list:
    """Write every output, then the report; on any failure remove what this run wrote."""
    from facerig.io.atomic import atomic_write_text

    written = []
    try:
        for out in outputs:
            from facerig.outputs.export import export_rig

            written.extend(Path(w) for w in export_rig(result, out, max_influences=max_influences, animation=animation))
        if report_path:
            from facerig.report import build_report

            report = build_report(result, outputs=[str(o) for o in outputs], **report_extra)
            atomic_write_text(report_path, json.dumps(report, indent=1) + "\n")
            written.append(Path(report_path))
    except BaseException:
        for w in written:
            w.unlink(missing_ok=True)
        raise
    return written


def _write_preview(result, path) -> None:
    from facerig.io.atomic import atomic_write
    from facerig.outputs.preview import preview_rig

    if Path(path).suffix.lower() != ".png":
        raise InputError("the preview is a PNG picture: give a .png file name", path)
    picture = preview_rig(result)
    atomic_write(path, lambda tmp: picture.save(tmp, format="PNG"))


def cmd_rig(args) -> int:
    from facerig.cli.references import read_feature_points
    from facerig.method.load import load_mesh
    from facerig.rig import rig_face

    if not args.report and not args.out:
        raise InputError("nothing to write: give --report REPORT.json and/or --out FILE")
    target = load_mesh(args.target)
    reference, ref_path, candidates = resolve_reference(args.reference, target, args.facing, args.up)
    pin = read_feature_points(args.pin) if args.pin else None
    animation = None
    if args.animation:
        from facerig.skinning.animation import load_animation

        animation = load_animation(args.animation)
        unknown = sorted(set(animation.joint_names) - set(reference.joint_names))
        if unknown:
            raise InputError(f"animates joints the reference does not have: {unknown}", args.animation)
        if not args.out:
            raise InputError("an animation is written into the --out files: give at least one --out", args.animation)
    result = rig_face(target, reference, pin=pin, **_rig_kwargs(args))
    if candidates:
        object.__setattr__(result, "reference_candidates", candidates)
    _write_outputs(
        result,
        args.out or [],
        args.report,
        {"target_path": str(args.target), "reference_path": ref_path},
        max_influences=args.max_influences,
        animation=animation,
    )
    if args.preview:
        _write_preview(result, args.preview)
    for w in result.warnings:
        print(f"warning: {w}", file=sys.stderr)
    print(
        f"rigged {args.target}: {len(result.feature_points)} feature points, {len(result.landmarks)} landmarks, "
        f"{sum(result.timings.values()):.2f} s"
    )
    return 0


def cmd_demo(args) -> int:
    from facerig.io.resources import data_dir
    from facerig.method.load import load_mesh
    from facerig.rig import rig_face

    out = Path(args.out)
    t0 = time.perf_counter()
    reference, ref_path, _ = resolve_reference(args.reference)
    sample = data_dir("samples") / "face.ply"
    target = dataclasses.replace(
        load_mesh(sample), meters_per_unit=1.0, source="built-in sample face (MakeHuman, CC0, re-meshed)"
    )
    result = rig_face(target, reference, **_rig_kwargs(args))
    from facerig.outputs.export import known_suffixes

    suffixes = [s for s in (".glb", ".usda", ".usdc") if s in known_suffixes()]
    outputs = [out / f"face{s}" for s in suffixes]
    _write_outputs(
        result,
        outputs,
        out / "report.json",
        {"target_path": None, "reference_path": ref_path},
        max_influences=args.max_influences,
    )
    _write_preview(result, out / "preview.png")
    outputs.append(out / "preview.png")
    print(
        f"facerig demo: rigged the built-in sample face ({target.n_vertices} vertices) from reference "
        f"'{reference.name}' in {time.perf_counter() - t0:.2f} s"
    )
    print(f"  {len(result.landmarks)} landmarks, {len(result.feature_points)} feature points, {result.n_joints} joints")
    for o in outputs + [out / "report.json"]:
        print(f"  wrote {o}")
    for w in result.warnings:
        print(f"  warning: {w}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="facerig",
        description="Rig a face mesh automatically by transferring a rigged reference face (feature points as joints "
        "plus linear-blend-skinning weights), and write UsdSkel / glTF skins.",
    )
    parser.add_argument("--version", action="version", version=f"facerig {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")

    p = sub.add_parser("rig", help="rig a target face from a reference", description="Rig TARGET from a reference rig.")
    p.add_argument("target", help="target face mesh: OBJ, PLY, STL, OFF, glTF/GLB or USD (usda/usdc/usdz)")
    from facerig.cli.references import add_reference_argument

    add_reference_argument(p)
    p.add_argument("--report", help="write the rig report (JSON) here")
    p.add_argument(
        "--out", action="append", help="write the rigged face here (repeatable; the suffix picks the format)"
    )
    p.add_argument("--pin", help='JSON {"feature_points": {name: [x, y, z]}}: feature points fixed where given')
    p.add_argument(
        "--animation",
        help="joint animation tracks (animation.json, schemas/animation.schema.json) to write into the outputs",
    )
    p.add_argument("--preview", help="write a preview picture (PNG: front and side, feature points and weights)")
    _add_rig_options(p)
    p.set_defaults(func=cmd_rig)

    p = sub.add_parser(
        "demo",
        help="rig the built-in sample face with the built-in reference",
        description="Rig the built-in sample face with the built-in reference and write every output format.",
    )
    p.add_argument("--out", default="facerig-demo", help="output directory (default ./facerig-demo)")
    p.add_argument("--reference", default="human", help="reference to use (default: the built-in human)")
    _add_rig_options(p)
    p.set_defaults(func=cmd_demo)

    for module in ("facerig.cli.validate", "facerig.cli.references"):
        try:
            mod = __import__(module, fromlist=["register_cli"])
        except ImportError:
            continue
        mod.register_cli(sub)
    return parser


def main(argv=None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        code = int(args.func(args) or 0)
        sys.stdout.flush()  # a closed pipe shows here, inside the handlers below
        return code
    except InputError as exc:
        print(f"facerig: error: {exc}", file=sys.stderr)
        return 2
    except FacerigError as exc:
        print(f"facerig: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:
        # the reader of our output went away (``facerig ... | head``): stop quietly, like other
        # command-line tools; the outputs themselves were already written atomically
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 141
    except Exception as exc:  # a bug: say so on one line, exit 1
        print(f"facerig: internal error: {exc.__class__.__name__}: {exc}", file=sys.stderr)
        if "--debug" in (argv or sys.argv):
            raise
        return 1


if __name__ == "__main__":
    sys.exit(main())
