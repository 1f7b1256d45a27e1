"""The ``.p4d`` container: magic, version, a fixed header, CRC-protected sections.

Every length and count is checked against the file size and against sane limits before
anything is allocated or decompressed; a truncated, corrupted or foreign file raises
:class:`~pano4d.errors.InputError` with one line saying what is wrong. The layout is
specified in ``docs/format.md``.
"""

from __future__ import annotations

import lzma
import struct
import zlib
from dataclasses import dataclass, fields

from pano4d.errors import InputError

MAGIC = b"P4D\x1a"
VERSION = 3  # 2: parallelogram-predicted codes, per-row weight scales; 3: + per-vertex colour (COLR)
#: Versions this reader decodes (a version 2 file is a version 3 file without colour).
READS = (2, 3)
#: A stream of several segments (each its own mesh): a segment table, then one version-3
#: stream per segment (``docs/format.md``). One segment is written as version 3.
VERSION_SEGMENTS = 4
#: Version-4 head after the magic and version: n_segments (u16), frames (u32), fps (f32).
_SEG_HEAD = struct.Struct("<HIf")
#: One segment-table entry: first frame, frames, bytes of its stream (u32 each).
_SEG_ENTRY = struct.Struct("<III")
MAX_SEGMENTS = 4096
#: Fixed header: frames, vertices, faces (u32), fps (f32), code_size, hidden1, hidden2 (u16),
#: q_code, q_weight, q_linear (u8), flags (u16), n_sections (u16).
_HEADER = struct.Struct("<IIIfHHHBBBHH")
_SECTION = struct.Struct("<4sII")  # tag, payload length, CRC32 of the payload
#: COLR section head (version 3): code_size, hidden1, hidden2 (u16), q_code, q_weight, q_linear,
#: colour space (u8), offset (3 f32), scale (f32), length of the codes (u32); then the codes
#: (laid out as CODE), then the decoder weights (as DECW).
COLR_HEAD = struct.Struct("<HHHBBBBffffI")
#: The only colour space so far: BT.709 Y'CbCr of sRGB values in [0, 1].
COLOR_SPACE_BT709 = 1
#: Header flag: the stream has a ``TXTR`` section (texture: a UV layout and an atlas video,
#: :mod:`pano4d.codec.texture`); a reader without textures refuses such a file.
FLAG_TEXTURE = 1
#: Header flag (with :data:`FLAG_TEXTURE`): the ``TXTR`` UV layout's new UVs are predicted from
#: their face's corners decoded before them (parallelogram) and coded as zigzag residuals
#: (:func:`pano4d.codec.texture.pack_uv`); without it, as differences from the previous new UV
#: (what textured files written before it hold; still read).
FLAG_UV_PREDICTED = 2
#: The flags this reader understands.
KNOWN_FLAGS = FLAG_TEXTURE | FLAG_UV_PREDICTED

LIMITS = {"frames": 1_000_000, "vertices": 50_000_000, "faces": 100_000_000, "code_size": 1024,
          "hidden1": 8192, "hidden2": 8192, "n_sections": 64}
#: Code quantisation bits at most (codes are decoded to float32: 24-bit mantissa).
MAX_Q_CODE = 24
#: The decoder never holds more than this many decoded values (guards against bombs).
MAX_VALUES = 2_000_000_000



@dataclass(frozen=True)
class Header:
    """Header fields (see ``docs/format.md``)."""

    frames: int
    vertices: int
    faces: int
    fps: float
    code_size: int
    hidden1: int
    hidden2: int
    q_code: int
    q_weight: int
    q_linear: int
    flags: int
    n_sections: int

    def validate(self, source: str | None = None) -> None:
        for name, lim in LIMITS.items():
            val = getattr(self, name)
            if not 1 <= val <= lim:
                raise InputError(f"corrupt header: {name} = {val} outside [1, {lim}]", source)
        if not (1 <= self.q_code <= MAX_Q_CODE and 2 <= self.q_weight <= 16 and 2 <= self.q_linear <= 16):
            raise InputError(f"corrupt header: quantisation bits ({self.q_code}, {self.q_weight}, {self.q_linear}) "
                             f"outside [1, {MAX_Q_CODE}] / [2, 16]", source)
        if not (0 < self.fps < 10_000):
            raise InputError(f"corrupt header: fps = {self.fps}", source)
        if self.flags & ~KNOWN_FLAGS:
            raise InputError(f"unknown header flags 0x{self.flags:x} (newer pano4d?)", source)
        if self.vertices * self.frames > MAX_VALUES // 3:
            raise InputError("corrupt header: frames x vertices too large", source)


