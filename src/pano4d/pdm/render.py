"""Rendering PDM stacks and moving values between vertices and pixels."""

from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np

from pano4d.errors import InputError
from pano4d.io.mesh import validate_mesh
from pano4d.ops.raycast import RayCaster
from pano4d.pdm.camera import DEFAULT_LATITUDES, PDMCamera, make_camera

BACKENDS: tuple[str, ...] = ("raycast", "raster", "composing")


@dataclass(frozen=True)
class PDMStack:
    """The PDMs of one mesh.

    Attributes
    ----------
    depth
        ``(P, H, W) float32`` distance from the column's camera to the first hit, metres;
        0 for background.
    face
        ``(P, H, W) int32`` hit triangle, -1 for background.
    bary
        ``(P, H, W, 3) float32`` barycentric coordinates of the hit in that triangle
        (zeros for background).
    vertex
        ``(P, H, W) int32`` the hit triangle's corner nearest to the hit (largest
        barycentric), -1 for background.
    points
        ``(P, H, W, 3) float32`` the 3D hit point of every pixel (the paper's
        *Reproject*), metres; zeros for background.
    camera
        The camera parameters used.
    """

    depth: np.ndarray
    face: np.ndarray
    bary: np.ndarray
    vertex: np.ndarray
    points: np.ndarray
    camera: PDMCamera

    @property
    def mask(self) -> np.ndarray:
        """``(P, H, W) bool`` foreground."""
        return self.face >= 0

    @property
    def shape(self) -> tuple[int, int, int]:
        return tuple(self.depth.shape)  # type: ignore[return-value]


def save_stack(path: str | os.PathLike[str], stack: PDMStack) -> None:
    """Write a stack as ``.npz`` (atomically): the :class:`PDMStack` arrays ``depth``, ``face``,
    ``vertex``, ``bary`` and ``points`` as documented there; the camera's ``latitudes (P,)`` degrees,
    ``radius`` and ``fov`` (degrees), ``center (3,)`` and ``up`` (``"z"`` or ``"y"``)."""
    from pano4d._atomic import save_npz

    cam = stack.camera
    save_npz(path, depth=stack.depth, face=stack.face, vertex=stack.vertex, bary=stack.bary, points=stack.points,
             latitudes=np.asarray(cam.latitudes_deg, np.float32), radius=np.float64(cam.radius),
             fov=np.float64(cam.fov_deg), center=np.asarray(cam.center), up=np.array(cam.up))


def _ray_grid(cam: PDMCamera, dtype=np.float32) -> tuple[np.ndarray, np.ndarray]:
    """Origins ``(P, 1, W, 3)`` and unit directions ``(P, H, W, 3)``.

    ``|f + t v| = sqrt(1 + t^2)`` because ``f`` is orthogonal to ``v``, so normalising is
    one division per row.
    """
    t = cam.row_slopes()
    n = np.sqrt(1.0 + t * t)
    tn = (t / n).astype(dtype)[:, None, None]
    inv_n = (1.0 / n).astype(dtype)[:, None, None]
    P, H, W = cam.n_views, cam.height, cam.width
    o_all = np.empty((P, 1, W, 3), dtype)
    d_all = np.empty((P, H, W, 3), dtype)
    for p in range(P):
        o, f, v = cam.column_frames(p)
        o_all[p, 0] = o
        np.multiply(inv_n, f.astype(dtype)[None], out=d_all[p])
        d_all[p] += tn * v.astype(dtype)[None]
    return o_all, d_all


def _finish(faces: np.ndarray, cam: PDMCamera, face: np.ndarray, t: np.ndarray, u: np.ndarray, v: np.ndarray
            ) -> PDMStack:
    from pano4d.pdm.raster import finish_kernel

    P, H, W = face.shape
    frames = [cam.column_frames(p) for p in range(P)]
    oc = np.stack([fr[0] for fr in frames])
    fc = np.stack([fr[1] for fr in frames])
    vc = np.stack([fr[2] for fr in frames])
    tj = cam.row_slopes()
    nj = np.sqrt(1.0 + tj * tj)
    depth = np.empty((P, H, W), np.float32)  # every pixel is written by the kernel
    bary = np.empty((P, H, W, 3), np.float32)
    vert = np.empty((P, H, W), np.int32)
    points = np.empty((P, H, W, 3), np.float32)
    face = np.ascontiguousarray(face, np.int32)
    finish_kernel(np.ascontiguousarray(faces, np.int64), face, np.ascontiguousarray(t, np.float64),
                  np.ascontiguousarray(u, np.float64), np.ascontiguousarray(v, np.float64), oc, fc, vc, tj, nj,
                  depth, bary, vert, points)
    return PDMStack(depth, face, bary, vert, points, cam)


