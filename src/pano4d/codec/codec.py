"""Encoding an animation into a ``.p4d`` bitstream and decoding it back.

Stream contents (``docs/format.md``): normalisation (4 floats), connectivity (Draco's
Edgebreaker, carrying the input vertex order), the quantised per-vertex
codes (per-entry minimum and a common step; parallelogram prediction along Draco's
vertex order, :mod:`pano4d.codec.predict`; residual byte planes LZMA-coded),
and the quantised decoder weights (one scale per row, LZMA). The rate is
``8 * len(stream) / (V * N)`` and counts every byte the decoder reads.
"""

from __future__ import annotations

import struct
import time
import warnings
from dataclasses import dataclass, field

import numpy as np

from pano4d.codec.container import (
    MAX_Q_CODE,
    Header,
    lzma_pack,
    lzma_unpack,
    read_container,
    write_container,
)
from pano4d.codec.predict import Predictor
from pano4d.errors import InputError
from pano4d.io.animation import Animation, validate_animation


@dataclass
class EncodeOptions:
    """Encoder settings.

    Attributes
    ----------
    code_size
        Code entries per vertex ``k`` (ignored when ``bpvf`` is set).
    bpvf
        Target rate; picks ``k``, widths and quantisation to land within 10 %.
    hidden
        Decoder widths ``(h1, h2)``; chosen from the rate when ``None``.
    q_code, q_weight, q_linear
        Quantisation bits of codes, of the nonlinear decoder weights and of the linear
        (PCA-initialised) decoder path (``q_code`` is searched under rate control).
    iterations, finetune_iterations, batch, lr
        Training schedule (the paper: batch 200, ~6,000 iterations).
    seed, device
        Determinism and ``"auto"`` / ``"cpu"`` / ``"cuda"``.
    """

    code_size: int = 16
    bpvf: float | None = None
    hidden: tuple[int, int] | None = None
    q_code: int = 10
    q_weight: int = 8
    q_linear: int = 14
    iterations: int = 1500
    finetune_iterations: int = 300
    batch: int = 512
    lr: float = 2e-3
    seed: int = 0
    device: str = "auto"
    progress: bool = False


@dataclass
class EncodeReport:
    """What the encoder did: sizes per section, chosen parameters, timings."""

    n_bytes: int
    bpvf: float
    sections: dict[str, int]
    code_size: int
    hidden: tuple[int, int]
    q_code: int
    q_weight: int
    seconds: dict[str, float] = field(default_factory=dict)
    train_mse: float = 0.0
    #: ``False`` when the ``bpvf`` budget was below the smallest stream (a :class:`RateWarning` said so)
    rate_met: bool = True


class RateWarning(UserWarning):
    """The rate budget cannot be met: the stream is larger than asked."""


#: the rate nudge never quantises codes coarser than this (coarser ruins the stream)
MIN_Q_NUDGE = 4


# ------------------------------------------------------------------------- helpers

def _zigzag(a: np.ndarray) -> np.ndarray:
    a = a.astype(np.int64)
    return ((a << 1) ^ (a >> 63)).astype(np.uint64)


def _unzigzag(u: np.ndarray) -> np.ndarray:
    """Inverse of :func:`_zigzag` for values below ``2**32`` (int64 out)."""
    u = u.astype(np.uint32)
    return ((u >> np.uint32(1)).view(np.int32) ^ -(u & np.uint32(1)).view(np.int32)).astype(np.int64)


