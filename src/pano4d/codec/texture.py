"""The texture of a stream: the reference atlas's UV layout and its frames as video (``TXTR``).

A ``TXTR`` section (``docs/format.md``) holds the segment's one UV layout (per corner of the
*decoded* faces) and a video of the atlas frames
(:mod:`pano4d.codec.video`). The header's flag :data:`FLAG_TEXTURE` marks it, so a reader
that predates textures refuses the file ("newer pano4d?") instead of showing it grey.

UV layout coding: the corners' UVs, on a quarter texel (:func:`pano4d.ops.atlas.uv_bits`), grouped by vertex (most vertices have one UV; a seam
vertex one per chart it lies in): per vertex its number of UVs (u8), per corner which of its
vertex's UVs it takes (u8), and the distinct UVs in vertex order, each as its difference
from the previous one (neighbouring vertices of a scan's order lie in the same chart), in
byte planes, all LZMA-packed.
"""

from __future__ import annotations

import dataclasses
import struct
from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np

from pano4d.codec.container import FLAG_TEXTURE, lzma_pack, lzma_unpack, read_container, write_container
from pano4d.codec.video import CODECS, DEFAULT_CODEC, MAX_SIDE, VideoReport, decode_video, encode_video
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


def pack_uv(faces: np.ndarray, uv_q: np.ndarray) -> bytes:
    """``(F, 3)`` faces and ``(F, 3, 2) uint16`` corner UVs -> the UV layout (module docstring)."""
    faces = np.asarray(faces, np.int64)
    v = int(faces.max(initial=-1)) + 1
    q = np.asarray(uv_q, np.uint16).reshape(-1, 2).astype(np.int64)
    vert = faces.ravel()
    key = (vert << 32) | (q[:, 0] << 16) | q[:, 1]
    uniq, inv = np.unique(key, return_inverse=True)  # sorted by vertex, then UV
    uv_vert = uniq >> 32
    count = np.bincount(uv_vert, minlength=v)
    if count.max(initial=0) > 255:
        raise ValueError("a vertex with more than 255 UVs")
    first = np.concatenate([[0], np.cumsum(count)[:-1]])
    which = inv - first[vert]
    uv = np.stack([(uniq >> 16) & 0xFFFF, uniq & 0xFFFF], -1)
    d = (np.diff(uv, axis=0, prepend=np.zeros((1, 2), np.int64)) & 0xFFFF).astype(np.uint16)
    planes = np.concatenate([(d >> 8).astype(np.uint8).ravel(order="F"), (d & 0xFF).astype(np.uint8).ravel(order="F")])
    raw = count.astype(np.uint8).tobytes() + which.astype(np.uint8).tobytes() + planes.tobytes()
    return lzma_pack(raw)


def unpack_uv(blob: bytes, faces: np.ndarray, source: str | None = None) -> np.ndarray:
    """Inverse of :func:`pack_uv`: ``(F, 3, 2) uint16``; every count checked."""
    faces = np.asarray(faces, np.int64)
    v = int(faces.max(initial=-1)) + 1
    n_corner = faces.size
    if len(blob) < 8:
        raise InputError("corrupt TXTR section (UV layout too short)", source)
    (size,) = struct.unpack_from("<Q", blob, 0)
    # the raw length: counts (V) + corners (3F) + 4 bytes per distinct UV
    rest = size - v - n_corner
    if rest < 0 or rest % 4 or rest // 4 > 255 * v:
        raise InputError(f"corrupt TXTR section (UV layout of {size} bytes for {v} vertices, {n_corner} corners)",
                         source)
    raw = np.frombuffer(lzma_unpack(blob, size, "TXTR UV", source), np.uint8)
    count = raw[:v].astype(np.int64)
    which = raw[v : v + n_corner].astype(np.int64)
    n_uv = rest // 4
    if count.sum() != n_uv:
        raise InputError("corrupt TXTR section (UV counts do not add up)", source)
    p = raw[v + n_corner :]
    hi = p[: 2 * n_uv].reshape(2, n_uv).T.astype(np.uint16)
    lo = p[2 * n_uv :].reshape(2, n_uv).T.astype(np.uint16)
    d = ((hi << 8) | lo).astype(np.int64)
    uv = np.cumsum(d, axis=0) & 0xFFFF  # the differences wrap modulo 2^16, as written
    vert = faces.ravel()
    if (which >= count[vert]).any():
        raise InputError("corrupt TXTR section (a corner takes a UV its vertex does not have)", source)
    first = np.concatenate([[0], np.cumsum(count)[:-1]])
    return uv[first[vert] + which].astype(np.uint16).reshape(-1, 3, 2)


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
    uv_blob = pack_uv(faces, quantize_uv(uv, bits))
    video, vrep = encode_video(frames, n_frames, size, hdr.fps, codec, kbps, quality)
    payload = TXTR_HEAD.pack(CODEC_IDS[codec], size, bits, len(uv_blob)) + uv_blob + video
    rest = [(t, p) for t, p in secs.items() if t != b"TXTR"] + [(b"TXTR", payload)]
    out = write_container(dataclasses.replace(hdr, n_sections=len(rest), flags=hdr.flags | FLAG_TEXTURE), rest)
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


def read_texture(payload: bytes, faces: np.ndarray, n_frames: int, source: str | None = None) -> DecodedTexture:
    """A ``TXTR`` section -> :class:`DecodedTexture` (the video is decoded lazily)."""
    if len(payload) < TXTR_HEAD.size:
        raise InputError("corrupt TXTR section (too short)", source)
    cid, size, bits, ulen = TXTR_HEAD.unpack_from(payload)
    if cid not in CODEC_NAMES:
        raise InputError(f"corrupt TXTR section (unknown video codec {cid})", source)
    if size % 2 or not 2 <= size <= MAX_SIDE or not 1 <= bits <= 16:
        raise InputError(f"corrupt TXTR section (atlas side {size}, UV bits {bits})", source)
    if ulen > len(payload) - TXTR_HEAD.size:
        raise InputError(f"corrupt TXTR section (UV layout claims {ulen} bytes)", source)
    uv_q = unpack_uv(payload[TXTR_HEAD.size : TXTR_HEAD.size + ulen], faces, source)
    uv = dequantize_uv(uv_q, bits)
    return DecodedTexture(uv, int(size), CODEC_NAMES[cid], payload[TXTR_HEAD.size + ulen :], n_frames, source)


__all__ = ["CODECS", "DecodedTexture", "FLAG_TEXTURE", "TextureReport", "add_texture", "pack_uv", "read_texture", "texture_info",
           "unpack_uv"]
