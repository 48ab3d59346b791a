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
    how differently deep the two faces are around the FP once registered, over the window.

A logistic model of these signals, fitted on labelled corpora (``benchmarks/stylized.py
--calibrate``: ICT identities, MakeHuman and procedural heads, rotated and stylized) to the
probability that the FP lies within :data:`GOOD_ERROR` of its true place, gives the FP's
confidence. The overall confidence is the mean FP confidence times the pose confidence
(:class:`facerig.method.pose.Pose`). :func:`check_confidence` turns it into a refusal or a
warning; it is the one rule every command shares.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from facerig.errors import InputError

#: Below this overall confidence a rig is refused (``RigOptions.min_confidence``).
MIN_CONFIDENCE = 0.02
#: Below this one it is kept with a warning (``RigOptions.warn_confidence``).
WARN_CONFIDENCE = 0.3
#: The FP error (fraction of the target's bounding-box diagonal) the model was fitted to stay
#: within.
GOOD_ERROR = 0.03
#: Signals, their scales and the logistic model's coefficients (intercept first), fitted by
#: ``benchmarks/stylized.py --calibrate`` on the tuning seed.
SIGNALS = ("agree", "gap", "loo", "symmetry", "relief")
SCALES = (1.0, 0.05, 0.02, 0.05, 0.02)
COEFFICIENTS = (0.509, 2.236, -0.793, -2.042, -0.339, -1.463)
#: The overall model: ``None``, the mean FP confidence times the pose confidence; else the
#: coefficients (intercept first) of a logistic model of the logits of the two, fitted by
#: ``benchmarks/stylized.py --calibrate`` to the probability that a rig's mean FP error is under
#: 4 % of the diagonal, non-faces counted as never good.
RIG_COEFFICIENTS: tuple | None = None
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
    """

    overall: float
    feature_points: dict = field(default_factory=dict)
    pose: float = 1.0
    signals: dict = field(default_factory=dict, repr=False, compare=False)

    def as_dict(self) -> dict:
        """The ``confidence`` of the rig report."""
        return {
            "overall": float(self.overall),
            "pose": float(self.pose),
            "feature_points": {k: float(v) for k, v in self.feature_points.items()},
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
    relief = _relief(src, tgt, source_uv, forward)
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
        n: {"agree": agree[i], "gap": gap[i], "loo": loo[i], "symmetry": sym[i], "relief": relief[i]}
        for i, n in enumerate(names)
    }


def _relief(src, tgt, source_uv, forward, radius: float = 0.04) -> np.ndarray:
    """Per FP: the median absolute depth difference of the two images over a small grid around
    it (in the source) and its image by the warp (in the target), less the faces' overall
    depth offset."""
    offsets = np.stack(np.meshgrid(*[np.linspace(-radius, radius, 5)] * 2), axis=-1).reshape(-1, 2)
    uv = source_uv[:, None] + offsets[None]
    flat = uv.reshape(-1, 2)
    d_s = src.sample(src.depth, flat)
    d_t = tgt.sample(tgt.depth, forward(flat))
    seen = src.sample(src.mask, flat) & tgt.sample(tgt.mask, forward(flat))
    diff = np.where(seen, d_t - d_s, np.nan)
    centre = np.nanmedian(diff) if np.isfinite(diff).any() else 0.0
    dev = np.abs(diff - centre).reshape(len(source_uv), -1)
    out = np.full(len(source_uv), 0.1)
    ok = np.isfinite(dev).any(axis=1)
    out[ok] = np.nanmedian(dev[ok], axis=1)
    return out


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


def overall_confidence(fp_mean: float, pose_confidence: float, rig_coefficients=RIG_COEFFICIENTS) -> float:
    """The overall confidence from the mean FP confidence and the pose confidence (see
    :data:`RIG_COEFFICIENTS`)."""
    if rig_coefficients is None:
        return float(fp_mean) * float(pose_confidence)
    return float(logistic(np.array([_logit(fp_mean), _logit(pose_confidence)]), rig_coefficients))


def rig_confidence(
    signals: dict, pose_confidence: float = 1.0, coefficients=COEFFICIENTS, rig_coefficients=RIG_COEFFICIENTS
) -> Confidence:
    """The :class:`Confidence` of a rig from its FP signals and its pose confidence."""
    fp = logistic(signal_matrix(signals), coefficients) if signals else np.zeros(0)
    per = {n: round(float(v), 4) for n, v in zip(signals, fp)}
    overall = overall_confidence(float(np.mean(fp)), pose_confidence, rig_coefficients) if len(fp) else 0.0
    return Confidence(round(overall, 4), per, round(float(pose_confidence), 4), signals)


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
