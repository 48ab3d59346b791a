"""Skin weights in the two shapes facerig uses: a sparse ``(V, J)`` matrix whose rows sum to 1,
and fixed-size influences (``k`` joint indices and weights per vertex) as files and exporters
store them."""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp


def influences_to_csr(indices: np.ndarray, values: np.ndarray, n_joints: int) -> sp.csr_matrix:
    """Fixed-K influence arrays ``(V, K)`` to a sparse ``(V, J)`` matrix (zeros dropped)."""
    v, k = indices.shape
    rows = np.repeat(np.arange(v), k)
    m = sp.csr_matrix((values.ravel().astype(np.float32), (rows, indices.ravel())), shape=(v, n_joints))
    m.sum_duplicates()
    m.eliminate_zeros()
    return m


def csr_to_influences(weights: sp.csr_matrix, k: int) -> tuple[np.ndarray, np.ndarray]:
    """The ``k`` largest weights of each row as ``(V, k)`` joint indices and values.

    Rows are renormalised to sum to 1 after pruning; unused slots get joint 0 and weight 0.
    Ties are broken by joint index so that the result is deterministic.
    """
    dense = np.asarray(weights.todense(), dtype=np.float64)
    return top_k_influences(dense, k)


#: Rows :func:`top_k_influences` sorts at a time: a scan's (V, J) sort order and negated
#: weights were a quarter of a gigabyte at once.
TOP_K_BLOCK = 65_536


def top_k_influences(dense: np.ndarray, k: int) -> tuple[np.ndarray, np.ndarray]:
    """Keep the ``k`` largest of each row of a dense ``(V, J)`` weight array, renormalised."""
    v, j = dense.shape
    k = min(k, j)
    # stable sort on -w keeps the lower joint index first among equal weights
    order = np.empty((v, k), np.int64)
    for start in range(0, v, TOP_K_BLOCK):
        rows = slice(start, start + TOP_K_BLOCK)
        order[rows] = np.argsort(-dense[rows], axis=1, kind="stable")[:, :k]
    vals = np.take_along_axis(dense, order, axis=1)
    vals = np.where(vals > 0, vals, 0.0)
    sums = vals.sum(axis=1, keepdims=True)
    vals = np.divide(vals, sums, out=np.zeros_like(vals), where=sums > 0)
    order = np.where(vals > 0, order, 0)
    no_weight = sums[:, 0] <= 0
    if no_weight.any():  # a vertex nothing influences is held by the root
        order[no_weight, 0] = 0
        vals[no_weight, 0] = 1.0
    return order.astype(np.int32), vals.astype(np.float32)


def sparse_top_k(dense: np.ndarray, k: int) -> sp.csr_matrix:
    """Dense ``(V, J)`` weights as skin weights: the ``k`` largest of each row, renormalised
    (:func:`top_k_influences`, in float64), as a sparse ``(V, J)`` float32 matrix."""
    dense = np.asarray(dense, dtype=np.float64)
    idx, val = top_k_influences(dense, k)
    return influences_to_csr(idx, val, dense.shape[1])
