"""A bad method option is found before any work: ``facerig rig`` and ``facerig batch`` refuse
it (exit 2, one line) before the target is even read, as they do a misspelt output name."""

import json

import pytest

import facerig.method.load
from facerig.cli.main import main

TRI = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"

BAD = {
    "weight method": (["--weights", "nearest"], "unknown weight method 'nearest'"),
    "descriptor": (["--sequence", "gaussian:0.1,sobel:0.05"], "unknown descriptor 'sobel'"),
    "resolution": (["--resolution", "16"], "resolution must be at least 32"),
    "shape": (["--shapes", "jawOpen,jawOpn"], "unknown shapes ['jawOpn']"),
}


@pytest.fixture
def never_loaded(monkeypatch):
    """Reading the target fails the test: the checks must come first."""

    def load_target(*args, **kwargs):
        raise AssertionError("the target was read before the options were checked")

    monkeypatch.setattr(facerig.method.load, "load_target", load_target)


@pytest.mark.parametrize("case", sorted(BAD))
def test_rig_refuses_a_bad_option_before_reading_the_target(tmp_path, capsys, never_loaded, case):
    args, message = BAD[case]
    target = tmp_path / "head.obj"
    target.write_text(TRI)
    out = tmp_path / "head.glb"
    assert main(["rig", str(target), "--reference", "human", "--out", str(out), *args]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and message in err[0], err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["head.obj"]


def test_batch_refuses_a_shape_its_reference_lacks_before_rigging(tmp_path, capsys, never_loaded):
    src = tmp_path / "src"
    src.mkdir()
    (src / "head.obj").write_text(TRI)
    (src / "toon.obj").write_text(TRI)
    manifest = src / "heads.json"
    manifest.write_text(json.dumps(["head.obj", {"path": "toon.obj", "shapes": "eyeBlinkLeft,smirk"}]))
    dst = tmp_path / "dst"
    assert main(["batch", str(manifest), "--reference", "human", "--out", str(dst)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "unknown shapes ['smirk']" in err[0], err
    assert not dst.exists()
