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


def laplacian_basis(vertices: np.ndarray, faces: np.ndarray, k: int = 80) -> SpectralBasis:
    """The first ``k`` Laplace–Beltrami eigenpairs of a mesh (scaled to unit area).

    Parameters
    ----------
    vertices
        ``(V, 3)`` positions (any unit: the mesh is scaled to unit area).
    faces
        ``(F, 3)`` triangles.
    k
        Number of eigenpairs (at most ``V - 1``).

    Returns
    -------
    :class:`SpectralBasis` with ``vectors (V, k)``.
    """
    import robust_laplacian

    v = np.asarray(vertices, np.float64)
    f = np.asarray(faces, np.int64)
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
            device: str | torch.device = "cpu") -> np.ndarray:
    """ZoomOut from an initial point map; see the module docstring.

    Parameters
    ----------
    src_basis, tgt_basis
        Bases of the source ``(V_s, K_s)`` and target ``(V_t, K_t)``; ZoomOut runs up to
        ``min(K_s, K_t)`` functions.
    init_map
        ``(V_s,) int64`` target vertex of each source vertex.
    src_points
        ``(V_s, 3)`` source positions (only for the farthest-point sample).
    k0, step
        First basis size and its increment per iteration.
    samples
        Source vertices used in the iterations (the final map covers all).
    init_weights
        ``(V_s,)`` non-negative weights of the seed in the first fit (``None``: uniform).

    Returns
    -------
    ``(V_s,) int64`` the refined map.
    """
    K = min(src_basis.vectors.shape[1], tgt_basis.vectors.shape[1])
    if K < 2:
        return np.asarray(init_map, np.int64)
    k0 = max(1, min(k0, K))
    ps, pt = src_basis.vectors, tgt_basis.vectors
    sample = _fps_indices(np.asarray(src_points, np.float64), samples)
    # Iterate on a target sample too (the final step searches all target vertices):
    # the target sample is the seed's image of the source sample plus a farthest-point
    # sample of the target embedding's first 3 non-constant functions, so that every
    # region stays reachable.
    tgt_sample = np.unique(np.concatenate([np.asarray(init_map, np.int64)[sample],
                                           _fps_indices(pt[:, 1:4], samples)]))
    dev = torch.device(device)
    T = np.asarray(init_map, np.int64)[sample]
    w = None if init_weights is None else np.asarray(init_weights, np.float64)[sample]
    ks = list(range(k0, K + 1, step))
    if ks[-1] != K:
        ks.append(K)
    for i, k in enumerate(ks):
        C = _fit(ps[sample, :k], pt[T, :k], w if i == 0 else None)
        last = i == len(ks) - 1
        rows = slice(None) if last else sample
        cols = slice(None) if last else tgt_sample
        # The map back from C, as in ZoomOut: each source row Phi_s[i] against the
        # target rows pulled through the adjoint, Phi_t C^T (measured on an a-pose ->
        # squat pair from the exact map, K = 80: median 0.6-0.7 cm this way, 5.4 cm with
        # Phi_s C against Phi_t, since the least-squares C is not orthogonal).
        q = torch.from_numpy(ps[rows, :k].astype(np.float32)).to(dev)
        base = torch.from_numpy((pt[cols, :k] @ C.T).astype(np.float32)).to(dev)
        T_new = nearest_features(q, base).cpu().numpy()
        if last:
            return T_new.astype(np.int64)
        T = tgt_sample[T_new]
    raise AssertionError("unreachable")


def zoomout_refine(src_vertices: np.ndarray, src_faces: np.ndarray, tgt_vertices: np.ndarray, tgt_faces: np.ndarray,
                   corr: Correspondence, k: int = 80, k0: int = 20, step: int = 2, samples: int = 3000,
                   src_basis: SpectralBasis | None = None, tgt_basis: SpectralBasis | None = None,
                   device: str | torch.device = "cpu") -> Correspondence:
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

    Returns
    -------
    The refined :class:`Correspondence`; ``confidence`` is the seed's where the map
    kept the seed's target within 5 % of the target's bounding-box diagonal, else half
    of it (ZoomOut gives no score of its own).
    """
    sb = src_basis if src_basis is not None else laplacian_basis(src_vertices, src_faces, k)
    tb = tgt_basis if tgt_basis is not None else laplacian_basis(tgt_vertices, tgt_faces, k)
    sb = SpectralBasis(sb.vectors[:, :k], sb.values[:k])
    tb = SpectralBasis(tb.vectors[:, :k], tb.values[:k])
    conf = np.asarray(corr.confidence, np.float64)
    weights = np.where(corr.voted, conf, 0.0)
    med = np.median(conf[corr.voted]) if corr.voted.any() else 0.0
    weights = np.where(weights >= med, weights, 0.0)
    if (weights > 0).sum() < 2 * k0:
        weights = None
    T = zoomout(sb, tb, corr.target_vertex, src_vertices, k0=k0, step=step, samples=samples, init_weights=weights,
                device=device)
    tv = np.asarray(tgt_vertices, np.float64)
    diag = float(np.linalg.norm(tv.max(0) - tv.min(0)))
    moved = np.linalg.norm(tv[T] - tv[corr.target_vertex], axis=1) > 0.05 * diag
    new_conf = np.where(moved, 0.5 * corr.confidence, corr.confidence).astype(np.float32)
    return Correspondence(T, new_conf, corr.voted, corr.votes)
