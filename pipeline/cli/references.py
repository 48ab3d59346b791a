"""``facerig references list|author|add``: the reference registry on the command line.

Wired into the main parser by :func:`register`.
"""

from __future__ import annotations

import json
import logging
import os
import shutil
import tempfile
from pathlib import Path

from facerig.cli.common import AXIS_HELP, say
from facerig.errors import InputError
from facerig.references.pins import read_feature_points  # noqa: F401 (the pin file's reader)

log = logging.getLogger(__name__)

REFERENCE_HELP = "reference rig: a registered name (see `facerig references list`), a package directory, or auto"


def add_reference_argument(parser, default: str = "auto") -> None:
    """The ``--reference NAME|PATH|auto`` option, the same wherever a reference is taken."""
    parser.add_argument("--reference", default=default, metavar="NAME|PATH|auto", help=REFERENCE_HELP)


def register(subparsers) -> None:
    """Add the ``references`` command (with ``list``, ``author``, ``add``) to ``subparsers``."""
    p = subparsers.add_parser(
        "references",
        help="list, author and import reference rigs",
        description="The reference rigs facerig transfers from: list them, author one from a mesh and its "
        "feature points, or import a skinned rig.",
    )
    sub = p.add_subparsers(dest="references_command", metavar="{list,author,add}")
    sub.required = True
    _register_list(sub)
    _register_author(sub)
    _register_add(sub)


def _register_list(sub) -> None:
    ls = sub.add_parser(
        "list", help="the references the registry finds (built-in, entry points, FACERIG_REFERENCE_PATH)"
    )
    ls.add_argument("--json", action="store_true", help="print JSON instead of a table")
    ls.set_defaults(func=cmd_list)


def _register_author(sub) -> None:
    au = sub.add_parser(
        "author", help="make a reference from a mesh and its feature points (weights authored automatically)"
    )
    au.add_argument("mesh", metavar="MESH", help="face mesh (OBJ, PLY, STL, OFF, glTF/GLB, USD)")
    au.add_argument(
        "--feature-points",
        required=True,
        metavar="FILE",
        help='JSON {"feature_points": {"nose_tip": [x, y, z], ...}} in the mesh\'s coordinates',
    )
    au.add_argument("--name", required=True, help="the reference's name")
    au.add_argument("--kind", default="human", help="family: human, cartoon, ...")
    au.add_argument("--out", required=True, metavar="DIR", help="package directory to write")
    au.add_argument(
        "--method",
        default="biharmonic",
        choices=("biharmonic", "geodesic", "gaussian"),
        help="how the skinning weights are authored",
    )
    au.add_argument(
        "--skin-parts",
        default=None,
        metavar="PARTS",
        help="comma-separated parts skinned smoothly and imaged in the depth image (default: all)",
    )
    au.add_argument(
        "--expressions",
        metavar="DIR_OR_FILE",
        help="expression shapes: a folder of meshes of MESH's topology (one a shape, named by the file, e.g. "
        "jawOpen.obj), one such mesh, or a glTF/GLB of MESH with morph targets",
    )
    au.add_argument("--facing", default="+z", metavar="AXIS", help=f"axis the face looks along: {AXIS_HELP}")
    au.add_argument("--up", default="+y", metavar="AXIS", help="the face's up axis")
    au.set_defaults(func=cmd_author)


def _register_add(sub) -> None:
    ad = sub.add_parser(
        "add", help="import a skinned glTF/GLB or UsdSkel rig as a reference (weights kept as they are)"
    )
    ad.add_argument("rig", metavar="RIG", help="skinned .glb/.gltf or .usd/.usda/.usdc/.usdz")
    ad.add_argument("--name", required=True, help="the reference's name")
    ad.add_argument("--kind", default="human", help="family: human, cartoon, ...")
    ad.add_argument("--out", required=True, metavar="DIR", help="package directory to write")
    ad.add_argument(
        "--joint-map",
        metavar="FILE",
        help='JSON {"joint name": "feature point name", ...}, needed when the joints do not carry the standard '
        "feature-point names",
    )
    ad.add_argument(
        "--feature-points", metavar="FILE", help="JSON feature points that override those taken from the joints"
    )
    ad.add_argument("--facing", default="+z", metavar="AXIS", help=f"axis the face looks along: {AXIS_HELP}")
    ad.add_argument("--up", default="+y", metavar="AXIS", help="the face's up axis")
    ad.set_defaults(func=cmd_add)


