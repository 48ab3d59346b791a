import json
import os
import re
import subprocess
import sys
import tempfile
import textwrap
from pathlib import Path

import numpy as np
import pytest
import trimesh

import facerig
from devkit.procedural import procedural_head
from facerig.cli.common import join_axis_values
from facerig.io.schemas import schema_errors


def run(*args, site=None):
    """``python -m facerig *args``; ``site``: a folder of extra modules and dist-infos (plugins)."""
    # the installed facerig, as a user runs it; a plugin's folder goes on the path when given
    env = {**os.environ, "PYTHONPATH": str(site)} if site else None
    return subprocess.run(
        [sys.executable, "-m", "facerig", *map(str, args)],
        capture_output=True,
        text=True,
        cwd=tempfile.gettempdir(),
        env=env,
    )


@pytest.fixture(scope="module")
def target_obj(tmp_path_factory):
    mesh, _ = procedural_head(3, "human", subdivisions=4)
    p = tmp_path_factory.mktemp("t") / "face.obj"
    trimesh.Trimesh(mesh.vertices, mesh.triangles, process=False).export(p)
    return p


def test_rig_writes_a_report_that_matches_the_schema(tmp_path, ref_dir, target_obj):
    rep = tmp_path / "out" / "report.json"
    r = run("rig", target_obj, "--reference", ref_dir, "--report", rep, "--resolution", 192)
    assert r.returncode == 0, r.stderr
    data = json.loads(rep.read_text())
    assert schema_errors(data, "rig-report") == []
    assert data["reference"]["name"] == "proc"
    assert data["target"]["path"] == str(target_obj)
    assert len(data["feature_points"]) == 20


@pytest.mark.parametrize(
    "flags,expected",
    [
        ((), {"refine": True, "framing": "face", "fp_transfer": "rbf3d"}),
        (("--no-refine",), {"refine": False, "framing": "face", "fp_transfer": "rbf3d"}),
        (("--method", "paper"), {"refine": False, "framing": "bbox", "fp_transfer": "rbf2d"}),
        (("--method", "paper", "--refine", "--framing", "face"), {"refine": True, "framing": "face"}),
    ],
)
def test_method_and_refine_flags_reach_the_report(tmp_path, ref_dir, target_obj, flags, expected):
    rep = tmp_path / "report.json"
    r = run("rig", target_obj, "--reference", ref_dir, "--report", rep, "--resolution", 128, "--shapes", "none", *flags)
    assert r.returncode == 0, r.stderr
    data = json.loads(rep.read_text())
    assert {k: data["options"][k] for k in expected} == expected
    assert ("refine" in data["timings"]) is expected["refine"]


@pytest.mark.parametrize(
    "make,problem",
    [
        (lambda d: d / "nope.obj", "file not found"),
        (lambda d: (d / "bad.obj").write_bytes(b"v 1 2\nf 1 2 9\n") and d / "bad.obj", "cannot read"),
        (lambda d: (d / "empty.obj").write_text("# no faces\nv 0 0 0\n") and d / "empty.obj", "empty"),
    ],
)
def test_bad_target_exits_2_with_one_line_and_writes_nothing(tmp_path, ref_dir, make, problem):
    target = make(tmp_path)
    rep = tmp_path / "report.json"
    r = run("rig", target, "--reference", ref_dir, "--report", rep)
    assert r.returncode == 2, (r.returncode, r.stderr)
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and str(target) in lines[0] and problem in lines[0]
    assert not rep.exists()
    assert sorted(p.name for p in tmp_path.iterdir() if p.name.startswith(".")) == []


def test_missing_reference_exits_2(tmp_path, target_obj):
    rep = tmp_path / "report.json"
    r = run("rig", target_obj, "--reference", tmp_path / "no-such-ref", "--report", rep)
    assert r.returncode == 2
    assert len(r.stderr.strip().splitlines()) == 1 and "reference not found" in r.stderr
    assert not rep.exists()


def test_broken_reference_manifest_exits_2(tmp_path, target_obj):
    d = tmp_path / "broken"
    d.mkdir()
    (d / "reference.json").write_text('{"name": "x"}')
    r = run("rig", target_obj, "--reference", d, "--report", tmp_path / "r.json")
    assert r.returncode == 2 and "reference.json" in r.stderr and "bad reference manifest" in r.stderr


