"""The index page of a batch (``DST/index.html``): every asset with its thumbnail, status,
reference, confidence and warnings, sortable by any column, linking to each asset's review page.
"""

from __future__ import annotations

import os
from pathlib import Path, PurePosixPath

from facerig.outputs.review.page import HERE, _script_json

#: Suffix of an asset's review page, written beside its outputs (``<stem>.review.html``).
REVIEW_SUFFIX = ".review.html"


def review_page_name(asset: dict) -> str | None:
    """Where an asset's review page is, relative to the batch folder: the output ending in
    :data:`REVIEW_SUFFIX` when listed, else ``<stem>.review.html`` beside its first output
    (``stem`` of its source); None for an asset without outputs."""
    outputs = [str(o) for o in asset.get("outputs") or []]
    for o in outputs:
        if o.endswith(REVIEW_SUFFIX):
            return o
    if not outputs:
        return None
    stem = PurePosixPath(str(asset.get("source", "")).replace("\\", "/")).stem or PurePosixPath(outputs[0]).stem
    return str(PurePosixPath(outputs[0].replace("\\", "/")).parent / f"{stem}{REVIEW_SUFFIX}")


def _confidence(value):
    if isinstance(value, dict):
        value = value.get("overall")
    try:
        return None if value is None else float(value)
    except (TypeError, ValueError):
        return None


def _row(asset: dict, root: Path) -> dict:
    page = review_page_name(asset)
    thumb = asset.get("thumbnail")
    return {
        "source": str(asset.get("source", "")),
        "status": str(asset.get("status", "")),
        "error": asset.get("error") or "",
        "reference": asset.get("reference") or "",
        "confidence": _confidence(asset.get("confidence")),
        "warnings": [str(w) for w in asset.get("warnings") or []],
        "outputs": [str(o) for o in asset.get("outputs") or []],
        "seconds": asset.get("seconds"),
        "thumbnail": str(thumb) if thumb and (root / thumb).is_file() else None,
        "page": page if page and (root / page).is_file() else None,
    }


def write_batch_index(summary: dict, out_path: str | os.PathLike) -> Path:
    """Write the batch's index page.

    Parameters
    ----------
    summary : dict
        The batch summary: ``{"assets": [...]}`` (or the list itself), each asset with
        ``source``, ``status`` (``ok``, ``skipped``, ``failed``), ``error``, ``reference``,
        ``confidence`` (a number, or ``{"overall": number}``), ``warnings``, ``outputs`` (paths
        relative to the batch folder), ``seconds`` and optionally ``thumbnail`` (a picture,
        relative to the batch folder). Other fields are ignored.
    out_path : path-like
        The page, normally ``DST/index.html``; links are relative to its folder, and an asset
        links to its review page (:func:`review_page_name`) when that file exists.

    Returns
    -------
    Path
    """
    import html

    from facerig.io.atomic import atomic_write_text

    out_path = Path(out_path)
    assets = summary.get("assets", []) if isinstance(summary, dict) else list(summary)
    root = out_path.parent
    rows = [_row(a, root) for a in assets]
    counts = {s: sum(r["status"] == s for r in rows) for s in ("ok", "skipped", "failed")}
    title = summary.get("title") if isinstance(summary, dict) else None
    title = title or f"facerig batch: {len(rows)} assets"
    template = (HERE / "index.html").read_text(encoding="utf-8")
    page = template.replace("<!--FACERIG:TITLE-->", html.escape(title), 2)
    page = page.replace("/*FACERIG:DATA*/", _script_json({"title": title, "rows": rows, "counts": counts}), 1)
    return atomic_write_text(out_path, page)
