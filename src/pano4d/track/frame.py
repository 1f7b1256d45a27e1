"""Per-frame work of the tracker: reference -> frame map, robust fit, surface points, outliers.

Frames are independent given the reference (:class:`ReferenceContext`, computed once per
sequence), so this stage can run in any order, in parallel, and be resumed.

For frame ``n`` (a :class:`~pano4d.surface.Surface`):

1. *Map*: the shipped descriptor + voting, refined by ZoomOut, from the reference to
   the frame (:meth:`pano4d.match.Matcher.match`): a target vertex ``y_i`` per
   reference vertex ``i``.
2. *Robust fit*: the displacement field ``d_i = y_i - v_i`` is fitted in the first
   ``fit_k`` Laplace–Beltrami functions of the reference (``Phi alpha``, ridge on the
   eigenvalues), by reweighted least squares with Cauchy weights. Map outliers (a patch on
   the wrong limb, a vertex snapped across a gap) are the vertices the smooth field
   cannot explain.
3. *Detail*: the residual ``y - (v + Phi alpha)`` of the inliers is averaged over the
   reference's edges (a few Jacobi passes) and added back: the fine deformation the
   basis cannot hold comes back, the per-vertex snapping noise of a vertex-to-vertex map
   is averaged away.
4. *Surface points*: the result is projected to its closest point on the frame (face +
   barycentric coordinates), so a trajectory is not quantised to the frame's vertices.
   A point that had to move more than ``far_cm`` has no counterpart on this frame (a
   merged or missing region) and gets a low confidence.
5. *Geodesic consistency*: heat-method geodesic distances from ``anchors`` reference
   vertices (computed once) against those from the anchors' images on the frame; a
   vertex whose median relative distortion exceeds ``geodesic_outlier`` is an outlier.
   Anchors that are themselves inconsistent are dropped first.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp

from pano4d.match.matcher import Matcher
from pano4d.ops.device import numpy_blas_single_thread
from pano4d.ops.sampling import farthest_points
from pano4d.surface import Surface
from pano4d.track.settings import FrameSettings


@dataclass
class FrameResult:
    """What the per-frame stage gives for one frame (``V`` = reference vertices).

    Attributes
    ----------
    face
        ``(V,) int64`` face of the frame holding each reference vertex's point.
    bary
        ``(V, 3) float64`` barycentric coordinates in that face.
    points
        ``(V, 3) float64`` the points, metres.
    confidence
        ``(V,) float32`` in ``[0, 1]``.
    outlier
        ``(V,) bool`` map or geodesic outliers.
    geodesic
        ``(V, A) float32`` geodesic distance on the frame from each point to the images of
        the reference anchors (``inf`` where unreachable), metres.
    matched
        ``(V,) int64`` the matcher's target vertex (before the fit), for baselines.
    frame_geodesic
        ``(V_n, A) float32`` the frame's geodesic distance fields from the anchors' images
        (the re-solve of outliers evaluates ``E_geodesic`` at candidate vertices).
    stats
        JSON-able per-frame figures (outlier shares, seconds per step).
    neighbour
        The neighbouring frame matched to this one (-1: none).
    neighbour_map
        ``(V_nb,) int64`` this frame's vertex for each vertex of the neighbour (empty: none).
    """

    face: np.ndarray
    bary: np.ndarray
    points: np.ndarray
    confidence: np.ndarray
    outlier: np.ndarray
    geodesic: np.ndarray
    matched: np.ndarray
    frame_geodesic: np.ndarray
    stats: dict
    neighbour: int = -1
    neighbour_map: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))

    def arrays(self) -> dict[str, np.ndarray]:
        return {"face": self.face, "bary": self.bary, "points": self.points, "confidence": self.confidence,
                "outlier": self.outlier, "geodesic": self.geodesic, "matched": self.matched,
                "frame_geodesic": self.frame_geodesic, "neighbour": np.int64(self.neighbour),
                "neighbour_map": self.neighbour_map.astype(np.int64)}


class ReferenceContext:
    """Everything about the reference frame computed once per sequence.

    Parameters
    ----------
    surface
        The reference frame.
    matcher
        The matcher (its model describes the reference once).
    settings
        :class:`~pano4d.track.settings.FrameSettings`.
    """

    def __init__(self, surface: Surface, matcher: Matcher, settings: FrameSettings) -> None:
        self.surface = surface
        self.matcher = matcher
        self.settings = settings
        st = settings
        matcher.describe(surface)
        zb = surface.basis(st.zoomout.k, st.zoomout.resolution)  # ZoomOut's basis, once
        if st.fit_k <= zb.vectors.shape[1]:
            b = zb
        else:
            b = surface.basis(st.fit_k, st.zoomout.resolution)
        k = min(st.fit_k, b.vectors.shape[1])
        self.phi = np.ascontiguousarray(b.vectors[:, :k])  # (V, k)
        self.eigenvalues = np.asarray(b.values[:k], np.float64)
        v = surface.vertices
        used = np.flatnonzero(surface.used)
        self.anchors = used[farthest_points(v[used], min(st.anchors, len(used)))]
        self.geodesic = surface.geodesics(self.anchors).astype(np.float32)  # (V, A)
        g = surface.edge_graph.copy()
        g.data[:] = 1.0
        deg = np.asarray(g.sum(1)).ravel()
        # averaging operator over the 1-ring including the vertex itself
        self.average = (sp.diags(1.0 / (deg + 1.0)) @ (g + sp.identity(len(v)))).tocsr()

    @property
    def n_vertices(self) -> int:
        return self.surface.n_vertices

    def ring_average(self, values: np.ndarray, weights: np.ndarray, passes: int) -> tuple[np.ndarray, np.ndarray]:
        """Weighted average of ``values (V, c)`` over ``passes`` rings of the reference's edges.

        Returns
        -------
        mean : ``(V, c)``; support : ``(V,)`` the averaged weight (near 0 where no weighted
        vertex lies within reach).
        """
        num = values * weights[:, None]
        den = np.asarray(weights, np.float64)
        for _ in range(passes):
            num = self.average @ num
            den = self.average @ den
        return num / np.maximum(den, 1e-9)[:, None], den


def _cauchy(r: np.ndarray, c: float) -> np.ndarray:
    return 1.0 / (1.0 + (r / c) ** 2)


def fit_displacement(ctx: ReferenceContext, targets: np.ndarray, weights: np.ndarray | None = None
                     ) -> tuple[np.ndarray, np.ndarray]:
    """Robust smooth fit of the displacement ``targets - reference vertices``.

    Parameters
    ----------
    ctx
        The reference.
    targets
        ``(V, 3)`` matched points, metres.
    weights
        ``(V,)`` prior weights (``None``: 1).

    Returns
    -------
    fitted : ``(V, 3)`` reference vertices plus the fitted field; weights : ``(V,)`` the
    final robust weights.
    """
    st = ctx.settings
    phi = ctx.phi
    d = np.asarray(targets, np.float64) - ctx.surface.vertices
    w0 = np.ones(len(d)) if weights is None else np.asarray(weights, np.float64)
    w = w0.copy()
    V = len(d)
    ridge = st.fit_ridge * V * ctx.eigenvalues
    alpha = np.zeros((phi.shape[1], 3))
    for _ in range(max(1, st.fit_iterations)):
        pw = phi * w[:, None]
        ata = pw.T @ phi
        ata[np.diag_indices_from(ata)] += ridge + 1e-9 * V
        alpha = np.linalg.solve(ata, pw.T @ d)
        r = np.linalg.norm(phi @ alpha - d, axis=1)
        c = max(1.4826 * float(np.median(r)) * 2.0, 0.005)
        w = w0 * _cauchy(r, c)
    return ctx.surface.vertices + phi @ alpha, w


def match_frame(ctx: ReferenceContext, surface: Surface, index: int = -1, neighbour: Surface | None = None,
                neighbour_index: int = -1) -> FrameResult:
    """The per-frame stage for one frame (see the module docstring).

    Parameters
    ----------
    ctx
        The reference.
    surface
        The frame.
    index
        Frame index (for the stats only).
    neighbour
        The neighbouring frame on the reference's side, also matched to this one
        (:attr:`FrameSettings.neighbour_map`), or ``None``.
    neighbour_index
        Its index.
    """
    import time

    st = ctx.settings
    ref = ctx.surface
    t0 = time.perf_counter()
    corr = ctx.matcher.match(ref, surface, zoomout=st.zoomout)
    t1 = time.perf_counter()
    y = surface.vertices[corr.target_vertex]
    # BLAS on one thread: the same sums in the same order whatever the worker's thread count,
    # so a Dask run gives the serial run's points to the last bit (the registration after
    # this stage amplifies a 1e-16 difference into micrometres)
    with numpy_blas_single_thread():
        fitted, _ = fit_displacement(ctx, y, None)
    resid = y - fitted
    r = np.linalg.norm(resid, axis=1)
    scale = 1.4826 * float(np.median(r))
    map_out = r > max(st.map_outlier_cm / 100.0, 4.0 * scale)
    # detail: average the inliers' residual over the reference's edges, add it back
    detail, support = ctx.ring_average(resid, (~map_out).astype(np.float64), st.detail_iterations)
    detail[support < 1e-6] = 0.0
    x = fitted + detail
    face, bary, points, dist = surface.closest.query(x)
    t2 = time.perf_counter()
    geo, geo_out, kept, D = geodesic_check(ctx, surface, face, bary, points)
    t3 = time.perf_counter()
    far = dist > st.far_cm / 100.0
    outlier = map_out | geo_out
    conf = (np.exp(-(dist / max(st.far_cm / 100.0, 1e-6)) ** 2)
            * np.where(map_out, 0.25, 1.0) * np.where(geo_out, 0.25, 1.0)).astype(np.float32)
    nb_map = np.zeros(0, np.int64)
    if neighbour is not None:
        nb_map = ctx.matcher.match(neighbour, surface, zoomout=st.neighbour_zoomout).target_vertex.astype(np.int64)
    t4 = time.perf_counter()
    stats = {"frame": int(index), "map_outliers": float(map_out.mean()), "geodesic_outliers": float(geo_out.mean()),
             "far": float(far.mean()), "anchors_kept": int(kept), "mean_fit_residual_cm": float(100 * r.mean()),
             "seconds": {"match": t1 - t0, "fit": t2 - t1, "geodesic": t3 - t2, "neighbour_match": t4 - t3}}
    return FrameResult(face, bary, points, conf, outlier, geo, corr.target_vertex.astype(np.int64),
                       D.astype(np.float32), stats, int(neighbour_index) if neighbour is not None else -1, nb_map)


def geodesic_check(ctx: ReferenceContext, surface: Surface, face: np.ndarray, bary: np.ndarray,
                   points: np.ndarray) -> tuple[np.ndarray, np.ndarray, int, np.ndarray]:
    """Geodesic consistency of surface points against the reference.

    Returns
    -------
    geodesic : ``(V, A) float32`` frame geodesics from each point to the anchors' images;
    outlier : ``(V,) bool``; kept : anchors that passed their own consistency test;
    field : ``(V_n, A)`` the frame's distance fields.
    """
    st = ctx.settings
    a = ctx.anchors
    img = surface.kdtree.query(points[a])[1]
    D = surface.geodesics(img)  # (V_n, A)
    Dp = np.einsum("ij,ijk->ik", bary, D[surface.faces[face]])  # (V, A) at the points
    Dp[~np.isfinite(Dp)] = np.inf
    Dr = ctx.geodesic.astype(np.float64)
    floor = 0.05  # metres: short distances carry no relative information
    with np.errstate(invalid="ignore"):  # inf - inf (unreachable on both): nan, set to 1 below
        rel = np.abs(Dp - Dr) / np.maximum(Dr, floor)
    rel[~np.isfinite(rel)] = 1.0
    # anchors first: an anchor mapped to the wrong place distorts every distance from it
    ra = rel[a]  # (A, A)
    good = np.median(ra, axis=0) <= st.geodesic_outlier
    if good.sum() < 3:
        good = np.ones(len(a), bool)
    score = np.median(rel[:, good], axis=1)
    return Dp.astype(np.float32), score > st.geodesic_outlier, int(good.sum()), D
