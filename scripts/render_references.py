"""Render reference packages as pictures: shaded frontal and profile views, feature points,
and the skin weights of chosen joints, so that a person can look at what a reference is.

    python scripts/render_references.py references/human references/cartoon --out out/renders

The pictures are drawn by :mod:`facerig.outputs.preview` (orthographic, Embree, Lambert shading).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from PIL import Image, ImageDraw

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from facerig.outputs.preview import joint_colors, render_view  # noqa: E402
from facerig.references.package import read_reference_package  # noqa: E402


def sheet(ref, joints, size=360):
    kw = dict(size=size, facing=ref.facing, up=ref.up, background=(1.0, 1.0, 1.0))
    tiles = [
        render_view(ref.mesh, points=ref.feature_points, **kw),
        render_view(ref.mesh, points=ref.feature_points, view="side", **kw),
    ]
    dense = ref.dense_weights
    for j in joints:
        if j in ref.joint_names:
            tiles.append(render_view(ref.mesh, vertex_colors=joint_colors(dense[:, ref.joint_names.index(j)]), **kw))
    cols = 4
    rows = (len(tiles) + cols - 1) // cols
    out = Image.new("RGB", (cols * size, rows * size), "white")
    dr = ImageDraw.Draw(out)
    labels = ["front", "side"] + [j for j in joints if j in ref.joint_names]
    for k, (t, lab) in enumerate(zip(tiles, labels)):
        out.paste(t, ((k % cols) * size, (k // cols) * size))
        dr.text(((k % cols) * size + 6, (k // cols) * size + 6), lab, fill=(0, 0, 0))
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("references", nargs="+")
    ap.add_argument("--out", default="out/renders")
    ap.add_argument("--joints", default="lip_upper,lip_lower,eyelid_upper_l,chin,mouth_corner_l,brow_inner_l,root")
    a = ap.parse_args(argv)
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    for r in a.references:
        ref = read_reference_package(r)
        p = out / f"{ref.name}.png"
        sheet(ref, a.joints.split(",")).save(p)
        print(p)


if __name__ == "__main__":
    main()
