"""Colour fidelity, MPEG-style: PSNR of the decoded colour against the scan's own colour.

For every scan point, the decoded colour is taken at the point's closest point on the
decoded surface (exact point-triangle distances) and compared with the scan's colour
there, as BT.709 Y'CbCr on the 8-bit scale (:func:`pano4d.ops.color.yuv_psnr`):

* per-vertex coloured scans: at every scan vertex, its own colour;
* textured scans: at ``samples`` (100,000 by default) points sampled uniformly over the scan's
  area, each with its texture colour, so detail between the vertices counts.
"""

from __future__ import annotations

import numpy as np

from pano4d.io.mesh import Mesh
from pano4d.ops.closest import ClosestPoint
from pano4d.ops.color import sample_texture, surface_colors, yuv_psnr

#: Points sampled on a textured scan (the issue's MPEG-style measure asks for at least 100k).
TEXTURE_SAMPLES = 100_000


def scan_color_points(scan: Mesh, samples: int = TEXTURE_SAMPLES, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """Where a scan's colour is measured, and its colour there.

    Returns
    -------
    points : ``(P, 3)`` metres
        The scan's vertices (per-vertex colour) or ``samples`` area-uniform points (texture).
    colors : ``(P, 3) float32``
        The scan's colour at them, sRGB in [0, 1].
    """
    if scan.color_kind == "vertex":
        used = np.zeros(scan.n_vertices, bool)
        used[scan.faces.ravel()] = True
        return scan.vertices[used], scan.colors[used].astype(np.float32)
    if scan.color_kind != "texture":
        raise ValueError(f"{scan.name or 'scan'} has no colour")
    rng = np.random.default_rng(seed)
    tri = scan.vertices[scan.faces]
    area = 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)
    face = rng.choice(scan.n_faces, samples, p=area / area.sum())
    r1, r2 = np.sqrt(rng.random(samples)), rng.random(samples)
    bary = np.stack([1 - r1, r1 * (1 - r2), r1 * r2], 1)
    pts = np.einsum("nk,nkj->nj", bary, tri[face])
    return pts, surface_colors(scan, face, bary)


def color_fidelity(vertices: np.ndarray, faces: np.ndarray, colors: np.ndarray | None, scan: Mesh,
                   samples: int = TEXTURE_SAMPLES, seed: int = 0, uv: np.ndarray | None = None,
                   texture: np.ndarray | None = None) -> dict[str, float]:
    """Y/U/V-PSNR (dB) of one decoded coloured frame against its input scan (module docstring).

    Parameters
    ----------
    vertices, faces
        ``(V, 3)``, ``(F, 3)`` the decoded frame, metres.
    colors
        ``(V, 3)`` its per-vertex colour, sRGB in [0, 1] (``None`` with a texture).
    scan
        The input scan with its colour (:func:`pano4d.io.mesh.load_mesh`).
    samples, seed
        Points sampled on a textured scan.
    uv, texture
        ``(F, 3, 2)`` corner UVs and the ``(S, S, 3) uint8`` image of a textured decoded
        frame: its colour is the texture's (``colors`` is then ignored).

    Returns
    -------
    ``{"y", "u", "v"}`` dB and ``"points"`` (how many were compared).
    """
    pts, truth = scan_color_points(scan, samples, seed)
    face, bary, _, _ = ClosestPoint(np.asarray(vertices, np.float64), np.asarray(faces)).query(pts, exact=True)
    if texture is not None and uv is not None:
        got = sample_texture(texture, np.einsum("nk,nkj->nj", bary, np.asarray(uv, np.float64)[face]))
    else:
        got = np.einsum("nk,nkj->nj", bary, np.asarray(colors, np.float64)[np.asarray(faces)[face]])
    return {**yuv_psnr(got, truth), "points": float(len(pts))}