def test_pin_file(tmp_path, ref_dir, target_obj):
    pin = tmp_path / "pin.json"
    pin.write_text(json.dumps({"feature_points": {"chin": [0.0, -7.9, 8.0]}}))
    rep = tmp_path / "r.json"
    r = run("rig", target_obj, "--reference", ref_dir, "--report", rep, "--pin", pin, "--resolution", 160)
    assert r.returncode == 0, r.stderr
    assert json.loads(rep.read_text())["feature_points"]["chin"] == [0.0, -7.9, 8.0]
    bad = tmp_path / "bad.json"
    bad.write_text("[1, 2]")
    r = run("rig", target_obj, "--reference", ref_dir, "--report", rep, "--pin", bad)
    assert r.returncode == 2 and str(bad) in r.stderr


def test_animation_tracks_go_into_the_outputs(tmp_path, ref_dir, target_obj):
    import numpy as np
    import pygltflib

    from facerig.references.package import read_reference_package
    from facerig.skinning.animation import save_animation
    from facerig.skinning.skeleton import JointAnimation

    ref = read_reference_package(ref_dir)
    chin = ref.joint_names.index("chin")
    rest = ref.joint_positions[chin] - ref.joint_positions[0]
    times = np.array([0.0, 0.5, 1.0])
    tracks = rest[None, None, :] + np.array([[[0, 0, 0]], [[0, -0.8, 0.2]], [[0, 0, 0]]])
    anim = tmp_path / "anim.json"
    save_animation(JointAnimation(("chin",), times, tracks), anim)
    glb, usd = tmp_path / "face.glb", tmp_path / "face.usda"
    r = run(
        "rig", target_obj, "--reference", ref_dir, "--out", glb, "--out", usd, "--animation", anim, "--resolution", 160
    )
    assert r.returncode == 0, r.stderr
    doc = pygltflib.GLTF2().load(str(glb))
    assert len(doc.animations) == 1
    assert "SkelAnimation" in usd.read_text()
    # an animation of a joint the rig does not have is bad input, and nothing is written
    bad = tmp_path / "bad.json"
    save_animation(JointAnimation(("ear",), times, tracks), bad)
    out = tmp_path / "never.glb"
    r = run("rig", target_obj, "--reference", ref_dir, "--out", out, "--animation", bad)
    assert r.returncode == 2 and "ear" in r.stderr and not out.exists()


@pytest.mark.parametrize("kind", ["human", "cartoon"])
def test_auto_reference_picks_the_right_kind_and_reports_every_candidate(tmp_path, target_obj, kind):
    if kind == "human":
        target = target_obj
    else:
        mesh, _ = procedural_head(3, "cartoon", subdivisions=4)
        target = tmp_path / "toon.obj"
        trimesh.Trimesh(mesh.vertices, mesh.triangles, process=False).export(target)
    rep = tmp_path / "r.json"
    # --reference defaults to auto; the small cartoon at 160 px is not registered (its eyes and
    # brows below its eyeballs, confidence 0.0007) and refused: kept here, since the choice of
    # reference is what is tested
    r = run("rig", target, "--report", rep, "--resolution", 160, "--min-confidence", 0)
    assert r.returncode == 0, r.stderr
    data = json.loads(rep.read_text())
    names = {c["name"] for c in data["reference_candidates"]}
    assert {"human", "cartoon"} <= names
    assert (data["reference"]["name"], data["reference"]["kind"]) == (kind, kind)
    best = max(data["reference_candidates"], key=lambda c: c["similarity"])
    assert best["name"] == kind
    assert schema_errors(data, "rig-report") == []
    # the pose search runs while the reference is chosen (each candidate's pose, then the
    # chosen one's again in the rig when its key differs): its seconds are in the report too.
    # Wall-clock seconds of two stages on a shared machine: compared with a factor of two to
    # spare (7.16 against 7.19 s failed a strict comparison under a load of 9)
    t = data["timings"]
    assert {"load", "choose_reference", "repair", "pose", "register"} <= set(t)
    assert t["choose_reference"] > 0.5 * t["pose"]
    assert t["total"] == pytest.approx(sum(v for k, v in t.items() if k != "total"))
    said = float(r.stdout.strip().splitlines()[-1].rsplit(",", 1)[1].removesuffix(" s"))
    assert said >= t["total"] - 0.01  # printed to the hundredth


