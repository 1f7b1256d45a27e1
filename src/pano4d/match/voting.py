"""Dense correspondence by voting across view pairs (the paper's Algorithm 1).

For every source view ``p`` and target view ``q``: back-project both views' foreground
pixels (*Reproject*: the stack's ``points``), map each pixel to the nearest vertex of
its own mesh (*nnsearch* in 3D, a KD-tree), find for every source pixel its nearest
target pixel of view ``q`` in descriptor space (exact, chunked matrix products in
torch), and add one vote to ``(source vertex, target vertex)``. The votes form a sparse
``V_s x V_t`` matrix; each source vertex's correspondence is the argmax of its row and
its confidence the winning share of the row's votes.

Vertices no pixel votes for get the correspondence of the nearest voted vertex along
the source mesh's edges (multi-source Dijkstra on the edge graph, edge lengths in
metres), with confidence 0; :class:`Correspondence` counts them.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
import torch
from scipy.spatial import cKDTree

from pano4d.ops.graph import edge_graph, propagate  # noqa: F401 (re-exported)
from pano4d.ops.nn import nearest_features, nearest_vertices  # noqa: F401 (re-exported)


@dataclass(frozen=True)
class Correspondence:
    """A dense map from a source mesh to a target mesh.

    Attributes
    ----------
    target_vertex
        ``(V_s,) int64`` target vertex index of every source vertex.
    confidence
        ``(V_s,) float32`` winning vote share in ``[0, 1]`` (0 for propagated vertices).
    voted
        ``(V_s,) bool`` whether the vertex received votes (the rest were propagated).
    votes
        The sparse ``(V_s, V_t)`` vote matrix (CSR), or ``None`` where not kept.
    """

    target_vertex: np.ndarray
    confidence: np.ndarray
    voted: np.ndarray
    votes: sp.csr_matrix | None = None

    @property
    def n_unvoted(self) -> int:
        return int((~self.voted).sum())


def _views(stack, features: np.ndarray, vertices: np.ndarray) -> list[tuple[np.ndarray, np.ndarray]]:
    """Per view: (nearest own-mesh vertex of each foreground pixel, its features)."""
    tree = cKDTree(np.asarray(vertices, np.float64))
    out = []
    for p in range(stack.depth.shape[0]):
        m = stack.mask[p]
        out.append((nearest_vertices(vertices, stack.points[p][m], tree), features[p][m]))
    return out


def vote_matrix(src_stack, src_features: np.ndarray, src_vertices: np.ndarray, tgt_stack, tgt_features: np.ndarray,
                tgt_vertices: np.ndarray, pairs: list[tuple[int, int]] | None = None, device: str | torch.device = "cpu",
                rows: np.ndarray | None = None) -> sp.csr_matrix:
    """The vote matrix of Algorithm 1.

    Parameters
    ----------
    src_stack, tgt_stack
        :class:`~pano4d.pdm.render.PDMStack` of each mesh (``P_s`` and ``P_t`` views).
    src_features, tgt_features
        ``(P, H, W, d)`` per-pixel descriptors of each stack.
    src_vertices, tgt_vertices
        ``(V_s, 3)`` and ``(V_t, 3)`` the meshes' vertices, metres.
    pairs
        ``(p, q)`` view pairs; every pair by default.
    rows
        ``(R,)`` source vertex indices: only the rows of these vertices are computed (only
        the pixels whose nearest vertex is one of them search the target; the other rows
        stay empty). A vertex's row depends only on its own pixels, so these rows are
        exactly those of the full matrix, at a fraction of the cost. ``None``: all.

    Returns
    -------
    ``(V_s, V_t)`` CSR matrix of vote counts (``int32``).
    """
    sv = _views(src_stack, src_features, src_vertices)
    if rows is not None:
        keep = np.zeros(len(src_vertices), bool)
        keep[np.asarray(rows, np.int64)] = True
        sv = [(idx[keep[idx]], f[keep[idx]]) for idx, f in sv]
    tv = _views(tgt_stack, tgt_features, tgt_vertices)
    if pairs is None:
        pairs = [(p, q) for p in range(len(sv)) for q in range(len(tv))]
    dev = torch.device(device)
    tf = [torch.from_numpy(np.ascontiguousarray(f, np.float32)).to(dev) for _, f in tv]
    sf = [torch.from_numpy(np.ascontiguousarray(f, np.float32)).to(dev) for _, f in sv]
    rows, cols = [], []
    for p, q in pairs:
        idx_s, _ = sv[p]
        idx_t, _ = tv[q]
        if len(idx_s) == 0 or len(idx_t) == 0:
            continue
        f_index = nearest_features(sf[p], tf[q]).cpu().numpy()
        rows.append(idx_s)
        cols.append(idx_t[f_index])
    Vs, Vt = len(src_vertices), len(tgt_vertices)
    if not rows:
        return sp.csr_matrix((Vs, Vt), dtype=np.int32)
    r = np.concatenate(rows)
    c = np.concatenate(cols)
    m = sp.coo_matrix((np.ones(len(r), np.int32), (r, c)), shape=(Vs, Vt)).tocsr()
    m.sum_duplicates()
    return m


def row_argmax(votes: sp.csr_matrix) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``CorresIdx(row) = argmax_j votes(row, j)``.

    Returns
    -------
    target : ``(V_s,) int64`` (-1 for rows without votes; ties go to the lowest column).
    share : ``(V_s,) float32`` winning votes / row total.
    voted : ``(V_s,) bool``.
    """
    v = votes.tocsr()
    v.sort_indices()
    n = v.shape[0]
    counts = np.diff(v.indptr)
    voted = counts > 0
    target = np.full(n, -1, np.int64)
    share = np.zeros(n, np.float32)
    if not voted.any():
        return target, share, voted
    row_of = np.repeat(np.arange(n), counts)
    # Sort entries by (row, -votes, column): the first entry of each row wins.
    order = np.lexsort((v.indices, -v.data, row_of))
    first = v.indptr[:-1][voted]
    win = order[first]
    target[voted] = v.indices[win]
    totals = np.add.reduceat(v.data, v.indptr[:-1][voted])
    share[voted] = v.data[win] / totals
    return target, share, voted


