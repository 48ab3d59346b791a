"""Is it a face at all? The registration's own signals on a face corpus and a non-face corpus.

Every mesh is rigged with the face check off (``RigOptions(require_face=False)``) and its
:class:`facerig.method.facecheck.FaceSignals` are recorded (framing, landmarks on the surface, their 2D
spread, feature-point agreement, registration residual), with the dense step's projection
distance and whether the rig failed outright. The table says, per mesh, whether
:func:`facerig.method.facecheck.check_face` with :data:`facerig.method.facecheck.FACE_THRESHOLDS` passes it: every face
should pass, every non-face be refused.

Face corpus: the demo's sample face; procedural heads (human and cartoon, whole head and
face crop); MakeHuman heads and their cartoons (the anny wheel, ``bash .ci/anny.sh``); ICT
identities (``../shared/data/ict-facekit``); the real heads of ``../shared/data/faces``.
The whole-body characters there are reported apart: finding the head on a whole body is
another step (``--facing``/framing of a head); the table shows what the check says of them.

Non-face corpus: spheres, ellipsoids, a cube and boxes, a plane and a wavy sheet, cylinders,
cones, capsules, tori, a teapot-like body (a squashed sphere with a spout, a handle and a
lid), random blobs, a single triangle, a tetrahedron.

    python benchmarks/face_detection.py [--resolution 512] [--reference human] [--seed-offset 0]
                                        [--json benchmarks/results/face_detection-human-512.json]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np
import trimesh

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks.common import write_result  # noqa: E402
from devkit.datasets import ict_face, ict_model, ict_model_path, shared_dir  # noqa: E402
from devkit.procedural import procedural_head  # noqa: E402
from facerig import load_reference  # noqa: E402
from facerig.errors import InputError  # noqa: E402
from facerig.mesh import FaceMesh  # noqa: E402
from facerig.method.facecheck import check_face  # noqa: E402
from facerig.rig import rig_face  # noqa: E402


def _mesh(t: trimesh.Trimesh, name: str) -> FaceMesh:
    return FaceMesh(np.asarray(t.vertices), np.asarray(t.faces), source=name)


def faces(seed: int) -> list[tuple[str, str, FaceMesh]]:
    from facerig.io.resources import data_dir
    from facerig.method.load import load_mesh

    out = [("face", "sample face", load_mesh(data_dir("samples") / "face.ply"))]
    for kind in ("human", "cartoon"):
        for k in range(4):  # seed 3 is the cartoon head the command-line tests rig
            for crop in ("head", "face"):
                m, _ = procedural_head(seed + k, kind, subdivisions=4, crop=crop)
                out.append(("face", f"procedural {kind} {crop} {seed + k}", m))
    try:
        from devkit.makehuman import AnnyWheel, default_wheel_path, synthetic_head

        wheel_path = default_wheel_path()
        if wheel_path is not None:
            wheel = AnnyWheel(wheel_path)
            for kind in ("human", "cartoon"):
                for k in range(3):
                    out.append(("face", f"makehuman {kind} {seed + k}", synthetic_head(wheel, seed + k, kind)[0]))
    except ImportError:
        pass
    path = ict_model_path(__file__)
    if path.is_file():
        model = ict_model(path)
        rng = np.random.default_rng(seed)
        for k in range(4):
            crop = ("face", "narrow", "whole", "face")[k]
            out.append(("face", f"ICT identity {k} ({crop})", ict_face(model, rng.standard_normal(100), crop=crop)[0]))
    from facerig.method.load import load_mesh as load

    folder = shared_dir(__file__) / "data" / "faces"
    for name in ("igea.ply", "ogre_head.obj", "homer_head.obj"):
        if (folder / name).is_file():
            out.append(("face", name, load(folder / name)))
    for name in ("ogre_body.obj", "homer_body.obj", "beast_body.obj"):
        if (folder / name).is_file():
            out.append(("body", name, load(folder / name)))
    return out


def teapot(rng) -> trimesh.Trimesh:
    body = trimesh.creation.icosphere(4)
    body.apply_scale([1.0, 0.75, 1.0])
    spout = trimesh.creation.cylinder(0.15, 1.0, sections=24)
    spout.apply_transform(trimesh.transformations.rotation_matrix(np.pi / 3, [0, 0, 1]))
    spout.apply_translation([1.1, 0.3, 0])
    handle = trimesh.creation.torus(0.45, 0.08)
    handle.apply_transform(trimesh.transformations.rotation_matrix(np.pi / 2, [1, 0, 0]))
    handle.apply_translation([-1.0, 0.1, 0])
    lid = trimesh.creation.cone(0.4, 0.3)
    lid.apply_transform(trimesh.transformations.rotation_matrix(-np.pi / 2, [1, 0, 0]))
    lid.apply_translation([0, 0.72, 0])
    return trimesh.util.concatenate([body, spout, handle, lid])


def blob(rng) -> trimesh.Trimesh:
    s = trimesh.creation.icosphere(4)
    d = np.asarray(s.vertices)
    bumps = rng.normal(size=(6, 3))
    bumps /= np.linalg.norm(bumps, axis=1, keepdims=True)
    r = 1.0 + sum(rng.uniform(0.1, 0.4) * np.exp(-((d @ b - 1) ** 2) / rng.uniform(0.05, 0.3)) for b in bumps)
    return trimesh.Trimesh(d * r[:, None], s.faces, process=False)


def non_faces(seed: int) -> list[tuple[str, str, FaceMesh]]:
    rng = np.random.default_rng(seed)
    c = trimesh.creation
    plane = c.box(extents=[2, 2, 1e-9])
    grid = np.linspace(-1, 1, 41)
    gx, gy = np.meshgrid(grid, grid)
    wavy_v = np.column_stack([gx.ravel(), gy.ravel(), 0.1 * np.sin(3 * gx.ravel()) * np.cos(2 * gy.ravel())])
    idx = np.arange(41 * 41).reshape(41, 41)
    quads = np.column_stack([idx[:-1, :-1].ravel(), idx[:-1, 1:].ravel(), idx[1:, 1:].ravel(), idx[1:, :-1].ravel()])
    grid_faces = np.concatenate([quads[:, [0, 1, 2]], quads[:, [0, 2, 3]]])
    shapes = {
        "sphere": c.icosphere(4),
        "ellipsoid": c.icosphere(4).apply_scale([0.8, 1.1, 0.9]),
        "cube": c.box(),
        "box": c.box(extents=[1.0, 1.6, 0.7]),
        "plane": trimesh.Trimesh(np.column_stack([gx.ravel(), gy.ravel(), np.zeros(gx.size)]), grid_faces),
        "thin box": plane,
        "wavy sheet": trimesh.Trimesh(wavy_v, grid_faces),
        "cylinder": c.cylinder(0.5, 1.5, sections=48),
        "cylinder (facing)": c.cylinder(0.5, 1.5, sections=48).apply_transform(
            trimesh.transformations.rotation_matrix(np.pi / 2, [1, 0, 0])
        ),
        "cone": c.cone(0.6, 1.2, sections=48),
        "cone (facing)": c.cone(0.6, 1.2, sections=48),
        "capsule": c.capsule(1.0, 0.4),
        "torus": c.torus(1.0, 0.3),
        "torus (facing)": c.torus(1.0, 0.3).apply_transform(
            trimesh.transformations.rotation_matrix(np.pi / 2, [1, 0, 0])
        ),
        "teapot-like": teapot(rng),
        "tetrahedron": trimesh.Trimesh(
            [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]
        ),
        "single triangle": trimesh.Trimesh([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 2]]),
    }
    shapes["cone (facing)"].apply_transform(trimesh.transformations.rotation_matrix(-np.pi / 2, [1, 0, 0]))
    for k in range(6):
        shapes[f"random blob {seed + k}"] = blob(rng)
    return [("non-face", name, _mesh(t, name)) for name, t in shapes.items()]


def measure(kind: str, name: str, mesh: FaceMesh, reference, resolution: int) -> dict:
    row = {"kind": kind, "mesh": name, "triangles": int(mesh.n_triangles)}
    t0 = time.perf_counter()
    try:
        r = rig_face(mesh, reference, resolution=resolution, require_face=False, shapes="none")
    except Exception as exc:  # what a rig without the check does on it
        row.update(
            failed=f"{exc.__class__.__name__}: {' '.join(str(exc).split())[:120]}", seconds=time.perf_counter() - t0
        )
        try:  # the check itself runs before the step that failed: ask it
            rig_face(mesh, reference, resolution=resolution, shapes="none")
        except InputError as err:
            row["refused"] = err.problem
        except Exception:
            row["refused"] = None
        return row
    row["seconds"] = time.perf_counter() - t0
    row.update(r.quality.face.as_dict())
    row["projection_median"] = r.quality.projection_median
    row["projection_p95"] = r.quality.projection_p95
    try:
        check_face(r.quality.face)
        row["refused"] = None
    except InputError as err:
        row["refused"] = err.problem
    return row


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--resolution", type=int, default=512)
    ap.add_argument("--reference", default="human", help="a reference name or folder, or 'procedural'")
    ap.add_argument("--seed-offset", type=int, default=0)
    ap.add_argument("--json", default=None, help="default benchmarks/results/face_detection-REFERENCE-RESOLUTION.json")
    a = ap.parse_args(argv)
    if a.reference == "procedural":  # the small procedural reference the command-line tests use
        from devkit.procedural import procedural_reference

        reference = procedural_reference(None, "human", subdivisions=4, name="procedural")
    else:
        reference = load_reference(a.reference)
    rows = [measure(*c, reference, a.resolution) for c in faces(a.seed_offset) + non_faces(a.seed_offset)]
    print(f"reference {a.reference}, resolution {a.resolution}, seed offset {a.seed_offset}")
    head = f"{'kind':9} {'mesh':34} {'framing':7} {'lm':>4} {'spread':>7} {'agree':>6} {'conc':>6} {'resid':>7} {'proj50':>7}  verdict"
    print(head)
    print("-" * len(head))
    wrong = 0
    for r in rows:
        refused = r.get("refused") is not None or "failed" in r and r.get("refused") is None
        ok = {"face": not refused, "non-face": refused, "body": True}[r["kind"]]
        wrong += not ok
        verdict = ("refused: " + (r.get("refused") or r.get("failed", ""))) if refused else "passes"
        if "failed" in r and "framing" not in r:
            print(
                f"{r['kind']:9} {r['mesh']:34} {'-':7} {'-':>4} {'-':>7} {'-':>6} {'-':>6} {'-':>7} {'-':>7}  {'' if ok else 'WRONG '}{verdict[:90]}"
            )
            continue
        print(
            f"{r['kind']:9} {r['mesh']:34} {r['framing']:7} {r['landmarks_on_surface']:4d} {r['spread']:7.3f} "
            f"{r['agreement']:6.2f} {r['concave_area']:6.3f} {r['residual']:7.3f} {r['projection_median']:7.4f}  {'' if ok else 'WRONG '}{verdict[:90]}"
        )
    print(f"{wrong} wrong verdicts of {sum(r['kind'] != 'body' for r in rows)} (bodies not counted)")
    out = a.json or f"benchmarks/results/face_detection-{Path(a.reference).name}-{a.resolution}.json"
    options = {"resolution": a.resolution, "reference": a.reference, "seed_offset": a.seed_offset}
    doc = {"benchmark": "face-detection", **options, "rows": rows, "wrong": wrong}
    print(f"wrote {write_result(out, doc, options)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
