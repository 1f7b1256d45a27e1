"""Mesh edge graphs and propagation of values along them."""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import dijkstra
from scipy.spatial import cKDTree


def edge_graph(vertices: np.ndarray, faces: np.ndarray) -> sp.csr_matrix:
    """Symmetric ``(V, V)`` CSR graph of the mesh edges weighted by their length (metres)."""
    f = np.asarray(faces, np.int64)
    e = np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]])
    e = np.sort(e, axis=1)
    V = len(vertices)
    key = np.unique(e[:, 0] * V + e[:, 1])  # one int64 per edge: 7x faster than unique(axis=0) at 25k vertices
    e = np.stack([key // V, key % V], axis=1)
    w = np.linalg.norm(vertices[e[:, 0]] - vertices[e[:, 1]], axis=1)
    w = np.maximum(w, 1e-12)  # csgraph treats explicit zeros as missing edges
    g = sp.coo_matrix((np.concatenate([w, w]), (np.concatenate([e[:, 0], e[:, 1]]), np.concatenate([e[:, 1], e[:, 0]]))),
                      shape=(V, V))
    return g.tocsr()


def propagate(values: np.ndarray, known: np.ndarray, vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Give every unknown vertex the value of its nearest known vertex along the mesh edges.

    Parameters
    ----------
    values
        ``(V, ...)`` values, meaningful where ``known``.
    known
        ``(V,) bool``.

    Returns
    -------
    ``(V, ...)`` values; vertices in components without a known vertex take the value of
    the Euclidean-nearest known vertex.
    """
    out = np.array(values, copy=True)
    known = np.asarray(known, bool)
    if known.all() or not known.any():
        return out
    src = np.flatnonzero(known)
    _, _, source = dijkstra(edge_graph(vertices, faces), directed=False, indices=src, min_only=True,
                            return_predecessors=True)
    todo = ~known
    reach = todo & (source >= 0)
    out[reach] = values[source[reach]]
    rest = todo & (source < 0)
    if rest.any():
        near = cKDTree(vertices[src]).query(vertices[rest])[1]
        out[rest] = values[src[near]]
    return out
