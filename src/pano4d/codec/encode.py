"""Encoding an animation into a ``.p4d`` bitstream.

Stream contents (``docs/format.md``): normalisation (4 floats), connectivity (Draco's
Edgebreaker, carrying the input vertex order, :mod:`pano4d.codec.connectivity`), the
quantised per-vertex codes (per-entry minimum and a common step; parallelogram
prediction along Draco's vertex order, :mod:`pano4d.codec.bitstream`), and the quantised
decoder weights (:mod:`pano4d.codec.layout`, LZMA). The rate is ``8 * len(stream) / (V * N)``
and counts every byte the decoder reads.
"""

from __future__ import annotations

import dataclasses
import time
import warnings
from dataclasses import dataclass, field

import numpy as np

from pano4d.codec.bitstream import pack_codes
from pano4d.codec.connectivity import encode_connectivity
from pano4d.codec.container import COLOR_SPACE_BT709, COLR_HEAD, MAX_Q_CODE, Header, lzma_pack, write_container
from pano4d.codec.layout import DecoderLayout, pack_weights
from pano4d.codec.predict import Predictor
from pano4d.codec.rate import entropy_bytes, land_under, modulus_bits, rate_plans
from pano4d.errors import InputError
from pano4d.io.animation import Animation, validate_animation
from pano4d.ops.color import rgb_to_ycbcr

#: The colour's default branch weights (Y', Cb, Cr) of the squared error in training and
#: fine-tuning: luma above chroma, as video coders spend fewer bits on chroma (the eye resolves
#: luma finer; MPEG's weighted PSNR is 6:1:1). Measured on held-out 48-frame motions at 0.8
#: colour bpvf against equal weights (same runs, docs/benchmarks/color.md): Y +0.2-0.3 dB,
#: U/V -0.1-0.5 dB, YUV 6:1:1 +0.1 dB; 2 gains nothing, 8 no more than 4.
LUMA_WEIGHT: tuple[float, float, float] = (4.0, 1.0, 1.0)

#: Training iterations when :attr:`EncodeOptions.iterations` is ``None``: the geometry's
#: (:func:`encode`) and the colour's (:func:`add_colors`). The colour's autoencoder gains from
#: twice the steps: on the held-out kick, dance and boxing at 0.8 colour bpvf, 3,000 against
#: 1,500 iterations gave Y +0.14, +0.07 and +0.10 dB for 7-11 s more coding per 48-frame
#: sequence; 6,000 +0.12-0.23 dB for 2-3.5x the colour's coding time; a larger batch or
#: learning rate gained less (``docs/color.md``, "Training the colour longer").
GEOMETRY_ITERATIONS = 1500
COLOR_ITERATIONS = 3000


@dataclass
class EncodeOptions:
    """Encoder settings.

    Attributes
    ----------
    code_size
        Code entries per vertex ``k`` (ignored when ``bpvf`` is set).
    bpvf
        Target rate; picks ``k``, widths and the codes' precision so that the stream lands
        at most the target and within 1 % under it (where any plan fits the budget).
    hidden
        Decoder widths ``(h1, h2)``; chosen from the rate when ``None``.
    q_code, q_weight, q_linear
        Quantisation bits of codes, of the nonlinear decoder weights and of the linear
        (PCA-initialised) decoder path (``q_code`` is searched under rate control).
    iterations, finetune_iterations, batch, lr
        Training schedule (the paper: batch 200, ~6,000 iterations); ``iterations=None``:
        :data:`GEOMETRY_ITERATIONS` for the geometry, :data:`COLOR_ITERATIONS` for the colour.
    seed, device
        Determinism and ``"auto"`` / ``"cpu"`` / ``"cuda"``.
    min_code_size
        Rate control's smallest ``k`` (colour: 3, one per channel; below that a colour
        cannot be told from its neighbours' in another hue).
    channel_weight
        Weights of the three branches' squared errors in training; ``None``: equal for the
        geometry, :data:`LUMA_WEIGHT` for the colour (``(1, 1, 1)`` asks for equal there).
        The decoder does not need them.
    """

    code_size: int = 16
    bpvf: float | None = None
    hidden: tuple[int, int] | None = None
    q_code: int = 10
    q_weight: int = 8
    q_linear: int = 14
    iterations: int | None = None
    finetune_iterations: int = 300
    batch: int = 512
    lr: float = 2e-3
    seed: int = 0
    device: str = "auto"
    progress: bool = False
    min_code_size: int = 2
    channel_weight: tuple[float, float, float] | None = None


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
    #: the colour's own report (its ``n_bytes`` is the COLR section), when colour was coded
    color: EncodeReport | None = None
    #: the texture's (:class:`~pano4d.codec.texture.TextureReport`: the TXTR section), when one was coded
    texture: object | None = None
    #: the codes' precision in bits, ``2^code_bits - 1`` steps over the widest entry (rate control
    #: makes it fractional; ``q_code`` is the whole bits the stream's header carries)
    code_bits: float = 0.0
    #: rate control's plans as trained (``code_size``, ``hidden``, ``bytes``, ``mse``: the stored
    #: stream's weighted squared error in normalised units); the stream is the least ``mse``'s
    plans: list[dict] = field(default_factory=list)