def _raycast(vertices: np.ndarray, faces: np.ndarray, cam: PDMCamera, caster: RayCaster | None = None):
    o, d = _ray_grid(cam)
    rc = caster or RayCaster(vertices, faces)
    face, t, uv = rc.first_hit(np.broadcast_to(o, d.shape).reshape(-1, 3), d.reshape(-1, 3))
    shp = (cam.n_views, cam.height, cam.width)
    return face.reshape(shp), t.reshape(shp), uv[:, 0].reshape(shp), uv[:, 1].reshape(shp)


def _composing(vertices: np.ndarray, faces: np.ndarray, cam: PDMCamera, image_width: int = 33):
    """Classic construction: one pinhole image per azimuth, keep its middle column."""
    if image_width % 2 == 0:
        raise ValueError("image_width must be odd so that the image has a middle column")
    rc = RayCaster(vertices, faces)
    t_rows = cam.row_slopes()
    tan_h = np.tan(np.deg2rad(cam.fov_deg) / 2)  # square pixels: same angular pitch across
    xs = (2 * (np.arange(image_width) + 0.5) / image_width - 1) * tan_h * image_width / cam.height
    mid = image_width // 2
    shp = (cam.n_views, cam.height, cam.width)
    face = np.empty(shp, np.int32)
    t = np.empty(shp)
    u = np.empty(shp)
    v = np.empty(shp)
    for p in range(cam.n_views):
        oc, fc, vc = cam.column_frames(p)
        # Unit pinhole directions (f + t v + x r) / sqrt(1 + t^2 + x^2), in the float32
        # arithmetic of the raycast backend (its middle column is bit-identical).
        n = np.sqrt(1.0 + t_rows[:, None] ** 2 + xs[None, :] ** 2)
        inv_n = (1.0 / n).astype(np.float32)[..., None]
        tn = (t_rows[:, None] / n).astype(np.float32)[..., None]
        xn = (xs[None, :] / n).astype(np.float32)[..., None]
        for k in range(cam.width):
            f, dn = fc[k].astype(np.float32), vc[k].astype(np.float32)
            r = np.cross(fc[k], -vc[k]).astype(np.float32)  # image right
            d = inv_n * f
            d += tn * dn
            d += xn * r
            fi, ti, uv = rc.first_hit(np.broadcast_to(oc[k].astype(np.float32), d.shape).reshape(-1, 3),
                                      d.reshape(-1, 3))
            fi = fi.reshape(cam.height, image_width)[:, mid]
            face[p, :, k] = fi
            t[p, :, k] = ti.reshape(cam.height, image_width)[:, mid]
            u[p, :, k] = uv[:, 0].reshape(cam.height, image_width)[:, mid]
            v[p, :, k] = uv[:, 1].reshape(cam.height, image_width)[:, mid]
    return face, t, u, v


def render_pdms(vertices: np.ndarray, faces: np.ndarray, latitudes=DEFAULT_LATITUDES, width: int = 512,
                height: int = 512, radius: float | None = None, fov: float | None = None,
                center: np.ndarray | None = None, up: str = "z", backend: str = "raycast",
                caster: RayCaster | None = None) -> PDMStack:
    """Render the panoramic depth maps of a mesh.

    Parameters
    ----------
    vertices
        ``(V, 3)`` positions, metres.
    faces
        ``(F, 3)`` triangles.
    latitudes
        ``(P,)`` camera-circle latitudes, degrees in (-90, 90); the paper's six by default.
    width, height
        ``W`` azimuth columns and ``H`` rows (>= 8).
    radius
        Camera circle radius ``R``; ``2 r_b`` by default.
    fov
        Vertical field of view, degrees; ``2 asin(r_b / R)`` by default.
    center
        ``(3,)`` centre; the bounding-box centre by default.
    up
        ``"z"`` (default) or ``"y"``.
    backend
        ``"raycast"`` (exact, Embree, the reference), ``"raster"`` (the paper's CM
        rasteriser, numba) or ``"composing"`` (one perspective image per column; slow,
        a test reference).
    caster
        A prebuilt :class:`~pano4d.ops.raycast.RayCaster` of this mesh (raycast only).

    Returns
    -------
    PDMStack
        ``P`` PDMs of ``H x W``; see :mod:`pano4d.pdm.camera` for the exact geometry.
    """
    if backend not in BACKENDS:
        raise InputError(f"unknown PDM backend {backend!r}; known: {', '.join(BACKENDS)}")
    v, f = validate_mesh(vertices, faces, check_units=False)
    cam = make_camera(v, latitudes, width, height, radius, fov, center, up)
    if backend == "raycast":
        res = _raycast(v, f, cam, caster)
    elif backend == "raster":
        from pano4d.pdm.raster import raster_first_hits

        res = raster_first_hits(v, f, cam)
    else:
        res = _composing(v, f, cam)
    return _finish(f, cam, *res)


# ------------------------------------------------------------------ vertices <-> pixels

