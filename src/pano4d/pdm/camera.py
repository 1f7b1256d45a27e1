"""The concentric-mosaic camera of a panoramic depth map (PDM): the geometry contract.

Centre ``c``: the mesh's bounding-box centre unless given. Up axis ``u``: ``z`` (default)
or ``y``. Azimuth 0 points along ``a`` and grows toward ``b``: for up=z ``a=-Y, b=+X``,
for up=y ``a=+Z, b=+X`` (azimuth 0 sees the front of a body facing -Y, resp. +Z).

``r_b`` is the largest distance from ``c`` to a vertex; the camera circle has radius
``R`` (default ``2 r_b``) and the vertical field of view is ``fov`` (default
``2 asin(r_b / R)``, degrees).

PDM ``p`` has latitude ``phi_p``. Column ``k`` of ``W``: azimuth ``theta_k = 2 pi (k+0.5)/W``,
camera at ``o = c + R (cos phi (cos theta a + sin theta b) + sin phi u)``, optical axis
``f = (c - o) / R``. Row ``j`` of ``H`` (row 0 at the top): ray direction
``normalize(f + t_j v)`` with ``t_j = (2 (j+0.5)/H - 1) tan(fov/2)`` and ``v`` the unit
vector of ``-u`` projected orthogonally to ``f`` (image "down"); in closed form
``v = sin phi h(theta) - cos phi u`` with ``h(theta) = cos theta a + sin theta b``.
Depth is the distance from ``o`` to the first hit along the unit ray.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pano4d.errors import InputError

#: The paper's latitudes (degrees): 6 PDMs.
DEFAULT_LATITUDES: tuple[float, ...] = (10.0, 20.0, 30.0, 40.0, 50.0, 60.0)

_FRAMES = {
    "z": (np.array([0.0, 0.0, 1.0]), np.array([0.0, -1.0, 0.0]), np.array([1.0, 0.0, 0.0])),
    "y": (np.array([0.0, 1.0, 0.0]), np.array([0.0, 0.0, 1.0]), np.array([1.0, 0.0, 0.0])),
}


def up_frame(up: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(u, a, b)`` for an up axis: up, azimuth-0 direction, azimuth-90 direction."""
    if up not in _FRAMES:
        raise InputError(f"up must be 'z' or 'y', got {up!r}")
    return _FRAMES[up]


