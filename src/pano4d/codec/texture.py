"""The texture of a stream: the reference atlas's UV layout and its frames as video (``TXTR``).

A ``TXTR`` section (``docs/format.md``) holds the segment's one UV layout (per corner of the
*decoded* faces) and a video of the atlas frames
(:mod:`pano4d.codec.video`). The header's flag :data:`FLAG_TEXTURE` marks it, so a reader
that predates textures refuses the file ("newer pano4d?") instead of showing it grey.

UV layout coding: the corners' UVs, on a quarter texel (:func:`pano4d.ops.atlas.uv_bits`).
Most vertices have one UV, a seam vertex one per chart it lies in. Per corner (in face order)
which of its vertex's UVs it takes (u8: their order of first appearance, so a rank one above
the vertex's highest so far brings a new UV), then the new UVs in corner order, each as its
residual from a prediction (header flag :data:`~pano4d.codec.container.FLAG_UV_PREDICTED`),
in byte planes, all LZMA-packed. The prediction uses only the UVs decoded before it, chosen by
the ranks alone (:func:`uv_predictors`): where the new UV's two face neighbours are known and
another face on their edge has its third corner known, the parallelogram ``a + b - c`` (a
chart is a near-isometric flattening: its triangles tile like the mesh's); with the two known
only, their midpoint; with one, that one; else the previous new UV. Residuals are zigzag
coded modulo 2^16. Measured on a wave atlas (37.1k faces, 26.8k UVs): 54,003 bytes against
70,528 for differences from the previous new UV (files without the flag, still read); on an
earlier one (31.6k faces, 22k UVs) the differences took 57 KiB and the UVs grouped by vertex
81 KiB.
"""

from __future__ import annotations

import dataclasses
import struct
from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np

from pano4d.codec.container import (
    FLAG_TEXTURE,
    FLAG_UV_PREDICTED,
    lzma_pack,
    lzma_unpack,
    read_container,
    write_container,
)
from pano4d.codec.video import CODECS, DEFAULT_CODEC, MAX_SIDE, VideoReport, check_video, decode_video, encode_video
from pano4d.errors import InputError
from pano4d.ops.atlas import dequantize_uv, quantize_uv, uv_bits

#: TXTR head: codec id (u8), atlas side (u16), UV bits (u8), UV layout bytes (u32).
TXTR_HEAD = struct.Struct("<BHBI")
CODEC_IDS = {"libx264": 1, "libx265": 2, "libsvtav1": 3, "libvpx-vp9": 4}
CODEC_NAMES = {1: "H.264", 2: "HEVC", 3: "AV1", 4: "VP9"}


@dataclass
class TextureReport:
    """The texture's bytes: ``n_bytes`` the whole ``TXTR`` section, ``uv_bytes`` its UV layout,
    ``video`` the encoder's report."""

    n_bytes: int
    uv_bytes: int
    video: VideoReport
    seconds: float = 0.0


def uv_predictors(corner_uv: np.ndarray, n_uv: int) -> np.ndarray:
    """``(n_uv, 3) int64``: per new UV ``j`` the UVs its prediction takes (``-1``: none), from
    the corners' UV indices alone (``corner_uv (F, 3)``, numbered in order of first appearance),
    so the decoder knows them before any UV value. ``j`` first appears at corner ``k`` of face
    ``f``; ``a, b`` are that face's other two corners' UVs (``f``'s corners ``k + 1, k + 2``).
    Both below ``j``: ``(a, b, c)``, ``c`` the third corner of the first other face (in face
    order) holding ``a`` and ``b`` whose third UV is below ``j``, or ``-1``; only ``a`` (or
    ``b``) below ``j``: ``(a, -1, -1)``; neither: ``(-1, -1, -1)``."""
    cu = np.asarray(corner_uv, np.int64).reshape(-1, 3)
    flat = cu.ravel()
    first = np.full(n_uv, -1, np.int64)
    order = np.arange(len(flat) - 1, -1, -1)
    first[flat[order]] = order  # the last write is the earliest corner
    if (first < 0).any():
        raise ValueError("a UV index no corner takes")
    edges: dict[tuple[int, int], list[tuple[int, int]]] = {}
    for g, (x, y, z) in enumerate(cu.tolist()):
        for p, q, t in ((x, y, z), (y, z, x), (z, x, y)):
            edges.setdefault((p, q) if p < q else (q, p), []).append((g, t))
    out = np.full((n_uv, 3), -1, np.int64)
    for j, i in enumerate(first.tolist()):
        f, k = divmod(i, 3)
        a, b = int(cu[f, (k + 1) % 3]), int(cu[f, (k + 2) % 3])
        if a < j and b < j:
            c = next((t for g, t in edges[(a, b) if a < b else (b, a)] if g != f and t < j), -1)
            out[j] = (a, b, c)
        elif a < j or b < j:
            out[j, 0] = a if a < j else b
    return out


