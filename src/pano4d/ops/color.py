"""Colour on surfaces: texture lookups, colour at surface points, BT.709 colour spaces, PSNR.

Colours are sRGB values in ``[0, 1]`` (as files store them), ``float32``. Luma and chroma
follow ITU-R BT.709 on those gamma-encoded values (Y'CbCr, as MPEG measures colour).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:  # pragma: no cover
    from pano4d.io.mesh import Mesh

#: BT.709 luma weights of R', G', B'.
BT709 = np.array([0.2126, 0.7152, 0.0722])

_TO_YCBCR = np.array([BT709,
                      -0.5 * np.array([0.2126, 0.7152, 0.0]) / (1 - 0.0722) + np.array([0, 0, 0.5]),
                      -0.5 * np.array([0.0, 0.7152, 0.0722]) / (1 - 0.2126) + np.array([0.5, 0, 0])])
_FROM_YCBCR = np.linalg.inv(_TO_YCBCR)


def sample_texture(texture: np.ndarray, uv: np.ndarray) -> np.ndarray:
    """Bilinear texture lookup, clamped at the image border.

    Parameters
    ----------
    texture
        ``(H, W, 3) uint8`` (or float in [0, 1]) image, row 0 at the top.
    uv
        ``(N, 2)`` texture coordinates in [0, 1], OBJ / OpenGL convention (``v = 0`` is the
        bottom row).

    Returns
    -------
    ``(N, 3) float32`` colours in [0, 1].
    """
    img = np.asarray(texture)
    scale = 255.0 if img.dtype == np.uint8 else 1.0
    h, w = img.shape[:2]
    uv = np.asarray(uv, np.float64).reshape(-1, 2)
    x = np.clip(uv[:, 0] * w - 0.5, 0.0, w - 1.0)
    y = np.clip((1.0 - uv[:, 1]) * h - 0.5, 0.0, h - 1.0)
    x0 = np.minimum(x.astype(np.int64), w - 2 if w > 1 else 0)
    y0 = np.minimum(y.astype(np.int64), h - 2 if h > 1 else 0)
    x1 = np.minimum(x0 + 1, w - 1)
    y1 = np.minimum(y0 + 1, h - 1)
    fx = (x - x0)[:, None]
    fy = (y - y0)[:, None]
    top = img[y0, x0] * (1 - fx) + img[y0, x1] * fx
    bot = img[y1, x0] * (1 - fx) + img[y1, x1] * fx
    return ((top * (1 - fy) + bot * fy) / scale).astype(np.float32)


def surface_colors(mesh: Mesh, face: np.ndarray, bary: np.ndarray) -> np.ndarray:
    """Colour of a mesh at surface points ``(face, bary)``.

    Per-vertex colour is interpolated barycentrically; a texture is looked up at the
    barycentric interpolation of the triangle's corner UVs.

    Parameters
    ----------
    mesh
        A coloured :class:`~pano4d.io.mesh.Mesh` (``colors``, or ``uv`` with ``texture``).
    face
        ``(N,) int`` triangle of each point.
    bary
        ``(N, 3)`` barycentric coordinates in it.

    Returns
    -------
    ``(N, 3) float32`` sRGB in [0, 1].

    Raises
    ------
    ValueError
        The mesh has no colour.
    """
    face = np.asarray(face, np.int64)
    bary = np.asarray(bary, np.float64)
    if mesh.texture is not None and mesh.uv is not None:
        uv = np.einsum("nk,nkj->nj", bary, mesh.uv[face].astype(np.float64))
        return sample_texture(mesh.texture, uv)
    if mesh.colors is not None:
        return np.einsum("nk,nkj->nj", bary, mesh.colors[mesh.faces[face]].astype(np.float64)).astype(np.float32)
    raise ValueError(f"{mesh.name or 'mesh'} has no colour")


def vertex_colors(mesh: Mesh) -> np.ndarray:
    """``(V, 3) float32`` one colour per vertex: the vertex colours, or for a textured mesh the
    mean of the texture at the vertex's triangle corners (a preview; seams average)."""
    if mesh.colors is not None and mesh.texture is None:
        return mesh.colors.astype(np.float32)
    if mesh.texture is None or mesh.uv is None:
        raise ValueError(f"{mesh.name or 'mesh'} has no colour")
    c = sample_texture(mesh.texture, mesh.uv.reshape(-1, 2)).astype(np.float64)
    acc = np.zeros((mesh.n_vertices, 3))
    np.add.at(acc, mesh.faces.ravel(), c)
    cnt = np.bincount(mesh.faces.ravel(), minlength=mesh.n_vertices)[:, None]
    return (acc / np.maximum(cnt, 1)).astype(np.float32)


def rgb_to_ycbcr(rgb: np.ndarray) -> np.ndarray:
    """BT.709 ``Y'CbCr`` of sRGB values: ``(..., 3)`` in [0, 1] -> Y in [0, 1], Cb, Cr in
    [-0.5, 0.5]."""
    return np.asarray(rgb, np.float64) @ _TO_YCBCR.T


def ycbcr_to_rgb(ycc: np.ndarray) -> np.ndarray:
    """Inverse of :func:`rgb_to_ycbcr` (not clipped)."""
    return np.asarray(ycc, np.float64) @ _FROM_YCBCR.T


