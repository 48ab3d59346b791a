"""``facerig review RIG --out PAGE.html``: the review page of a rig, to open in a browser."""

from __future__ import annotations

import logging
from pathlib import Path

from facerig.cli.common import say
from facerig.errors import InputError

log = logging.getLogger(__name__)


def register(subparsers) -> None:
    """Add ``facerig review RIG [--report R.json] --out PAGE.html``."""
    p = subparsers.add_parser(
        "review",
        help="write a rig's review page (one HTML file: the rig in a 3D viewer, its report)",
        description="Write one self-contained HTML page to review a rig in a browser, with no network: the "
        "rigged face in a 3D viewer (feature points as handles that pose the rig when dragged, each joint's "
        "weights as a heat map, blendshape sliders, an animation player), the report as tables and, with "
        "--report, the registration's depth images and watershed segmentations.",
    )
    p.add_argument("rig", metavar="RIG", help="the rig: .glb, .gltf, .usda, .usdc, .usdz")
    p.add_argument("--report", metavar="FILE", help="its rig report (facerig rig --report)")
    p.add_argument("--out", required=True, metavar="PAGE.html", help="write the page here")
    p.add_argument(
        "--no-pictures", action="store_true", help="leave out the registration pictures (they take a few seconds)"
    )
    p.set_defaults(func=cmd_review)


def _reference_of(report: dict):
    """The reference the report names, or None when it cannot be found here."""
    from facerig.references.registry import load_reference

    ref = report.get("reference") or {}
    for spec in (ref.get("path"), ref.get("name")):
        if not spec:
            continue
        try:
            return load_reference(str(spec))
        except (InputError, OSError, ValueError) as exc:
            log.info("reference %s not found (%s)", spec, exc)
    log.warning(
        "the report's reference '%s' is not installed here: its registration pictures are left out", ref.get("name")
    )
    return None


def report_of_another_rig(report: dict, rig_path) -> str | None:
    """The warning for a report whose ``outputs`` do not name the rig's file, else None (a
    report with no outputs, one written without ``--out``, names none)."""
    names = [Path(str(o)).name for o in report.get("outputs") or ()]
    if not names or Path(rig_path).name in names:
        return None
    return (
        f"the report {{report}} is of {report.get('target', {}).get('path', 'another target')}, rigged into "
        f"{', '.join(names)}, not {Path(rig_path).name}: give this rig's own report"
    )


def cmd_review(args) -> int:
    from facerig.outputs.review import check_page_path, read_report, read_rig_file, write_review

    check_page_path(args.out)
    report = read_report(args.report) if args.report else None
    if report is not None and (other := report_of_another_rig(report, args.rig)) is not None:
        log.warning("%s", other.format(report=args.report))
    rig = read_rig_file(args.rig)
    reference = _reference_of(report) if report and not args.no_pictures else None
    page = write_review(rig, args.out, report=report, reference=reference, pictures=not args.no_pictures)
    log.info("wrote %s", page)
    say(args, f"wrote {page} ({page.stat().st_size / 1e6:.1f} MB): open it in a browser")
    return 0