def _encode_connectivity(anim: Animation) -> tuple[bytes, np.ndarray]:
    """Connectivity with Draco's Edgebreaker, the input vertex order riding along.

    Draco reorders vertices. Instead of positions it is given each vertex's *index*,
    written in base 256 (8-bit exact quantisation, 3 digits: up to 16.7M vertices; base
    4096 beyond), so the decoder reads the permutation back from the "positions".
    Costs ~18 kB for a 13k-vertex body (connectivity alone would be ~2.4 kB, a separate
    LZMA'd permutation ~17 kB).

    Returns the section payload and ``order`` (Draco vertex -> input vertex).
    """
    import DracoPy

    v = anim.n_vertices
    base, bits = (256, 8) if v <= 256**3 else (4096, 12)
    i = np.arange(v)
    digits = np.stack([i % base, (i // base) % base, i // (base * base)], axis=1).astype(np.float64)
    try:
        blob = DracoPy.encode(digits, anim.faces, quantization_bits=bits, compression_level=10,
                              quantization_range=float(base - 1), quantization_origin=[0.0, 0.0, 0.0])
        m = DracoPy.decode(blob)
        order = _digits_to_index(np.asarray(m.points), base)
        faces_d = np.asarray(m.faces, np.int64)
        ok = (len(order) == v and np.array_equal(np.sort(order), i)
              and np.array_equal(np.sort(np.sort(order[faces_d], axis=1), axis=0),
                                 np.sort(np.sort(anim.faces, axis=1), axis=0)))
    except Exception:  # Draco refuses some inputs (e.g. unreferenced vertices)
        ok = False
    if ok:
        return b"I" + struct.pack("<H", base) + blob, order
    # Fallback: faces in input order, delta-coded, LZMA.
    f = anim.faces.astype(np.int64).ravel()
    return b"L" + lzma_pack(_zigzag(np.diff(f, prepend=0)).astype(np.uint32).tobytes()), i


def _digits_to_index(points: np.ndarray, base: int) -> np.ndarray:
    q = np.round(np.asarray(points, np.float64)).astype(np.int64)
    return q[:, 0] + base * q[:, 1] + base * base * q[:, 2]


def _decode_connectivity(blob: bytes, n_vertices: int, n_faces: int, source: str | None
                         ) -> tuple[np.ndarray, np.ndarray]:
    """Returns faces in input vertex indexing and ``order`` (stream vertex -> input vertex)."""
    if not blob:
        raise InputError("corrupt CONN section (empty)", source)
    kind, body = blob[:1], blob[1:]
    if kind == b"I":
        import DracoPy

        if len(body) < 2:
            raise InputError("corrupt CONN section (too short)", source)
        (base,) = struct.unpack_from("<H", body, 0)
        if base not in (256, 4096):
            raise InputError("corrupt CONN section (index base)", source)
        try:
            m = DracoPy.decode(body[2:])
        except Exception as exc:  # Draco raises its own error types
            raise InputError(f"corrupt CONN section (Draco: {exc})", source) from None
        faces = np.asarray(m.faces, np.int64).reshape(-1, 3)
        pts = np.asarray(m.points)
        if len(pts) != n_vertices or len(faces) != n_faces:
            raise InputError("corrupt CONN section (counts differ from the header)", source)
        order = _digits_to_index(pts, base)
        if not np.array_equal(np.sort(order), np.arange(n_vertices)):
            raise InputError("corrupt CONN section (vertex order is not a permutation)", source)
        return order[faces], order
    if kind == b"L":
        raw = lzma_unpack(body, n_faces * 3 * 4, "CONN", source)
        f = np.cumsum(_unzigzag(np.frombuffer(raw, np.uint32))).reshape(-1, 3)
        if f.min(initial=0) < 0 or f.max(initial=0) >= n_vertices:
            raise InputError("corrupt CONN section (indices out of range)", source)
        return f, np.arange(n_vertices)
    raise InputError("corrupt CONN section (unknown kind)", source)


def _planes(z: np.ndarray) -> tuple[int, bytes]:
    """Unsigned values -> (element width, bytes with the width's byte planes one after the other).

    Splitting 16-bit residuals into a low-byte and a high-byte plane lets LZMA model the
    (nearly constant) high bytes apart: measured 168 -> 160 kB for 13k x 40 codes at 15 bits.
    """
    width = 1 if z.max(initial=0) < 256 else (2 if z.max() < 65536 else 4)
    a = z.astype({1: np.uint8, 2: np.uint16, 4: np.uint32}[width])
    return width, np.ascontiguousarray(a.view(np.uint8).reshape(-1, width).T).tobytes()


def _unplanes(raw: bytes, width: int, count: int) -> np.ndarray:
    b = np.frombuffer(raw, np.uint8).reshape(width, count)
    return np.ascontiguousarray(b.T).view({1: np.uint8, 2: np.uint16, 4: np.uint32}[width]).ravel()


def _pack_codes(q: np.ndarray, bits: int, pred: Predictor) -> bytes:
    """Quantised codes ``(V, k)`` in stream order -> parallelogram residuals, zig-zag,
    per code entry (column-major), byte planes, LZMA."""
    r = pred.residuals(q, 2**bits)
    width, raw = _planes(_zigzag(r.T.ravel()))
    return struct.pack("<B", width) + lzma_pack(raw)


def _unpack_codes(blob: bytes, n: int, k: int, bits: int, pred: Predictor, source: str | None) -> np.ndarray:
    if len(blob) < 1:
        raise InputError("corrupt CODE section", source)
    width = blob[0]
    if width not in (1, 2, 4):
        raise InputError("corrupt CODE section (element width)", source)
    raw = lzma_unpack(blob[1:], n * k * width, "CODE", source)
    r = _unzigzag(_unplanes(raw, width, n * k)).reshape(k, n).T
    return pred.reconstruct(r, 2**bits)


# ------------------------------------------------------------------------- encoder

def _normalise(anim: Animation) -> tuple[np.ndarray, np.ndarray, float]:
    x = anim.vertices.transpose(1, 2, 0).astype(np.float64)  # (V, 3, N)
    offset = x.mean(axis=(0, 2))
    scale = float((x - offset[None, :, None]).std()) or 1.0
    return ((x - offset[None, :, None]) / scale).astype(np.float32), offset, scale


def _entropy_bytes(q: np.ndarray, pred: Predictor, hi: int) -> float:
    """Zeroth-order entropy of the code entries' parallelogram residuals (per entry
    column), in bytes: a fast stand-in for the packed size in rate planning (the byte-plane
    LZMA lands within ~5 % of it, measured)."""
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
    Measured, 300 x 25k clip at 1 bpvf, same plan, each the first plan of a fresh
    process: 23.2 s counting every plan, 8.7 s this way (that includes loading the
    compiled predictor; most of the rest is the trajectory PCA and the projection).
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


def _plan_rate(x: np.ndarray, target_bytes: float, fixed_bytes: float, q_weight: int, q_linear: int,
               pred: Predictor) -> tuple[int, tuple[int, int], int, bool]:
    """Rate-distortion plan for a byte budget, using PCA codes as a proxy for the AE's.

    For code sizes ``k`` on a grid and code quantisations ``q``, the stream size is
    estimated from the quantised PCA coefficients (the autoencoder starts from them) and
    the decoder weights; the distortion by the PCA tail energy
    plus the quantisation noise ``step^2 / 12`` per entry (sizes from the entropy of the
    predicted entries' residuals, :func:`_entropy_bytes`). Returns ``(k, hidden, q_code)``
    of least distortion within the budget, and whether any plan fits it (``False``: the
    smallest plan, 2 functions at 8 bits, which the caller must report).

    Widths 16 or 32, ``k`` up to 512. Plans whose estimated KG error is below 0.001
    count as equal (the fit of the trained decoder, not the budget, limits them there),
    and among those the largest is taken, so that rate control lands on a generous
    target instead of leaving the stream smaller than asked.
    (Before per-row weight scales, wide decoders for 4-8 bpvf lost fidelity: the
    per-tensor scale of the linear path; that is why this range was once capped.)
    """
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
    best = None
    for k in sorted({int(round(x_)) for x_ in np.geomspace(2, kmax, 18)}):
        wbytes = ((3 * (k * h + h + h * h + h + h * n + n) * q_weight + 3 * (k * n) * q_linear + 3 * n * 32) / 8 * 0.9
                  + 4 * 3 * (2 * k + 2 * h))  # per-row weight scales
        tail = float(energy[k:].sum())
        width = float(ranges[:k].max())
        for q in range(6, MAX_Q_CODE + 1):
            step = max(width / (2**q - 1), 1e-12)  # = code_step(proj[:, :k], q)
            size = fixed_bytes + wbytes + sizes.bits(width, q, k).sum() / 8 + 8 * k
            if size > target_bytes:
                break
            dist = max(tail + v * k * step**2 / 12, floor)
            # least distortion; where it is flat (saturated), spend the budget anyway
            if best is None or dist < best[0] * 0.98 or (dist <= best[0] * 1.02 and size > best[4]):
                best = (dist, k, (h, h), q, size)
        if best is not None and best[1] < k and size > target_bytes and q == 6:
            break
    if best is None:
        return 2, (16, 16), 8, False
    return best[1], best[2], best[3], True


def encode(anim: Animation, options: EncodeOptions | None = None) -> tuple[bytes, EncodeReport]:
    """Compress an animation.

    Parameters
    ----------
    anim
        ``faces (F, 3)``, ``vertices (N, V, 3)`` metres.
    options
        :class:`EncodeOptions`; ``bpvf`` turns on rate control.

    Returns
    -------
    stream : bytes
        The ``.p4d`` file.
    report : EncodeReport
    """
    import torch

    from pano4d.codec.autoencoder import code_step, finetune_quantised, row_scales, train_autoencoder

    opt = options or EncodeOptions()
    anim = validate_animation(anim.faces, anim.vertices) if not isinstance(anim, Animation) else anim
    v, n = anim.n_vertices, anim.n_frames
    times: dict[str, float] = {}
    t0 = time.perf_counter()
    conn, order = _encode_connectivity(anim)
    times["connectivity"] = time.perf_counter() - t0
    x, offset, scale = _normalise(anim)
    x = x[order]  # work in Draco's vertex order
    pred = Predictor.in_stream_order(anim.faces, order)
    fixed = 8 * (len(conn) + 200)
    q_code, q_weight, q_linear = opt.q_code, opt.q_weight, opt.q_linear
    if opt.bpvf is not None:
        if opt.bpvf <= 0:
            raise InputError("--bpvf must be > 0")
        # The linear path's weight precision sets a floor (~0.25 mm at 14 bits on a body):
        # worth 16 bits once the budget is generous.
        q_linear = 16 if opt.bpvf >= 1.5 else opt.q_linear
        k, hidden, q_code, rate_met = _plan_rate(x, opt.bpvf * v * n / 8, fixed / 8, q_weight, q_linear, pred)
        if not rate_met:
            warnings.warn(RateWarning(f"a {opt.bpvf:g} bpvf budget ({opt.bpvf * v * n / 8 / 1024:.1f} KiB for {n} frames x "
                                      f"{v} vertices) is below the smallest stream (connectivity and decoder alone); "
                                      "encoding the smallest plan instead: the stream will be larger than asked"),
                          stacklevel=2)
        if opt.hidden is not None:
            hidden = opt.hidden
    else:
        k = int(opt.code_size)
        hidden = opt.hidden or (64, 64)
        rate_met = True
    if not 1 <= k <= 1024:
        raise InputError(f"code size must be in [1, 1024], got {k}")
    t0 = time.perf_counter()
    model, log = train_autoencoder(x, k, hidden, opt.iterations, opt.batch, opt.lr, opt.seed, opt.device, opt.progress)
    times["train"] = time.perf_counter() - t0

    def build(codes: torch.Tensor, qc: int) -> tuple[bytes, dict[str, int]]:
        c = codes.cpu().numpy().astype(np.float64)
        lo = c.min(0)
        step = np.full(k, code_step(c, qc))
        qi = np.round((c - lo) / step).astype(np.int64)
        code_sec = np.concatenate([lo, step]).astype(np.float32).tobytes() + _pack_codes(qi, qc, pred)
        wparts = []
        for name, p in model.decoder_tensors():
            a = p.detach().cpu().numpy().astype(np.float64)
            if name.endswith("weight"):
                qb = q_linear if name.startswith("lin") else q_weight
                s = row_scales(a, qb)  # one scale per row (all but the last axis)
                qmax = 2 ** (qb - 1) - 1
                qi_w = np.clip(np.round(a / s[..., None]), -qmax, qmax).astype(np.int64)
                dt = np.int8 if qb <= 8 else np.int16
                wparts.append(s.astype(np.float32).tobytes() + qi_w.astype(dt).tobytes())
            else:
                wparts.append(a.astype(np.float32).tobytes())
        w_sec = lzma_pack(b"".join(wparts))
        norm = np.array([*offset, scale], np.float32).tobytes()
        secs = [(b"NORM", norm), (b"CONN", conn), (b"CODE", code_sec), (b"DECW", w_sec)]
        hdr = Header(n, v, len(anim.faces), float(anim.fps), k, hidden[0], hidden[1], qc, q_weight, q_linear, 0,
                     len(secs))
        return write_container(hdr, secs), {t.decode(): len(p) for t, p in secs}

    t0 = time.perf_counter()
    with torch.no_grad():
        dev = next(model.parameters()).device
        xt = torch.from_numpy(x).to(dev)
        raw_codes = torch.cat([model.encode(xt[s : s + 8192]) for s in range(0, v, 8192)])
    if opt.bpvf is not None and rate_met:
        # pick the code quantisation whose stream lands closest to the target
        target = opt.bpvf * v * n / 8
        # estimate each candidate's size from the code entropy (LZMA only for the final stream)
        c = raw_codes.cpu().numpy().astype(np.float64)
        base = len(build(raw_codes, q_code)[0])
        est_q = _entropy_bytes(np.round((c - c.min(0)) / code_step(c, q_code)).astype(np.int64), pred, 2**q_code)
        sizes = {}
        for qc in range(max(3, q_code - 3), min(MAX_Q_CODE, q_code + 3) + 1):
            e = _entropy_bytes(np.round((c - c.min(0)) / code_step(c, qc)).astype(np.int64), pred, 2**qc)
            sizes[qc] = base + (e - est_q)
        q_code = min(sizes, key=lambda qc: abs(sizes[qc] - target))
    codes = finetune_quantised(model, x, q_code, q_weight, opt.finetune_iterations, seed=opt.seed,
                               progress=opt.progress, q_linear=q_linear)
    stream, secs = build(codes, q_code)
    if opt.bpvf is not None and rate_met:
        target = opt.bpvf * v * n / 8
        for _ in range(4):  # final nudge within +-10 % without retraining
            ratio = len(stream) / target
            if abs(ratio - 1) <= 0.1:
                break
            nq = q_code - 1 if ratio > 1 else q_code + 1
            if not MIN_Q_NUDGE <= nq <= MAX_Q_CODE:
                break
            q_code = nq
            stream, secs = build(codes, q_code)
    times["quantise_finetune"] = time.perf_counter() - t0
    times["total"] = sum(times.values())
    report = EncodeReport(len(stream), 8 * len(stream) / (v * n), secs, k, hidden, q_code, q_weight, times,
                          log.losses[-1] if log.losses else 0.0, rate_met)
    return stream, report


# ------------------------------------------------------------------------- decoder

@dataclass
class Decoded:
    """What :func:`decode` returns: the animation, the header and the frame range."""

    animation: Animation
    header: Header
    frames: tuple[int, int]


def _parse_frames(frames: slice | tuple[int, int] | None, n: int) -> tuple[int, int]:
    if frames is None:
        return 0, n
    a, b = (frames.start, frames.stop) if isinstance(frames, slice) else frames
    a = 0 if a is None else int(a)
    b = n if b is None else int(b)
    if a < 0:
        a += n
    if b < 0:
        b += n
    if not 0 <= a < b <= n:
        raise InputError(f"frame range {a}:{b} outside the {n} frames of the stream")
    return a, b


def decode(data: bytes, frames: slice | tuple[int, int] | None = None, source: str | None = None) -> Decoded:
    """Decode a ``.p4d`` stream (all frames, or ``frames = (a, b)`` at the cost of one
    hidden-layer pass for every vertex plus the output layer for those frames only)."""
    hdr, secs = read_container(data, source)
    for tag in (b"NORM", b"CONN", b"CODE", b"DECW"):
        if tag not in secs:
            raise InputError(f"missing section {tag.decode()}", source)
    v, n, k, (h1, h2) = hdr.vertices, hdr.frames, hdr.code_size, (hdr.hidden1, hdr.hidden2)
    a, b = _parse_frames(frames, n)
    if len(secs[b"NORM"]) != 16:
        raise InputError("corrupt NORM section", source)
    norm = np.frombuffer(secs[b"NORM"], np.float32).astype(np.float64)
    offset, scale = norm[:3], norm[3]
    faces, order = _decode_connectivity(secs[b"CONN"], v, hdr.faces, source)
    code = secs[b"CODE"]
    if len(code) < 8 * k:
        raise InputError("corrupt CODE section (too short)", source)
    lo = np.frombuffer(code[: 4 * k], np.float32).astype(np.float64)
    step = np.frombuffer(code[4 * k : 8 * k], np.float32).astype(np.float64)
    qi = _unpack_codes(code[8 * k :], v, k, hdr.q_code, Predictor.in_stream_order(faces, order), source)
    if qi.min(initial=0) < 0 or qi.max(initial=0) >= 2**hdr.q_code + 1:
        raise InputError("corrupt CODE section (values out of range)", source)
    c = qi * step + lo  # (V, k) in Draco order
    # decoder weights
    shapes = [("dec1.weight", (3, k, h2)), ("dec1.bias", (3, h2)), ("dec2.weight", (3, h2, h1)),
              ("dec2.bias", (3, h1)), ("dec3.weight", (3, h1, n)), ("dec3.bias", (3, n)),
              ("lin.weight", (3, k, n)), ("lin.bias", (3, n))]
    def wsize(nm: str) -> int:
        return 1 if (hdr.q_linear if nm.startswith("lin") else hdr.q_weight) <= 8 else 2

    expected = sum((4 * int(np.prod(s[:-1])) + int(np.prod(s)) * wsize(nm)) if nm.endswith("weight")
                   else 4 * int(np.prod(s)) for nm, s in shapes)
    raw = lzma_unpack(secs[b"DECW"], expected, "DECW", source)
    w: dict[str, np.ndarray] = {}
    pos = 0
    for nm, s in shapes:
        cnt = int(np.prod(s))
        if nm.endswith("weight"):
            n_rows = int(np.prod(s[:-1]))
            sc = np.frombuffer(raw, np.float32, n_rows, pos)
            pos += 4 * n_rows
            ws = wsize(nm)
            arr = (np.frombuffer(raw, np.int8 if ws == 1 else np.int16, cnt, pos).reshape(n_rows, -1)
                   .astype(np.float32) * sc[:, None])
            pos += cnt * ws
        else:
            arr = np.frombuffer(raw, np.float32, cnt, pos).copy()
            pos += 4 * cnt
        w[nm] = arr.reshape(s)
    # Forward pass: one hidden-layer pass for every vertex, output layer for frames a:b.
    # The codes are put in input order first (the map is per vertex, so this is exact)
    # and the output layer and the linear path are one matmul per coordinate, written
    # frame-major, instead of per-path matmuls into a (V, frames) block followed by a
    # transpose and a reorder (300 x 25k, k = 128: full decode 1.13 s -> 0.55-0.7 s,
    # both timed while a training run shared the CPU).
    c32 = np.empty((v, k), np.float32)
    c32[order] = c.astype(np.float32)  # stream (Draco) order -> input order
    res = np.empty((b - a, v, 3), np.float32)
    for ch in range(3):
        hid = np.maximum(c32 @ w["dec1.weight"][ch] + w["dec1.bias"][ch], 0)
        hid = np.maximum(hid @ w["dec2.weight"][ch] + w["dec2.bias"][ch], 0)
        feats = np.concatenate([hid, c32], axis=1)  # (V, h1 + k)
        wout = np.concatenate([w["dec3.weight"][ch][:, a:b], w["lin.weight"][ch][:, a:b]], axis=0)  # (h1 + k, b - a)
        bout = (w["dec3.bias"][ch][a:b] + w["lin.bias"][ch][a:b]) * np.float32(scale) + np.float32(offset[ch])
        yt = (wout * np.float32(scale)).T @ feats.T  # (b - a, V)
        yt += bout[:, None]
        res[:, :, ch] = yt
    return Decoded(Animation(faces, res, hdr.fps), hdr, (a, b))