@pytest.mark.slow
def test_demo_writes_every_format_and_a_preview(tmp_path):
    out = tmp_path / "demo"
    # a sequence this short finds too few landmarks on the surface: the rig warns
    r = run("demo", "--out", out, "--resolution", 256, "--sequence", "gaussian:0.05,laplacian_gaussian:0.1")
    assert r.returncode == 0, r.stderr
    assert "facerig: warning: only" in r.stderr and "registration is weak" in r.stderr
    assert "warning" not in r.stdout and "wrote" in r.stdout  # the summary on stdout, warnings on stderr
    names = sorted(p.name for p in out.iterdir())
    assert {"face.glb", "face.usda", "face.usdc", "preview.png", "report.json", "review.html"} <= set(names)
    shown = " ".join(run("demo", "--help").stdout.split())
    for name in names:  # the help names every file the demo wrote: the rig files by their format
        assert (name.split(".")[1].upper() if name.startswith("face.") else name) in shown, (name, shown)
    data = json.loads((out / "report.json").read_text())
    assert data["reference"]["name"] == "human" and schema_errors(data, "rig-report") == []
    assert data["target"]["path"].startswith("built-in sample face") and data["target"]["meters_per_unit"] == 1.0
    # a real rig (sparse authored weights, so sets of four with unused slots) validates too
    for name in ("face.glb", "face.usdc"):
        v = run("validate", "--strict", out / name)  # strict: the Khronos validator must have run
        assert v.returncode == 0 and v.stdout.startswith(f"{out / name}: valid ("), v.stdout + v.stderr
        assert "NOT checked" not in v.stdout


