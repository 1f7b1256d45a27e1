"""Decoding a ``.p4d`` stream (all frames or a range) with NumPy alone."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from pano4d.codec.bitstream import unpack_codes
from pano4d.codec.connectivity import decode_connectivity
from pano4d.codec.container import (
    COLOR_SPACE_BT709,
    COLR_HEAD,
    FLAG_UV_PREDICTED,
    LIMITS,
    MAX_Q_CODE,
    Header,
    StreamSegment,
    lzma_unpack,
    read_container,
    segments_of,
)
from pano4d.codec.layout import DecoderLayout, unpack_weights
from pano4d.codec.predict import Predictor
from pano4d.codec.texture import DecodedTexture, read_texture
from pano4d.errors import InputError
from pano4d.io.animation import Animation
from pano4d.ops.color import ycbcr_to_rgb


@dataclass
class Decoded:
    """What :func:`decode` returns: the animation, the header and the frame range (sequence
    indices), the per-vertex colour when the stream has one (:attr:`colors`), and the index
    of the segment these frames belong to (its mesh)."""

    animation: Animation
    header: Header
    frames: tuple[int, int]
    _colors: np.ndarray | None = field(default=None, repr=False)
    segment: int = 0
    #: the stream's texture (UV layout and atlas video, :mod:`pano4d.codec.texture`), or ``None``
    texture: DecodedTexture | None = None
    #: frames ``(a, b)`` of the texture whose per-vertex colour :attr:`colors` gives on first use
    _texture_frames: tuple[int, int] | None = field(default=None, repr=False)

    @property
    def colors(self) -> np.ndarray | None:
        """``(b - a, V, 3) float32`` sRGB in [0, 1], or ``None`` without colour. A textured
        stream's is each vertex's mean of the atlas at its corners, made on first use (it
        decodes the atlas video, which a client of the texture itself does not need)."""
        if self._colors is None and self.texture is not None and self._texture_frames is not None:
            self._colors = _texture_vertex_colors(self.texture, self.animation.faces, self.header.vertices,
                                                  *self._texture_frames)
        return self._colors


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


def decode(data: bytes, frames: slice | tuple[int, int] | None = None, source: str | None = None,
           color: bool = True) -> Decoded:
    """Decode a ``.p4d`` stream (all frames, or ``frames = (a, b)`` at the cost of one
    hidden-layer pass for every vertex plus the output layer for those frames only); its
    colour too when it has one and ``color`` is true.

    A stream of several segments (each its own mesh) decodes here when the frames asked for
    lie in one segment; :func:`decode_segments` decodes any range of it."""
    segs = segments_of(data, source)
    if len(segs) > 1:
        a, b = _parse_frames(frames, segs[-1].start + segs[-1].frames)
        inside = [k for k, s in enumerate(segs) if s.start <= a and b <= s.start + s.frames]
        if not inside:
            starts = ", ".join(str(s.start) for s in segs)
            raise InputError(f"frames {a}:{b} span several of the stream's {len(segs)} segments (different meshes, "
                             f"starting at frames {starts}): decode them with decode_segments, or ask for frames "
                             "within one segment", source)
        return _decode_segment(segs[inside[0]], inside[0], (a, b), source, color)
    return _decode_one(data, frames, source, color)


def decode_segments(data: bytes, frames: slice | tuple[int, int] | None = None, source: str | None = None,
                    color: bool = True) -> list[Decoded]:
    """Decode a stream segment by segment: one :class:`Decoded` per segment that holds frames
    of the range (all frames by default), in frame order, ``frames`` in sequence indices.
    A stream without segments gives one."""
    segs = segments_of(data, source)
    a, b = _parse_frames(frames, segs[-1].start + segs[-1].frames)
    out = []
    for k, s in enumerate(segs):
        lo, hi = max(a, s.start), min(b, s.start + s.frames)
        if lo < hi:
            out.append(_decode_segment(s, k, (lo, hi), source, color))
    return out


def save_decoded(path, decs: list[Decoded], fps: float) -> None:
    """Write decoded segments to one ``.npz`` (atomically), the layout of ``pano4d run``'s
    ``decoded.npz``: ``faces (F, 3) int64``, ``vertices (N, V, 3) float32`` (metres), ``fps``,
    and ``colors (N, V, 3) uint8`` when the stream has colour; with several segments each
    segment's keys prefixed ``s{k}.`` and ``segment_starts (S,) int64`` (frame indices from
    the first decoded frame)."""
    from pano4d._atomic import save_npz

    arrays: dict[str, np.ndarray] = {"fps": np.float64(fps)}
    for k, d in enumerate(decs):
        pre = "" if len(decs) == 1 else f"s{k}."
        arrays[pre + "faces"] = d.animation.faces.astype(np.int64)
        arrays[pre + "vertices"] = d.animation.vertices.astype(np.float32)
        if d.colors is not None:
            arrays[pre + "colors"] = np.rint(d.colors * 255).astype(np.uint8)
    if len(decs) > 1:
        arrays["segment_starts"] = np.array([d.frames[0] - decs[0].frames[0] for d in decs], np.int64)
    save_npz(path, **arrays)


def _decode_segment(seg: StreamSegment, k: int, frames: tuple[int, int], source: str | None, color: bool) -> Decoded:
    try:
        d = _decode_one(seg.data, (frames[0] - seg.start, frames[1] - seg.start), source, color)
    except InputError as exc:
        raise InputError(f"segment {k}: {exc.message}", source) from None
    d.frames, d.segment = frames, k
    return d


def _decode_one(data: bytes, frames: slice | tuple[int, int] | None, source: str | None, color: bool) -> Decoded:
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
    faces, order = decode_connectivity(secs[b"CONN"], v, hdr.faces, source)
    pred = Predictor.in_stream_order(faces, order)
    res = _trajectories(secs[b"CODE"], secs[b"DECW"], "CODE", "DECW", v, n, k, (h1, h2), hdr.q_code, hdr.q_weight,
                        hdr.q_linear, pred, order, norm[:3], norm[3], a, b, source)
    if not np.isfinite(res).all():
        raise InputError("corrupt stream (decoded positions overflow: weights or scale out of any real range)", source)
    colors = _colors(secs[b"COLR"], v, n, pred, order, a, b, source) if color and b"COLR" in secs else None
    tex = (read_texture(secs[b"TXTR"], faces, n, source, predicted=bool(hdr.flags & FLAG_UV_PREDICTED))
           if color and b"TXTR" in secs else None)
    lazy = (a, b) if tex is not None and colors is None else None
    return Decoded(Animation(faces, res, hdr.fps), hdr, (a, b), colors, texture=tex, _texture_frames=lazy)


def _texture_vertex_colors(tex: DecodedTexture, faces: np.ndarray, v: int, a: int, b: int) -> np.ndarray:
    """``(b - a, V, 3) float32`` per-vertex colour of frames ``a:b`` of a textured stream (each
    vertex the mean of the atlas at its corners, :func:`pano4d.ops.color.vertex_colors`): what
    per-vertex clients (PLY, the glb's ``COLOR_0``) get. The video decodes up to frame ``b``."""
    from pano4d.io.mesh import Mesh
    from pano4d.ops.color import vertex_colors

    where = np.zeros((v, 3), np.float32)  # positions play no part in the lookup
    out = np.empty((b - a, v, 3), np.float32)
    for n, img in enumerate(tex.frames()):
        if n >= b:
            break
        if n >= a:
            out[n - a] = vertex_colors(Mesh(where, faces, uv=tex.uv, texture=img))
    return out


def color_info(data: bytes, source: str | None = None) -> dict | None:
    """The colour section's parameters (code size, widths, quantisation, bytes), or ``None``
    (a stream of several segments: the first segment's)."""
    _, secs = read_container(segments_of(data, source)[0].data, source)
    if b"COLR" not in secs:
        return None
    blob = secs[b"COLR"]
    if len(blob) < COLR_HEAD.size:
        raise InputError("corrupt COLR section (too short)", source)
    k, h1, h2, qc, qw, ql, space, *_, clen = COLR_HEAD.unpack_from(blob)
    return {"code_size": k, "hidden": [h1, h2], "q_code": qc, "q_weight": qw, "q_linear": ql, "space": space,
            "bytes": len(blob), "code_bytes": clen, "weight_bytes": len(blob) - COLR_HEAD.size - clen}


def _colors(blob: bytes, v: int, n: int, pred: Predictor, order: np.ndarray, a: int, b: int, source: str | None
            ) -> np.ndarray:
    """The COLR section decoded: ``(b - a, V, 3)`` sRGB in [0, 1]."""
    if len(blob) < COLR_HEAD.size:
        raise InputError("corrupt COLR section (too short)", source)
    k, h1, h2, qc, qw, ql, space, o0, o1, o2, scale, clen = COLR_HEAD.unpack_from(blob)
    if space != COLOR_SPACE_BT709:
        raise InputError(f"corrupt COLR section (unknown colour space {space})", source)
    for name, val, lo, hi in (("code_size", k, 1, LIMITS["code_size"]), ("hidden1", h1, 1, LIMITS["hidden1"]),
                              ("hidden2", h2, 1, LIMITS["hidden2"]), ("q_code", qc, 1, MAX_Q_CODE),
                              ("q_weight", qw, 2, 16), ("q_linear", ql, 2, 16)):
        if not lo <= val <= hi:
            raise InputError(f"corrupt COLR section ({name} = {val} outside [{lo}, {hi}])", source)
    off = np.array([o0, o1, o2], np.float64)
    if not (np.isfinite(off).all() and np.isfinite(scale) and scale > 0):
        raise InputError("corrupt COLR section (offset or scale not finite, or scale not positive)", source)
    if clen > len(blob) - COLR_HEAD.size:
        raise InputError(f"corrupt COLR section (codes claim {clen} bytes, "
                         f"{len(blob) - COLR_HEAD.size} left)", source)
    code = blob[COLR_HEAD.size : COLR_HEAD.size + clen]
    wsec = blob[COLR_HEAD.size + clen :]
    ycc = _trajectories(code, wsec, "COLR codes", "COLR weights", v, n, k, (h1, h2), qc, qw, ql, pred, order, off,
                        float(scale), a, b, source)
    if not np.isfinite(ycc).all():
        raise InputError("corrupt COLR section (decoded colours overflow)", source)
    return np.clip(ycbcr_to_rgb(ycc), 0.0, 1.0).astype(np.float32)


def _trajectories(code: bytes, wsec: bytes, code_what: str, w_what: str, v: int, n: int, k: int, hidden: tuple[int, int],
                  q_code: int, q_weight: int, q_linear: int, pred: Predictor, order: np.ndarray, offset: np.ndarray,
                  scale: float, a: int, b: int, source: str | None) -> np.ndarray:
    """Codes and decoder weights -> ``(b - a, V, 3) float32`` trajectories (input order)."""
    if len(code) < 8 * k:
        raise InputError(f"corrupt {code_what} section (too short)", source)
    lo = np.frombuffer(code[: 4 * k], np.float32).astype(np.float64)
    step = np.frombuffer(code[4 * k : 8 * k], np.float32).astype(np.float64)
    if not (np.isfinite(lo).all() and np.isfinite(step).all() and (step >= 0).all()):
        raise InputError(f"corrupt {code_what} section (code ranges not finite)", source)
    qi = unpack_codes(code[8 * k :], v, k, q_code, pred, source, code_what)
    if qi.min(initial=0) < 0 or qi.max(initial=0) >= 2**q_code + 1:
        raise InputError(f"corrupt {code_what} section (values out of range)", source)
    c = qi * step + lo  # (V, k) in Draco order
    layout = DecoderLayout(k, hidden, n, q_weight, q_linear)
    w = unpack_weights(lzma_unpack(wsec, layout.raw_bytes, w_what, source), layout)
    for name, arr in w.items():
        if not np.isfinite(arr).all():
            raise InputError(f"corrupt {w_what} section ({name} not finite)", source)
    # Forward pass: one hidden-layer pass for every vertex, output layer for frames a:b.
    # The codes are put in input order first (the map is per vertex, so this is exact)
    # and the output layer and the linear path are one matmul per coordinate, written
    # frame-major, instead of per-path matmuls into a (V, frames) block followed by a
    # transpose and a reorder (about twice as fast: docs/design-notes.md, frame-major-decode).
    c32 = np.empty((v, k), np.float32)
    c32[order] = c.astype(np.float32)  # stream (Draco) order -> input order
    res = np.empty((b - a, v, 3), np.float32)
    with np.errstate(over="ignore", invalid="ignore"):  # a forged stream overflows: refused by the caller
        _forward(res, c32, w, a, b, offset, scale)
    return res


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
