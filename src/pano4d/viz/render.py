"""Pictures of meshes without a display: Embree ray casting with simple shading.

Used for the demo, the data documentation and reports. Perspective camera, Lambert
shading with a head light (smooth by default: area-weighted vertex normals,
:func:`pano4d.ops.normals.mesh_normals`, interpolated over each triangle, as the viewer's
three.js ``computeVertexNormals`` shades; a decoded stream's
collapsed triangles, whose face normals are noise, rendered there as dark specks), optional
per-vertex colours.
"""

from __future__ import annotations

import os
from collections.abc import Sequence

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from pano4d._atomic import atomic_path
from pano4d.ops.normals import mesh_normals
from pano4d.ops.raycast import RayCaster


def look_at_rays(eye: np.ndarray, target: np.ndarray, up: np.ndarray, width: int, height: int,
                 fov_deg: float) -> tuple[np.ndarray, np.ndarray]:
    """Pinhole rays ``(H*W, 3)`` origins and unit directions, row 0 at the top."""
    f = target - eye
    f = f / np.linalg.norm(f)
    r = np.cross(f, up)
    r /= np.linalg.norm(r)
    u = np.cross(r, f)
    t = np.tan(np.deg2rad(fov_deg) / 2)
    xs = (2 * (np.arange(width) + 0.5) / width - 1) * t * width / height
    ys = (1 - 2 * (np.arange(height) + 0.5) / height) * t
    d = f[None, None] + xs[None, :, None] * r[None, None] + ys[:, None, None] * u[None, None]
    d = d.reshape(-1, 3)
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    return np.broadcast_to(eye, d.shape).copy(), d


def render_mesh(vertices: np.ndarray, faces: np.ndarray, width: int = 240, height: int = 360,
                azimuth_deg: float = 0.0, elevation_deg: float = 10.0, colors: np.ndarray | None = None,
                up: str = "z", bounds: tuple[np.ndarray, np.ndarray] | None = None,
                background: tuple[int, int, int] = (255, 255, 255), smooth: bool = True) -> np.ndarray:
    """Shaded image of a mesh seen from the front (azimuth 0 looks at a body facing -Y).

    Parameters
    ----------
    vertices
        ``(V, 3)`` positions, metres.
    faces
        ``(F, 3)`` triangles.
    width, height
        Image size, pixels.
    azimuth_deg, elevation_deg
        Camera direction around the up axis (positive turns toward +X) and above the horizon.
    colors
        Optional ``(V, 3)`` per-vertex RGB in [0, 1], interpolated over triangles.
    up
        ``"z"`` or ``"y"``.
    bounds
        ``(lo (3,), hi (3,))`` box to frame (the mesh's bounding box by default); pass the
        same box for every frame of a sequence to keep the framing fixed.
    background
        RGB of the pixels no triangle covers.
    smooth
        Shade with area-weighted vertex normals interpolated over each triangle (as the
        viewer does); ``False``: each triangle's own normal (facets).

    Returns
    -------
    ``(H, W, 3) uint8`` RGB image.
    """
    v = np.asarray(vertices, np.float64)
    f = np.asarray(faces, np.int64)
    lo, hi = (v.min(0), v.max(0)) if bounds is None else bounds
    c = (lo + hi) / 2
    radius = 0.5 * float(np.linalg.norm(hi - lo))
    from pano4d.pdm.camera import up_frame

    upv, a, b = up_frame(up)
    az, el = np.deg2rad(azimuth_deg), np.deg2rad(elevation_deg)
    fov = 30.0
    dist = radius / np.sin(np.deg2rad(fov) / 2) * 1.05
    eye = c + dist * (np.cos(el) * (np.cos(az) * a + np.sin(az) * b) + np.sin(el) * upv)
    o, d = look_at_rays(eye, c, upv, width, height, fov)
    rc = RayCaster(v, f)
    face, t, uv = rc.first_hit(o, d)
    img = np.empty((height * width, 3), np.float64)
    img[:] = np.asarray(background, np.float64) / 255
    hit = face >= 0
    if hit.any():
        tri = v[f[face[hit]]]
        n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
        n /= np.linalg.norm(n, axis=1, keepdims=True) + 1e-12
        w = np.stack([1 - uv[hit, 0] - uv[hit, 1], uv[hit, 0], uv[hit, 1]], axis=1)  # barycentric, (H, 3)
        if smooth and len(f):
            vn = mesh_normals(v, f)[1][f[face[hit]]]  # (H, 3, 3)
            ns = np.einsum("ij,ijk->ik", w, vn)
            norm = np.linalg.norm(ns, axis=1, keepdims=True)
            ok = norm[:, 0] > 1e-6  # corners whose normals cancel keep the facet's
            n[ok] = ns[ok] / norm[ok]
        lam = np.abs(np.einsum("ij,ij->i", n, d[hit]))
        shade = 0.25 + 0.75 * lam
        if colors is None:
            base = np.array([0.78, 0.80, 0.86])[None]
        else:
            base = np.einsum("ij,ijk->ik", w, np.asarray(colors, np.float64)[f[face[hit]]])
        img[hit] = np.clip(base * shade[:, None], 0, 1)
    return (img.reshape(height, width, 3) * 255 + 0.5).astype(np.uint8)


def image_grid(images: Sequence[np.ndarray], labels: Sequence[str] | None = None, columns: int = 5,
               title: str | None = None, pad: int = 4) -> Image.Image:
    """Tile equally sized ``(H, W, 3) uint8`` images into one labelled picture (a label
    longer than its image is wide wraps onto more lines: never cut)."""
    import textwrap

    if not images:
        raise ValueError("no images to tile")
    h, w = images[0].shape[:2]
    cols = min(columns, len(images))
    rows = (len(images) + cols - 1) // cols
    wrapped = [textwrap.wrap(x, max(4, w // 6), break_on_hyphens=False) or [""] for x in labels] if labels else []
    label_h = 4 + 12 * max(len(x) for x in wrapped) if labels else 0
    title_h = 24 if title else 0
    canvas = Image.new("RGB", (cols * (w + pad) + pad, title_h + rows * (h + label_h + pad) + pad), "white")
    draw = ImageDraw.Draw(canvas)
    font = ImageFont.load_default()
    if title:
        draw.text((pad, 4), title, fill=(0, 0, 0), font=font)
    for k, im in enumerate(images):
        r, cidx = divmod(k, cols)
        x = pad + cidx * (w + pad)
        y = title_h + pad + r * (h + label_h + pad)
        canvas.paste(Image.fromarray(im), (x, y))
        if labels:
            draw.text((x + 2, y + h + 1), "\n".join(wrapped[k]), fill=(0, 0, 0), font=font, spacing=1)
    return canvas


def save_png(path: str | os.PathLike[str], image: Image.Image | np.ndarray) -> None:
    """Write a PNG atomically."""
    im = image if isinstance(image, Image.Image) else Image.fromarray(image)
    with atomic_path(path) as tmp:
        im.save(tmp, format="PNG", optimize=True)
