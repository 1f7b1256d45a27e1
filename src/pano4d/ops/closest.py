"""Closest points on a triangle mesh, as (face, barycentric coordinates).

trimesh's ``closest_point`` answers the same query through an R-tree with per-query
Python work; on a 13k-vertex body and 20k query points it takes seconds
(``bench/synth.py`` measures both). This kernel gathers candidate triangles from a
KD-tree on vertices and centroids and solves point-triangle distances vectorised.
Candidates are local (nearest centroids and the fans of the nearest vertices), so the
answer is exact for query points near a mesh of fairly uniform triangles (scans, bodies:
what ground truth needs); far from a mesh with very large triangles it may pick a
near-optimal face. Exactness on bodies is checked against trimesh in the tests.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree


def closest_point_triangles(p: np.ndarray, a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
    """Barycentric coordinates ``(N, 3)`` of the closest point of triangles ``abc`` to ``p``.

    All inputs ``(N, 3)``; Ericson, *Real-Time Collision Detection*, 5.1.5, vectorised.
    """
    ab, ac, ap = b - a, c - a, p - a
    d1 = np.einsum("ij,ij->i", ab, ap)
    d2 = np.einsum("ij,ij->i", ac, ap)
    bp = p - b
    d3 = np.einsum("ij,ij->i", ab, bp)
    d4 = np.einsum("ij,ij->i", ac, bp)
    cp = p - c
    d5 = np.einsum("ij,ij->i", ab, cp)
    d6 = np.einsum("ij,ij->i", ac, cp)
    n = p.shape[0]
    out = np.zeros((n, 3))
    done = np.zeros(n, bool)

    def assign(mask: np.ndarray, w: np.ndarray) -> None:
        m = mask & ~done
        out[m] = w[m] if w.ndim == 2 else w
        done[m] = True

    with np.errstate(divide="ignore", invalid="ignore"):
        assign((d1 <= 0) & (d2 <= 0), np.array([1.0, 0, 0]))
        assign((d3 >= 0) & (d4 <= d3), np.array([0.0, 1, 0]))
        assign((d6 >= 0) & (d5 <= d6), np.array([0.0, 0, 1]))
        vc = d1 * d4 - d3 * d2
        v = d1 / (d1 - d3)
        assign((vc <= 0) & (d1 >= 0) & (d3 <= 0), np.stack([1 - v, v, np.zeros(n)], 1))
        vb = d5 * d2 - d1 * d6
        w = d2 / (d2 - d6)
        assign((vb <= 0) & (d2 >= 0) & (d6 <= 0), np.stack([1 - w, np.zeros(n), w], 1))
        va = d3 * d6 - d5 * d4
        w = (d4 - d3) / ((d4 - d3) + (d5 - d6))
        assign((va <= 0) & ((d4 - d3) >= 0) & ((d5 - d6) >= 0), np.stack([np.zeros(n), 1 - w, w], 1))
        denom = 1.0 / (va + vb + vc)
        v = vb * denom
        w = vc * denom
        inside = np.stack([1 - v - w, v, w], 1)
        inside[~np.isfinite(inside).all(1)] = 1.0 / 3.0  # degenerate triangle
        assign(np.ones(n, bool), inside)
    # degenerate (zero-area) triangles can make an edge branch divide 0 by 0: fall back to
    # the nearest corner, which is exact for a collapsed triangle
    bad = ~np.isfinite(out).all(axis=1)
    if bad.any():
        corners = np.stack([a[bad], b[bad], c[bad]], axis=1)
        k = np.argmin(np.linalg.norm(corners - p[bad, None, :], axis=2), axis=1)
        out[bad] = np.eye(3)[k]
    return out


class ClosestPoint:
    """Closest-point queries on one mesh (the index is built once).

    Parameters
    ----------
    vertices
        ``(V, 3)`` positions.
    faces
        ``(F, 3)`` triangles.
    """

    def __init__(self, vertices: np.ndarray, faces: np.ndarray) -> None:
        self.vertices = np.asarray(vertices, np.float64)
        self.faces = np.asarray(faces, np.int64)
        tri = self.vertices[self.faces]
        self._centroids = tri.mean(axis=1)
        self._ctree = cKDTree(self._centroids)
        self._vtree = cKDTree(self.vertices)
        # vertex -> incident faces, padded (CSR would be leaner; bodies have valence <= ~12)
        order = np.argsort(self.faces.ravel(), kind="stable")
        fv = self.faces.ravel()[order]
        counts = np.bincount(fv, minlength=len(self.vertices))
        width = int(counts.max()) if counts.size else 1
        self._vf = -np.ones((len(self.vertices), width), np.int64)
        starts = np.concatenate([[0], np.cumsum(counts)[:-1]])
        rank = np.arange(fv.size) - starts[fv]
        self._vf[fv, rank] = order // 3
        edge = np.linalg.norm(tri[:, 1] - tri[:, 0], axis=1)
        self._max_edge = float(edge.max()) if edge.size else 0.0

    def query(self, points: np.ndarray, k: int = 8, chunk: int = 65536, rings: int = 4
              ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Closest surface point of every query point.

        Parameters
        ----------
        points
            ``(N, 3)`` query points.
        k
            Candidate triangles from the ``k`` nearest centroids, plus the triangles around
            the ``rings`` nearest vertices.
        rings
            Number of nearest vertices whose incident triangles are candidates (fewer:
            faster, still exact for points on or very near the surface).

        Returns
        -------
        face : ``(N,) int64``
            Triangle holding the closest point.
        bary : ``(N, 3) float64``
            Its barycentric coordinates in that triangle.
        point : ``(N, 3) float64``
            The closest point.
        distance : ``(N,) float64``
            Euclidean distance to it.
        """
        q = np.asarray(points, np.float64).reshape(-1, 3)
        n = q.shape[0]
        face = np.empty(n, np.int64)
        bary = np.empty((n, 3))
        for s in range(0, n, chunk):
            e = min(n, s + chunk)
            qq = q[s:e]
            _, ic = self._ctree.query(qq, k=min(k, len(self._centroids)))
            ic = np.atleast_2d(ic.reshape(len(qq), -1))
            _, iv = self._vtree.query(qq, k=min(max(rings, 1), len(self.vertices)))
            iv = np.atleast_2d(iv.reshape(len(qq), -1))
            cand = np.concatenate([ic, self._vf[iv].reshape(len(qq), -1)], axis=1)
            m = cand.shape[1]
            valid = cand >= 0
            cand_safe = np.where(valid, cand, cand[:, :1])
            flat = cand_safe.ravel()
            tri = self.vertices[self.faces[flat]]
            pp = np.repeat(qq, m, axis=0)
            w = closest_point_triangles(pp, tri[:, 0], tri[:, 1], tri[:, 2])
            cp = np.einsum("ij,ijk->ik", w, tri)
            d2 = np.einsum("ij,ij->i", cp - pp, cp - pp).reshape(len(qq), m)
            d2[~valid] = np.inf
            best = np.argmin(d2, axis=1)
            rows = np.arange(len(qq))
            face[s:e] = cand_safe[rows, best]
            bary[s:e] = w.reshape(len(qq), m, 3)[rows, best]
        point = np.einsum("ij,ijk->ik", bary, self.vertices[self.faces[face]])
        return face, bary, point, np.linalg.norm(point - q, axis=1)


def barycentric_to_points(vertices: np.ndarray, faces: np.ndarray, face: np.ndarray, bary: np.ndarray
                          ) -> np.ndarray:
    """Points ``(N, 3)`` given by triangle ``face (N,)`` and ``bary (N, 3)`` on mesh ``(V, F)``."""
    return np.einsum("ij,ijk->ik", np.asarray(bary, np.float64),
                     np.asarray(vertices, np.float64)[np.asarray(faces)[np.asarray(face)]])