def _check_out(out) -> Path:
    """``out`` as a Path, when a package can be written there: a new folder or an empty one
    (checked before any work, and again before writing)."""
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise InputError("exists and is not a directory: give a new or empty folder for the package", out)
    if out.is_dir() and any(out.iterdir()):
        raise InputError("output directory exists and is not empty", out)
    return out


def _write_package(ref, out: Path) -> Path:
    """Write the package into a temporary folder beside ``out``, then move it into place, so a
    failure leaves no partial package."""
    from facerig.references.package import save_reference
    from facerig.references.selection import store_signature

    out = _check_out(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.", dir=out.parent))
    try:
        save_reference(ref, tmp)
        store_signature(tmp)
        if out.exists():
            out.rmdir()
        os.replace(tmp, out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return out


def cmd_list(args) -> int:
    from facerig.pluginmanager import build_registry
    from facerig.references.registry import reference_entries

    # a quiet registry of its own: the problems and overrides are this command's output, said once below
    listing = reference_entries(build_registry(quiet=True))
    entries, problems = listing.entries, listing.problems
    if args.json:
        doc = {"references": [e.as_dict() for e in entries], "problems": problems, "warnings": listing.warnings}
        print(json.dumps(doc, indent=1))
        return 0
    rows = [("name", "kind", "origin", "FPs", "vertices")]
    rows += [
        (
            e.name + "".join(f" (+:{v})" for v in e.variants),
            e.kind,
            e.origin,
            str(e.n_feature_points),
            str(e.n_vertices),
        )
        for e in entries
    ]
    widths = [max(len(r[i]) for r in rows) for i in range(5)]
    for r in rows:
        print("  ".join(c.ljust(w) for c, w in zip(r, widths)).rstrip())
    for p in problems:
        log.warning("skipped: %s", p)
    for w in listing.warnings:
        log.warning("%s", w)
    return 0


def cmd_author(args) -> int:
    from facerig.conventions import FP_NAMES
    from facerig.method.load import load_mesh
    from facerig.references.authoring import author_reference, read_expressions

    _check_out(args.out)
    fps = read_feature_points(args.feature_points)
    missing = [n for n in FP_NAMES if n not in fps]
    if missing:
        raise InputError(f"lacks the standard feature points {missing}", args.feature_points)
    mesh = load_mesh(args.mesh)
    shapes = read_expressions(args.expressions, mesh) if args.expressions else None
    parts = tuple(p for p in (args.skin_parts or "").split(",") if p)
    ref = author_reference(
        mesh,
        fps,
        args.name,
        args.kind,
        args.method,
        skin_parts=parts,
        facing=args.facing,
        up=args.up,
        description=f"authored from {Path(args.mesh).name}",
        shapes=shapes,
    )
    out = _write_package(ref, Path(args.out))
    n_shapes = 0 if ref.shapes is None else len(ref.shapes)
    say(
        args,
        f"wrote reference '{ref.name}' ({ref.kind}, {mesh.n_vertices} vertices, {len(ref.joint_names)} joints, "
        f"{n_shapes} shapes) to {out}",
    )
    return 0


def cmd_add(args) -> int:
    from facerig.references.rig_import import import_rig, read_joint_map

    _check_out(args.out)
    fps = read_feature_points(args.feature_points) if args.feature_points else None
    ref = import_rig(
        args.rig, args.name, args.kind, read_joint_map(args.joint_map), fps, facing=args.facing, up=args.up
    )
    out = _write_package(ref, Path(args.out))
    from facerig.conventions import FP_NAMES

    extra = [n for n in ref.joint_names[1:] if n not in FP_NAMES]
    n_shapes = 0 if ref.shapes is None else len(ref.shapes)
    say(
        args,
        f"wrote reference '{ref.name}' ({len(ref.joint_names)} joints, {len(extra)} extra, {n_shapes} shapes) to {out}",
    )
    return 0
