"""Sequence stage of the tracker: temporal outliers, their re-solve (paper eqs. 5-6), smoothing.

The per-frame stage gives the trajectory matrix ``A`` (``P (N, V, 3)``: reference vertex
``i``'s point on frame ``n``) with per-frame outlier flags. Here:

1. *Temporal outliers*: ``jump = ||c_i^n - (c_i^(n-1) + c_i^(n+1)) / 2||`` above
   ``temporal_outlier`` times that vertex's median jump (and ``temporal_floor_cm``).
2. *Re-solve* every outlier (temporal or per-frame) by minimising
   ``E_refine = E_temporal + w_g E_geodesic`` over candidate points of frame ``n``: the
   ``candidates`` frame vertices nearest to the prediction ``t0`` (the temporal
   interpolation of the nearest inlier frames before and after), within
   ``candidate_radius_cm``, plus the closest point of ``t0`` itself.
   ``E_temporal = ||c^(n+1) + c^(n-1) - 2 t||^2`` (with the inlier neighbours' positions);
   ``E_geodesic`` the mean over the anchors of ``(d_g(t, anchor_k^n) - g_ik)^2`` with
   ``g_ik`` the geodesic distance of the neighbours' points to their anchors (the
   paper's ``d_g(c_i^(n-1), c_k^(n-1))`` and ``d_g(c_i^(n+1), c_k^(n+1))``), or the
   reference's where no neighbour is an inlier. Repeated ``refine_iterations`` times.
3. *Registration* (:func:`register_frames`): frame to frame from the reference outwards,
   each frame started from the previous one moved by the maps' smooth motion, then pulled
   onto the frame's surface by as-rigid-as-possible solves, weakly anchored to the maps.
4. *Smoothing*: each trajectory is smoothed by ``min sum ||z_n - c_n||^2 + mu ||D2 z||^2``
   (the reference frame held fixed), then re-projected onto each frame's surface;
   ``smooth_iterations`` passes. The second difference keeps constant-velocity and
   constant-acceleration motion exactly, so fast motion is not flattened; only what
   changes acceleration within a frame or two (jitter) is damped.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from pano4d.surface import Surface
from pano4d.track.settings import TrackSettings


def temporal_outliers(P: np.ndarray, reference: int, settings: TrackSettings, fps: float = 30.0) -> np.ndarray:
    """``(N, V) bool``: points that jump far beyond their neighbours in time.

    ``||c^n - (c^(n-1) + c^(n+1)) / 2||`` above ``temporal_outlier`` times that vertex's
    median over the sequence and above ``temporal_floor_cm`` (set for 30 fps; at ``fps``
    the floor scales with ``(30 / fps)^2``, as true accelerations per frame do).

    Parameters
    ----------
    P
        ``(N, V, 3)`` trajectories, metres.
    reference
        Reference frame (never an outlier).
    fps
        Frame rate of the sequence.
    """
    N = P.shape[0]
    out = np.zeros(P.shape[:2], bool)
    if N < 3:
        return out
    mid = np.empty_like(P)
    mid[1:-1] = 0.5 * (P[:-2] + P[2:])
    mid[0] = 2 * P[1] - P[2]
    mid[-1] = 2 * P[-2] - P[-3]
    jump = np.linalg.norm(P - mid, axis=2)  # (N, V)
    med = np.median(jump, axis=0)
    floor = settings.temporal_floor_cm / 100.0 * (30.0 / fps) ** 2
    out = jump > np.maximum(settings.temporal_outlier * med, floor)
    out[reference] = False
    return out


def _neighbour_inliers(outlier: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
    """For frame ``n``: ``(V,)`` the nearest earlier and later frame where each vertex is an
    inlier (-1 where none)."""
    N, V = outlier.shape
    prev = np.full(V, -1, np.int64)
    nxt = np.full(V, -1, np.int64)
    todo = np.ones(V, bool)
    for m in range(n - 1, -1, -1):
        hit = todo & ~outlier[m]
        prev[hit] = m
        todo &= ~hit
        if not todo.any():
            break
    todo = np.ones(V, bool)
    for m in range(n + 1, N):
        hit = todo & ~outlier[m]
        nxt[hit] = m
        todo &= ~hit
        if not todo.any():
            break
    return prev, nxt


def resolve_outliers(frames: Sequence[Surface], P: np.ndarray, face: np.ndarray, bary: np.ndarray,
                     outlier: np.ndarray, geodesic: np.ndarray, frame_geodesic: Sequence[np.ndarray],
                     ref_geodesic: np.ndarray, settings: TrackSettings) -> int:
    """Re-solve outliers in place (``P``, ``face``, ``bary``, ``geodesic``); see the module docstring.

    Parameters
    ----------
    frames
        ``N`` frame surfaces.
    P, face, bary
        ``(N, V, 3)``, ``(N, V)``, ``(N, V, 3)`` trajectories as surface points.
    outlier
        ``(N, V) bool``.
    geodesic
        ``(N, V, A)`` distances from each point to the anchors' images on its frame.
    frame_geodesic
        ``N`` arrays ``(V_n, A)``: each frame's distance fields.
    ref_geodesic
        ``(V, A)`` the reference's.

    Returns
    -------
    Number of points moved.
    """
    st = settings
    moved = 0
    radius = st.candidate_radius_cm / 100.0
    for n in range(P.shape[0]):
        idx = np.flatnonzero(outlier[n])
        if idx.size == 0:
            continue
        prev, nxt = _neighbour_inliers(outlier, n)
        prev, nxt = prev[idx], nxt[idx]
        hp, hn = prev >= 0, nxt >= 0
        pp = np.where(hp[:, None], P[np.maximum(prev, 0), idx], 0.0)
        pn = np.where(hn[:, None], P[np.maximum(nxt, 0), idx], 0.0)
        # prediction: linear interpolation in time between the inlier neighbours
        lam = np.where(hp & hn, (n - prev) / np.maximum(nxt - prev, 1), 0.0)[:, None]
        t0 = np.where((hp & hn)[:, None], (1 - lam) * pp + lam * pn,
                      np.where(hp[:, None], pp, np.where(hn[:, None], pn, P[n, idx])))
        gp = np.where(hp[:, None], geodesic[np.maximum(prev, 0), idx], 0.0)
        gn = np.where(hn[:, None], geodesic[np.maximum(nxt, 0), idx], 0.0)
        cnt = hp.astype(np.float64) + hn
        g_target = np.where((cnt > 0)[:, None], (gp + gn) / np.maximum(cnt, 1)[:, None], ref_geodesic[idx])
        g_target = np.where(np.isfinite(g_target), g_target, ref_geodesic[idx])
        S = frames[n]
        k = min(st.candidates, S.n_vertices)
        dist, cand = S.kdtree.query(t0, k=k)
        cand = np.asarray(cand).reshape(len(idx), k)
        dist = np.asarray(dist).reshape(len(idx), k)
        Dn = frame_geodesic[n]
        cand_pos = S.vertices[cand]  # (m, k, 3)
        # closest point of the prediction as one more candidate
        f0, b0, p0, _ = S.closest.query(t0)
        d0 = np.einsum("ij,ijk->ik", b0, Dn[S.faces[f0]])  # (m, A)
        all_pos = np.concatenate([cand_pos, p0[:, None]], axis=1)  # (m, k+1, 3)
        all_geo = np.concatenate([Dn[cand], d0[:, None]], axis=1)  # (m, k+1, A)
        e_t = np.sum((all_pos - t0[:, None]) ** 2, axis=2) * 4.0  # ||c+ + c- - 2t||^2 = 4 ||t0 - t||^2
        diff = all_geo - g_target[:, None]
        diff[~np.isfinite(diff)] = 1.0  # unreachable: a metre off
        e_g = np.mean(diff ** 2, axis=2)
        e = e_t + st.geodesic_weight * e_g
        too_far = np.concatenate([dist > radius, np.zeros((len(idx), 1), bool)], axis=1)
        e[too_far] = np.inf
        best = np.argmin(e, axis=1)
        on_vertex = best < k
        new_pos = all_pos[np.arange(len(idx)), best]
        new_geo = all_geo[np.arange(len(idx)), best]
        # faces / barycentrics of the chosen points
        nf, nb, _, _ = S.closest.query(new_pos)
        nf[~on_vertex], nb[~on_vertex] = f0[~on_vertex], b0[~on_vertex]
        P[n, idx] = np.einsum("ij,ijk->ik", nb, S.vertices[S.faces[nf]])
        face[n, idx], bary[n, idx] = nf, nb
        geodesic[n, idx] = new_geo
        moved += len(idx)
    return moved


def smoothing_matrix(n_frames: int, mu: float, reference: int) -> np.ndarray:
    """``(N, N)`` the linear smoother ``z = S c`` of every trajectory (reference frame fixed)."""
    N = n_frames
    if N < 3 or mu <= 0:
        return np.eye(N)
    D = np.zeros((N - 2, N))
    for j in range(N - 2):
        D[j, j:j + 3] = (1.0, -2.0, 1.0)
    w = np.ones(N)
    w[reference] = 1e8
    A = np.diag(w) + mu * D.T @ D
    return np.linalg.solve(A, np.diag(w))


def smooth_and_project(frames: Sequence[Surface], P: np.ndarray, reference: int, mu: float
                       ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Smooth every trajectory in time (:func:`smoothing_matrix`) and put it back on each
    frame's surface.

    Returns
    -------
    P : ``(N, V, 3)``; face : ``(N, V)``; bary : ``(N, V, 3)``; moved : ``(N, V)`` distance
    each point moved, metres.
    """
    N, V, _ = P.shape
    Z = np.einsum("nm,mvc->nvc", smoothing_matrix(N, mu, reference), P)
    face = np.empty((N, V), np.int64)
    bary = np.empty((N, V, 3))
    out = np.empty_like(P)
    for n in range(N):
        f, b, p, _ = frames[n].closest.query(Z[n])
        face[n], bary[n], out[n] = f, b, p
    return out, face, bary, np.linalg.norm(out - P, axis=2)


