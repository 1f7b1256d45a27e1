"""Nearest neighbours: vertices in space (KD-tree) and rows in feature space (exact, torch)."""

from __future__ import annotations

import numpy as np
import torch
from scipy.spatial import cKDTree


def nearest_vertices(vertices: np.ndarray, points: np.ndarray, tree: cKDTree | None = None) -> np.ndarray:
    """*nnsearch(S, P)*: ``(n,) int64`` index of the nearest of ``vertices (V, 3)`` to each of ``points (n, 3)``."""
    tree = tree or cKDTree(np.asarray(vertices, np.float64))
    return tree.query(np.asarray(points, np.float64), k=1)[1].astype(np.int64)


def nearest_features(query: torch.Tensor, base: torch.Tensor, chunk: int = 256) -> torch.Tensor:
    """*nnsearch(f_t, f_s)*: index into ``base (m, d)`` of the nearest (Euclidean) row for each of ``query (n, d)``.

    Exact: ``argmin ||q - b||^2 = argmax (q.b - ||b||^2 / 2)``, one fused ``addmm`` per chunk
    of ``chunk`` queries (small chunks keep the score block in cache; faster than a separate
    matmul and subtraction, and than a KD-tree in 16-D: ``docs/design-notes.md``, fused-nn).
    Returns ``(n,) int64``.
    """
    half = (base * base).sum(1).mul_(-0.5)
    bt = base.T
    out = torch.empty(query.shape[0], dtype=torch.long, device=query.device)
    for s in range(0, query.shape[0], chunk):
        out[s:s + chunk] = torch.addmm(half, query[s:s + chunk], bt).argmax(1)
    return out
