"""Pictures of a correspondence: the source coloured by position, the target through the map."""

from __future__ import annotations

import os

import numpy as np

from pano4d.ops.graph import propagate


def map_colors(source_vertices: np.ndarray, target_vertices: np.ndarray, target_faces: np.ndarray,
               target_vertex: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Colours for a side-by-side check of a map.

    The source is coloured by position (x, y, z scaled to its bounding box -> R, G, B);
    each target vertex takes the mean colour of the source vertices mapped to it, and
    target vertices nothing maps to take their nearest coloured neighbour's.

    Returns
    -------
    source_colors : ``(V_s, 3) uint8``; target_colors : ``(V_t, 3) uint8``.
    """
    sv = np.asarray(source_vertices, np.float64)
    lo, hi = sv.min(0), sv.max(0)
    sc = (sv - lo) / np.maximum(hi - lo, 1e-12)
    sc = 0.15 + 0.8 * sc
    Vt = len(target_vertices)
    acc = np.zeros((Vt, 3))
    np.add.at(acc, target_vertex, sc)
    cnt = np.bincount(target_vertex, minlength=Vt)
    hit = cnt > 0
    acc[hit] /= cnt[hit, None]
    tc = propagate(acc, hit, np.asarray(target_vertices, np.float64), target_faces)
    return (255 * sc).astype(np.uint8), (255 * np.clip(tc, 0, 1)).astype(np.uint8)


def save_match_figure(path: str | os.PathLike[str], source_vertices: np.ndarray, source_faces: np.ndarray,
                      target_vertices: np.ndarray, target_faces: np.ndarray, target_vertex: np.ndarray,
                      up: str = "z", title: str = "") -> None:
    """Front and back views of the source (coloured by position) and of the target coloured
    through the map (:func:`map_colors`), one PNG. Meshes ``(V, 3)`` / ``(F, 3)``,
    ``target_vertex (V_s,)`` the map."""
    from pano4d.viz.render import image_grid, render_mesh, save_png

    sc, tc = map_colors(source_vertices, target_vertices, target_faces, target_vertex)
    ims, labels = [], []
    for az, side in ((0.0, "front"), (180.0, "back")):
        for (v, f), col, who in (((source_vertices, source_faces), sc, "source"),
                                 ((target_vertices, target_faces), tc, "target via map")):
            ims.append(render_mesh(v, f, colors=col / 255.0, azimuth_deg=az, up=up))
            labels.append(f"{who}, {side}")
    save_png(path, image_grid(ims, labels, columns=4, title=title))