def _predict(uv: np.ndarray, pred: np.ndarray) -> np.ndarray:
    """Every new UV's prediction from the others (``uv (n_uv, 2) int64``, ``pred`` from
    :func:`uv_predictors`): ``(n_uv, 2) int64``, not wrapped (the encoder's; the decoder makes
    them one at a time in :func:`unpack_uv`)."""
    a, b, c = pred.T
    prev = np.concatenate([np.zeros((1, 2), np.int64), uv])[: len(uv)]  # the previous new UV, (0, 0) first
    one = np.where((a >= 0)[:, None], uv[np.maximum(a, 0)], prev)
    mid = (uv[np.maximum(a, 0)] + uv[np.maximum(b, 0)]) >> 1
    para = uv[np.maximum(a, 0)] + uv[np.maximum(b, 0)] - uv[np.maximum(c, 0)]
    return np.where((c >= 0)[:, None], para, np.where((b >= 0)[:, None], mid, one))


def _zigzag(r: np.ndarray) -> np.ndarray:
    s = (r & 0xFFFF) - ((r & 0x8000) << 1)  # the residual modulo 2^16, as a signed 16-bit value
    return ((s << 1) ^ (s >> 15)) & 0xFFFF


def _unzigzag(z: np.ndarray) -> np.ndarray:
    return (z >> 1) ^ -(z & 1)


def _corner_uv_ids(vert: np.ndarray, which: np.ndarray) -> tuple[np.ndarray, int]:
    """``(n,)`` each corner's new-UV index (order of first appearance) from its vertex and rank."""
    key = vert << 8 | which
    _, first, inv = np.unique(key, return_index=True, return_inverse=True)
    rank = np.empty(len(first), np.int64)
    rank[np.argsort(first, kind="stable")] = np.arange(len(first))
    return rank[inv], len(first)


def pack_uv(faces: np.ndarray, uv_q: np.ndarray, predicted: bool = True) -> bytes:
    """``(F, 3)`` faces and ``(F, 3, 2) uint16`` corner UVs -> the UV layout (module docstring);
    ``predicted=False``: the new UVs as differences from the previous one (the layout of files
    without :data:`~pano4d.codec.container.FLAG_UV_PREDICTED`)."""
    vert = np.asarray(faces, np.int64).ravel()
    q = np.asarray(uv_q, np.uint16).reshape(-1, 2).astype(np.int64)
    n = len(vert)
    key = (vert << 32) | (q[:, 0] << 16) | q[:, 1]
    # each corner's (vertex, UV) pair: its first corner is the pair's "new" one
    _, first, inv = np.unique(key, return_index=True, return_inverse=True)
    is_new = np.zeros(n, bool)
    is_new[first] = True
    # which: the rank of the corner's UV among its vertex's UVs, in order of first appearance
    order = np.lexsort((np.arange(n), vert))  # corners by vertex, then corner order
    sv, snew = vert[order], is_new[order]
    start = np.r_[True, sv[1:] != sv[:-1]]
    rank_new = np.cumsum(snew) - 1  # running count of new corners, through the groups
    base = np.maximum.accumulate(np.where(start, np.r_[0, np.cumsum(snew)[:-1]], 0))
    rank_sorted = np.where(snew, rank_new - base, 0)  # a new corner's rank within its vertex
    rank = np.empty(n, np.int64)
    rank[order] = rank_sorted
    pair_rank = np.zeros(len(first), np.int64)
    pair_rank[inv[first]] = rank[first]
    which = pair_rank[inv]
    if which.max(initial=0) > 255:
        raise ValueError("a vertex with more than 256 UVs")
    uv = q[np.sort(first)]  # the new UVs in corner order
    if predicted:
        ids, n_uv = _corner_uv_ids(vert, which)
        d = _zigzag(uv - _predict(uv, uv_predictors(ids, n_uv)))
    else:
        d = np.diff(uv, axis=0, prepend=np.zeros((1, 2), np.int64)) & 0xFFFF
    d = d.astype(np.uint16)
    planes = np.concatenate([(d >> 8).astype(np.uint8).ravel(order="F"), (d & 0xFF).astype(np.uint8).ravel(order="F")])
    return lzma_pack(which.astype(np.uint8).tobytes() + planes.tobytes())


