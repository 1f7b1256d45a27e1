"""Parallelogram prediction of integer per-vertex attributes along a mesh traversal.

The codec's per-vertex codes are smooth over the surface (the leading ones are, like
PCA coefficients of trajectories, nearly linear in position). In the traversal order
of Draco's Edgebreaker, a vertex ``i`` usually closes a triangle ``(i, a, b)`` whose
edge ``(a, b)`` is shared with a triangle ``(a, b, m)`` of earlier vertices: the
parallelogram rule predicts ``q_i ≈ q_a + q_b − q_m`` (exact for a linear field on a
regular strip; Draco uses it for positions). Only the residuals are entropy-coded.

Rule, per vertex ``i`` in stream order (every quantity below is an integer, so encoder
and decoder agree bit for bit):

1. the rounded mean of ``q_a + q_b − q_m`` over every such parallelogram with
   ``a, b, m < i`` (edges shared by exactly two triangles);
2. else the rounded mean of ``q_j`` over the earlier neighbours ``j < i``;
3. else ``q_{i-1}`` (``0`` for the first vertex);

clamped to ``[0, hi]``. Its residuals carry about a third less entropy than deltas along
the traversal (``docs/design-notes.md``, parallelogram).

No library offers this for arbitrary attribute arrays (Draco predicts only the
attributes it encodes itself, at most a few per vertex and not from NumPy), hence the
small kernel below; the decoder's sequential loop is numba-compiled.
"""

from __future__ import annotations

from dataclasses import dataclass

import numba as nb
import numpy as np


@dataclass(frozen=True)
class Predictor:
    """Prediction structure of a mesh in a fixed vertex order.

    Attributes
    ----------
    n_vertices
        ``V``.
    tri_ptr, tri
        CSR: the parallelograms of vertex ``i`` are ``tri[tri_ptr[i]:tri_ptr[i+1]]``,
        rows ``(a, b, m)`` int64, all ``< i``.
    nbr_ptr, nbr
        CSR: the earlier neighbours ``j < i`` of vertex ``i``.
    """

    n_vertices: int
    tri_ptr: np.ndarray
    tri: np.ndarray
    nbr_ptr: np.ndarray
    nbr: np.ndarray

    @classmethod
    def in_stream_order(cls, faces: np.ndarray, order: np.ndarray) -> Predictor:
        """Build from ``faces (F, 3)`` in input indexing and ``order (V,)`` (stream vertex ->
        input vertex), as the codec's encoder and decoder both hold them."""
        order = np.asarray(order, np.int64)
        inv = np.empty(len(order), np.int64)
        inv[order] = np.arange(len(order))
        return cls.from_faces(inv[np.asarray(faces, np.int64)], len(order))

    @classmethod
    def from_faces(cls, faces: np.ndarray, n_vertices: int) -> Predictor:
        """Build from ``faces (F, 3)`` indexing the vertices in stream order."""
        f = np.asarray(faces, np.int64).reshape(-1, 3)
        v = int(n_vertices)
        # corners: opposite vertex o of edge (a, b) in each face
        o = f.ravel()
        a = f[:, [1, 2, 0]].ravel()
        b = f[:, [2, 0, 1]].ravel()
        lo, hi = np.minimum(a, b), np.maximum(a, b)
        key = lo * v + hi
        srt = np.argsort(key, kind="stable")
        ks = key[srt]
        start = np.flatnonzero(np.r_[True, ks[1:] != ks[:-1]])
        count = np.diff(np.r_[start, len(ks)])
        two = start[count == 2]  # manifold interior edges only
        c1, c2 = srt[two], srt[two + 1]
        e_lo, e_hi = lo[c1], hi[c1]
        o1, o2 = o[c1], o[c2]
        tgt = np.concatenate([o1, o2])
        third = np.concatenate([o2, o1])
        ea, eb = np.concatenate([e_lo, e_lo]), np.concatenate([e_hi, e_hi])
        ok = (np.maximum(np.maximum(ea, eb), third) < tgt) & (tgt != third)
        tgt, rows = tgt[ok], np.stack([ea[ok], eb[ok], third[ok]], axis=1)
        order = np.argsort(tgt, kind="stable")
        tri_ptr = np.r_[0, np.cumsum(np.bincount(tgt, minlength=v))].astype(np.int64)
        # earlier neighbours: every edge once (the corner keys above, deduplicated)
        ek = ks[start]
        earlier, later = ek // v, ek % v
        keep = earlier != later
        earlier, later = earlier[keep], later[keep]
        no = np.argsort(later, kind="stable")
        nbr_ptr = np.r_[0, np.cumsum(np.bincount(later, minlength=v))].astype(np.int64)
        return cls(v, tri_ptr, np.ascontiguousarray(rows[order]), nbr_ptr, np.ascontiguousarray(earlier[no]))

    def residuals(self, q: np.ndarray, hi: int) -> np.ndarray:
        """Encoder side: ``q (V, k)`` integers in ``[0, hi]`` -> residuals ``(V, k)`` int64.

        Every ``q`` is known, so each prediction reads the true values: the same integers
        :meth:`reconstruct` inverts. (numba, like the decoder: several times faster than
        scipy sparse matrices and NumPy integer division, ``docs/design-notes.md``,
        numba-predictor.)
        """
        q = np.ascontiguousarray(q, np.int64)
        if q.ndim != 2 or q.shape[0] != self.n_vertices:
            raise ValueError(f"q must be (V={self.n_vertices}, k), got {q.shape}")
        return _kernel(q, self.tri_ptr, self.tri, self.nbr_ptr, self.nbr, np.int64(hi), False)

    def reconstruct(self, r: np.ndarray, hi: int) -> np.ndarray:
        """Decoder side: residuals ``(V, k)`` -> ``q (V, k)`` int64 (sequential, numba)."""
        r = np.ascontiguousarray(r, np.int64)
        if r.ndim != 2 or r.shape[0] != self.n_vertices:
            raise ValueError(f"residuals must be (V={self.n_vertices}, k), got {r.shape}")
        return _kernel(r, self.tri_ptr, self.tri, self.nbr_ptr, self.nbr, np.int64(hi), True)


