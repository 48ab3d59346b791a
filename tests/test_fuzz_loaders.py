"""Fuzzing every loader with hypothesis: random bytes, and random mutations of valid files of
every format (bytes flipped, cut, inserted, removed, repeated). Nothing but facerig's own
error type may come out, and no read may hang (each example has a deadline)."""

import json
import os
import warnings
from pathlib import Path

import numpy as np
import pytest
import trimesh
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from devkit.procedural import procedural_head
from facerig.errors import FacerigError
from facerig.io.files import MESH_SUFFIXES
from facerig.method.load import load_target

FUZZ = settings(
    max_examples=int(os.environ.get("FACERIG_FUZZ_EXAMPLES", "40")),
    deadline=5000,  # milliseconds: a read that takes longer is a hang
    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
    derandomize=True,  # the same examples every run: a failure is reproducible
    database=None,  # nothing written into the checkout
)


def attempt(path: Path) -> None:
    """Read ``path`` as ``facerig rig`` does; only a FacerigError may escape."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a warning would be a second line on the user's terminal
        try:
            load_target(path, max_triangles=200_000)
        except FacerigError:
            pass


#: The seeds of the mutations (filled once; a module global, so that hypothesis does not print
#: them with every example).
SEED_BYTES: dict[str, bytes] = {}


@pytest.fixture(scope="module")
def seeds(tmp_path_factory) -> None:
    """A small valid file of every format (bytes), each one that facerig reads."""
    if SEED_BYTES:
        return
    d = tmp_path_factory.mktemp("seeds")
    mesh, _ = procedural_head(0, "human", subdivisions=1)
    t = trimesh.Trimesh(mesh.vertices, mesh.triangles, process=False)
    out = {}
    for name, kind, kw in (
        (".ply", "ply", {"encoding": "binary"}),
        (".ply-ascii", "ply", {"encoding": "ascii"}),
        (".stl", "stl", {}),
        (".stl-ascii", "stl_ascii", {}),
        (".off", "off", {}),
        (".glb", "glb", {}),
    ):
        data = t.export(file_type=kind, **kw)
        out[name] = data.encode() if isinstance(data, str) else data
    uv = (mesh.vertices[:, :2] - mesh.vertices[:, :2].min(0)) / np.ptp(mesh.vertices[:, :2], axis=0)
    lines = ["mtllib m.mtl", "o head"] + [f"v {x:.4f} {y:.4f} {z:.4f}" for x, y, z in mesh.vertices]
    lines += [f"vt {u:.4f} {v:.4f}" for u, v in uv] + ["usemtl skin"]
    lines += [f"f {a}/{a} {b}/{b} {c}/{c}" for a, b, c in mesh.triangles + 1]
    out[".obj"] = ("\n".join(lines) + "\n").encode()
    (d / "m.mtl").write_text("newmtl skin\nKd 0.8 0.7 0.6\n")
    from pxr import Usd, UsdGeom, Vt

    for suffix in (".usda", ".usdc"):
        stage = Usd.Stage.CreateNew(str(d / f"s{suffix}"))
        m = UsdGeom.Mesh.Define(stage, "/Head")
        m.CreatePointsAttr(Vt.Vec3fArray.FromNumpy(mesh.vertices.astype(np.float32)))
        m.CreateFaceVertexCountsAttr([3] * mesh.n_triangles)
        m.CreateFaceVertexIndicesAttr(Vt.IntArray.FromNumpy(mesh.triangles.astype(np.int32).ravel()))
        stage.GetRootLayer().Save()
        out[suffix] = (d / f"s{suffix}").read_bytes()
    import base64

    from facerig.io.gltf import parse_glb

    text, blob = parse_glb(out[".glb"], d / "x.glb")
    doc = json.loads(text)
    doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(blob).decode()
    out[".gltf"] = json.dumps(doc).encode()
    for name, data in out.items():  # every seed is valid
        path = d / f"seed{name.split('-')[0]}"
        path.write_bytes(data)
        load_target(path, max_triangles=None)
    SEED_BYTES.update(out)


@pytest.fixture(scope="module")
def work(tmp_path_factory) -> Path:
    d = tmp_path_factory.mktemp("fuzz")
    (d / "m.mtl").write_text("newmtl skin\nKd 0.8 0.7 0.6\nmap_Kd skin.png\n")
    return d


@pytest.mark.parametrize("suffix", MESH_SUFFIXES)
@FUZZ
@given(data=st.binary(max_size=2048))
def test_random_bytes(work, suffix, data):
    path = work / f"random{suffix}"
    path.write_bytes(data)
    attempt(path)


def mutate(data: bytes, ops) -> bytes:
    out = bytearray(data)
    for kind, at, size, payload in ops:
        if not out:
            break
        i = at % len(out)
        if kind == "flip":
            for k in range(size % 8 + 1):
                out[(i + 97 * k) % len(out)] ^= 1 << (payload[0] % 8 if payload else k % 8)
        elif kind == "cut":
            del out[i:]
        elif kind == "insert":
            out[i:i] = payload
        elif kind == "delete":
            del out[i : i + size]
        elif kind == "repeat":
            out[i:i] = out[i : i + size]
    return bytes(out)


OPS = st.lists(
    st.tuples(
        st.sampled_from(["flip", "cut", "insert", "delete", "repeat"]),
        st.integers(0, 10**6),
        st.integers(1, 64),
        st.binary(min_size=1, max_size=16),
    ),
    min_size=1,
    max_size=4,
)
SEEDS = [".obj", ".ply", ".ply-ascii", ".stl", ".stl-ascii", ".off", ".glb", ".gltf", ".usda", ".usdc"]


@pytest.mark.parametrize("kind", SEEDS)
@FUZZ
@given(ops=OPS)
def test_mutations_of_valid_files(work, seeds, kind, ops):
    path = work / f"mutated{kind.split('-')[0]}"
    path.write_bytes(mutate(SEED_BYTES[kind], ops))
    attempt(path)