def unpack_uv(blob: bytes, faces: np.ndarray, source: str | None = None, predicted: bool = True) -> np.ndarray:
    """Inverse of :func:`pack_uv`: ``(F, 3, 2) uint16``; every count checked."""
    vert = np.asarray(faces, np.int64).ravel()
    n = len(vert)
    if len(blob) < 8:
        raise InputError("corrupt TXTR section (UV layout too short)", source)
    (size,) = struct.unpack_from("<Q", blob, 0)
    rest = size - n
    if rest < 0 or rest % 4 or rest // 4 > n:
        raise InputError(f"corrupt TXTR section (UV layout of {size} bytes for {n} corners)", source)
    raw = np.frombuffer(lzma_unpack(blob, size, "TXTR UV", source), np.uint8)
    which = raw[:n].astype(np.int64)
    n_uv = rest // 4
    # a corner is its vertex's next new UV when its rank is one above every earlier corner's of
    # that vertex; no rank may skip ahead
    order = np.lexsort((np.arange(n), vert))
    sv, sw = vert[order], which[order]
    start = np.r_[True, sv[1:] != sv[:-1]]
    grp = np.cumsum(start) - 1
    shifted = sw + (grp << 9)  # ranks < 256: groups never mix in the running maximum
    prev = np.r_[-1, np.maximum.accumulate(shifted)[:-1]]
    prev = np.where(start, -1, prev - (grp << 9))
    if (sw > prev + 1).any():
        raise InputError("corrupt TXTR section (a corner takes a UV its vertex does not have yet)", source)
    snew = sw == prev + 1
    is_new = np.empty(n, bool)
    is_new[order] = snew
    if int(is_new.sum()) != n_uv:
        raise InputError("corrupt TXTR section (UV counts do not add up)", source)
    p = raw[n:]
    hi = p[: 2 * n_uv].reshape(2, n_uv).T.astype(np.int64)
    lo = p[2 * n_uv :].reshape(2, n_uv).T.astype(np.int64)
    d = (hi << 8) | lo
    ids, _ = _corner_uv_ids(vert, which)
    if predicted:
        # one new UV after the other: each prediction takes UVs decoded before it (plain ints:
        # a numpy call per UV is ten times slower)
        pred = uv_predictors(ids, n_uv).tolist()
        s = _unzigzag(d).tolist()
        out: list[list[int]] = []
        pu = pv = 0
        for j, ((a, b, c), (su, sv_)) in enumerate(zip(pred, s, strict=True)):
            if c >= 0:
                pu, pv = out[a][0] + out[b][0] - out[c][0], out[a][1] + out[b][1] - out[c][1]
            elif b >= 0:
                pu, pv = (out[a][0] + out[b][0]) >> 1, (out[a][1] + out[b][1]) >> 1
            elif a >= 0:
                pu, pv = out[a]
            elif j > 0:
                pu, pv = out[j - 1]
            out.append([(pu + su) & 0xFFFF, (pv + sv_) & 0xFFFF])
        uv = np.array(out, np.int64).reshape(-1, 2)
    else:
        uv = np.cumsum(d, axis=0) & 0xFFFF  # the differences wrap modulo 2^16, as written
    return uv[ids].astype(np.uint16).reshape(-1, 3, 2)


