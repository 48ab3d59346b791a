"""The 20 standard feature points (FP) every reference rig carries.

Names follow the MPEG-4 facial definition points; 'l' and 'r' are the subject's own left and
right (the subject's left appears on the right of a frontal image, at +x in the canonical frame).
``MULTIPIE68`` gives the 0-based index (or the two indices whose midpoint is the FP) in the
68-point Multi-PIE / iBUG landmark markup.
"""

from __future__ import annotations

FEATURE_POINTS: tuple[tuple[str, str, tuple[int, ...]], ...] = (
    ("brow_inner_r", "4.2", (21,)),
    ("brow_inner_l", "4.1", (22,)),
    ("brow_outer_r", "4.6", (17,)),
    ("brow_outer_l", "4.5", (26,)),
    ("eye_outer_r", "3.8", (36,)),
    ("eye_inner_r", "3.12", (39,)),
    ("eye_inner_l", "3.11", (42,)),
    ("eye_outer_l", "3.7", (45,)),
    ("eyelid_upper_r", "3.2", (37, 38)),
    ("eyelid_upper_l", "3.1", (43, 44)),
    ("nose_tip", "9.3", (30,)),
    ("nostril_r", "9.2", (31,)),
    ("nostril_l", "9.1", (35,)),
    ("mouth_corner_r", "8.4", (48,)),
    ("mouth_corner_l", "8.3", (54,)),
    ("lip_upper", "8.1", (51,)),
    ("lip_lower", "8.2", (57,)),
    ("chin", "2.1", (8,)),
    ("jaw_r", "2.14", (4,)),
    ("jaw_l", "2.13", (12,)),
)

FP_NAMES: tuple[str, ...] = tuple(name for name, _, _ in FEATURE_POINTS)
MULTIPIE68: dict[str, tuple[int, ...]] = {name: idx for name, _, idx in FEATURE_POINTS}

#: Name of the joint that holds what no feature point should move.
ROOT_JOINT = "root"

#: Mirror partner of each FP (the subject's left and right swapped).
MIRROR: dict[str, str] = {}
for _n in FP_NAMES:
    if _n.endswith("_l"):
        MIRROR[_n] = _n[:-2] + "_r"
    elif _n.endswith("_r"):
        MIRROR[_n] = _n[:-2] + "_l"
    else:
        MIRROR[_n] = _n
