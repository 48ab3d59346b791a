"""Expression fidelity: how faithfully the reference's expression shapes carry over.

Reference: the ICT Face Model neutral (``face`` crop) with its 53 expressions as shapes and
stand-in Gaussian weights. Targets: seeded random ICT identities, re-meshed, scaled and moved.
The truth is the target identity's own expression deltas (ICT's expression deltas apply to
every identity), carried to the re-meshed vertices through their closest points on the
identity's face and scaled with it. Methods:

- ``deformation``: facerig's deformation transfer (``--shape-method deformation``);
- ``copy``: barycentric delta copy through the same dense registration (``--shape-method copy``);
- ``bbox-nearest``: the target's bounding box aligned on the reference's, each target vertex
  takes the delta of its nearest reference vertex, scaled by the boxes' size ratio;
- ``joint fit``: no shapes, the joints alone: each joint's translation fitted to the truth
  (least squares) through the rig's transferred skin weights, the best a feature-point drive of
  the joint rig can do.

Per expression and overall: the mean vertex error over the mean true motion (mean relative
error) and the 95th percentile of the vertex error over the mean true motion (p95).

Where the error is: per region (``lips``, ``lids``, ``brows``, ``jaw``, ``nose`` and ``other``:
the group of the ICT 68 landmarks nearest a vertex's true point on the reference, within 6 %
of the reference's diagonal), the share of the mean relative error made there (the regions'
shares sum to the mean); and the correspondence error itself: the distance of the point each
target vertex takes its motion from (``facerig.method.shape_transfer.shape_correspondence``) to its true ICT
point, in % of the reference's diagonal. ``true-correspondence copy`` is the delta copy through
the true points, in the shapes' frame (``facerig.method.shapes.shape_frame``, turned as the
rig turned the shapes, ``facerig.method.shape_transfer.shape_turn``): what following
the target's proportions across the face leaves (ICT's deltas are the same on every identity).
``true-frame copy`` is the other half: the delta copy through the method's own correspondence
in the true frame (the scale the target was given, no turn), what the correspondence alone
costs; ``deformation at the true scale`` is the deformation transfer's shapes over their frame's scale
(the scale the target was given, the rest the method's): what the identity's size costs, which
the shapes follow by design (ICT's identities differ in size, its deltas do not) and which no
geometry tells apart from the file's units; ``per_target`` gives each target's frame beside it (``frame_scale``: the shapes' scale
over the true one, an identity larger or smaller than the reference's; ``frame_turn``: the
frame's rotation in degrees, where the target is not turned; ``fit_turn``: the rotation of
the registration's own fit, which the shapes take where the rig's axes do not agree with it,
:data:`facerig.method.shapes.TURN_AGREEMENT`).

Across models (``--cross``, the default when the anny wheel is there): the MakeHuman head
(the built-in ``human`` reference, its 52 ``faceunits01`` ARKit shapes) onto the ICT targets,
the truth the target identity's ICT expression of the same ARKit name (``eyeBlink_L`` is
``eyeBlinkLeft``; an ARKit shape ICT splits in halves, ``browInnerUp``, ``cheekPuff``, the sum of
both); and back: the ICT reference onto seeded MakeHuman heads (random face-shape modifiers of
the anny wheel, on the base mesh's head topology, scaled and moved), the truth the head's own
face units. These rows measure the transfer and the two models' different ideas of each shape
together: there is no true correspondence between the two topologies, hence no floor; no motion
at all scores 100 %. ``amplitude fitted``: the same with each shape's size fitted to the truth
(one gain per shape), what is left of the form.

    python benchmarks/expressions.py [--targets 5] [--cross-targets 3] [--triangles 20000] [--seed N]
        [--out FILE] [--no-refine] [--no-cross]

On the tuning seed and, beside it, the held-out one (:mod:`benchmarks.common`); a target whose
registration is refused is a failure of its own, listed with its reason (``per_target``,
``refused``, ``failed``) and not measured: five targets a seed, so that no one target decides
the mean. Each target is rigged once: the delta copy goes through the deformation transfer's
correspondence (what ``--shape-method copy`` makes). Needs the ICT Face Model
(``../shared``). Prints the tables and writes ``benchmarks/results/expressions.json``; it
asserts nothing.
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
import time
from pathlib import Path

import numpy as np
from scipy.spatial import cKDTree

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import facerig.method.shape_transfer  # noqa: E402
from benchmarks.common import HELD_OUT_SEED, RESULTS, TUNING_SEED, seed_role, write_result  # noqa: E402
from devkit.datasets import ict_face, ict_model, ict_reference, ict_vertex_ids  # noqa: E402
from devkit.remesh import remesh  # noqa: E402
from facerig import rig_face  # noqa: E402
from facerig.confidence import RigRefused  # noqa: E402
from facerig.method.orient import parse_axis, rotation_angle  # noqa: E402
from facerig.method.shape_transfer import shape_turn  # noqa: E402
from facerig.method.shapes import ExpressionShapes, delta_copy, shape_frame, transfer_shapes  # noqa: E402
from facerig.method.transfer import SurfaceHits, closest_points  # noqa: E402

METHODS = ("deformation", "copy", "bbox-nearest")
CROP = "face"
ORACLE = "true-correspondence copy"
TRUE_FRAME = "true-frame copy"
#: The deformation transfer's own shapes brought to the true scale (over its frame's scale):
#: what the identity's size costs, which the shapes follow by design and no geometry tells
#: apart from the file's units (the targets are scaled at random).
TRUE_SCALE = "deformation at the true scale"
JOINTS = "joint fit"
#: The ICT 68 landmarks (Multi-PIE order) of each region.
REGIONS = {
    "jaw": range(0, 17),
    "brows": range(17, 27),
    "nose": range(27, 36),
    "lids": range(36, 48),
    "lips": range(48, 68),
}
REGION_NAMES = ("lips", "lids", "brows", "jaw", "nose", "other")
#: A vertex farther than this (fraction of the reference's diagonal) from every landmark is "other".
REGION_REACH = 0.06


def arkit_name(ict_name: str) -> str:
    """The ARKit spelling of an ICT expression name (``eyeBlink_L`` -> ``eyeBlinkLeft``)."""
    for end, side in (("_L", "Left"), ("_R", "Right")):
        if ict_name.endswith(end):
            return ict_name[: -len(end)] + side
    return ict_name


def ict_truth_by_arkit(model, ids) -> dict:
    """ARKit name -> (V_ict, 3) ICT deltas on the ``ids`` vertices (halves summed where ICT
    splits an ARKit shape in two)."""
    deltas = model["expression_deltas"][:, ids].astype(np.float64)
    out = {}
    for k, n in enumerate(str(x) for x in model["expression_names"]):
        out[arkit_name(n)] = deltas[k]
        whole = n[:-2]
        if n.endswith(("_L", "_R")) and not whole.endswith(("Left", "Right")):
            out[whole] = out.get(whole, 0.0) + deltas[k]
    return out


def reference_with_shapes(model):
    ref = ict_reference(model, CROP)
    ids = ict_vertex_ids(model, CROP)
    names = tuple(str(n) for n in model["expression_names"])
    deltas = model["expression_deltas"][:, ids].astype(np.float32)
    return dataclasses.replace(ref, shapes=ExpressionShapes(names, deltas, "ICT expressions")), ids


def make_target(model, ids, seed: int, index: int, triangles: int):
    """A re-meshed, scaled, moved ICT identity and the true deltas of its vertices."""
    rng = np.random.default_rng([seed, index])
    identity = rng.standard_normal(100)
    face, _ = ict_face(model, identity, None, CROP)
    mesh = remesh(face, triangles, seed=seed * 1000 + index)
    scale = float(10 ** rng.uniform(-1.0, 1.0))
    offset = rng.uniform(-1.0, 1.0, 3) * 50.0 * scale
    hits = closest_points(face, mesh.vertices)
    corners = face.triangles[hits.triangles]
    deltas = model["expression_deltas"][:, ids].astype(np.float64)
    truth = np.einsum("snkc,nk->snc", deltas[:, corners], hits.barycentric) * scale
    placed = dataclasses.replace(mesh, vertices=mesh.vertices * scale + offset, normals=None, meters_per_unit=None)
    return placed, truth, hits


def target_scale(seed: int, index: int) -> float:
    """The scale :func:`make_target` gave target ``index`` of ``seed``."""
    rng = np.random.default_rng([seed, index])
    rng.standard_normal(100)
    return float(10 ** rng.uniform(-1.0, 1.0))


def frame_of(hits, target, reference, scale: float, turn=None) -> dict:
    """The shapes' frame through ``hits`` (``turn``: the rig's :func:`facerig.method.shape_transfer.shape_turn`)
    against the true one (``scale`` times the identity): its scale over the true one and its
    rotation in degrees."""
    axis = parse_axis(reference.facing)
    frame = shape_frame(hits, target.vertices, axis, turn)
    _, sv, _ = np.linalg.svd(frame)
    return {
        "frame_scale": float(np.prod(sv)) ** (1.0 / 3.0) / scale,
        "frame_turn": rotation_degrees(frame),
        "fit_turn": rotation_degrees(shape_frame(hits, target.vertices, axis)),
    }


def rotation_degrees(frame: np.ndarray) -> float:
    """The angle, in degrees, of the rotation in ``frame`` (3, 3) (its polar decomposition)."""
    u, _, vt = np.linalg.svd(frame)
    return rotation_angle(u @ vt, np.eye(3))


def vertex_regions(model, ids, reference, true_hits) -> np.ndarray:
    """(V,) region name of each target vertex, from its true point on the reference."""
    mesh = reference.mesh
    at = np.searchsorted(ids, model["landmarks68_jaw_substituted"])
    group = np.empty(68, object)
    for name, rows in REGIONS.items():
        group[list(rows)] = name
    true_points = np.einsum("nkc,nk->nc", mesh.vertices[mesh.triangles[true_hits.triangles]], true_hits.barycentric)
    dist, nearest = cKDTree(mesh.vertices[at]).query(true_points)
    return np.where(dist > REGION_REACH * mesh.diagonal, "other", group[nearest]).astype(str), true_points


def region_shares(found: np.ndarray, truth: np.ndarray, regions: np.ndarray) -> dict:
    """Per region, its vertices' part of the mean relative error (the parts sum to the mean)."""
    motion = np.linalg.norm(truth, axis=2).mean(axis=1)
    err = np.linalg.norm(found - truth, axis=2)
    motion = np.where(motion > 0, motion, np.nan)
    return {r: float(np.nanmean(err[:, regions == r].sum(axis=1) / (err.shape[1] * motion))) for r in REGION_NAMES}


