"""The plugin registry: the built-in plugins, then the third-party ones installed through entry points.

Order, and with it precedence (one rule for every hook, see :mod:`facerig.hookspecs`):

1. the built-in plugins, modules of :mod:`facerig.plugins` registered directly in the order of
   :data:`BUILTIN_PLUGINS`;
2. the entry points of the group ``facerig`` (:data:`GROUP`) of every installed distribution but
   facerig itself, sorted by distribution name, then entry-point name.

A later plugin's descriptor, weight method, exporter suffix or reference of the same name
overrides an earlier one; each override is logged on the ``facerig`` logger and kept in
:attr:`Registry.warnings`, naming both plugins. (pluggy's ``tryfirst``/``trylast`` play no part:
every hook returns a table, and the tables are merged in this order.) A plugin that fails to import or to register,
whose hook raises or returns the wrong type, is logged, kept in :attr:`Registry.problems` and
skipped: it never stops the others from loading.

Every hook is called once, when the registry is built. The reference packages the plugins ship
are read and named by :mod:`facerig.references.registry`.
"""

from __future__ import annotations

import functools
import importlib
import logging
import os
import re
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass, field
from functools import lru_cache
from importlib.metadata import EntryPoint, entry_points
from pathlib import Path

import pluggy

from facerig import hookspecs
from facerig.hookspecs import Descriptor, Exporter, WeightMethod

#: The entry-point group a third-party package declares its plugin modules in.
GROUP = "facerig"

#: The entry-point groups of facerig 0.1, no longer read: a plugin declared there is reported.
OLD_GROUPS = ("facerig.descriptors", "facerig.exporters", "facerig.weights", "facerig.references")

#: The built-in plugins (modules of :mod:`facerig.plugins`), registered first, in this order.
BUILTIN_PLUGINS = ("descriptors", "weights", "gltf", "usd", "references")

logger = logging.getLogger("facerig")


@dataclass(frozen=True)
class PluginInfo:
    """A plugin: its name, its module and the distribution that declares it (None: built in)."""

    name: str
    module: str
    distribution: str | None = None

    @property
    def key(self) -> str:
        """The name it is registered under (unique: two distributions may use one entry-point name)."""
        return self.name if self.distribution is None else f"{self.distribution}:{self.name}"

    @property
    def origin(self) -> str:
        """``"built-in"`` or ``"entry point (<distribution>)"``."""
        return "built-in" if self.distribution is None else f"entry point ({self.distribution})"

    @property
    def label(self) -> str:
        """How messages name it: ``built-in plugin 'gltf'``, ``plugin 'studio' of facerig-studio``."""
        if self.distribution is None:
            return f"built-in plugin '{self.name}'"
        return f"plugin '{self.name}' of {self.distribution}"


def override_message(kind: str, key: str, new: str, old: str) -> str:
    """The warning of the precedence rule: ``new`` (a source's label) overrides ``old``."""
    return f"{kind} '{key}' of {new} overrides the one of {old}"


@dataclass
class Registry:
    """The registered plugins, what their hooks offer once precedence is applied, and what went wrong."""

    manager: pluggy.PluginManager
    plugins: list[PluginInfo] = field(default_factory=list)
    problems: list[str] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)
    _descriptors: dict[str, Descriptor] = field(default_factory=dict, repr=False)
    _weight_methods: dict[str, WeightMethod] = field(default_factory=dict, repr=False)
    _exporters: dict[str, Exporter] = field(default_factory=dict, repr=False)
    _exporter_plugins: dict[str, PluginInfo] = field(default_factory=dict, repr=False)
    _reference_dirs: list[tuple[PluginInfo, Path]] = field(default_factory=list, repr=False)
    quiet: bool = False  # collect problems and overrides without logging them: the caller reports them
    _logged: set[str] = field(default_factory=set, repr=False)

    def descriptors(self) -> dict[str, Descriptor]:
        """Every depth-image descriptor, by name."""
        return dict(self._descriptors)

    def weight_methods(self) -> dict[str, WeightMethod]:
        """Every weight-transfer method, by name."""
        return dict(self._weight_methods)

    def exporters(self) -> dict[str, Exporter]:
        """Every exporter, by the lower-case suffix it writes."""
        return dict(self._exporters)

    def exporter_plugin(self, suffix: str) -> PluginInfo | None:
        """The plugin whose exporter writes the lower-case ``suffix`` (None: no exporter does)."""
        return self._exporter_plugins.get(suffix)

    def reference_dirs(self) -> list[tuple[PluginInfo, Path]]:
        """``(plugin, directory)`` of every reference package a plugin ships, in plugin order."""
        return list(self._reference_dirs)

    def problem(self, message: str) -> None:
        """Report a plugin (or part of one) that was skipped."""
        self.log_once(message)
        self.problems.append(message)

    def warn(self, message: str) -> None:
        """Report an override of the precedence rule."""
        self.log_once(message)
        self.warnings.append(message)

    def log_once(self, message: str) -> None:
        """Log ``message`` on the ``facerig`` logger unless this registry already did (or is quiet).

        What the plugins and the reference packages they ship get wrong is found again every time
        the references are listed (for every asset of a batch): it is said once per registry, so
        once per process.
        """
        if not self.quiet and message not in self._logged:
            self._logged.add(message)
            logger.warning(message)