def psnr(a: np.ndarray, b: np.ndarray, peak: float = 1.0) -> float:
    """Peak signal-to-noise ratio in dB of ``a`` against ``b`` (same shape), ``inf`` when equal."""
    mse = float(np.mean((np.asarray(a, np.float64) - np.asarray(b, np.float64)) ** 2))
    return float("inf") if mse == 0 else float(10.0 * np.log10(peak * peak / mse))


def yuv_psnr(decoded: np.ndarray, truth: np.ndarray) -> dict[str, float]:
    """MPEG-style colour PSNR: ``{"y", "u", "v"}`` in dB on the 8-bit scale (BT.709).

    Parameters
    ----------
    decoded, truth
        ``(N, 3)`` sRGB in [0, 1].
    """
    a = rgb_to_ycbcr(np.clip(decoded, 0, 1)) * 255.0
    b = rgb_to_ycbcr(np.clip(truth, 0, 1)) * 255.0
    return {k: psnr(a[:, i], b[:, i], 255.0) for i, k in enumerate("yuv")}


#: :func:`fit_vertex_colors`' pull towards the prior colour, per vertex, in units of one
#: sample's weight (a vertex of a mesh as fine as the source gathers about 5 samples at
#: :data:`FIT_SAMPLES_PER_VERTEX`): it keeps a vertex no sample reaches at its prior and damps
#: the fit's overshoot. Measured on a held-out 48-frame dance, colour coded at 0.8 bpvf
#: (``bench/color.py --fit-weights``, ``docs/benchmarks/color.md``): 0.05, 0.3, 1, 4 gave
#: 38.85 (rate control took 0.87 bpvf), 38.92, 38.70, 38.29 dB at the scans' vertices and
#: 40.81, 41.33, 41.31, 41.14 dB in rendered views; point-sampling 37.67 and 40.62 dB.
FIT_PRIOR_WEIGHT = 0.3
#: Area samples of the source's colour per source vertex for a fit (:func:`surface_samples`).
FIT_SAMPLES_PER_VERTEX = 4


def surface_samples(mesh: Mesh, count: int, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """Points drawn uniformly over a coloured mesh's area, and its colour at them.

    Returns
    -------
    points : ``(count, 3)``
    colors : ``(count, 3) float32`` sRGB in [0, 1] (vertex colours interpolated, or the texture).
    """
    rng = np.random.default_rng(seed)
    tri = np.asarray(mesh.vertices, np.float64)[np.asarray(mesh.faces, np.int64)]
    area = 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)
    face = rng.choice(len(tri), int(count), p=area / area.sum())
    r1, r2 = np.sqrt(rng.random(int(count))), rng.random(int(count))
    bary = np.stack([1 - r1, r1 * (1 - r2), r1 * r2], 1)
    return np.einsum("nk,nkj->nj", bary, tri[face]), surface_colors(mesh, face, bary)


def fit_vertex_colors(vertices: np.ndarray, faces: np.ndarray, points: np.ndarray, colors: np.ndarray,
                      prior: np.ndarray, prior_weight: float = FIT_PRIOR_WEIGHT, max_distance: float | None = None
                      ) -> np.ndarray:
    """Per-vertex colours whose barycentric interpolation best reproduces colour samples.

    Each sample is tied to its closest point on the mesh;
    the vertex colours ``c`` minimise ``sum_p |B_p c - s_p|^2 + w sum_v |c_v - prior_v|^2``,
    ``B_p`` the sample's barycentric row: with samples drawn over a source surface's area
    (:func:`surface_samples`), the least-squares projection of the source's colour onto the
    mesh's piecewise-linear colours (what a player interpolates).

    Point-sampling the source at the vertices instead interpolates twice (the source's
    triangles, then the mesh's) and blurs the detail between vertices. Fitting to the
    source's *vertices* alone, on a mesh with about as many vertices, overfits them: on two
    10k-vertex spheres carrying 3-4.5 cm stripes it reached 58 dB at those vertices and 40 dB
    between them, which area samples avoid (``tests/test_color.py``).

    Parameters
    ----------
    vertices, faces
        ``(V, 3)`` metres, ``(F, 3)``: the mesh that will carry the colours.
    points, colors
        ``(P, 3)`` sample positions (metres) and ``(P, C)`` their values.
    prior
        ``(V, C)`` the colours a vertex keeps where no sample reaches it (e.g. point-sampled).
    prior_weight
        ``w`` above, per vertex, in units of one sample's weight.
    max_distance
        Samples farther than this from the mesh (metres) are ignored (another surface's).

    Returns
    -------
    ``(V, C) float32``, clipped to [0, 1].
    """
    import scipy.sparse as sp
    from scipy.sparse.linalg import spsolve

    from pano4d.ops.closest import ClosestPoint

    v = np.asarray(vertices, np.float64)
    f = np.asarray(faces, np.int64)
    c0 = np.asarray(prior, np.float64)
    face, bary, _, dist = ClosestPoint(v, f).query(np.asarray(points, np.float64))
    keep = np.ones(len(face), bool) if max_distance is None else dist <= max_distance
    n_keep = int(keep.sum())
    a = sp.csr_matrix((bary[keep].ravel(), (np.repeat(np.arange(n_keep), 3), f[face[keep]].ravel())),
                      shape=(n_keep, len(v)))
    w = float(prior_weight)
    lhs = (a.T @ a + w * sp.identity(len(v))).tocsc()
    sol = spsolve(lhs, a.T @ np.asarray(colors, np.float64)[keep] + w * c0)
    return np.clip(np.asarray(sol).reshape(c0.shape), 0.0, 1.0).astype(np.float32)