@nb.njit(cache=True)
def _predict_row(q, i, tri_ptr, tri, nbr_ptr, nbr, hi, out):  # pragma: no cover - compiled
    """``out (k,)`` = the prediction of row ``i`` from rows of ``q`` (those the rule reads)."""
    k = q.shape[1]
    t0, t1 = tri_ptr[i], tri_ptr[i + 1]
    n0, n1 = nbr_ptr[i], nbr_ptr[i + 1]
    if t1 > t0 or n1 > n0:
        for c in range(k):
            out[c] = 0
        if t1 > t0:
            for j in range(t0, t1):
                a, b, m = tri[j, 0], tri[j, 1], tri[j, 2]
                for c in range(k):
                    out[c] += q[a, c] + q[b, c] - q[m, c]
            cnt = t1 - t0
        else:
            for j in range(n0, n1):
                a = nbr[j]
                for c in range(k):
                    out[c] += q[a, c]
            cnt = n1 - n0
        if cnt > 1:
            # round(s / cnt), halves up: floor((2 s + cnt) / (2 cnt)); exact in float64 for
            # |s| < 2^50 (codes have at most 24 bits, a vertex a few dozen parallelograms)
            inv = 1.0 / (2.0 * cnt)
            for c in range(k):
                out[c] = np.int64(np.floor((2 * out[c] + cnt) * inv))
    elif i > 0:
        for c in range(k):
            out[c] = q[i - 1, c]
    else:
        for c in range(k):
            out[c] = 0
    for c in range(k):
        if out[c] < 0:
            out[c] = 0
        elif out[c] > hi:
            out[c] = hi


@nb.njit(cache=True)
def _kernel(x, tri_ptr, tri, nbr_ptr, nbr, hi, decode):  # pragma: no cover - compiled
    """Encoder (``decode=False``): ``x = q``, returns ``q - P(q)``. Decoder: ``x = r``,
    returns ``q`` with ``q[i] = r[i] + P(q)[i]``, each prediction reading only rows ``< i``
    of the ``q`` being rebuilt."""
    v, k = x.shape
    out = np.empty((v, k), np.int64)
    q = out if decode else x
    p = np.empty(k, np.int64)
    for i in range(v):
        _predict_row(q, i, tri_ptr, tri, nbr_ptr, nbr, hi, p)
        for c in range(k):
            out[i, c] = x[i, c] + p[c] if decode else x[i, c] - p[c]
    return out