def third_party_entry_points() -> list[tuple[str, EntryPoint]]:
    """``(distribution, entry point)`` of the group ``facerig``, facerig's own left out, in order.

    The order is by normalised distribution name (PEP 503), then entry-point name.
    """
    found = [(ep.dist.name, ep) for ep in entry_points(group=GROUP)]
    found = [(dist, ep) for dist, ep in found if _normalised(dist) != "facerig"]
    return sorted(found, key=lambda item: (_normalised(item[0]), item[1].name))


def _normalised(distribution: str) -> str:
    return re.sub(r"[-_.]+", "-", distribution).lower()


def build_registry(*, quiet: bool = False) -> Registry:
    """A new registry: every built-in and installed plugin registered, every hook called (uncached).

    Parameters
    ----------
    quiet : bool
        Keep its problems and overrides in :attr:`Registry.problems` and :attr:`Registry.warnings`
        without logging them (``facerig references list`` reports them itself).
    """
    manager = pluggy.PluginManager("facerig")
    manager.add_hookspecs(hookspecs)
    reg = Registry(manager, quiet=quiet)
    for name in BUILTIN_PLUGINS:
        module = f"facerig.plugins.{name}"
        _register(reg, PluginInfo(name, module), lambda module=module: importlib.import_module(module))
    for dist, ep in third_party_entry_points():
        _register(reg, PluginInfo(ep.name, ep.value, dist), ep.load)
    for group in OLD_GROUPS:
        for ep in entry_points(group=group):
            if _normalised(ep.dist.name) != "facerig":
                reg.problem(
                    f"plugin '{ep.name}' of {ep.dist.name} is declared in the entry-point group '{group}', "
                    f"which facerig no longer reads: declare it in the group '{GROUP}'"
                )
    reg._descriptors = _named_functions(reg, "facerig_descriptors", "descriptor")
    reg._weight_methods = _named_functions(reg, "facerig_weight_methods", "weight method")
    reg._exporters, reg._exporter_plugins = _exporters(reg)
    reg._reference_dirs = _reference_dirs(reg)
    return reg


@lru_cache(maxsize=1)
def get_registry() -> Registry:
    """The process-wide registry, built on first use.

    A plugin installed while the process runs is seen after ``get_registry.cache_clear()``.
    """
    return build_registry()


def _register(reg: Registry, info: PluginInfo, load: Callable[[], object]) -> None:
    try:
        reg.manager.register(load(), name=info.key)
    except Exception as exc:  # a broken plugin is reported, never fatal
        reg.problem(f"{info.label} failed to load: {exc.__class__.__name__}: {exc}")
        return
    reg.plugins.append(info)


def _results(reg: Registry, hook_name: str) -> Iterator[tuple[PluginInfo, object]]:
    """``(plugin, value)`` of every implementation of a hook, in plugin order.

    Each implementation is called alone, so one that raises is reported and skipped; one that
    returns None offers nothing.
    """
    by_key = {p.key: (i, p) for i, p in enumerate(reg.plugins)}
    impls = getattr(reg.manager.hook, hook_name).get_hookimpls()
    for impl in sorted(impls, key=lambda impl: by_key[impl.plugin_name][0]):
        plugin = by_key[impl.plugin_name][1]
        try:
            value = impl.function()
        except Exception as exc:
            reg.problem(f"{plugin.label}: {hook_name} failed: {exc.__class__.__name__}: {exc}")
            continue
        if value is not None:
            yield plugin, value


def _claim(reg: Registry, table: dict, kind: str, key: str, value, plugin: PluginInfo) -> None:
    """Give ``key`` to ``plugin``'s ``value``: the precedence rule (a later claim overrides)."""
    if key in table:
        reg.warn(override_message(kind, key, plugin.label, table[key][0].label))
    table[key] = (plugin, value)


