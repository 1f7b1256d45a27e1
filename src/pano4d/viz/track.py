"""Pictures of a tracked sequence: the reference's fixed texture carried through the frames."""

from __future__ import annotations

import os
from collections.abc import Sequence

import numpy as np

from pano4d.viz.render import image_grid, render_mesh, save_png


def reference_texture(vertices: np.ndarray, cell: float = 0.08) -> np.ndarray:
    """A fixed colour per reference vertex: hue from position, modulated by a 3-D checker.

    Parameters
    ----------
    vertices
        ``(V, 3)`` reference positions, metres.
    cell
        Checker cell size, metres (sliding by a fraction of a cell is visible).

    Returns
    -------
    ``(V, 3) float64`` RGB in ``[0, 1]``.
    """
    v = np.asarray(vertices, np.float64)
    lo, hi = v.min(0), v.max(0)
    base = 0.2 + 0.7 * (v - lo) / np.maximum(hi - lo, 1e-12)
    checker = (np.floor((v - lo) / cell).astype(np.int64).sum(1) % 2).astype(np.float64)
    return np.clip(base * (0.55 + 0.45 * checker[:, None]), 0, 1)


def track_strip(frames: np.ndarray, faces: np.ndarray, colors: np.ndarray, indices: Sequence[int] | None = None,
                up: str = "z", labels: Sequence[str] | None = None, title: str | None = None, size: int = 180):
    """A strip of tracked frames, front (top row) and side (bottom row), coloured by ``colors``.

    Parameters
    ----------
    frames
        ``(N, V, 3)`` tracked positions.
    faces
        ``(F, 3)`` reference triangles.
    colors
        ``(V, 3)`` RGB in ``[0, 1]`` (:func:`reference_texture`).
    indices
        Frames to show (default: up to 8, evenly spread).

    Returns
    -------
    A ``PIL.Image``.
    """
    N = len(frames)
    idx = list(indices) if indices is not None else sorted(set(np.linspace(0, N - 1, min(8, N)).round().astype(int)))
    allv = np.asarray(frames[idx], np.float64).reshape(-1, 3)
    bounds = (allv.min(0), allv.max(0))
    ims, labs = [], []
    for az, side in ((0.0, "front"), (90.0, "side")):
        for n in idx:
            ims.append(render_mesh(frames[n], faces, size, int(size * 1.5), azimuth_deg=az, colors=colors, up=up,
                                   bounds=bounds))
            labs.append(f"{labels[n] if labels else n} {side}")
    return image_grid(ims, labs, columns=len(idx), title=title)


def save_track_strip(path: str | os.PathLike[str], frames: np.ndarray, faces: np.ndarray, reference: int,
                     up: str = "z", labels: Sequence[str] | None = None, title: str | None = None) -> None:
    """:func:`track_strip` with the reference frame's :func:`reference_texture`, written as PNG."""
    save_png(path, track_strip(frames, faces, reference_texture(frames[reference]), up=up, labels=labels,
                               title=title))
