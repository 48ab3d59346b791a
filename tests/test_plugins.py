"""The plugin contract: third-party plugins installed through real entry points, for every hook.

A temporary site folder holds the plugins' modules and their distributions' ``*.dist-info``
(``entry_points.txt``), as ``pip install`` would leave them:

- ``facerig-studio`` (entry point ``studio``): a descriptor overriding ``gaussian`` and a new one
  ``mydesc``, a weight method overriding ``barycentric``, an exporter claiming ``.glb`` and one for
  ``.rigtxt``, a reference package overriding ``cartoon``;
- ``facerig-zeta`` (entry point ``aaa``): overrides ``gaussian`` again; it comes after
  facerig-studio by distribution name, although its entry-point name sorts first;
- ``facerig-broken``: a module that does not exist, a hook that raises, hooks returning the wrong
  types, a hook with a wrong signature;
- ``facerig`` itself, declaring a built-in as an entry point (an old install): not registered twice.
"""

import json
import shutil
import sys
import textwrap

import numpy as np
import pytest

from devkit.procedural import procedural_head, procedural_reference
from facerig import load_reference, rig_face
from facerig.errors import PluginError
from facerig.io.resources import data_dir
from facerig.outputs.export import export_rig
from facerig.pluginmanager import BUILTIN_PLUGINS, build_registry, get_registry
from facerig.references.registry import reference_entries

STUDIO = """
from pathlib import Path

from facerig.hookspecs import hookimpl
from facerig.method.descriptors import gaussian as builtin_gaussian, laplacian_gaussian
from facerig.plugins.weights import barycentric as builtin_barycentric

CALLS = []


def _shapes(*arrays):
    return tuple((a.shape, a.dtype.kind) for a in arrays)


def gaussian(depth, mask, face_scale_px, radius):
    return builtin_gaussian(depth, mask, face_scale_px, radius)


def mydesc(depth, mask, face_scale_px, radius):
    CALLS.append(("mydesc", _shapes(depth, mask), face_scale_px, radius))
    return laplacian_gaussian(depth, mask, face_scale_px, radius)


def barycentric(reference_weights, corners, barycentric, distances):
    CALLS.append(("barycentric", _shapes(reference_weights, corners, barycentric, distances)))
    return builtin_barycentric(reference_weights, corners, barycentric, distances)


class StudioGlb:
    name = "studio-glb"
    suffixes = (".glb",)

    def write(self, result, path, **options):
        path.write_text("studio glb\\n")


class RigText:
    name = "rigtxt"
    suffixes = (".rigtxt",)

    def write(self, result, path, *, max_influences=None, **options):
        lines = [f"vertices {result.mesh.n_vertices}", f"max_influences {max_influences}", *result.joint_names]
        path.write_text("\\n".join(lines) + "\\n")
        return [path]


@hookimpl
def facerig_descriptors():
    return {"gaussian": gaussian, "mydesc": mydesc}


@hookimpl
def facerig_weight_methods():
    return {"barycentric": barycentric}


@hookimpl
def facerig_exporters():
    return [StudioGlb(), RigText()]


@hookimpl
def facerig_references():
    return [Path(REFERENCES) / "cartoon"]
"""

ZETA = """
from facerig.hookspecs import hookimpl
from facerig.method.descriptors import gaussian as builtin_gaussian


def gaussian(depth, mask, face_scale_px, radius):
    return builtin_gaussian(depth, mask, face_scale_px, radius)


@hookimpl
def facerig_descriptors():
    return {"gaussian": gaussian}
"""

EXPLODING = """
from facerig.hookspecs import hookimpl


@hookimpl
def facerig_references():
    raise RuntimeError("disk on fire")


@hookimpl
def facerig_weight_methods():
    return {"steady": lambda w, c, b, d: w[c[:, 0]], "short": lambda w, c, b, d: w[c[:3, 0]]}


def fragile(depth, mask, face_scale_px, radius):
    return 1 / 0


@hookimpl
def facerig_descriptors():
    return {"fragile": fragile}


class Flaky:
    name = "flaky"
    suffixes = (".flaky",)

    def write(self, result, path, **options):
        raise RuntimeError("out of licences")


class Junk:
    name = "junk"
    suffixes = (".junk",)

    def write(self, result, path, **options):
        return "not a list"


@hookimpl
def facerig_exporters():
    return [Flaky(), Junk()]
"""

