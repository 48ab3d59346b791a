"""The rig helpers every builder shares: dense weights to sparse top-k skin weights, the star
skeleton of a feature-point rig."""

import numpy as np
import scipy.sparse as sp

from facerig.conventions import ROOT_JOINT
from facerig.skinning.skeleton import star_skeleton
from facerig.skinning.weights import sparse_top_k


def test_sparse_top_k_keeps_the_largest_weights_renormalised():
    dense = np.array(
        [
            [0.3, 0.5, 0.2, 0.2, 0.0],  # a tie for the third place: the lower joint wins
            [0.0, 0.0, 0.0, 0.0, 0.0],  # nothing holds the vertex: the root does
            [0.0, 0.0, 3.0, 0.0, 1.0],  # fewer non-zeros than k, unnormalised
            [-0.5, 0.4, 0.4, 0.2, 0.1],  # negative weights are dropped
        ]
    )
    w = sparse_top_k(dense, 3)
    assert isinstance(w, sp.csr_matrix) and w.shape == dense.shape and w.dtype == np.float32
    np.testing.assert_allclose(
        w.toarray(),
        [
            [0.3, 0.5, 0.2, 0.0, 0.0],
            [1.0, 0.0, 0.0, 0.0, 0.0],
            [0.0, 0.0, 0.75, 0.0, 0.25],
            [0.0, 0.4, 0.4, 0.2, 0.0],
        ],
        rtol=1e-6,
    )
    assert np.diff(w.indptr).tolist() == [3, 1, 2, 3]  # zeros are not stored


def test_star_skeleton_hangs_one_joint_per_feature_point_under_the_root():
    fps = {"nose_tip": np.array([0.0, 0.0, 1.0]), "chin": np.array([0.0, -1.0, 0.5])}
    sk = star_skeleton([0.0, 0.0, -1.0], fps)
    assert sk.names == (ROOT_JOINT, "nose_tip", "chin")
    assert sk.parents == (-1, 0, 0)
    np.testing.assert_array_equal(sk.positions, [[0, 0, -1], [0, 0, 1], [0, -1, 0.5]])
