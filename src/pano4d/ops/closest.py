"""Closest points on a triangle mesh, as (face, barycentric coordinates).

The search is libigl's AABB tree (``igl.AABB``), exact over all triangles. It replaced a
kernel of our own (candidate triangles from KD-trees on vertices and centroids, then an
exact pass over every triangle in reach), measured on a 15k-vertex scan: 100k surface
points in 0.31 s against 3.2 s for our exact pass and 0.65 s for its candidate pass alone,
the same distances to 2e-16. trimesh's ``closest_point`` (an R-tree with per-query Python
work) takes seconds for 20k points and misses a closer face now and then.
The barycentric coordinates of the answer come from a compiled point-triangle kernel
(numba) on the triangle libigl names; it also answers per-row triangle lists
(:func:`closest_point_triangles`), which no mesh library does.
"""

from __future__ import annotations

import igl
import numba as nb
import numpy as np


@nb.njit(cache=True, inline="always")
def _bary(px, py, pz, ax, ay, az, bx, by, bz, cx, cy, cz):
    """Barycentric coordinates of the closest point of triangle abc to p (Ericson,
    *Real-Time Collision Detection*, 5.1.5: vertex, edge, then face regions)."""
    abx, aby, abz = bx - ax, by - ay, bz - az
    acx, acy, acz = cx - ax, cy - ay, cz - az
    apx, apy, apz = px - ax, py - ay, pz - az
    d1 = abx * apx + aby * apy + abz * apz
    d2 = acx * apx + acy * apy + acz * apz
    if d1 <= 0.0 and d2 <= 0.0:
        return 1.0, 0.0, 0.0
    bpx, bpy, bpz = px - bx, py - by, pz - bz
    d3 = abx * bpx + aby * bpy + abz * bpz
    d4 = acx * bpx + acy * bpy + acz * bpz
    if d3 >= 0.0 and d4 <= d3:
        return 0.0, 1.0, 0.0
    cpx, cpy, cpz = px - cx, py - cy, pz - cz
    d5 = abx * cpx + aby * cpy + abz * cpz
    d6 = acx * cpx + acy * cpy + acz * cpz
    if d6 >= 0.0 and d5 <= d6:
        return 0.0, 0.0, 1.0
    vc = d1 * d4 - d3 * d2
    if vc <= 0.0 and d1 >= 0.0 and d3 <= 0.0:
        den = d1 - d3
        if den != 0.0:
            v = d1 / den
            return 1.0 - v, v, 0.0
        return _nearest_corner(px, py, pz, ax, ay, az, bx, by, bz, cx, cy, cz)
    vb = d5 * d2 - d1 * d6
    if vb <= 0.0 and d2 >= 0.0 and d6 <= 0.0:
        den = d2 - d6
        if den != 0.0:
            w = d2 / den
            return 1.0 - w, 0.0, w
        return _nearest_corner(px, py, pz, ax, ay, az, bx, by, bz, cx, cy, cz)
    va = d3 * d6 - d5 * d4
    if va <= 0.0 and d4 - d3 >= 0.0 and d5 - d6 >= 0.0:
        den = (d4 - d3) + (d5 - d6)
        if den != 0.0:
            w = (d4 - d3) / den
            return 0.0, 1.0 - w, w
        return _nearest_corner(px, py, pz, ax, ay, az, bx, by, bz, cx, cy, cz)
    den = va + vb + vc
    if den == 0.0 or not np.isfinite(den):  # degenerate triangle
        return 1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0
    v = vb / den
    w = vc / den
    return 1.0 - v - w, v, w


@nb.njit(cache=True, inline="always")
def _nearest_corner(px, py, pz, ax, ay, az, bx, by, bz, cx, cy, cz):
    """A collapsed triangle: its nearest corner is exact."""
    da = (px - ax) ** 2 + (py - ay) ** 2 + (pz - az) ** 2
    db = (px - bx) ** 2 + (py - by) ** 2 + (pz - bz) ** 2
    dc = (px - cx) ** 2 + (py - cy) ** 2 + (pz - cz) ** 2
    if da <= db and da <= dc:
        return 1.0, 0.0, 0.0
    if db <= dc:
        return 0.0, 1.0, 0.0
    return 0.0, 0.0, 1.0