WRONG = """
from facerig.hookspecs import hookimpl


class NoWrite:
    name = "nowrite"
    suffixes = (".nowrite",)


@hookimpl
def facerig_descriptors():
    return [lambda depth, mask, face_scale_px, radius: depth]


@hookimpl
def facerig_weight_methods():
    return {"three": 3}


@hookimpl
def facerig_exporters():
    return [NoWrite()]


@hookimpl
def facerig_references():
    return "not a list"
"""

BADSIG = """
from facerig.hookspecs import hookimpl


@hookimpl
def facerig_descriptors(extra):
    return {}
"""

MODULES = {
    "facerig_studio_plugin": STUDIO,
    "facerig_zeta_plugin": ZETA,
    "facerig_broken_exploding": EXPLODING,
    "facerig_broken_wrong": WRONG,
    "facerig_broken_badsig": BADSIG,
}

DISTRIBUTIONS = {
    "facerig-studio": {"studio": "facerig_studio_plugin"},
    "facerig-zeta": {"aaa": "facerig_zeta_plugin"},
    "facerig-broken": {
        "missing": "no_such_module_here",
        "exploding": "facerig_broken_exploding",
        "wrong": "facerig_broken_wrong",
        "badsig": "facerig_broken_badsig",
    },
    "facerig": {"descriptors": "facerig.plugins.descriptors"},
}


