"""The paper's correspondence refinement: temporal outliers and their re-solve (eqs. 5-6).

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
   reference's where no neighbour is an inlier. Repeated ``iterations`` times.

The re-solved trajectories are the reference map's points that the registration
(:mod:`pano4d.track.register`) follows; it, not these points, gives the tracked surface.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from pano4d.surface import Surface
from pano4d.track.settings import RefineSettings, per_frame_scale

#: vertices per block of :func:`temporal_outliers`
_BLOCK = 2048


def temporal_outliers(P: np.ndarray, reference: int, settings: RefineSettings, fps: float = 30.0) -> np.ndarray:
    """``(N, V) bool``: points that jump far beyond their neighbours in time.

    ``||c^n - (c^(n-1) + c^(n+1)) / 2||`` above ``temporal_outlier`` times that vertex's
    median over the sequence and above ``temporal_floor_cm`` (set for 30 fps; at ``fps``
    the floor scales with :func:`~pano4d.track.settings.per_frame_scale`, as true
    accelerations per frame do).

    Parameters
    ----------
    P
        ``(N, V, 3)`` trajectories, metres.
    reference
        Reference frame (never an outlier).
    fps
        Frame rate of the sequence.
    """
    N, V = P.shape[:2]
    out = np.zeros((N, V), bool)
    if N < 3:
        return out
    floor = settings.temporal_floor_cm / 100.0 * per_frame_scale(fps)
    # in blocks of vertices: the temporaries are (N, block, 3), not (N, V, 3) (each vertex's
    # figures are its own, so the result is the same as in one go)
    for a in range(0, V, _BLOCK):
        Q = P[:, a : a + _BLOCK]
        mid = np.empty_like(Q)
        mid[1:-1] = 0.5 * (Q[:-2] + Q[2:])
        mid[0] = 2 * Q[1] - Q[2]
        mid[-1] = 2 * Q[-2] - Q[-3]
        jump = np.linalg.norm(Q - mid, axis=2)  # (N, block)
        med = np.median(jump, axis=0)
        out[:, a : a + _BLOCK] = jump > np.maximum(settings.temporal_outlier * med, floor)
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
                     ref_geodesic: np.ndarray, settings: RefineSettings, release: bool = False) -> int:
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
        ``(N, V, A)`` distances from each point to the anchors' images on its frame (any
        float type; updated in place for the points moved).
    frame_geodesic
        ``N`` arrays ``(V_n, A)``: each frame's distance fields, read once per frame with
        outliers (a lazy sequence keeps them on disk).
    ref_geodesic
        ``(V, A)`` the reference's.
    release
        Drop each frame's caches (:meth:`~pano4d.surface.Surface.drop_caches`: its k-d tree
        and closest-point index) once its outliers are re-solved, so a long sequence holds
        one frame's search structures at a time, not every frame's.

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
        gp = np.where(hp[:, None], geodesic[np.maximum(prev, 0), idx].astype(np.float64), 0.0)
        gn = np.where(hn[:, None], geodesic[np.maximum(nxt, 0), idx].astype(np.float64), 0.0)
        cnt = hp.astype(np.float64) + hn
        g_target = np.where((cnt > 0)[:, None], (gp + gn) / np.maximum(cnt, 1)[:, None], ref_geodesic[idx])
        g_target = np.where(np.isfinite(g_target), g_target, ref_geodesic[idx])
        S = frames[n]
        k = min(st.candidates, S.n_vertices)
        dist, cand = S.kdtree.query(t0, k=k)
        cand = np.asarray(cand).reshape(len(idx), k)
        dist = np.asarray(dist).reshape(len(idx), k)
        Dn = np.asarray(frame_geodesic[n], np.float64)
        cand_pos = S.vertices[cand]  # (m, k, 3)
        # closest point of the prediction as one more candidate
        f0, b0, p0, _ = S.closest.query(t0)
        d0 = np.einsum("ij,ijk->ik", b0, Dn[S.faces[f0]])  # (m, A)
        all_pos = np.concatenate([cand_pos, p0[:, None]], axis=1)  # (m, k+1, 3)
        all_geo = np.concatenate([Dn[cand], d0[:, None]], axis=1)  # (m, k+1, A)
        e_t = np.sum((all_pos - t0[:, None]) ** 2, axis=2) * 4.0  # ||c+ + c- - 2t||^2 = 4 ||t0 - t||^2
        with np.errstate(invalid="ignore"):  # inf - inf where both are unreachable: handled below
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
        if release:
            S.drop_caches()
    return moved
