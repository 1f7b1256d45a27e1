"""Rate planning: the code size, decoder width and code quantisation for a byte budget."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from pano4d.codec.container import MAX_Q_CODE
from pano4d.codec.layout import DecoderLayout
from pano4d.codec.predict import Predictor

#: rate control never quantises codes coarser than this many bits (coarser ruins the stream)
MIN_Q_NUDGE = 4
#: rate control's last search stops once the stream lies this share under the target, or closer
LAND_TOLERANCE = 0.01
#: Rate control's second plan models the autoencoder as worth this many principal components
#: more than its code size (its nonlinear decoder captures what a linear basis needs more
#: entries for). On 48-frame ground-truth motions at 0.8-1.2 bpvf the code sizes it picks
#: (0.5-0.65x the PCA model's) had 1.5-2.8x less KG error and 5-8x fewer crumpled
#: triangles; at 4 bpvf, or at 1.2-2 bpvf over 150 frames, the PCA model's larger codes
#: were better (the decoder's fit, not the tail, limits them there): hence two plans, and
#: the encoder keeps the one it measures better (``docs/codec.md``, two plans).
AE_EXTRA_MODES = 8
#: ... and trains it only where the first plan's estimated KG error is at least this: below it
#: the decoder's own fit limits the stream and the smaller code lost every time it was tried
#: (4 bpvf on 48 frames, 1.2-2 bpvf on 150, the 300-frame x 25k speed clip at 1 bpvf: KG
#: 0.002-0.015), at twice the encoding time
SECOND_PLAN_MIN_KG = 0.02


def modulus_bits(bits: float) -> int:
    """The whole bits a code precision of ``bits`` needs in the stream (the header's ``q_code``).

    The codes are quantised with ``2^bits - 1`` steps over the widest entry's range, and
    ``bits`` need not be whole: the stream carries the step itself, and its ``q_code`` is
    the modulus of the predicted residuals, which must exceed every quantised value.
    """
    return max(1, int(np.ceil(bits - 1e-9)))


def land_under(target: float, bits: float, build: Callable[[float], tuple[bytes, dict[str, int]]],
               first: tuple[bytes, dict[str, int]] | None = None, tolerance: float = LAND_TOLERANCE,
               iterations: int = 8) -> tuple[bytes, dict[str, int], float]:
    """The finest code precision whose stream is not larger than ``target`` bytes.

    Brackets the precision a bit at a time from ``bits``, then bisects on it (fractional
    bits) until the stream lies within ``tolerance`` under the target; ``build(bits) ->
    (stream, sections)`` packs the already fine-tuned codes at that precision (no
    retraining). Where even :data:`MIN_Q_NUDGE` bits are over the target, that smallest
    stream is returned. Whole-bit steps moved the stream by ``k / N`` bits per vertex per
    frame (about 0.3 bpvf for 16 entries over 48 frames): rate control used to land 2-5 %
    over its target, which put a 2-bpvf colour stream over its budget.

    Returns
    -------
    stream : bytes
    sections : dict
    bits : float
        The precision chosen (``modulus_bits(bits)`` is the header's ``q_code``).
    """
    made: dict[float, tuple[bytes, dict[str, int]]] = {} if first is None else {bits: first}

    def size(b: float) -> int:
        if b not in made:
            made[b] = build(b)
        return len(made[b][0])

    lo, hi = min(float(MIN_Q_NUDGE), bits), float(MAX_Q_CODE)
    under, over = (bits, None) if size(bits) <= target else (None, bits)
    while under is None:  # coarser, a bit at a time
        b = max(lo, over - 1.0)
        if b == over:
            return (*made[over], over)
        if size(b) <= target:
            under = b
        else:
            over = b
    while over is None and size(under) < target * (1 - tolerance):  # finer, a bit at a time
        b = min(hi, under + 1.0)
        if b == under:
            break
        if size(b) <= target:
            under = b
        else:
            over = b
    for _ in range(iterations):
        if over is None or size(under) >= target * (1 - tolerance):
            break
        mid = 0.5 * (under + over)
        if size(mid) <= target:
            under = mid
        else:
            over = mid
    return (*made[under], under)


def entropy_bytes(q: np.ndarray, pred: Predictor, hi: int) -> float:
    """Zeroth-order entropy of the code entries' parallelogram residuals (per entry
    column), in bytes: a fast stand-in for the packed size in rate planning (the byte-plane
    LZMA lands close to it: ``docs/design-notes.md``, entropy-proxy)."""
    d = pred.residuals(np.asarray(q, np.int64).reshape(len(q), -1), hi)
    return float(_column_bits(d).sum()) / 8 if d.size else 0.0


class _CodeSizes:
    """Per-column entropy (bits) of the predicted, quantised PCA coefficients ``(V, K)``
    for each step ``width / (2^q - 1)``, for the rate planner.

    Computed once per ``(width, q)`` for all columns instead of once per code size
    (the planner's grid then only sums columns). A column whose residuals span more than
    4,096 steps is in the high-rate regime: halving the step adds one bit per entry
    there, so its finer sizes are extrapolated instead of counted. Columns are computed
    only as far as the grid asks (large code sizes stop at low ``q`` once over budget).
    This cuts a plan's time by more than half (``docs/design-notes.md``, column-cache).
    """

    def __init__(self, proj: np.ndarray, lo: np.ndarray, pred: Predictor) -> None:
        self.proj, self.lo, self.pred = proj, lo, pred
        self.cache: dict[tuple[float, int], np.ndarray] = {}
        self.wide: dict[tuple[float, int], np.ndarray] = {}

    def bits(self, width: float, q: int, k: int) -> np.ndarray:
        """Bits of the first ``k`` columns at step ``width / (2^q - 1)``, ``(k,)``."""
        key = (width, q)
        have = self.cache.get(key, np.zeros(0))
        if len(have) >= k:
            return have[:k]
        v = self.proj.shape[0]
        cols = np.arange(len(have), k)
        bits = np.empty(len(cols))
        wide = np.zeros(len(cols), bool)
        if q > 6:
            self.bits(width, q - 1, k)
            prev = (width, q - 1)
            wide_prev = self.wide[prev][cols]
            bits[wide_prev] = self.cache[prev][cols][wide_prev] + v
            wide[wide_prev] = True
        todo = np.flatnonzero(~wide)
        if todo.size:
            step = max(width / (2**q - 1), 1e-12)
            c = cols[todo]
            qi = np.round((self.proj[:, c] - self.lo[c]) / step).astype(np.int64)
            r = self.pred.residuals(qi, 2**q)
            bits[todo] = _column_bits(r)
            wide[todo] = (r.max(0) - r.min(0)) > 4096
        self.cache[key] = np.concatenate([have, bits])
        self.wide[key] = np.concatenate([self.wide.get(key, np.zeros(0, bool)), wide])
        return self.cache[key][:k]


def _column_bits(r: np.ndarray) -> np.ndarray:
    """Zeroth-order entropy in bits of each column of ``r (V, m)`` int64, ``(m,)``."""
    d = r - r.min(0)
    span = d.max(0) + 1 if d.size else np.zeros(0, np.int64)
    out = np.zeros(d.shape[1])
    narrow = np.flatnonzero(span <= 65536)
    if narrow.size:  # one bincount for all narrow columns, each shifted into its own range
        offs = np.r_[0, np.cumsum(span[narrow])[:-1]]
        counts = np.bincount((d[:, narrow] + offs).ravel(), minlength=int(span[narrow].sum())).astype(np.float64)
        col = np.repeat(np.arange(narrow.size), span[narrow])
        nz = counts > 0
        out[narrow] = np.bincount(col[nz], -(counts[nz] * np.log2(counts[nz] / d.shape[0])), minlength=narrow.size)
    for j in np.flatnonzero(span > 65536):
        _, cnt = np.unique(d[:, j], return_counts=True)
        out[j] = float(-(cnt * np.log2(cnt / d.shape[0])).sum())
    return out


def plan_rate(x: np.ndarray, target_bytes: float, fixed_bytes: float, q_weight: int, q_linear: int,
               pred: Predictor, min_k: int = 2, extra_modes: int = 0) -> tuple[int, tuple[int, int], int, bool]:
    """Rate-distortion plan for a byte budget, using PCA codes as a proxy for the AE's.

    For code sizes ``k`` on a grid and code quantisations ``q``, the stream size is
    estimated from the quantised PCA coefficients (the autoencoder starts from them) and
    the decoder weights; the distortion by the PCA tail energy
    plus the quantisation noise ``step^2 / 12`` per entry (sizes from the entropy of the
    predicted entries' residuals, :func:`entropy_bytes`); with ``extra_modes`` the tail is
    that of ``k + extra_modes`` components (:data:`AE_EXTRA_MODES`, :func:`rate_plans`).
    Returns ``(k, hidden, q_code)`` of least distortion within the budget, and whether any plan fits it. When none does
    (the connectivity alone is over the budget: a short clip, e.g. a segment of a few
    frames), the plan is the best one for the budget spent on the motion alone, the
    connectivity on top (``False``, which the caller must report): the smallest plan, ``min_k``
    functions at 8 bits, had a 6-frame, 16k-vertex segment 40-60 mm off on average (300 mm
    at worst) where the budget spent on the motion keeps it within a few millimetres
    (``docs/benchmarks/pipeline.md``, segments).

    Widths 16 or 32, ``k`` up to 512. Plans whose estimated KG error is below 0.001
    count as equal (the fit of the trained decoder, not the budget, limits them there),
    and among those the largest is taken, so that rate control lands on a generous
    target instead of leaving the stream smaller than asked.
    (Before per-row weight scales, wide decoders for 4-8 bpvf lost fidelity: the
    per-tensor scale of the linear path; that is why this range was once capped.)
    """

    cands, met = _plans(x, target_bytes, fixed_bytes, q_weight, q_linear, pred, min_k, (extra_modes,))
    best = _best(cands[0])
    assert best is not None
    return (*best[:3], met)


def rate_plans(x: np.ndarray, target_bytes: float, fixed_bytes: float, q_weight: int, q_linear: int,
               pred: Predictor, min_k: int = 2) -> tuple[list[tuple[int, tuple[int, int], int]], bool]:
    """The plans rate control trains, best guess first, and whether they fit the budget.

    :func:`plan_rate` models the trained autoencoder by PCA, which is right where the
    decoder's fit limits the stream (high rates, long clips) and pessimistic where the tail
    does (a nonlinear decoder with ``k`` entries does as well as many more components); the
    second plan models it as :data:`AE_EXTRA_MODES` components more, among code sizes below
    the first's (on tracked, noisy trajectories the two models often agree, and the next
    smaller code was the better one: the held-out spin kick at 1.2 bpvf, k 12 against 15, KG
    1.07 against 1.27, crumpled triangles 3.5 % against 5.0 % in the worst frame). Both are
    measured (``pano4d.codec.encode``), the better kept; where the first is the smallest code
    size, or its estimated KG error is below :data:`SECOND_PLAN_MIN_KG`, or no plan fits the
    budget, there is one.

    Returns
    -------
    plans : list of ``(k, hidden, q_code)``, one or two, distinct in ``(k, hidden)``
    rate_met : bool
    """
    cands, met = _plans(x, target_bytes, fixed_bytes, q_weight, q_linear, pred, min_k, (0, AE_EXTRA_MODES))
    first = _best(cands[0])
    assert first is not None
    if not met or first[0] <= min_k or first[3] < SECOND_PLAN_MIN_KG:
        return [first[:3]], met
    second = _best(cands[1], below=first[0])
    return ([first[:3]] if second is None else [first[:3], second[:3]]), met


def _plans(x: np.ndarray, target_bytes: float, fixed_bytes: float, q_weight: int, q_linear: int, pred: Predictor,
           min_k: int, extras: tuple[int, ...]) -> tuple[list[list[tuple]], bool]:
    """:func:`_plan`'s candidates per tail model in ``extras``, and whether they fit the budget
    (else spent on the motion alone, as :func:`plan_rate` says)."""
    got = _plan(x, target_bytes, fixed_bytes, q_weight, q_linear, pred, min_k, extras)
    if got is not None:
        return got, True
    got = _plan(x, target_bytes + fixed_bytes, fixed_bytes, q_weight, q_linear, pred, min_k, extras)
    if got is not None:
        return got, False
    return [[(float("inf"), min_k, (16, 16), 8, 0.0, float("inf"))] for _ in extras], False


def _best(cands: list[tuple], below: int | None = None) -> tuple[int, tuple[int, int], int, float] | None:
    """The plan ``(k, hidden, q_code, KG)`` of least distortion among :func:`_plan`'s candidates
    (in their search order), of code sizes under ``below`` when given; ``None`` where none is.
    Where the distortion is flat (saturated, within 2 %), the larger stream: spend the budget."""
    best = None
    for c in cands:
        if below is not None and c[1] >= below:
            continue
        if best is None or c[0] < best[0] * 0.98 or (c[0] <= best[0] * 1.02 and c[4] > best[4]):
            best = c
    return None if best is None else (best[1], best[2], best[3], best[5])


def _plan(x: np.ndarray, target_bytes: float, fixed_bytes: float, q_weight: int, q_linear: int, pred: Predictor,
          min_k: int, extras: tuple[int, ...] = (0,)) -> list[list[tuple]] | None:
    """:func:`plan_rate`'s search: for each tail model (the tail of ``k + extra`` components for
    each ``extra`` in ``extras``) every plan within ``target_bytes``, in search order, as
    ``(distortion, k, hidden, q_code, bytes, KG)`` (KG: the error the model expects), for
    :func:`_best`; ``None`` where none fits."""
    from pano4d.codec.autoencoder import principal_directions

    v, _, n = x.shape
    flat = x.reshape(v, -1).astype(np.float64)
    mu, energy, vh = principal_directions(flat)
    kmax = int(min(512, len(energy), v))
    proj = (flat - mu) @ vh[:kmax].T  # (V, kmax)
    motion = float(((x - x.mean(axis=2, keepdims=True)) ** 2).sum())  # KG's denominator, squared
    floor = (0.001 / 100) ** 2 * motion
    h = 16 if target_bytes < 60_000 else 32
    lo = proj.min(0)
    ranges = proj.max(0) - lo
    sizes = _CodeSizes(proj, lo, pred)
    cands: list[list[tuple]] = [[] for _ in extras]
    fits_at: int | None = None  # the largest code size with a plan in the budget
    for k in sorted({max(min_k, int(round(x_))) for x_ in np.geomspace(2, kmax, 18)}):
        wbytes = DecoderLayout(k, (h, h), n, q_weight, q_linear).estimated_bytes()
        tails = [float(energy[min(k + e, len(energy)):].sum()) for e in extras]
        width = float(ranges[:k].max())
        for q in range(6, MAX_Q_CODE + 1):
            step = max(width / (2**q - 1), 1e-12)  # = code_step(proj[:, :k], q)
            size = fixed_bytes + wbytes + sizes.bits(width, q, k).sum() / 8 + 8 * k
            if size > target_bytes:
                break
            fits_at = k
            for j, tail in enumerate(tails):
                dist = max(tail + v * k * step**2 / 12, floor)
                cands[j].append((dist, k, (h, h), q, size, 100 * float(np.sqrt(dist / max(motion, 1e-300)))))
        if fits_at is not None and fits_at < k and size > target_bytes and q == 6:
            break
    return cands if fits_at is not None else None