class CorrespondenceProbe:
    """Records the hits of :func:`facerig.method.shape_transfer.shape_correspondence` (the vertices' and the
    triangle centroids') while a rig runs."""

    def __init__(self):
        self.hits = self.centres = None
        self._original = facerig.method.shape_transfer.shape_correspondence

    def __enter__(self):
        def recording(*args, **kwargs):
            out = self._original(*args, **kwargs)
            self.hits, self.centres = out
            return out

        facerig.method.shape_transfer.shape_correspondence = recording
        return self

    def __exit__(self, *exc):
        facerig.method.shape_transfer.shape_correspondence = self._original


def bbox_nearest(reference, target) -> np.ndarray:
    """(S, V, 3) deltas of the nearest reference vertex once the bounding boxes are aligned."""
    rb, tb = reference.mesh.bounds, target.bounds
    ratio = (tb[1] - tb[0]) / (rb[1] - rb[0])
    moved = (target.vertices - tb[0]) / ratio + rb[0]
    _, nearest = cKDTree(reference.mesh.vertices).query(moved)
    return reference.shapes.deltas[:, nearest].astype(np.float64) * ratio


def joint_fit(weights, truth: np.ndarray) -> np.ndarray:
    """(S, V, 3) the best the rig's joints alone do for each expression: each joint's
    translation fitted (least squares, to the truth itself) through the rig's skin weights
    ``weights`` (V, J), the paper's drive of a transferred rig by feature-point motion."""
    w = np.asarray(weights.todense(), dtype=np.float64)
    s, v, _ = truth.shape
    motion = np.moveaxis(truth, 0, 1).reshape(v, 3 * s)
    translations = np.linalg.lstsq(w, motion, rcond=None)[0]
    return np.moveaxis((w @ translations).reshape(v, s, 3), 1, 0)