def vertex_values_to_pixels(stack: PDMStack, values: np.ndarray, faces: np.ndarray | None = None,
                            mode: str = "nearest", background: float | int = -1) -> np.ndarray:
    """Per-vertex values as per-pixel maps.

    Parameters
    ----------
    stack
        The PDMs.
    values
        ``(V,)`` or ``(V, C)`` per-vertex values (labels, features, colours).
    faces
        ``(F, 3)`` triangles; needed for ``mode="interp"``.
    mode
        ``"nearest"``: the value of the pixel's nearest vertex (right for labels);
        ``"interp"``: barycentric interpolation over the hit triangle (smooth values).
    background
        Value of background pixels.

    Returns
    -------
    ``(P, H, W)`` or ``(P, H, W, C)`` maps, the dtype of ``values``.
    """
    vals = np.asarray(values)
    hit = stack.face >= 0
    if mode == "nearest":
        out = vals[np.where(hit, stack.vertex, 0)]
    elif mode == "interp":
        if faces is None:
            raise ValueError("mode='interp' needs the faces")
        tri = np.asarray(faces)[np.where(hit, stack.face, 0)]  # (P,H,W,3)
        w = stack.bary.astype(np.float64)
        vv = vals[tri]  # (P,H,W,3[,C])
        out = np.einsum("phwk,phwk...->phw...", w, vv).astype(np.result_type(vals.dtype, np.float32))
    else:
        raise ValueError(f"mode must be 'nearest' or 'interp', got {mode!r}")
    out = np.array(out)
    out[~hit] = background
    return out


def label_maps(stack: PDMStack, vertex_labels: np.ndarray) -> np.ndarray:
    """``(P, H, W) int32`` per-pixel labels from ``(V,)`` per-vertex labels (-1 background)."""
    return vertex_values_to_pixels(stack, np.asarray(vertex_labels).astype(np.int32), mode="nearest",
                                   background=-1).astype(np.int32)


def pixel_values_to_vertices(stack: PDMStack, pixel_values: np.ndarray, n_vertices: int
                             ) -> tuple[np.ndarray, np.ndarray]:
    """Average per-pixel values onto the vertex each pixel is nearest to.

    Parameters
    ----------
    pixel_values
        ``(P, H, W)`` or ``(P, H, W, C)``.
    n_vertices
        ``V``.

    Returns
    -------
    mean : ``(V,)`` or ``(V, C)`` float64 (NaN for vertices no pixel sees).
    count : ``(V,) int64`` number of pixels per vertex.
    """
    hit = stack.face >= 0
    idx = stack.vertex[hit].astype(np.int64)
    vals = np.asarray(pixel_values)[hit].astype(np.float64)
    count = np.bincount(idx, minlength=n_vertices)
    if vals.ndim == 1:
        s = np.bincount(idx, weights=vals, minlength=n_vertices)
    else:
        s = np.stack([np.bincount(idx, weights=vals[:, c], minlength=n_vertices) for c in range(vals.shape[1])], 1)
    with np.errstate(invalid="ignore", divide="ignore"):
        mean = s / (count if s.ndim == 1 else count[:, None])
    return mean, count


def visible_vertices(stack: PDMStack, n_vertices: int) -> np.ndarray:
    """``(V,) bool``: vertices that are the nearest corner of at least one pixel."""
    seen = np.zeros(n_vertices, bool)
    seen[stack.vertex[stack.face >= 0]] = True
    return seen


def visible_area_fraction(stack: PDMStack, vertices: np.ndarray, faces: np.ndarray, samples: int = 200_000,
                          seed: int = 0) -> float:
    """Fraction of the surface area seen by at least one PDM.

    Estimated by sampling ``samples`` area-uniform surface points and testing whether
    any PDM's ray toward that point hits it first (within 0.5 mm). Each point's test rays
    are the exact rays of the columns whose viewing plane contains it (near and far
    side), at the point's continuous row.
    """
    import trimesh

    tm = trimesh.Trimesh(vertices, faces, process=False)
    pts, _ = trimesh.sample.sample_surface(tm, samples, seed=seed)
    cam = stack.camera
    u, a, b = cam.axes
    rel = pts - cam.center
    alpha = np.arctan2(rel @ b, rel @ a)
    rc = RayCaster(vertices, faces)
    seen = np.zeros(len(pts), bool)
    half = np.tan(np.deg2rad(cam.fov_deg) / 2)
    for p in range(cam.n_views):
        phi = np.deg2rad(cam.latitudes_deg[p])
        for off in (0.0, np.pi):
            th = alpha + off
            h = np.cos(th)[:, None] * a + np.sin(th)[:, None] * b
            o = cam.center + cam.radius * (np.cos(phi) * h + np.sin(phi) * u)
            d = pts - o
            dist = np.linalg.norm(d, axis=1)
            d /= dist[:, None]
            f = (cam.center - o) / cam.radius
            vv = np.sin(phi) * h - np.cos(phi) * u
            t = np.einsum("ij,ij->i", d, vv) / np.einsum("ij,ij->i", d, f)
            in_fov = np.abs(t) <= half
            _, tt, _ = rc.first_hit(o, d)
            seen |= in_fov & (np.abs(tt - dist) < 5e-4)
    return float(seen.mean())
