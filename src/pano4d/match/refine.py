"""Geodesic-consistency refinement of a correspondence (after Huang et al. 2008).

Voting gives many right correspondences and some outliers (a hand on the wrong side,
a patch mapped to a neighbouring limb). Refinement keeps what is geodesically
consistent and re-derives the rest intrinsically:

1. *Anchors*: up to ``n_anchors`` confident voted source vertices, spread by
   farthest-point sampling; their targets are the voted ones.
2. *Consistency*: geodesic distances among anchors on the source (``G_s``) and among
   their targets (``G_t``, rescaled by the median ratio, since subjects differ in
   size) should agree. The anchor with the largest median relative distortion is
   dropped while that distortion exceeds ``max_distortion`` (at least ``min_anchors``
   stay).
3. *Geodesic coordinates*: every source vertex is described by ``exp(-d_k / sigma)`` of
   its geodesic distances ``d_k`` to the kept anchors, every target vertex by the same
   of its distances to their images (``sigma`` scaled by the size ratio); each source
   vertex maps to the target vertex with the nearest coordinates (exact, chunked). The
   exponential weights near anchors most: with raw distances, the few-per-cent
   non-isometry of far anchors dominates (``docs/design-notes.md``, geodesic-coordinates).

Geodesics by the heat method (``potpourri3d``) through :meth:`pano4d.surface.Surface.geodesics`,
one solve per anchor and mesh.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

from pano4d.match.voting import Correspondence, nearest_features
from pano4d.ops.sampling import farthest_points
from pano4d.surface import Surface


@dataclass(frozen=True)
class RefineReport:
    """What refinement kept: ``anchors (n,)`` source vertices, ``targets (n,)``, ``scale`` target/source."""

    anchors: np.ndarray
    targets: np.ndarray
    scale: float
    candidates: int


def _distortion(Gs: np.ndarray, Gt: np.ndarray, scale: float) -> np.ndarray:
    """``(n, n)`` relative distortion of anchor distances. A pair unreachable on one mesh and
    not the other (an anchor mapped onto another component) is maximally distorted (1); a
    pair unreachable on both (two shells, mapped shell to shell) is consistent (0)."""
    with np.errstate(invalid="ignore"):
        rel = np.abs(Gs * scale - Gt) / np.maximum(np.maximum(Gs * scale, Gt), 1e-9)
    both = ~np.isfinite(Gs) & ~np.isfinite(Gt)
    rel[~np.isfinite(rel)] = 1.0
    rel[both] = 0.0
    np.fill_diagonal(rel, 0.0)
    return rel


def geodesic_refine(src_vertices: np.ndarray | Surface, src_faces: np.ndarray | None, tgt_vertices: np.ndarray | Surface,
                    tgt_faces: np.ndarray | None, corr: Correspondence, n_anchors: int = 48, max_distortion: float = 0.08,
                    min_anchors: int = 12, sigma: float = 0.25, device: str | torch.device = "cpu"
                    ) -> tuple[Correspondence, RefineReport]:
    """Refine a correspondence by geodesic consistency; see the module docstring.

    Parameters
    ----------
    src_vertices, src_faces, tgt_vertices, tgt_faces
        The two meshes, ``(V, 3)`` metres (any unit) and ``(F, 3)``, or each a
        :class:`~pano4d.surface.Surface` (its faces ``None``), whose geodesic solver is then
        shared with everything else that reads that surface.
    corr
        The map to refine (``target_vertex``, ``confidence``, ``voted``).
    n_anchors
        Anchor candidates.
    max_distortion
        Relative geodesic distortion above which anchors are dropped.
    min_anchors
        Anchors always kept.
    sigma
        Fall-off of the geodesic coordinates, as a fraction of the median geodesic
        distance between source anchors (about 0.2 m on an adult).

    Returns
    -------
    The refined :class:`Correspondence` (confidence: the original one, scaled by how
    well the vertex's geodesic coordinates agree, in ``[0, 1]``) and a report.
    """
    S = src_vertices if isinstance(src_vertices, Surface) else Surface(src_vertices, src_faces, validate=False)
    T = tgt_vertices if isinstance(tgt_vertices, Surface) else Surface(tgt_vertices, tgt_faces, validate=False)
    sv = S.vertices
    voted = np.flatnonzero(corr.voted)
    if len(voted) < min_anchors:
        return corr, RefineReport(np.zeros(0, np.int64), np.zeros(0, np.int64), 1.0, len(voted))
    conf = corr.confidence[voted]
    cand = voted[conf >= np.quantile(conf, 0.5)]
    pick = cand[farthest_points(sv[cand], n_anchors, int(np.argmax(corr.confidence[cand])))]
    # one geodesic path for the project: Surface.geodesics (heat method on the referenced
    # vertices, inf across components and for unreferenced vertices, cached solver)
    Ds = S.geodesics(pick)  # (V_s, n)
    tgt = corr.target_vertex[pick]
    Dt = T.geodesics(tgt)  # (V_t, n)
    Gs, Gt = Ds[pick], Dt[tgt]  # (n, n)
    iu = np.triu_indices(len(pick), 1)
    ok_pairs = (Gs[iu] > 1e-9) & np.isfinite(Gs[iu]) & np.isfinite(Gt[iu])
    scale = float(np.median(Gt[iu][ok_pairs] / Gs[iu][ok_pairs])) if ok_pairs.any() else 1.0
    keep = np.ones(len(pick), bool)
    rel = _distortion(Gs, Gt, scale)
    while keep.sum() > min_anchors:
        k = np.flatnonzero(keep)
        score = np.median(rel[np.ix_(k, k)], axis=1)
        worst = int(np.argmax(score))
        if score[worst] <= max_distortion:
            break
        keep[k[worst]] = False
        sub = np.flatnonzero(keep)
        sub_pairs = np.triu_indices(len(sub), 1)
        gs, gt = Gs[np.ix_(sub, sub)][sub_pairs], Gt[np.ix_(sub, sub)][sub_pairs]
        good = (gs > 1e-9) & np.isfinite(gt)
        if good.any():
            scale = float(np.median(gt[good] / gs[good]))
            rel = _distortion(Gs, Gt, scale)
    k = np.flatnonzero(keep)
    gs_k = Gs[np.ix_(k, k)][np.triu_indices(len(k), 1)]
    finite = gs_k[np.isfinite(gs_k)]
    sig = sigma * (float(np.median(finite)) if finite.size else 1.0) * scale
    xs = np.exp(-np.nan_to_num(Ds[:, k] * scale, nan=np.inf, posinf=np.inf) / sig)  # unreachable -> 0
    xt = np.exp(-np.nan_to_num(Dt[:, k], nan=np.inf, posinf=np.inf) / sig)
    dev = torch.device(device)
    q = torch.from_numpy(xs.astype(np.float32)).to(dev)
    b = torch.from_numpy(xt.astype(np.float32)).to(dev)
    nn_idx = nearest_features(q, b).cpu().numpy()
    # Confidence: how well the coordinates agree, relative to their own magnitude.
    resid = np.linalg.norm(xs - xt[nn_idx], axis=1) / (np.linalg.norm(xs, axis=1) + 1e-12)
    new_conf = np.clip(1 - resid, 0, 1).astype(np.float32)
    out = Correspondence(nn_idx.astype(np.int64), new_conf, corr.voted, corr.votes)
    return out, RefineReport(pick[k], tgt[k], scale, len(cand))