def _named_functions(reg: Registry, hook_name: str, kind: str) -> dict:
    table: dict = {}
    for plugin, value in _results(reg, hook_name):
        if not isinstance(value, Mapping):
            reg.problem(f"{plugin.label}: {hook_name} returned a {type(value).__name__}, not a dict of functions")
            continue
        for name, function in value.items():
            if isinstance(name, str) and callable(function):
                _claim(reg, table, kind, name, function, plugin)
            else:
                reg.problem(f"{plugin.label}: {hook_name}: {name!r} is not a name with a function")
    return {name: _guarded(kind, name, function, plugin) for name, (plugin, function) in table.items()}


#: The shape each kind of function must return, from its arguments (see :mod:`facerig.hookspecs`).
_RESULT_SHAPES = {
    "descriptor": lambda depth, *_: tuple(depth.shape),
    "weight method": lambda weights, corners, *_: (len(corners), weights.shape[1]),
}


def call_plugin(what: str, function: Callable, *args, where=None, **kwargs):
    """``function(*args, **kwargs)``, a third-party plugin's (``what``: "exporter 'x' of
    plugin y"): what it raises, but for facerig's own errors, is a
    :class:`facerig.errors.PluginError` naming it (and the file ``where``, when given)."""
    from facerig.errors import FacerigError, PluginError

    try:
        return function(*args, **kwargs)
    except FacerigError:
        raise
    except Exception as exc:
        raise PluginError(f"{what} failed: {exc.__class__.__name__}: {exc}", where) from exc


def _guarded(kind: str, name: str, function: Callable, plugin: PluginInfo) -> Callable:
    """``function`` as the rig calls it: a third-party plugin's is wrapped so that what it raises,
    or a result of the wrong shape, is a :class:`facerig.errors.PluginError` naming the plugin
    (the installation is at fault, not facerig); a built-in one is returned as it is."""
    if plugin.distribution is None:
        return function
    from facerig.errors import PluginError

    what = f"{kind} '{name}' of {plugin.label}"
    expected = _RESULT_SHAPES[kind]

    @functools.wraps(function)
    def call(*args):
        out = call_plugin(what, function, *args)
        if getattr(out, "shape", None) is None or tuple(out.shape) != expected(*args):
            shape = getattr(out, "shape", type(out).__name__)
            raise PluginError(f"{what} returned {shape}, not an array of shape {expected(*args)}")
        return out

    return call


def _listed(reg: Registry, plugin: PluginInfo, hook_name: str, value) -> list | tuple:
    if isinstance(value, (list, tuple)):
        return value
    reg.problem(f"{plugin.label}: {hook_name} returned a {type(value).__name__}, not a list")
    return ()


def _exporter_problem(exporter) -> str | None:
    if not isinstance(exporter, Exporter) or not callable(exporter.write) or not isinstance(exporter.name, str):
        return "is not an exporter (a name, suffixes and a write method)"
    suffixes = exporter.suffixes
    if not isinstance(suffixes, (list, tuple)) or not all(isinstance(s, str) and s.startswith(".") for s in suffixes):
        return f"has suffixes {suffixes!r}, not a tuple of '.ext' strings"
    return None


def _exporters(reg: Registry) -> tuple[dict[str, Exporter], dict[str, PluginInfo]]:
    """``({suffix: exporter}, {suffix: the plugin it came from})``."""
    table: dict = {}
    for plugin, value in _results(reg, "facerig_exporters"):
        for exporter in _listed(reg, plugin, "facerig_exporters", value):
            problem = _exporter_problem(exporter)
            if problem:
                reg.problem(f"{plugin.label}: facerig_exporters: {exporter!r} {problem}")
                continue
            for suffix in exporter.suffixes:
                _claim(reg, table, "exporter suffix", suffix.lower(), exporter, plugin)
    exporters = {suffix: exporter for suffix, (_, exporter) in table.items()}
    return exporters, {suffix: plugin for suffix, (plugin, _) in table.items()}


def _reference_dirs(reg: Registry) -> list[tuple[PluginInfo, Path]]:
    out = []
    for plugin, value in _results(reg, "facerig_references"):
        for directory in _listed(reg, plugin, "facerig_references", value):
            if isinstance(directory, (str, os.PathLike)):
                out.append((plugin, Path(directory)))
            else:
                reg.problem(f"{plugin.label}: facerig_references: {directory!r} is not a directory path")
    return out