def errors(found: np.ndarray, truth: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per expression: mean and p95 vertex error over the mean true motion."""
    motion = np.linalg.norm(truth, axis=2).mean(axis=1)
    err = np.linalg.norm(found - truth, axis=2)
    motion = np.where(motion > 0, motion, np.nan)
    return err.mean(axis=1) / motion, np.percentile(err, 95, axis=1) / motion


def rigged(target, reference, resolution: int, refine: bool) -> tuple[dict, SurfaceHits]:
    """The rig of ``target`` with deformation-transferred shapes and, through the same
    correspondence, the delta copy's (what ``--shape-method copy`` makes: everything before
    the shapes is the same; one registration instead of two); the rigs by method, and the
    hits the shapes went through."""
    with CorrespondenceProbe() as probe:
        r = rig_face(target, reference, resolution=resolution, shape_method="deformation", refine=refine)
    if probe.hits is None or not r.head.is_whole:  # another path (the proxy, a head cut out): rig again
        with CorrespondenceProbe() as again:
            copy = rig_face(target, reference, resolution=resolution, shape_method="copy", refine=refine)
        return {"deformation": r, "copy": copy}, (probe.hits if probe.hits is not None else again.hits)
    shapes, _ = transfer_shapes(
        reference.shapes,
        reference.mesh.vertices,
        reference.mesh.triangles,
        target.vertices,
        target.triangles,
        probe.hits,
        "copy",
        probe.centres,
        parse_axis(reference.facing),
        shape_turn(r.pose, reference),
    )
    return {"deformation": r, "copy": dataclasses.replace(r, shapes=shapes)}, probe.hits


def run(model, n_targets: int, triangles: int, seed: int, resolution: int, refine: bool = True) -> dict:
    reference, ids = reference_with_shapes(model)
    names = reference.shapes.names
    methods = (*METHODS, TRUE_FRAME, TRUE_SCALE, ORACLE, JOINTS)
    rows = {m: {"mean": [], "p95": [], "regions": []} for m in methods}
    corr = {"mean": [], "regions": []}
    timings, refused, per_target = [], [], []
    diagonal = reference.mesh.diagonal
    for i in range(n_targets):
        target, truth, true_hits = make_target(model, ids, seed, i, triangles)
        regions, true_points = vertex_regions(model, ids, reference, true_hits)
        try:
            rigs, hits = rigged(target, reference, resolution, refine)
        except RigRefused as e:  # a failure of the target, kept apart: the registration's, not the shapes'
            refused.append({"target": i, "reason": str(e)})
            per_target.append({"target": i, "status": "refused", "reason": str(e)})
            print(f"target {i}: refused ({e})", file=sys.stderr, flush=True)
            continue
        entry = {"target": i, "status": "measured", "confidence": rigs["deformation"].confidence.overall}
        turn = shape_turn(rigs["deformation"].pose, reference)
        for method in methods:
            if method == "bbox-nearest":
                found = bbox_nearest(reference, target)
            elif method == JOINTS:
                found = joint_fit(rigs["deformation"].weights, truth)
            elif method == TRUE_FRAME:
                scale = target_scale(seed, i)
                found = delta_copy(reference.shapes.deltas, reference.mesh.triangles, hits, scale * np.eye(3))
                entry.update(frame_of(hits, target, reference, scale, turn))
            elif method == TRUE_SCALE:  # after TRUE_FRAME, which measured the frame's scale
                found = rigs["deformation"].shapes.deltas.astype(np.float64) / entry["frame_scale"]
            elif method == ORACLE:
                true = SurfaceHits(true_points, true_hits.triangles, true_hits.barycentric, true_hits.distance)
                frame = shape_frame(true, target.vertices, parse_axis(reference.facing), turn)
                found = delta_copy(reference.shapes.deltas, reference.mesh.triangles, true, frame)
            else:
                r = rigs[method]
                found = r.shapes.deltas.astype(np.float64)
                if method == "deformation":
                    timings.append({"method": method, "triangles": target.n_triangles, "seconds": r.timings["shapes"]})
                if method == "deformation":
                    miss = np.linalg.norm(hits.points - true_points, axis=1) / diagonal
                    corr["mean"].append(float(miss.mean()))
                    corr["regions"].append({g: float(miss[regions == g].mean()) for g in REGION_NAMES})
            mean, p95 = errors(found, truth)
            rows[method]["mean"].append(mean)
            rows[method]["p95"].append(p95)
            rows[method]["regions"].append(region_shares(found, truth, regions))
            entry[method] = float(np.nanmean(mean))
        per_target.append(entry)
        print(f"target {i}: {target.n_triangles} triangles done", file=sys.stderr, flush=True)
    out = {"names": list(names), "targets": n_targets, "triangles": triangles, "seed": seed, "refine": refine}
    out["timings"] = timings
    out["refused"] = refused
    out["failed"] = len(refused)
    out["per_target"] = per_target
    out["measured"] = n_targets - len(refused)
    out["methods"] = list(methods)
    out["regions"] = list(REGION_NAMES)
    out["correspondence"] = {
        "per_target_mean": corr["mean"],
        "mean": float(np.mean(corr["mean"])),
        "regions": {g: float(np.mean([c[g] for c in corr["regions"]])) for g in REGION_NAMES},
    }
    for m in methods:
        mean = np.nanmean(np.stack(rows[m]["mean"]), axis=0)
        p95 = np.nanmean(np.stack(rows[m]["p95"]), axis=0)
        out[m] = {
            "per_expression_mean": mean.tolist(),
            "per_expression_p95": p95.tolist(),
            "mean": float(np.nanmean(mean)),
            "p95": float(np.nanmean(p95)),
            "per_target_mean": [float(np.nanmean(x)) for x in rows[m]["mean"]],
            "regions": {g: float(np.mean([x[g] for x in rows[m]["regions"]])) for g in REGION_NAMES},
        }
    return out


def _scaled_and_moved(mesh, rng):
    scale = float(10 ** rng.uniform(-1.0, 1.0))
    offset = rng.uniform(-1.0, 1.0, 3) * 50.0 * scale
    return dataclasses.replace(mesh, vertices=mesh.vertices * scale + offset, normals=None, meters_per_unit=None), scale


def _measure_pair(target, reference, names, truth, resolution: int, refine: bool, row: dict) -> bool:
    """Adds the errors of the shapes ``names`` (truth (S, V, 3) on ``target``) to ``row``;
    False when the registration is refused."""
    try:
        rigs, _ = rigged(target, reference, resolution, refine)
    except RigRefused as e:
        print(f"refused ({e})", file=sys.stderr, flush=True)
        return False
    index = {n: i for i, n in enumerate(reference.shapes.names)}
    pick = [index[n] for n in names]
    for m in METHODS:
        found = bbox_nearest(reference, target) if m == "bbox-nearest" else rigs[m].shapes.deltas
        found = np.asarray(found, np.float64)[pick]
        mean, p95 = errors(found, truth)
        # each shape's amplitude fitted (the two models' shapes differ in size as much as in form)
        gain = np.einsum("svc,svc->s", found, truth) / np.maximum(np.einsum("svc,svc->s", found, found), 1e-30)
        fitted, _ = errors(gain[:, None, None] * found, truth)
        row.setdefault(m, {"mean": [], "p95": [], "fitted": []})
        row[m]["mean"].append(mean)
        row[m]["p95"].append(p95)
        row[m]["fitted"].append(fitted)
    return True


def _summarised(row: dict, names, n_targets: int, measured: int) -> dict:
    out = {"names": list(names), "targets": n_targets, "measured": measured}
    for m in METHODS:
        if m not in row:
            continue
        mean = np.nanmean(np.stack(row[m]["mean"]), axis=0)
        p95 = np.nanmean(np.stack(row[m]["p95"]), axis=0)
        fitted = np.nanmean(np.stack(row[m]["fitted"]), axis=0)
        out[m] = {
            "per_expression_mean": mean.tolist(),
            "per_expression_p95": p95.tolist(),
            "per_expression_fitted": fitted.tolist(),
            "mean": float(np.nanmean(mean)),
            "p95": float(np.nanmean(p95)),
            "fitted": float(np.nanmean(fitted)),
        }
    return out


def cross_model(model, wheel, n_targets: int, triangles: int, seed: int, resolution: int, refine: bool) -> dict:
    """The MakeHuman head onto ICT identities and the ICT face onto MakeHuman heads."""
    from devkit.makehuman import head_of, synthetic_head_on_base_topology
    from facerig.references.registry import load_reference

    ict_ref, ids = reference_with_shapes(model)
    human = load_reference("human")
    by_arkit = ict_truth_by_arkit(model, ids)
    names = [n for n in human.shapes.names if n in by_arkit]
    row, measured = {}, 0
    for i in range(n_targets):
        target, _, hits = make_target(model, ids, seed, i, triangles)
        scale = target_scale(seed, i)
        truth = np.stack([interpolate_truth(by_arkit[n], ict_ref.mesh.triangles, hits) * scale for n in names])
        measured += _measure_pair(target, human, names, truth, resolution, refine, row)
        print(f"makehuman -> ict target {i} done", file=sys.stderr, flush=True)
    out = {"makehuman to ict": _summarised(row, names, n_targets, measured)}

    head = head_of(wheel.base_mesh)
    units = {n.split("/", 1)[1]: n for n in wheel.target_names("faceunits")}
    back = [n for n in ict_ref.shapes.names if arkit_name(n) in units]
    row, measured = {}, 0
    for i in range(n_targets):
        rng = np.random.default_rng([seed, 100 + i])
        mesh = synthetic_head_on_base_topology(wheel, int(rng.integers(1 << 30)), "human", expressions=False)
        target, scale = _scaled_and_moved(mesh, rng)
        truth = np.stack([wheel.target(units[arkit_name(n)])[head.vertex_ids] * scale for n in back])
        measured += _measure_pair(target, ict_ref, back, truth, resolution, refine, row)
        print(f"ict -> makehuman target {i} done", file=sys.stderr, flush=True)
    out["ict to makehuman"] = _summarised(row, back, n_targets, measured)
    return out


def interpolate_truth(deltas: np.ndarray, triangles: np.ndarray, hits) -> np.ndarray:
    """(V, 3) per-vertex ``deltas`` of a face carried to the points ``hits`` found on it."""
    return np.einsum("nkc,nk->nc", deltas[triangles[hits.triangles]], hits.barycentric)


def print_table(res: dict) -> None:
    methods = res.get("methods", METHODS)
    head = f"{'expression':24s}" + "".join(f"{m + ' mean':>20s}{'p95':>8s}" for m in methods)
    print(head)
    for i, n in enumerate(res["names"]):
        cells = "".join(
            f"{100 * res[m]['per_expression_mean'][i]:19.1f}%{100 * res[m]['per_expression_p95'][i]:7.0f}%"
            for m in methods
        )
        print(f"{n:24s}{cells}")
    print(f"{'overall':24s}" + "".join(f"{100 * res[m]['mean']:19.1f}%{100 * res[m]['p95']:7.0f}%" for m in methods))
    print()
    print(f"{'share of the mean, by region':32s}" + "".join(f"{g:>8s}" for g in res["regions"]))
    for m in methods:
        print(f"{m:32s}" + "".join(f"{100 * res[m]['regions'][g]:7.1f}%" for g in res["regions"]))
    c = res["correspondence"]
    print(
        f"{'correspondence error (% diag.)':32s}"
        + "".join(f"{100 * c['regions'][g]:7.2f}%" for g in res["regions"])
        + f"   mean {100 * c['mean']:.2f} %"
    )
    for t in res.get("per_target", []):
        if t["status"] == "refused":
            print(f"target {t['target']}: FAILED, registration refused: {t['reason']}")
        else:
            cells = ", ".join(f"{m} {100 * t[m]:.2f} %" for m in (*METHODS, TRUE_FRAME, ORACLE) if m in t)
            frame = (
                f"; frame scale {t['frame_scale']:.3f}, turn {t['frame_turn']:.1f} deg (the fit's {t['fit_turn']:.1f})"
                if "fit_turn" in t
                else ""
            )
            print(f"target {t['target']}: confidence {t['confidence']:.2f}; {cells}{frame}")
    for t in res["timings"]:
        print(f"{t['method']} of {len(res['names'])} shapes on {t['triangles']} triangles: {t['seconds']:.2f} s")
    for pair, r in res.get("cross", {}).items():
        cells = "".join(
            f"{m}: {100 * r[m]['mean']:.1f} % ({100 * r[m]['p95']:.0f} %; amplitude fitted {100 * r[m]['fitted']:.1f} %)   "
            for m in METHODS
            if m in r
        )
        print(f"{pair} ({r['measured']} of {r['targets']} targets, {len(r['names'])} shapes): {cells}")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--targets", type=int, default=5, help="ICT identities a seed (default 5)")
    ap.add_argument(
        "--cross-targets", type=int, default=3, help="targets a seed of each cross-model pair (default 3; 0: none)"
    )
    ap.add_argument("--triangles", type=int, default=20000)
    ap.add_argument(
        "--seed", type=int, default=None, help="one seed only (default: the tuning seed, then the held-out one)"
    )
    ap.add_argument("--resolution", type=int, default=320)
    ap.add_argument("--out", type=Path, default=RESULTS / "expressions.json")
    ap.add_argument(
        "--refine",
        action=argparse.BooleanOptionalAction,
        default=True,
        help="refine the registration densely (the default), or not (--no-refine: the registration alone)",
    )
    ap.add_argument(
        "--cross",
        action=argparse.BooleanOptionalAction,
        default=None,
        help="also the MakeHuman head onto ICT and back (default: when the anny wheel is there)",
    )
    a = ap.parse_args(argv)
    wheel = None
    if a.cross is not False:
        from devkit.makehuman import AnnyWheel, default_wheel_path

        path = default_wheel_path()
        if path is None and a.cross:
            ap.error("--cross needs the anny wheel (.cache/anny/ or $FACERIG_ANNY_WHEEL; bash .ci/anny.sh)")
        wheel = None if path is None else AnnyWheel(path)
    seeds = (TUNING_SEED, HELD_OUT_SEED) if a.seed is None else (a.seed,)
    model = ict_model()
    doc = {}
    for seed in seeds:
        t0 = time.perf_counter()
        res = run(model, a.targets, a.triangles, seed, a.resolution, a.refine)
        if wheel is not None and a.cross_targets > 0:
            res["cross"] = cross_model(model, wheel, a.cross_targets, a.triangles, seed, a.resolution, a.refine)
        res["seconds"] = time.perf_counter() - t0
        print(f"seed {seed} ({seed_role(seed)}), {res['measured']} of {res['targets']} targets measured")
        print_table(res)
        print()
        doc.setdefault("seeds", {})[str(seed)] = {"role": seed_role(seed), **res}
    options = {"targets": a.targets, "triangles": a.triangles, "resolution": a.resolution, "refine": a.refine}
    options["cross"] = wheel is not None and a.cross_targets > 0
    options["cross_targets"] = a.cross_targets if options["cross"] else 0
    write_result(a.out, doc, options)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
