"""Best rotations between a rest shape and a deformed one (Procrustes, as in ARAP)."""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp


def nearest_rotations(cov: np.ndarray) -> np.ndarray:
    """``(n, 3, 3)`` the proper rotations ``R`` maximising ``tr(R S)`` for each ``S`` of ``cov``.

    ``cov[k] = sum e0 e^T`` (rest edge times deformed edge, transposed): the rotation
    ``R = V U^T`` from ``S = U Sigma V^T`` maps the rest edges onto the deformed ones
    (``R e0 ~ e``), with the sign of the smallest singular direction flipped where needed
    so that ``det R = +1`` (Sorkine & Alexa 2007).

    Parameters
    ----------
    cov
        ``(n, 3, 3)`` covariance matrices.
    """
    U, _, Vt = np.linalg.svd(np.asarray(cov, np.float64))
    R = np.einsum("vba,vcb->vac", Vt, U)  # V U^T
    bad = np.linalg.det(R) < 0
    if bad.any():
        Vt2 = Vt[bad].copy()
        Vt2[:, 2] *= -1
        R[bad] = np.einsum("vba,vcb->vac", Vt2, U[bad])
    return R


def edge_lists(faces: np.ndarray, n_vertices: int) -> tuple[np.ndarray, np.ndarray]:
    """``(i, j)`` both directions of every mesh edge (each undirected edge twice), int64."""
    from pano4d.ops.graph import edge_graph

    g = edge_graph(np.zeros((n_vertices, 3)), faces).tocoo()
    return g.row.astype(np.int64), g.col.astype(np.int64)


def ring_covariances(rest: np.ndarray, deformed: np.ndarray, i: np.ndarray, j: np.ndarray) -> np.ndarray:
    """``(V, 3, 3)`` per vertex ``sum_j (r_i - r_j)(x_i - x_j)^T`` over its 1-ring edges ``(i, j)``."""
    e0 = rest[i] - rest[j]
    e = deformed[i] - deformed[j]
    cov = np.einsum("ea,eb->eab", e0, e).reshape(-1, 9)
    V = len(rest)
    summ = sp.csr_matrix((np.ones(len(i)), (i, np.arange(len(i)))), shape=(V, len(i)))
    return np.asarray(summ @ cov).reshape(V, 3, 3)
