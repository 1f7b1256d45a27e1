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
   on farthest-point samples of both meshes). Optionally (``local_from``), from that
   many functions on the search is local: among the 32 target-sample vertices nearest in
   space to the current target (faster, but a region on the wrong limb can no longer move).
4. ``k += step`` (``fine_step`` from ``fine_from`` on) until ``K``; the last step maps
   every source vertex (for reduced bases: the target of its nearest sample vertex, then
   the spectrally nearest of the 32 target vertices around it).

Because only the ``k0`` lowest frequencies of the seed matter at first, a seed whose
errors are local (the usual failure of per-pixel descriptors) is pulled back to a
consistent map; a seed that is wrong globally (the whole body mirrored) stays wrong.
Only confident seed vertices (voted, winning share at least the median) enter the first
least-squares fit. This is a refinement stage beside :mod:`pano4d.match.refine`; it
uses no learned component and needs no ground truth.
"""

from __future__ import annotations

from dataclasses import dataclass

import numba as nb
import numpy as np
import torch
from scipy.spatial import cKDTree

from pano4d.match.voting import Correspondence
from pano4d.ops.device import numpy_blas_single_thread
from pano4d.ops.graph import propagate
from pano4d.ops.nn import nearest_features
from pano4d.ops.sampling import farthest_points
from pano4d.ops.spectral import SpectralBasis, laplacian_basis


def _fit(phi_s: np.ndarray, phi_t_mapped: np.ndarray, weights: np.ndarray | None = None) -> np.ndarray:
    """``C (k, k)`` minimising ``||W^(1/2) (phi_s C - phi_t_mapped)||`` (rows: sample vertices)."""
    if weights is not None:
        w = np.sqrt(weights)[:, None]
        phi_s, phi_t_mapped = phi_s * w, phi_t_mapped * w
    # Normal equations: the sampled eigenvectors are close to orthogonal, so A^T A is well
    # conditioned, and this is about 3x faster than the SVD-based lstsq
    # (docs/design-notes.md, normal-equations); a tiny ridge keeps a degenerate sample solvable.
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


@dataclass(frozen=True)
class ZoomOutSettings:
    """Parameters of :func:`zoomout_refine` (the defaults are the benchmarked ones).

    Attributes
    ----------
    k
        Final number of Laplace–Beltrami functions (160: on the tuning pairs of
        ``bench/zoomout_settings.py``, disjoint from the benchmark's, clearly better than
        80 and as good as 200, whose bases cost more; ``docs/benchmarks/zoomout_settings.md``).
    resolution
        Bases of meshes with more vertices come from a decimated copy of about this many
        vertices (:func:`laplacian_basis`); ``None``: the full mesh (slow for large ``k``).
    k0, step, fine_from, fine_step
        The schedule (:func:`zoomout_schedule`): ``k0, k0 + step, ...`` up to
        ``fine_from``, then ``fine_step`` apart up to ``k`` (41 iterations by default;
        small steps in the low frequencies beat larger ones: ``bench/zoomout_settings.py``).
    samples
        Source vertices used in the iterations.
    samples_per_function
        With ``k`` functions, the iteration fits and searches on only the first
        ``max(min_samples, samples_per_function * k)`` of those ``samples`` (a prefix of a
        farthest-point order, so still spread over the body); ``None``: all of them at every
        ``k``. The searches at low ``k`` then cost a fraction (0.6-0.85x the time per map),
        but the low-frequency fits on fewer rows follow the seed's errors: on the tracker's
        tuning takes a whole frame's map went wrong at every rate tried
        (``docs/benchmarks/track_zoomout.md``), so it is off by default.
    min_samples
        The floor of that prefix.
    local_from
        From this many functions on, local searches (:func:`zoomout`; ``None``: full
        searches throughout). Only where the final step is local too (reduced bases,
        or ``exact_final=False``). From 40 on, ZoomOut takes less than half the time but
        loses accuracy on the tuning pairs and more on the benchmark's
        (``docs/benchmarks/zoomout_settings.md``, ``docs/match.md``), so the default stays
        with full searches.
    jump_candidates
        Coarse global candidates in the local searches (:func:`zoomout`; 0: none).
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
    samples_per_function: int | None = None
    min_samples: int = 500
    local_from: int | None = None
    jump_candidates: int = 0
    exact_final: bool | None = None

    def __post_init__(self) -> None:
        if self.k < 2 or self.k0 < 1:
            raise ValueError(f"invalid ZoomOut settings {self}")
        zoomout_schedule(self.k0, self.k, self.step, self.fine_from, self.fine_step)  # checks the steps
        if self.samples < 1 or self.jump_candidates < 0 or self.min_samples < 1:
            raise ValueError("ZoomOut samples must be positive and jump candidates non-negative")
        if self.samples_per_function is not None and self.samples_per_function < 1:
            raise ValueError("ZoomOut samples per function must be positive")
        if self.resolution is not None and self.resolution < 100:
            raise ValueError("ZoomOut resolution must be at least 100 vertices")