def _smooth_field(ctx, field: np.ndarray, weights: np.ndarray, k: int, passes: int) -> np.ndarray:
    """``(V, 3)``: a weighted smooth version of a per-vertex vector field on the reference:
    least squares in its first ``k`` Laplace–Beltrami functions, plus the weighted average
    of the residual over ``passes`` edge rings."""
    phi = ctx.phi[:, :k]
    pw = phi * weights[:, None]
    ata = pw.T @ phi
    ata[np.diag_indices_from(ata)] += 1e-6 * max(float(weights.sum()), 1.0)
    alpha = np.linalg.solve(ata, pw.T @ field)
    low = phi @ alpha
    if passes <= 0:
        return low
    return low + ctx.ring_average(field - low, weights, passes)[0]


class _Arap:
    """As-rigid-as-possible deformation of the reference (uniform edge weights), for the
    frame-to-frame registration. Rest shape: the reference frame."""

    def __init__(self, ctx) -> None:
        R = ctx.surface
        g = R.edge_graph.tocoo()
        self.i, self.j = g.row.astype(np.int64), g.col.astype(np.int64)  # both directions
        V = R.n_vertices
        self.V = V
        self.rest = R.vertices
        self.e0 = self.rest[self.i] - self.rest[self.j]  # (2E, 3)
        import scipy.sparse as sp

        self.sum = sp.csr_matrix((np.ones(len(self.i)), (self.i, np.arange(len(self.i)))), shape=(V, len(self.i)))
        adj = sp.csr_matrix((np.ones(len(self.i)), (self.i, self.j)), shape=(V, V))
        self.L = (sp.diags(np.asarray(adj.sum(1)).ravel()) - adj).tocsr()

    def rotations(self, x: np.ndarray) -> np.ndarray:
        """``(V, 3, 3)`` best rotations of each vertex's 1-ring from rest to ``x``."""
        e = x[self.i] - x[self.j]
        cov = np.einsum("ea,eb->eab", self.e0, e).reshape(-1, 9)
        S = np.asarray(self.sum @ cov).reshape(-1, 3, 3)
        U, _, Vt = np.linalg.svd(S)
        Rm = np.einsum("vba,vcb->vac", Vt, U)  # V U^T
        det = np.linalg.det(Rm)
        bad = det < 0
        if bad.any():
            Vt2 = Vt[bad].copy()
            Vt2[:, 2] *= -1
            Rm[bad] = np.einsum("vba,vcb->vac", Vt2, U[bad])
        return Rm

    def rhs(self, Rm: np.ndarray) -> np.ndarray:
        """``(V, 3)``: ``sum_j (R_i + R_j) / 2 e0_ij``."""
        r = 0.5 * (np.einsum("eab,eb->ea", Rm[self.i], self.e0) + np.einsum("eab,eb->ea", Rm[self.j], self.e0))
        return np.asarray(self.sum @ r)

    def solve(self, x: np.ndarray, stiffness: float, w: np.ndarray, target: np.ndarray) -> np.ndarray:
        """``argmin stiffness * E_arap + sum w ||x - target||^2`` (one local-global step, CG)."""
        import scipy.sparse as sp
        import scipy.sparse.linalg as sla

        Rm = self.rotations(x)
        b = stiffness * self.rhs(Rm) + w[:, None] * target
        A = (stiffness * self.L + sp.diags(w + 1e-9)).tocsr()
        out = np.empty_like(x)
        for c in range(3):
            out[:, c], _ = sla.cg(A, b[:, c], x0=x[:, c], rtol=1e-7, maxiter=200)
        return out


