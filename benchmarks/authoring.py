"""How much expression motion an authored rig can reproduce on its own face.

On the ICT Face Model neutral (the narrow face area) with the 20 standard feature points, for
each of the 53 ARKit expressions, fit one translation per FP joint (the root stays still) by
least squares to the expression's vertex motion, skinned by the authored weights. The share of
motion explained is ``1 - mean |residual| / mean |motion|`` (per-vertex Euclidean norms).

    python benchmarks/authoring.py [--methods gaussian,geodesic,biharmonic] [--no-ceiling] [--json out.json]

Besides the methods, two ceilings are printed (about a minute; ``--no-ceiling`` skips them):
weights *fitted to the measured expressions themselves* (non-negative, at most 8 influences
with the root, by alternating least squares), once restricted to the neighbourhood each FP's
authored weight may reach (the geodesic support of the ``biharmonic`` method) and once free.
No rig authored from the mesh alone can beat them, so they say how much of the gap between
the baseline and 100 % is open to any authoring at all.

A second face, a guard against fitting the first: the MakeHuman base mesh's head skin with its own ARKit-named face
units (the 51 of 52 that move the skin; the ``anny`` wheel, ``.cache/anny/`` or
``$FACERIG_ANNY_WHEEL``), measured the same way; skipped with a message when the wheel is absent. A change to the authoring is worth keeping
only when it helps on both faces.

Needs ``../shared/data/ict-facekit/ict_face_model.npz`` (or ``$FACERIG_SHARED``).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np
import scipy.sparse as sp

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from devkit.datasets import ict_face, ict_model, ict_model_path, ict_vertex_ids  # noqa: E402
from facerig.errors import InputError  # noqa: E402
from facerig.references.authoring import author_weights  # noqa: E402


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


def measure(mesh, fp, names, deltas, methods, ceiling=True):
    """Per-method shares on one face, the rank bound and (``ceiling``) the fitted ceilings."""
    diag = mesh.diagonal
    results = {}
    for method in methods:
        t0 = time.perf_counter()
        aw = author_weights(mesh, fp, method)
        dt = time.perf_counter() - t0
        motion, resid = reproduction(aw.weights, deltas)
        share = 1 - resid / np.maximum(motion, 1e-12)
        results[method] = {
            "share_explained": float(1 - resid.mean() / motion.mean()),
            "mean_share_per_expression": float(share.mean()),
            "mean_residual_pct_diag": float(100 * resid.mean() / diag),
            "mean_motion_pct_diag": float(100 * motion.mean() / diag),
            "seconds": dt,
            "per_expression": {n: float(s) for n, s in zip(names, share)},
        }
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
        "share_explained": float(1 - np.linalg.norm(res, axis=2).mean() / motion.mean()),
    }
    if ceiling:
        start = author_weights(mesh, fp, "biharmonic", max_influences=len(fp) + 1).weights
        local = np.asarray(start.todense())[:, 1:] > 0
        results["fitted_ceiling"] = {
            "local": fitted_ceiling(start, deltas, support=local),
            "free": fitted_ceiling(start, deltas),
        }
    return results


def print_table(title, mesh, names, results, methods):
    print(f"{title}: {mesh.n_vertices} vertices, diagonal {mesh.diagonal:.2f}, {len(names)} expressions")
    print(f"{'expression':<22}" + "".join(f"{m:>12}" for m in methods))
    for n in names:
        print(f"{n:<22}" + "".join(f"{100 * results[m]['per_expression'][n]:>11.1f}%" for m in methods))
    print("-" * (22 + 12 * len(methods)))
    for key, label in (("share_explained", "share explained"), ("mean_share_per_expression", "mean per expr.")):
        print(f"{label:<22}" + "".join(f"{100 * results[m][key]:>11.1f}%" for m in methods))
    print(f"{'residual % diag':<22}" + "".join(f"{results[m]['mean_residual_pct_diag']:>11.3f}%" for m in methods))
    print(f"{'motion % diag':<22}" + "".join(f"{results[m]['mean_motion_pct_diag']:>11.3f}%" for m in methods))
    print(f"{'authoring seconds':<22}" + "".join(f"{results[m]['seconds']:>12.2f}" for m in methods))
    rank = results["rank_bound"]["joints"]
    print(
        f"limit of any {rank}-joint translation rig (rank-{rank} approximation): "
        f"{100 * results['rank_bound']['share_explained']:.1f}% explained"
    )
    if "fitted_ceiling" in results:
        c = results["fitted_ceiling"]
        print(
            f"weights fitted to these expressions (<= 8 influences): {100 * c['local']:.1f}% explained "
            f"within the authored supports, {100 * c['free']:.1f}% anywhere"
        )


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--methods", default="gaussian,geodesic,biharmonic")
    ap.add_argument("--no-ceiling", action="store_true", help="skip the fitted-weight ceilings")
    ap.add_argument("--json", default="benchmarks/results/authoring.json")
    a = ap.parse_args(argv)
    methods = a.methods.split(",")
    try:
        mesh, fp, names, deltas = ict_narrow_face()
    except InputError as exc:
        print(f"ICT data not found ({exc}); nothing measured")
        return 0
    # the ICT results stay at the top level of the JSON, the held-out face under "makehuman"
    results = measure(mesh, fp, names, deltas, methods, ceiling=not a.no_ceiling)
    print_table("ICT narrow face (cm)", mesh, names, results, methods)
    mh = makehuman_head_skin()
    if mh is None:
        print("\nMakeHuman: anny wheel not found (.cache/anny/ or $FACERIG_ANNY_WHEEL); held-out face skipped")
    else:
        print()
        results["makehuman"] = measure(*mh, methods, ceiling=not a.no_ceiling)
        print_table("MakeHuman head skin, own face units (dm)", mh[0], mh[2], results["makehuman"], methods)
        print()
        print(f"{'share explained':<22}" + "".join(f"{m:>12}" for m in methods))
        for label, r in (("ICT", results), ("MakeHuman", results["makehuman"])):
            print(f"{label:<22}" + "".join(f"{100 * r[m]['share_explained']:>11.1f}%" for m in methods))
    out = Path(a.json)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(results, indent=1) + "\n")
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
