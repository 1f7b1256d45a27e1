"""Best rotations between a rest shape and a deformed one (Procrustes, as in ARAP)."""

from __future__ import annotations

import numba as nb
import numpy as np
import scipy.sparse as sp


def nearest_rotations(cov: np.ndarray) -> np.ndarray:
    """``(n, 3, 3)`` the proper rotations ``R`` maximising ``tr(R S)`` for each ``S`` of ``cov``.

    ``cov[k] = sum e0 e^T`` (rest edge times deformed edge, transposed): ``R`` maps the rest
    edges onto the deformed ones (``R e0 ~ e``); it is the SVD's ``V U^T`` with the smallest
    singular direction flipped where ``det`` would be ``-1`` (Sorkine & Alexa 2007), computed
    here as Horn's (1987) quaternion: the eigenvector of the largest eigenvalue of a symmetric
    ``4 x 4`` matrix built from ``S``, found by Jacobi rotations (:func:`_horn_rotations`).

    Parameters
    ----------
    cov
        ``(n, 3, 3)`` covariance matrices.
    """
    S = np.ascontiguousarray(cov, np.float64)
    out = np.empty_like(S)
    _horn_rotations(S, out)
    return out


# A compiled kernel of our own: NumPy's batched SVD (LAPACK once per 3 x 3 matrix) took 0.16 s
# for the 34k triangles of a tracked frame, most of the crumpling measure's time, which the
# tracker and the colour alignment take several times per frame; this loop gives the same
# rotations (1e-13 apart on random, rank-2 and reflecting matrices) in a sixth of the time.
@nb.njit(cache=True, parallel=True)
def _horn_rotations(cov: np.ndarray, out: np.ndarray) -> None:  # pragma: no cover - compiled
    for k in nb.prange(cov.shape[0]):
        S = cov[k]
        N = np.empty((4, 4))
        N[0, 0] = S[0, 0] + S[1, 1] + S[2, 2]
        N[1, 1] = S[0, 0] - S[1, 1] - S[2, 2]
        N[2, 2] = -S[0, 0] + S[1, 1] - S[2, 2]
        N[3, 3] = -S[0, 0] - S[1, 1] + S[2, 2]
        N[0, 1] = N[1, 0] = S[1, 2] - S[2, 1]
        N[0, 2] = N[2, 0] = S[2, 0] - S[0, 2]
        N[0, 3] = N[3, 0] = S[0, 1] - S[1, 0]
        N[1, 2] = N[2, 1] = S[0, 1] + S[1, 0]
        N[1, 3] = N[3, 1] = S[2, 0] + S[0, 2]
        N[2, 3] = N[3, 2] = S[1, 2] + S[2, 1]
        V = np.eye(4)
        scale = 0.0
        for i in range(4):
            for j in range(4):
                scale += N[i, j] * N[i, j]
        for _ in range(20):  # cyclic Jacobi sweeps; 4 x 4 converges in a handful
            off = 0.0
            for p in range(3):
                for r in range(p + 1, 4):
                    off += N[p, r] * N[p, r]
            if off <= 1e-30 * scale:
                break
            for p in range(3):
                for r in range(p + 1, 4):
                    apr = N[p, r]
                    if apr == 0.0:
                        continue
                    theta = (N[r, r] - N[p, p]) / (2.0 * apr)
                    t = 1.0 / (abs(theta) + np.sqrt(theta * theta + 1.0))
                    if theta < 0.0:
                        t = -t
                    c = 1.0 / np.sqrt(t * t + 1.0)
                    s = t * c
                    for i in range(4):
                        a, b = N[i, p], N[i, r]
                        N[i, p] = c * a - s * b
                        N[i, r] = s * a + c * b
                    for i in range(4):
                        a, b = N[p, i], N[r, i]
                        N[p, i] = c * a - s * b
                        N[r, i] = s * a + c * b
                    for i in range(4):
                        a, b = V[i, p], V[i, r]
                        V[i, p] = c * a - s * b
                        V[i, r] = s * a + c * b
        best = 0
        for i in range(1, 4):
            if N[i, i] > N[best, best]:
                best = i
        w, x, y, z = V[0, best], V[1, best], V[2, best], V[3, best]
        n = np.sqrt(w * w + x * x + y * y + z * z)
        w, x, y, z = w / n, x / n, y / n, z / n
        R = out[k]
        R[0, 0] = 1.0 - 2.0 * (y * y + z * z)
        R[0, 1] = 2.0 * (x * y - w * z)
        R[0, 2] = 2.0 * (x * z + w * y)
        R[1, 0] = 2.0 * (x * y + w * z)
        R[1, 1] = 1.0 - 2.0 * (x * x + z * z)
        R[1, 2] = 2.0 * (y * z - w * x)
        R[2, 0] = 2.0 * (x * z - w * y)
        R[2, 1] = 2.0 * (y * z + w * x)
        R[2, 2] = 1.0 - 2.0 * (x * x + y * y)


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
