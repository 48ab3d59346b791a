"""The plugin registry: built-in and third-party plugins, loaded through entry points.

Built-in plugins are declared as entry points of the ``facerig`` distribution itself, exactly
like a third-party plugin. A plugin that fails to import or whose hook raises is reported by
name in :attr:`Registry.problems` and skipped: it never stops the others from loading.

The reference packages the plugins ship are listed by :mod:`facerig.references.registry`.
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass, field
from functools import lru_cache
from importlib.metadata import entry_points
from pathlib import Path

import pluggy

from facerig import hookspecs

GROUPS = ("facerig",)

#: Built-in plugin modules, registered directly when running from a source tree that was not
#: installed (so that no entry points exist).
BUILTIN_MODULES = {
    "descriptors": "facerig.plugins.descriptors",
    "weights": "facerig.plugins.weights",
    "gltf": "facerig.plugins.gltf",
    "usd": "facerig.plugins.usd",
    "references": "facerig.plugins.references",
}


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
                self.problems.append(
                    f"plugin '{impl.plugin_name}': {hook_name} failed: {exc.__class__.__name__}: {exc}"
                )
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
                reg.problems.append(
                    f"plugin '{ep.name}' ({group}, {origin}): failed to load: {exc.__class__.__name__}: {exc}"
                )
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
