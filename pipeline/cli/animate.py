"""``facerig animate RIG CAPTURE --out ANIM.glb|.usda|.usdc``: a rig driven by a capture."""

from __future__ import annotations

import argparse

from facerig.cli.common import say


def _number(text: str) -> float:
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, not {text!r}") from None


def register(subparsers) -> None:
    """Add ``facerig animate RIG CAPTURE --out ANIM [--fps N] [--start S --end E] [--report R]``."""
    p = subparsers.add_parser(
        "animate",
        help="animate a rig facerig wrote from a capture (Live Link Face CSV, ARKit JSON, feature-point tracks)",
        description="Read a rig facerig wrote (GLB or USD) and a performance capture -- a Live Link Face CSV, an "
        "ARKit-style JSON of named weights over time, or feature-point tracks (JSON or CSV) -- and write the rig "
        "animated: shape weights, head and eye rotations on their joints, feature-point motion on the FP joints. "
        "A report (JSON) says which curves drove what and which had no target.",
    )
    p.add_argument("rig", metavar="RIG", help="the rig: .glb, .gltf, .usda, .usdc, .usdz (written by facerig)")
    p.add_argument("capture", metavar="CAPTURE", help="the capture: .csv (Live Link Face or feature points) or .json")
    p.add_argument("--out", required=True, metavar="ANIM", help="the animated rig: .glb, .gltf, .usda, .usdc, .usdz")
    p.add_argument(
        "--fps",
        type=_number,
        metavar="N",
        help="frame rate of the capture's timecodes or frame numbers (default: found from the timecodes)",
    )
    p.add_argument("--start", type=_number, metavar="S", help="first second of the capture to use")
    p.add_argument("--end", type=_number, metavar="E", help="last second of the capture to use")
    p.add_argument("--report", metavar="FILE", help="where the report goes (default: ANIM's stem + .report.json)")
    p.set_defaults(func=cmd_animate)


def cmd_animate(args) -> int:
    from facerig.animate import animate_file

    doc = animate_file(
        args.rig, args.capture, args.out, fps=args.fps, start=args.start, end=args.end, report=args.report
    )
    lines = [
        f"animated {args.rig} with {args.capture}: {doc['frames']} frames, {doc['duration_s']:.2f} s, "
        f"{_count(doc['shapes'], 'shape')} and {_count(len(doc['joints']), 'joint')} driven, {doc['seconds']:.2f} s",
        f"  wrote {doc['output']}",
    ]
    unknown = set(doc.get("unknown", ()))
    strange = "not a curve facerig knows (no ARKit name, rotation or feature point)"
    for names, what in (
        ([n for n in doc["no_target"] if n not in unknown], "with no target on this rig"),
        ([n for n in doc["no_target"] if n in unknown], strange),
    ):
        if names:
            shown = ", ".join(names[:8]) + (" ..." if len(names) > 8 else "")
            lines.append(f"  {len(names)} {what}: {shown}")
    say(args, *lines)
    return 0


def _count(n: int, noun: str) -> str:
    """``"1 shape"``, ``"2 shapes"``."""
    return f"{n} {noun}" if n == 1 else f"{n} {noun}s"
