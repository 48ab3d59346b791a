"""The suite's own rules: nothing skips silently, in CI nothing skips at all, no test can hang."""

import ast
import tomllib
from pathlib import Path

import pytest

from devkit import clients

REPO = Path(__file__).resolve().parents[1]


def test_a_missing_requirement_skips_locally_and_fails_in_ci(monkeypatch):
    monkeypatch.delenv("CI", raising=False)
    clients.require(True, "never raised")
    with pytest.raises(pytest.skip.Exception, match="the data is missing"):
        clients.require(False, "the data is missing")
    for value in ("true", "TRUE", "1"):
        monkeypatch.setenv("CI", value)
        with pytest.raises(pytest.fail.Exception, match="the data is missing .*CI=true"):
            clients.require(False, "the data is missing")
    monkeypatch.setenv("CI", "false")
    with pytest.raises(pytest.skip.Exception):
        clients.require(False, "the data is missing")


def test_missing_shared_data_and_wheel_go_through_the_one_helper(monkeypatch, tmp_path):
    monkeypatch.setenv("FACERIG_SHARED", str(tmp_path))
    monkeypatch.setenv("CI", "true")
    with pytest.raises(pytest.fail.Exception, match="ict_face_model.npz not found"):
        clients.ict_model_file()
    with pytest.raises(pytest.fail.Exception, match="ogre_head.obj not found"):
        clients.shared_file("data", "faces", "ogre_head.obj")
    from devkit import makehuman

    monkeypatch.setattr(makehuman, "default_wheel_path", lambda: None)  # a clone without the wheel
    with pytest.raises(pytest.fail.Exception, match="anny 0.6.2 wheel"):
        clients.anny_wheel_path()


def _skip_calls(path: Path) -> list[str]:
    """``pytest.skip(...)``, ``pytest.importorskip(...)`` and skip markers in a module."""
    found = []
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Attribute) and node.attr in ("skip", "skipif", "importorskip"):
            if isinstance(node.value, ast.Name | ast.Attribute):
                found.append(f"{path.relative_to(REPO)}:{node.lineno} {ast.unparse(node)}")
    return found


def test_nothing_skips_but_through_devkit_clients():
    modules = [*sorted((REPO / "tests").glob("*.py")), *sorted((REPO / "devkit").glob("*.py"))]
    calls = [c for path in modules if path.name != "clients.py" for c in _skip_calls(path)]
    # this module names them to test the helper
    assert [c for c in calls if not c.startswith("tests/test_suite_rules.py")] == []


def test_ci_exports_ci_and_runs_the_readme_command_with_timeouts_and_durations():
    run = (REPO / ".ci" / "run").read_text()
    assert "export CI=true" in run and run.rstrip().endswith("bash .ci/setup.sh && pytest")
    pytest_ini = tomllib.loads((REPO / "pyproject.toml").read_text())["tool"]["pytest"]["ini_options"]
    assert "-rs" in pytest_ini["addopts"].split() and "--durations=25" in pytest_ini["addopts"].split()
    assert "-n auto" in pytest_ini["addopts"]  # every core: the suite fits its time on two
    assert 0 < int(pytest_ini["timeout"]) <= 300
    assert any(m.startswith("slow:") for m in pytest_ini["markers"])


def test_heavy_groups_are_marked_slow():
    """The modules whose tests take seconds each carry ``pytestmark = pytest.mark.slow``."""
    for name in ("test_ict.py", "test_clients.py", "test_real_rig.py"):
        tree = ast.parse((REPO / "tests" / name).read_text())
        marks = [
            ast.unparse(n.value)
            for n in tree.body
            if isinstance(n, ast.Assign) and any(getattr(t, "id", "") == "pytestmark" for t in n.targets)
        ]
        assert any("pytest.mark.slow" in m for m in marks), name
