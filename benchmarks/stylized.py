"""Stylized heads and the confidence calibration.

A labelled corpus (``devkit.corpus``): ICT identities and caricatures (identity weights
tripled), MakeHuman heads and exaggerated ones (modifiers pushed 2.5 times further, then the
cartoon warp), the built-in cartoon re-meshed, and procedural creatures (ears wider than the
face, a snout, a ball nose, a monkey-like muzzle), each with its 20 true feature points (FP).
Every face is rigged as a user would (``--reference auto``, default options) frontal and under
a seeded random rotation; for the calibration also with a wrong pose given on purpose (the
back of the head: ``facing=-z``; upside down: ``up=-y``), which must never pass silently,
and shapes that are not faces (:data:`NON_FACES`, random blobs, a body without its head, a
turned cube), which must be refused.

Tables: the mean FP error (% of the bounding-box diagonal) per kind, frontal and rotated; the
confidence calibration: the correlation of the confidence with the error (per rig and per FP),
and the error of the rigs it passes, warns about and refuses. A rig that fails (an error, not
a refusal by the confidence) stays in the per-kind means as its bounding-box baseline (what no
registration gives); ``failed`` says how many there were.

Usage::

    python benchmarks/stylized.py                      # 2 faces per kind, seed 1 (reported)
    python benchmarks/stylized.py --quick              # 1 face per kind
    python benchmarks/stylized.py --seed 0 --calibrate # the tuning set: fit the model's coefficients
    python benchmarks/stylized.py --rescore run.json   # an earlier run's rigs, today's confidence
    python benchmarks/stylized.py --seed 0 --kinds "" --no-calibration --accuracy-targets 6 --json acc0.json
    python benchmarks/stylized.py --calibrate-on s0.json s2.json acc0.json   # fit on runs together

Seeds: 0, 2 and 3 are the tuning sets (``--calibrate`` fits ``facerig.confidence.COEFFICIENTS``
and the pose confidence on one run, ``--calibrate-on`` on several together), 1 (the default)
the reported one. ``--accuracy-targets`` adds the accuracy benchmark's targets of the seed
(``benchmarks/accuracy.py``: re-meshed ICT face crops and whole heads) rigged from the built-in
human and the whole-head ICT reference, the rigs its refusals come from. Runs against whatever facerig is
installed (an older one too: the "before" columns), prints tables and writes JSON.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from dataclasses import fields
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks.common import bbox_feature_points, mean_counting_failures, mean_error  # noqa: E402
from devkit.corpus import KINDS, labelled, posed  # noqa: E402
from facerig.conventions import FP_NAMES  # noqa: E402
from facerig.io.atomic import atomic_write_text  # noqa: E402

#: A rig is wrong when its mean FP error exceeds this (% of the diagonal): visibly off.
WRONG_PCT = 4.0


def _options() -> set:
    from facerig.options import RigOptions

    return {f.name for f in fields(RigOptions)}


def choose(target, references: dict):
    """The reference ``--reference auto`` takes for ``target``."""
    from facerig.references.registry import resolve_reference

    try:
        from facerig.method.headpose import posed_target

        return resolve_reference("auto", posed_target(target), facing="+z", up="+y")[0]
    except ImportError:  # before automatic poses
        return resolve_reference("auto", target)[0]


def rig_one(face, reference, variant: str, resolution: int, keep_points: bool = False) -> dict:
    """One rig of ``face`` and its measures (``keep_points``: its feature points and pose too,
    to label a mesh that has no truth by it)."""
    from facerig import rig_face

    kw = {"resolution": resolution}
    known = _options()
    if "min_confidence" in known:
        kw["min_confidence"] = 0.0
    if variant == "back":
        kw.update(facing="-z", up="+y")
    elif variant == "upside_down":
        kw.update(facing="+z", up="-y")
    row = {"name": face.name, "kind": face.kind, "variant": variant, "reference": reference.name}
    if face.truth:
        row["baseline_pct"] = mean_error(bbox_feature_points(face.mesh, reference), face.truth, face.mesh.diagonal)
    t0 = time.perf_counter()
    try:
        result = rig_face(face.mesh, reference, **kw)
    except Exception as exc:
        row["error"] = f"{type(exc).__name__}: {exc}"
        return row
    if keep_points:
        row["feature_points"] = {n: np.asarray(p, dtype=np.float64) for n, p in result.feature_points.items()}
        row["rotation"] = np.asarray(result.rotation, dtype=np.float64)
    if not face.truth:
        row.update(seconds=time.perf_counter() - t0, warnings=list(result.warnings), **_confidence_fields(result))
        return row
    diag = face.mesh.diagonal
    err = {n: float(np.linalg.norm(np.asarray(result.feature_points[n]) - face.truth[n]) / diag) for n in FP_NAMES}
    row.update(
        seconds=time.perf_counter() - t0,
        mean_pct=100 * float(np.mean(list(err.values()))),
        fp_error=err,
        warnings=list(result.warnings),
    )
    conf = getattr(result, "confidence", None)
    if conf is not None:
        from facerig.method.orient import rotation_angle

        row.update(_confidence_fields(result), rotation_error_deg=rotation_angle(result.rotation, face.rotation))
    return row


def _confidence_fields(result) -> dict:
    conf = result.confidence
    return dict(
        confidence=conf.overall,
        pose_confidence=conf.pose,
        fp_confidence=dict(conf.feature_points),
        signals={n: {k: float(v) for k, v in s.items()} for n, s in conf.signals.items()},
        pose_margin=result.pose.margin,
        pose_signals={k: float(v) for k, v in getattr(conf, "pose_signals", {}).items()},
    )


def corpus(seed: int, per_kind: int, kinds=KINDS):
    from devkit.datasets import ict_model, ict_model_path

    model = ict_model(ict_model_path(__file__))
    try:
        from devkit.helpers import anny_wheel

        wheel = anny_wheel()
    except Exception:
        wheel = None
    out = []
    for kind in kinds:
        if kind.startswith("makehuman") and wheel is None:
            continue
        out += [labelled(kind, seed, i, model=model, wheel=wheel) for i in range(per_kind)]
    return out


#: The non-faces of the calibration (``benchmarks/face_detection.py``), beside a torso without
#: its head: none may pass, and the overall model is fitted to refuse them.
NON_FACES = ("sphere", "ellipsoid", "cube", "box", "capsule", "cylinder", "teapot-like")
NON_FACE_BLOBS = 2


def non_faces(seed: int) -> list:
    """Meshes that are not faces, as ``(name, mesh)``: :data:`NON_FACES`, random blobs, a
    procedural body without its head, and the cube turned at random (the pose search sees
    every side of it)."""
    import importlib.util

    from devkit.corpus import LabelledFace, procedural_body
    from devkit.procedural import procedural_head
    from facerig.mesh import FaceMesh

    spec = importlib.util.spec_from_file_location("face_detection", Path(__file__).with_name("face_detection.py"))
    fd = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(fd)
    shapes = dict((name, mesh) for _, name, mesh in fd.non_faces(seed))
    blobs = [n for n in shapes if n.startswith("random blob")][:NON_FACE_BLOBS]
    out = [(n, shapes[n]) for n in (*NON_FACES, *blobs)]
    parts = procedural_body(procedural_head(seed, "human", subdivisions=4)[0], seed)
    offsets = np.cumsum([0] + [len(v) for _, v, _ in parts])[:-1]
    torso = FaceMesh(
        np.concatenate([v for _, v, _ in parts]),
        np.concatenate([t + o for (_, _, t), o in zip(parts, offsets)]),
        source="a body without its head",
    )
    out.append(("body without head", torso))
    cube = LabelledFace("non-face", "cube", shapes["cube"], {})
    out.append(("cube, turned", posed(cube, seed).mesh))
    return out


def rig_non_face(name: str, mesh, reference, resolution: int) -> dict:
    """A non-face rigged as a face would be (every threshold off): its confidence, or the
    refusal (``no face found``)."""
    from facerig import rig_face

    row = {"name": name, "kind": "non-face", "variant": "non-face", "reference": reference.name}
    kw = {"resolution": resolution}
    if "min_confidence" in _options():
        kw["min_confidence"] = 0.0
    try:
        result = rig_face(mesh, reference, **kw)
    except Exception as exc:
        row["error"] = f"{type(exc).__name__}: {exc}"
        return row
    row.update(_confidence_fields(result))
    return row


#: The accuracy benchmark's references (``benchmarks/accuracy.py``) whose rigs of its targets
#: join the calibration (``--accuracy-targets``): the built-in human and the whole-head ICT
#: neutral, each onto face crops and whole heads.
ACCURACY_REFERENCES = ("human", "ict-whole")


def accuracy_targets(seed: int, n) -> list:
    """The first ``n`` targets of the accuracy benchmark's set of ``seed`` (re-meshed, scaled,
    translated ICT identities, face crops and whole heads, some with expressions), or those
    of the indices ``n`` when a sequence, as :class:`devkit.corpus.LabelledFace` of kind
    ``accuracy``."""
    from benchmarks.accuracy import make_target
    from devkit.corpus import LabelledFace
    from devkit.datasets import ict_model, ict_model_path

    model = ict_model(ict_model_path(__file__))
    out = []
    for i in range(n) if isinstance(n, int) else n:
        t = make_target(model, seed, i)
        out.append(LabelledFace("accuracy", f"accuracy-{seed}-{i} ({t.crop})", t.mesh, t.truth))
    return out


def accuracy_reference(name: str):
    from devkit.datasets import ict_model, ict_model_path, ict_reference
    from facerig.references.registry import load_reference

    if name.startswith("ict-"):
        return ict_reference(ict_model(ict_model_path(__file__)), name[4:])
    return load_reference(name)


def run(
    seed: int,
    per_kind: int,
    resolution: int,
    calibration: bool,
    kinds=KINDS,
    log=print,
    accuracy=0,
    accuracy_references=ACCURACY_REFERENCES,
) -> list[dict]:
    from facerig.references.registry import load_reference

    references = {n: load_reference(n) for n in ("human", "cartoon")}
    rows = []
    if accuracy:
        refs = [accuracy_reference(n) for n in accuracy_references]
        for face in accuracy_targets(seed, accuracy):
            for reference in refs:
                row = rig_one(face, reference, "frontal", resolution)
                rows.append(row)
                log(
                    f"  {face.name:<32} {reference.name:<12} {row.get('mean_pct', float('nan')):6.2f} % conf {row.get('confidence', float('nan')):.3f}"
                )
    if calibration:
        for name, mesh in non_faces(seed):
            row = rig_non_face(name, mesh, references["human"], resolution)
            rows.append(row)
            log(f"  {name:<32} {'non-face':<12} conf {row.get('confidence', float('nan')):.2f} {row.get('error', '')}")
    for k, face in enumerate(corpus(seed, per_kind, kinds)):
        turned = posed(face, seed * 1000 + k)
        ref = choose(face.mesh, references)
        ref_turned = choose(turned.mesh, references)
        variants = [("frontal", face, ref), ("rotated", turned, ref_turned)]
        if calibration:
            variants += [("back", face, ref), ("upside_down", face, ref)]
        for variant, target, reference in variants:
            row = rig_one(target, reference, variant, resolution)
            rows.append(row)
            log(
                f"  {face.name:<32} {variant:<12} {row.get('mean_pct', float('nan')):6.2f} % conf {row.get('confidence', float('nan')):.2f}"
            )
    return rows


def per_kind_table(rows: list[dict]) -> dict:
    table = {}
    for kind in dict.fromkeys(r["kind"] for r in rows if r["kind"] != "non-face"):
        cell = {}
        for variant in ("frontal", "rotated"):
            sel = [r for r in rows if r["kind"] == kind and r["variant"] == variant]
            ok = [r for r in sel if "error" not in r]
            cell[variant] = {
                "n": len(sel),
                "failed": len(sel) - len(ok),
                "mean_pct": mean_counting_failures(sel),
                "worst_pct": float(max(r.get("mean_pct", r["baseline_pct"]) for r in sel)) if sel else None,
                "confidence": float(np.mean([r["confidence"] for r in ok])) if ok and "confidence" in ok[0] else None,
            }
        table[kind] = cell
    return table


def print_kinds(table: dict) -> None:
    print(f"\n{'kind':<24} {'frontal%':>9} {'worst':>7} {'conf':>5}   {'rotated%':>9} {'worst':>7} {'conf':>5}")
    for kind, cell in table.items():
        parts = []
        for v in ("frontal", "rotated"):
            c = cell[v]
            m = "-" if c["mean_pct"] is None else f"{c['mean_pct']:.2f}"
            w = "-" if c["worst_pct"] is None else f"{c['worst_pct']:.2f}"
            f = "-" if c["confidence"] is None else f"{c['confidence']:.2f}"
            parts.append(f"{m:>9} {w:>7} {f:>5}" + (f" ({c['failed']} failed)" if c["failed"] else ""))
        print(f"{kind:<24} {parts[0]}   {parts[1]}")


def _spearman(a, b) -> float:
    ra = np.argsort(np.argsort(a))
    rb = np.argsort(np.argsort(b))
    return float(np.corrcoef(ra, rb)[0, 1])


def wrongly_posed(row: dict) -> bool:
    """A back-of-the-head or upside-down rig, or a rotated one whose pose was found more than 20
    degrees off and that is wrong (:data:`WRONG_PCT`)."""
    turned = row.get("rotation_error_deg", 0.0) > 20.0 and row.get("mean_pct", 0.0) > WRONG_PCT
    return row["variant"] in ("back", "upside_down") or turned


def calibration_table(rows: list[dict]) -> dict:
    """How well the confidence predicts the error, and what the thresholds pass and refuse."""
    ok = [r for r in rows if "error" not in r and "confidence" in r and r["kind"] != "non-face"]
    if not ok:
        return {}
    from facerig.confidence import MIN_CONFIDENCE, WARN_CONFIDENCE

    odd = [r for r in rows if r["kind"] == "non-face"]
    odd_conf = np.array([r["confidence"] for r in odd if "confidence" in r])

    conf = np.array([r["confidence"] for r in ok])
    err = np.array([r["mean_pct"] for r in ok])
    fp_conf = np.array([r["fp_confidence"][n] for r in ok for n in FP_NAMES])
    fp_err = np.array([r["fp_error"][n] for r in ok for n in FP_NAMES]) * 100
    refused = conf < MIN_CONFIDENCE
    warned = (conf >= MIN_CONFIDENCE) & (conf < WARN_CONFIDENCE)
    passed = conf >= WARN_CONFIDENCE
    wrong = err > WRONG_PCT
    wrong_pose = np.array([wrongly_posed(r) for r in ok])

    def group(mask):
        return {
            "n": int(mask.sum()),
            "mean_pct": float(err[mask].mean()) if mask.any() else None,
            "wrong": int((mask & wrong).sum()),
        }

    return {
        "rigs": len(ok),
        "spearman_rig": _spearman(conf, -err),
        "pearson_rig_log": float(np.corrcoef(conf, -np.log(err))[0, 1]),
        "spearman_fp": _spearman(fp_conf, -fp_err),
        "min_confidence": MIN_CONFIDENCE,
        "warn_confidence": WARN_CONFIDENCE,
        "passed": group(passed),
        "warned": group(warned),
        "refused": group(refused),
        "wrong_rigs": int(wrong.sum()),
        "wrong_passed_silently": int((wrong & passed).sum()),
        "wrong_pose_rigs": int(wrong_pose.sum()),
        "wrong_pose_passed_silently": int((wrong_pose & passed).sum()),
        "good_refused": int((~wrong & refused).sum()),
        "non_faces": len(odd),
        "non_faces_no_face_found": len(odd) - len(odd_conf),
        "non_faces_not_refused": int((odd_conf >= MIN_CONFIDENCE).sum()),
        "non_faces_passed_silently": int((odd_conf >= WARN_CONFIDENCE).sum()),
        "non_face_confidence_max": float(odd_conf.max()) if len(odd_conf) else None,
        "back_confidence_max": float(conf[wrong_pose].max()) if wrong_pose.any() else None,
    }


def print_calibration(c: dict) -> None:
    if not c:
        print("\n(no confidence: this facerig has none)")
        return
    print(f"\nconfidence calibration over {c['rigs']} rigs (a rig is wrong above {WRONG_PCT} % mean FP error)")
    print(
        f"  Spearman(confidence, -error): per rig {c['spearman_rig']:.2f}, per FP {c['spearman_fp']:.2f}; "
        f"Pearson(confidence, -log error) per rig {c['pearson_rig_log']:.2f}"
    )
    for k, label in (
        ("passed", f">= {c['warn_confidence']}"),
        ("warned", "between"),
        ("refused", f"< {c['min_confidence']}"),
    ):
        g = c[k]
        m = "-" if g["mean_pct"] is None else f"{g['mean_pct']:.2f} %"
        print(f"  {k:<8} ({label:>7}): {g['n']:>4} rigs, mean error {m}, {g['wrong']} wrong")
    print(
        f"  wrong rigs {c['wrong_rigs']}, passed silently {c['wrong_passed_silently']}; wrong-pose rigs "
        f"{c['wrong_pose_rigs']}, passed silently {c['wrong_pose_passed_silently']}; good rigs refused {c['good_refused']}"
    )
    if c.get("non_faces"):
        top = c["non_face_confidence_max"]
        print(
            f"  non-faces {c['non_faces']}: no face found {c['non_faces_no_face_found']}, not refused "
            f"{c['non_faces_not_refused']}, passed silently {c['non_faces_passed_silently']}; highest confidence "
            + ("-" if top is None else f"{top:.3f}")
        )


def _irls(x: np.ndarray, y: np.ndarray, ridge: float = 1e-2, iterations: int = 50) -> np.ndarray:
    """Logistic regression (intercept first) by iteratively reweighted least squares."""
    a = np.column_stack([np.ones(len(x)), x])
    w = np.zeros(a.shape[1])
    for _ in range(iterations):
        p = 1.0 / (1.0 + np.exp(-np.clip(a @ w, -30, 30)))
        s = p * (1 - p) + 1e-9
        h = a.T @ (a * s[:, None]) + ridge * np.eye(len(w))
        step = np.linalg.solve(h, a.T @ (y - p) - ridge * w)
        w += step
        if np.abs(step).max() < 1e-8:
            break
    return w


def _pose_confidence(margin, pose: dict | None) -> float:
    if margin is None or pose is None or not pose.get("CONFIDENCE_SCALE"):
        return 1.0
    return float(1.0 / (1.0 + np.exp(-(margin - pose["CONFIDENCE_MARGIN"]) / pose["CONFIDENCE_SCALE"])))


def fit(rows: list[dict], keep_fp_model: bool = False) -> dict:
    """The coefficients of the FP model, of the pose confidence and of the overall model (a
    logistic model of :func:`facerig.confidence.rig_features`, the installed pose confidence
    multiplying it, to a rig's mean FP error under :data:`WRONG_PCT`, non-faces never good),
    fitted on ``rows`` (in that order: each on the one before), and the thresholds they
    suggest. ``keep_fp_model``: the installed FP model is kept and only the other two are
    fitted."""
    from facerig.confidence import COEFFICIENTS, GOOD_ERROR, SCALES, SIGNALS, logistic

    def logit(p):
        p = np.clip(np.asarray(p, dtype=np.float64), 1e-6, 1 - 1e-6)
        return np.log(p / (1 - p))

    odd = [r for r in rows if "error" not in r and "signals" in r and r["kind"] == "non-face"]
    ok = [r for r in rows if "error" not in r and "signals" in r and r["kind"] != "non-face"]
    x = np.array([[r["signals"][n][k] / s for k, s in zip(SIGNALS, SCALES)] for r in ok for n in FP_NAMES])
    y = np.array([r["fp_error"][n] < GOOD_ERROR for r in ok for n in FP_NAMES], dtype=float)
    coef = np.asarray(COEFFICIENTS) if keep_fp_model else _irls(x, y)
    margins = [(r["pose_margin"], r["rotation_error_deg"] < 20) for r in ok if r.get("pose_margin") is not None]
    pose = None
    if margins:
        m = np.array([[a] for a, _ in margins])
        t = np.array([b for _, b in margins], dtype=float)
        w = _irls(m / 0.04, t)
        # 1 / (1 + exp(-(w0 + w1 m / 0.04))) = 1 / (1 + exp(-(m - c) / s))
        scale = 0.04 / w[1] if w[1] > 0 else None
        pose = {"CONFIDENCE_MARGIN": float(-w[0] * scale) if scale else None, "CONFIDENCE_SCALE": scale}
    # the overall model also learns from the non-faces (never good): without them it let a cube
    # through. Its inputs are facerig.confidence.rig_features: the logits of the mean FP and of
    # the installed pose confidence, and the pose signals the rig recorded.
    from facerig.confidence import rig_features
    from facerig.method.pose import pose_confidence

    every = ok + odd
    x_all = np.array([[r["signals"][n][k] / s for k, s in zip(SIGNALS, SCALES)] for r in every for n in FP_NAMES])
    fp_mean = np.array(
        [np.mean(logistic(x_all[i * len(FP_NAMES) : (i + 1) * len(FP_NAMES)], coef)) for i in range(len(every))]
    )
    features = np.array([rig_features(f, _pose_signals(r)) for f, r in zip(fp_mean, every)])
    good = np.array([r["mean_pct"] < WRONG_PCT for r in ok] + [False] * len(odd), dtype=float)
    rig = _irls(features, good)
    overall = logistic(features, rig) * np.array([pose_confidence(r.get("pose_margin")) for r in every])
    # the thresholds: warn above the most confident back-of-the-head, upside-down, non-face or
    # wrongly turned rig (none passes silently), refuse below the least confident good one (none is refused), each
    # with a margin of a quarter
    posed_wrong = np.array([r["variant"] == "non-face" or wrongly_posed(r) for r in every])
    wrong_top = float(overall[posed_wrong].max()) if posed_wrong.any() else 0.0
    good_low = float(overall[good == 1].min()) if (good == 1).any() else 1.0
    return {
        "thresholds": {
            "warn_above_wrong_pose": round(1.25 * wrong_top, 3),
            "refuse_below_good": round(0.75 * good_low, 3),
        },
        "COEFFICIENTS": [round(float(c), 3) for c in coef],
        "pose": None if pose is None else {k: round(float(v), 4) for k, v in pose.items() if v is not None},
        "RIG_COEFFICIENTS": [round(float(c), 3) for c in rig],
        "fp_rows": int(len(y)),
        "fp_good_fraction": float(y.mean()),
        "rigs": len(ok),
        "non_faces": len(odd),
        "good_rig_fraction": float(good[: len(ok)].mean()),
    }


def _pose_signals(row: dict) -> dict:
    """The row's pose signals; ``given`` (the axes given) read from its variant when the run did
    not record it (the back-of-the-head and upside-down rigs have their axes given)."""
    ps = dict(row.get("pose_signals") or {})
    ps.setdefault("given", 1.0 if row.get("variant") in ("back", "upside_down") else 0.0)
    return ps


def rescored(rows: list[dict]) -> list[dict]:
    """``rows`` with their confidences recomputed from their signals and pose margins by the
    installed facerig's models (its coefficients and the pose confidence), as a rig would now
    report them: a new calibration is measured on a run without rigging again."""
    from facerig.confidence import rig_confidence
    from facerig.method.pose import pose_confidence

    out = []
    for r in rows:
        if "error" in r or "signals" not in r:
            out.append(r)
            continue
        c = rig_confidence(r["signals"], pose_confidence(r.get("pose_margin")), pose_signals=_pose_signals(r))
        out.append({**r, "confidence": c.overall, "pose_confidence": c.pose, "fp_confidence": dict(c.feature_points)})
    return out


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--per-kind", type=int, default=2, help="faces per kind (default 2)")
    parser.add_argument("--seed", type=int, default=1, help="seed of the corpus (default 1, reported; 0 tunes)")
    parser.add_argument("--resolution", type=int, default=512)
    parser.add_argument("--quick", action="store_true", help="one face per kind")
    parser.add_argument("--kinds", default=",".join(KINDS), help="comma-separated kinds (default: all)")
    parser.add_argument("--no-calibration", action="store_true", help="skip the wrong-pose rigs")
    parser.add_argument(
        "--accuracy-targets",
        type=lambda t: [int(i) for i in t.split(",")] if "," in t else int(t),
        default=0,
        metavar="N|I,J,...",
        help="also rig the first N targets of benchmarks/accuracy.py's set of this seed (or those of these "
        "indices) from its references",
    )
    parser.add_argument(
        "--accuracy-references",
        default=",".join(ACCURACY_REFERENCES),
        help=f"with --accuracy-targets: comma-separated references (default {','.join(ACCURACY_REFERENCES)})",
    )
    parser.add_argument("--calibrate", action="store_true", help="fit the confidence model on this set and print it")
    parser.add_argument("--json", type=Path, default=Path(__file__).resolve().parent / "results" / "stylized.json")
    parser.add_argument(
        "--keep-fp-model", action="store_true", help="with --calibrate: fit the pose and overall models only"
    )
    parser.add_argument(
        "--calibrate-on",
        type=Path,
        nargs="+",
        metavar="RUN",
        help="no rigging: fit the confidence model on the rows of these earlier runs (their JSON) together",
    )
    parser.add_argument(
        "--rescore",
        type=Path,
        help="no rigging: the rows of this earlier run (its JSON), their confidences recomputed by the installed models",
    )
    args = parser.parse_args(argv)
    per = 1 if args.quick else args.per_kind
    kinds = tuple(k for k in args.kinds.split(",") if k)

    def log(msg):
        print(msg, file=sys.stderr, flush=True)

    if args.calibrate_on:
        rows = [r for run_json in args.calibrate_on for r in json.loads(run_json.read_text())["rows"]]
        fitted = fit(rows, args.keep_fp_model)
        print(json.dumps({"runs": [str(p) for p in args.calibrate_on], "fit": fitted}))
        return 0
    if args.rescore is not None:
        earlier = json.loads(args.rescore.read_text())
        args.seed, per = earlier["seed"], earlier["per_kind"]
        rows = rescored(earlier["rows"])
    else:
        rows = run(
            args.seed,
            per,
            args.resolution,
            not args.no_calibration,
            kinds,
            log,
            args.accuracy_targets,
            tuple(n for n in args.accuracy_references.split(",") if n),
        )
    table = per_kind_table(rows)
    print_kinds(table)
    calib = calibration_table(rows)
    print_calibration(calib)
    out = {
        "benchmark": "stylized",
        "seed": args.seed,
        "per_kind": per,
        "accuracy_targets": args.accuracy_targets,
        "kinds": table,
        "calibration": calib,
        "rows": rows,
    }
    if args.calibrate:
        out["fit"] = fit(rows, args.keep_fp_model)
        print("\nfitted on this set:", json.dumps(out["fit"]))
    atomic_write_text(args.json, json.dumps(out, indent=1) + "\n")
    print(f"\nwrote {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
