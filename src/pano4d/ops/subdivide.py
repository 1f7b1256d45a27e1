"""Linear (midpoint) subdivision of a triangle mesh, once: colour on four times the points of
a mesh without moving its surface (:func:`pano4d.track.color.transfer_colors` with
``subdivide``; ``bench/color.py`` measures what that would give the stream).

Every edge gains its midpoint; every triangle ``(a, b, c)`` becomes four: ``(a, m_ab, m_ca)``,
``(b, m_bc, m_ab)``, ``(c, m_ca, m_bc)`` and ``(m_ab, m_bc, m_ca)``. The edge order is
canonical (the mesh's undirected edges sorted by ``(min(i, j), max(i, j))`` of their vertex
indices, whatever the order of the faces), so two meshes with the same vertices and
triangles subdivide to the same vertices; midpoint ``e`` is vertex ``V + e``.

trimesh's ``trimesh.remesh.subdivide`` does the same split, but its midpoints come in an order
of its own that depends on the face order (Draco's decoded faces come in another order than
the tracked ones); hence the few lines below.
"""

from __future__ import annotations

import numpy as np


def mesh_edges(faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The undirected edges of a mesh in canonical order, and each face's three edges.

    Parameters
    ----------
    faces
        ``(F, 3)`` vertex indices.

    Returns
    -------
    edges : ``(E, 2) int64``
        ``edges[e] = (i, j)``, ``i < j``, sorted by ``i`` then ``j``.
    face_edges : ``(F, 3) int64``
        The edges of each face ``(a, b, c)``: ``(ab, bc, ca)``.
    """
    f = np.asarray(faces, np.int64).reshape(-1, 3)
    a = f.ravel()
    b = f[:, [1, 2, 0]].ravel()
    lo, hi = np.minimum(a, b), np.maximum(a, b)
    n = int(f.max(initial=-1)) + 1
    key = lo * n + hi
    uniq, inv = np.unique(key, return_inverse=True)
    edges = np.stack([uniq // max(n, 1), uniq % max(n, 1)], axis=1)
    return edges, inv.reshape(-1, 3)


def subdivide_faces(faces: np.ndarray, n_vertices: int, face_edges: np.ndarray | None = None) -> np.ndarray:
    """The faces of the mesh subdivided once (:mod:`pano4d.ops.subdivide`'s order).

    Parameters
    ----------
    faces
        ``(F, 3)``.
    n_vertices
        ``V``: midpoint ``e`` is vertex ``V + e``.
    face_edges
        ``(F, 3)`` from :func:`mesh_edges` (computed when ``None``).

    Returns
    -------
    ``(4F, 3) int64``: per face its three corner triangles, then the middle one (face ``f``'s
    four are rows ``f``, ``F + f``, ``2F + f``, ``3F + f``).
    """
    f = np.asarray(faces, np.int64).reshape(-1, 3)
    fe = mesh_edges(f)[1] if face_edges is None else np.asarray(face_edges, np.int64)
    m = fe + int(n_vertices)  # (ab, bc, ca) midpoints
    return np.concatenate([np.stack([f[:, 0], m[:, 0], m[:, 2]], 1), np.stack([f[:, 1], m[:, 1], m[:, 0]], 1),
                           np.stack([f[:, 2], m[:, 2], m[:, 1]], 1), m])


def subdivide_values(values: np.ndarray, edges: np.ndarray) -> np.ndarray:
    """Per-vertex values with each edge's midpoint value (the mean of its ends) appended.

    Parameters
    ----------
    values
        ``(..., V, C)``: positions (metres), colours...
    edges
        ``(E, 2)`` from :func:`mesh_edges`.

    Returns
    -------
    ``(..., V + E, C)``, the input's dtype.
    """
    x = np.asarray(values)
    mid = 0.5 * (x[..., edges[:, 0], :] + x[..., edges[:, 1], :])
    return np.concatenate([x, mid.astype(x.dtype)], axis=-2)