def match_by_voting(src_stack, src_features: np.ndarray, src_vertices: np.ndarray, src_faces: np.ndarray,
                    tgt_stack, tgt_features: np.ndarray, tgt_vertices: np.ndarray,
                    pairs: list[tuple[int, int]] | None = None, keep_votes: bool = False,
                    device: str | torch.device = "cpu", rows: np.ndarray | None = None) -> Correspondence:
    """Algorithm 1 plus the rule for unvoted vertices; see the module docstring.

    ``rows``: vote only for these source vertices (:func:`vote_matrix`; e.g. the sample a
    refinement reads its seed on); the others count as unvoted and are propagated.
    """
    votes = vote_matrix(src_stack, src_features, src_vertices, tgt_stack, tgt_features, tgt_vertices, pairs, device,
                        rows)
    target, share, voted = row_argmax(votes)
    if not voted.any():
        raise ValueError("no votes: the source or target has no foreground pixel")
    target = propagate(target, voted, np.asarray(src_vertices, np.float64), src_faces)
    return Correspondence(target.astype(np.int64), share, voted, votes if keep_votes else None)


def match_by_vertex_features(src_stack, src_features: np.ndarray, src_vertices: np.ndarray, src_faces: np.ndarray,
                             tgt_stack, tgt_features: np.ndarray, tgt_vertices: np.ndarray, tgt_faces: np.ndarray,
                             device: str | torch.device = "cpu") -> Correspondence:
    """The ablation: average pixel descriptors per vertex, then nearest neighbours between vertices.

    Each pixel's descriptor goes to the nearest vertex of its back-projected point (as in
    voting); a vertex's feature is the normalised mean of its pixels'. Target vertices
    without pixels are not candidates; source vertices without pixels take their
    nearest seen neighbour's match (as in voting). Confidence is the cosine similarity of
    the matched features mapped to ``[0, 1]``.
    """
    def per_vertex(stack, feats, verts):
        tree = cKDTree(np.asarray(verts, np.float64))
        m = stack.mask
        idx = nearest_vertices(verts, stack.points[m], tree)
        f = feats[m].astype(np.float64)
        sums = np.zeros((len(verts), f.shape[1]))
        np.add.at(sums, idx, f)
        cnt = np.bincount(idx, minlength=len(verts))
        seen = cnt > 0
        sums[seen] /= np.linalg.norm(sums[seen], axis=1, keepdims=True) + 1e-12
        return sums.astype(np.float32), seen

    fs, seen_s = per_vertex(src_stack, src_features, src_vertices)
    ft, seen_t = per_vertex(tgt_stack, tgt_features, tgt_vertices)
    if not seen_s.any() or not seen_t.any():
        raise ValueError("no foreground pixel on the source or the target")
    cand = np.flatnonzero(seen_t)
    dev = torch.device(device)
    q = torch.from_numpy(fs[seen_s]).to(dev)
    b = torch.from_numpy(ft[cand]).to(dev)
    nn_idx = nearest_features(q, b).cpu().numpy()
    target = np.full(len(src_vertices), -1, np.int64)
    target[seen_s] = cand[nn_idx]
    conf = np.zeros(len(src_vertices), np.float32)
    conf[seen_s] = (1 + (fs[seen_s] * ft[target[seen_s]]).sum(1)) / 2
    target = propagate(target, seen_s, np.asarray(src_vertices, np.float64), src_faces)
    return Correspondence(target, conf, seen_s, None)