class RateWarning(UserWarning):
    """The rate budget cannot be met: the stream is larger than asked."""


def encode(anim: Animation, options: EncodeOptions | None = None, colors: np.ndarray | None = None,
           color_options: EncodeOptions | None = None) -> tuple[bytes, EncodeReport]:
    """Compress an animation, and its per-vertex colour when given.

    Parameters
    ----------
    anim
        ``faces (F, 3)``, ``vertices (N, V, 3)`` metres.
    options
        :class:`EncodeOptions`; ``bpvf`` turns on rate control.
    colors
        ``(N, V, 3)`` per-vertex colour, sRGB in [0, 1] (:mod:`pano4d.track.color`): coded
        by :func:`add_colors` after the geometry.
    color_options
        The colour's settings (:func:`add_colors`).

    Returns
    -------
    stream : bytes
        The ``.p4d`` file.
    report : EncodeReport
        ``sections`` holds every section's bytes (``COLR`` the colour's); ``color`` the
        colour's own report.
    """
    given = options or EncodeOptions()
    opt = dataclasses.replace(given, iterations=given.iterations or GEOMETRY_ITERATIONS)
    anim = validate_animation(anim.faces, anim.vertices) if not isinstance(anim, Animation) else anim
    v, n = anim.n_vertices, anim.n_frames
    times: dict[str, float] = {}
    t0 = time.perf_counter()
    conn, order = encode_connectivity(anim)
    times["connectivity"] = time.perf_counter() - t0
    pred = Predictor.in_stream_order(anim.faces, order)
    x, offset, scale = _normalise_values(anim.vertices)
    x = x[order]  # work in Draco's vertex order
    fixed = 8 * (len(conn) + 200)

    def geometry_stream(code_sec: bytes, w_sec: bytes, k: int, hidden: tuple[int, int], qc: int, qw: int, ql: int
                        ) -> tuple[bytes, dict[str, int]]:
        norm = np.array([*offset, scale], np.float32).tobytes()
        secs = [(b"NORM", norm), (b"CONN", conn), (b"CODE", code_sec), (b"DECW", w_sec)]
        hdr = Header(n, v, len(anim.faces), float(anim.fps), k, hidden[0], hidden[1], qc, qw, ql, 0, len(secs))
        return write_container(hdr, secs), {t.decode(): len(p) for t, p in secs}

    stream, report = _fit(x, pred, n, v, opt, fixed / 8, geometry_stream)
    report.seconds = {**times, **report.seconds}
    report.seconds["total"] = sum(x for k_, x in report.seconds.items() if k_ != "total")
    if colors is not None:
        copt = color_options or dataclasses.replace(given, bpvf=1.0 if opt.bpvf is not None else None)
        stream, report.color = add_colors(stream, colors, copt, _pred=(pred, order))
        report.n_bytes = len(stream)
        report.bpvf = 8 * len(stream) / (v * n)
        report.sections["COLR"] = report.color.n_bytes
    return stream, report