def add_texture(stream: bytes, faces: np.ndarray, uv: np.ndarray, frames, n_frames: int, size: int,
                kbps: float | None = None, codec: str = DEFAULT_CODEC, quality: int | None = None
                ) -> tuple[bytes, TextureReport]:
    """A version-3 stream with a ``TXTR`` section added (or replaced).

    Parameters
    ----------
    stream
        A ``.p4d`` file of one segment.
    faces
        ``(F, 3)`` the stream's *decoded* faces (the UVs follow their order).
    uv
        ``(F, 3, 2)`` corner UVs in [0, 1] (:func:`pano4d.track.texture.reference_atlas`).
    frames
        A function returning an iterable of the ``n_frames`` ``(size, size, 3) uint8`` atlas
        frames (called once per rate-control try).
    n_frames, size
        The stream's frame count; the atlas's side.
    kbps, codec, quality
        The video's rate (kbit/s at the stream's frame rate), encoder, or constant quality
        (:func:`pano4d.codec.video.encode_video`).

    Returns
    -------
    (stream, TextureReport)
    """
    import time

    t0 = time.perf_counter()
    hdr, secs = read_container(stream)
    if hdr.frames != n_frames:
        raise InputError(f"{n_frames} atlas frames for a stream of {hdr.frames}")
    if np.asarray(uv).shape != (hdr.faces, 3, 2):
        raise InputError(f"UVs of shape {np.asarray(uv).shape} for a stream of {hdr.faces} faces")
    bits = uv_bits(size)
    uv_blob = pack_uv(faces, quantize_uv(uv, bits), predicted=True)
    video, vrep = encode_video(frames, n_frames, size, hdr.fps, codec, kbps, quality)
    payload = TXTR_HEAD.pack(CODEC_IDS[codec], size, bits, len(uv_blob)) + uv_blob + video
    rest = [(t, p) for t, p in secs.items() if t != b"TXTR"] + [(b"TXTR", payload)]
    out = write_container(dataclasses.replace(hdr, n_sections=len(rest), flags=hdr.flags | FLAG_TEXTURE | FLAG_UV_PREDICTED), rest)
    return out, TextureReport(len(payload), len(uv_blob), vrep, time.perf_counter() - t0)


@dataclass
class DecodedTexture:
    """A stream's texture: ``uv (F, 3, 2) float32`` per decoded face corner, the atlas side,
    the codec's name, and the video file's bytes (:meth:`frames` decodes them)."""

    uv: np.ndarray
    size: int
    codec: str
    video: bytes
    n_frames: int
    source: str | None = None

    def frames(self) -> Iterable[np.ndarray]:
        """The ``(size, size, 3) uint8`` atlas frames, in order (decoded one at a time)."""
        return decode_video(self.video, self.n_frames, self.size, self.source)


def texture_info(payload: bytes, source: str | None = None) -> dict:
    """A ``TXTR`` section's parameters: atlas side, codec, UV bits, bytes of the UV layout
    and of the video."""
    if len(payload) < TXTR_HEAD.size:
        raise InputError("corrupt TXTR section (too short)", source)
    cid, size, bits, ulen = TXTR_HEAD.unpack_from(payload)
    return {"size": size, "codec": CODEC_NAMES.get(cid, f"unknown ({cid})"), "uv_bits": bits, "uv_bytes": ulen,
            "video_bytes": len(payload) - TXTR_HEAD.size - ulen, "bytes": len(payload)}


def read_texture(payload: bytes, faces: np.ndarray, n_frames: int, source: str | None = None, *,
                 predicted: bool) -> DecodedTexture:
    """A ``TXTR`` section -> :class:`DecodedTexture` (the video's container is checked here, its
    pictures decoded lazily); ``predicted``: the header's
    :data:`~pano4d.codec.container.FLAG_UV_PREDICTED` (how the UV layout is coded)."""
    if len(payload) < TXTR_HEAD.size:
        raise InputError("corrupt TXTR section (too short)", source)
    cid, size, bits, ulen = TXTR_HEAD.unpack_from(payload)
    if cid not in CODEC_NAMES:
        raise InputError(f"corrupt TXTR section (unknown video codec {cid})", source)
    if size % 2 or not 2 <= size <= MAX_SIDE or not 1 <= bits <= 16:
        raise InputError(f"corrupt TXTR section (atlas side {size}, UV bits {bits})", source)
    if ulen > len(payload) - TXTR_HEAD.size:
        raise InputError(f"corrupt TXTR section (UV layout claims {ulen} bytes)", source)
    uv_q = unpack_uv(payload[TXTR_HEAD.size : TXTR_HEAD.size + ulen], faces, source, predicted=predicted)
    uv = dequantize_uv(uv_q, bits)
    tex = DecodedTexture(uv, int(size), CODEC_NAMES[cid], payload[TXTR_HEAD.size + ulen :], n_frames, source)
    check_video(tex.video, n_frames, tex.size, source)  # the container, cheaply: no picture decoded
    return tex


__all__ = ["CODECS", "DecodedTexture", "FLAG_TEXTURE", "FLAG_UV_PREDICTED", "TextureReport", "add_texture", "pack_uv",
           "read_texture", "texture_info", "unpack_uv", "uv_predictors"]
