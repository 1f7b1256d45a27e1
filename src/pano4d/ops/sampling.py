"""Farthest-point sampling of point sets.

A compiled loop of our own (numba): no library this project installs offers it
(trimesh samples surfaces, not point subsets), and the NumPy version (one vectorised
update per pick) was 2-4x slower for the same picks (``docs/design-notes.md``, fps-kernel).
"""

from __future__ import annotations

import numba as nb
import numpy as np


def farthest_points(points: np.ndarray, k: int, first: int = 0) -> np.ndarray:
    """Indices of ``k`` farthest-point samples of ``points (n, c)`` (Euclidean), in pick order.

    Starts at ``first``; each next pick is the point farthest from those picked so far
    (the first such point on ties), so every prefix of the result is well spread.

    Parameters
    ----------
    points
        ``(n, c)`` coordinates with ``c <= 3``, usually positions ``(n, 3)`` (any unit);
        fewer columns are padded with zeros, which leaves every distance unchanged.
    k
        Number of samples (at most ``n``).
    first
        Index of the first sample.

    Returns
    -------
    ``(min(k, n),) int64`` indices into ``points``.
    """
    p = np.asarray(points, np.float64)
    if p.ndim != 2 or not 1 <= p.shape[1] <= 3:
        raise ValueError(f"points must be (n, c) with 1 <= c <= 3, got {p.shape}")
    if len(p) == 0 or k < 1:
        return np.empty(0, np.int64)
    if not 0 <= first < len(p):
        raise ValueError(f"first sample {first} is not one of the {len(p)} points")
    if p.shape[1] < 3:
        p = np.pad(p, ((0, 0), (0, 3 - p.shape[1])))
    return _fps_kernel(np.ascontiguousarray(p), int(min(k, len(p))), int(first))


@nb.njit(cache=True)
def _fps_kernel(p: np.ndarray, k: int, first: int) -> np.ndarray:
    # one pass per pick: update the distances to the newest sample and find the next pick
    # (three named coordinates: a loop over the columns made it 1.5x slower)
    n = p.shape[0]
    x, y, z = p[:, 0].copy(), p[:, 1].copy(), p[:, 2].copy()
    idx = np.empty(k, np.int64)
    idx[0] = first
    d = np.full(n, np.inf)
    j = first
    for s in range(1, k):
        qx, qy, qz = x[j], y[j], z[j]
        best, nxt = -1.0, 0
        for i in range(n):
            dx, dy, dz = x[i] - qx, y[i] - qy, z[i] - qz
            d[i] = min(d[i], dx * dx + dy * dy + dz * dz)
            if d[i] > best:
                best, nxt = d[i], i
        idx[s] = nxt
        j = nxt
    return idx
