"""Spectral refinement of a correspondence: ZoomOut (Melzi et al. 2019) seeded by the voting map.

Voting gets most of the body right but leaves local outliers and a patchy, noisy map
(each vertex decides alone). ZoomOut turns a point map into a *functional map* in the
low Laplace–Beltrami eigenbasis, which is smooth by construction, and back, growing
the basis step by step:

1. ``Phi_s (V_s, K)``, ``Phi_t (V_t, K)``: the first ``K`` eigenvectors of each
   mesh's cotangent Laplacian (``robust_laplacian``, so scans with non-manifold
   edges, holes or several components work), both meshes scaled to unit area first;
   by default (:class:`ZoomOutSettings`) ``K = 160``, solved on a 4,000-vertex
   quadric-decimated copy and interpolated at the closest points.
2. With ``k`` basis functions, the map ``T`` gives ``C = argmin ||Phi_s[:, :k] C -
   Phi_t[T, :k]||`` (least squares over a farthest-point sample of the source; ``C``
   is the functional map pulling target functions back to the source).
3. The new map sends each source vertex to the target vertex whose ``Phi_t[:, :k] C^T``
   row is nearest to its ``Phi_s[:, :k]`` row (exact, chunked torch search; iterations
   on farthest-point samples of both meshes, the last one on all vertices).
4. ``k += step`` (``fine_step`` from ``fine_from`` on) until ``K``; the last step maps
   every source vertex.

Because only the ``k0`` lowest frequencies of the seed matter at first, a seed whose
errors are local (the usual failure of per-pixel descriptors) is pulled back to a
consistent map; a seed that is wrong globally (the whole body mirrored) stays wrong.
Only confident seed vertices (voted, winning share at least the median) enter the first
least-squares fit. This is a refinement stage beside :mod:`pano4d.match.refine`; it
uses no learned component and needs no ground truth.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as sla
import torch

from pano4d.match.refine import _fps as _fps_indices
from pano4d.match.voting import Correspondence, nearest_features


@dataclass(frozen=True)
class SpectralBasis:
    """Laplace–Beltrami eigenpairs of a mesh.

    Attributes
    ----------
    vectors
        ``(V, K) float64`` eigenvectors, mass-orthonormal on the unit-area mesh.
    values
        ``(K,)`` eigenvalues, ascending (unit-area mesh, so comparable across scales).
    """

    vectors: np.ndarray
    values: np.ndarray
    sample: np.ndarray | None = None
    """``(S,) int64`` well-spread vertices (a reduced basis: the vertex nearest to each
    vertex of the decimated mesh), or ``None``."""


def laplacian_basis(vertices: np.ndarray, faces: np.ndarray, k: int = 80, resolution: int | None = None
                    ) -> SpectralBasis:
    """The first ``k`` Laplace–Beltrami eigenpairs of a mesh (scaled to unit area).

    Parameters
    ----------
    vertices
        ``(V, 3)`` positions (any unit: the mesh is scaled to unit area).
    faces
        ``(F, 3)`` triangles.
    k
        Number of eigenpairs (at most ``V - 1``).
    resolution
        If set and the mesh has more than 1.25 times as many vertices, the eigenproblem
        is solved on a quadric-decimated copy of about ``resolution`` vertices
        (``fast_simplification``) and the eigenvectors are interpolated at every vertex
        from its closest point on that copy (:mod:`pano4d.ops.closest`). The low
        frequencies barely change (25k-vertex scan -> 4k: eigenvalues 5, 20, 40, 80 within
        1-5 %) while the solve is several times faster; the vectors are then only
        approximately mass-orthonormal. Falls back to the full mesh if decimation fails.

    Returns
    -------
    :class:`SpectralBasis` with ``vectors (V, k)``.
    """
    v = np.asarray(vertices, np.float64)
    f = np.asarray(faces, np.int64)
    if resolution is not None and len(v) > 1.25 * resolution:
        reduced = _reduced_basis(v, f, k, int(resolution))
        if reduced is not None:
            return reduced
    return _full_basis(v, f, k)


def _reduced_basis(v: np.ndarray, f: np.ndarray, k: int, resolution: int) -> SpectralBasis | None:
    import fast_simplification
    from scipy.spatial import cKDTree

    from pano4d.ops.closest import ClosestPoint

    try:
        dv, df = fast_simplification.simplify(v.astype(np.float32), f.astype(np.int32),
                                              target_reduction=1.0 - resolution / len(v))
    except Exception:  # the decimator refuses some inputs; the full basis still works
        return None
    dv, df = np.asarray(dv, np.float64), np.asarray(df, np.int64)
    used = np.unique(df)
    if len(used) < max(3 * k, 100):
        return None
    remap = np.full(len(dv), -1, np.int64)
    remap[used] = np.arange(len(used))
    dv, df = dv[used], remap[df]
    try:
        b = _full_basis(dv, df, k)
    except ValueError:
        return None
    # Candidates: the 4 nearest centroids and the fan of the nearest vertex. The query points
    # lie on the original surface, a fraction of an edge from the decimated one, so this is
    # nearly exact (25k-vertex scan -> 4k: 10 of 25k vertices differ by more than 5 % of the
    # largest entry from the 8-centroid, 4-fan query) at 0.3 s instead of 2 s.
    face, bary, _, _ = ClosestPoint(dv, df).query(v, k=4, rings=1)
    vec = np.einsum("ij,ijk->ik", bary, b.vectors[df[face]])
    sample = np.unique(cKDTree(v).query(dv)[1]).astype(np.int64)
    return SpectralBasis(vec, b.values, sample)


def _full_basis(v: np.ndarray, f: np.ndarray, k: int) -> SpectralBasis:
    import robust_laplacian

    tri = v[f]
    area = 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1).sum()
    if not np.isfinite(area) or area <= 0:
        raise ValueError("mesh has no area")
    v = (v - v.mean(0)) / np.sqrt(area)
    L, M = robust_laplacian.mesh_laplacian(v, f)
    k = int(min(k, v.shape[0] - 2))
    # Shift-invert about a small negative shift: L is only semi-definite (constants).
    # Isolated vertices (unreferenced) have zero mass; give them a tiny one so M stays definite.
    m = M.diagonal().copy()
    m[m <= 0] = 1e-12
    M = sp.diags(m)
    # A seeded start vector: ARPACK's own random start changes from call to call, and with
    # it the eigenvectors' signs (harmless to ZoomOut, but not reproducible).
    v0 = np.random.default_rng(0).standard_normal(v.shape[0])
    vals, vecs = sla.eigsh(L.tocsc(), k=k, M=M.tocsc(), sigma=-1e-6, which="LM", v0=v0)
    order = np.argsort(vals)
    return SpectralBasis(vecs[:, order], vals[order])


def _fit(phi_s: np.ndarray, phi_t_mapped: np.ndarray, weights: np.ndarray | None = None) -> np.ndarray:
    """``C (k, k)`` minimising ``||W^(1/2) (phi_s C - phi_t_mapped)||`` (rows: sample vertices)."""
    if weights is not None:
        w = np.sqrt(weights)[:, None]
        phi_s, phi_t_mapped = phi_s * w, phi_t_mapped * w
    # Normal equations: the sampled eigenvectors are close to orthogonal, so A^T A is well
    # conditioned, and this is about 3x faster than the SVD-based lstsq (the 41 fits of a
    # 3,000-vertex sample, 20 to 160 functions: 0.28 vs 0.93 s); a tiny ridge keeps a
    # degenerate sample solvable.
    ata = phi_s.T @ phi_s
    ata[np.diag_indices_from(ata)] += 1e-9 * max(float(np.trace(ata)) / len(ata), 1e-300)
    try:
        return np.linalg.solve(ata, phi_s.T @ phi_t_mapped)
    except np.linalg.LinAlgError:
        c, *_ = np.linalg.lstsq(phi_s, phi_t_mapped, rcond=None)
        return c


def zoomout_schedule(k0: int, K: int, step: int, fine_from: int | None = None, fine_step: int | None = None
                     ) -> list[int]:
    """Basis sizes of the ZoomOut iterations: ``k0, k0 + step, ...`` below ``fine_from``, then
    ``fine_step`` apart, always ending at ``K``."""
    if step < 1 or (fine_step is not None and fine_step < 1):
        raise ValueError("ZoomOut steps must be positive")
    k0 = max(1, min(k0, K))
    fine_from = K if fine_from is None else fine_from
    ks, k = [], k0
    while k < K:
        ks.append(k)
        k += step if k < fine_from or fine_step is None else fine_step
    return ks + [K]


def zoomout(src_basis: SpectralBasis, tgt_basis: SpectralBasis, init_map: np.ndarray, src_points: np.ndarray,
            k0: int = 20, step: int = 2, samples: int = 3000, init_weights: np.ndarray | None = None,
            device: str | torch.device = "cpu", tgt_points: np.ndarray | None = None,
            exact_final_limit: float = 2e8, fine_from: int | None = None, fine_step: int | None = None
            ) -> np.ndarray:
    """ZoomOut from an initial point map; see the module docstring.

    Parameters
    ----------
    src_basis, tgt_basis
        Bases of the source ``(V_s, K_s)`` and target ``(V_t, K_t)``; ZoomOut runs up to
        ``min(K_s, K_t)`` functions. Their ``sample`` (reduced bases) serves as the
        iteration samples, else farthest-point samples are drawn.
    init_map
        ``(V_s,) int64`` target vertex of each source vertex.
    src_points
        ``(V_s, 3)`` source positions (for the samples and the final local search).
    k0, step
        First basis size and its increment per iteration.
    fine_from, fine_step
        From ``fine_from`` functions on, grow by ``fine_step`` instead (``None``: ``step``
        all the way). The low frequencies decide which body part goes where and want
        small steps; the high ones mostly sharpen the map.
    samples
        Source vertices used in the iterations (the final map covers all); a reduced
        basis' sample larger than this is thinned by farthest-point sampling.
    init_weights
        ``(V_s,)`` non-negative weights of the seed in the first fit (``None``: uniform).
    tgt_points
        ``(V_t, 3)`` target positions; needed for the local final step.
    exact_final_limit
        The final step compares every source vertex with every target vertex while
        ``V_s * V_t`` stays below this (and when ``tgt_points`` is missing). Above it,
        each source vertex takes the target of its nearest sample vertex and then the
        spectrally nearest of the 32 target vertices around that target (25k x 25k: the
        exhaustive step costs 50 G multiply-adds, about 4 s on this CPU; the local one a
        fraction of a second).

    Returns
    -------
    ``(V_s,) int64`` the refined map.
    """
    K = min(src_basis.vectors.shape[1], tgt_basis.vectors.shape[1])
    if K < 2:
        return np.asarray(init_map, np.int64)
    ps, pt = src_basis.vectors, tgt_basis.vectors
    src_points = np.asarray(src_points, np.float64)
    sample = _spread_sample(src_basis.sample, src_points, samples)
    # Iterate on a target sample too (the final step searches all target vertices):
    # the target sample is the seed's image of the source sample plus a spread sample of
    # the target (its reduced basis' sample, or a farthest-point sample of its embedding's
    # first 3 non-constant functions), so that every region stays reachable.
    spread = _spread_sample(tgt_basis.sample, pt[:, 1:4], samples)
    tgt_sample = np.unique(np.concatenate([np.asarray(init_map, np.int64)[sample], spread]))
    dev = torch.device(device)
    T = np.asarray(init_map, np.int64)[sample]
    w = None if init_weights is None else np.asarray(init_weights, np.float64)[sample]
    ks = zoomout_schedule(k0, K, step, fine_from, fine_step)
    exact = tgt_points is None or float(len(ps)) * float(len(pt)) <= exact_final_limit
    for i, k in enumerate(ks):
        C = _fit(ps[sample, :k], pt[T, :k], w if i == 0 else None)
        last = i == len(ks) - 1
        if last and not exact:
            return _local_final(ps[:, :k], pt[:, :k] @ C.T, sample, src_points, np.asarray(tgt_points, np.float64),
                                sample_map=_nn(ps[sample, :k], pt[tgt_sample, :k] @ C.T, dev, tgt_sample))
        rows = slice(None) if last else sample
        cols = slice(None) if last else tgt_sample
        # The map back from C, as in ZoomOut: each source row Phi_s[i] against the
        # target rows pulled through the adjoint, Phi_t C^T (measured on an a-pose ->
        # squat pair from the exact map, K = 80: median 0.6-0.7 cm this way, 5.4 cm with
        # Phi_s C against Phi_t, since the least-squares C is not orthogonal).
        T_new = _nn(ps[rows, :k], pt[cols, :k] @ C.T, dev)
        if last:
            return T_new.astype(np.int64)
        T = tgt_sample[T_new]
    raise AssertionError("unreachable")


def _spread_sample(reduced: np.ndarray | None, coords: np.ndarray, n: int) -> np.ndarray:
    """At most ``n`` well-spread vertices: a reduced basis' sample (thinned by farthest-point
    sampling of ``coords (V, c)`` if larger), else a farthest-point sample of all of them."""
    if reduced is None:
        return _fps_indices(coords, n)
    return reduced[_fps_indices(coords[reduced], n)] if len(reduced) > n else reduced


def _nn(query: np.ndarray, base: np.ndarray, dev: torch.device, index: np.ndarray | None = None) -> np.ndarray:
    """Nearest row of ``base (m, k)`` for each row of ``query (n, k)`` (optionally mapped through ``index``)."""
    q = torch.from_numpy(np.ascontiguousarray(query, np.float32)).to(dev)
    b = torch.from_numpy(np.ascontiguousarray(base, np.float32)).to(dev)
    j = nearest_features(q, b).cpu().numpy()
    return j if index is None else index[j]


def _local_final(emb_s: np.ndarray, emb_t: np.ndarray, sample: np.ndarray, src_points: np.ndarray,
                 tgt_points: np.ndarray, sample_map: np.ndarray, n_candidates: int = 32) -> np.ndarray:
    """Final ZoomOut step restricted to a neighbourhood: source vertex -> the target of its
    nearest sample vertex -> the spectrally nearest of that target's ``n_candidates``
    nearest target vertices. ``emb_s (V_s, k)``, ``emb_t (V_t, k)`` (= ``Phi_t C^T``)."""
    from scipy.spatial import cKDTree

    _, near = cKDTree(src_points[sample]).query(src_points)
    anchor = sample_map[near]  # (V_s,) a target vertex near the answer
    n_c = min(n_candidates, len(tgt_points))
    _, cand = cKDTree(tgt_points).query(tgt_points[anchor], k=n_c)
    cand = torch.from_numpy(np.asarray(cand, np.int64).reshape(len(anchor), n_c))
    es = torch.from_numpy(np.ascontiguousarray(emb_s, np.float32))
    et = torch.from_numpy(np.ascontiguousarray(emb_t, np.float32))
    half = (et * et).sum(1).mul_(-0.5)
    best = torch.empty(len(es), dtype=torch.long)
    for s0 in range(0, len(es), 2048):
        c = cand[s0 : s0 + 2048]
        score = torch.bmm(et[c], es[s0 : s0 + 2048, :, None])[..., 0] + half[c]  # argmax = nearest
        best[s0 : s0 + 2048] = c.gather(1, score.argmax(1, keepdim=True))[:, 0]
    return best.numpy()


@dataclass(frozen=True)
class ZoomOutSettings:
    """Parameters of :func:`zoomout_refine` (the defaults are the benchmarked ones).

    Attributes
    ----------
    k
        Final number of Laplace–Beltrami functions (160: in ``bench/zoomout_settings.py``,
        the FAUST-like benchmark's first 12 + 12 pairs, intra / inter mean error
        3.19 / 2.73 cm with 80 functions, 2.75 / 2.51 cm with 160, 2.81 / 2.46 cm with 200
        at 10 % more ZoomOut time).
    resolution
        Bases of meshes with more vertices come from a decimated copy of about this many
        vertices (:func:`laplacian_basis`); ``None``: the full mesh (slow for large ``k``).
    k0, step, fine_from, fine_step
        The schedule (:func:`zoomout_schedule`): ``k0, k0 + step, ...`` up to
        ``fine_from``, then ``fine_step`` apart up to ``k`` (41 iterations by default;
        with 120 functions, steps of 4 all the way were 0.19 / 0.13 cm worse than 2).
    samples
        Source vertices used in the iterations.
    exact_final
        Exhaustive final step (every source vertex against every target vertex) for
        pairs above 2e8 vertex pairs too; ``None``: only with full-mesh bases.
    """

    k: int = 160
    resolution: int | None = 4000
    k0: int = 20
    step: int = 2
    fine_from: int | None = 80
    fine_step: int | None = 8
    samples: int = 3000
    exact_final: bool | None = None

    def __post_init__(self) -> None:
        if self.k < 2 or self.k0 < 1:
            raise ValueError(f"invalid ZoomOut settings {self}")
        zoomout_schedule(self.k0, self.k, self.step, self.fine_from, self.fine_step)  # checks the steps
        if self.resolution is not None and self.resolution < 100:
            raise ValueError("ZoomOut resolution must be at least 100 vertices")


def zoomout_refine(src_vertices: np.ndarray, src_faces: np.ndarray, tgt_vertices: np.ndarray, tgt_faces: np.ndarray,
                   corr: Correspondence, settings: ZoomOutSettings | None = None,
                   src_basis: SpectralBasis | None = None, tgt_basis: SpectralBasis | None = None,
                   device: str | torch.device = "cpu") -> Correspondence:
    """Refine a voting correspondence with ZoomOut.

    Parameters
    ----------
    src_vertices, src_faces, tgt_vertices, tgt_faces
        The two meshes, ``(V, 3)`` and ``(F, 3)``.
    corr
        The seed (``target_vertex``, ``confidence``, ``voted``).
    settings
        :class:`ZoomOutSettings` (``None``: the defaults).
    src_basis, tgt_basis
        Precomputed bases with at least ``settings.k`` functions (e.g. one per frame of a
        sequence); computed with ``settings.resolution`` when ``None``.

    Returns
    -------
    The refined :class:`Correspondence`; ``confidence`` is the seed's where the map
    kept the seed's target within 5 % of the target's bounding-box diagonal, else half
    of it (ZoomOut gives no score of its own).
    """
    st = settings if settings is not None else ZoomOutSettings()
    k, k0 = st.k, st.k0
    sb = src_basis if src_basis is not None else laplacian_basis(src_vertices, src_faces, k, st.resolution)
    tb = tgt_basis if tgt_basis is not None else laplacian_basis(tgt_vertices, tgt_faces, k, st.resolution)
    sb = SpectralBasis(sb.vectors[:, :k], sb.values[:k], sb.sample)
    tb = SpectralBasis(tb.vectors[:, :k], tb.values[:k], tb.sample)
    conf = np.asarray(corr.confidence, np.float64)
    weights = np.where(corr.voted, conf, 0.0)
    med = np.median(conf[corr.voted]) if corr.voted.any() else 0.0
    weights = np.where(weights >= med, weights, 0.0)
    if (weights > 0).sum() < 2 * k0:
        weights = None
    exact = st.exact_final if st.exact_final is not None else (sb.sample is None and tb.sample is None)
    T = zoomout(sb, tb, corr.target_vertex, src_vertices, k0=k0, step=st.step, samples=st.samples,
                init_weights=weights, device=device, tgt_points=None if exact else tgt_vertices,
                fine_from=st.fine_from, fine_step=st.fine_step)
    tv = np.asarray(tgt_vertices, np.float64)
    diag = float(np.linalg.norm(tv.max(0) - tv.min(0)))
    moved = np.linalg.norm(tv[T] - tv[corr.target_vertex], axis=1) > 0.05 * diag
    new_conf = np.where(moved, 0.5 * corr.confidence, corr.confidence).astype(np.float32)
    return Correspondence(T, new_conf, corr.voted, corr.votes)
