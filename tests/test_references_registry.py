"""The reference registry: built-ins, FACERIG_REFERENCE_PATH, precedence, broken packages.

Reference packages shipped by entry-point plugins are tested with the other hooks, in
tests/test_plugins.py.
"""

import argparse
import json
import logging
import os
import shutil

import pytest

from facerig.cli.references import register
from facerig.errors import InputError
from facerig.io.resources import data_dir
from facerig.pluginmanager import build_registry
from facerig.references.registry import load_reference, reference_entries, resolve_reference


def _copy_as(src_name, dst, new_name):
    shutil.copytree(data_dir("references") / src_name, dst)
    m = json.loads((dst / "reference.json").read_text())
    m["name"] = new_name
    (dst / "reference.json").write_text(json.dumps(m))
    return dst


def test_builtins_are_listed():
    by = {e.name: e for e in reference_entries(build_registry()).entries}
    assert {"human", "cartoon"} <= set(by)
    assert by["human"].origin == "built-in" and by["human"].kind == "human"
    assert by["cartoon"].kind == "cartoon"
    assert by["human"].n_feature_points == 20 and by["human"].n_vertices > 1000
    assert by["human"].variants == ("artist",)


def test_reference_path(tmp_path, monkeypatch):
    folder = tmp_path / "studio"
    folder.mkdir()
    _copy_as("human", folder / "hero", "hero")
    bad = _copy_as("human", folder / "broken", "broken")
    (bad / "reference.json").write_text('{"name": "broken"}')
    single = _copy_as("cartoon", tmp_path / "solo", "solo")  # a package listed directly
    monkeypatch.setenv("FACERIG_REFERENCE_PATH", os.pathsep.join([str(folder), str(single), str(tmp_path / "nowhere")]))
    listing = reference_entries(build_registry())
    by = {e.name: e for e in listing.entries}
    assert by["hero"].origin == f"path ({folder})"
    assert "solo" in by and by["human"].origin == "built-in"
    assert any(p.startswith("reference broken") for p in listing.problems)
    assert any("nowhere" in p and "does not exist" in p for p in listing.problems)
    assert listing.warnings == ()
    ref, sel = resolve_reference("hero")
    assert ref.name == "hero" and sel is None


def test_a_later_source_overrides_and_the_warning_names_both(tmp_path, monkeypatch, caplog):
    first, second = tmp_path / "first", tmp_path / "second"
    _copy_as("human", first / "human", "human")
    _copy_as("cartoon", first / "hero", "hero")
    _copy_as("human", second / "hero", "hero")
    monkeypatch.setenv("FACERIG_REFERENCE_PATH", os.pathsep.join([str(first), str(second)]))
    with caplog.at_level(logging.WARNING, logger="facerig"):
        listing = reference_entries(build_registry())
    by = {e.name: e for e in listing.entries}
    assert by["human"].path == first / "human" and by["human"].origin == f"path ({first})"
    assert by["hero"].path == second / "hero" and by["hero"].kind == "human"
    builtin = data_dir("references") / "human"
    assert listing.warnings == (
        f"reference 'human' of FACERIG_REFERENCE_PATH folder {first} ({first / 'human'}) "
        f"overrides the one of built-in plugin 'references' ({builtin})",
        f"reference 'hero' of FACERIG_REFERENCE_PATH folder {second} ({second / 'hero'}) "
        f"overrides the one of FACERIG_REFERENCE_PATH folder {first} ({first / 'hero'})",
    )
    assert [r.getMessage() for r in caplog.records] == list(listing.warnings)
    assert load_reference("human").path == first / "human"
    assert [e.name for e in listing.entries][:2] == ["cartoon", "human"]  # an override keeps its place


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
    with pytest.raises(InputError, match="resolve_reference"):
        load_reference("auto")


def test_load_reference_is_the_public_one():
    import facerig

    assert facerig.load_reference is load_reference
    assert load_reference("human").path == data_dir("references") / "human"
    assert load_reference(data_dir("references") / "cartoon" / "reference.json").name == "cartoon"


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
    assert any("missing" in p for p in doc["problems"]) and doc["warnings"] == []
    assert main(["references", "list"]) == 0  # the command line shows the warnings on stderr
    out = capsys.readouterr()
    assert "human" in out.out and "built-in" in out.out and "warning: skipped:" in out.err


def test_facerig_references_command_through_the_main_cli(capsys):
    from facerig.cli.main import main

    assert main(["references", "list"]) == 0
    assert "cartoon" in capsys.readouterr().out
    assert main(["references", "add", "no-such-rig.glb", "--name", "x", "--out", "unused-out"]) == 2
    assert "no-such-rig.glb: file not found" in capsys.readouterr().err


def test_a_broken_reference_source_is_said_once_however_often_the_references_are_listed(tmp_path, monkeypatch, caplog):
    # a batch lists the references for every asset (the resume stamp, `auto`): it said every broken
    # package and every override once per asset
    missing = tmp_path / "missing"
    first, second = tmp_path / "first", tmp_path / "second"
    _copy_as("cartoon", first / "hero", "hero")
    _copy_as("human", second / "hero", "hero")
    monkeypatch.setenv("FACERIG_REFERENCE_PATH", os.pathsep.join(map(str, [missing, first, second])))
    registry = build_registry()
    with caplog.at_level(logging.WARNING, logger="facerig"):
        listings = [reference_entries(registry) for _ in range(3)]
    problem = f"FACERIG_REFERENCE_PATH: folder {missing} does not exist"
    (override,) = [w for w in listings[0].warnings if w.startswith("reference 'hero'")]
    assert all(problem in listing.problems and override in listing.warnings for listing in listings)
    assert [r.getMessage() for r in caplog.records] == [problem, override]
    with caplog.at_level(logging.WARNING, logger="facerig"):
        reference_entries(build_registry())  # a new registry (a new process) says them again
    assert [r.getMessage() for r in caplog.records].count(problem) == 2


def test_references_list_says_each_problem_once(tmp_path, monkeypatch, capsys):
    from facerig.cli.main import main

    missing = tmp_path / "missing"
    monkeypatch.setenv("FACERIG_REFERENCE_PATH", str(missing))
    assert main(["references", "list"]) == 0
    err = capsys.readouterr().err
    assert err.count(f"folder {missing} does not exist") == 1, err
    assert main(["references", "list", "--json"]) == 0
    out, err = capsys.readouterr()
    assert f"folder {missing} does not exist" in "".join(json.loads(out)["problems"]) and "does not exist" not in err