def write_container(header: Header, sections: list[tuple[bytes, bytes]]) -> bytes:
    """Serialise a header and ``(tag, payload)`` sections."""
    if header.n_sections != len(sections):
        raise ValueError("header.n_sections does not match the sections")
    head = _HEADER.pack(*(getattr(header, f.name) for f in fields(Header)))
    pre = MAGIC + struct.pack("<HH", VERSION, len(head)) + head
    out = [pre, struct.pack("<I", zlib.crc32(pre))]
    for tag, payload in sections:
        if len(tag) != 4:
            raise ValueError("section tags have 4 bytes")
        out.append(_SECTION.pack(tag, len(payload), zlib.crc32(payload)))
        out.append(payload)
    return b"".join(out)


def read_container(data: bytes, source: str | None = None) -> tuple[Header, dict[bytes, bytes]]:
    """Parse and verify a container; returns the header and the sections by tag (a version 2
    file with a ``COLR`` section is refused: colour came with version 3)."""
    n = len(data)
    if n < 8 or data[:4] != MAGIC:
        raise InputError("not a pano4d .p4d file (bad magic)", source)
    version, hlen = struct.unpack_from("<HH", data, 4)
    if version == VERSION_SEGMENTS:
        raise InputError("a stream of several segments: read each with segments_of()", source)
    if version not in READS:
        raise InputError(f"unsupported .p4d version {version} (this pano4d reads {', '.join(map(str, READS))})",
                         source)
    if hlen != _HEADER.size:
        raise InputError(f"corrupt header length {hlen}", source)
    if n < 8 + hlen + 4:
        raise InputError("truncated file (header)", source)
    (crc,) = struct.unpack_from("<I", data, 8 + hlen)
    if zlib.crc32(data[: 8 + hlen]) != crc:
        raise InputError("corrupt header (CRC mismatch)", source)
    header = Header(*_HEADER.unpack_from(data, 8))
    header.validate(source)
    pos = 8 + hlen + 4
    sections: dict[bytes, bytes] = {}
    for i in range(header.n_sections):
        if pos + _SECTION.size > n:
            raise InputError(f"truncated file (section {i} of {header.n_sections})", source)
        tag, length, scrc = _SECTION.unpack_from(data, pos)
        pos += _SECTION.size
        if length > n - pos:
            raise InputError(f"truncated file (section {tag!r} claims {length} bytes, {n - pos} left)", source)
        payload = data[pos : pos + length]
        pos += length
        if zlib.crc32(payload) != scrc:
            raise InputError(f"corrupt section {tag!r} (CRC mismatch)", source)
        if tag in sections:
            raise InputError(f"duplicate section {tag!r}", source)
        sections[tag] = payload
    if pos != n:
        raise InputError(f"{n - pos} trailing bytes after the last section", source)
    if version < 3 and b"COLR" in sections:
        raise InputError("a version 2 file cannot hold a COLR section", source)
    if bool(header.flags & FLAG_TEXTURE) != (b"TXTR" in sections):
        raise InputError("corrupt stream (the texture flag and the TXTR section disagree)", source)
    if header.flags & FLAG_UV_PREDICTED and not header.flags & FLAG_TEXTURE:
        raise InputError("corrupt stream (a UV-prediction flag without a texture)", source)
    return header, sections


@dataclass(frozen=True)
class StreamSegment:
    """One segment of a stream: frames ``start .. start + frames - 1`` of the sequence, coded
    as a complete version-3 stream (``data``) of their own mesh."""

    start: int
    frames: int
    data: bytes


def pack_segments(streams: list[bytes], fps: float) -> bytes:
    """Several segments' version-3 streams (in frame order) -> one stream; one segment is
    returned as it is (a version-3 file, what a sequence without segments always was)."""
    if not streams:
        raise ValueError("no segments")
    if len(streams) == 1:
        return streams[0]
    if len(streams) > MAX_SEGMENTS:
        raise ValueError(f"at most {MAX_SEGMENTS} segments")
    counts = [read_container(s)[0].frames for s in streams]
    starts = [0]
    for c in counts[:-1]:
        starts.append(starts[-1] + c)
    head = MAGIC + struct.pack("<HH", VERSION_SEGMENTS, _SEG_HEAD.size) + _SEG_HEAD.pack(len(streams), sum(counts), fps)
    table = b"".join(_SEG_ENTRY.pack(a, c, len(s)) for a, c, s in zip(starts, counts, streams, strict=True))
    return b"".join([head, struct.pack("<I", zlib.crc32(head)), table, struct.pack("<I", zlib.crc32(table)), *streams])


