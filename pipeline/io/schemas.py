"""JSON Schema (2020-12) validation of the project's JSON files."""

from __future__ import annotations

import json
from functools import cache

from facerig.errors import InputError
from facerig.io.resources import data_dir


def read_json(path, what: str = "file"):
    """Parse a JSON file; a missing, unreadable or malformed file is an :class:`InputError`
    naming it (:func:`facerig.io.files.check_input_file`, then the place of a syntax error)."""
    from facerig.io.files import check_input_file

    path = check_input_file(path, what)
    try:
        text = path.read_bytes().decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise InputError(f"{what} is not UTF-8 text (byte {exc.start})", path) from None
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise InputError(f"{what} is not valid JSON (line {exc.lineno}, column {exc.colno}: {exc.msg})", path) from None
    except RecursionError:
        raise InputError(f"{what} is not valid JSON (nested too deeply)", path) from None


@cache
def load_schema(name: str) -> dict:
    """The schema ``schemas/<name>.schema.json`` as a dict."""
    return json.loads((data_dir("schemas") / f"{name}.schema.json").read_text(encoding="utf-8"))


def schema_errors(document, name: str) -> list[str]:
    """Every violation of schema ``name`` by ``document``, as ``path: message`` strings."""
    import jsonschema

    validator = jsonschema.Draft202012Validator(load_schema(name))
    errors = sorted(validator.iter_errors(document), key=lambda e: list(e.absolute_path))
    return [f"{'/'.join(map(str, e.absolute_path)) or '(top)'}: {e.message}" for e in errors]


def validate(document, name: str, path=None) -> None:
    """Raise :class:`InputError` naming ``path`` and the first violation of schema ``name``."""
    errors = schema_errors(document, name)
    if errors:
        more = f" (and {len(errors) - 1} more)" if len(errors) > 1 else ""
        raise InputError(f"does not match {name}.schema.json: {errors[0]}{more}", path)


def validate_manifest(manifest: dict, path=None) -> None:
    """Validate a reference manifest (``reference.json``)."""
    try:
        validate(manifest, "reference", path)
    except InputError as exc:
        raise InputError(f"bad reference manifest: {exc.problem}", path) from None
