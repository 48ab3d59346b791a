"""``facerig validate FILE [--json]``: the command line of :mod:`facerig.outputs.validate`."""

from __future__ import annotations

import json

from facerig.outputs.validate import validate_file


def register_cli(subparsers) -> None:
    """Add ``facerig validate FILE [--json]`` (exit 0 valid, 1 invalid; bad input raises
    :class:`InputError`, which the CLI turns into exit 2)."""
    p = subparsers.add_parser(
        "validate",
        help="validate an exported rig (USD or glTF) with every validator available",
        description="Validate a .usda/.usdc/.usdz/.glb/.gltf file: the format's own validators "
        "that this machine has, facerig's skin checks and a skinning check. "
        "Exit 0 when valid, 1 when not, 2 on bad input.",
    )
    p.add_argument("file", help="the file to validate")
    p.add_argument("--json", action="store_true", help="print the report as JSON")
    p.set_defaults(func=run_cli)


def run_cli(args) -> int:
    """Handler of ``facerig validate``: print the report, return the exit code."""
    rep = validate_file(args.file)
    print(json.dumps(rep.to_dict(), indent=1) if args.json else rep.summary())
    return 0 if rep.ok else 1
