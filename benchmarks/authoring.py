"""How much expression motion an authored rig can reproduce on its own face.

On the ICT Face Model neutral (the narrow face area) with the 20 standard feature points, for
each of the 53 ARKit expressions, fit one translation per FP joint (the root stays still) by
least squares to the expression's vertex motion, skinned by the authored weights. The share of
motion explained is ``1 - mean |residual| / mean |motion|`` (per-vertex Euclidean norms).

    python benchmarks/authoring.py [--methods gaussian,geodesic,biharmonic] [--no-ceiling] [--no-retune]

A second face: the MakeHuman base mesh's head skin with its own ARKit-named face units (the 51
of 52 that move the skin; the ``anny`` wheel, ``.cache/anny/`` or ``$FACERIG_ANNY_WHEEL``),
measured the same way. The per-FP reach of the biharmonic weights (``FP_REACH``) was chosen on
every expression of both faces, so neither face, and no expression, is held out for it.

The held-out split: the expressions are split in two halves (mirror twins such as
``eyeBlink_L`` and ``eyeBlink_R`` stay together, and a name falls in the same half on both
faces; the split is drawn with :data:`benchmarks.common.HELD_OUT_SEED`). The one-at-a-time
sweep that chose ``FP_REACH`` (:func:`retune_reach`: per mirror group of FPs, supports 2 or 5,
handles 0.3 / 0.6 / 1, kept when it helps on both faces) is run again on the tuning half only,
and the reach it finds is measured on the held-out half: that is the honest held-out number.
The shipped ``FP_REACH`` on the held-out half is printed beside it (it saw those expressions).

Besides the methods, two ceilings are printed (about a minute; ``--no-ceiling`` skips them):
weights *fitted to the measured expressions themselves* (non-negative, at most 8 influences
with the root, by alternating least squares), once restricted to the neighbourhood each FP's
authored weight may reach (the geodesic support of the ``biharmonic`` method) and once free.
No rig authored from the mesh alone can beat them, so they say how much of the gap between
the baseline and 100 % is open to any authoring at all.

A method that fails on a face (an error instead of weights) counts as explaining nothing (0 %)
and is listed in ``failed``.

Needs ``../shared/data/ict-facekit/ict_face_model.npz`` (or ``$FACERIG_SHARED``).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np
import scipy.sparse as sp

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks.common import HELD_OUT_SEED, write_result  # noqa: E402
from devkit.datasets import ict_face, ict_model, ict_model_path, ict_vertex_ids  # noqa: E402
from facerig.conventions import FP_NAMES, MIRROR  # noqa: E402
from facerig.errors import InputError  # noqa: E402
from facerig.references.authoring import FP_REACH, author_weights  # noqa: E402


def ict_narrow_face(path=None):
    """The ICT neutral's narrow face area (its skin, :func:`devkit.datasets.ict_face`) as a
    FaceMesh, its 20 FP, and the 53 expression deltas restricted to its vertices (names,
    (53, V, 3))."""
    model = ict_model(path or ict_model_path(__file__))
    face, fp = ict_face(model, crop="narrow")
    skin, keep = face.submesh(face.part_mask(("Face",)))
    ids = ict_vertex_ids(model, "narrow")[keep]
    return skin, fp, [str(s) for s in model["expression_names"]], model["expression_deltas"][:, ids].astype(np.float64)


def makehuman_head_skin(wheel_path=None):
    """The MakeHuman head skin as a FaceMesh, its 20 FP, and its face units (names, (U, V, 3)
    deltas on the skin vertices); ``None`` when the anny wheel is absent."""
    from devkit.makehuman import AnnyWheel, default_wheel_path, head_of

    path = wheel_path or default_wheel_path()
    if path is None:
        return None
    wheel = AnnyWheel(path)
    base = wheel.base_mesh
    head = head_of(base)
    mesh = head.mesh(base.vertices)
    skin, keep = mesh.submesh(mesh.part_mask(("skin",)))
    ids = head.vertex_ids[keep]
    names = wheel.target_names("faceunits")
    deltas = np.stack([wheel.target(n)[ids] for n in names])
    moves = np.abs(deltas).max(axis=(1, 2)) > 0  # tongueOut moves the tongue alone
    names = [n.split("/", 1)[1] for n, m in zip(names, moves) if m]
    return skin, head.feature_points(base.vertices), names, deltas[moves]


def reproduction(weights, deltas):
    """Per-expression (mean |motion|, mean |residual|) of the best per-FP-joint translations."""
    w = np.asarray(weights.todense())[:, 1:]  # FP joints; the root does not move
    motion = np.linalg.norm(deltas, axis=2).mean(axis=1)
    flat = deltas.transpose(1, 0, 2).reshape(len(w), -1)
    t, *_ = np.linalg.lstsq(w, flat, rcond=None)
    res = (flat - w @ t).reshape(len(w), len(deltas), 3).transpose(1, 0, 2)
    return motion, np.linalg.norm(res, axis=2).mean(axis=1)


def _nnls_rows(gram, cross, x, mask, steps=200):
    """Row-wise non-negative least squares ``min |x A - b|`` for all rows at once (accelerated
    projected gradient), given ``gram = A A^T`` and ``cross = b A^T``; ``mask`` zeroes entries."""
    lip = np.linalg.eigvalsh(gram)[-1]
    y, t = x.copy(), 1.0
    for _ in range(steps):
        xn = np.maximum(0.0, y - (y @ gram - cross) / lip) * mask
        tn = (1 + np.sqrt(1 + 4 * t * t)) / 2
        y, x, t = xn + (t - 1) / tn * (xn - x), xn, tn
    return x


def fitted_ceiling(weights, deltas, support=None, influences=8, rounds=15):
    """Share explained by FP weights fitted to ``deltas`` themselves (the root takes the rest).

    Alternates the per-joint translations (least squares) and the weights (non-negative, at
    most ``influences - 1`` FP joints per vertex, zero outside ``support``), starting from
    ``weights``; the weights are scaled so that no row sums above 1.
    """
    w = np.asarray(weights.todense())[:, 1:]
    mask = np.ones_like(w) if support is None else support.astype(np.float64)
    flat = deltas.transpose(1, 0, 2).reshape(len(w), -1)
    k = influences - 1
    for _ in range(rounds):
        t, *_ = np.linalg.lstsq(w, flat, rcond=None)
        gram, cross = t @ t.T, flat @ t.T
        x = _nnls_rows(gram, cross, w * mask, mask)
        top = x >= -np.sort(-x, axis=1)[:, k - 1 : k]
        keep = mask * (top & (x > 0))
        x = _nnls_rows(gram, cross, x * keep, keep)
        w = x / max(float(x.sum(axis=1).max()), 1.0)
    full = np.column_stack([1.0 - w.sum(axis=1), w])
    motion, resid = reproduction(sp.csr_matrix(full), deltas)
    return float(1 - resid.mean() / motion.mean())


# -- the held-out split of the expressions -----------------------------------------------------
_SIDES = ("_L", "_R", "Left", "Right")


def expression_group(name: str) -> str:
    """The name without its side (``eyeBlink_L``, ``eyeBlinkLeft`` -> ``eyeBlink``)."""
    for side in _SIDES:
        if name.endswith(side) and len(name) > len(side):
            return name[: -len(side)]
    return name


def split_groups(*name_lists, seed: int = HELD_OUT_SEED) -> set:
    """The expression groups of the tuning half (the rest is held out): every group of every
    list, in a seeded order, every other one."""
    groups = sorted({expression_group(n) for names in name_lists for n in names})
    order = np.random.default_rng(seed).permutation(len(groups))
    return {groups[i] for i in order[::2]}


def halves(names, tuning_groups) -> dict:
    """Indices of the expressions of each half, and of all."""
    tune = np.array([expression_group(n) in tuning_groups for n in names])
    return {"tuning": np.flatnonzero(tune), "held_out": np.flatnonzero(~tune), "all": np.arange(len(names))}


def share(motion, resid, idx) -> float:
    return float(1 - resid[idx].mean() / motion[idx].mean())


# -- measuring ---------------------------------------------------------------------------------
def measure_weights(weights, deltas, names, split, seconds, diag) -> dict:
    motion, resid = reproduction(weights, deltas)
    per = 1 - resid / np.maximum(motion, 1e-12)
    return {
        **{f"share_{k}": share(motion, resid, idx) for k, idx in split.items()},
        "mean_share_per_expression": float(per.mean()),
        "mean_residual_pct_diag": float(100 * resid.mean() / diag),
        "mean_motion_pct_diag": float(100 * motion.mean() / diag),
        "seconds": seconds,
        "per_expression": {n: float(x) for n, x in zip(names, per)},
    }


def run_method(mesh, fp, names, deltas, split, method, **options) -> dict:
    """One authoring measured on every half (a failure counts as 0 % explained)."""
    t0 = time.perf_counter()
    try:
        aw = author_weights(mesh, fp, method, **options)
    except Exception as exc:  # a failure is a result of the benchmark too
        return {**{f"share_{k}": 0.0 for k in split}, "error": f"{type(exc).__name__}: {exc}"}
    return measure_weights(aw.weights, deltas, names, split, time.perf_counter() - t0, mesh.diagonal)


def measure(mesh, fp, names, deltas, methods, split, ceiling=True, extra=None):
    """Per-method shares on one face (every half), the rank bound, the fitted ceilings (all
    expressions and the held-out half) and the ``extra`` biharmonic reaches."""
    results = {m: run_method(mesh, fp, names, deltas, split, m) for m in methods}
    for label, reach in (extra or {}).items():
        results[label] = run_method(mesh, fp, names, deltas, split, "biharmonic", fp_reach=reach)
    # the limit of any rig of 20 translating joints: the best rank-20 approximation of all the
    # expressions' motion (signed, global weights; the metric is not exactly the SVD's, so this
    # is a close bound, not a strict one)
    flat = deltas.transpose(1, 0, 2).reshape(mesh.n_vertices, -1)
    u, sv, vt = np.linalg.svd(flat, full_matrices=False)
    rank = len(fp)
    res = (flat - (u[:, :rank] * sv[:rank]) @ vt[:rank]).reshape(mesh.n_vertices, len(names), 3).transpose(1, 0, 2)
    motion = np.linalg.norm(deltas, axis=2).mean(axis=1)
    results["rank_bound"] = {
        "joints": rank,
        "share_all": float(1 - np.linalg.norm(res, axis=2).mean() / motion.mean()),
    }
    if ceiling:
        start = author_weights(mesh, fp, "biharmonic", max_influences=len(fp) + 1).weights
        local = np.asarray(start.todense())[:, 1:] > 0
        results["fitted_ceiling"] = {
            f"{where}_{half}": fitted_ceiling(start, deltas[split[half]], support=local if where == "local" else None)
            for half in ("all", "held_out")
            for where in ("local", "free")
        }
    return results


def fp_groups() -> list[tuple[str, ...]]:
    """The feature points in mirror groups (``eye_outer_r`` with ``eye_outer_l``), in FP order."""
    out, seen = [], set()
    for n in FP_NAMES:
        if n not in seen:
            group = tuple(dict.fromkeys((n, MIRROR[n])))
            out.append(group)
            seen.update(group)
    return out


#: What the sweep tries for each group: (support, handle radius), both x the FP's nearest gap.
REACH_CANDIDATES = ((2.0, 0.0), (5.0, 0.0), (None, 0.3), (None, 0.6), (None, 1.0))


def retune_reach(faces, log=print) -> dict:
    """The one-at-a-time sweep that chose ``FP_REACH``, on the tuning half of each face alone.

    ``faces``: ``(mesh, fp, deltas of the tuning half)`` of every face. Starting from every FP
    alike, each mirror group of FPs takes the candidate of :data:`REACH_CANDIDATES` whose
    smallest gain over the faces is largest, when that gain is positive (it helps on every
    face); groups are visited once, in FP order.
    """

    def scores(reach):
        return [
            float(1 - r.mean() / m.mean())
            for m, r in (reproduction(author_weights(mesh, fp, fp_reach=reach).weights, d) for mesh, fp, d in faces)
        ]

    reach: dict = {}
    current = scores(reach)
    for group in fp_groups():
        best, best_gain = None, 0.0
        for cand in REACH_CANDIDATES:
            trial = {**reach, **{n: cand for n in group}}
            got = scores(trial)
            gain = min(g - c for g, c in zip(got, current))
            if gain > best_gain:
                best, best_gain, best_scores = cand, gain, got
        if best is not None:
            reach.update({n: best for n in group})
            current = best_scores
            log(f"  {'/'.join(group)}: {best} (+{100 * best_gain:.2f} points on every face)")
    return reach


def print_table(title, mesh, names, results, methods):
    print(f"{title}: {mesh.n_vertices} vertices, diagonal {mesh.diagonal:.2f}, {len(names)} expressions")
    for m in methods:
        if "error" in results[m]:
            print(f"{m} FAILED (counted as 0 %): {results[m]['error']}")
    methods = [m for m in methods if "error" not in results[m]]
    print(f"{'expression':<22}" + "".join(f"{m:>12}" for m in methods))
    for n in names:
        print(f"{n:<22}" + "".join(f"{100 * results[m]['per_expression'][n]:>11.1f}%" for m in methods))
    print("-" * (22 + 12 * len(methods)))
    for key, label in (
        ("share_all", "share explained"),
        ("share_tuning", "  tuning half"),
        ("share_held_out", "  held-out half"),
        ("mean_share_per_expression", "mean per expr."),
    ):
        print(f"{label:<22}" + "".join(f"{100 * results[m][key]:>11.1f}%" for m in methods))
    print(f"{'residual % diag':<22}" + "".join(f"{results[m]['mean_residual_pct_diag']:>11.3f}%" for m in methods))
    print(f"{'motion % diag':<22}" + "".join(f"{results[m]['mean_motion_pct_diag']:>11.3f}%" for m in methods))
    print(f"{'authoring seconds':<22}" + "".join(f"{results[m]['seconds']:>12.2f}" for m in methods))
    rank = results["rank_bound"]["joints"]
    print(
        f"limit of any {rank}-joint translation rig (rank-{rank} approximation): "
        f"{100 * results['rank_bound']['share_all']:.1f}% explained"
    )
    if "fitted_ceiling" in results:
        c = results["fitted_ceiling"]
        print(
            f"weights fitted to these expressions (<= 8 influences): {100 * c['local_all']:.1f}% explained "
            f"within the authored supports, {100 * c['free_all']:.1f}% anywhere (held-out half alone: "
            f"{100 * c['local_held_out']:.1f}% / {100 * c['free_held_out']:.1f}%)"
        )


def compact(results: dict) -> dict:
    """The results without the per-expression shares of the extra reaches (they repeat)."""
    return {
        k: {kk: vv for kk, vv in v.items() if k in METHODS_KEPT or kk != "per_expression"} for k, v in results.items()
    }


METHODS_KEPT = ("biharmonic",)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--methods", default="gaussian,geodesic,biharmonic")
    ap.add_argument("--no-ceiling", action="store_true", help="skip the fitted-weight ceilings")
    ap.add_argument("--no-retune", action="store_true", help="skip the sweep of the per-FP reach on the tuning half")
    ap.add_argument("--json", default=str(Path(__file__).resolve().parent / "results" / "authoring.json"))
    a = ap.parse_args(argv)
    methods = a.methods.split(",")
    try:
        ict = ict_narrow_face()
    except InputError as exc:
        print(f"ICT data not found ({exc}); nothing measured")
        return 0
    faces = {"ict": ict}
    mh = makehuman_head_skin()
    if mh is None:
        print("MakeHuman: anny wheel not found (.cache/anny/ or $FACERIG_ANNY_WHEEL); measured on the ICT face alone")
    else:
        faces["makehuman"] = mh
    tuning_groups = split_groups(*(f[2] for f in faces.values()))
    splits = {k: halves(f[2], tuning_groups) for k, f in faces.items()}
    extra = {"biharmonic, every FP alike": {}}
    if not a.no_retune:
        t0 = time.perf_counter()
        print("per-FP reach, swept on the tuning half of the expressions of every face:")
        retuned = retune_reach([(m, fp, d[splits[k]["tuning"]]) for k, (m, fp, _, d) in faces.items()])
        print(f"  ({time.perf_counter() - t0:.0f} s)")
        extra["biharmonic, reach retuned on the tuning half"] = retuned
    results = {}
    titles = {"ict": "ICT narrow face (cm)", "makehuman": "MakeHuman head skin, own face units (dm)"}
    for key, (mesh, fp, names, deltas) in faces.items():
        results[key] = measure(mesh, fp, names, deltas, methods, splits[key], not a.no_ceiling, extra)
        print()
        print_table(titles[key], mesh, names, results[key], methods)
    labels = methods + list(extra)
    print(f"\n{'share explained':<48}" + "".join(f"{k + ' ' + h:>22}" for k in results for h in ("tuning", "held out")))
    for m in labels:
        cells = "".join(
            f"{100 * results[k][m]['share_tuning']:>21.1f}%{100 * results[k][m]['share_held_out']:>21.1f}%"
            for k in results
        )
        print(f"{m:<48}{cells}")
    doc = {
        "benchmark": "authoring",
        "shipped_fp_reach": {n: list(v) for n, v in FP_REACH.items()},
        "split": {
            "seed": HELD_OUT_SEED,
            "tuning_groups": sorted(tuning_groups),
            "held_out": {k: [faces[k][2][i] for i in sp["held_out"]] for k, sp in splits.items()},
        },
        "retuned_fp_reach": {
            n: list(v) for n, v in extra.get("biharmonic, reach retuned on the tuning half", {}).items()
        },
        "failed_methods_count_as": "0 % explained",
        "faces": {k: compact(v) for k, v in results.items()},
    }
    options = {"methods": methods, "ceiling": not a.no_ceiling, "retune": not a.no_retune}
    out = write_result(a.json, doc, options)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