#: The final step compares every source vertex with every target vertex while ``V_s * V_t``
#: stays below this: 25k x 25k costs 50 G multiply-adds, where the local step is a small
#: fraction of that (docs/design-notes.md, exact-final-limit).
EXACT_FINAL_LIMIT = 2e8


@dataclass(frozen=True)
class SamplingPlan:
    """The source vertices ZoomOut reads its seed on: its iteration sample.

    One value handed to both stages: voting need only vote for these rows
    (``match_by_voting(..., rows=plan.rows)``) and :func:`zoomout` iterates on them.

    Attributes
    ----------
    rows
        ``(S,) int64`` source vertex indices in farthest-point order.
    """

    rows: np.ndarray


def sampling_plan(src_basis: SpectralBasis, src_points: np.ndarray, settings: ZoomOutSettings | None = None
                  ) -> SamplingPlan:
    """The :class:`SamplingPlan` of a source: the first ``settings.samples`` of its reduced
    basis' sample (already farthest-point ordered), else a farthest-point sample of
    ``src_points (V_s, 3)``."""
    st = settings if settings is not None else ZoomOutSettings()
    return SamplingPlan(_spread_sample(src_basis.sample, np.asarray(src_points, np.float64), st.samples))


def zoomout(src_basis: SpectralBasis, tgt_basis: SpectralBasis, init_map: np.ndarray, src_points: np.ndarray,
            settings: ZoomOutSettings | None = None, plan: SamplingPlan | None = None,
            init_weights: np.ndarray | None = None, device: str | torch.device = "cpu",
            tgt_points: np.ndarray | None = None, exact_final_limit: float = EXACT_FINAL_LIMIT) -> np.ndarray:
    """ZoomOut from an initial point map; see the module docstring.

    Parameters
    ----------
    src_basis, tgt_basis
        Bases of the source ``(V_s, K_s)`` and target ``(V_t, K_t)``; ZoomOut runs up to
        ``min(K_s, K_t)`` functions. A reduced basis' ``sample`` spreads the target sample.
    init_map
        ``(V_s,) int64`` target vertex of each source vertex.
    src_points
        ``(V_s, 3)`` source positions (for the samples and the final local search).
    settings
        The schedule (``k0``, ``step``, ``fine_from``, ``fine_step``), the sample size and
        the local searches (``local_from``, ``jump_candidates``) of
        :class:`ZoomOutSettings`; ``settings.k`` is not read here (the bases decide).
    plan
        The source iteration sample (:func:`sampling_plan`; drawn here when ``None``).
    init_weights
        ``(V_s,)`` non-negative weights of the seed in the first fit (``None``: uniform).
    device
        Where the nearest-neighbour searches run.
    tgt_points
        ``(V_t, 3)`` target positions. Needed for local searches; with them, pairs above
        ``exact_final_limit`` vertex pairs get the local final step (each source vertex
        takes the target of its nearest sample vertex, then the spectrally nearest of the
        32 target vertices around it); without them the final step is exhaustive.
    exact_final_limit
        See ``tgt_points`` (:data:`EXACT_FINAL_LIMIT` by default; 0 forces the local step).

    Returns
    -------
    ``(V_s,) int64`` the refined map.
    """
    st = settings if settings is not None else ZoomOutSettings()
    k0, step, samples = st.k0, st.step, st.samples
    fine_from, fine_step = st.fine_from, st.fine_step
    local_from, jump_candidates = st.local_from, st.jump_candidates
    K = min(src_basis.vectors.shape[1], tgt_basis.vectors.shape[1])
    if K < 2:
        return np.asarray(init_map, np.int64)
    ps, pt = src_basis.vectors, tgt_basis.vectors
    src_points = np.asarray(src_points, np.float64)
    sample = (plan if plan is not None else sampling_plan(src_basis, src_points, st)).rows
    # Iterate on a target sample too (the final step searches all target vertices):
    # the target sample is the seed's image of the source sample plus a spread sample of
    # the target (its reduced basis' sample, or a farthest-point sample of its embedding's
    # first 3 non-constant functions: the target's positions may be missing), so that
    # every region stays reachable.
    spread = _spread_sample(tgt_basis.sample, pt[:, 1:4], samples)
    seed = np.asarray(init_map, np.int64)
    ts = np.unique(np.concatenate([seed[sample], spread]))
    dev = torch.device(device)
    T = seed[sample]
    w = None if init_weights is None else np.asarray(init_weights, np.float64)[sample]
    ks = zoomout_schedule(k0, K, step, fine_from, fine_step)
    exact = tgt_points is None or float(len(ps)) * float(len(pt)) <= exact_final_limit
    tgt_pos = None if tgt_points is None else np.asarray(tgt_points, np.float64)
    near_ts = None  # (len(ts), 32) positions in ts of each target sample vertex's spatial neighbours
    coarse = np.searchsorted(ts, spread[:jump_candidates])  # positions in ts of the jump candidates
    # float32 torch copies of the sampled rows: the per-iteration products run in torch
    ps_s, pt_ts = _tensor(ps[sample], dev), _tensor(pt[ts], dev)
    def step(k: int, C: np.ndarray, T: np.ndarray) -> np.ndarray:
        """The map back from ``C`` on the first ``len(T)`` samples: each source row Phi_s[i]
        against the target rows pulled through the adjoint, Phi_t C^T, as in ZoomOut (far
        better than Phi_s C against Phi_t, since the least-squares C is not orthogonal:
        ``docs/design-notes.md``, adjoint-step)."""
        nonlocal near_ts
        q, emb_ts = ps_s[:len(T), :k], pt_ts[:, :k] @ _tensor(C.T, dev)
        if tgt_pos is not None and local_from is not None and k >= local_from:
            if near_ts is None:
                near_ts = _neighbours(tgt_pos[ts], tgt_pos[ts])
            cand = near_ts[np.searchsorted(ts, T)]  # T is always in ts
            if len(coarse):  # compared on the first local_from functions only (those the full searches used)
                kj = min(k, local_from)
                jump = nearest_features(q[:, :kj], emb_ts[torch.from_numpy(coarse).to(dev), :kj]).cpu().numpy()
                cand = np.concatenate([cand, coarse[jump][:, None]], axis=1)
            return ts[_local_nn(q.cpu().numpy(), emb_ts.cpu().numpy(), cand)]
        return ts[nearest_features(q, emb_ts).cpu().numpy()]

    # NumPy's fits on one BLAS thread: its pool and torch's otherwise fight for the cores
    # (docs/design-notes.md, single-blas)
    rows = _rows_per_iteration(ks, len(sample), st, w, k0)
    with numpy_blas_single_thread():
        for i, k in enumerate(ks):
            n = rows[i]
            C = _fit(ps[sample[:n], :k], pt[T[:n], :k], w[:n] if i == 0 and w is not None else None)
            if i < len(ks) - 1 or not exact:  # the exact final step needs only the last C
                m = rows[i + 1] if i < len(ks) - 1 else len(sample)  # the rows the next fit reads
                T = np.concatenate([step(k, C, T[:m]), T[m:]])
        k = ks[-1]
        if exact:  # every source vertex against every target vertex
            return _nn(ps[:, :k], pt[:, :k] @ C.T, dev).astype(np.int64)
        # every source vertex: the target of its nearest sample vertex, then a local search
        # (tgt_points is given: exact otherwise); all target rows, float32 torch (2x faster
        # than float64 NumPy at 25k x 160 x 160)
        emb_t = (_tensor(pt[:, :k], dev) @ _tensor(C.T, dev)).cpu().numpy()
        cand = _neighbours(tgt_pos, tgt_pos[T])  # around each sample vertex's target
        _, near = cKDTree(src_points[sample]).query(src_points, workers=-1)
        return _local_nn(ps[:, :k], emb_t, cand[near])