def test_a_closed_pipe_is_not_an_internal_error(tmp_path):
    # `facerig references list | head -1`: the reader leaves early
    import subprocess
    import sys

    p = subprocess.Popen(
        [sys.executable, "-m", "facerig", "references", "list"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        cwd=Path(__file__).resolve().parents[1],
    )
    p.stdout.close()
    err = p.stderr.read().decode()
    assert p.wait() in (0, 141) and "internal error" not in err, err


# -- options and messages -----------------------------------------------------------------------
@pytest.mark.parametrize(
    "argv,joined",
    [
        (["--facing", "-z", "--up", "-Y"], ["--facing=-z", "--up=-Y"]),
        (["rig", "a.obj", "--facing", "+x"], ["rig", "a.obj", "--facing=+x"]),
        (["--facing=-z", "--up", "+y"], ["--facing=-z", "--up=+y"]),
        (["--facing", "--up", "-y"], ["--facing", "--up=-y"]),  # argparse then says --facing lacks its value
        (["--facing", "-zz", "--out", "-x"], ["--facing", "-zz", "--out", "-x"]),
        (["--facing"], ["--facing"]),
        (["a.obj", "--", "--facing", "-z"], ["a.obj", "--", "--facing", "-z"]),
    ],
)
def test_join_axis_values(argv, joined):
    assert join_axis_values(argv) == joined


def test_a_negative_axis_may_follow_as_its_own_word(tmp_path, ref_dir, target_obj):
    # the head turned half a turn about x: it looks along -z, its top is at -y
    turn = np.diag([1.0, -1.0, -1.0])
    upright = trimesh.load(target_obj, process=False)
    turned = tmp_path / "turned.obj"
    trimesh.Trimesh(upright.vertices @ turn, upright.faces, process=False).export(turned)
    rig = ("--reference", ref_dir, "--resolution", 160)
    r = run("rig", target_obj, *rig, "--report", tmp_path / "upright.json")
    assert r.returncode == 0, r.stderr
    r = run("rig", turned, *rig, "--facing", "-z", "--up", "-y", "--report", tmp_path / "turned.json")
    assert r.returncode == 0, r.stderr
    upright, turned = (json.loads((tmp_path / f"{n}.json").read_text()) for n in ("upright", "turned"))
    assert (turned["target"]["facing"], turned["target"]["up"]) == ("-z", "-y")
    assert (turned["options"]["facing"], turned["options"]["up"]) == ("-z", "-y")
    # read the right way round, the turned head is rigged as the upright one, turned
    for name, p in upright["feature_points"].items():
        np.testing.assert_allclose(turned["feature_points"][name], np.array(p) @ turn, atol=1e-6)


def test_nothing_to_write_exits_2_with_one_line(target_obj):
    r = run("rig", target_obj)
    assert r.returncode == 2 and r.stdout == ""
    assert r.stderr.strip().splitlines() == [
        "facerig: error: nothing to write: give --report FILE, --out FILE and/or --review PAGE.html"
    ]


def test_a_preview_that_is_not_png_exits_2_before_anything_is_written(tmp_path, ref_dir, target_obj):
    preview, out = tmp_path / "preview.jpg", tmp_path / "face.glb"
    r = run("rig", target_obj, "--reference", ref_dir, "--out", out, "--preview", preview)
    assert r.returncode == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and str(preview) in lines[0] and "PNG" in lines[0]
    assert list(tmp_path.iterdir()) == []


def test_quiet_prints_nothing_and_verbose_says_what_is_done(tmp_path, ref_dir, target_obj):
    rig = ("rig", target_obj, "--reference", ref_dir, "--resolution", 160)
    rep = tmp_path / "q.json"
    r = run("-q", *rig, "--report", rep)  # a global option before the command ...
    assert r.returncode == 0 and (r.stdout, r.stderr) == ("", "") and rep.is_file()
    rep = tmp_path / "v.json"
    r = run(*rig, "--report", rep, "-v")  # ... or after it
    assert r.returncode == 0, r.stderr
    assert r.stdout.startswith(f"rigged {target_obj}:")
    info = [line for line in r.stderr.splitlines() if line.startswith("facerig: info: ")]
    assert f"facerig: info: wrote {rep}" in info and any(line.startswith("facerig: info: steps: ") for line in info)
    assert run("-q", "-v", "--version").returncode == 2  # one or the other


@pytest.fixture()
def failing_exporters(tmp_path):
    """A third-party plugin (an entry point in group ``facerig``) whose ``.boom`` exporter fails
    with a bug and whose ``.stop`` exporter is interrupted."""
    site = tmp_path / "site"
    site.mkdir()
    (site / "failing_exporters.py").write_text(
        textwrap.dedent("""
        from facerig.hookspecs import hookimpl

        class Failing:
            def __init__(self, suffix, error):
                self.name, self.suffixes, self.error = f"failing{suffix}", (suffix,), error

            def write(self, result, path, **options):
                raise self.error

        @hookimpl
        def facerig_exporters():
            return [Failing(".boom", RuntimeError("the exporter has a bug")), Failing(".stop", KeyboardInterrupt())]
    """)
    )
    dist = site / "failing_exporters-1.0.dist-info"
    dist.mkdir()
    (dist / "METADATA").write_text("Metadata-Version: 2.1\nName: failing-exporters\nVersion: 1.0\n")
    (dist / "entry_points.txt").write_text("[facerig]\nfailing = failing_exporters\n")
    return site


def test_a_failing_plugin_is_one_line_naming_it_and_debug_shows_the_traceback(
    tmp_path, ref_dir, target_obj, failing_exporters
):
    glb, boom = tmp_path / "face.glb", tmp_path / "x.boom"
    rig = ("rig", target_obj, "--reference", ref_dir, "--resolution", 160, "--out", glb, "--out", boom)
    r = run(*rig, site=failing_exporters)
    assert r.returncode == 2 and r.stdout == ""
    line = f"facerig: error: {boom}: exporter 'failing.boom' of plugin 'failing' of failing-exporters failed: "
    line += "RuntimeError: the exporter has a bug"
    assert [line for line in r.stderr.splitlines() if not line.startswith("facerig: warning: ")] == [line]
    assert not glb.exists()  # what the run wrote before the failure is removed
    r = run("--debug", *rig, site=failing_exporters)
    assert r.returncode == 2
    assert "Traceback (most recent call last):" in r.stderr and 'failing_exporters.py", line' in r.stderr
    assert r.stderr.strip().splitlines()[-1] == line


def test_an_interrupt_exits_130(tmp_path, ref_dir, target_obj, failing_exporters):
    r = run(
        "rig",
        target_obj,
        "--reference",
        ref_dir,
        "--resolution",
        160,
        "--out",
        tmp_path / "x.stop",
        site=failing_exporters,
    )
    assert r.returncode == 130 and "Traceback" not in r.stderr


def test_debug_shows_the_traceback_of_bad_input_too(tmp_path):
    r = run("rig", tmp_path / "nope.obj", "--report", tmp_path / "r.json", "--debug")
    assert r.returncode == 2 and "Traceback" in r.stderr and "facerig.errors.InputError" in r.stderr
    assert r.stderr.strip().splitlines()[-1] == f"facerig: error: {tmp_path / 'nope.obj'}: file not found"


def test_help_lists_every_command_on_one_line():
    r = run("--help")
    assert r.returncode == 0
    for command in ("rig", "demo", "references", "validate"):
        assert re.search(rf"^    {command} +\S", r.stdout, re.MULTILINE), r.stdout
    assert "--debug" in r.stdout and "-q, --quiet" in r.stdout and "-v, --verbose" in r.stdout


@pytest.mark.parametrize(
    "command,shown",
    [
        (
            "rig",
            [
                "--report FILE",
                "--out FILE",
                "--pin FILE",
                "--preview FILE",
                "--resolution N",
                "(default: 512)",
                "--facing AXIS",
                "--max-influences N",
                "(default: 8)",
                "(default: auto)",
                "(default: closest)",
                "--facing -z",
            ],
        ),
        ("demo", ["--out DIR", "(default: facerig-demo)", "(default: human)", "--resolution N"]),
        ("references", ["list", "author", "add"]),
        ("references list", ["--json"]),
        ("references author", ["MESH", "--feature-points FILE", "--out DIR", "(default: biharmonic)", "(default: +z)"]),
        ("references add", ["RIG", "--joint-map FILE", "--feature-points FILE", "--out DIR", "(default: +y)"]),
        ("validate", ["FILE", "--json"]),
    ],
)
def test_help_of_every_command_shows_metavars_and_defaults(command, shown):
    r = run(*command.split(), "--help")
    assert r.returncode == 0, r.stderr
    text = " ".join(r.stdout.split())  # help lines wrap anywhere
    missing = [s for s in shown if s not in text]
    assert not missing, r.stdout
    # no upper-cased destination as a metavar, no "(default: None)"
    assert not re.search(r"--report REPORT|--out OUT|--pin PIN|MAX_INFLUENCES|WEIGHT_METHOD|default: None", text)


def test_the_library_logs_and_never_prints():
    import ast

    root = Path(facerig.__file__).resolve().parent
    printing = [
        f"{path.relative_to(root)}:{node.lineno}"
        for path in root.rglob("*.py")
        if "cli" not in path.relative_to(root).parts
        for node in ast.walk(ast.parse(path.read_text()))
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id == "print"
    ]
    assert printing == []
    # without a handler of the application's, the library's records go nowhere (NullHandler)
    code = "import logging, facerig; logging.getLogger('facerig.method').warning('unseen')"
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode == 0 and r.stderr == ""


def test_an_up_axis_no_format_declares_leaves_the_file_coordinates_as_they_are(tmp_path):
    """glTF is +Y up and USD Y- or Z-up: a head whose up is +x in its file is written in the
    file's own coordinates (a Y-up file, as an OBJ/PLY is read), not refused, not turned."""
    from pxr import Usd, UsdGeom

    mesh, _ = procedural_head(3, "human", subdivisions=4)
    target = tmp_path / "head.ply"
    trimesh.Trimesh(mesh.vertices, mesh.triangles, process=False).export(target)
    glb, usd = tmp_path / "rig.glb", tmp_path / "rig.usda"
    args = ["--facing", "+z", "--up", "+x", "--resolution", 160, "--min-confidence", 0, "-q"]
    proc = run("rig", target, "--reference", "human", "--out", glb, "--out", usd, *args)
    assert proc.returncode == 0, proc.stderr
    scale = float(np.ptp(mesh.vertices[:, 1])) / float(np.ptp(trimesh.load(glb, force="mesh").vertices[:, 1]))
    assert np.allclose(trimesh.load(glb, force="mesh").vertices * scale, mesh.vertices, atol=1e-4 * mesh.diagonal)
    stage = Usd.Stage.Open(str(usd))
    assert UsdGeom.GetStageUpAxis(stage) == UsdGeom.Tokens.y


@pytest.mark.parametrize(
    "args,says",
    [
        (("rig", "face.obj", "--out", "a.glb", "--resolution", "0"), "--resolution: must be at least 1, not 0"),
        (("rig", "face.obj", "--out", "a.glb", "--min-confidence", "2"), "argument --min-confidence: must be from 0"),
        (("rig", "face.obj", "--method", "fast"), "argument --method: invalid choice: 'fast'"),
        (("rig", "face.obj", "--bogus"), "unrecognized arguments: --bogus"),
        (("batch", "src"), "the following arguments are required: --out"),
    ],
)
def test_a_bad_option_is_one_line_like_every_other_bad_input(tmp_path, args, says):
    """argparse's own error printed the usage first: a dozen lines for ``facerig rig``."""
    r = run(*args)
    assert r.returncode == 2 and r.stdout == ""
    assert r.stderr.count("\n") == 1 and says in r.stderr and "--help` lists the options" in r.stderr, r.stderr
