"""Reference codecs for the benchmark, each returning ``(n_bytes, decoded (N, V, 3))``.

* :func:`trajectory_pca` — clustered PCA of vertex trajectories in the style of
  Sattler et al. 2005 (the paper's comparison): k-means clusters of trajectories, a PCA
  basis per cluster; basis, cluster means and per-vertex coefficients quantised and
  LZMA-coded.
* :func:`frame_pca` — Alexa & Müller 2000: PCA of whole frames (eigen-shapes).
* :func:`draco_per_frame` — every frame compressed alone with Draco (what a studio ships
  when it has no correspondences).
* :func:`raw_float32`, :func:`raw_lzma` — for scale.

The baselines get the same uniform quantisers and LZMA entropy coding as pano4d's stream
(plus Draco-compressed connectivity where they need one) so that the comparison measures
the transforms, not the bit packing.
"""

from __future__ import annotations

import numpy as np

from pano4d.codec.container import lzma_pack


def _lz(b: bytes) -> int:
    """Bytes of ``b`` packed exactly as the ``.p4d`` container packs its sections (same coder, same length field)."""
    return len(lzma_pack(b))


def _quant(a: np.ndarray, bits: int, common: bool = False) -> tuple[np.ndarray, int]:
    """Uniform quantisation per column (or with one common step); returns values and coded bytes."""
    a = np.asarray(a, np.float64)
    lo = a.min(axis=0)
    rng_ = (a.max(axis=0) - lo)
    step = np.full_like(lo, max(rng_.max(), 1e-12) / (2**bits - 1)) if common else np.maximum(rng_ / (2**bits - 1), 1e-12)
    q = np.round((a - lo) / step).astype(np.int64)
    dt = np.uint8 if bits <= 8 else np.uint16
    return q * step + lo, _lz(q.astype(dt).tobytes()) + 8 * lo.size


def connectivity_bytes(faces: np.ndarray, n_vertices: int) -> int:
    """Draco (Edgebreaker) connectivity with the vertex order, as in pano4d's stream."""
    from pano4d.codec.connectivity import encode_connectivity
    from pano4d.io.animation import Animation

    blob, _ = encode_connectivity(Animation(faces, np.zeros((1, n_vertices, 3), np.float32)))
    return len(blob)


def trajectory_pca(vertices: np.ndarray, faces: np.ndarray, components: int, clusters: int = 8, bits: int = 12,
                   seed: int = 0) -> tuple[int, np.ndarray]:
    """Clustered trajectory PCA (Sattler et al. 2005).

    Parameters
    ----------
    vertices
        ``(N, V, 3)``.
    components
        PCA components per cluster.
    clusters
        k-means clusters of trajectories.
    bits
        Quantisation of coefficients; the bases use 16 bits.
    """
    from scipy.cluster.vq import kmeans2

    n, v, _ = vertices.shape
    x = vertices.transpose(1, 2, 0).reshape(v, 3 * n).astype(np.float64)
    rng = np.random.default_rng(seed)
    # cluster on normalised trajectory shape (motion), as Sattler's clustered PCA
    motion = x - x.mean(axis=1, keepdims=True)
    _, lab = kmeans2(motion[:, :: max(1, (3 * n) // 64)], clusters, seed=rng, minit="++")
    total = connectivity_bytes(faces, v) + _lz(lab.astype(np.uint8).tobytes())
    out = np.empty_like(x)
    for c in range(clusters):
        idx = np.flatnonzero(lab == c)
        if idx.size == 0:
            continue
        xc = x[idx]
        mu = xc.mean(0)
        m = min(components, len(idx), 3 * n)
        _, _, vh = np.linalg.svd(xc - mu, full_matrices=False)
        basis = vh[:m]
        bq, bb = _quant(basis.T, 16)
        coef = (xc - mu) @ bq
        cq, cb = _quant(coef, bits, common=True)
        total += bb + cb + 4 * mu.size
        out[idx] = cq @ bq.T + mu.astype(np.float32)
    return total, out.reshape(v, 3, n).transpose(2, 0, 1)


def frame_pca(vertices: np.ndarray, faces: np.ndarray, components: int, bits: int = 12) -> tuple[int, np.ndarray]:
    """PCA of frames (Alexa & Müller 2000): mean shape + ``components`` eigen-shapes."""
    n, v, _ = vertices.shape
    f = vertices.reshape(n, -1).astype(np.float64)
    mu = f.mean(0)
    m = min(components, n)
    _, _, vh = np.linalg.svd(f - mu, full_matrices=False)
    basis = vh[:m]
    bq, bb = _quant(basis.T, bits, common=False)  # (3V, m)
    coef = (f - mu) @ bq
    cq, cb = _quant(coef, 16)
    muq, mb = _quant(mu.reshape(v, 3), 16)
    total = connectivity_bytes(faces, v) + bb + cb + mb
    return total, (cq @ bq.T + muq.reshape(-1)).reshape(n, v, 3)


def draco_per_frame(vertices: np.ndarray, faces: np.ndarray, bits: int = 11) -> tuple[int, np.ndarray]:
    """Every frame alone through Draco (positions quantised to ``bits``)."""
    import DracoPy
    from scipy.spatial import cKDTree

    total = 0
    out = np.empty_like(vertices, dtype=np.float64)
    for k in range(vertices.shape[0]):
        blob = DracoPy.encode(vertices[k].astype(np.float64), faces, quantization_bits=bits, compression_level=10)
        total += len(blob)
        m = DracoPy.decode(blob)
        pts = np.asarray(m.points, np.float64)
        # Draco reorders vertices: map back for the vertex metrics (Hausdorff needs none)
        _, idx = cKDTree(pts).query(vertices[k])
        out[k] = pts[idx]
    return total, out


def raw_float32(vertices: np.ndarray, faces: np.ndarray) -> int:
    """Bytes of float32 positions plus int32 faces, uncompressed."""
    return int(vertices.astype(np.float32).nbytes + faces.astype(np.int32).nbytes)


def raw_lzma(vertices: np.ndarray, faces: np.ndarray) -> int:
    """A generic compressor of the float32 animation (LZMA, like ``.npz``/zstd at best)."""
    return _lz(vertices.astype(np.float32).tobytes()) + _lz(faces.astype(np.int32).tobytes())