def _install(site, references):
    """Write the plugin modules and one ``*.dist-info`` per distribution into ``site``."""
    for module, source in MODULES.items():
        source = source.replace("REFERENCES", repr(str(references)))
        (site / f"{module}.py").write_text(textwrap.dedent(source))
    for dist, eps in DISTRIBUTIONS.items():
        info = site / f"{dist.replace('-', '_')}-1.0.dist-info"
        info.mkdir()
        (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {dist}\nVersion: 1.0\n")
        lines = "".join(f"{name} = {target}\n" for name, target in eps.items())
        (info / "entry_points.txt").write_text(f"[facerig]\n{lines}")


def _studio_cartoon(folder):
    """The built-in cartoon package under the same name, told apart by its description."""
    shutil.copytree(data_dir("references") / "cartoon", folder)
    manifest = json.loads((folder / "reference.json").read_text())
    manifest["description"] = "the studio's cartoon"
    (folder / "reference.json").write_text(json.dumps(manifest))


@pytest.fixture(scope="module")
def registry(tmp_path_factory):
    """The process-wide registry while the plugins are installed."""
    root = tmp_path_factory.mktemp("plugins")
    site = root / "site"
    site.mkdir()
    _studio_cartoon(root / "references" / "cartoon")
    _install(site, root / "references")
    with pytest.MonkeyPatch.context() as mp:
        mp.syspath_prepend(str(site))
        mp.delenv("FACERIG_REFERENCE_PATH", raising=False)
        get_registry.cache_clear()
        yield get_registry()
        get_registry.cache_clear()
    for module in MODULES:
        sys.modules.pop(module, None)


@pytest.fixture(scope="module")
def studio(registry):
    return sys.modules["facerig_studio_plugin"]


def _labels(registry):
    return [p.label for p in registry.plugins]


def test_builtins_first_then_third_party_by_distribution_then_entry_point(registry):
    assert [p.key for p in registry.plugins] == [
        *BUILTIN_PLUGINS,
        "facerig-broken:exploding",
        "facerig-broken:wrong",
        "facerig-studio:studio",
        "facerig-zeta:aaa",
    ]
    assert registry.plugins[0].origin == "built-in"
    assert registry.plugins[-1].origin == "entry point (facerig-zeta)"
    # facerig's own entry point (an old install) is skipped, not registered twice
    assert not any(p.startswith("plugin 'descriptors'") for p in registry.problems)


def test_a_later_plugin_overrides_and_the_warning_names_both(registry, studio):
    zeta = sys.modules["facerig_zeta_plugin"]
    desc = registry.descriptors()
    assert desc["gaussian"].__wrapped__ is zeta.gaussian and desc["mydesc"].__wrapped__ is studio.mydesc
    assert desc["laplacian_gaussian"].__module__ == "facerig.method.descriptors"
    methods = registry.weight_methods()
    assert methods["barycentric"].__wrapped__ is studio.barycentric  # the winner, behind its guard
    assert methods["idw"].__module__ == "facerig.plugins.weights"
    exporters = {suffix: e.name for suffix, e in registry.exporters().items()}
    assert exporters == {
        ".glb": "studio-glb",
        ".gltf": "gltf",
        ".usda": "usd",
        ".usdc": "usd",
        ".usdz": "usd",
        ".rigtxt": "rigtxt",
        ".flaky": "flaky",
        ".junk": "junk",
    }
    studio_label, builtin = "plugin 'studio' of facerig-studio", "built-in plugin"
    assert registry.warnings == [
        f"descriptor 'gaussian' of {studio_label} overrides the one of {builtin} 'descriptors'",
        f"descriptor 'gaussian' of plugin 'aaa' of facerig-zeta overrides the one of {studio_label}",
        f"weight method 'barycentric' of {studio_label} overrides the one of {builtin} 'weights'",
        f"exporter suffix '.glb' of {studio_label} overrides the one of {builtin} 'gltf'",
    ]


def test_a_broken_plugin_is_reported_by_name_and_skipped(registry):
    problems = "\n".join(registry.problems)
    assert "plugin 'missing' of facerig-broken failed to load: ModuleNotFoundError" in problems
    assert "plugin 'badsig' of facerig-broken failed to load: PluginValidationError" in problems
    assert "plugin 'exploding' of facerig-broken: facerig_references failed: RuntimeError: disk on fire" in problems
    assert "plugin 'wrong' of facerig-broken: facerig_descriptors returned a list, not a dict" in problems
    assert "plugin 'wrong' of facerig-broken: facerig_weight_methods: 'three' is not a name with a function" in problems
    assert "plugin 'wrong' of facerig-broken: facerig_exporters: " in problems and "is not an exporter" in problems
    assert "plugin 'wrong' of facerig-broken: facerig_references returned a str, not a list" in problems
    assert len(registry.problems) == 7
    # what the exploding plugin's other hook offers still counts, and nothing of the broken ones leaks
    assert "steady" in registry.weight_methods() and "three" not in registry.weight_methods()
    assert ".nowrite" not in registry.exporters()


@pytest.fixture(scope="module")
def rigged(registry, studio):
    studio.CALLS.clear()
    reference = procedural_reference(None, "human", subdivisions=4)
    target, _ = procedural_head(5, "human", subdivisions=4)
    result = rig_face(target, reference, resolution=128, sequence="mydesc:0.03")
    return result, reference, target, list(studio.CALLS)


def test_a_new_descriptor_and_an_overriding_weight_method_run_in_rig_face(rigged):
    result, reference, target, calls = rigged
    assert result.options.as_dict()["sequence"] == ["mydesc(0.03)"]
    descriptor_calls = [c[1:] for c in calls if c[0] == "mydesc"]
    assert descriptor_calls  # called as descriptor(depth, mask, face_scale_px, radius)
    for ((shape, kind), (mask_shape, mask_kind)), face_scale_px, radius in descriptor_calls:
        assert shape == mask_shape and (kind, mask_kind) == ("f", "b")
        assert isinstance(face_scale_px, float) and radius == 0.03
    (weights, corners, bary, dist) = next(c[1] for c in calls if c[0] == "barycentric")
    n_ref, n_joints, n = reference.mesh.n_vertices, len(reference.joint_names), target.n_vertices
    assert weights == ((n_ref, n_joints), "f") and corners == ((n, 3), "i")
    assert bary == ((n, 3), "f") and dist == ((n, 3), "f")
    # the plugin's descriptor is laplacian_gaussian under another name: the same rig
    same = rig_face(target, reference, resolution=128, sequence="laplacian_gaussian:0.03")
    np.testing.assert_array_equal(result.weights.toarray(), same.weights.toarray())


def test_exporters_write_through_export_rig(rigged, tmp_path):
    result = rigged[0]
    out = tmp_path / "face.rigtxt"
    assert export_rig(result, out, max_influences=4) == [out]
    lines = out.read_text().splitlines()
    assert lines[:2] == [f"vertices {result.mesh.n_vertices}", "max_influences 4"]
    assert lines[2:] == list(result.joint_names)
    assert export_rig(result, tmp_path / "face.GLB") == [tmp_path / "face.GLB"]
    assert (tmp_path / "face.GLB").read_text() == "studio glb\n"


def test_an_exporter_that_fails_is_an_error_naming_its_plugin(rigged, tmp_path):
    # it was an internal error that named no plugin (exit 1), and a write returning a string
    # listed each of its characters as a file written
    result = rigged[0]
    plugin = "plugin 'exploding' of facerig-broken"
    with pytest.raises(PluginError, match=f"face.flaky: exporter 'flaky' of {plugin} failed: RuntimeError: out of lic"):
        export_rig(result, tmp_path / "face.flaky")
    with pytest.raises(PluginError, match=f"exporter 'junk' of {plugin} returned 'not a list', not the list of files"):
        export_rig(result, tmp_path / "face.junk")
    assert export_rig(result, tmp_path / "face.rigtxt") == [tmp_path / "face.rigtxt"]


def test_a_plugin_function_that_fails_in_the_rig_is_an_error_naming_its_plugin(registry):
    # a descriptor that raised was "internal error: ZeroDivisionError" naming no plugin (exit 1), a
    # weight method returning too few rows a numpy broadcasting error
    reference = procedural_reference(None, "human", subdivisions=4)
    target, _ = procedural_head(5, "human", subdivisions=4)
    plugin = "plugin 'exploding' of facerig-broken"
    lean = {"resolution": 128, "shapes": "none", "refine": False}
    with pytest.raises(PluginError, match=f"descriptor 'fragile' of {plugin} failed: ZeroDivisionError: division"):
        rig_face(target, reference, sequence="fragile:0.03", **lean)
    with pytest.raises(PluginError, match=rf"weight method 'short' of {plugin} returned \(3, 21\), not an array of"):
        rig_face(target, reference, weight_method="short", **lean)
    assert registry.descriptors()["laplacian_gaussian"].__module__ == "facerig.method.descriptors"  # not wrapped


def test_the_exporter_protocol_documents_what_the_built_in_exporters_are_given():
    # a plugin author reads facerig.hookspecs: it named neither `asset` (the whole asset written
    # back) nor `shape_animation`, nor the optional `losses` and `changes`
    import inspect

    from facerig.hookspecs import Exporter
    from facerig.plugins.gltf import GltfExporter
    from facerig.plugins.usd import UsdExporter

    documented = inspect.getdoc(Exporter.write) + inspect.getdoc(Exporter)
    for exporter in (GltfExporter, UsdExporter):
        keywords = [p.name for p in inspect.signature(exporter.write).parameters.values() if p.kind is p.KEYWORD_ONLY]
        assert keywords and all(f"``{k}``" in documented for k in keywords), (exporter, keywords)
        for method in ("files", "losses", "changes"):
            assert f"``{method}(" in documented or not callable(getattr(exporter, method, None)), method


def test_a_plugin_reference_overrides_the_builtin_one(registry, capsys):
    from facerig.cli.main import main

    listing = reference_entries(registry)
    cartoon = {e.name: e for e in listing.entries}["cartoon"]
    assert cartoon.origin == "entry point (facerig-studio)"
    assert load_reference("cartoon").manifest["description"] == "the studio's cartoon"
    builtin_dir = data_dir("references") / "cartoon"
    expected = (
        f"reference 'cartoon' of plugin 'studio' of facerig-studio ({cartoon.path}) "
        f"overrides the one of built-in plugin 'references' ({builtin_dir})"
    )
    assert listing.warnings[-1] == expected
    assert main(["references", "list"]) == 0
    err = capsys.readouterr().err
    assert f"warning: {expected}" in err and "skipped: plugin 'missing' of facerig-broken" in err


def test_the_reference_path_overrides_a_plugin_reference(registry, tmp_path, monkeypatch):
    plugin_dir = {e.name: e for e in reference_entries(registry).entries}["cartoon"].path
    _studio_cartoon(tmp_path / "cartoon")
    monkeypatch.setenv("FACERIG_REFERENCE_PATH", str(tmp_path))
    listing = reference_entries(registry)
    assert {e.name: e for e in listing.entries}["cartoon"].origin == f"path ({tmp_path})"
    assert listing.warnings[-1] == (
        f"reference 'cartoon' of FACERIG_REFERENCE_PATH folder {tmp_path} ({tmp_path / 'cartoon'}) "
        f"overrides the one of plugin 'studio' of facerig-studio ({plugin_dir})"
    )


def test_a_plugin_in_an_old_entry_point_group_is_reported_not_silently_ignored(tmp_path, monkeypatch):
    (tmp_path / "oldstyle.py").write_text("from facerig.hookspecs import hookimpl\n")
    info = tmp_path / "facerig_oldstyle-1.0.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: facerig-oldstyle\nVersion: 1.0\n")
    (info / "entry_points.txt").write_text("[facerig.exporters]\nold = oldstyle\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    reg = build_registry()
    (problem,) = [p for p in reg.problems if "oldstyle" in p]
    assert "'facerig.exporters'" in problem and "group 'facerig'" in problem
    assert "old" not in {p.key for p in reg.plugins}
