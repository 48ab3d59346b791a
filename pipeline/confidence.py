"""How much to trust a rig: a confidence per feature point and overall, and the refusal rule.

Each feature point (FP) gets signals of how well the registration supports it
(:func:`feature_point_signals`):

``agree``
    1 when the FP lands on surface of the same kind (concave or convex) as on the reference,
    else 0 (:func:`facerig.method.register.feature_point_agreement`, per point);
``gap``
    the distance (normalised image units) from the FP to the nearest landmark on the surface:
    a FP far from every landmark is interpolated, not registered;
``loo``
    the leave-one-out residual of the 2D warp at the landmarks around the FP (each landmark
    predicted from all the others, weighted by nearness): a warp that needs every landmark to
    hold is unsure;
``symmetry``
    how far the FP is from the mirror image of its left/right twin across the target's
    symmetry plane (a centre FP: from the plane), over the face width;
``relief``
    how differently deep the two faces are around the FP once registered, less their overall
    depth offset (over the window; kept in the signals for the record);
``relief_local``
    the same less the FP's own median depth difference instead: how differently *shaped* the
    faces are about the FP. A face whose nose stands out further than the reference's, well
    registered, differs in ``relief`` at every FP but not in ``relief_local``.

A logistic model of ``agree``, ``gap``, ``loo``, ``symmetry`` and ``relief_local``
(:data:`SIGNALS`), fitted on labelled corpora (``benchmarks/stylized.py --calibrate-on``: ICT
identities, MakeHuman and procedural heads, rotated and stylized, back-of-the-head and
upside-down) to the probability that the FP lies within :data:`GOOD_ERROR` of its true place,
gives the FP's confidence.

The overall confidence is the pose confidence (:class:`facerig.method.pose.Pose`: how clearly
the kept frame beat the frames turned away from it, its prior included) times a logistic model
(:data:`RIG_COEFFICIENTS`) of the mean FP confidence and, when the axes were given, of the pose
search's margin without the prior (:func:`pose_signals`, :func:`rig_features`): nothing but
the registration vouches for given axes, and a given frame that registers worse than a frame
turned away from it (``--facing=-z`` on a face that looks along +z) is doubtful however well
its feature points seem placed. :func:`check_confidence` turns the overall confidence into a
refusal or a warning; it is the one rule every command shares.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from facerig.errors import InputError

#: Below this overall confidence a rig is refused (``RigOptions.min_confidence``). On the tuning
#: rigs (see :data:`COEFFICIENTS`) the least confident good one (mean FP error under 4 %, a
#: rotated ogre-like creature found with pose confidence 0.19) is at 0.031; a quarter under it
#: is 0.023.
MIN_CONFIDENCE = 0.02
#: Below this one it is kept with a warning (``RigOptions.warn_confidence``): above every
#: tuning rig that is wrong (mean FP error over 4 %: the most confident, 0.72, a frontal
#: ogre-like creature 5.4 % off, its lower face misregistered), back-of-the-head, upside-down or
#: turned wrong (the most confident 0.27), or not a face (0.01).
WARN_CONFIDENCE = 0.75
#: The FP error (fraction of the target's bounding-box diagonal) the model was fitted to stay
#: within.
GOOD_ERROR = 0.03
#: Signals, their scales and the logistic model's coefficients (intercept first), fitted by
#: ``benchmarks/stylized.py --calibrate-on`` on 70 tuning rigs and 3 non-faces together: the
#: stylized seeds 0 and 2 (``--quick --resolution 256``: one face a kind, frontal, turned at
#: random, back of the head and upside down, and the non-faces). Seed 3 and the accuracy
#: benchmark's tuning seed 0 check it, not fitted on.
SIGNALS = ("agree", "gap", "loo", "symmetry", "relief_local")
SCALES = (1.0, 0.05, 0.02, 0.05, 0.02)
COEFFICIENTS = (1.18, 0.542, -0.289, -0.692, -1.758, -1.038)
#: The overall model: ``None``, the mean FP confidence times the pose confidence; else the
#: coefficients (intercept first) of a logistic model of :func:`rig_features`
#: (:data:`RIG_SIGNALS`) that the pose confidence multiplies, fitted by the same
#: ``--calibrate-on`` to the probability that a rig's mean FP error is under 4 % of the
#: diagonal, non-faces counted as never good.
RIG_COEFFICIENTS: tuple | None = (1.496, 2.395, 10.02)
#: The overall model's inputs (:func:`rig_features`).
RIG_SIGNALS = ("fp", "given_margin")
#: FP pairs mirrored into each other by the symmetry signal.
TWINS_SUFFIX = ("_r", "_l")


@dataclass(frozen=True)
class Confidence:
    """A rig's confidence.

    Attributes
    ----------
    overall : float
        0..1; the refusal and the warning read this.
    feature_points : dict of str to float
        0..1 per feature point: the probability, as calibrated, that it lies within
        :data:`GOOD_ERROR` of the diagonal of where it belongs.
    pose : float
        The pose's own confidence (1 when nothing was searched).
    signals : dict of str to dict
        The raw signals of each FP (:func:`feature_point_signals`), for calibration.
    pose_signals : dict of str to float
        The rig's pose signals (:func:`pose_signals`).
    """

    overall: float
    feature_points: dict = field(default_factory=dict)
    pose: float = 1.0
    signals: dict = field(default_factory=dict, repr=False, compare=False)
    pose_signals: dict = field(default_factory=dict, repr=False, compare=False)

    def as_dict(self) -> dict:
        """The ``confidence`` of the rig report."""
        return {
            "overall": float(self.overall),
            "pose": float(self.pose),
            "feature_points": {k: float(v) for k, v in self.feature_points.items()},
            "pose_signals": {k: float(v) for k, v in self.pose_signals.items()},
        }


class RigRefused(InputError):
    """The rig was not good enough to keep (exit 2 on the command line)."""


def twin(name: str) -> str | None:
    """The left/right twin of a FP name (``eye_outer_r`` -> ``eye_outer_l``), or None."""
    r, l = TWINS_SUFFIX
    if name.endswith(r):
        return name[: -len(r)] + l
    if name.endswith(l):
        return name[: -len(l)] + r
    return None


def _loo_residuals(source_uv: np.ndarray, target_uv: np.ndarray, smoothing: float) -> np.ndarray:
    """The leave-one-out residual of the 2D warp at each landmark (normalised units): the
    thin-plate spline with a linear part, as :func:`facerig.method.register.warp_2d`, by
    Rippa's closed form (``c_k / (M^-1)_kk`` of the spline's system ``M``)."""
    n = len(source_uv)
    if n < 8:
        return np.full(n, 0.1)
    r = np.linalg.norm(source_uv[:, None] - source_uv[None], axis=2)
    with np.errstate(divide="ignore", invalid="ignore"):
        k = np.where(r > 0, r**2 * np.log(r), 0.0)
    p = np.column_stack([np.ones(n), source_uv])
    m = np.zeros((n + 3, n + 3))
    m[:n, :n] = k + smoothing * np.eye(n)
    m[:n, n:] = p
    m[n:, :n] = p.T
    try:
        inv = np.linalg.inv(m)
    except np.linalg.LinAlgError:
        return np.full(n, 0.1)
    rhs = np.vstack([target_uv, np.zeros((3, 2))])
    coef = inv @ rhs
    diag = np.diag(inv)[:n]
    with np.errstate(divide="ignore", invalid="ignore"):
        err = np.linalg.norm(coef[:n] / diag[:, None], axis=1)
    return np.where(np.isfinite(err), np.minimum(err, 1.0), 1.0)


def feature_point_signals(src, tgt, pairs, source_uv, names, target_points, symmetry=None, smoothing=1e-4) -> dict:
    """The signals of each FP (see the module's docstring): ``{name: {signal: value}}``.

    ``source_uv`` are the reference's FP in its image, ``target_points`` the transferred FP
    (target mesh coordinates), ``symmetry`` the target's :class:`facerig.method.pose.SymmetryPlane`.
    """
    from facerig.method.register import shape_image, warp_2d

    source_uv = np.asarray(source_uv, dtype=np.float64).reshape(-1, 2)
    forward = warp_2d(pairs.source_2d, pairs.target_2d, smoothing)
    moved = forward(source_uv)
    shape_s, shape_t = shape_image(src), shape_image(tgt)
    agree = (np.sign(src.sample(shape_s, source_uv)) == np.sign(tgt.sample(shape_t, moved))).astype(float)
    surf = pairs.on_surface
    s2 = pairs.source_2d[surf]
    if len(s2):
        d = np.linalg.norm(source_uv[:, None] - s2[None], axis=2)
        gap = d.min(axis=1)
        loo_at = _loo_residuals(pairs.source_2d, pairs.target_2d, smoothing)[surf]
        w = np.exp(-0.5 * (d / 0.08) ** 2) + 1e-12
        loo = (w * loo_at[None]).sum(axis=1) / w.sum(axis=1)
    else:
        gap = np.full(len(source_uv), 1.0)
        loo = np.full(len(source_uv), 0.1)
    relief, relief_local = _relief(src, tgt, source_uv, forward)
    width = 2.0 * tgt.framing.half_size
    sym = np.zeros(len(names))
    if symmetry is not None:
        pts = {n: np.asarray(p, dtype=np.float64) for n, p in zip(names, target_points)}
        for i, n in enumerate(names):
            other = twin(n)
            if other in pts:
                sym[i] = np.linalg.norm(symmetry.mirror(pts[other]) - pts[n]) / width
            else:
                sym[i] = 2.0 * abs(float(pts[n] @ symmetry.normal - symmetry.offset)) / width
    return {
        n: {
            "agree": agree[i],
            "gap": gap[i],
            "loo": loo[i],
            "symmetry": sym[i],
            "relief": relief[i],
            "relief_local": relief_local[i],
        }
        for i, n in enumerate(names)
    }


def _relief(src, tgt, source_uv, forward, radius: float = 0.04) -> tuple[np.ndarray, np.ndarray]:
    """Per FP: the median absolute depth difference of the two images over a small grid around
    it (in the source) and its image by the warp (in the target), less the faces' overall
    depth offset (``relief``) and less the FP's own median difference (``relief_local``)."""
    offsets = np.stack(np.meshgrid(*[np.linspace(-radius, radius, 5)] * 2), axis=-1).reshape(-1, 2)
    uv = source_uv[:, None] + offsets[None]
    flat = uv.reshape(-1, 2)
    d_s = src.sample(src.depth, flat)
    d_t = tgt.sample(tgt.depth, forward(flat))
    seen = src.sample(src.mask, flat) & tgt.sample(tgt.mask, forward(flat))
    diff = np.where(seen, d_t - d_s, np.nan)
    centre = np.nanmedian(diff) if np.isfinite(diff).any() else 0.0
    per = diff.reshape(len(source_uv), -1)
    ok = np.isfinite(per).any(axis=1)
    out, local = np.full(len(source_uv), 0.1), np.full(len(source_uv), 0.1)
    out[ok] = np.nanmedian(np.abs(per[ok] - centre), axis=1)
    own = np.nanmedian(per[ok], axis=1, keepdims=True)
    local[ok] = np.nanmedian(np.abs(per[ok] - own), axis=1)
    return out, local


def pose_signals(pose=None) -> dict:
    """Rig-level signals of the pose (``{name: value}``), for the overall model:

    ``margin`` and ``raw_margin``
        the pose search's score margin of the kept frame over the best distinct one, with and
        without the declared or given frame's prior (:class:`facerig.method.pose.Pose`; 0 when
        nothing else was registered);
    ``given``
        1 when the axes were given (``--facing``, ``--up``), 0 when the pose was searched.
    """
    margin = None if pose is None else pose.margin
    raw = None if pose is None else pose.raw_margin
    return {
        "margin": 0.0 if margin is None else float(margin),
        "raw_margin": 0.0 if raw is None else float(raw),
        "given": 1.0 if pose is not None and pose.method == "given" else 0.0,
    }


def signal_matrix(signals: dict) -> np.ndarray:
    """(N, len(SIGNALS)) scaled signals in :data:`SIGNALS` order."""
    return np.array([[s[k] / scale for k, scale in zip(SIGNALS, SCALES)] for s in signals.values()])


def logistic(x: np.ndarray, coefficients=COEFFICIENTS) -> np.ndarray:
    c = np.asarray(coefficients, dtype=np.float64)
    z = c[0] + np.asarray(x, dtype=np.float64) @ c[1:]
    return 1.0 / (1.0 + np.exp(-np.clip(z, -40, 40)))


def _logit(p: float) -> float:
    p = min(max(float(p), 1e-6), 1.0 - 1e-6)
    return float(np.log(p / (1.0 - p)))


def rig_features(fp_mean: float, pose_signals: dict | None = None) -> np.ndarray:
    """The overall model's inputs in :data:`RIG_SIGNALS` order: ``fp`` the logit of the mean FP
    confidence; ``given_margin`` the pose search's margin without the prior (``raw_margin`` of
    :func:`pose_signals`, within -1..1) when the axes were given, else 0: given axes have
    nothing but the registration to vouch for them, and a given frame that registers worse
    than one turned away from it (the back of the head given for the face, the face given
    upside down) is doubtful whatever the prior says."""
    ps = pose_signals or {}
    given = float(ps.get("given", 0.0))
    values = {
        "fp": _logit(fp_mean),
        "given_margin": given * float(np.clip(ps.get("raw_margin", 0.0), -1.0, 1.0)),
    }
    return np.array([values[k] for k in RIG_SIGNALS])


def overall_confidence(
    fp_mean: float, pose_confidence: float, rig_coefficients=RIG_COEFFICIENTS, pose_signals: dict | None = None
) -> float:
    """The overall confidence: the pose confidence times the mean FP confidence, or times the
    overall model of :data:`RIG_COEFFICIENTS` (the mean FP confidence and the pose signals)."""
    if rig_coefficients is None:
        return float(fp_mean) * float(pose_confidence)
    return float(pose_confidence) * float(logistic(rig_features(fp_mean, pose_signals), rig_coefficients))


def rig_confidence(
    signals: dict,
    pose_confidence: float = 1.0,
    coefficients=COEFFICIENTS,
    rig_coefficients=RIG_COEFFICIENTS,
    pose_signals: dict | None = None,
) -> Confidence:
    """The :class:`Confidence` of a rig from its FP signals, its pose confidence and its pose
    signals (:func:`pose_signals`)."""
    fp = logistic(signal_matrix(signals), coefficients) if signals else np.zeros(0)
    per = {n: round(float(v), 4) for n, v in zip(signals, fp)}
    overall = (
        overall_confidence(float(np.mean(fp)), pose_confidence, rig_coefficients, pose_signals) if len(fp) else 0.0
    )
    return Confidence(round(overall, 4), per, round(float(pose_confidence), 4), signals, dict(pose_signals or {}))


def check_confidence(
    confidence: Confidence | None,
    min_confidence: float = MIN_CONFIDENCE,
    warn_confidence: float = WARN_CONFIDENCE,
    reasons=(),
    source=None,
) -> tuple[str, ...]:
    """Refuse a rig below ``min_confidence``; warn below ``warn_confidence``.

    Parameters
    ----------
    confidence : Confidence or None
        None: nothing to check.
    min_confidence, warn_confidence : float
    reasons : sequence of str
        What is known to be wrong (the pose found clearly better elsewhere, a weak
        registration); named in the refusal and the warning.
    source : str, optional
        The target's file, for the message.

    Returns
    -------
    tuple of str
        The warning to give (empty when the rig is confident enough).

    Raises
    ------
    RigRefused
        Below ``min_confidence``: "the face could not be registered: ..." naming the
        confidence and the reasons.
    """
    if confidence is None:
        return ()
    why = "; ".join(reasons)
    tail = f" ({why})" if why else ""
    if confidence.overall < min_confidence:
        shown, limit = _apart(confidence.overall, min_confidence)
        raise RigRefused(
            f"the face could not be registered: confidence {shown} is below "
            f"{limit}{tail}; check the pose (--facing, --up) or lower --min-confidence",
            source,
        )
    if confidence.overall < warn_confidence:
        weak = sorted(confidence.feature_points, key=confidence.feature_points.get)[:3]
        shown, limit = _apart(confidence.overall, warn_confidence)
        return (
            f"low confidence {shown} (below {limit}){tail}; least sure: "
            + ", ".join(f"{n} {confidence.feature_points[n]:.2f}" for n in weak),
        )
    return ()


def _apart(value: float, threshold: float) -> tuple[str, str]:
    """``value`` and ``threshold`` with two decimals, or as many more (up to five) as it takes
    to tell them apart ("0.0195 is below 0.0200", not "0.02 is below 0.02")."""
    for digits in range(2, 6):
        a, b = f"{value:.{digits}f}", f"{threshold:.{digits}f}"
        if a != b:
            return a, b
    return a, b
