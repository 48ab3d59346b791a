"""The reference registry: built-ins, entry-point plugins, FACERIG_REFERENCE_PATH, broken ones."""

import argparse
import json
import shutil
import textwrap

import pytest

from facerig.cli.references import register
from facerig.errors import InputError
from facerig.io.resources import data_dir
from facerig.pluginmanager import build_registry
from facerig.references.registry import reference_entries, resolve_reference


def _copy_as(src_name, dst, new_name):
    shutil.copytree(data_dir("references") / src_name, dst)
    m = json.loads((dst / "reference.json").read_text())
    m["name"] = new_name
    (dst / "reference.json").write_text(json.dumps(m))
    return dst


def test_builtins_are_listed():
    entries, _ = reference_entries(build_registry())
    by = {e.name: e for e in entries}
    assert {"human", "cartoon"} <= set(by)
    assert by["human"].origin == "built-in" and by["human"].kind == "human"
    assert by["cartoon"].kind == "cartoon"
    assert by["human"].n_feature_points == 20 and by["human"].n_vertices > 1000
    assert by["human"].variants == ("artist",)


def test_entry_point_plugin_and_broken_one(tmp_path, monkeypatch):
    site = tmp_path / "site"
    site.mkdir()
    refs = _copy_as("cartoon", tmp_path / "toon2", "toon2")
    (site / "studio_refs.py").write_text(
        textwrap.dedent(f"""
        from pathlib import Path
        from facerig.hookspecs import hookimpl

        @hookimpl
        def facerig_references():
            return [Path({str(refs)!r})]
    """)
    )
    (site / "exploding_refs.py").write_text(
        textwrap.dedent("""
        from facerig.hookspecs import hookimpl

        @hookimpl
        def facerig_references():
            raise RuntimeError("disk on fire")
    """)
    )
    dist = site / "facerig_studio-1.0.dist-info"
    dist.mkdir()
    (dist / "METADATA").write_text("Metadata-Version: 2.1\nName: facerig-studio\nVersion: 1.0\n")
    (dist / "entry_points.txt").write_text(
        "[facerig]\nstudio = studio_refs\nmissing = no_such_module_here\nexploding = exploding_refs\n"
    )
    monkeypatch.syspath_prepend(str(site))
    reg = build_registry()
    entries, problems = reference_entries(reg)
    by = {e.name: e for e in entries}
    assert "toon2" in by and by["toon2"].origin == "entry point (facerig-studio)"
    assert {"human", "cartoon"} <= set(by)  # the broken ones stop nothing
    assert any("'missing'" in p and "failed to load" in p for p in problems)
    assert any("'exploding'" in p and "disk on fire" in p for p in problems)


def test_reference_path(tmp_path, monkeypatch):
    folder = tmp_path / "studio"
    folder.mkdir()
    _copy_as("human", folder / "hero", "hero")
    bad = _copy_as("human", folder / "broken", "broken")
    (bad / "reference.json").write_text('{"name": "broken"}')
    single = _copy_as("cartoon", tmp_path / "solo", "solo")  # a package listed directly
    import os

    monkeypatch.setenv("FACERIG_REFERENCE_PATH", os.pathsep.join([str(folder), str(single), str(tmp_path / "nowhere")]))
    entries, problems = reference_entries(build_registry())
    by = {e.name: e for e in entries}
    assert by["hero"].origin == f"path ({folder})"
    assert "solo" in by and "human" in by
    assert any(p.startswith("reference broken") for p in problems)
    assert any("nowhere" in p and "does not exist" in p for p in problems)
    ref, sel = resolve_reference("hero")
    assert ref.name == "hero" and sel is None


def test_resolve_by_name_path_variant_and_errors(tmp_path):
    ref, _ = resolve_reference("cartoon")
    assert ref.kind == "cartoon"
    ref, _ = resolve_reference(str(data_dir("references") / "human"))
    assert ref.name == "human"
    art, _ = resolve_reference("human:artist")
    assert art.name == "human:artist" and "jaw" in art.joint_names and len(art.joint_names) > 21
    assert art.feature_points.keys() == ref.feature_points.keys()
    with pytest.raises(InputError, match="unknown reference 'nobody'"):
        resolve_reference("nobody")
    with pytest.raises(InputError, match="no variant"):
        resolve_reference("cartoon:artist")
    with pytest.raises(InputError, match="needs the target"):
        resolve_reference("auto")


def test_cli_list(capsys, tmp_path, monkeypatch):
    from facerig.cli.main import main

    monkeypatch.setenv("FACERIG_REFERENCE_PATH", str(tmp_path / "missing"))
    ap = argparse.ArgumentParser()
    register(ap.add_subparsers())
    args = ap.parse_args(["references", "list", "--json"])
    assert args.func(args) == 0
    doc = json.loads(capsys.readouterr().out)
    names = [r["name"] for r in doc["references"]]
    assert "human" in names and "cartoon" in names
    assert any("missing" in p for p in doc["problems"])
    assert main(["references", "list"]) == 0  # the command line shows the warnings on stderr
    out = capsys.readouterr()
    assert "human" in out.out and "built-in" in out.out and "warning: skipped:" in out.err


def test_facerig_references_command_through_the_main_cli(capsys):
    from facerig.cli.main import main

    assert main(["references", "list"]) == 0
    assert "cartoon" in capsys.readouterr().out
    assert main(["references", "add", "no-such-rig.glb", "--name", "x", "--out", "unused-out"]) == 2
    assert "rig file not found" in capsys.readouterr().err
