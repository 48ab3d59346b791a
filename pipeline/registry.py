"""The plugin registry: built-in and third-party plugins, loaded through entry points.

Built-in plugins are declared as entry points of the ``facerig`` distribution itself, exactly
like a third-party plugin. A plugin that fails to import or whose hook raises is reported by
name in :attr:`Registry.problems` and skipped: it never stops the others from loading.

References come from the ``facerig_references`` hook of every plugin (the built-in packages of
``references/`` through ``plugins.references``) and from the folders listed in
``$FACERIG_REFERENCE_PATH`` (``os.pathsep`` separated): :func:`reference_entries`,
:func:`list_references`, :func:`resolve_reference` / :func:`find_reference` (a name, a
``NAME:artist`` variant, a package directory, or ``auto``).
"""

from __future__ import annotations

import importlib
import os
from dataclasses import dataclass, field
from functools import lru_cache
from importlib.metadata import entry_points
from pathlib import Path

import pluggy

from . import hookspecs

GROUPS = ("facerig.references", "facerig.descriptors", "facerig.exporters", "facerig.weights")

#: Built-in plugin modules, registered directly when running from a source tree that was not
#: installed (so that no entry points exist).
BUILTIN_MODULES = {
    "descriptors": "plugins.descriptors",
    "weights": "plugins.weights",
    "gltf": "plugins.gltf",
    "usd": "plugins.usd",
    "references": "plugins.references",
}

#: Environment variable listing folders (``os.pathsep`` separated) searched for reference
#: packages: each folder is a package itself or holds packages as sub-folders.
REFERENCE_PATH_ENV = "FACERIG_REFERENCE_PATH"


@dataclass
class PluginInfo:
    name: str
    group: str
    origin: str  # "built-in" or "entry point (<distribution>)"
    module: str


@dataclass
class Registry:
    manager: pluggy.PluginManager
    plugins: list[PluginInfo] = field(default_factory=list)
    problems: list[str] = field(default_factory=list)

    def _collect(self, hook_name: str):
        """Call every implementation of a hook, one at a time, so one failure skips one plugin."""
        hook = getattr(self.manager.hook, hook_name)
        results = []
        for impl in hook.get_hookimpls():
            try:
                value = impl.function()
            except Exception as exc:  # a broken plugin is reported, never fatal
                self.problems.append(f"plugin '{impl.plugin_name}': {hook_name} failed: {exc.__class__.__name__}: {exc}")
                continue
            if value is not None:
                results.append((impl.plugin_name, value))
        return results[::-1]  # registration order

    def descriptors(self) -> dict:
        out = {}
        for _, table in self._collect("facerig_descriptors"):
            out.update(table)
        return out

    def weight_methods(self) -> dict:
        out = {}
        for _, table in self._collect("facerig_weight_methods"):
            out.update(table)
        return out

    def exporters(self) -> list:
        return [e for _, lst in self._collect("facerig_exporters") for e in lst]

    def reference_dirs(self) -> list:
        """``(plugin name, directory)`` of every reference package a plugin ships."""
        out = []
        for name, lst in self._collect("facerig_references"):
            try:
                out.extend((name, Path(d)) for d in lst)
            except TypeError:
                self.problems.append(f"plugin '{name}': facerig_references must return a list of directories")
        return out

    def origin_of(self, plugin_name: str) -> str:
        for p in self.plugins:
            if p.name == plugin_name:
                return p.origin
        return "built-in"


def _register(reg: Registry, obj, name: str, group: str, origin: str) -> None:
    if reg.manager.is_registered(obj) or reg.manager.has_plugin(name):
        return
    try:
        reg.manager.register(obj, name=name)
    except Exception as exc:
        reg.problems.append(f"plugin '{name}' ({origin}): cannot register: {exc}")
        return
    reg.plugins.append(PluginInfo(name, group, origin, getattr(obj, "__name__", repr(obj))))


def build_registry() -> Registry:
    """A new registry with every built-in and installed plugin (uncached)."""
    pm = pluggy.PluginManager("facerig")
    pm.add_hookspecs(hookspecs)
    reg = Registry(pm)
    for group in GROUPS:
        for ep in sorted(entry_points(group=group), key=lambda e: e.name):
            dist = getattr(ep.dist, "name", None) or "?"
            origin = "built-in" if dist == "facerig" else f"entry point ({dist})"
            try:
                obj = ep.load()
            except Exception as exc:
                reg.problems.append(f"plugin '{ep.name}' ({group}, {origin}): failed to load: {exc.__class__.__name__}: {exc}")
                continue
            _register(reg, obj, ep.name, group, origin)
    for name, module in BUILTIN_MODULES.items():
        if not pm.has_plugin(name):
            try:
                _register(reg, importlib.import_module(module), name, "built-in", "built-in")
            except Exception as exc:  # pragma: no cover - a broken install
                reg.problems.append(f"plugin '{name}' (built-in): failed to load: {exc}")
    return reg


@lru_cache(maxsize=1)
def get_registry() -> Registry:
    """The process-wide registry (built once)."""
    return build_registry()


# -- references -----------------------------------------------------------------------------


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
    from .reference import MANIFEST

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
    from .errors import InputError
    from .reference import load_reference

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
        entries.append(ReferenceEntry(ref.name, ref.kind, origin, Path(d), len(ref.feature_points),
                                      ref.mesh.n_vertices, variants))
    return entries, problems


def list_references() -> list[ReferenceEntry]:
    """The usable references (problems are in :func:`reference_entries`)."""
    return reference_entries()[0]


def resolve_reference(spec, target=None, *, facing=None, up=None, skin_parts=()):
    """The reference named by ``spec`` and, for ``"auto"``, the selection report.

    Parameters
    ----------
    spec : str or os.PathLike
        A registered name (``"human"``), a name with a variant (``"human:artist"``: the
        artist's own skin of that package), a package directory, or ``"auto"``.
    target : FaceMesh, optional
        Needed by ``"auto"``: the reference whose frontal-depth descriptor is nearest wins.
    facing, up, skin_parts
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
    from .errors import InputError
    from .reference import load_reference

    spec = os.fspath(spec) if spec is not None else "auto"
    if spec == "auto":
        if target is None:
            raise InputError("--reference auto needs the target mesh to choose a reference")
        from .selection import choose_reference

        entries = list_references()
        refs = [load_reference(e.path) for e in entries]
        selection = choose_reference(target, refs, facing=facing, up=up, skin_parts=skin_parts)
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
                raise InputError(f"reference '{name}' has no variant '{variant}' (has: {', '.join(e.variants) or 'none'})")
            from .importer import artist_reference

            return artist_reference(ref), None
    known = ", ".join(e.name for e in entries) or "none"
    hint = f"; problems: {'; '.join(problems)}" if problems else ""
    raise InputError(f"unknown reference '{spec}' (known: {known}, or a package directory, or auto){hint}")


def find_reference(name_or_path_or_auto, target=None, **options):
    """The :class:`~pipeline.reference.Reference` named, found at a path, or chosen
    automatically for ``target`` (see :func:`resolve_reference`)."""
    return resolve_reference(name_or_path_or_auto, target, **options)[0]
