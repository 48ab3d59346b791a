"""The reference registry: every reference package the plugins ship or the search path lists.

References come from the ``facerig_references`` hook of every plugin (the built-in packages of
``references/`` through ``facerig.plugins.references``) and from the folders listed in
``$FACERIG_REFERENCE_PATH`` (``os.pathsep`` separated): :func:`reference_entries`,
:func:`list_references`, :func:`resolve_reference` / :func:`find_reference` (a name, a
``NAME:artist`` variant, a package directory, or ``auto``).
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

from facerig.pluginmanager import Registry, get_registry

#: Environment variable listing folders (``os.pathsep`` separated) searched for reference
#: packages: each folder is a package itself or holds packages as sub-folders.
REFERENCE_PATH_ENV = "FACERIG_REFERENCE_PATH"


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

    def as_dict(self) -> dict:
        return {
            "name": self.name,
            "kind": self.kind,
            "origin": self.origin,
            "path": str(self.path),
            "feature_points": self.n_feature_points,
            "vertices": self.n_vertices,
            "variants": list(self.variants),
        }


def reference_path_dirs(value: str | None = None) -> list[Path]:
    """Reference packages found in the folders of ``$FACERIG_REFERENCE_PATH`` (or ``value``)."""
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


def reference_entries(registry: Registry | None = None) -> tuple[list[ReferenceEntry], list[str]]:
    """Every reference package from the plugins (built-in first) and the search path.

    Returns the entries (first of each name wins) and the problems: a broken plugin, a missing
    folder, an invalid manifest or rig is reported by name and skipped.
    """
    from facerig.errors import InputError
    from facerig.references.package import load_reference

    registry = registry or get_registry()
    found = [(d, registry.origin_of(plugin)) for plugin, d in registry.reference_dirs()]
    problems = list(dict.fromkeys(registry.problems))
    for folder, d in reference_path_dirs():
        if d is None:
            problems.append(f"{REFERENCE_PATH_ENV}: folder {folder} does not exist")
        else:
            found.append((d, f"path ({folder})"))
    entries, seen = [], {}
    for d, origin in found:
        try:
            ref = load_reference(d)
        except InputError as exc:
            problems.append(f"reference {Path(d).name} ({origin}): {exc}")
            continue
        except Exception as exc:  # a broken package never stops the others
            problems.append(f"reference {Path(d).name} ({origin}): {exc.__class__.__name__}: {exc}")
            continue
        if ref.name in seen:
            problems.append(f"reference {ref.name} ({origin}, {d}) is shadowed by the one from {seen[ref.name]}")
            continue
        seen[ref.name] = origin
        variants = ("artist",) if "artist_skin" in ref.manifest else ()
        entries.append(
            ReferenceEntry(ref.name, ref.kind, origin, Path(d), len(ref.feature_points), ref.mesh.n_vertices, variants)
        )
    return entries, problems


def list_references() -> list[ReferenceEntry]:
    """The usable references (problems are in :func:`reference_entries`)."""
    return reference_entries()[0]


def resolve_reference(spec, target=None, *, facing=None, up=None, depth_parts=()):
    """The reference named by ``spec`` and, for ``"auto"``, the selection report.

    Parameters
    ----------
    spec : str or os.PathLike
        A registered name (``"human"``), a name with a variant (``"human:artist"``: the
        artist's own skin of that package), a package directory, or ``"auto"``.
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
        Unknown name, unreadable package, or ``"auto"`` without a target.
    """
    from facerig.errors import InputError
    from facerig.references.package import load_reference

    spec = os.fspath(spec) if spec is not None else "auto"
    if spec == "auto":
        if target is None:
            raise InputError("--reference auto needs the target mesh to choose a reference")
        from facerig.references.selection import choose_reference

        entries = list_references()
        refs = [load_reference(e.path) for e in entries]
        selection = choose_reference(target, refs, facing=facing, up=up, depth_parts=depth_parts)
        return next(r for r in refs if r.name == selection.chosen), selection
    path = Path(spec)
    if path.is_dir() or path.name == "reference.json" or os.sep in spec or (os.altsep and os.altsep in spec):
        return load_reference(path), None
    name, _, variant = spec.partition(":")
    entries, problems = reference_entries()
    for e in entries:
        if e.name == name:
            ref = load_reference(e.path)
            if not variant:
                return ref, None
            if variant not in e.variants:
                raise InputError(
                    f"reference '{name}' has no variant '{variant}' (has: {', '.join(e.variants) or 'none'})"
                )
            from facerig.references.rig_import import artist_reference

            return artist_reference(ref), None
    known = ", ".join(e.name for e in entries) or "none"
    hint = f"; problems: {'; '.join(problems)}" if problems else ""
    raise InputError(f"unknown reference '{spec}' (known: {known}, or a package directory, or auto){hint}")


def find_reference(name_or_path_or_auto, target=None, **options):
    """The :class:`~facerig.references.package.Reference` named, found at a path, or chosen
    automatically for ``target`` (see :func:`resolve_reference`)."""
    return resolve_reference(name_or_path_or_auto, target, **options)[0]