def add_colors(stream: bytes, colors: np.ndarray, options: EncodeOptions | None = None, _pred=None
               ) -> tuple[bytes, EncodeReport]:
    """A stream with per-vertex colour added (or replaced): a ``COLR`` section (format version 3).

    The colour is coded as BT.709 Y'CbCr trajectories through their own trajectory
    autoencoder (three branches: Y', Cb, Cr), with their own code size, widths, quantisation
    and rate control, sharing the stream's connectivity and code predictor. The geometry
    sections are kept byte for byte.

    Parameters
    ----------
    stream
        A ``.p4d`` file (version 2 or 3).
    colors
        ``(N, V, 3)`` sRGB in [0, 1], one colour per vertex of the stream and frame; best
        sampled where the *decoded* vertices lie (:func:`pano4d.track.color.transfer_colors`
        with ``at=``), so the colour a player shows sits where the player puts it.
    options
        The colour's settings; ``bpvf`` is the colour's own rate (bits per vertex per frame
        spent on colour); rate control never gives it fewer than 3 code entries;
        ``iterations=None``: :data:`COLOR_ITERATIONS`.

    Returns
    -------
    stream : bytes
    report : EncodeReport
        The colour's: ``n_bytes`` is the ``COLR`` section's length.
    """
    from pano4d.codec.connectivity import decode_connectivity
    from pano4d.codec.container import read_container

    opt = dataclasses.replace(options or EncodeOptions(bpvf=1.0))
    opt.iterations = opt.iterations or COLOR_ITERATIONS
    opt.min_code_size = max(3, opt.min_code_size)
    if opt.channel_weight is None:
        opt.channel_weight = LUMA_WEIGHT
    hdr, secs = read_container(stream)
    v, n = hdr.vertices, hdr.frames
    c = np.asarray(colors, np.float64)
    if c.shape != (n, v, 3):
        raise InputError(f"colours of shape {c.shape} for a stream of {n} frames x {v} vertices")
    if not np.isfinite(c).all():
        raise InputError("colours are not finite")
    if _pred is None:
        faces, order = decode_connectivity(secs[b"CONN"], v, hdr.faces, None)
        pred = Predictor.in_stream_order(faces, order)
    else:
        pred, order = _pred
    x, offset, scale = _normalise_values(rgb_to_ycbcr(np.clip(c, 0.0, 1.0)))

    def color_stream(code_sec: bytes, w_sec: bytes, k: int, hidden: tuple[int, int], qc: int, qw: int, ql: int
                     ) -> tuple[bytes, dict[str, int]]:
        head = COLR_HEAD.pack(k, hidden[0], hidden[1], qc, qw, ql, COLOR_SPACE_BT709,
                              *offset.astype(np.float32), np.float32(scale), len(code_sec))
        payload = head + code_sec + w_sec
        return payload, {"COLR": len(payload)}

    payload, rep = _fit(x[order], pred, n, v, opt, 0.0, color_stream)
    rest = [(t, p) for t, p in secs.items() if t != b"COLR"] + [(b"COLR", payload)]
    out = write_container(dataclasses.replace(hdr, n_sections=len(rest)), rest)
    return out, rep


def _normalise_values(x: np.ndarray) -> tuple[np.ndarray, np.ndarray, float]:
    """``(N, V, 3)`` values -> ``(V, 3, N)`` float32 with per-channel offset, common scale."""
    t = np.asarray(x, np.float64).transpose(1, 2, 0)
    offset = t.mean(axis=(0, 2))
    scale = float((t - offset[None, :, None]).std()) or 1.0
    return ((t - offset[None, :, None]) / scale).astype(np.float32), offset, scale


def _fit(x: np.ndarray, pred: Predictor, n: int, v: int, opt: EncodeOptions, fixed_bytes: float, make
         ) -> tuple[bytes, EncodeReport]:
    """Train, quantise and rate-control one set of trajectories.

    ``x (V, 3, N)`` normalised, in stream order; ``make(code_sec, w_sec, k, hidden, q_code,
    q_weight, q_linear) -> (bytes, sections)`` builds what is written and counted. Under rate
    control each of :func:`~pano4d.codec.rate.rate_plans`' plans (one or two code sizes) is
    trained and landed on the budget, and the one whose stored stream is nearer ``x``
    (weighted as the training weighs it) is kept; the report's ``plans`` lists them all.
    """
    if opt.bpvf is None:
        k = int(opt.code_size)
        if not 1 <= k <= 1024:
            raise InputError(f"code size must be in [1, 1024], got {k}")
        stream, report, _ = _fit_plan(x, pred, n, v, opt, make, k, opt.hidden or (64, 64), opt.q_code, opt.q_linear,
                                      None)
        return stream, report
    if opt.bpvf <= 0:
        raise InputError("--bpvf must be > 0")
    # The linear path's weight precision sets a floor (~0.25 mm at 14 bits on a body):
    # worth 16 bits once the budget is generous.
    q_linear = 16 if opt.bpvf >= 1.5 else opt.q_linear
    target = opt.bpvf * v * n / 8
    plans, rate_met = rate_plans(x, target, fixed_bytes, opt.q_weight, q_linear, pred, opt.min_code_size)
    if not rate_met:
        warnings.warn(RateWarning(f"a {opt.bpvf:g} bpvf budget ({target / 1024:.1f} KiB for {n} frames x "
                                  f"{v} vertices) is below the smallest stream (connectivity and decoder alone); "
                                  "spending it on the motion, the connectivity on top: the stream will be larger "
                                  "than asked"),
                      stacklevel=3)
    if opt.hidden is not None:
        plans = list(dict.fromkeys((k, tuple(opt.hidden), q) for k, _, q in plans))
    best: tuple[bytes, EncodeReport, float] | None = None
    tried: list[dict] = []
    seconds: dict[str, float] = {}
    for k, hidden, q_code in plans:
        got = _fit_plan(x, pred, n, v, opt, make, k, hidden, q_code, q_linear, target if rate_met else None)
        tried.append({"code_size": k, "hidden": list(hidden), "bytes": len(got[0]), "mse": got[2]})
        for key, sec in got[1].seconds.items():
            seconds[key] = seconds.get(key, 0.0) + sec
        if best is None or got[2] < best[2]:
            best = got
    assert best is not None
    stream, report, _ = best
    report.rate_met, report.seconds, report.plans = rate_met, seconds, tried
    return stream, report


