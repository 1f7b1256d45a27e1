"""Decoding a ``.p4d`` stream (all frames or a range) with NumPy alone."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pano4d.codec.bitstream import unpack_codes
from pano4d.codec.connectivity import decode_connectivity
from pano4d.codec.container import Header, lzma_unpack, read_container
from pano4d.codec.layout import DecoderLayout, unpack_weights
from pano4d.codec.predict import Predictor
from pano4d.errors import InputError
from pano4d.io.animation import Animation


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
    norm = np.frombuffer(secs[b"NORM"], np.float32)
    if not (np.isfinite(norm).all() and norm[3] > 0):
        raise InputError("corrupt NORM section (offset or scale not finite, or scale not positive)", source)
    norm = norm.astype(np.float64)
    offset, scale = norm[:3], norm[3]
    faces, order = decode_connectivity(secs[b"CONN"], v, hdr.faces, source)
    code = secs[b"CODE"]
    if len(code) < 8 * k:
        raise InputError("corrupt CODE section (too short)", source)
    lo = np.frombuffer(code[: 4 * k], np.float32).astype(np.float64)
    step = np.frombuffer(code[4 * k : 8 * k], np.float32).astype(np.float64)
    if not (np.isfinite(lo).all() and np.isfinite(step).all() and (step >= 0).all()):
        raise InputError("corrupt CODE section (code ranges not finite)", source)
    qi = unpack_codes(code[8 * k :], v, k, hdr.q_code, Predictor.in_stream_order(faces, order), source)
    if qi.min(initial=0) < 0 or qi.max(initial=0) >= 2**hdr.q_code + 1:
        raise InputError("corrupt CODE section (values out of range)", source)
    c = qi * step + lo  # (V, k) in Draco order
    layout = DecoderLayout(k, (h1, h2), n, hdr.q_weight, hdr.q_linear)
    w = unpack_weights(lzma_unpack(secs[b"DECW"], layout.raw_bytes, "DECW", source), layout)
    for name, arr in w.items():
        if not np.isfinite(arr).all():
            raise InputError(f"corrupt DECW section ({name} not finite)", source)
    # Forward pass: one hidden-layer pass for every vertex, output layer for frames a:b.
    # The codes are put in input order first (the map is per vertex, so this is exact)
    # and the output layer and the linear path are one matmul per coordinate, written
    # frame-major, instead of per-path matmuls into a (V, frames) block followed by a
    # transpose and a reorder (about twice as fast: docs/design-notes.md, frame-major-decode).
    c32 = np.empty((v, k), np.float32)
    c32[order] = c.astype(np.float32)  # stream (Draco) order -> input order
    res = np.empty((b - a, v, 3), np.float32)
    with np.errstate(over="ignore", invalid="ignore"):  # a forged stream overflows: refused below
        _forward(res, c32, w, a, b, offset, scale)
    if not np.isfinite(res).all():
        raise InputError("corrupt stream (decoded positions overflow: weights or scale out of any real range)", source)
    return Decoded(Animation(faces, res, hdr.fps), hdr, (a, b))


def _forward(res: np.ndarray, c32: np.ndarray, w: dict, a: int, b: int, offset: np.ndarray, scale: float) -> None:
    """The decoder's forward pass into ``res (b - a, V, 3)``."""
    for ch in range(3):
        hid = np.maximum(c32 @ w["dec1.weight"][ch] + w["dec1.bias"][ch], 0)
        hid = np.maximum(hid @ w["dec2.weight"][ch] + w["dec2.bias"][ch], 0)
        feats = np.concatenate([hid, c32], axis=1)  # (V, h1 + k)
        wout = np.concatenate([w["dec3.weight"][ch][:, a:b], w["lin.weight"][ch][:, a:b]], axis=0)  # (h1 + k, b - a)
        bout = (w["dec3.bias"][ch][a:b] + w["lin.bias"][ch][a:b]) * np.float32(scale) + np.float32(offset[ch])
        yt = (wout * np.float32(scale)).T @ feats.T  # (b - a, V)
        yt += bout[:, None]
        res[:, :, ch] = yt