def register_frames(ctx, frames: Sequence[Surface], prior: np.ndarray, reference: int, settings: TrackSettings
                    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Frame-to-frame registration anchored by the reference-to-frame maps.

    Starting at the reference and going out in both directions, frame ``n``'s points
    start from frame ``n -/+ 1``'s moved by the smooth part of the motion the per-frame
    maps see between the two frames (``prior[n] - prior[n -/+ 1]``, robustly fitted by
    :func:`_smooth_field`; ``prior_motion`` scales it), then ``icp_iterations`` times move
    towards their closest points on frame ``n`` (Cauchy weights, ``icp_robust_cm``) and,
    with weight ``prior_pull``, towards the per-frame map's point (which keeps the chain
    from drifting). ``registration="arap"``: each move is an as-rigid-as-possible solve
    (stiffness ``stiffness``, rest shape the reference); ``"smooth"``: a smooth field
    (:func:`_smooth_field`). The closest-point term fixes the normal direction exactly;
    the tangential position follows the smooth motion, so the maps' per-frame noise is not
    redrawn at every frame.

    Returns
    -------
    P : ``(N, V, 3)`` points on the frames; face, bary; dist : ``(N, V)`` last distance to the
    frame before the final projection (metres).
    """
    st = settings
    N, V, _ = prior.shape
    P = np.empty_like(prior)
    face = np.empty((N, V), np.int64)
    bary = np.empty((N, V, 3))
    dist = np.zeros((N, V))
    R = frames[reference]
    P[reference] = R.vertices
    f, b, _, _ = R.closest.query(R.vertices)
    face[reference], bary[reference] = f, b
    arap = _Arap(ctx) if st.registration == "arap" else None
    c = st.icp_robust_cm / 100.0
    for step in (1, -1):
        prev = reference
        for n in range(reference + step, N if step > 0 else -1, step):
            S = frames[n]
            motion = prior[n] - prior[prev]
            mag = np.linalg.norm(motion - np.median(motion, axis=0), axis=1)
            wm = 1.0 / (1.0 + (mag / max(3.0 * float(np.median(mag)), 1e-3)) ** 2)
            x = P[prev] + st.prior_motion * _smooth_field(ctx, motion, wm, st.icp_k, st.detail_iterations)
            for _ in range(st.icp_iterations):
                _, _, p, d = S.closest.query(x)
                w = 1.0 / (1.0 + (d / c) ** 2)
                if arap is None:
                    field = (p - x) + st.prior_pull * (prior[n] - x)
                    x = x + _smooth_field(ctx, field, w, st.icp_k, st.detail_iterations)
                else:
                    tgt = (w[:, None] * p + st.prior_pull * prior[n]) / (w + st.prior_pull)[:, None]
                    x = arap.solve(x, st.stiffness, w + st.prior_pull, tgt)
            f, b, p, d = S.closest.query(x)
            P[n], face[n], bary[n], dist[n] = p, f, b, d
            prev = n
    return P, face, bary, dist