@nb.njit(cache=True, parallel=True)
def _closest_on_candidates(q: np.ndarray, vertices: np.ndarray, faces: np.ndarray, cand: np.ndarray,
                           face: np.ndarray, bary: np.ndarray) -> None:
    """For each query ``q[i]`` the closest point over triangles ``cand[i] (m,)`` (-1: none),
    written to ``face[i]`` and ``bary[i]``. Our own kernel: the vectorised NumPy version of
    the same test spent most of a query on temporaries (``docs/design-notes.md``,
    closest-kernel); no mesh library answers per-point candidate lists."""
    n, m = cand.shape
    for i in nb.prange(n):
        px, py, pz = q[i, 0], q[i, 1], q[i, 2]
        best = np.inf
        bf, bu, bv, bw = cand[i, 0], 1.0, 0.0, 0.0
        for j in range(m):
            f = cand[i, j]
            if f < 0:
                continue
            a, b, c = faces[f, 0], faces[f, 1], faces[f, 2]
            ax, ay, az = vertices[a, 0], vertices[a, 1], vertices[a, 2]
            bx, by, bz = vertices[b, 0], vertices[b, 1], vertices[b, 2]
            cx, cy, cz = vertices[c, 0], vertices[c, 1], vertices[c, 2]
            u, v, w = _bary(px, py, pz, ax, ay, az, bx, by, bz, cx, cy, cz)
            dx = u * ax + v * bx + w * cx - px
            dy = u * ay + v * by + w * cy - py
            dz = u * az + v * bz + w * cz - pz
            d2 = dx * dx + dy * dy + dz * dz
            if d2 < best:
                best, bf, bu, bv, bw = d2, f, u, v, w
        face[i] = bf
        bary[i, 0], bary[i, 1], bary[i, 2] = bu, bv, bw


def closest_point_triangles(p: np.ndarray, a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
    """Barycentric coordinates ``(N, 3)`` of the closest point of triangles ``abc`` to ``p``.

    All inputs ``(N, 3)`` (row ``i``: point ``p[i]``, triangle ``a[i] b[i] c[i]``).
    """
    p = np.ascontiguousarray(p, np.float64)
    n = len(p)
    verts = np.ascontiguousarray(np.stack([a, b, c], axis=1).reshape(-1, 3), np.float64)
    faces = np.arange(3 * n, dtype=np.int64).reshape(n, 3)
    face, bary = np.empty(n, np.int64), np.empty((n, 3))
    _closest_on_candidates(p, verts, faces, np.arange(n, dtype=np.int64)[:, None], face, bary)
    return bary


class ClosestPoint:
    """Closest-point queries on one mesh (the index is built once).

    Parameters
    ----------
    vertices
        ``(V, 3)`` positions, metres (any unit: distances come back in it).
    faces
        ``(F, 3)`` triangles, ``F >= 1``; degenerate ones (slivers, points) are allowed.
    """

    def __init__(self, vertices: np.ndarray, faces: np.ndarray) -> None:
        self.faces = np.ascontiguousarray(faces, np.int64).reshape(-1, 3)
        if not len(self.faces):
            raise ValueError("closest points: a mesh without triangles")
        self._place(vertices)

    def moved(self, vertices: np.ndarray) -> ClosestPoint:
        """The same mesh with its vertices at ``vertices (V, 3)``: a new index on the same
        triangles (a deforming mesh queried pass after pass)."""
        if len(vertices) != len(self.vertices):
            raise ValueError(f"moved: {len(vertices)} vertices for a mesh of {len(self.vertices)}")
        out = object.__new__(ClosestPoint)
        out.faces = self.faces
        out._place(vertices)
        return out

    def _place(self, vertices: np.ndarray) -> None:
        self.vertices = np.ascontiguousarray(vertices, np.float64).reshape(-1, 3)
        if len(self.faces) and (self.faces.min() < 0 or self.faces.max() >= len(self.vertices)):
            raise ValueError(f"closest points: a triangle names a vertex outside 0..{len(self.vertices) - 1}")
        self._tree = igl.AABB()
        self._tree.init(self.vertices, self.faces)

    def query(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """The closest surface point of every query point, exact over all triangles (up to
        floating-point ties; tested against brute force near, inside and far from the mesh).

        Parameters
        ----------
        points
            ``(N, 3)`` query points.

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
        q = np.ascontiguousarray(np.asarray(points, np.float64).reshape(-1, 3))
        if not len(q):
            return np.zeros(0, np.int64), np.zeros((0, 3)), np.zeros((0, 3)), np.zeros(0)
        _, face, _ = self._tree.squared_distance(self.vertices, self.faces, q)
        face = np.ascontiguousarray(face, np.int64).reshape(-1)
        bary = np.empty((len(q), 3))
        # the coordinates on libigl's triangle (the same point, and defined on slivers)
        _closest_on_candidates(q, self.vertices, self.faces, face[:, None].copy(), face, bary)
        point = np.einsum("ij,ijk->ik", bary, self.vertices[self.faces[face]])
        return face, bary, point, np.linalg.norm(point - q, axis=1)


def barycentric_to_points(vertices: np.ndarray, faces: np.ndarray, face: np.ndarray, bary: np.ndarray
                          ) -> np.ndarray:
    """Points ``(N, 3)`` given by triangle ``face (N,)`` and ``bary (N, 3)`` on mesh ``(V, F)``."""
    return np.einsum("ij,ijk->ik", np.asarray(bary, np.float64),
                     np.asarray(vertices, np.float64)[np.asarray(faces)[np.asarray(face)]])
