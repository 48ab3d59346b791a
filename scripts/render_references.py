"""Render reference packages as pictures: shaded frontal and profile views, feature points,
and the skin weights of chosen joints, so that a person can look at what a reference is.

    python scripts/render_references.py references/human references/cartoon --out out/renders

Orthographic views, one ray per pixel through trimesh (Embree), Lambert shading.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from pipeline.reference import load_reference  # noqa: E402

VIEWS = {"front": (np.array([0.0, 0, 1]), np.array([1.0, 0, 0])), "side": (np.array([1.0, 0, 0]), np.array([0.0, 0, -1]))}


def render(mesh, colors=None, view="front", size=480, points=None):
    """(size, size, 3) uint8 image of ``mesh`` seen from ``view``; ``colors`` per vertex (V, 3)."""
    fwd, right = VIEWS[view]
    up = np.array([0.0, 1.0, 0.0])
    v = mesh.vertices
    used = v[np.unique(mesh.triangles)]
    u, w = used @ right, used @ up
    lo = np.array([u.min(), w.min()])
    hi = np.array([u.max(), w.max()])
    span = (hi - lo).max() * 1.08
    c = (hi + lo) / 2
    ii, jj = np.meshgrid(np.arange(size), np.arange(size), indexing="ij")
    pu = c[0] + (jj + 0.5 - size / 2) / size * span
    pw = c[1] - (ii + 0.5 - size / 2) / size * span
    depth0 = (used @ fwd).max() + 1.0
    origins = pu.reshape(-1, 1) * right + pw.reshape(-1, 1) * up + depth0 * fwd
    dirs = np.tile(-fwd, (len(origins), 1))
    tri, ray, loc = mesh.intersector.intersects_id(origins, dirs, multiple_hits=False, return_locations=True)
    img = np.full((size * size, 3), 255.0)
    n = mesh.triangle_normals[tri]
    shade = np.abs(n @ fwd) * 0.75 + 0.25
    if colors is None:
        base = np.full((len(tri), 3), 205.0)
    else:
        t = mesh.triangles[tri]
        a, b, cc = (mesh.vertices[t[:, k]] for k in range(3))
        # barycentric interpolation of vertex colours at the hit point
        v0, v1, v2 = b - a, cc - a, loc - a
        d00, d01, d11 = (v0 * v0).sum(1), (v0 * v1).sum(1), (v1 * v1).sum(1)
        d20, d21 = (v2 * v0).sum(1), (v2 * v1).sum(1)
        den = np.where(np.abs(d00 * d11 - d01 ** 2) > 0, d00 * d11 - d01 ** 2, 1)
        bv = (d11 * d20 - d01 * d21) / den
        bw = (d00 * d21 - d01 * d20) / den
        bary = np.stack([1 - bv - bw, bv, bw], 1)
        base = np.einsum("rk,rkc->rc", bary, colors[t])
    img[ray] = base * shade[:, None]
    im = Image.fromarray(img.reshape(size, size, 3).clip(0, 255).astype(np.uint8))
    if points is not None:
        dr = ImageDraw.Draw(im)
        for p in points:
            x = (p @ right - c[0]) / span * size + size / 2
            y = -(p @ up - c[1]) / span * size + size / 2
            dr.ellipse([x - 3, y - 3, x + 3, y + 3], fill=(220, 20, 20), outline=(0, 0, 0))
    return im


def weight_colors(w):
    """Weights in [0, 1] as a white-to-blue-to-red ramp."""
    w = np.clip(w, 0, 1)[:, None]
    lowc, midc, highc = np.array([235.0, 235, 235]), np.array([60.0, 110, 230]), np.array([230.0, 40, 30])
    return np.where(w < 0.5, lowc + (midc - lowc) * (w * 2), midc + (highc - midc) * (w * 2 - 1))


def sheet(ref, joints, size=360):
    tiles = [render(ref.mesh, view="front", size=size, points=list(ref.feature_points.values())),
             render(ref.mesh, view="side", size=size, points=list(ref.feature_points.values()))]
    dense = ref.dense_weights
    for j in joints:
        if j in ref.joint_names:
            tiles.append(render(ref.mesh, colors=weight_colors(dense[:, ref.joint_names.index(j)]), size=size))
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
        ref = load_reference(r)
        p = out / f"{ref.name}.png"
        sheet(ref, a.joints.split(",")).save(p)
        print(p)


if __name__ == "__main__":
    main()