@dataclass(frozen=True)
class PDMCamera:
    """Camera parameters actually used for a PDM stack.

    Attributes
    ----------
    center
        ``(3,)`` centre ``c``, metres.
    up
        ``"z"`` or ``"y"``.
    radius
        Camera circle radius ``R``, metres.
    fov_deg
        Vertical field of view, degrees.
    latitudes_deg
        ``(P,)`` latitudes, degrees.
    width, height
        ``W`` columns (azimuths) and ``H`` rows.
    """

    center: np.ndarray
    up: str
    radius: float
    fov_deg: float
    latitudes_deg: np.ndarray
    width: int
    height: int

    @property
    def axes(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(u, a, b)``: up axis, azimuth-0 direction, azimuth-90 direction."""
        return up_frame(self.up)

    @property
    def n_views(self) -> int:
        return int(len(self.latitudes_deg))

    def azimuths(self) -> np.ndarray:
        """``(W,)`` column azimuths ``theta_k``, radians."""
        return 2 * np.pi * (np.arange(self.width) + 0.5) / self.width

    def row_slopes(self) -> np.ndarray:
        """``(H,)`` ``t_j`` of each row."""
        return (2 * (np.arange(self.height) + 0.5) / self.height - 1) * np.tan(np.deg2rad(self.fov_deg) / 2)

    def column_frames(self, p: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Per-column camera centres, optical axes and image-down vectors of PDM ``p``.

        Returns
        -------
        o, f, v : ``(W, 3)`` each.
        """
        u, a, b = self.axes
        th = self.azimuths()
        phi = np.deg2rad(self.latitudes_deg[p])
        h = np.cos(th)[:, None] * a + np.sin(th)[:, None] * b
        o = self.center + self.radius * (np.cos(phi) * h + np.sin(phi) * u)
        f = (self.center - o) / self.radius
        v = np.sin(phi) * h - np.cos(phi) * u
        return o, f, v

    def rays(self, p: int | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Ray origins and unit directions.

        Returns
        -------
        origins, directions : ``(P, H, W, 3)`` (or ``(H, W, 3)`` when ``p`` is given).
        """
        views = range(self.n_views) if p is None else [p]
        t = self.row_slopes()
        norm = np.sqrt(1.0 + t * t)  # |f + t v|, since f is orthogonal to v
        os_, ds = [], []
        for q in views:
            o, f, v = self.column_frames(q)
            d = (f[None, :, :] + t[:, None, None] * v[None, :, :]) / norm[:, None, None]
            os_.append(np.broadcast_to(o[None], d.shape))
            ds.append(d)
        if p is not None:
            return np.ascontiguousarray(os_[0]), ds[0]
        return np.stack(os_), np.stack(ds)

    def to_json(self) -> dict:
        return {"center": [float(x) for x in self.center], "up": self.up, "radius": self.radius,
                "fov_deg": self.fov_deg, "latitudes_deg": [float(x) for x in self.latitudes_deg],
                "width": self.width, "height": self.height}


def make_camera(vertices: np.ndarray, latitudes: tuple[float, ...] | list[float] | np.ndarray = DEFAULT_LATITUDES,
                width: int = 512, height: int = 512, radius: float | None = None, fov: float | None = None,
                center: np.ndarray | tuple[float, float, float] | None = None, up: str = "z") -> PDMCamera:
    """Resolve the PDM camera for a mesh (defaults per the contract above).

    Parameters
    ----------
    vertices
        ``(V, 3)`` mesh vertices, metres.
    latitudes
        Degrees, each in (-90, 90).
    width, height
        ``W, H >= 8``.
    radius
        Camera circle radius ``R`` (> ``r_b``); ``2 r_b`` by default.
    fov
        Vertical field of view in degrees, in (0, 180); ``2 asin(r_b / R)`` by default.
    center
        ``(3,)`` centre; the bounding-box centre by default.
    up
        ``"z"`` or ``"y"``.

    Raises
    ------
    InputError
        Invalid parameters or a degenerate (single-point) mesh.
    """
    v = np.asarray(vertices, np.float64)
    if v.ndim != 2 or v.shape[1] != 3 or len(v) == 0:
        raise InputError(f"expected vertices of shape (V, 3), got {v.shape}")
    if not np.all(np.isfinite(v)):
        raise InputError("vertices contain NaN or infinite coordinates")
    if up not in _FRAMES:
        raise InputError(f"up must be 'z' or 'y', got {up!r}")
    if int(width) < 8 or int(height) < 8:
        raise InputError(f"PDM width and height must be >= 8, got {width}x{height}")
    lat = np.asarray(latitudes, np.float64).reshape(-1)
    if lat.size == 0:
        raise InputError("at least one latitude is needed")
    if not np.all(np.isfinite(lat)) or np.any(np.abs(lat) >= 90):
        raise InputError(f"latitudes must lie in (-90, 90) degrees, got {lat.tolist()}")
    c = (v.min(0) + v.max(0)) / 2 if center is None else np.asarray(center, np.float64).reshape(3)
    if not np.all(np.isfinite(c)):
        raise InputError("center must be finite")
    extent = v.max(0) - v.min(0)
    if float(np.max(extent)) <= 1e-12:
        raise InputError("degenerate bounding box (all vertices coincide)")
    r_b = float(np.max(np.linalg.norm(v - c, axis=1)))
    if r_b <= 1e-12:
        raise InputError("degenerate bounding sphere (radius 0)")
    R = 2.0 * r_b if radius is None else float(radius)
    if not np.isfinite(R) or R <= r_b:
        raise InputError(f"camera radius {R:.4g} must exceed the bounding radius r_b = {r_b:.4g} (cameras outside the object)")
    fov_deg = float(np.degrees(2 * np.arcsin(r_b / R))) if fov is None else float(fov)
    if not np.isfinite(fov_deg) or not 0 < fov_deg < 180:
        raise InputError(f"fov must lie in (0, 180) degrees, got {fov_deg}")
    return PDMCamera(c, up, R, fov_deg, lat, int(width), int(height))
