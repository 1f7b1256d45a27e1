"""Laplace–Beltrami eigenbases of meshes (``robust_laplacian`` + ARPACK), full or solved on a
decimated copy and interpolated: what ZoomOut (:mod:`pano4d.match.zoomout`), the tracker's
displacement fit and :class:`~pano4d.surface.Surface` share."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as sla
from scipy.spatial import cKDTree

from pano4d.ops.sampling import farthest_points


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
    vertex of the decimated mesh), in farthest-point order, or ``None``."""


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
    # each vertex's closest point on the decimated surface (exact)
    face, bary, _, _ = ClosestPoint(dv, df).query(v)
    # as a sparse (V, V_d) interpolation matrix: an order of magnitude faster than the einsum
    # over the gathered (V, 3, K) corner vectors, the same values (reduced-basis-query)
    W = sp.csr_matrix((bary.ravel(), (np.repeat(np.arange(len(v)), 3), df[face].ravel())), shape=(len(v), len(dv)))
    vec = np.asarray(W @ b.vectors)
    sample = np.unique(cKDTree(v).query(dv)[1]).astype(np.int64)
    sample = sample[farthest_points(v[sample], len(sample))]  # farthest-point order: every prefix is spread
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
    # The mass matrix is diagonal, so L x = lambda M x is the standard problem
    # (M^-1/2 L M^-1/2) y = lambda y with x = M^-1/2 y: the same eigenpairs (to 1e-14) without
    # ARPACK's mass-matrix products (docs/design-notes.md, standard-eigenproblem).
    s = 1.0 / np.sqrt(m)
    A = (sp.diags(s) @ L @ sp.diags(s)).tocsc()
    # A seeded start vector: ARPACK's own random start changes from call to call, and with
    # it the eigenvectors' signs (harmless to ZoomOut, but not reproducible).
    v0 = np.random.default_rng(0).standard_normal(v.shape[0])
    vals, vecs = sla.eigsh(A, k=k, sigma=-1e-6, which="LM", v0=v0)
    order = np.argsort(vals)
    return SpectralBasis(vecs[:, order] * s[:, None], vals[order])
