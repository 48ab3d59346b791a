"""Where the rigs of one face re-meshed three ways part, stage by stage.

The re-meshing invariance line of ``benchmarks/accuracy.py`` says how far each feature point
(FP) moves when the same ICT face crop is re-meshed to 4k, 12k and 30k triangles and rigged
from the ICT face reference. This script follows the stages of ``rig_face`` for a few of those
faces and says, for each, how far the three runs are apart: the pose (rotation angle), the
framing window, the depth images (on the pixels all three see), the landmark pairs (how many
come from the same reference basin, and how far their target side moves), then the FP after the
3D RBF, after its snap onto the target, after the refinement and after the final snap. The
floor is the true FP projected onto each re-meshed surface, and ``same start`` refines all
three from the warp and pairs of the 30k-triangle run: what the refinement and the snap add by
themselves. FP moves are the largest pairwise distance, % of the face's diagonal (mean over
the 20 FP / the most-moving one).

Usage::

    python benchmarks/remesh_stages.py                 # faces 0 and 1 of seed 0
    python benchmarks/remesh_stages.py --seed 5151 --faces 0,1,2,3 --json out.json

Needs the ICT Face Model (``../shared/data/ict-facekit``). Prints a table and writes a JSON
file; it asserts nothing.
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks.accuracy import INVARIANCE_TRIANGLES, _largest_move  # noqa: E402
from benchmarks.common import write_result  # noqa: E402
from devkit.datasets import ict_face, ict_model, ict_model_path, ict_reference  # noqa: E402
from devkit.remesh import remesh  # noqa: E402
from facerig.conventions import FP_NAMES  # noqa: E402

FP_STAGES = ("floor", "rbf", "rbf_snapped", "refined", "final", "same_start")


def run_stages(mesh, reference, options, descriptors) -> dict:
    """The intermediate results of ``rig_face`` on ``mesh`` (its steps, called one by one)."""
    from facerig.method.framing import target_depth
    from facerig.method.headpose import head_pose, target_head
    from facerig.method.register import register
    from facerig.method.rig_transfer import fit_warp, refine_registration, refinement_start, transfer_rig
    from facerig.method.symmetry import (
        AGREED_BELOW_LANDMARKS,
        SYMMETRY_AGREED_TOLERANCE,
        symmetric_landmarks,
        symmetric_pins,
    )
    from facerig.method.transfer import snap_to_surface
    from facerig.quality import measure_confidence
    from facerig.references.cache import mesh_digest, reference_depth

    src = reference_depth(reference, options.resolution, options.framing)
    digest = mesh_digest(mesh)
    head = target_head(mesh, options, digest)
    face = head.mesh(mesh)
    pose = head_pose(mesh, head, face, reference, options, descriptors, digest)
    tgt, _ = target_depth(face, reference, options, descriptors, orient=pose.orientation)
    o = replace(options, facing=pose.facing, up=pose.up)
    pairs, _ = register(src, tgt, descriptors, o.register_options)
    pairs, _ = symmetric_landmarks(pairs, reference, src, tgt)
    warp = fit_warp(pairs, reference, o, src, tgt)
    rig = transfer_rig(warp, pairs, face, reference, o, src, tgt)
    first = measure_confidence(src, tgt, pairs, reference, rig, pose, o)
    weak = int(pairs.on_surface.sum()) < AGREED_BELOW_LANDMARKS
    agreed = SYMMETRY_AGREED_TOLERANCE if weak else None
    pins = symmetric_pins(rig, first, pose, face, tgt, o, reference.feature_points, agreed)
    warp_options = replace(o, pin={**pins, **o.pin})
    if pins:
        warp = fit_warp(pairs, reference, warp_options, src, tgt)
        rig = transfer_rig(warp, pairs, face, reference, warp_options, src, tgt)
    fp_src = np.array([reference.feature_points[n] for n in FP_NAMES])
    start = refinement_start(warp, pairs, reference, warp_options)
    refinement = refine_registration(start, pairs, face, reference, o)
    refined = refinement.carry(reference.mesh, fp_src)
    return {
        "rotation": pose.orientation.rotation,
        "center": np.asarray(tgt.framing.center, float),
        "half_size": float(tgt.framing.half_size),
        "image": tgt,
        "pairs": pairs,
        "start": start,
        "face": face,
        "options": o,
        "rbf": warp.source_to_target(fp_src),
        "rbf_snapped": np.array([rig.feature_points[n] for n in FP_NAMES]),
        "refined": refined,
        "final": snap_to_surface(face.restricted_to(o.depth_parts), refined),
    }


def same_start(run: dict, start_run: dict, reference) -> np.ndarray:
    """The final FP of ``run``'s mesh refined from ``start_run``'s warp and landmark pairs."""
    from facerig.method.rig_transfer import refine_registration
    from facerig.method.transfer import snap_to_surface

    fp_src = np.array([reference.feature_points[n] for n in FP_NAMES])
    refinement = refine_registration(start_run["start"], start_run["pairs"], run["face"], reference, run["options"])
    face = run["face"].restricted_to(run["options"].depth_parts)
    return snap_to_surface(face, refinement.carry(reference.mesh, fp_src))


def compare(runs: list, diagonal: float) -> dict:
    """How far the runs of one face are apart at each stage."""
    pairs_of = [(a, b) for a in range(len(runs)) for b in range(a + 1, len(runs))]
    angles = [
        np.degrees(np.arccos(np.clip((np.trace(runs[a]["rotation"].T @ runs[b]["rotation"]) - 1) / 2, -1, 1)))
        for a, b in pairs_of
    ]
    centers = np.array([r["center"] for r in runs])
    sizes = np.array([r["half_size"] for r in runs])
    depth_mean, depth_p99, outline, shared, moves = [], [], [], [], []
    for a, b in pairs_of:
        ia, ib = runs[a]["image"], runs[b]["image"]
        both = ia.mask & ib.mask
        d = np.abs(ia.depth - ib.depth)[both] * 2.0 * ia.framing.half_size / diagonal * 100.0
        depth_mean.append(float(d.mean()))
        depth_p99.append(float(np.percentile(d, 99)))
        outline.append(int((ia.mask ^ ib.mask).sum()))
        pa, pb = runs[a]["pairs"], runs[b]["pairs"]
        same = (np.abs(pa.source_2d[:, None] - pb.source_2d[None]).sum(axis=2) < 1e-9).nonzero()
        shared.append(len(same[0]) / max(len(pa), 1))
        move = np.linalg.norm(pa.target_3d[same[0]] - pb.target_3d[same[1]], axis=1) / diagonal * 100.0
        moves.extend(move[np.isfinite(move)].tolist())
    out = {
        "pose_angle_deg": float(max(angles)),
        "framing_center_pct": float(100.0 * np.ptp(centers, axis=0).max() / diagonal),
        "framing_size_pct": float(100.0 * np.ptp(sizes) / sizes.mean()),
        "depth_mean_pct": float(max(depth_mean)),
        "depth_p99_pct": float(max(depth_p99)),
        "outline_pixels": int(max(outline)),
        "pairs": [len(r["pairs"]) for r in runs],
        "pairs_shared": float(min(shared)),
        "pair_move_median_pct": float(np.median(moves)) if moves else None,
        "pair_move_max_pct": float(np.max(moves)) if moves else None,
    }
    for stage in FP_STAGES:
        m = _largest_move([r[stage] for r in runs], diagonal)
        out[stage] = {"mean": float(m.mean()), "max": float(m.max()), "share_under_0_2": float((m < 0.2).mean())}
    return out


def measure(model, reference, seed: int, index: int, resolution: int) -> dict:
    from facerig.method.transfer import closest_points
    from facerig.options import RigOptions
    from facerig.pluginmanager import get_registry

    face, fp = ict_face(model, np.random.default_rng([seed, 20_000 + index]).standard_normal(100), None, "face")
    truth = np.array([fp[n] for n in FP_NAMES])
    options = RigOptions(resolution=resolution)
    descriptors = get_registry().descriptors()
    runs = []
    for k, tri in enumerate(INVARIANCE_TRIANGLES):
        mesh = remesh(face, tri, seed=seed * 31 + 1000 * index + k)  # as remesh_invariance
        run = run_stages(mesh, reference, options, descriptors)
        run["floor"] = closest_points(mesh, truth, candidates=32).points
        runs.append(run)
    for run in runs:
        run["same_start"] = same_start(run, runs[-1], reference)
    row = compare(runs, face.diagonal)
    row["error_pct"] = [float(100.0 * np.linalg.norm(r["final"] - truth, axis=1).mean() / face.diagonal) for r in runs]
    return {"seed": seed, "face": index, **row}


def print_rows(rows: list) -> None:
    print("\nface  pose°   window%  size%   depth% (p99)   outline  pairs        shared  pair move% (max)")
    for r in rows:
        print(
            f"{r['seed']}/{r['face']:<3} {r['pose_angle_deg']:.4f}  {r['framing_center_pct']:.4f}   "
            f"{r['framing_size_pct']:.3f}   {r['depth_mean_pct']:.3f} ({r['depth_p99_pct']:.2f})   "
            f"{r['outline_pixels']:>6}  {str(r['pairs']):<12} {r['pairs_shared']:.2f}    "
            f"{r['pair_move_median_pct']:.3f} ({r['pair_move_max_pct']:.2f})"
        )
    print("\nFP moves, % of the diagonal: mean / most-moving FP (share of FP under 0.2 %)")
    print("face  " + "".join(f"{s:>22}" for s in FP_STAGES))
    for r in rows:
        cells = "".join(
            f"{r[s]['mean']:>9.3f} /{r[s]['max']:.3f} ({100 * r[s]['share_under_0_2']:.0f})".rjust(22)
            for s in FP_STAGES
        )
        print(f"{r['seed']}/{r['face']:<3}{cells}")


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--seed", type=int, default=0, help="the invariance faces' seed (default 0, the tuning seed)")
    parser.add_argument("--faces", default="0,1", help="which of the seed's faces, comma-separated (default 0,1)")
    parser.add_argument("--resolution", type=int, default=512, help="depth-image resolution (default 512)")
    parser.add_argument("--json", type=Path, default=None, help="where to write the JSON (default: none)")
    args = parser.parse_args(argv)
    faces = [int(x) for x in args.faces.split(",") if x.strip()]
    model = ict_model(ict_model_path(__file__))
    reference = ict_reference(model, "face")
    rows = [measure(model, reference, args.seed, i, args.resolution) for i in faces]
    print_rows(rows)
    if args.json is not None:
        config = {"seed": args.seed, "faces": faces, "resolution": args.resolution}
        write_result(args.json, {"benchmark": "remesh-stages", "faces": rows}, config)
        print(f"\nwrote {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