def _rows_per_iteration(ks: list[int], n_sample: int, st: ZoomOutSettings, weights: np.ndarray | None,
                        k0: int) -> list[int]:
    """How many of the sample's rows (a prefix) each iteration of schedule ``ks`` fits on:
    all of them unless ``st.samples_per_function`` is set, then ``samples_per_function * k``
    (at least ``st.min_samples``), all rows at the last ``k``, never fewer than the previous
    iteration's, and in the first fit enough rows to hold ``2 k0`` seed rows of positive
    ``weights (S,)``."""
    if st.samples_per_function is None:
        return [n_sample] * len(ks)
    rows = [min(n_sample, max(st.min_samples, st.samples_per_function * k)) for k in ks]
    rows[-1] = n_sample
    if weights is not None:
        positive = np.flatnonzero(weights > 0)
        rows[0] = max(rows[0], int(positive[2 * k0 - 1]) + 1 if len(positive) >= 2 * k0 else n_sample)
    return list(np.maximum.accumulate(rows))


def _spread_sample(reduced: np.ndarray | None, coords: np.ndarray, n: int) -> np.ndarray:
    """At most ``n`` well-spread vertices in farthest-point order: the first ``n`` of a reduced
    basis' sample (already in that order), else a farthest-point sample of ``coords (V, c)``."""
    if reduced is None:
        return farthest_points(coords, n)
    return reduced[:n]


