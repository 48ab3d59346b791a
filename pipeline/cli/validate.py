"""``facerig validate FILE``: check an exported rig with every validator this machine has."""

from __future__ import annotations

import json


def register(subparsers) -> None:
    """Add ``facerig validate FILE [--json] [--strict]`` to ``subparsers`` (exit 0 valid, 1 invalid; bad
    input raises :class:`facerig.errors.InputError`, which the CLI turns into exit 2)."""
    p = subparsers.add_parser(
        "validate",
        help="validate an exported rig (USD or glTF) with every validator available",
        description="Validate a .usda/.usdc/.usdz/.glb/.gltf file: the format's own validators "
        "that this machine has, facerig's skin checks and a skinning check. "
        "Exit 0 when valid, 1 when not, 2 on bad input.",
    )
    p.add_argument("file", metavar="FILE", help="the file to validate")
    p.add_argument("--json", action="store_true", help="print the report as JSON")
    p.add_argument(
        "--strict",
        action="store_true",
        help="a validator that cannot run here (the Khronos glTF-Validator without Node or its npm package) "
        "makes the file invalid, instead of being reported as skipped",
    )
    p.set_defaults(func=cmd_validate)


def cmd_validate(args) -> int:
    """Print the report (even with ``--quiet``: it is what was asked for), return the exit code."""
    from facerig.outputs.validate import validate_file

    rep = validate_file(args.file, strict=args.strict)
    print(json.dumps(rep.to_dict(), indent=1) if args.json else rep.summary())
    return 0 if rep.ok else 1
