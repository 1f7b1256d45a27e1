"""Closest points on a triangle mesh, as (face, barycentric coordinates).

trimesh's ``closest_point`` answers the same query through an R-tree with per-query
Python work; on a 13k-vertex body and 20k query points it takes seconds
(``bench/synth.py`` measures both). This kernel gathers candidate triangles from a
KD-tree on vertices and centroids and solves point-triangle distances in a compiled
loop (numba).
Candidates are local (nearest centroids and the fans of the nearest vertices), so the
answer is exact for query points near a mesh of fairly uniform triangles (scans, bodies:
what ground truth needs); far from a mesh with very large triangles it may pick a
near-optimal face. Exactness on bodies is checked against trimesh in the tests.
"""

from __future__ import annotations

import numba as nb
import numpy as np
from scipy.spatial import cKDTree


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
        ``(V, 3)`` positions.
    faces
        ``(F, 3)`` triangles.
    """

    def __init__(self, vertices: np.ndarray, faces: np.ndarray) -> None:
        self.faces = np.ascontiguousarray(faces, np.int64)
        n_vertices = len(vertices)
        # vertex -> incident faces, padded (CSR would be leaner; bodies have valence <= ~12)
        order = np.argsort(self.faces.ravel(), kind="stable")
        fv = self.faces.ravel()[order]
        counts = np.bincount(fv, minlength=n_vertices)
        width = int(counts.max()) if counts.size else 1
        self._vf = -np.ones((n_vertices, width), np.int64)
        starts = np.concatenate([[0], np.cumsum(counts)[:-1]])
        rank = np.arange(fv.size) - starts[fv]
        self._vf[fv, rank] = order // 3
        self._place(vertices)

    def moved(self, vertices: np.ndarray) -> ClosestPoint:
        """The same mesh with its vertices at ``vertices (V, 3)``: a new index that shares
        the connectivity's vertex-to-face table (a deforming mesh queried pass after pass)."""
        if len(vertices) != len(self._vf):
            raise ValueError(f"moved: {len(vertices)} vertices for a mesh of {len(self._vf)}")
        out = object.__new__(ClosestPoint)
        out.faces, out._vf = self.faces, self._vf
        out._place(vertices)
        return out

    def _place(self, vertices: np.ndarray) -> None:
        self.vertices = np.ascontiguousarray(vertices, np.float64)
        tri = self.vertices[self.faces]
        self._centroids = tri.mean(axis=1)
        self._ctree = cKDTree(self._centroids)
        self._vtree = cKDTree(self.vertices)
        edge = np.linalg.norm(tri[:, 1] - tri[:, 0], axis=1)
        self._max_edge = float(edge.max()) if edge.size else 0.0
        # every point of a triangle lies within its radius of its centroid (the exact pass)
        self._radius = np.linalg.norm(tri - self._centroids[:, None], axis=2).max(1) if tri.size else np.zeros(0)
        self._buckets_cache: list | None = None

    def _buckets(self) -> list[tuple[np.ndarray, cKDTree, float]]:
        """The triangles grouped by radius (centroid to farthest corner), each group doubling
        the last one's bound: ``(triangle ids, centroid tree, largest radius)`` per group.

        The exact pass searches each group with its own reach. One global reach (the largest
        triangle's) made every query's ball as wide as the worst sliver's: on a tracked frame
        with a few stretched triangles (a merged contact) the exact pass took 10-50x the
        candidate pass; per group, a ball is as wide as its triangles need."""
        if self._buckets_cache is None:
            r = self._radius
            out = []
            if len(r):
                bound = max(2.0 * float(np.median(r)), 1e-12)
                level = np.maximum(np.ceil(np.log2(np.maximum(r, 1e-300) / bound)), 0).astype(np.int64)
                for lv in np.unique(level):
                    ids = np.flatnonzero(level == lv)
                    out.append((ids, cKDTree(self._centroids[ids]), float(r[ids].max())))
            self._buckets_cache = out
        return self._buckets_cache

    def query(self, points: np.ndarray, k: int = 8, chunk: int = 65536, rings: int = 4, exact: bool = False
              ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Closest surface point of every query point.

        Guarantee: with ``exact=True`` the answer is the closest point over all triangles
        (up to floating-point ties; tested against brute force). Without it, the closest
        point over the candidates below: exact for points on or near the surface (tested:
        ground truth and scan distances query such points), possibly a near-optimal
        triangle for points far from it.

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
        exact
            A second pass over every triangle whose centroid lies within the first pass's
            distance plus the largest centroid-to-corner distance: no triangle outside that
            ball can be closer, so the result is the true closest point. Costs little near
            the surface (the ball holds a few triangles) and up to all triangles far from it.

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
        n = q.shape[0]
        face = np.empty(n, np.int64)
        bary = np.empty((n, 3))
        for s in range(0, n, chunk):
            e = min(n, s + chunk)
            qq = q[s:e]
            _, ic = self._ctree.query(qq, k=min(k, len(self._centroids)), workers=-1)
            ic = np.atleast_2d(ic.reshape(len(qq), -1))
            _, iv = self._vtree.query(qq, k=min(max(rings, 1), len(self.vertices)), workers=-1)
            iv = np.atleast_2d(iv.reshape(len(qq), -1))
            cand = np.ascontiguousarray(np.concatenate([ic, self._vf[iv].reshape(len(qq), -1)], axis=1))
            _closest_on_candidates(qq, self.vertices, self.faces, cand, face[s:e], bary[s:e])
            if exact:
                self._exact_pass(qq, face[s:e], bary[s:e])
        point = np.einsum("ij,ijk->ik", bary, self.vertices[self.faces[face]])
        return face, bary, point, np.linalg.norm(point - q, axis=1)


    #: candidate (query, triangle) pairs one group of the exact pass may hold (32 MB of indices)
    EXACT_BUDGET = 4_000_000

    def _exact_pass(self, q: np.ndarray, face: np.ndarray, bary: np.ndarray) -> None:
        """Re-solve each query over all triangles that could beat its current answer.

        Memory is bounded whatever the distances: the balls' sizes are counted first
        (``return_length``, no lists), and queries are re-solved in groups of at most
        :attr:`EXACT_BUDGET` candidate pairs. A query far from the mesh (a frame 10 m from its
        scan) has every triangle in its ball; it is then tested against all of them, a few
        hundred queries at a time, instead of listing the whole mesh for every query.
        """
        cur = np.einsum("ij,ijk->ik", bary, self.vertices[self.faces[face]])
        dist = np.linalg.norm(cur - q, axis=1) * (1 + 1e-9) + 1e-12
        buckets = self._buckets()
        # per radius group: the triangles whose centroid lies within the answer's distance
        # plus the group's largest radius (no triangle outside can be closer)
        sizes_b = [np.asarray(tree.query_ball_point(q, dist + reach, workers=-1, return_length=True), np.int64)
                   for _, tree, reach in buckets]
        sizes = np.sum(sizes_b, axis=0) if sizes_b else np.zeros(len(q), np.int64)
        # most queries need no more than their first answer: only those with other
        # triangles in reach are re-solved, grouped by ball size to bound the padding
        todo = np.flatnonzero(sizes > 1)
        if not len(todo):
            return
        F = len(self.faces)
        todo = todo[np.argsort(sizes[todo], kind="stable")]
        start = 0
        while start < len(todo):
            width = int(sizes[todo[min(len(todo) - 1, start + 4095)]]) + 1
            n = max(1, min(4096, self.EXACT_BUDGET // width, len(todo) - start))
            grp = todo[start:start + n]
            start += n
            width = int(sizes[grp].max()) + 1
            if width > F // 2:  # nearly every triangle: test them all, without listing balls
                cand = np.broadcast_to(np.arange(F, dtype=np.int64), (len(grp), F)).copy()
            else:
                rows, flat = [], []
                for ids, tree, reach in buckets:
                    balls = tree.query_ball_point(q[grp], dist[grp] + reach, workers=-1)
                    lens = np.fromiter((len(b) for b in balls), np.int64, len(balls))
                    if lens.sum():
                        rows.append(np.repeat(np.arange(len(grp)), lens))
                        flat.append(ids[np.concatenate([np.asarray(b, np.int64) for b in balls])])
                cand = -np.ones((len(grp), width), np.int64)
                if rows:
                    r_all, f_all = np.concatenate(rows), np.concatenate(flat)
                    order = np.argsort(r_all, kind="stable")
                    r_all, f_all = r_all[order], f_all[order]
                    lens = np.bincount(r_all, minlength=len(grp))
                    cand[r_all, np.arange(len(r_all)) - np.repeat(np.cumsum(lens) - lens, lens)] = f_all
                cand[:, -1] = face[grp]  # the first answer stays a candidate: never worse
            f_out, b_out = np.empty(len(grp), np.int64), np.empty((len(grp), 3))
            _closest_on_candidates(np.ascontiguousarray(q[grp]), self.vertices, self.faces, cand, f_out, b_out)
            face[grp], bary[grp] = f_out, b_out


def barycentric_to_points(vertices: np.ndarray, faces: np.ndarray, face: np.ndarray, bary: np.ndarray
                          ) -> np.ndarray:
    """Points ``(N, 3)`` given by triangle ``face (N,)`` and ``bary (N, 3)`` on mesh ``(V, F)``."""
    return np.einsum("ij,ijk->ik", np.asarray(bary, np.float64),
                     np.asarray(vertices, np.float64)[np.asarray(faces)[np.asarray(face)]])
