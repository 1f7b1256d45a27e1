"""Pictures of visible failures: a tracked frame beside its scan, coloured by what a person sees."""

from __future__ import annotations

import numpy as np

from pano4d.eval.visible import CrumpleMeter, coverage
from pano4d.viz.render import image_grid, render_mesh

#: colour scale of distances: white at 0, red at this many metres and beyond
DISTANCE_SCALE = 0.02


def distance_colors(d: np.ndarray, scale: float = DISTANCE_SCALE) -> np.ndarray:
    """``(n, 3)`` RGB in ``[0, 1]``: light grey at 0 through orange to red at ``scale`` metres."""
    s = np.clip(np.nan_to_num(np.asarray(d, np.float64), nan=0.0) / scale, 0, 1)[:, None]
    grey = np.array([0.85, 0.86, 0.90])
    orange = np.array([1.0, 0.62, 0.15])
    red = np.array([0.85, 0.05, 0.05])
    lo = grey + (orange - grey) * np.clip(2 * s, 0, 1)
    return np.where(s < 0.5, lo, orange + (red - orange) * np.clip(2 * s - 1, 0, 1))


def failure_views(tracked: np.ndarray, faces: np.ndarray, rest: np.ndarray, scan_vertices: np.ndarray,
                  scan_faces: np.ndarray, up: str = "z", size: int = 220, label: str = "",
                  meter: CrumpleMeter | None = None):
    """Front and back of one frame: the tracked mesh with its crumpled triangles in red, and
    the scan coloured by each vertex's distance to the tracked surface (red: 2 cm or more).

    Parameters
    ----------
    tracked
        ``(V, 3)`` the tracked frame, metres.
    faces
        ``(F, 3)`` the reference's triangles.
    rest
        ``(V, 3)`` the reference's vertices (crumpling is measured against them).
    scan_vertices, scan_faces
        The frame's scan.
    meter
        A :class:`~pano4d.eval.visible.CrumpleMeter` of the reference (built when ``None``).

    Returns
    -------
    A ``PIL.Image``: four views (tracked front, scan front, tracked back, scan back).
    """
    meter = meter if meter is not None else CrumpleMeter(rest, faces)
    c = meter(tracked)
    bad = c.vertex_flags(faces, len(tracked)).astype(np.float64)
    tcol = distance_colors(bad * DISTANCE_SCALE)
    d = coverage(tracked, faces, scan_vertices, scan_faces).distance
    scol = distance_colors(d)
    both = np.concatenate([np.asarray(tracked, np.float64), np.asarray(scan_vertices, np.float64)])
    bounds = (both.min(0), both.max(0))
    ims, labs = [], []
    for az, side in ((0.0, "front"), (180.0, "back")):
        ims.append(render_mesh(tracked, faces, size, int(size * 1.5), azimuth_deg=az, colors=tcol, up=up,
                               bounds=bounds))
        labs.append(f"{label} tracked {side}: crumpled {100 * c.share:.2f} %")
        ims.append(render_mesh(scan_vertices, scan_faces, size, int(size * 1.5), azimuth_deg=az, colors=scol, up=up,
                               bounds=bounds))
        labs.append(f"scan {side}: farthest {1000 * np.nanmax(d):.0f} mm")
    return image_grid(ims, labs, columns=4)
