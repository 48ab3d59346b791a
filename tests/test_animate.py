"""``facerig animate``: captures read as the apps write them, retargeted, written as glTF and
UsdSkel animation that three.js, Blender and UsdSkel play back as facerig evaluates it."""

from __future__ import annotations

import json
import subprocess

import numpy as np
import pytest

from devkit.captures import performance, timecode, write_live_link_csv
from devkit.rigs import SHAPES, make_rig, shaped_rig
from facerig.capture import read_capture
from facerig.capture.retarget import retarget
from facerig.cli.main import main
from facerig.outputs.export import export_rig
from facerig.outputs.readback import read_rig
from facerig.skinning.skeleton import linear_blend_skinning, skinning_matrices


@pytest.fixture(scope="module")
def rig_files(tmp_path_factory):
    d = tmp_path_factory.mktemp("rigs")
    rig = shaped_rig()
    return rig, export_rig(rig, d / "face.glb")[0], export_rig(rig, d / "face.usda")[0]


@pytest.fixture(scope="module")
def take(tmp_path_factory):
    times, curves = performance(duration=1.5, fps=30.0)
    curves["headRoll"] = 0.05 * np.sin(times)
    path = write_live_link_csv(tmp_path_factory.mktemp("take") / "take.csv", times, curves, fps=30.0)
    return times, curves, path


def test_live_link_csv_reads_timecodes_names_and_frame_rate(take):
    times, curves, path = take
    cap = read_capture(path)
    assert cap.format == "live-link-csv" and cap.fps == 30.0 and cap.n_frames == len(times)
    np.testing.assert_allclose(cap.times, times, atol=1e-9)
    assert len(cap.curves) == 61 and "eyeBlinkLeft" in cap.curves and "headYaw" in cap.curves
    np.testing.assert_allclose(cap.curves["jawOpen"], curves["jawOpen"], atol=1e-6)
    assert timecode(1.5, 60.0, start=0) == "00:00:01:30.000"


def test_frame_rate_from_timecodes_or_given(tmp_path):
    times = np.arange(10) / 60.0  # under a second: the timecodes cannot tell 60 from 100
    path = write_live_link_csv(tmp_path / "short.csv", times, {"jawOpen": times})
    with pytest.raises(Exception, match="give --fps"):
        read_capture(path)
    assert read_capture(path, fps=60.0).times[-1] == pytest.approx(9 / 60.0)
    rows = [line.split(",") for line in path.read_text().splitlines()]
    rows[4][rows[0].index("JawOpen")] = "nan"  # the NaN is told, not the frame rate
    path.write_text("\n".join(",".join(r) for r in rows) + "\n")
    with pytest.raises(Exception, match="row 5: jawOpen"):
        read_capture(path)
    path = write_live_link_csv(tmp_path / "long.csv", np.arange(80) / 50.0, {"jawOpen": np.zeros(80)}, fps=50.0)
    assert read_capture(path).fps == 50.0


def test_arkit_json_and_window(tmp_path):
    doc = {
        "format_version": 1,
        "fps": 10,
        "frames": list(range(11)),
        "curves": {"JawOpen": [i / 10 for i in range(11)]},
    }
    path = tmp_path / "take.json"
    path.write_text(json.dumps(doc))
    cap = read_capture(path).window(0.3, 0.7)
    np.testing.assert_allclose(cap.times, [0.0, 0.1, 0.2, 0.3, 0.4], atol=1e-12)
    np.testing.assert_allclose(cap.curves["jawOpen"], [0.3, 0.4, 0.5, 0.6, 0.7])


@pytest.mark.parametrize(
    "start, end, said",
    [
        (3, None, "after --start 3 "),
        (None, -1, "before --end -1 "),
        (0.42, 0.48, "between --start 0.42 and --end 0.48 "),
    ],
)
def test_an_empty_window_names_only_the_bounds_given(tmp_path, start, end, said):
    from facerig.errors import InputError

    path = tmp_path / "take.json"
    path.write_text(
        json.dumps({"format_version": 1, "fps": 10, "frames": [0, 5, 10], "curves": {"jawOpen": [0, 1, 0]}})
    )
    with pytest.raises(InputError) as caught:
        read_capture(path).window(start, end)
    assert str(caught.value) == f"{path}: no sample {said}(the capture runs 0 to 1.000 s)"


def _bad_csv(text):
    def write(path):
        path.write_text(text)

    return write