def _fit_plan(x: np.ndarray, pred: Predictor, n: int, v: int, opt: EncodeOptions, make, k: int,
              hidden: tuple[int, int], q_code: int, q_linear: int, target: float | None
              ) -> tuple[bytes, EncodeReport, float]:
    """:func:`_fit` for one plan: train ``k`` entries and widths ``hidden``, fine-tune at the
    codes' precision (``q_code`` bits, or under a ``target`` byte budget the precision whose
    stream the code entropy puts closest under it) and pack; with a ``target`` the stream is
    landed on it (:func:`~pano4d.codec.rate.land_under`). Returns the stream, its report and
    its weighted mean squared error against ``x`` as stored."""
    import torch

    from pano4d.codec.autoencoder import code_step, finetune_quantised, quantised_error, train_autoencoder

    times: dict[str, float] = {}
    q_weight = opt.q_weight
    layout = DecoderLayout(k, tuple(hidden), n, q_weight, q_linear)
    t0 = time.perf_counter()
    model, log = train_autoencoder(x, k, hidden, opt.iterations, opt.batch, opt.lr, opt.seed, opt.device, opt.progress,
                                   channel_weight=opt.channel_weight)
    times["train"] = time.perf_counter() - t0

    w_cache: list[bytes] = []  # the decoder weights do not change with the codes' precision

    def build(codes: torch.Tensor, bits: float) -> tuple[bytes, dict[str, int]]:
        c = codes.cpu().numpy().astype(np.float64)
        lo = c.min(0)
        step = np.full(k, code_step(c, bits))
        qi = np.round((c - lo) / step).astype(np.int64)
        qc = modulus_bits(bits)
        code_sec = np.concatenate([lo, step]).astype(np.float32).tobytes() + pack_codes(qi, qc, pred)
        if not w_cache:
            w_cache.append(lzma_pack(pack_weights({nm: p.detach().cpu().numpy() for nm, p in model.decoder_tensors()},
                                                  layout)))
        return make(code_sec, w_cache[0], k, tuple(hidden), qc, q_weight, q_linear)

    t0 = time.perf_counter()
    with torch.no_grad():
        dev = next(model.parameters()).device
        xt = torch.from_numpy(x).to(dev)
        raw_codes = torch.cat([model.encode(xt[s : s + 8192]) for s in range(0, v, 8192)])
    bits = float(q_code)
    if target is not None:
        # the code precision whose stream the code entropy puts closest under the target, on a
        # quarter-bit grid (the stored step need not be a power of two: the stream carries it)
        c = raw_codes.cpu().numpy().astype(np.float64)
        base = len(build(raw_codes, q_code)[0])
        w_cache.clear()  # the fine-tuning below changes the weights
        est_q = entropy_bytes(np.round((c - c.min(0)) / code_step(c, q_code)).astype(np.int64), pred, 2**q_code)
        sizes = {}
        for b in np.arange(max(3, q_code - 3), min(MAX_Q_CODE, q_code + 3) + 1e-9, 0.25):
            e = entropy_bytes(np.round((c - c.min(0)) / code_step(c, b)).astype(np.int64), pred,
                              2 ** modulus_bits(b))
            sizes[float(b)] = base + (e - est_q)
        under = [b for b, sz in sizes.items() if sz <= target]
        bits = max(under) if under else min(sizes)
    codes = finetune_quantised(model, x, bits, layout, opt.finetune_iterations, seed=opt.seed,
                               progress=opt.progress, channel_weight=opt.channel_weight)
    stream, secs = build(codes, bits)
    if target is not None:
        stream, secs, bits = land_under(target, bits, lambda b: build(codes, b), (stream, secs))
    err = quantised_error(model, codes, bits, layout, x, opt.channel_weight)
    times["quantise_finetune"] = time.perf_counter() - t0
    times["total"] = sum(times.values())
    report = EncodeReport(len(stream), 8 * len(stream) / (v * n), secs, k, tuple(hidden), modulus_bits(bits), q_weight,
                          times, log.losses[-1] if log.losses else 0.0, True, code_bits=bits)
    return stream, report, err
