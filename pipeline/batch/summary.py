"""The batch summary: ``DST/summary.json`` (``schemas/batch-summary.schema.json``) and its table.

One entry per asset, in the order the assets were found. Fields (a public contract; new ones
may be added):

``source``
    The asset's path relative to its SRC root (``/`` separated); ``root`` is that root.
``status``
    ``ok`` (rigged by this run), ``skipped`` (unchanged since the outputs were written), or
    ``failed``.
``error``
    The one-line message of a failure (it names the file), else null.
``reference``
    The name of the reference the rig came from (null when it failed).
``confidence``
    The rig's overall confidence (the report's ``confidence.overall``); null when the rig failed.
``quality``
    The main quality signals of the rig report: ``framing`` (how the target's depth image was
    framed: ``face``, or ``bbox`` when no face front was found), ``landmarks`` and
    ``landmarks_on_surface`` (landmark pairs found, and those on both surfaces),
    ``dense_projection_p95`` (95th percentile of the dense step's projection distance over the
    reference's diagonal); null when it failed.
``warnings``
    The rig's warnings.
``outputs``, ``report``, ``review``
    The rigged files, the report and the review page (null without ``--review``), relative to
    DST.
``thumbnail``
    ``<stem>.thumbnail.png``, a small front view of the rig with its weights painted on (the
    index page's picture), relative to DST; null when the asset failed, or was skipped from
    outputs written without one.
``meters_per_unit``, ``unit_from``
    The unit the asset was rigged and written in (metres per unit of its file) and where it came
    from: ``file`` (a glTF's metres, a USD stage's ``metersPerUnit``), ``given`` (``--units``,
    for an OBJ, PLY, STL or OFF file) or ``default`` (centimetres: a file that declares none, with
    no unit given); both null when the asset failed.
``seconds``
    Time spent on the asset.
"""

from __future__ import annotations

import os
from pathlib import Path

SUMMARY_VERSION = 1


def confidence_of(report: dict | None) -> float | None:
    """The rig's overall confidence, when its report has one (a number, or ``{"overall": x}``)."""
    value = (report or {}).get("confidence")
    if isinstance(value, dict):
        value = value.get("overall")
    return float(value) if isinstance(value, (int, float)) and not isinstance(value, bool) else None


def quality_of(report: dict | None) -> dict | None:
    """The main quality signals of a rig report (see the module's docstring)."""
    if not report:
        return None
    quality = report.get("quality") or {}
    landmarks = report.get("landmarks") or {}
    framing = quality.get("framing") or {}
    projection = quality.get("dense_projection_distance") or {}
    return {
        "framing": framing.get("target") if isinstance(framing, dict) else framing,
        "landmarks": landmarks.get("count", quality.get("landmarks")),
        "landmarks_on_surface": landmarks.get("on_surface", quality.get("landmarks_on_surface")),
        "dense_projection_p95": projection.get("p95"),
    }


def unit_of(asset, report: dict | None) -> tuple[float | None, str | None]:
    """``(meters_per_unit, unit_from)`` of a rigged asset from its report (see the module's
    docstring); ``(None, None)`` without a report."""
    from facerig.outputs.export import DEFAULT_METERS_PER_UNIT, UNIT_DECLARING_SUFFIXES

    if not report:
        return None, None
    value = (report.get("target") or {}).get("meters_per_unit")
    if value is None:
        return DEFAULT_METERS_PER_UNIT, "default"
    return float(value), "file" if Path(asset.source).suffix.lower() in UNIT_DECLARING_SUFFIXES else "given"


def _relative(path, dst: Path) -> str:
    return Path(os.path.relpath(path, dst)).as_posix()


def asset_entry(asset, result, dst) -> dict:
    """The summary entry of ``asset`` (a :class:`~facerig.batch.sources.Asset`) from its
    :class:`~facerig.ingest.IngestResult`."""
    dst = Path(dst)
    report = result.report if result.status != "failed" else None
    meters_per_unit, unit_from = unit_of(asset, report)
    return {
        "source": asset.source,
        "root": str(asset.root),
        "status": result.status,
        "error": result.error,
        "reference": (report or {}).get("reference", {}).get("name"),
        "confidence": confidence_of(report),
        "quality": quality_of(report),
        "warnings": list(result.warnings),
        "outputs": [_relative(p, dst) for p in result.outputs],
        "report": _relative(result.report_path, dst) if report and result.report_path else None,
        "review": _relative(result.review_path, dst) if report and result.review_path else None,
        "thumbnail": _relative(result.thumbnail_path, dst) if report and result.thumbnail_path else None,
        "meters_per_unit": meters_per_unit,
        "unit_from": unit_from,
        "seconds": round(float(result.seconds), 3),
    }


def counts_of(entries: list[dict]) -> dict:
    counts = {"total": len(entries), "ok": 0, "skipped": 0, "failed": 0}
    for e in entries:
        counts[e["status"]] += 1
    return counts


def exit_code(summary: dict) -> int:
    """0 when every asset is ``ok`` or ``skipped``, 3 when some failed."""
    return 3 if summary["counts"]["failed"] else 0


def _cell(value, width: int) -> str:
    text = "-" if value is None else str(value)
    return text if len(text) <= width else text[: width - 1] + "…"


def table_lines(summary: dict, width: int = 40) -> list[str]:
    """A readable table of the summary, one line per asset, then the totals."""
    head = ("source", "status", "reference", "landmarks", "seconds", "error")
    rows = []
    for e in summary["assets"]:
        q = e["quality"] or {}
        landmarks = None if q.get("landmarks") is None else f"{q['landmarks']} ({q.get('landmarks_on_surface')} on)"
        rows.append((e["source"], e["status"], e["reference"], landmarks, f"{e['seconds']:.2f}", e["error"] or ""))
    widths = [min(width, max(len(_cell(r[i], width)) for r in [head, *rows])) for i in range(len(head) - 1)]
    lines = []
    for r in [head, *rows]:
        cells = [_cell(r[i], width).ljust(widths[i]) for i in range(len(widths))]
        lines.append("  ".join([*cells, str(r[-1])]).rstrip())
    c = summary["counts"]
    lines.append(
        f"{c['total']} assets: {c['ok']} ok, {c['skipped']} skipped, {c['failed']} failed in {summary['seconds']:.1f} s"
    )
    return lines
