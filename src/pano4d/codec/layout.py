"""The decoder layout: one description of the decoder's tensors for every part of the codec.

The encoder's weight section, the NumPy decoder, the rate planner's size estimate and
the quantisation-aware fine-tuning all read the decoder's tensors from here: their names
and order in the bitstream, their shapes and their bit widths (the linear,
PCA-initialised path ``lin.*`` is stored at ``q_linear`` bits, the nonlinear layers at
``q_weight``; biases as float32).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class TensorSpec:
    """One decoder tensor.

    Attributes
    ----------
    name
        Parameter name of :class:`~pano4d.codec.autoencoder.TrajectoryAE` (``"dec1.weight"``...).
    shape
        Its shape; weights are ``(3, n_in, n_out)`` (one matrix per coordinate branch),
        biases ``(3, n_out)``.
    bits
        Quantisation bits of a weight (one float32 scale per row, :func:`pack_weights`);
        0 for a float32 bias.
    """

    name: str
    shape: tuple[int, ...]
    bits: int

    @property
    def is_weight(self) -> bool:
        return self.bits > 0

    @property
    def count(self) -> int:
        return int(np.prod(self.shape))

    @property
    def rows(self) -> int:
        """Rows that carry a scale (all axes but the last)."""
        return int(np.prod(self.shape[:-1]))

    @property
    def int_dtype(self) -> type:
        return np.int8 if self.bits <= 8 else np.int16


@dataclass(frozen=True)
class DecoderLayout:
    """The decoder of a stream: code size ``k``, widths ``(h1, h2)``, ``N`` frames, bit widths.

    Tensors (bitstream order): ``dec1`` ``k -> h2``, ``dec2`` ``h2 -> h1``, ``dec3`` ``h1 -> N``
    (ReLU after the first two) and the linear path ``lin`` ``k -> N``, each a weight and a
    bias per coordinate branch.
    """

    code_size: int
    hidden: tuple[int, int]
    frames: int
    q_weight: int
    q_linear: int

    @property
    def tensors(self) -> list[TensorSpec]:
        k, (h1, h2), n = self.code_size, self.hidden, self.frames
        qw, ql = self.q_weight, self.q_linear
        return [TensorSpec("dec1.weight", (3, k, h2), qw), TensorSpec("dec1.bias", (3, h2), 0),
                TensorSpec("dec2.weight", (3, h2, h1), qw), TensorSpec("dec2.bias", (3, h1), 0),
                TensorSpec("dec3.weight", (3, h1, n), qw), TensorSpec("dec3.bias", (3, n), 0),
                TensorSpec("lin.weight", (3, k, n), ql), TensorSpec("lin.bias", (3, n), 0)]

    def bits_of(self, name: str) -> int:
        """Quantisation bits of tensor ``name`` (0: stored as float32)."""
        for t in self.tensors:
            if t.name == name:
                return t.bits
        raise KeyError(name)

    @property
    def raw_bytes(self) -> int:
        """Bytes of the weight section before LZMA (:func:`pack_weights`)."""
        return sum(4 * t.rows + t.count * np.dtype(t.int_dtype).itemsize if t.is_weight else 4 * t.count
                   for t in self.tensors)

    def estimated_bytes(self) -> float:
        """The rate planner's estimate of the LZMA-coded weight section: weights at their bit
        widths, the nonlinear layers' biases at ``q_weight`` bits and the linear path's at
        32, times 0.9 for LZMA, plus the float32 row scales (an estimate: the planner only
        compares plans with it, and the final stream is measured)."""
        bits = 0.0
        for t in self.tensors:
            if t.is_weight:
                bits += t.count * t.bits
            else:
                bits += t.count * (32 if t.name.startswith("lin") else self.q_weight)
        return bits / 8 * 0.9 + sum(4 * t.rows for t in self.tensors if t.is_weight)


def row_scales(w: np.ndarray, bits: int) -> np.ndarray:
    """Quantisation step per row of ``w (..., n)``: ``max |row| / (2^(bits-1) - 1)``, shape
    ``w.shape[:-1]``, rounded to the float32 the stream stores.

    Per row rather than per tensor: one spiky row (a low-energy PCA direction of the
    linear path) would otherwise coarsen every other row (``docs/codec.md``).
    """
    qmax = 2 ** (bits - 1) - 1
    return (np.maximum(np.abs(w).max(axis=-1), 1e-12) / qmax).astype(np.float32).astype(np.float64)


def pack_weights(tensors: dict[str, np.ndarray], layout: DecoderLayout) -> bytes:
    """The decoder's tensors as the weight section's bytes (before LZMA), in layout order:
    a weight as its float32 row scales then its integers, a bias as float32."""
    parts = []
    for t in layout.tensors:
        a = np.asarray(tensors[t.name], np.float64)
        if a.shape != t.shape:
            raise ValueError(f"{t.name} has shape {a.shape}, the layout says {t.shape}")
        if t.is_weight:
            s = row_scales(a, t.bits)
            qmax = 2 ** (t.bits - 1) - 1
            qi = np.clip(np.round(a / s[..., None]), -qmax, qmax).astype(np.int64)
            parts.append(s.astype(np.float32).tobytes() + qi.astype(t.int_dtype).tobytes())
        else:
            parts.append(a.astype(np.float32).tobytes())
    return b"".join(parts)


def unpack_weights(raw: bytes, layout: DecoderLayout) -> dict[str, np.ndarray]:
    """Inverse of :func:`pack_weights` (``raw`` must hold :attr:`DecoderLayout.raw_bytes`):
    float32 arrays of the layout's shapes."""
    if len(raw) != layout.raw_bytes:
        raise ValueError(f"weight section holds {len(raw)} bytes, the layout needs {layout.raw_bytes}")
    w: dict[str, np.ndarray] = {}
    pos = 0
    for t in layout.tensors:
        if t.is_weight:
            sc = np.frombuffer(raw, np.float32, t.rows, pos)
            pos += 4 * t.rows
            size = np.dtype(t.int_dtype).itemsize
            arr = np.frombuffer(raw, t.int_dtype, t.count, pos).reshape(t.rows, -1).astype(np.float32) * sc[:, None]
            pos += t.count * size
        else:
            arr = np.frombuffer(raw, np.float32, t.count, pos).copy()
            pos += 4 * t.count
        w[t.name] = arr.reshape(t.shape)
    return w
