"""The connectivity section: Draco's Edgebreaker carrying the input vertex order, or a
delta-coded LZMA fallback for meshes Draco refuses."""

from __future__ import annotations

import struct

import numpy as np

from pano4d.codec.bitstream import unzigzag, zigzag
from pano4d.codec.container import lzma_pack, lzma_unpack
from pano4d.errors import InputError
from pano4d.io.animation import Animation


def encode_connectivity(anim: Animation) -> tuple[bytes, np.ndarray]:
    """Connectivity with Draco's Edgebreaker, the input vertex order riding along.

    Draco reorders vertices. Instead of positions it is given each vertex's *index*,
    written in base 256 (8-bit exact quantisation, 3 digits: up to 16.7M vertices; base
    4096 beyond), so the decoder reads the permutation back from the "positions".
    Cheaper than connectivity plus a separately coded permutation
    (``docs/design-notes.md``, draco-order).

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
    return b"L" + lzma_pack(zigzag(np.diff(f, prepend=0)).astype(np.uint32).tobytes()), i


def _digits_to_index(points: np.ndarray, base: int) -> np.ndarray:
    q = np.round(np.asarray(points, np.float64)).astype(np.int64)
    return q[:, 0] + base * q[:, 1] + base * base * q[:, 2]


def decode_connectivity(blob: bytes, n_vertices: int, n_faces: int, source: str | None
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
        f = np.cumsum(unzigzag(np.frombuffer(raw, np.uint32))).reshape(-1, 3)
        if f.min(initial=0) < 0 or f.max(initial=0) >= n_vertices:
            raise InputError("corrupt CONN section (indices out of range)", source)
        return f, np.arange(n_vertices)
    raise InputError("corrupt CONN section (unknown kind)", source)
