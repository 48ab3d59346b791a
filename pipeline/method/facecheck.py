"""Step 5b — facecheck: whether the registration of a target found a face at all.

:class:`FaceSignals` are what a registration says about it (made by
:func:`facerig.quality.face_signals`), :func:`check_face` refuses a target whose signals fail
:data:`FACE_THRESHOLDS`.
"""

from __future__ import annotations

from dataclasses import dataclass

from facerig.errors import InputError

#: A view curving inwards on this much of its window shows a face (eye sockets, nostrils, the
#: mouth line): the faces measured curve inwards on 11 to 22 % at 160 px, the underside of a
#: small procedural head on 2 %.
FACE_CONCAVE_AREA = 0.03


#: A face-window pixel curves inwards where the shape descriptor exceeds this (the descriptor
#: is scale-free: the Laplacian of the depth times the squared face width, smoothed).
CONCAVE_LEVEL = 0.5


@dataclass(frozen=True)
class FaceSignals:
    """What the registration says about whether the target is a face at all.

    Attributes
    ----------
    framing : str
        How the target's depth image was framed: ``"face"`` when a face front (a protrusion
        with a front-facing surface around it) was found, ``"bbox"`` otherwise.
    landmarks_on_surface : int
        Landmark pairs on both surfaces.
    spread : float
        How far the on-surface landmarks spread over the target's face window in 2D: the
        smaller singular value of their centred image coordinates, over the window's size
        (0 when they lie on a line; the 3D warp needs them spread out).
    agreement : float
        The fraction of the reference's feature points that land, through the registration's
        warp, on surface of the same kind (concave or convex:
        :func:`facerig.method.register.feature_point_agreement`).
    concave_area : float
        The share of the target's face window that curves inwards (the descriptor of
        :func:`facerig.method.register.feature_point_agreement` above
        :data:`CONCAVE_LEVEL`): eye sockets, the creases beside the nose and under the lips.
        A ball, an egg, a capsule, a blob of bumps curve outwards everywhere.
    residual : float
        How badly the two depth images agree once registered
        (:func:`facerig.method.register.registration_residual`).
    """

    framing: str
    landmarks_on_surface: int
    spread: float
    agreement: float
    concave_area: float
    residual: float

    def as_dict(self) -> dict:
        return {
            "framing": self.framing,
            "landmarks_on_surface": self.landmarks_on_surface,
            "spread": self.spread,
            "agreement": self.agreement,
            "concave_area": self.concave_area,
            "residual": self.residual,
        }


def check_face(signals: FaceSignals, where=None) -> None:
    """Refuse a target the registration could not find a face in: an :class:`InputError`
    ``"no face found: ..."`` (or, when only the registration's own signals fail, ``"the face
    could not be registered: ..."``) saying which signals failed.

    A face curves inwards somewhere in its window (eye sockets, the creases of the nose and
    mouth: ``concave_area``), its relief registers with the reference's (``residual``), and
    the registration finds landmarks on it, spread in 2D; few of them (``weak_landmarks``) are
    enough only when the feature points land on surface of the right kind (``agreement``).
    The thresholds, :data:`FACE_THRESHOLDS`, are measured by ``benchmarks/face_detection.py``.
    """
    t = FACE_THRESHOLDS
    problems = []
    if signals.concave_area < t["min_concave_area"]:
        problems.append(
            f"it curves inwards almost nowhere ({signals.concave_area:.1%} of its front; a face, at its eyes, "
            f"nose and mouth, at least {t['min_concave_area']:.1%})"
        )
    if signals.residual > t["max_residual"]:
        residual = f"residual {signals.residual:.3f}, at most {t['max_residual']}"
        problems.append(f"its relief does not match a face's ({residual})")
    weak = []
    few = signals.landmarks_on_surface < t["weak_landmarks"] and signals.agreement < t["min_agreement"]
    if signals.landmarks_on_surface < t["min_landmarks_on_surface"] or few:
        weak.append(
            f"only {signals.landmarks_on_surface} landmarks match the reference's face and "
            f"{signals.agreement:.0%} of its feature points land on surface shaped as on a face"
        )
    if signals.spread < t["min_spread"]:
        weak.append("the matching landmarks lie on a line")
    front = "" if signals.framing == "face" else "no face front (nose, brows, cheeks) stands out; "
    if problems:
        raise InputError(f"no face found: {front}{'; '.join(problems + weak)}", where)
    if weak:
        raise InputError(f"the face could not be registered: {front}{'; '.join(weak)}", where)


#: The thresholds of :func:`check_face`, measured on a face corpus and a non-face corpus by
#: ``benchmarks/face_detection.py`` (human reference at 512 px; cartoon and procedural references
#: at 160 px). Worst face / nearest refused non-face: concave area 0.013 (a procedural cartoon
#: head, cartoon reference) / 0.005 (a blob; cones and a tetrahedron curve inwards but fail the
#: residual); residual 0.107 (Homer's head, cartoon reference) / 0.136 (a cone); landmarks 5 with
#: 60 % agreement (a narrow ICT crop) / a wavy sheet, 5 landmarks and 35 % agreement. A weak
#: registration of a real face with a sequence of one's own (5 landmarks, 45 %) passes. Known
#: miss: the wavy sheet with the cartoon reference at 160 px (10 landmarks, 45 %) passes.
FACE_THRESHOLDS = {
    "min_concave_area": 0.010,
    "max_residual": 0.125,
    "min_landmarks_on_surface": 5,
    "weak_landmarks": 8,
    "min_agreement": 0.4,
    "min_spread": 0.02,
}
