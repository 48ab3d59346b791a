"""The reference registry: every reference package the plugins ship or the search path lists.

Sources, in order: the built-in packages (``facerig.plugins.references``), the packages the
third-party plugins' ``facerig_references`` hooks return (in plugin order, see
:mod:`facerig.pluginmanager`), then the folders of ``$FACERIG_REFERENCE_PATH`` in the order
listed. A later package of the same name overrides an earlier one, with a warning naming both:
the rule every hook follows.

:func:`load_reference` reads a reference by name (``"human"``), by name and variant
(``"human:artist"``) or from a package directory; :func:`resolve_reference` also takes
``"auto"`` (chosen for a target mesh) and returns the selection; :func:`reference_entries` and
:func:`list_references` say what is registered.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from facerig.errors import InputError
from facerig.pluginmanager import Registry, get_registry, override_message

#: Environment variable listing folders (``os.pathsep`` separated) searched for reference
#: packages: each folder is a package itself or holds packages as sub-folders.
REFERENCE_PATH_ENV = "FACERIG_REFERENCE_PATH"

if TYPE_CHECKING:
    from facerig.references.package import Reference


@dataclass(frozen=True)
class ReferenceEntry:
    """A reference package the registry found (not loaded yet)."""

    name: str
    kind: str
    origin: str  # "built-in", "entry point (<distribution>)" or "path (<folder>)"
    path: Path
    n_feature_points: int
    n_vertices: int
    variants: tuple = ()  # extra skins, usable as NAME:VARIANT
    shapes: dict | None = None  # the manifest's "shapes" without the names: count, how made

    def as_dict(self) -> dict:
        return {
            "name": self.name,
            "kind": self.kind,
            "origin": self.origin,
            "path": str(self.path),
            "feature_points": self.n_feature_points,
            "vertices": self.n_vertices,
            "variants": list(self.variants),
            "shapes": self.shapes,
        }


@dataclass(frozen=True)
class ReferenceListing:
    """What :func:`reference_entries` found.

    Attributes
    ----------
    entries : tuple of ReferenceEntry
        The usable references, one per name (the overriding one).
    problems : tuple of str
        What was skipped: a broken plugin, a missing folder, an invalid manifest or rig.
    warnings : tuple of str
        The overrides: of a plugin's descriptor, weight method or exporter suffix, and of a
        reference name.
    """

    entries: tuple[ReferenceEntry, ...]
    problems: tuple[str, ...]
    warnings: tuple[str, ...]


@dataclass(frozen=True)
class _Source:
    directory: Path
    origin: str  # as ReferenceEntry.origin
    label: str  # how a message names it


def reference_path_dirs(value: str | None = None) -> list[tuple[Path, Path | None]]:
    """``(folder, package directory)`` in ``$FACERIG_REFERENCE_PATH`` (or ``value``), in order.

    A folder that does not exist gives ``(folder, None)``.
    """
    from facerig.references.package import MANIFEST

    value = os.environ.get(REFERENCE_PATH_ENV, "") if value is None else value
    out = []
    for folder in (f for f in value.split(os.pathsep) if f.strip()):
        folder = Path(folder).expanduser()
        if (folder / MANIFEST).is_file():
            out.append((folder, folder))
        elif folder.is_dir():
            out.extend((folder, p) for p in sorted(folder.iterdir()) if (p / MANIFEST).is_file())
        else:
            out.append((folder, None))
    return out


def _sources(registry: Registry, problems: list[str]) -> list[_Source]:
    """Every reference package directory, in precedence order (later overrides)."""
    found = [_Source(d, plugin.origin, plugin.label) for plugin, d in registry.reference_dirs()]
    for folder, d in reference_path_dirs():
        if d is None:
            problems.append(f"{REFERENCE_PATH_ENV}: folder {folder} does not exist")
        else:
            found.append(_Source(d, f"path ({folder})", f"{REFERENCE_PATH_ENV} folder {folder}"))
    return found


def _entry(source: _Source, problems: list[str]) -> ReferenceEntry | None:
    from facerig.references.package import read_reference_package

    try:
        ref = read_reference_package(source.directory)
    except Exception as exc:  # a broken package never stops the others
        detail = str(exc) if isinstance(exc, InputError) else f"{exc.__class__.__name__}: {exc}"
        problems.append(f"reference {source.directory.name} ({source.origin}): {detail}")
        return None
    variants = ("artist",) if "artist_skin" in ref.manifest else ()
    n_fps, n_vertices = len(ref.feature_points), ref.mesh.n_vertices
    info = ref.manifest.get("shapes")
    shapes = None if info is None else {"count": len(info["names"]), **{k: v for k, v in info.items() if k != "names"}}
    return ReferenceEntry(ref.name, ref.kind, source.origin, source.directory, n_fps, n_vertices, variants, shapes)


def reference_entries(registry: Registry | None = None) -> ReferenceListing:
    """Every reference package from the plugins and the search path, the later of a name winning.

    Parameters
    ----------
    registry : Registry, optional
        The plugins to ask (default: the process-wide :func:`facerig.pluginmanager.get_registry`).

    Returns
    -------
    ReferenceListing
        The entries, with the registry's own problems and warnings and those met here; each
        reference problem and override is also logged on the ``facerig`` logger, once per
        registry (:meth:`facerig.pluginmanager.Registry.log_once`: a batch lists the references
        for every asset, and says what is wrong with them once).
    """
    registry = registry or get_registry()
    problems: list[str] = []
    warnings: list[str] = []
    chosen: dict[str, tuple[ReferenceEntry, str]] = {}
    for source in _sources(registry, problems):
        entry = _entry(source, problems)
        if entry is None:
            continue
        label = f"{source.label} ({source.directory})"
        if entry.name in chosen:
            warnings.append(override_message("reference", entry.name, label, chosen[entry.name][1]))
        chosen[entry.name] = (entry, label)
    for message in problems + warnings:
        registry.log_once(message)
    return ReferenceListing(
        tuple(entry for entry, _ in chosen.values()),
        tuple(registry.problems + problems),
        tuple(registry.warnings + warnings),
    )


def list_references() -> list[ReferenceEntry]:
    """The usable references (their problems and overrides are in :func:`reference_entries`)."""
    return list(reference_entries().entries)


def _is_directory_spec(spec: str) -> bool:
    path = Path(spec)
    return path.is_dir() or path.name == "reference.json" or os.sep in spec or bool(os.altsep and os.altsep in spec)


def load_reference(spec: str | os.PathLike) -> Reference:
    """The reference named by ``spec``, or read from a package directory.

    Parameters
    ----------
    spec : str or os.PathLike
        A registered name (``"human"``), a name with a variant (``"human:artist"``: the
        artist's own skin of that package), or a package directory (or its ``reference.json``).

    Returns
    -------
    Reference

    Raises
    ------
    InputError
        Unknown name or variant, an unreadable package, or ``"auto"`` (choosing needs the
        target: :func:`resolve_reference`).

    Examples
    --------
    >>> from facerig import load_reference
    >>> load_reference("human").kind
    'human'
    """
    from facerig.references.package import read_reference_package

    spec = os.fspath(spec)
    if spec == "auto":
        raise InputError("'auto' chooses a reference for a target mesh: use resolve_reference('auto', target)")
    if _is_directory_spec(spec):
        return read_reference_package(spec)
    name, _, variant = spec.partition(":")
    listing = reference_entries()
    entry = next((e for e in listing.entries if e.name == name), None)
    if entry is None:
        known = ", ".join(e.name for e in listing.entries) or "none"
        hint = f"; problems: {'; '.join(listing.problems)}" if listing.problems else ""
        raise InputError(f"unknown reference '{spec}' (known: {known}; or a package directory){hint}")
    ref = read_reference_package(entry.path)
    if not variant:
        return ref
    if variant not in entry.variants:
        raise InputError(f"reference '{name}' has no variant '{variant}' (has: {', '.join(entry.variants) or 'none'})")
    from facerig.references.rig_import import artist_reference

    return artist_reference(ref)


def resolve_reference(spec, target=None, *, facing=None, up=None, depth_parts=()):
    """The reference named by ``spec`` and, for ``"auto"``, the selection report.

    Parameters
    ----------
    spec : str or os.PathLike or None
        What :func:`load_reference` takes, or ``"auto"`` (also None).
    target : FaceMesh, optional
        Needed by ``"auto"``: the reference whose frontal-depth signature is nearest wins.
    facing, up, depth_parts
        How to image the target for ``"auto"``.

    Returns
    -------
    reference : Reference
    selection : Selection or None
        Every candidate's score when ``spec`` is ``"auto"``.

    Raises
    ------
    InputError
        What :func:`load_reference` raises, or ``"auto"`` without a target.
    """
    spec = os.fspath(spec) if spec is not None else "auto"
    if spec != "auto":
        return load_reference(spec), None
    if target is None:
        raise InputError("choosing a reference automatically ('auto') needs the target mesh")
    from facerig.references.package import read_reference_package
    from facerig.references.selection import choose_reference

    refs = [read_reference_package(e.path) for e in list_references()]
    selection = choose_reference(target, refs, facing=facing, up=up, depth_parts=depth_parts)
    return next(r for r in refs if r.name == selection.chosen), selection
