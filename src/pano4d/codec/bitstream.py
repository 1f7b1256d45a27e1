"""Integer coding of the ``.p4d`` stream: zig-zag, byte planes and the quantised codes.

The code section holds the quantised per-vertex codes ``(V, k)`` in Draco's vertex
order as parallelogram residuals (:mod:`pano4d.codec.predict`), zig-zagged, per code
entry (column-major), split into byte planes and LZMA-coded (``docs/format.md``).
"""

from __future__ import annotations

import struct

import numpy as np

from pano4d.codec.container import lzma_pack, lzma_unpack
from pano4d.codec.predict import Predictor
from pano4d.errors import InputError


def zigzag(a: np.ndarray) -> np.ndarray:
    """Signed integers -> unsigned, small magnitudes to small values (``0, -1, 1, -2 ...`` -> ``0, 1, 2, 3 ...``)."""
    a = a.astype(np.int64)
    return ((a << 1) ^ (a >> 63)).astype(np.uint64)


def unzigzag(u: np.ndarray) -> np.ndarray:
    """Inverse of :func:`zigzag` for values below ``2**32`` (int64 out)."""
    u = u.astype(np.uint32)
    return ((u >> np.uint32(1)).view(np.int32) ^ -(u & np.uint32(1)).view(np.int32)).astype(np.int64)


def _planes(z: np.ndarray) -> tuple[int, bytes]:
    """Unsigned values -> (element width, bytes with the width's byte planes one after the other).

    Splitting 16-bit residuals into a low-byte and a high-byte plane lets LZMA model the
    (nearly constant) high bytes apart (``docs/design-notes.md``, byte-planes).
    """
    width = 1 if z.max(initial=0) < 256 else (2 if z.max() < 65536 else 4)
    a = z.astype({1: np.uint8, 2: np.uint16, 4: np.uint32}[width])
    return width, np.ascontiguousarray(a.view(np.uint8).reshape(-1, width).T).tobytes()


def _unplanes(raw: bytes, width: int, count: int) -> np.ndarray:
    b = np.frombuffer(raw, np.uint8).reshape(width, count)
    return np.ascontiguousarray(b.T).view({1: np.uint8, 2: np.uint16, 4: np.uint32}[width]).ravel()


def pack_codes(q: np.ndarray, bits: int, pred: Predictor) -> bytes:
    """Quantised codes ``(V, k)`` in stream order -> parallelogram residuals, zig-zag,
    per code entry (column-major), byte planes, LZMA."""
    r = pred.residuals(q, 2**bits)
    width, raw = _planes(zigzag(r.T.ravel()))
    return struct.pack("<B", width) + lzma_pack(raw)


def unpack_codes(blob: bytes, n: int, k: int, bits: int, pred: Predictor, source: str | None,
                 what: str = "CODE") -> np.ndarray:
    if len(blob) < 1:
        raise InputError(f"corrupt {what} section", source)
    width = blob[0]
    if width not in (1, 2, 4):
        raise InputError(f"corrupt {what} section (element width)", source)
    raw = lzma_unpack(blob[1:], n * k * width, what, source)
    r = unzigzag(_unplanes(raw, width, n * k)).reshape(k, n).T
    return pred.reconstruct(r, 2**bits)
