"""Regular perspective depth maps from many viewpoints (the input of Wei et al. 2016).

The baseline the paper's self-evaluation compares PDMs against: ``P`` pinhole cameras
on a sphere of radius ``R = 2 r_b`` around the bounding-box centre, each looking at the
centre with a square ``H x H`` image whose field of view ``2 asin(r_b / R)`` just holds
the bounding sphere. Viewpoints: ``n_azimuths`` around the up axis times the elevations
given (Wei et al. used 144 views; the default is 24 azimuths x 6 elevations).

The result is a :class:`~pano4d.pdm.render.PDMStack` (same fields, same meaning per
pixel), so descriptors and matching treat both inputs alike.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pano4d.errors import InputError
from pano4d.io.mesh import validate_mesh
from pano4d.ops.raycast import RayCaster
from pano4d.pdm.camera import up_frame

#: Default elevations (degrees) of the 144 = 24 x 6 viewpoints.
DEFAULT_ELEVATIONS: tuple[float, ...] = (-30.0, -10.0, 10.0, 30.0, 50.0, 70.0)


@dataclass(frozen=True)
class PerspectiveCamera:
    """Pinhole cameras looking at a common centre.

    Attributes
    ----------
    center
        ``(3,)`` look-at point, metres.
    up
        ``"z"`` or ``"y"``.
    radius
        Camera distance ``R`` from the centre, metres.
    fov_deg
        Field of view (both directions), degrees.
    azimuths_deg, elevations_deg
        ``(P,)`` viewpoint of every view, degrees (azimuth 0 along the PDM's ``a`` axis).
    width, height
        Image size (square pixels).
    """

    center: np.ndarray
    up: str
    radius: float
    fov_deg: float
    azimuths_deg: np.ndarray
    elevations_deg: np.ndarray
    width: int
    height: int

    @property
    def n_views(self) -> int:
        return int(len(self.azimuths_deg))

    def rays(self) -> tuple[np.ndarray, np.ndarray]:
        """Origins ``(P, 3)`` and unit directions ``(P, H, W, 3)``."""
        u, a, b = up_frame(self.up)
        th = np.deg2rad(self.azimuths_deg)[:, None]
        ph = np.deg2rad(self.elevations_deg)[:, None]
        h = np.cos(th) * a + np.sin(th) * b
        o = self.center + self.radius * (np.cos(ph) * h + np.sin(ph) * u)
        f = (self.center - o) / self.radius
        right = np.cross(f, u)
        right /= np.linalg.norm(right, axis=1, keepdims=True)  # elevations stay below 90 degrees
        down = np.cross(f, right)
        tan_h = np.tan(np.deg2rad(self.fov_deg) / 2)
        ys = (2 * (np.arange(self.height) + 0.5) / self.height - 1) * tan_h
        xs = (2 * (np.arange(self.width) + 0.5) / self.width - 1) * tan_h * self.width / self.height
        d = (f[:, None, None, :] + ys[None, :, None, None] * down[:, None, None, :]
             + xs[None, None, :, None] * right[:, None, None, :])
        d /= np.linalg.norm(d, axis=-1, keepdims=True)
        return o, d

    def to_json(self) -> dict:
        return {"kind": "perspective", "center": [float(x) for x in self.center], "up": self.up,
                "radius": self.radius, "fov_deg": self.fov_deg,
                "azimuths_deg": [float(x) for x in self.azimuths_deg],
                "elevations_deg": [float(x) for x in self.elevations_deg], "width": self.width,
                "height": self.height}


def viewpoints(n_azimuths: int = 24, elevations: tuple[float, ...] = DEFAULT_ELEVATIONS) -> tuple[np.ndarray, np.ndarray]:
    """``(P,)`` azimuths and elevations (degrees) of the regular view grid, ``P = n_azimuths * len(elevations)``."""
    az = (np.arange(n_azimuths) + 0.5) * 360.0 / n_azimuths
    A, E = np.meshgrid(az, np.asarray(elevations, np.float64))
    return A.ravel(), E.ravel()


def render_perspective(vertices: np.ndarray, faces: np.ndarray, azimuths_deg: np.ndarray | None = None,
                       elevations_deg: np.ndarray | None = None, size: int = 96, up: str = "z",
                       caster: RayCaster | None = None):
    """Render perspective depth maps of a mesh from viewpoints around it.

    Parameters
    ----------
    vertices
        ``(V, 3)`` positions, metres.
    faces
        ``(F, 3)`` triangles.
    azimuths_deg, elevations_deg
        ``(P,)`` viewpoints, degrees; the 144-view grid of :func:`viewpoints` by default.
    size
        Image side ``H = W`` (>= 8).
    up
        ``"z"`` or ``"y"``.
    caster
        A prebuilt :class:`~pano4d.ops.raycast.RayCaster` of this mesh.

    Returns
    -------
    PDMStack
        ``(P, H, W)`` maps; ``camera`` is a :class:`PerspectiveCamera`.
    """
    from pano4d.pdm.render import PDMStack

    v, f = validate_mesh(vertices, faces, check_units=False)
    if int(size) < 8:
        raise InputError(f"image size must be >= 8, got {size}")
    if azimuths_deg is None or elevations_deg is None:
        azimuths_deg, elevations_deg = viewpoints()
    az = np.asarray(azimuths_deg, np.float64).reshape(-1)
    el = np.asarray(elevations_deg, np.float64).reshape(-1)
    if az.shape != el.shape or az.size == 0:
        raise InputError("azimuths and elevations must be non-empty and of one length")
    if np.any(np.abs(el) >= 90):
        raise InputError("elevations must lie in (-90, 90) degrees")
    c = (v.min(0) + v.max(0)) / 2
    r_b = float(np.max(np.linalg.norm(v - c, axis=1)))
    if r_b <= 1e-12:
        raise InputError("degenerate bounding sphere (radius 0)")
    R = 2.0 * r_b
    cam = PerspectiveCamera(c, up, R, float(np.degrees(2 * np.arcsin(r_b / R))), az, el, int(size), int(size))
    o, d = cam.rays()
    P, H, W = cam.n_views, cam.height, cam.width
    rc = caster or RayCaster(v, f)
    origins = np.broadcast_to(o[:, None, None, :], d.shape).reshape(-1, 3)
    face, t, uv = rc.first_hit(origins, d.reshape(-1, 3))
    hit = face >= 0
    bary = np.zeros((face.size, 3), np.float32)
    bary[hit, 0] = 1 - uv[hit, 0] - uv[hit, 1]
    bary[hit, 1:] = uv[hit]
    vert = np.full(face.size, -1, np.int32)
    vert[hit] = f[face[hit], np.argmax(bary[hit], axis=1)]
    depth = np.where(hit, t, 0).astype(np.float32)
    points = np.zeros((face.size, 3), np.float32)
    points[hit] = origins[hit] + t[hit, None] * d.reshape(-1, 3)[hit]
    shp = (P, H, W)
    return PDMStack(depth.reshape(shp), face.reshape(shp).astype(np.int32), bary.reshape(*shp, 3),
                    vert.reshape(shp), points.reshape(*shp, 3), cam)
