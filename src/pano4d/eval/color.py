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
from pano4d.ops.color import sample_texture, surface_colors, surface_samples, yuv_psnr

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
    return surface_samples(scan, samples, seed)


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
    face, bary, _, _ = ClosestPoint(np.asarray(vertices, np.float64), np.asarray(faces)).query(pts)
    if texture is not None and uv is not None:
        got = sample_texture(texture, np.einsum("nk,nkj->nj", bary, np.asarray(uv, np.float64)[face]))
    else:
        got = np.einsum("nk,nkj->nj", bary, np.asarray(colors, np.float64)[np.asarray(faces)[face]])
    return {**yuv_psnr(got, truth), "points": float(len(pts))}


#: Rendered-view measure: views around the body (azimuths, degrees) at this elevation, image side.
VIEW_AZIMUTHS = tuple(range(0, 360, 45))
VIEW_ELEVATION_DEG = 10.0
VIEW_SIZE = 320
#: What a pixel that misses the body shows (the same in both images: only the body differs).
VIEW_BACKGROUND = (0.5, 0.5, 0.5)


def render_views(mesh: Mesh, bounds: tuple[np.ndarray, np.ndarray], up: str = "z", size: int = VIEW_SIZE,
                 azimuths: tuple[float, ...] = VIEW_AZIMUTHS, elevation_deg: float = VIEW_ELEVATION_DEG
                 ) -> np.ndarray:
    """The colour a camera sees of a coloured mesh, unlit, from views around it.

    Parameters
    ----------
    mesh
        A coloured mesh (per-vertex colour, or ``uv`` + ``texture``).
    bounds
        ``(lo (3,), hi (3,))`` the box every view frames (the same for the meshes compared).
    up, size, azimuths, elevation_deg
        Up axis, image side (pixels), the views' directions around the up axis and above the
        horizon (degrees); pinhole cameras of 30°, as :func:`pano4d.viz.render.render_mesh`.

    Returns
    -------
    ``(len(azimuths), size, size, 3) float32`` sRGB in [0, 1]; pixels missing the mesh are
    :data:`VIEW_BACKGROUND`.
    """
    from pano4d.ops.raycast import RayCaster
    from pano4d.pdm.camera import up_frame
    from pano4d.viz.render import look_at_rays

    lo, hi = (np.asarray(b, np.float64) for b in bounds)
    c = (lo + hi) / 2
    radius = 0.5 * float(np.linalg.norm(hi - lo))
    upv, a, b = up_frame(up)
    dist = radius / np.sin(np.deg2rad(30.0) / 2) * 1.05
    rc = RayCaster(np.asarray(mesh.vertices, np.float64), np.asarray(mesh.faces, np.int64))
    out = np.empty((len(azimuths), size, size, 3), np.float32)
    el = np.deg2rad(elevation_deg)
    for k, az in enumerate(np.deg2rad(np.asarray(azimuths, np.float64))):
        eye = c + dist * (np.cos(el) * (np.cos(az) * a + np.sin(az) * b) + np.sin(el) * upv)
        o, d = look_at_rays(eye, c, upv, size, size, 30.0)
        face, _, uv = rc.first_hit(o, d)
        img = np.empty((size * size, 3), np.float32)
        img[:] = VIEW_BACKGROUND
        hit = face >= 0
        if hit.any():
            bary = np.stack([1 - uv[hit, 0] - uv[hit, 1], uv[hit, 0], uv[hit, 1]], axis=1)
            img[hit] = surface_colors(mesh, face[hit], bary)
        out[k] = img.reshape(size, size, 3)
    return out


def rendered_psnr(decoded: Mesh, scan: Mesh, up: str = "z", size: int = VIEW_SIZE) -> dict[str, float]:
    """Y/U/V-PSNR (dB) of the decoded coloured frame against its scan, both rendered unlit from
    the same 8 views (:func:`render_views`, framed on the scan), over the pixels where either
    shows the body (a part one of them misses counts against it).

    Returns
    -------
    ``{"y", "u", "v"}`` dB, ``"pixels"`` (how many were compared), and ``"y_both"``: the Y-PSNR
    over the pixels where both show the body (the colour without the silhouettes' mismatch).
    """
    bounds = (np.asarray(scan.vertices).min(0), np.asarray(scan.vertices).max(0))
    got = render_views(decoded, bounds, up, size)
    want = render_views(scan, bounds, up, size)
    bg = np.float32(VIEW_BACKGROUND)
    a, b = np.abs(got - bg).sum(-1) > 0, np.abs(want - bg).sum(-1) > 0
    body, both = a | b, a & b
    return {**yuv_psnr(got[body], want[body]), "pixels": float(body.sum()),
            "y_both": yuv_psnr(got[both], want[both])["y"]}
