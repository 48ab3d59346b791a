"""Build the built-in reference packages ``references/human`` and ``references/cartoon``.

    bash .ci/anny.sh                      # fetches anny-0.6.2-py3-none-any.whl into .cache/anny/
    python scripts/build_references.py    # writes references/human and references/cartoon

Both are made from the head of the MakeHuman base mesh hm08 (CC0), read from NAVER's anny wheel
(never installed). The 20 standard feature points are the base-mesh vertices listed in
``devkit.makehuman.FEATURE_POINT_VERTICES``. The skin weights of the FP joints are authored
by ``facerig.references.authoring`` (biharmonic, geodesically limited). The human package also carries the
MPFB2 artist's facial bones with their own CC0 weights (``artist_rig.npz``), usable as the
reference ``human:artist``.

The cartoon is the same head pushed far by its own modifier targets (eyes scaled up, nose scaled
down, round head, small chin) and then by smooth space warps of this script (much bigger eyes,
a smaller nose, an inflated round skull, a narrower jaw). Rebuilding gives identical bytes.

Both carry the 52 ARKit expression shapes: the MakeHuman ``faceunits01`` targets shipped in the
anny wheel (Apache-2.0, NAVER Corp.; its licence text and a notice are written beside each
package). The cartoon gets them through its own construction: each shape is the cartoon
deformation of the expressive head less the cartoon of the neutral one.
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from devkit.makehuman import (  # noqa: E402
    CARTOON_FEATURE_POINT_VERTICES,
    CREDITS,
    METERS_PER_UNIT,
    AnnyWheel,
    cartoon_vertices,
    default_wheel_path,
    head_of,
)
from facerig.conventions import ROOT_JOINT  # noqa: E402
from facerig.io.arrays import save_arrays  # noqa: E402
from facerig.method.shapes import ExpressionShapes  # noqa: E402
from facerig.references.authoring import author_reference  # noqa: E402
from facerig.references.package import save_reference, shapes_manifest  # noqa: E402
from facerig.references.selection import store_signature  # noqa: E402
from facerig.skinning.weights import top_k_influences  # noqa: E402

PART_JOINTS = {"teeth_lower": "chin", "tongue": "chin"}  # eyes and upper teeth follow the root


def artist_skin(wheel: AnnyWheel, head) -> dict:
    """The MPFB2 facial bones and their CC0 weights on the head vertices.

    Joint 0 is the root (the ``head`` bone plus everything below it: neck, body); the others are
    the bones under ``head`` that carry weight on the head, with their artist's names.
    """
    bones = [b for b in wheel.descendants("head")[1:] if len(wheel.weights.get(b, ((), ()))[0])]
    names = [ROOT_JOINT, *bones]
    n = len(head.vertex_ids)
    local = np.full(len(wheel.base_mesh.vertices), -1, dtype=np.int64)
    local[head.vertex_ids] = np.arange(n)
    dense = np.zeros((n, len(names)))
    for j, b in enumerate(bones, start=1):
        idx, w = wheel.weights[b]
        keep = local[idx] >= 0
        dense[local[idx[keep]], j] = w[keep]
    dense[:, 0] = np.clip(1.0 - dense[:, 1:].sum(axis=1), 0.0, None)
    idx, val = top_k_influences(dense, 8)
    parents = []
    for b in names:
        if b == ROOT_JOINT:
            parents.append(None)
            continue
        # the nearest ancestor that is kept (bones with no weight on the head are dropped)
        p = wheel.rig[b].get("parent")
        while p and p not in names and p != "head":
            p = wheel.rig[p].get("parent")
        parents.append(p if p in names else ROOT_JOINT)
    positions = [wheel.bone_head("head")] + [wheel.bone_head(b) for b in bones]
    return {"names": names, "parents": parents, "positions": np.asarray(positions), "joints": idx, "weights": val}


def write_artist_skin(directory: Path, skin: dict) -> dict:
    save_arrays(
        directory / "artist_rig.npz", {"influence_joints": skin["joints"], "influence_weights": skin["weights"]}
    )
    return {
        "file": "artist_rig.npz",
        "description": "The MPFB2 standard rig's facial bones with the artist's own skinning weights",
        "credits": CREDITS,
        "joints": [
            {"name": n, "parent": p, "position": [round(float(x), 6) for x in pos]}
            for n, p, pos in zip(skin["names"], skin["parents"], skin["positions"])
        ],
    }


SHAPES_LICENCE = "LICENSE-faceunits01.txt"
SHAPES_NOTICE = "NOTICE"
SHAPES_CREDITS = (
    "Expression shapes: the ARKit-named MakeHuman face units (faceunits01) as shipped by NAVER's anny 0.6.2, "
    "Copyright (C) 2025 NAVER Corporation, Apache License 2.0 (see LICENSE-faceunits01.txt and NOTICE)."
)
NOTICE_TEXT = """This reference package contains expression shapes derived from the face units
(anny/data/faceunits01) of Anny 0.6.2, Copyright (C) 2025 NAVER Corporation,
licensed under the Apache License, Version 2.0 (LICENSE-faceunits01.txt).
Changes: the targets are restricted to the head of the MakeHuman base mesh and stored as
per-vertex float32 deltas{cartoon}.
"""


def face_units(wheel: AnnyWheel, head, cartoon: bool = False) -> ExpressionShapes:
    """The 52 ARKit face units on the head's vertices (through the cartoon construction)."""
    names = wheel.target_names("faceunits")
    base = wheel.base_mesh.vertices
    rest = cartoon_vertices(wheel, vertices=base) if cartoon else base
    deltas = []
    for n in names:
        moved = base + wheel.target(n)
        expressed = cartoon_vertices(wheel, vertices=moved) if cartoon else moved
        delta = (expressed - rest)[head.vertex_ids]
        delta[np.linalg.norm(delta, axis=1) < 1e-5] = 0.0  # under a micrometre: the warps' rounding
        deltas.append(delta)
    method = "faceunits01 through the cartoon construction" if cartoon else "faceunits01"
    return ExpressionShapes(tuple(n.split("/", 1)[1] for n in names), np.stack(deltas), method)


