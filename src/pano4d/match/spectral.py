"""Spectral refinement of a correspondence: ZoomOut (Melzi et al. 2019) seeded by the voting map.

Voting gets most of the body right but leaves local outliers and a patchy, noisy map
(each vertex decides alone). ZoomOut turns a point map into a *functional map* in the
low Laplace–Beltrami eigenbasis, which is smooth by construction, and back, growing
the basis step by step:

1. ``Phi_s (V_s, K)``, ``Phi_t (V_t, K)``: the first ``K`` eigenvectors of each
   mesh's cotangent Laplacian (``robust_laplacian``, so scans with non-manifold
   edges, holes or several components work), both meshes scaled to unit area first.
2. With ``k`` basis functions, the map ``T`` gives ``C = argmin ||Phi_s[:, :k] C -
   Phi_t[T, :k]||`` (least squares over a farthest-point sample of the source; ``C``
   is the functional map pulling target functions back to the source).
3. The new map sends each source vertex to the target vertex whose ``Phi_t[:, :k] C^T``
   row is nearest to its ``Phi_s[:, :k]`` row (exact, chunked torch search; iterations
   on farthest-point samples of both meshes, the last one on all vertices).
4. ``k += step`` until ``K``; the last step maps every source vertex.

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
    face, bary, _, _ = ClosestPoint(dv, df).query(v)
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
    vals, vecs = sla.eigsh(L.tocsc(), k=k, M=M.tocsc(), sigma=-1e-6, which="LM")
    order = np.argsort(vals)
    return SpectralBasis(vecs[:, order], vals[order])


def _fit(phi_s: np.ndarray, phi_t_mapped: np.ndarray, weights: np.ndarray | None = None) -> np.ndarray:
    """``C (k, k)`` minimising ``||W^(1/2) (phi_s C - phi_t_mapped)||`` (rows: sample vertices)."""
    if weights is not None:
        w = np.sqrt(weights)[:, None]
        phi_s, phi_t_mapped = phi_s * w, phi_t_mapped * w
    c, *_ = np.linalg.lstsq(phi_s, phi_t_mapped, rcond=None)
    return c


def zoomout(src_basis: SpectralBasis, tgt_basis: SpectralBasis, init_map: np.ndarray, src_points: np.ndarray,
            k0: int = 20, step: int = 2, samples: int = 3000, init_weights: np.ndarray | None = None,
            device: str | torch.device = "cpu", tgt_points: np.ndarray | None = None,
            exact_final_limit: float = 2e8) -> np.ndarray:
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
    samples
        Source vertices used in the iterations (the final map covers all).
    init_weights
        ``(V_s,)`` non-negative weights of the seed in the first fit (``None``: uniform).
    tgt_points
        ``(V_t, 3)`` target positions; needed for the local final step.
    exact_final_limit
        The final step compares every source vertex with every target vertex while
        ``V_s * V_t`` stays below this (and when ``tgt_points`` is missing). Above it,
        each source vertex takes the target of its nearest sample vertex and then the
        spectrally nearest of the 64 target vertices around that target (25k x 25k: the
        exhaustive step costs 50 G multiply-adds, about 4 s on this CPU; the local one a
        fraction of a second).

    Returns
    -------
    ``(V_s,) int64`` the refined map.
    """
    K = min(src_basis.vectors.shape[1], tgt_basis.vectors.shape[1])
    if K < 2:
        return np.asarray(init_map, np.int64)
    k0 = max(1, min(k0, K))
    ps, pt = src_basis.vectors, tgt_basis.vectors
    src_points = np.asarray(src_points, np.float64)
    if src_basis.sample is not None and len(src_basis.sample) <= 2 * samples:
        sample = src_basis.sample
    else:
        sample = _fps_indices(src_points, samples)
    # Iterate on a target sample too (the final step searches all target vertices):
    # the target sample is the seed's image of the source sample plus a spread sample of
    # the target (its reduced basis' sample, or a farthest-point sample of its embedding's
    # first 3 non-constant functions), so that every region stays reachable.
    spread = tgt_basis.sample if tgt_basis.sample is not None else _fps_indices(pt[:, 1:4], samples)
    tgt_sample = np.unique(np.concatenate([np.asarray(init_map, np.int64)[sample], spread]))
    dev = torch.device(device)
    T = np.asarray(init_map, np.int64)[sample]
    w = None if init_weights is None else np.asarray(init_weights, np.float64)[sample]
    ks = list(range(k0, K + 1, step))
    if ks[-1] != K:
        ks.append(K)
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


