"""One USD polygon triangulation for the mesh loader and the rig importer, orientation honoured."""

import numpy as np
import pytest

from facerig.conventions import FP_NAMES
from facerig.io.usd import fan_triangles
from facerig.method.load import load_mesh
from facerig.references.rig_import import import_rig


def test_fan_of_each_polygon_in_face_order():
    counts, indices = [4, 3, 5], [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11]
    assert fan_triangles(counts, indices).tolist() == [
        [0, 1, 2],
        [0, 2, 3],
        [4, 5, 6],
        [7, 8, 9],
        [7, 9, 10],
        [7, 10, 11],
    ]
    flipped = fan_triangles(counts, indices, left_handed=True)
    assert flipped.tolist() == [[a, c, b] for a, b, c in fan_triangles(counts, indices).tolist()]
    assert fan_triangles([], []).shape == (0, 3)
    for bad_counts in ([2, 3], [4, 4]):
        with pytest.raises(ValueError, match="faceVertexCounts"):
            fan_triangles(bad_counts, list(range(7)))


def _cube_quads():
    """The corners of a cube and its six faces, wound counter-clockwise seen from outside."""
    v = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], dtype=np.float64)
    quads = []
    for axis in range(3):
        for side in (-1, 1):
            corners = np.flatnonzero(v[:, axis] == side)
            a, b = [i for i in range(3) if i != axis]
            angle = np.arctan2(v[corners, b], v[corners, a])
            quad = corners[np.argsort(angle)]
            normal = np.cross(v[quad[1]] - v[quad[0]], v[quad[2]] - v[quad[0]])
            quads.append(quad if normal @ v[quad].mean(0) > 0 else quad[::-1])
    return v, np.array(quads)


def _write_cube(path, orientation):
    """A cube of quads in a UsdSkel rig (a root and one joint per feature point, on the front
    face; every vertex follows the root), wound as ``orientation`` says."""
    from pxr import Gf, Usd, UsdGeom, UsdSkel, Vt

    v, quads = _cube_quads()
    if orientation == "leftHanded":
        quads = quads[:, ::-1]  # clockwise seen from outside: a left-handed mesh's front
    stage = Usd.Stage.CreateNew(str(path))
    root = UsdSkel.Root.Define(stage, "/Rig")
    skel = UsdSkel.Skeleton.Define(stage, "/Rig/Skel")
    skel.CreateJointsAttr(["root"] + [f"root/{n}" for n in FP_NAMES])
    grid = np.linspace(-0.8, 0.8, 5)
    fps = [(float(x), float(y), 1.0) for x in grid for y in grid[:4]]
    bind = [Gf.Matrix4d(1.0)] + [Gf.Matrix4d(1.0).SetTranslate(Gf.Vec3d(*p)) for p in fps]
    skel.CreateBindTransformsAttr(Vt.Matrix4dArray(bind))
    skel.CreateRestTransformsAttr(Vt.Matrix4dArray(bind))
    mesh = UsdGeom.Mesh.Define(stage, "/Rig/Cube")
    mesh.CreatePointsAttr(Vt.Vec3fArray.FromNumpy(v.astype(np.float32)))
    mesh.CreateFaceVertexCountsAttr([4] * len(quads))
    mesh.CreateFaceVertexIndicesAttr(Vt.IntArray.FromNumpy(quads.ravel().astype(np.int32)))
    mesh.CreateOrientationAttr(orientation)
    binding = UsdSkel.BindingAPI.Apply(mesh.GetPrim())
    binding.CreateSkeletonRel().SetTargets([skel.GetPath()])
    binding.CreateJointIndicesPrimvar(False, 1).Set(Vt.IntArray([0] * len(v)))
    binding.CreateJointWeightsPrimvar(False, 1).Set(Vt.FloatArray([1.0] * len(v)))
    UsdSkel.BindingAPI.Apply(root.GetPrim())
    stage.GetRootLayer().Save()
    return path


@pytest.mark.parametrize("orientation", ["rightHanded", "leftHanded"])
def test_loader_and_importer_triangulate_alike_and_face_outwards(tmp_path, orientation):
    path = _write_cube(tmp_path / "cube.usda", orientation)
    loaded = load_mesh(path)
    imported = import_rig(path, "cube").mesh
    np.testing.assert_array_equal(loaded.triangles, imported.triangles)
    for mesh in (loaded, imported):
        assert mesh.n_triangles == 12
        centres = mesh.vertices[mesh.triangles].mean(axis=1)
        assert (np.einsum("ij,ij->i", mesh.triangle_normals, centres) > 0).all(), "a triangle faces inwards"


_INTERRUPTED_IMPORT = """
import builtins, os, signal, sys
signal.signal(signal.SIGINT, signal.default_int_handler)  # a background job starts with it ignored
real = builtins.__import__
sent = []
def spying(name, *args, **kwargs):
    # Ctrl-C in the middle of OpenUSD's own module loading (after Tf, before the rest)
    if name.startswith("pxr") and not sent and "pxr.Tf" in sys.modules:
        sent.append(True)
        os.kill(os.getpid(), signal.SIGINT)
    return real(name, *args, **kwargs)
builtins.__import__ = spying
try:
    if sys.argv[1] == "held":
        from facerig.io.usd import load_pxr
        load_pxr()
    from pxr import Usd, UsdSkel
except KeyboardInterrupt:
    print("interrupted", sent, "pxr.UsdSkel" in sys.modules)
"""


@pytest.mark.parametrize("way", ["plain", "held"])
def test_ctrl_c_while_openusd_loads(way):
    """OpenUSD prints a page of "Error loading lib ... module" warnings when a Ctrl-C lands
    while it loads its modules; load_pxr holds the signal until they are in, then it is
    raised as usual (the first case shows the test reaches the loader)."""
    import subprocess
    import sys

    run = subprocess.run([sys.executable, "-c", _INTERRUPTED_IMPORT, way], capture_output=True, text=True, timeout=60)
    assert run.returncode == 0, run.stderr
    if way == "plain":
        assert "Error loading lib" in run.stderr
        return
    assert run.stdout.strip() == "interrupted [True] True"
    assert "Error loading" not in run.stderr and "Traceback" not in run.stderr, run.stderr