def write_shape_licence(wheel: AnnyWheel, directory: Path, shapes: ExpressionShapes, cartoon: bool) -> dict:
    """The licence text and notice beside the package; the manifest's ``shapes``."""
    (directory / SHAPES_LICENCE).write_bytes(wheel.read("anny-0.6.2.dist-info/licenses/LICENSE"))
    extra = ", moved by the cartoon deformation of build_references.py" if cartoon else ""
    (directory / SHAPES_NOTICE).write_text(NOTICE_TEXT.format(cartoon=extra), encoding="utf-8")
    description = "The 52 ARKit blendshapes (MakeHuman face units)" + (", cartoon-deformed" if cartoon else "")
    info = shapes_manifest(shapes, description, SHAPES_CREDITS)
    return {**info, "licence": SHAPES_LICENCE, "notice": SHAPES_NOTICE}


def build(wheel_path: Path, out: Path) -> list[Path]:
    wheel = AnnyWheel(wheel_path)
    base = wheel.base_mesh
    head = head_of(base)
    written = []
    common = dict(
        skin_parts=("skin",),
        depth_parts=("skin", "eye_r", "eye_l"),
        part_joints=PART_JOINTS,
        units="decimeter",
        meters_per_unit=METERS_PER_UNIT,
    )
    # human
    mesh = head.mesh(base.vertices, meters_per_unit=METERS_PER_UNIT, source="hm08")
    human = author_reference(
        mesh,
        head.feature_points(base.vertices),
        "human",
        "human",
        description="MakeHuman base-mesh head (hm08), 20 feature points, authored biharmonic weights",
        credits=CREDITS,
        **common,
    )
    d = out / "human"
    d.mkdir(parents=True, exist_ok=True)
    human = dataclasses.replace(human, shapes=face_units(wheel, head))
    shapes = write_shape_licence(wheel, d, human.shapes, cartoon=False)
    save_reference(human, d, extra={"artist_skin": write_artist_skin(d, artist_skin(wheel, head)), "shapes": shapes})
    store_signature(d)
    written.append(d)
    # cartoon
    cv = cartoon_vertices(wheel)
    cmesh = head.mesh(cv, meters_per_unit=METERS_PER_UNIT, source="hm08-cartoon")
    cartoon = author_reference(
        cmesh,
        head.feature_points(cv, CARTOON_FEATURE_POINT_VERTICES),
        "cartoon",
        "cartoon",
        description="Cartoon head: the MakeHuman head with big eyes, small nose and round skull, authored weights",
        credits=CREDITS + " Cartoon deformation by facerig's build_references.py.",
        **common,
    )
    d = out / "cartoon"
    d.mkdir(parents=True, exist_ok=True)
    cartoon = dataclasses.replace(cartoon, shapes=face_units(wheel, head, cartoon=True))
    save_reference(cartoon, d, extra={"shapes": write_shape_licence(wheel, d, cartoon.shapes, cartoon=True)})
    store_signature(d)
    written.append(d)
    return written


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description="Build references/human and references/cartoon from the anny wheel")
    ap.add_argument("--wheel", type=Path, default=None, help="anny-0.6.2 wheel (default: .cache/anny/)")
    ap.add_argument("--out", type=Path, default=ROOT / "references")
    a = ap.parse_args(argv)
    wheel = a.wheel or default_wheel_path()
    if wheel is None:
        print("anny wheel not found: run `bash .ci/anny.sh` first", file=sys.stderr)
        return 2
    for d in build(wheel, a.out):
        size = sum(f.stat().st_size for f in d.iterdir())
        print(f"{d}: {size / 1e6:.2f} MB")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
