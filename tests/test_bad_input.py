"""Every bad input a clear error: a corpus of kinds of bad input, generated here, each run
through the command line (its ``main``, as ``facerig`` runs it; a few in a subprocess too).

Each must exit 2 with one line on stderr that names the file and says what is wrong in the
user's terms (no exception class, no library text, no traceback unless ``--debug``), and
write no file. The table of kinds, exit codes and messages is printed with ``pytest -s``.
"""

import base64
import json
import os
import struct
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import trimesh

import facerig
from devkit.procedural import procedural_head
from facerig.cli.main import main

TRI = "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
#: Words of library errors that must never reach the user.
LEAKS = (
    "Traceback",
    "Error:",
    "Exception",
    "pxrInternal",
    "numpy",
    "trimesh",
    "pygltflib",
    "list index",
    "could not be read to its end",
)


def _glb(doc: dict, blob: bytes | None) -> bytes:
    text = json.dumps(doc).encode()
    text += b" " * (-len(text) % 4)
    body = struct.pack("<II", len(text), 0x4E4F534A) + text
    if blob is not None:
        blob += b"\0" * (-len(blob) % 4)
        body += struct.pack("<II", len(blob), 0x004E4942) + blob
    return struct.pack("<4sII", b"glTF", 2, 12 + len(body)) + body


def _gltf_parts():
    """A valid one-triangle document and its buffer (positions, then indices)."""
    pos = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], np.float32)
    idx = np.array([0, 1, 2], np.uint16)
    blob = pos.tobytes() + idx.tobytes()
    doc = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"},
        ],
        "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
        "buffers": [{"byteLength": len(blob)}],
    }
    return doc, blob


def _gltf_with(change):
    doc, blob = _gltf_parts()
    blob = change(doc, blob)
    return doc, blob


def glb_variant(change):
    def make(d: Path) -> Path:
        doc, blob = _gltf_with(change)
        p = d / "mesh.glb"
        p.write_bytes(_glb(doc, blob))
        return p

    return make


def gltf_variant(change, extra_files=()):
    def make(d: Path) -> Path:
        doc, blob = _gltf_with(change)
        if "uri" not in doc["buffers"][0]:  # a .gltf holds its buffer as a data: URI
            doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(blob).decode()
        for name, data in extra_files:
            (d / name).parent.mkdir(parents=True, exist_ok=True)
            (d / name).write_bytes(data)
        p = d / "asset" / "mesh.gltf"
        p.parent.mkdir(exist_ok=True)
        p.write_text(json.dumps(doc))
        return p

    return make


def text(name: str, content: str | bytes):
    def make(d: Path) -> Path:
        p = d / name
        p.write_bytes(content if isinstance(content, bytes) else content.encode())
        return p

    return make


def _sample_bytes(suffix: str) -> bytes:
    mesh, _ = procedural_head(0, "human", subdivisions=2)
    return trimesh.Trimesh(mesh.vertices, mesh.triangles, process=False).export(file_type=suffix.lstrip("."))


def truncated(suffix: str, keep: float = 0.5):
    def make(d: Path) -> Path:
        data = _sample_bytes(suffix)
        data = data if isinstance(data, bytes) else data.encode()
        p = d / f"cut{suffix}"
        p.write_bytes(data[: int(len(data) * keep)])
        return p

    return make


def truncated_glb(d: Path) -> Path:
    doc, blob = _gltf_parts()
    p = d / "cut.glb"
    p.write_bytes(_glb(doc, blob)[:-10])
    return p


def shape(name: str, mesh: trimesh.Trimesh):
    def make(d: Path) -> Path:
        p = d / f"{name}.ply"
        mesh.export(p)
        return p

    return make


def fifo(d: Path) -> Path:
    p = d / "pipe.obj"
    os.mkfifo(p)
    return p


def device(d: Path) -> Path:
    p = d / "zero.obj"
    p.symlink_to("/dev/zero")
    return p


def directory(d: Path) -> Path:
    p = d / "folder.obj"
    p.mkdir()
    return p


def usd_text(body: str, name="bad.usda"):
    return text(name, "#usda 1.0\n" + body)


def usd_mesh(counts, indices):
    points = "point3f[] points = [(0, 0, 0), (1, 0, 0), (0, 1, 0)]"
    return usd_text(
        f'def Mesh "M" {{\n {points}\n int[] faceVertexCounts = {counts}\n int[] faceVertexIndices = {indices}\n}}\n'
    )


def _set(path, value):
    def change(doc, blob):
        target = doc
        for key in path[:-1]:
            target = target[key]
        target[path[-1]] = value
        return blob

    return change


def _bin_short(doc, blob):
    return blob[:20]


def _no_bin(doc, blob):
    return None


def _data_uri_not_base64(doc, blob):
    doc["buffers"][0]["uri"] = "data:application/octet-stream;base64,@@not base64@@"
    return blob