def _nn(query: np.ndarray, base: np.ndarray, dev: torch.device, index: np.ndarray | None = None) -> np.ndarray:
    """Nearest row of ``base (m, k)`` for each row of ``query (n, k)`` (optionally mapped through ``index``)."""
    q = torch.from_numpy(np.ascontiguousarray(query, np.float32)).to(dev)
    b = torch.from_numpy(np.ascontiguousarray(base, np.float32)).to(dev)
    j = nearest_features(q, b).cpu().numpy()
    return j if index is None else index[j]


def _local_final(emb_s: np.ndarray, emb_t: np.ndarray, sample: np.ndarray, src_points: np.ndarray,
                 tgt_points: np.ndarray, sample_map: np.ndarray, n_candidates: int = 64) -> np.ndarray:
    """Final ZoomOut step restricted to a neighbourhood: source vertex -> the target of its
    nearest sample vertex -> the spectrally nearest of that target's ``n_candidates``
    nearest target vertices. ``emb_s (V_s, k)``, ``emb_t (V_t, k)`` (= ``Phi_t C^T``)."""
    from scipy.spatial import cKDTree

    _, near = cKDTree(src_points[sample]).query(src_points)
    anchor = sample_map[near]  # (V_s,) a target vertex near the answer
    n_c = min(n_candidates, len(tgt_points))
    _, cand = cKDTree(tgt_points).query(tgt_points[anchor], k=n_c)
    cand = np.asarray(cand, np.int64).reshape(len(anchor), n_c)
    es = emb_s.astype(np.float32)
    et = emb_t.astype(np.float32)
    best = np.empty(len(es), np.int64)
    for s0 in range(0, len(es), 4096):
        c = cand[s0 : s0 + 4096]
        d = ((et[c] - es[s0 : s0 + 4096, None, :]) ** 2).sum(-1)
        best[s0 : s0 + 4096] = c[np.arange(len(c)), d.argmin(1)]
    return best


def zoomout_refine(src_vertices: np.ndarray, src_faces: np.ndarray, tgt_vertices: np.ndarray, tgt_faces: np.ndarray,
                   corr: Correspondence, k: int = 80, k0: int = 20, step: int = 2, samples: int = 3000,
                   src_basis: SpectralBasis | None = None, tgt_basis: SpectralBasis | None = None,
                   device: str | torch.device = "cpu", exact_final: bool = True) -> Correspondence:
    """Refine a voting correspondence with ZoomOut.

    Parameters
    ----------
    src_vertices, src_faces, tgt_vertices, tgt_faces
        The two meshes, ``(V, 3)`` and ``(F, 3)``.
    corr
        The seed (``target_vertex``, ``confidence``, ``voted``).
    k, k0, step, samples
        Final and first basis size, increment, iteration sample (see :func:`zoomout`).
    src_basis, tgt_basis
        Precomputed bases (e.g. one per frame of a sequence); computed when ``None``.
    exact_final
        ``False``: the local final step for pairs above 2e8 vertex pairs (see :func:`zoomout`).

    Returns
    -------
    The refined :class:`Correspondence`; ``confidence`` is the seed's where the map
    kept the seed's target within 5 % of the target's bounding-box diagonal, else half
    of it (ZoomOut gives no score of its own).
    """
    sb = src_basis if src_basis is not None else laplacian_basis(src_vertices, src_faces, k)
    tb = tgt_basis if tgt_basis is not None else laplacian_basis(tgt_vertices, tgt_faces, k)
    sb = SpectralBasis(sb.vectors[:, :k], sb.values[:k], sb.sample)
    tb = SpectralBasis(tb.vectors[:, :k], tb.values[:k], tb.sample)
    conf = np.asarray(corr.confidence, np.float64)
    weights = np.where(corr.voted, conf, 0.0)
    med = np.median(conf[corr.voted]) if corr.voted.any() else 0.0
    weights = np.where(weights >= med, weights, 0.0)
    if (weights > 0).sum() < 2 * k0:
        weights = None
    T = zoomout(sb, tb, corr.target_vertex, src_vertices, k0=k0, step=step, samples=samples, init_weights=weights,
                device=device, tgt_points=None if exact_final else tgt_vertices)
    tv = np.asarray(tgt_vertices, np.float64)
    diag = float(np.linalg.norm(tv.max(0) - tv.min(0)))
    moved = np.linalg.norm(tv[T] - tv[corr.target_vertex], axis=1) > 0.05 * diag
    new_conf = np.where(moved, 0.5 * corr.confidence, corr.confidence).astype(np.float32)
    return Correspondence(T, new_conf, corr.voted, corr.votes)