GOOD_HEADER = "Timecode,BlendShapeCount,JawOpen,EyeBlinkLeft\n"
BAD = {
    "empty": ("take.csv", "", "empty"),
    "header only": ("take.csv", GOOD_HEADER, "no frames"),
    "columns": ("take.csv", GOOD_HEADER + "00:00:00:00.000,2,0.1\n", "row 2 has 3 columns"),
    "nan": ("take.csv", GOOD_HEADER + "00:00:00:00.000,2,0.1,0\n00:00:00:01.000,2,nan,0\n", "row 3: jawOpen"),
    "duplicate": (
        "take.csv",
        GOOD_HEADER + "00:00:00:01.000,2,0,0\n00:00:00:01.000,2,0,0\n",
        "duplicate time 00:00:00:01.000",
    ),
    "backwards": ("take.csv", GOOD_HEADER + "00:00:00:02.000,2,0,0\n00:00:00:01.000,2,0,0\n", "backwards"),
    "timecode": ("take.csv", GOOD_HEADER + "0:1,2,0,0\n", "HH:MM:SS:FF"),
    "nothing matches": (
        "take.json",
        json.dumps({"format_version": 1, "times": [0, 1], "curves": {"smirk": [0, 1]}}),
        "nothing in the capture drives",
    ),
    "schema": ("take.json", json.dumps({"format_version": 1, "times": [0, 1]}), "arkit-capture.schema.json"),
    "lengths": (
        "take.json",
        json.dumps({"format_version": 1, "times": [0, 1], "curves": {"jawOpen": [0]}}),
        "1 values for 2 times",
    ),
    "points": ("fp.csv", "time,nose_tip.x,nose_tip.y\n0,0,0\n", "lack an x, y or z"),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_captures_exit_2_with_one_line_and_write_nothing(rig_files, tmp_path, capsys, case):
    _, glb, _ = rig_files
    name, text, message = BAD[case]
    capture = tmp_path / name
    capture.write_text(text)
    out = tmp_path / "anim.glb"
    out.write_bytes(b"keep me")
    assert main(["animate", str(glb), str(capture), "--out", str(out), "--fps", "30"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and message in err[0] and str(capture) in err[0], err
    assert out.read_bytes() == b"keep me" and sorted(p.name for p in tmp_path.iterdir()) == sorted([name, "anim.glb"])


def test_unknown_names_are_reported_not_fatal(rig_files, tmp_path, capsys):
    _, glb, _ = rig_files
    path = tmp_path / "take.json"
    doc = {"format_version": 1, "times": [0, 0.5], "curves": {"jawOpen": [0, 1], "smirk": [0, 1], "cheekPuff": [0, 1]}}
    path.write_text(json.dumps(doc))
    assert main(["animate", str(glb), str(path), "--out", str(tmp_path / "a.glb")]) == 0
    report = json.loads((tmp_path / "a.report.json").read_text())
    assert report["drove"] == {"jawOpen": "shape jawOpen"}
    assert report["no_target"] == ["cheekPuff", "smirk"] and report["unknown"] == ["smirk"]
    said = capsys.readouterr()
    assert "smirk" in said.err
    # the summary tells a curve this rig has no target for from a name facerig does not know
    assert "1 shape and 0 joints driven" in said.out
    assert "1 with no target on this rig: cheekPuff\n" in said.out
    assert "1 not a curve facerig knows (no ARKit name, rotation or feature point): smirk" in said.out


def own_evaluation(rig, drive, frame: int) -> np.ndarray:
    """facerig's own deformation of the rig at a capture frame: shapes, then skinning."""
    w = np.zeros(len(rig.shapes)) if drive.shapes is None else drive.shapes.weights[frame]
    local = drive.joints.pose(rig, frame)
    idx, weights = rig.influences(None)
    return linear_blend_skinning(
        rig.mesh.vertices + rig.shapes.evaluate(w), idx, weights, skinning_matrices(local, rig)
    )


def test_three_js_plays_the_clip_with_the_capture_values(rig_files, take, tmp_path):
    from devkit.clients import REPO, node_modules
    from facerig.outputs.validate import run_gltf_validator

    nm = node_modules()
    rig, glb, _ = rig_files
    times, curves, path = take
    out = tmp_path / "anim.glb"
    assert main(["animate", str(glb), str(path), "--out", str(out), "-q"]) == 0
    (report,) = run_gltf_validator([out])
    assert report["issues"]["numErrors"] == 0 and report["issues"]["numWarnings"] == 0, report["issues"]["messages"]
    at = [0.0, 0.3, 0.35, 0.8, 1.0 + 1 / 60, 1.5]  # samples and between them
    (tmp_path / "times.json").write_text(json.dumps({"times": at, "vertices": True}))
    script = REPO / "tools" / "js" / "three_animate.mjs"
    proc = subprocess.run(
        ["node", str(script), str(nm), str(out), str(tmp_path / "times.json")], capture_output=True, text=True
    )
    assert proc.returncode == 0, proc.stderr
    played = json.loads(proc.stdout)
    assert played["clip"]["duration"] == pytest.approx(1.5)
    back = read_rig(glb)
    drive = retarget(read_capture(path), back)
    for f in played["frames"]:
        for name in SHAPES:
            want = np.interp(f["time"], times, curves[name])
            assert f["influences"][name] == pytest.approx(want, abs=1e-6), (f["time"], name)
    # at a sample, the skinned and morphed vertices are facerig's own (glTF frame: metres, +Y)
    k = int(np.argmin(np.abs(times - 0.8)))
    want = own_evaluation(back, drive, k) * 0.01
    got = np.array(played["frames"][3]["vertices"])
    assert np.abs(got - want).max() < 1e-5 * np.linalg.norm(np.ptp(want, axis=0))


def test_blender_imports_shape_keys_and_actions(rig_files, take, tmp_path):
    from devkit.clients import REPO, bpy_python

    py = bpy_python()
    _, glb, _ = rig_files
    times, curves, path = take
    out = tmp_path / "anim.glb"
    assert main(["animate", str(glb), str(path), "--out", str(out), "-q"]) == 0
    at = [float(times[k]) for k in (0, 10, 24, 40)]
    (tmp_path / "spec.json").write_text(json.dumps({"times": at}))
    script = REPO / "tools" / "blender_animation.py"
    proc = subprocess.run(
        [py, str(script), str(out), str(tmp_path / "spec.json"), str(tmp_path / "b.json")],
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0, proc.stderr[-2000:] + proc.stdout[-2000:]
    d = json.loads((tmp_path / "b.json").read_text())
    assert d["shape_keys"] == list(SHAPES) and d["actions"]["shape_keys"] and d["actions"]["armature"]
    for f, k in zip(d["frames"], (0, 10, 24, 40)):
        for name in SHAPES:
            assert f["values"][name] == pytest.approx(curves[name][k], abs=1e-4), (f["time"], name)


@pytest.mark.parametrize("inbetween", [False, True])
def test_usdskel_bakes_what_facerig_evaluates(tmp_path, take, inbetween):
    from pxr import Usd, UsdGeom, UsdSkel

    from facerig.outputs.validate import validate_file

    rig = shaped_rig(inbetween)
    usd = export_rig(rig, tmp_path / "face.usda")[0]
    times, curves, path = take
    out = tmp_path / "anim.usda"
    assert main(["animate", str(usd), str(path), "--out", str(out), "-q"]) == 0
    rep = validate_file(out)
    assert rep.ok, rep.summary()
    back = read_rig(usd)
    assert back.shapes.inbetweens == rig.shapes.inbetweens
    drive = retarget(read_capture(path), back)
    stage = Usd.Stage.Open(str(out))
    assert UsdSkel.BakeSkinning(stage.Traverse())
    points = UsdGeom.Mesh(stage.GetPrimAtPath("/Face/Mesh")).GetPointsAttr()
    for k in (12, 20, 24, 33):  # blink, jaw opening (below and above the inbetween), head turn
        got = np.asarray(points.Get(float(times[k] * 24.0)), dtype=np.float64)
        want = own_evaluation(back, drive, k)
        diagonal = np.linalg.norm(np.ptp(want, axis=0))
        assert np.abs(got - want).max() < 1e-5 * diagonal, k
        assert np.abs(want - rig.mesh.vertices).max() > 1e-3 * diagonal  # it did move


def test_feature_point_tracks_are_scaled_and_rotated_to_the_rig(tmp_path):
    from scipy.spatial.transform import Rotation

    rig = make_rig()
    fps = {n: rig.joint_positions[rig.joint_names.index(n)] for n in rig.feature_points}
    s, r = 0.037, Rotation.from_euler("xyz", [10, 70, -5], degrees=True).as_matrix()  # another frame and unit
    t = np.arange(5) / 25.0
    smile = np.outer(np.sin(np.pi * t / t[-1]), [0.4, 0.3, 0.1])  # in the rig's units
    head = Rotation.from_euler("y", np.linspace(0, 20, 5)[:, None], degrees=True).as_matrix()  # turns in the capture
    points = {}
    for n, p in fps.items():
        local = p + (smile if n == "mouth_corner_l" else 0.0)
        points[n] = np.einsum("fij,fj->fi", head, s * np.broadcast_to(local, (5, 3)) @ r.T) + [3.0, -1.0, 2.0]
    doc = {"format_version": 1, "times": t.tolist(), "points": {n: p.tolist() for n, p in points.items()}}
    (tmp_path / "fp.json").write_text(json.dumps(doc))
    drive = retarget(read_capture(tmp_path / "fp.json"), rig)
    names = drive.joints.joint_names
    assert "root" in names and drive.drove["mouth_corner_l"] == "joint mouth_corner_l translation"
    rest = fps["mouth_corner_l"] - rig.joint_positions[0]
    np.testing.assert_allclose(drive.joints.translations[:, names.index("mouth_corner_l")] - rest, smile, atol=1e-6)
    np.testing.assert_allclose(
        drive.joints.translations[:, names.index("nose_tip")],
        np.broadcast_to(fps["nose_tip"] - rig.joint_positions[0], (5, 3)),
        atol=1e-6,
    )
    turn = Rotation.from_quat(drive.joints.rotations[:, names.index("root")]).as_matrix()
    np.testing.assert_allclose(turn, r.T @ head @ r, atol=1e-6)  # the capture's turn, in the rig's frame
    # the same tracks as CSV, positions columns
    header = ["time"] + [f"{n}.{a}" for n in points for a in "xyz"]
    rows = [[f"{t[f]:.6f}"] + [f"{x:.9f}" for n in points for x in points[n][f]] for f in range(5)]
    (tmp_path / "fp.csv").write_text("\n".join(",".join(r) for r in [header, *rows]) + "\n")
    csv_drive = retarget(read_capture(tmp_path / "fp.csv"), rig)
    np.testing.assert_allclose(csv_drive.joints.translations, drive.joints.translations, atol=1e-5)


def test_eye_rotations_turn_eye_joints_and_a_head_joint_takes_the_head(tmp_path):
    from types import SimpleNamespace

    from facerig.capture.retarget import face_frame, rotation_matrices

    base = make_rig()
    fps = {n: base.joint_positions[base.joint_names.index(n)] for n in base.feature_points}
    names = (*base.joint_names, "head", "eye.L", "eye.R")
    eye_l = (fps["eye_inner_l"] + fps["eye_outer_l"]) / 2 - [0, 0, 1.0]
    eye_r = (fps["eye_inner_r"] + fps["eye_outer_r"]) / 2 - [0, 0, 1.0]
    positions = np.vstack([base.joint_positions, [0.0, 0.0, -5.0], eye_l, eye_r])
    rig = SimpleNamespace(
        joint_names=names, joint_parents=(*base.joint_parents, 0, 21, 21), joint_positions=positions, shapes=None
    )
    t = np.arange(4) / 30.0
    curves = {"leftEyeYaw": 0.2 * t, "leftEyePitch": -t, "headRoll": t, "rightEyeRoll": 0 * t}
    doc = {"format_version": 1, "times": t.tolist(), "curves": {k: v.tolist() for k, v in curves.items()}}
    (tmp_path / "eyes.json").write_text(json.dumps(doc))
    drive = retarget(read_capture(tmp_path / "eyes.json"), rig)
    assert drive.drove == {
        "leftEyeYaw": "joint eye.L rotation",
        "leftEyePitch": "joint eye.L rotation",
        "rightEyeRoll": "joint eye.R rotation",
        "headRoll": "joint head rotation",
    }
    from scipy.spatial.transform import Rotation

    frame = face_frame(fps)
    want = rotation_matrices(curves["leftEyeYaw"], curves["leftEyePitch"], 0 * t, frame)
    got = Rotation.from_quat(drive.joints.rotations[:, drive.joints.joint_names.index("eye.L")]).as_matrix()
    np.testing.assert_allclose(got, want, atol=1e-9)
    # the eye turns about itself: its translation stays its rest offset from the head
    k = drive.joints.joint_names.index("eye.L")
    np.testing.assert_allclose(drive.joints.translations[:, k], np.broadcast_to(eye_l - positions[21], (4, 3)))