def _index_out_of_range(doc, blob):
    return blob[:36] + np.array([0, 1, 7], np.uint16).tobytes()


def _nan_positions(doc, blob):
    return np.array([[np.nan, 0, 0], [1, 0, 0], [0, 1, 0]], np.float32).tobytes() + blob[36:]


def _points_only(doc, blob):
    doc["meshes"][0]["primitives"][0]["mode"] = 0
    return blob


def _node_cycle(doc, blob):
    doc["nodes"] = [{"mesh": 0, "children": [1]}, {"children": [0]}]
    return blob


def _image_outside(doc, blob):
    doc["images"] = [{"uri": "../../secret.png"}]
    return blob


def _draco(doc, blob):
    doc["extensionsRequired"] = ["KHR_draco_mesh_compression"]
    doc["extensionsUsed"] = ["KHR_draco_mesh_compression"]
    return blob


def _pin(content):
    return {"extra": ["--pin", content]}


def _grid(n=21):
    xs = np.linspace(-1, 1, n)
    gx, gy = np.meshgrid(xs, xs)
    v = np.column_stack([gx.ravel(), gy.ravel(), np.zeros(n * n)])
    idx = np.arange(n * n).reshape(n, n)
    q = np.column_stack([idx[:-1, :-1].ravel(), idx[:-1, 1:].ravel(), idx[1:, 1:].ravel(), idx[1:, :-1].ravel()])
    return v, np.concatenate([q[:, [0, 1, 2]], q[:, [0, 2, 3]]])


def _teapot():
    import importlib.util

    spec = importlib.util.spec_from_file_location(
        "fd", Path(__file__).resolve().parents[1] / "benchmarks" / "face_detection.py"
    )
    fd = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(fd)
    return fd.teapot(np.random.default_rng(0))


def _ascii_ply(face="3 0 1 2") -> bytes:
    return (
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
        f"element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n{face}\n"
    ).encode()


