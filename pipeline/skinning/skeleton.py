"""Linear blend skinning and the joint transforms of a facerig skeleton.

Conventions
-----------
Every matrix here is a ``(4, 4)`` float64 array in the **column-vector** convention: a point
``p`` is moved to ``M @ [p, 1]``, the translation sits in the last column, and ``A @ B`` applies
``B`` first. glTF stores exactly these matrices (column-major); USD's ``GfMatrix4d`` is the
row-vector convention, i.e. the transpose (:func:`to_row_vector`).

A facerig skeleton is translation-only at rest: the world (bind) transform of joint ``j`` is
``translate(joint_positions[j])`` and its local rest transform is
``translate(joint_positions[j] - joint_positions[parent])`` (the root's parent is the world).
A *pose* is a stack of local joint transforms; its world transforms follow the hierarchy
(:func:`global_from_local`), and the skinning matrix of a joint is
``world_pose @ inverse(world_bind)`` (:func:`skinning_matrices`).

The functions accept a :class:`Skeleton` or anything with ``joint_names``, ``joint_parents`` and
``joint_positions`` (a :class:`facerig.result.RigResult`, a :class:`facerig.references.package.Reference`).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np
from scipy.spatial.transform import Rotation

from facerig.conventions import ROOT_JOINT


# -- the skeleton ---------------------------------------------------------------------------
@dataclass(frozen=True, eq=False)
class Skeleton:
    """Joint names, hierarchy and rest positions.

    Parameters
    ----------
    names : tuple of str
    parents : tuple of int
        Parent index of each joint, -1 for a root.
    positions : (J, 3) float64
        Rest (bind) position of each joint, in the mesh's coordinates.
    """

    names: tuple
    parents: tuple
    positions: np.ndarray

    def __post_init__(self):
        object.__setattr__(self, "names", tuple(str(n) for n in self.names))
        object.__setattr__(self, "parents", tuple(int(p) for p in self.parents))
        object.__setattr__(self, "positions", np.asarray(self.positions, dtype=np.float64).reshape(-1, 3))
        n = len(self.names)
        if len(self.parents) != n or len(self.positions) != n:
            raise ValueError(f"skeleton has {n} names, {len(self.parents)} parents, {len(self.positions)} positions")
        if any(p < -1 or p >= n or p == i for i, p in enumerate(self.parents)):
            raise ValueError("a joint parent index is out of range")
        _ = self.order  # raises on a cycle

    @classmethod
    def of(cls, rig) -> Skeleton:
        """The skeleton of a rig (anything with ``joint_names/joint_parents/joint_positions``)."""
        if isinstance(rig, Skeleton):
            return rig
        return cls(rig.joint_names, rig.joint_parents, rig.joint_positions)

    def __len__(self) -> int:
        return len(self.names)

    @cached_property
    def order(self) -> np.ndarray:
        """Joint indices with every parent before its children (stable: original order kept
        where the hierarchy allows)."""
        n = len(self.names)
        depth = np.full(n, -1)
        for _ in range(n + 1):
            done = True
            for j, p in enumerate(self.parents):
                if depth[j] < 0:
                    if p < 0:
                        depth[j] = 0
                    elif depth[p] >= 0:
                        depth[j] = depth[p] + 1
                    else:
                        done = False
            if done:
                break
        if (depth < 0).any():
            raise ValueError("the joint hierarchy has a cycle")
        return np.argsort(depth, kind="stable")

    @cached_property
    def paths(self) -> tuple:
        """UsdSkel joint paths: ``"root"``, ``"root/nose_tip"``..., following the parents."""
        out = [None] * len(self.names)
        for j in self.order:
            p = self.parents[j]
            out[j] = self.names[j] if p < 0 else f"{out[p]}/{self.names[j]}"
        return tuple(out)


# -- matrices -------------------------------------------------------------------------------
def translation_matrices(t: np.ndarray) -> np.ndarray:
    """``(..., 4, 4)`` translations by ``t`` ``(..., 3)``."""
    t = np.asarray(t, dtype=np.float64)
    m = np.broadcast_to(np.eye(4), t.shape[:-1] + (4, 4)).copy()
    m[..., :3, 3] = t
    return m


def trs_matrices(translations, rotations=None, scales=None) -> np.ndarray:
    """``(..., 4, 4)`` matrices ``T @ R @ S``; ``rotations`` are unit quaternions ``(x, y, z, w)``
    (glTF's order, scalar last)."""
    t = np.asarray(translations, dtype=np.float64)
    m = translation_matrices(t)
    lead = t.shape[:-1]
    if rotations is not None:
        q = np.asarray(rotations, dtype=np.float64).reshape(-1, 4)
        m[..., :3, :3] = Rotation.from_quat(q).as_matrix().reshape(lead + (3, 3))
    if scales is not None:
        m[..., :3, :3] = m[..., :3, :3] * np.asarray(scales, dtype=np.float64)[..., None, :]
    return m


def decompose_trs(matrices: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Translations ``(..., 3)``, quaternions ``(..., 4)`` (x, y, z, w, w >= 0) and scales
    ``(..., 3)`` of affine matrices without shear (the inverse of :func:`trs_matrices`)."""
    m = np.asarray(matrices, dtype=np.float64)
    lead = m.shape[:-2]
    t = m[..., :3, 3].copy()
    basis = m[..., :3, :3]
    s = np.linalg.norm(basis, axis=-2)
    det = np.linalg.det(basis)
    s[..., 0] *= np.where(det < 0, -1.0, 1.0)  # a mirror goes into the first scale
    r = basis / np.where(s == 0, 1.0, s)[..., None, :]
    q = Rotation.from_matrix(r.reshape(-1, 3, 3)).as_quat().reshape(lead + (4,))
    q = np.where(q[..., 3:4] < 0, -q, q)  # one of the two equal quaternions, deterministically
    return t, q, s


def to_row_vector(matrices: np.ndarray) -> np.ndarray:
    """The same transforms in the row-vector convention (USD ``GfMatrix4d``): the transpose."""
    return np.swapaxes(np.asarray(matrices, dtype=np.float64), -1, -2)


def bind_matrices(rig) -> np.ndarray:
    """``(J, 4, 4)`` world-space bind transforms: ``translate(joint_position)``."""
    return translation_matrices(Skeleton.of(rig).positions)


def rest_matrices(rig) -> np.ndarray:
    """``(J, 4, 4)`` local rest transforms: ``translate(position - parent position)``."""
    sk = Skeleton.of(rig)
    parent_pos = np.array([sk.positions[p] if p >= 0 else np.zeros(3) for p in sk.parents]).reshape(-1, 3)
    return translation_matrices(sk.positions - parent_pos)


def global_from_local(local: np.ndarray, parents) -> np.ndarray:
    """World transforms ``(..., J, 4, 4)`` from local ones by walking the hierarchy.

    ``local`` may carry leading axes (frames); the walk is one matrix product per joint.
    """
    local = np.asarray(local, dtype=np.float64)
    sk_order = Skeleton(tuple(range(len(parents))), parents, np.zeros((len(parents), 3))).order
    world = np.empty_like(local)
    for j in sk_order:
        p = parents[j]
        world[..., j, :, :] = local[..., j, :, :] if p < 0 else world[..., p, :, :] @ local[..., j, :, :]
    return world


def skinning_matrices(local_pose: np.ndarray, rig) -> np.ndarray:
    """``(..., J, 4, 4)`` skinning matrices ``world_pose @ inverse(world_bind)`` of a pose."""
    sk = Skeleton.of(rig)
    world = global_from_local(local_pose, sk.parents)
    inv_bind = translation_matrices(-sk.positions)
    return world @ inv_bind


# -- linear blend skinning --------------------------------------------------------------------
def linear_blend_skinning(points, joint_indices, joint_weights, skinning_matrices, normals=None):
    """Deform ``points`` by linear blend skinning.

    ``p' = sum_k w_k * M[j_k] @ [p, 1]`` over each vertex's ``K`` influences, with column-vector
    matrices (see the module notes).

    Parameters
    ----------
    points : (V, 3) array
    joint_indices : (V, K) int array
    joint_weights : (V, K) float array
        Used as given (not renormalised), so a bad weight shows in the result.
    skinning_matrices : (J, 4, 4) array
    normals : (V, 3) array, optional
        Also deformed (by the blended matrix's linear part, inverse transpose) and normalised.

    Returns
    -------
    (V, 3) float64 array, or a ``(points, normals)`` pair when ``normals`` is given.

    Examples
    --------
    >>> m = np.stack([np.eye(4), np.eye(4)]); m[1, :3, 3] = [1, 0, 0]
    >>> linear_blend_skinning(np.zeros((1, 3)), [[0, 1]], [[0.5, 0.5]], m)
    array([[0.5, 0. , 0. ]])
    """
    p = np.asarray(points, dtype=np.float64)
    idx = np.asarray(joint_indices, dtype=np.int64).reshape(len(p), -1)
    w = np.asarray(joint_weights, dtype=np.float64).reshape(len(p), -1)
    m = np.asarray(skinning_matrices, dtype=np.float64)
    # blended 3x4 matrix per vertex: (V, K) x (V, K, 3, 4) -> (V, 3, 4)
    blend = np.einsum("vk,vkij->vij", w, m[idx][:, :, :3, :])
    out = np.einsum("vij,vj->vi", blend[:, :, :3], p) + blend[:, :, 3]
    if normals is None:
        return out
    n = np.asarray(normals, dtype=np.float64)
    lin = blend[:, :, :3]
    cof = np.linalg.inv(lin).transpose(0, 2, 1)
    nn = np.einsum("vij,vj->vi", cof, n)
    length = np.linalg.norm(nn, axis=1, keepdims=True)
    return out, np.divide(nn, length, out=np.zeros_like(nn), where=length > 0)


# -- poses ----------------------------------------------------------------------------------
def random_pose(
    rig, rng, max_angle: float = 20.0, max_translation: float = 0.05, root_motion: bool = True
) -> np.ndarray:
    """Random local joint transforms near the rest pose, for validation tests.

    Each joint keeps its rest offset from its parent and gets a rotation about its own origin
    (a random axis, angle up to ``max_angle`` degrees) and a translation (each coordinate up to
    ``max_translation`` times the skeleton's extent).

    Parameters
    ----------
    rig : Skeleton or RigResult
    rng : numpy.random.Generator or int
    max_angle : float
        Degrees.
    max_translation : float
        Fraction of the diagonal of the joints' bounding box.
    root_motion : bool
        Move the root joint(s) too.

    Returns
    -------
    (J, 4, 4) float64 local transforms.
    """
    sk = Skeleton.of(rig)
    rng = np.random.default_rng(rng)
    n = len(sk)
    extent = float(np.linalg.norm(np.ptp(sk.positions, axis=0))) if n > 1 else 1.0
    extent = extent or 1.0
    axis = rng.normal(size=(n, 3))
    axis /= np.linalg.norm(axis, axis=1, keepdims=True)
    angle = np.radians(rng.uniform(-max_angle, max_angle, size=n))
    rot = Rotation.from_rotvec(axis * angle[:, None]).as_matrix()
    shift = rng.uniform(-1, 1, size=(n, 3)) * max_translation * extent
    if not root_motion:
        roots = np.array([p < 0 for p in sk.parents])
        rot[roots] = np.eye(3)
        shift[roots] = 0
    local = rest_matrices(sk)
    motion = translation_matrices(shift)
    motion[:, :3, :3] = rot
    return local @ motion


# -- animation ------------------------------------------------------------------------------
@dataclass(frozen=True, eq=False)
class JointAnimation:
    """Sampled local transforms of some joints over time (what the exporters write).

    Parameters
    ----------
    joint_names : tuple of str
        The animated joints (a subset of the skeleton; the others stay at rest).
    times : (F,) float64
        Sample times in seconds, strictly increasing (written as given: glTF sampler input,
        USD time code ``t * 24`` with 24 time codes per second).
    translations : (F, A, 3) float64
        Local translations (the rest offset from the parent included).
    rotations : (F, A, 4) float64, optional
        Local rotations as unit quaternions ``(x, y, z, w)``; identity when omitted.
    scales : (F, A, 3) float64, optional
        Local scales; one when omitted.
    """

    joint_names: tuple
    times: np.ndarray
    translations: np.ndarray
    rotations: np.ndarray | None = None
    scales: np.ndarray | None = None

    def __post_init__(self):
        names = tuple(str(n) for n in self.joint_names)
        times = np.asarray(self.times, dtype=np.float64).ravel()
        f, a = len(times), len(names)
        t = np.asarray(self.translations, dtype=np.float64).reshape(f, a, 3)
        r = (
            np.zeros((f, a, 4)) + [0, 0, 0, 1]
            if self.rotations is None
            else np.asarray(self.rotations, dtype=np.float64).reshape(f, a, 4)
        )
        s = np.ones((f, a, 3)) if self.scales is None else np.asarray(self.scales, dtype=np.float64).reshape(f, a, 3)
        if f == 0 or a == 0:
            raise ValueError("an animation needs at least one time sample and one joint")
        if len(set(names)) != a:
            raise ValueError("an animation names a joint twice")
        if f > 1 and not np.all(np.diff(times) > 0):
            raise ValueError("animation times must be strictly increasing")
        if not (np.isfinite(times).all() and np.isfinite(t).all() and np.isfinite(r).all() and np.isfinite(s).all()):
            raise ValueError("animation values must be finite")
        r = r / np.linalg.norm(r, axis=-1, keepdims=True)
        for k, v in (("joint_names", names), ("times", times), ("translations", t), ("rotations", r), ("scales", s)):
            object.__setattr__(self, k, v)

    @classmethod
    def from_matrices(cls, joint_names, times, local_matrices) -> JointAnimation:
        """From local transforms ``(F, A, 4, 4)`` (no shear)."""
        t, q, s = decompose_trs(np.asarray(local_matrices, dtype=np.float64))
        return cls(tuple(joint_names), times, t, q, s)

    @classmethod
    def from_offsets(cls, rig, times, offsets: dict) -> JointAnimation:
        """Joints that translate away from their rest position: ``offsets`` maps a joint name
        to ``(F, 3)`` displacements (in the parent's frame, which at rest is the world's)."""
        sk = Skeleton.of(rig)
        rest = rest_matrices(sk)[:, :3, 3]
        names = tuple(offsets)
        unknown = [n for n in names if n not in sk.names]
        if unknown:
            raise ValueError(f"animation names joints the skeleton lacks: {unknown}")
        times = np.asarray(times, dtype=np.float64).ravel()
        t = np.stack(
            [rest[sk.names.index(n)] + np.asarray(offsets[n], dtype=np.float64).reshape(len(times), 3) for n in names],
            axis=1,
        )
        return cls(names, times, t)

    def local_matrices(self) -> np.ndarray:
        """``(F, A, 4, 4)`` local transforms ``T @ R @ S``."""
        return trs_matrices(self.translations, self.rotations, self.scales)

    def pose(self, rig, frame: int) -> np.ndarray:
        """``(J, 4, 4)`` local transforms of the whole skeleton at sample ``frame``."""
        sk = Skeleton.of(rig)
        local = rest_matrices(sk)
        mats = self.local_matrices()[frame]
        for a, name in enumerate(self.joint_names):
            local[sk.names.index(name)] = mats[a]
        return local

    def check(self, rig) -> None:
        """Raise ``ValueError`` when the animation names joints the skeleton lacks."""
        sk = Skeleton.of(rig)
        unknown = [n for n in self.joint_names if n not in sk.names]
        if unknown:
            raise ValueError(f"animation names joints the skeleton lacks: {unknown}")


# -- influences as written to files ----------------------------------------------------------
def export_influences(rig, max_influences: int | None = None, multiple: int = 1) -> tuple[np.ndarray, np.ndarray]:
    """Fixed-size influences ready to write: ``(V, K)`` joint indices and float32 weights.

    The ``max_influences`` largest weights of each vertex are kept (all stored ones when
    ``None``) and renormalised; ``K`` is rounded up to a multiple of ``multiple`` (glTF's sets of
    four) with zero weights. Float32 weights are then nudged so that each row sums to 1 as
    exactly as float32 allows (the largest weight takes the rounding residual). Unused slots
    (weight zero) get joint 0, as glTF 2.0 asks ("unused joint values should be set to zero";
    the Khronos validator warns otherwise); a joint never appears twice with non-zero weights.
    """
    if max_influences is not None and int(max_influences) < 1:
        raise ValueError("max_influences must be at least 1")
    idx, w = rig.influences(None if max_influences is None else int(max_influences))
    k = idx.shape[1]
    k_out = -(-k // multiple) * multiple
    if k_out > k:
        idx = np.concatenate([idx, np.zeros((len(idx), k_out - k), dtype=idx.dtype)], axis=1)
        w = np.concatenate([w, np.zeros((len(w), k_out - k), dtype=w.dtype)], axis=1)
    w = quantize_weights(w)
    return np.where(w > 0, idx, 0).astype(np.int32), w


def quantize_weights(weights: np.ndarray) -> np.ndarray:
    """Float32 weights whose rows sum to 1 to float32 precision (summed in float64)."""
    w64 = np.asarray(weights, dtype=np.float64)
    sums = w64.sum(axis=1, keepdims=True)
    w64 = np.divide(w64, sums, out=np.zeros_like(w64), where=sums > 0)
    w = w64.astype(np.float32)
    top = np.argmax(w, axis=1)
    rows = np.arange(len(w))
    for _ in range(3):
        residual = 1.0 - w.astype(np.float64).sum(axis=1)
        w[rows, top] = (w[rows, top].astype(np.float64) + residual).astype(np.float32)
    return w


def star_skeleton(root_position, feature_points: dict) -> Skeleton:
    """The skeleton of a feature-point rig: joint 0 is the root at ``root_position``, then one
    joint per feature point, at it and in the order of ``feature_points``, each a child of the
    root."""
    positions = np.vstack([np.reshape(root_position, (1, 3))] + [feature_points[n] for n in feature_points])
    return Skeleton((ROOT_JOINT, *feature_points), (-1,) + (0,) * len(feature_points), positions)