def _tensor(a: np.ndarray, dev: torch.device) -> torch.Tensor:
    return torch.from_numpy(np.ascontiguousarray(a, np.float32)).to(dev)


def _nn(query: np.ndarray, base: np.ndarray, dev: torch.device) -> np.ndarray:
    """Nearest row of ``base (m, k)`` for each row of ``query (n, k)``."""
    return nearest_features(_tensor(query, dev), _tensor(base, dev)).cpu().numpy()


def _neighbours(points: np.ndarray, anchors: np.ndarray, n: int = 32) -> np.ndarray:
    """``(A, min(n, P))`` indices of the ``n`` points of ``points (P, 3)`` nearest to each of ``anchors (A, 3)``."""
    n = min(n, len(points))
    return np.asarray(cKDTree(points).query(anchors, k=n, workers=-1)[1], np.int64).reshape(len(anchors), n)


def _local_nn(emb_q: np.ndarray, emb_t: np.ndarray, cand: np.ndarray) -> np.ndarray:
    """For each row of ``emb_q (n, k)``: the entry of its candidate row ``cand (n, c)`` whose row
    of ``emb_t (m, k)`` is nearest (the local ZoomOut search). ``(n,) int64`` indices into ``emb_t``."""
    et = np.ascontiguousarray(emb_t, np.float32)
    return _best_candidate(np.ascontiguousarray(emb_q, np.float32), et, (et * et).sum(1), np.ascontiguousarray(cand))