# (kind, make(tmp) -> target path, expected words in the message, extra arguments)
CORPUS = [
    ("missing file", lambda d: d / "nope.obj", "file not found", {}),
    ("zero-byte OBJ", text("empty.obj", b""), "empty (0 bytes)", {}),
    ("zero-byte GLB", text("empty.glb", b""), "empty (0 bytes)", {}),
    ("a directory", directory, "is a directory", {}),
    ("a folder given as the target", lambda d: d, "is a directory, expected a mesh file", {}),
    ("a FIFO", fifo, "is a FIFO", {}),
    ("a device", device, "is a device", {}),
    ("unknown suffix", text("head.fbx", b"Kaydara FBX Binary"), "unknown mesh format '.fbx'", {}),
    ("garbage bytes .obj", text("junk.obj", bytes(range(256)) * 4), "binary data", {}),
    ("prose named .obj", text("notes.obj", b"hello, this is not a mesh\n"), "not an OBJ file", {}),
    ("garbage bytes .ply", text("junk.ply", b"\x13\x37" * 300), "not a PLY file", {}),
    ("garbage bytes .stl", text("junk.stl", b"\x01" * 40), "not an STL file", {}),
    ("garbage bytes .off", text("junk.off", b"hello world\n1 2 3\n"), "not an OFF file", {}),
    ("garbage bytes .glb", text("junk.glb", b"\x00garbage" * 8), "not a GLB", {}),
    ("garbage bytes .gltf", text("junk.gltf", b"{{{ not json"), "glTF JSON is not valid", {}),
    ("garbage bytes .usda", usd_text('def Mesh "M" {\n  point3f[] points = [(0, 0,\n'), "syntax error at line", {}),
    ("garbage bytes .usdc", text("junk.usdc", b"PXR-USDC" + b"\x07" * 200), "cannot read the USD file", {}),
    ("truncated GLB", truncated_glb, "cut short", {}),
    ("truncated OBJ", text("cut.obj", TRI + "f 1 2"), "a face needs at least 3 vertices", {}),
    ("truncated binary PLY", truncated(".ply"), "cut short", {}),
    ("truncated ASCII PLY", lambda d: text("cut.ply", _ascii_ply()[:-12])(d), "cut short", {}),
    ("truncated STL", truncated(".stl"), "cut short", {}),
    ("truncated OFF", truncated(".off"), "cut short", {}),
    ("GLB without its BIN chunk", glb_variant(_no_bin), "no GLB binary chunk", {}),
    ("GLB with a short BIN chunk", glb_variant(_bin_short), "fewer than its byteLength", {}),
    ("data: URI not base64", gltf_variant(_data_uri_not_base64), "not valid base64", {}),
    ("accessor past its buffer view", glb_variant(_set(["accessors", 0, "count"], 30)), "runs past the end", {}),
    ("buffer view past its buffer", glb_variant(_set(["bufferViews", 1, "byteLength"], 600)), "runs past the end", {}),
    ("glTF index out of range", glb_variant(_index_out_of_range), "refers to vertex 7", {}),
    ("OBJ index out of range", text("idx.obj", TRI + "f 1 2 9\n"), "refers to vertex 9", {}),
    ("OBJ face of words", text("words.obj", TRI + "f a b c\n"), "'a' is not a face vertex", {}),
    (
        "PLY index out of range",
        lambda d: text("idx.ply", _ascii_ply(face="3 0 1 99"))(d),
        "vertex that does not exist",
        {},
    ),
    ("NaN coordinates", text("nan.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), "NaN or infinite", {}),
    ("infinite coordinates", text("inf.obj", "v inf 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), "NaN or infinite", {}),
    ("glTF NaN positions", glb_variant(_nan_positions), "NaN or infinite", {}),
    ("float32 overflow", text("huge.obj", "v 1e39 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), "too large for float32", {}),
    ("points only", text("points.obj", TRI), "empty (no faces)", {}),
    ("lines only", text("lines.obj", TRI + "l 1 2 3\n"), "empty (no faces)", {}),
    ("glTF points primitive", glb_variant(_points_only), "empty (no triangles)", {}),
    ("all vertices identical", text("dot.obj", "v 1 1 1\nv 1 1 1\nv 1 1 1\nf 1 2 3\n"), "no extent", {}),
    ("collinear vertices", text("line.obj", "v 0 0 0\nv 1 1 1\nv 2 2 2\nf 1 2 3\n"), "no area", {}),
    ("a single triangle", text("one.obj", TRI + "f 1 2 3\n"), "no face found", {}),
    (
        "over --max-triangles",
        lambda d: shape("big", trimesh.creation.icosphere(3))(d),
        "more than the limit of 100",
        {"extra": ["--max-triangles", "100"]},
    ),
    (
        "buffer URI outside the folder",
        gltf_variant(_set(["buffers", 0, "uri"], "../../x.bin"), [("x.bin", b"\0" * 64)]),
        "outside the asset's folder",
        {},
    ),
    ("absolute buffer URI", gltf_variant(_set(["buffers", 0, "uri"], "/etc/hostname")), "absolute path or URL", {}),
    (
        "URL buffer URI",
        gltf_variant(_set(["buffers", 0, "uri"], "https://example.com/x.bin")),
        "absolute path or URL",
        {},
    ),
    (
        "image URI outside the folder",
        gltf_variant(_image_outside, [("secret.png", b"\x89PNG")]),
        "outside the asset's folder",
        {},
    ),
    ("a node cycle", glb_variant(_node_cycle), "appears twice in the hierarchy", {}),
    ("glTF 1.0", glb_variant(_set(["asset", "version"], "1.0")), "only glTF 2.0", {}),
    ("Draco-compressed glTF", glb_variant(_draco), "requires KHR_draco_mesh_compression", {}),
    ("non-UTF-8 OBJ", text("latin.obj", "# café\n".encode("latin-1") + (TRI + "f 1 2 3\n").encode()), "not UTF-8", {}),
    (
        "non-UTF-8 glTF JSON",
        text("latin.gltf", b'{"asset": {"version": "2.0", "copyright": "caf\xe9"}}'),
        "not UTF-8",
        {},
    ),
    (
        "MTL outside the folder",
        text("m.obj", "mtllib ../../other/m.mtl\n" + TRI + "f 1 2 3\n"),
        "outside the asset's folder",
        {},
    ),
    (
        "USD face index out of range",
        usd_mesh([3], [0, 1, 5]),
        "refers to point 5",
        {},
    ),
    (
        "USD malformed face counts",
        usd_mesh([2], [0, 1]),
        "malformed faceVertexCounts",
        {},
    ),
    ("a sphere", shape("sphere", trimesh.creation.icosphere(4)), "no face found", {}),
    # a cube is refused by the rig's confidence (0.00): its corners lie on the silhouette's
    # outline and are no nose-tip candidates, and the view it is then framed in passes the
    # face check. Which view that is depends on the symmetry plane and the reference: with
    # the built-in human's chin on the gnathion and the round-head plane search of a cube
    # (equal spreads) it is refused by the confidence, with the chin alone by the face check
    # ("no face found"); exit 2 with one line either way
    ("a cube", shape("cube", trimesh.creation.box()), "the face could not be registered", {}),
    ("a plane", shape("plane", trimesh.Trimesh(*_grid())), "no face found", {}),
    ("a teapot-like shape", lambda d: shape("teapot", _teapot())(d), "no face found", {}),
    ("a torus", shape("torus", trimesh.creation.torus(1.0, 0.3)), "no face found", {}),
]
# bad files beside a good target: the message names them
SIDE = [
    ("pin file not JSON", "pin.json", b"{chin: [1, 2, 3]", ["--pin"], "is not valid JSON (line 1, column 2"),
    (
        "pin file of the wrong shape",
        "pin.json",
        b'{"feature_points": {"chin": [1, 2]}}',
        ["--pin"],
        "'chin' is not three",
    ),
    (
        "pin of an unknown feature point",
        "pin.json",
        b'{"feature_points": {"ear": [1, 2, 3]}}',
        ["--pin"],
        "does not have: ['ear']",
    ),
    ("pin file missing", None, None, ["--pin"], "file not found"),
    (
        "animation not matching its schema",
        "anim.json",
        b'{"format_version": 1}',
        ["--animation"],
        "does not match animation.schema.json",
    ),
    (
        "animation of unknown joints",
        "anim.json",
        json.dumps(
            {"format_version": 1, "time_unit": "s", "joints": ["ear"], "times": [0.0], "translations": [[[0, 0, 0]]]}
        ).encode(),
        ["--animation"],
        "joints the reference does not have",
    ),
    ("reference folder missing", None, None, ["--reference"], "reference"),
    ("reference manifest broken", "ref/reference.json", b'{"name": "x"}', ["--reference"], "bad reference manifest"),
]


def run_main(argv, capsys):
    code = main([str(a) for a in argv])
    out = capsys.readouterr()
    return code, out.out, out.err


def _check(code, err, target, expected, folder):
    lines = err.strip().splitlines()
    assert code == 2, (code, err)
    assert len(lines) == 1, err
    line = lines[0]
    assert line.startswith("facerig: error: "), line
    assert str(target) in line and expected in line, line
    assert not any(w in line for w in LEAKS), line


@pytest.mark.parametrize("kind,make,expected,extra", CORPUS, ids=[c[0] for c in CORPUS])
def test_bad_target(tmp_path, capsys, kind, make, expected, extra, record):
    target = make(tmp_path)
    out = tmp_path / "out"
    argv = [
        "rig",
        target,
        "--reference",
        "human",
        "--resolution",
        128,
        "--out",
        out / "face.glb",
        "--report",
        out / "r.json",
    ]
    code, stdout, err = run_main(argv + extra.get("extra", []), capsys)
    record.append((kind, code, err.strip()))
    _check(code, err, target, expected, tmp_path)
    assert not out.exists() and stdout == ""


@pytest.mark.parametrize("kind,name,content,option,expected", SIDE, ids=[s[0] for s in SIDE])
def test_bad_side_file(tmp_path, capsys, good_target, kind, name, content, option, expected, record):
    if name is None:
        side = tmp_path / "nothing-here" / "x.json"
    else:
        side = tmp_path / name
        side.parent.mkdir(parents=True, exist_ok=True)
        side.write_bytes(content)
    if option == ["--reference"] and name is not None:
        side = side.parent
    out = tmp_path / "out"
    reference = [] if option == ["--reference"] else ["--reference", "human"]
    argv = ["rig", good_target, *reference, *option, side, "--out", out / "face.glb", "--report", out / "r.json"]
    code, stdout, err = run_main(argv, capsys)
    record.append((kind, code, err.strip()))
    _check(code, err, side, expected, tmp_path)
    assert not out.exists()


@pytest.fixture(scope="module")
def good_target(tmp_path_factory):
    from facerig.io.resources import data_dir

    return data_dir("samples") / "face.ply"


@pytest.fixture(scope="module")
def record():
    rows = []
    yield rows
    if rows:
        print(f"\n{'kind':36} exit  message")
        for kind, code, message in rows:
            print(f"{kind:36} {code:4}  {message}")


def test_the_corpus_is_large():
    assert len(CORPUS) + len(SIDE) >= 40


def _subprocess(*args):
    env = {**os.environ, "PYTHONPATH": str(Path(facerig.__file__).resolve().parent.parent)}
    return subprocess.run([sys.executable, "-m", "facerig", *map(str, args)], capture_output=True, text=True, env=env)


@pytest.mark.parametrize("kind", ["garbage bytes .usda", "a cube", "data: URI not base64"])
def test_the_real_command_says_the_same_and_debug_shows_the_traceback(tmp_path, kind):
    _, make, expected, _ = next(c for c in CORPUS if c[0] == kind)
    target = make(tmp_path)
    r = _subprocess("rig", target, "--reference", "human", "--resolution", 128, "--report", tmp_path / "r.json")
    _check(r.returncode, r.stderr, target, expected, tmp_path)
    r = _subprocess(
        "rig", target, "--reference", "human", "--resolution", 128, "--report", tmp_path / "r.json", "--debug"
    )
    assert r.returncode == 2 and "Traceback" in r.stderr and expected in r.stderr.strip().splitlines()[-1]
    assert not (tmp_path / "r.json").exists()