def segments_of(data: bytes, source: str | None = None) -> list[StreamSegment]:
    """The segments of a stream: one for a version-2 or -3 file, the table of a version-4
    one (every entry checked: contiguous frames from 0, lengths that add up to the file,
    each segment a version-3 stream of its frame count and the stream's frame rate)."""
    n = len(data)
    if n < 8 or data[:4] != MAGIC:
        raise InputError("not a pano4d .p4d file (bad magic)", source)
    version, hlen = struct.unpack_from("<HH", data, 4)
    if version != VERSION_SEGMENTS:
        hdr, _ = read_container(data, source)
        return [StreamSegment(0, hdr.frames, data)]
    if hlen != _SEG_HEAD.size:
        raise InputError(f"corrupt header length {hlen}", source)
    if n < 8 + hlen + 4:
        raise InputError("truncated file (header)", source)
    if zlib.crc32(data[: 8 + hlen]) != struct.unpack_from("<I", data, 8 + hlen)[0]:
        raise InputError("corrupt header (CRC mismatch)", source)
    count, frames, fps = _SEG_HEAD.unpack_from(data, 8)
    if not 2 <= count <= MAX_SEGMENTS:
        raise InputError(f"corrupt header: {count} segments outside [2, {MAX_SEGMENTS}]", source)
    if not 1 <= frames <= LIMITS["frames"] or not 0 < fps < 10_000:
        raise InputError(f"corrupt header: frames = {frames}, fps = {fps}", source)
    pos = 8 + hlen + 4
    tlen = count * _SEG_ENTRY.size
    if pos + tlen + 4 > n:
        raise InputError(f"truncated file (segment table of {count} entries)", source)
    table = data[pos : pos + tlen]
    if zlib.crc32(table) != struct.unpack_from("<I", data, pos + tlen)[0]:
        raise InputError("corrupt segment table (CRC mismatch)", source)
    pos += tlen + 4
    out: list[StreamSegment] = []
    start = 0
    for k in range(count):
        a, c, length = _SEG_ENTRY.unpack_from(table, k * _SEG_ENTRY.size)
        if a != start or c < 1:
            raise InputError(f"corrupt segment table (segment {k} starts at frame {a} with {c} frames, "
                             f"expected to start at {start})", source)
        if length > n - pos:
            raise InputError(f"truncated file (segment {k} claims {length} bytes, {n - pos} left)", source)
        sub = data[pos : pos + length]
        try:
            hdr, _ = read_container(sub, source)
        except InputError as exc:
            raise InputError(f"segment {k}: {exc.message}", source) from None
        if hdr.frames != c or abs(hdr.fps - fps) > 1e-3 * fps:
            raise InputError(f"corrupt segment table (segment {k}: {c} frames at {fps:g} fps, its stream "
                             f"{hdr.frames} at {hdr.fps:g})", source)
        out.append(StreamSegment(a, c, sub))
        start += c
        pos += length
    if start != frames:
        raise InputError(f"corrupt segment table (segments hold {start} frames, the header {frames})", source)
    if pos != n:
        raise InputError(f"{n - pos} trailing bytes after the last segment", source)
    return out


def lzma_pack(raw: bytes) -> bytes:
    """LZMA (range-coded) compression of a byte string, with the raw length in front."""
    return struct.pack("<Q", len(raw)) + lzma.compress(raw, format=lzma.FORMAT_RAW, filters=_FILTERS)


def lzma_unpack(blob: bytes, expected: int, what: str, source: str | None = None) -> bytes:
    """Inverse of :func:`lzma_pack`; refuses anything but exactly ``expected`` bytes."""
    if len(blob) < 8:
        raise InputError(f"corrupt {what} section (too short)", source)
    (size,) = struct.unpack_from("<Q", blob, 0)
    if size != expected:
        raise InputError(f"corrupt {what} section (holds {size} bytes, header implies {expected})", source)
    # An LZMA2 decoder needs a dictionary no larger than what it outputs: sizing it to the
    # expected length (not preset 9's 64 MiB) keeps every allocation proportional to what the
    # file can justify; the output is the same.
    window = [{"id": lzma.FILTER_LZMA2, "preset": 9, "dict_size": max(4096, min(1 << 26, expected))}]
    dec = lzma.LZMADecompressor(format=lzma.FORMAT_RAW, filters=window)
    try:
        raw = dec.decompress(blob[8:], max_length=expected + 1)
    except lzma.LZMAError as exc:
        raise InputError(f"corrupt {what} section ({exc})", source) from None
    if len(raw) != expected:
        raise InputError(f"corrupt {what} section (decompressed to {len(raw)} bytes, expected {expected})", source)
    return raw


_FILTERS = [{"id": lzma.FILTER_LZMA2, "preset": 9}]