@nb.njit(cache=True, fastmath=True)
def _best_candidate(q: np.ndarray, base: np.ndarray, norm2: np.ndarray, cand: np.ndarray) -> np.ndarray:
    """``cand[i, argmin_j ||q[i] - base[cand[i, j]]||]`` for every row (``q (n, k)``, ``base (m, k)``,
    ``norm2 (m,)`` its squared row norms, ``cand (n, c)``). A kernel of our own: no library
    scores per-row candidate sets without materialising the gather, and torch's gather +
    batched product was slower (``docs/design-notes.md``, candidate-kernel). One thread: a
    parallel version was no faster between torch's calls."""
    n, c = cand.shape
    k = q.shape[1]
    out = np.empty(n, np.int64)
    for i in range(n):
        best, arg = np.inf, cand[i, 0]
        for j in range(c):
            t = cand[i, j]
            dot = 0.0
            for d in range(k):
                dot += q[i, d] * base[t, d]
            score = norm2[t] - 2.0 * dot
            if score < best:
                best, arg = score, t
        out[i] = arg
    return out


def zoomout_refine(src_vertices: np.ndarray, src_faces: np.ndarray, tgt_vertices: np.ndarray, tgt_faces: np.ndarray,
                   corr: Correspondence, settings: ZoomOutSettings | None = None,
                   src_basis: SpectralBasis | None = None, tgt_basis: SpectralBasis | None = None,
                   device: str | torch.device = "cpu", plan: SamplingPlan | None = None) -> Correspondence:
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
    plan
        :func:`sampling_plan` of ``src_basis`` if the caller already drew it (the voting
        seed was restricted to its rows); ``None``: drawn here.

    Returns
    -------
    The refined :class:`Correspondence`; ``confidence`` is the seed's (an unvoted vertex:
    that of its nearest voted vertex along the edges) where the map kept the seed's target
    within 5 % of the target's bounding-box diagonal, else half of it (ZoomOut gives no
    score of its own). ZoomOut reads the seed only on the plan's rows, so only those
    rows need votes (``match_by_voting(..., rows=plan.rows)``); there, a row without votes counts
    with its propagated target, which then comes from the nearest voted sample vertex.
    """
    st = settings if settings is not None else ZoomOutSettings()
    k = st.k
    sb = src_basis if src_basis is not None else laplacian_basis(src_vertices, src_faces, k, st.resolution)
    tb = tgt_basis if tgt_basis is not None else laplacian_basis(tgt_vertices, tgt_faces, k, st.resolution)
    sb = SpectralBasis(sb.vectors[:, :k], sb.values[:k], sb.sample)
    tb = SpectralBasis(tb.vectors[:, :k], tb.values[:k], tb.sample)
    # First-fit weights: the winning vote share of the voted sample vertices at or above
    # their median, 0 elsewhere (read on the sample only, like the seed itself).
    plan = plan if plan is not None else sampling_plan(sb, src_vertices, st)
    rows = plan.rows
    conf = np.asarray(corr.confidence, np.float64)[rows]
    voted = np.asarray(corr.voted, bool)[rows]
    med = np.median(conf[voted]) if voted.any() else 0.0
    weights: np.ndarray | None = np.zeros(len(src_vertices))
    weights[rows] = np.where(voted & (conf >= med), conf, 0.0)
    if (weights[rows] > 0).sum() < 2 * st.k0:
        weights = None
    exact = st.exact_final if st.exact_final is not None else (sb.sample is None and tb.sample is None)
    T = zoomout(sb, tb, corr.target_vertex, src_vertices, st, plan, init_weights=weights, device=device,
                tgt_points=None if exact else tgt_vertices)
    tv = np.asarray(tgt_vertices, np.float64)
    diag = float(np.linalg.norm(tv.max(0) - tv.min(0)))
    moved = np.linalg.norm(tv[T] - tv[corr.target_vertex], axis=1) > 0.05 * diag
    seed_conf = np.asarray(corr.confidence, np.float32)
    if corr.voted.any() and not corr.voted.all():
        seed_conf = propagate(seed_conf, corr.voted, np.asarray(src_vertices, np.float64), src_faces)
    new_conf = np.where(moved, 0.5 * seed_conf, seed_conf).astype(np.float32)
    return Correspondence(T, new_conf, corr.voted, corr.votes)
