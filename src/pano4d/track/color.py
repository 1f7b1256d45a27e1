"""Colour through the tracking: each tracked vertex takes, in every frame, the colour of the
scan at its surface point.

The tracker ties every vertex of the reference mesh to a point of every frame's surface
(``Tracked.frame_face``, ``Tracked.frame_bary``). The colour there is the scan's: its vertex
colours interpolated barycentrically, or its texture looked up through its UVs
(:func:`pano4d.ops.color.surface_colors`), whatever atlas the frame came with.

Where a vertex has no counterpart in a frame (a hole, a merged contact, a part the tracking
flags: low confidence, an outlier, or the surface point far from the tracked vertex), the
scan's colour there belongs to another surface; the vertex's colour then comes from the
neighbouring frames where it was seen (linear in time between the nearest two, or the
nearest one at the ends). A vertex never seen takes the colour of the nearest vertex seen
in that frame.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy.spatial import cKDTree

from pano4d.io.mesh import Mesh, load_mesh
from pano4d.ops.closest import ClosestPoint, barycentric_to_points
from pano4d.ops.color import (
    FIT_PRIOR_WEIGHT,
    FIT_SAMPLES_PER_VERTEX,
    fit_vertex_colors,
    surface_colors,
    surface_samples,
)
from pano4d.track.tracker import Tracked

#: A tracked vertex counts as seen in a frame when its confidence is at least this ...
MIN_CONFIDENCE = 0.5
#: ... and its surface point lies within this distance of it, metres.
MAX_DISTANCE_M = 0.005


@dataclass
class TrackedColors:
    """Per-vertex colour of a tracked sequence.

    Attributes
    ----------
    colors
        ``(N, V, 3) float32`` sRGB in [0, 1], one colour per tracked vertex and frame.
    seen
        ``(N, V) bool``: the colour is the frame's own at the vertex's surface point (else it
        was filled from the neighbouring frames, or from a neighbouring vertex).
    kind
        ``"vertex"`` or ``"texture"``: what the input frames carried.
    """

    colors: np.ndarray
    seen: np.ndarray
    kind: str

    @property
    def filled_share(self) -> float:
        """Share of (frame, vertex) colours not seen in their frame."""
        return float(1.0 - self.seen.mean())


def fill_unseen(colors: np.ndarray, seen: np.ndarray, points: np.ndarray | None = None) -> np.ndarray:
    """Fill the colours not seen in their frame from the same vertex's nearest frames.

    Parameters
    ----------
    colors
        ``(N, V, C)`` values (anything where ``seen`` is false).
    seen
        ``(N, V) bool``.
    points
        ``(N, V, 3)`` vertex positions, for vertices seen in no frame (they take the nearest
        seen vertex's value in each frame); without it they keep the mean seen value.

    Returns
    -------
    ``(N, V, C)`` float32: seen values unchanged, unseen ones linear in time between the
    vertex's nearest seen frames before and after (the nearest one at the ends).
    """
    c = np.asarray(colors, np.float32).copy()
    s = np.asarray(seen, bool)
    N, V = s.shape
    t = np.arange(N)
    # index of the last seen frame at or before n, and of the first at or after n, per vertex
    prev = np.where(s, t[:, None], -1)
    np.maximum.accumulate(prev, axis=0, out=prev)
    nxt = np.where(s, t[:, None], N)
    nxt = np.minimum.accumulate(nxt[::-1], axis=0)[::-1]
    cols = np.broadcast_to(np.arange(V), (N, V))
    has_p, has_n = prev >= 0, nxt < N
    p = np.clip(prev, 0, N - 1)
    q = np.clip(nxt, 0, N - 1)
    w = np.where(has_p & has_n, (t[:, None] - p) / np.maximum(q - p, 1), np.where(has_n, 1.0, 0.0))
    fill = c[p, cols] * (1 - w[..., None]) + c[q, cols] * w[..., None]
    hole = ~s & (has_p | has_n)
    c[hole] = fill[hole]
    never = ~s.any(axis=0)
    if never.any():
        ok = np.flatnonzero(~never)
        if len(ok) == 0:
            c[:] = 0.5
        elif points is None:
            c[:, never] = c[:, ok].mean(axis=1, keepdims=True)
        else:
            for n in range(N):
                _, j = cKDTree(points[n, ok]).query(points[n, never])
                c[n, never] = c[n, ok[j]]
    return c


def frame_reader(frames: Sequence[str | os.PathLike[str] | Mesh] | Callable[[int], Mesh], n: int
                 ) -> Callable[[int], Mesh]:
    """Frame ``i`` of a tracked sequence's input, read when asked (one at a time: memory
    does not grow with the sequence).

    Parameters
    ----------
    frames
        ``n`` paths or meshes in order, or a function of the frame index (returned as it is).
    n
        The tracked sequence's frame count.

    Raises
    ------
    ValueError
        ``frames`` is a sequence of another length.
    """
    if callable(frames):
        return frames
    if len(frames) != n:
        raise ValueError(f"{len(frames)} frames for a tracked sequence of {n}")
    items = list(frames)

    def get(i: int) -> Mesh:
        return items[i] if isinstance(items[i], Mesh) else load_mesh(Path(items[i]), check_units=False)

    return get


def transfer_colors(tracked: Tracked, frames: Sequence[str | os.PathLike[str] | Mesh] | Callable[[int], Mesh],
                    min_confidence: float = MIN_CONFIDENCE, max_distance: float = MAX_DISTANCE_M,
                    progress: bool = False, skip: Sequence[int] = (), at: np.ndarray | None = None,
                    seen: np.ndarray | None = None, fit: bool = False,
                    fit_prior_weight: float = FIT_PRIOR_WEIGHT, subdivide: bool = False) -> TrackedColors:
    """The scans' colours carried by the tracked vertices (module docstring).

    Parameters
    ----------
    tracked
        The tracked sequence (``N`` frames, ``V`` vertices).
    frames
        The ``N`` input frames, in order: paths (read one at a time, so memory does not
        grow with the sequence), meshes, or a function of the frame index; each must have
        the vertices and faces it was tracked with, and colour.
    min_confidence, max_distance
        When a vertex counts as seen in a frame.
    progress
        A progress bar.
    skip
        Frames whose colour comes from their neighbours only (e.g. a frame simplified before
        tracking, whose surface points are not on the file's triangles).
    at
        ``(N, V, 3)`` where to sample instead of the tracked surface points: each point's
        closest point on its frame's scan (the codec samples at the *decoded* vertices, so a
        player shows each colour where it puts the vertex; the tracked and the decoded
        positions differ by the geometry's coding error).
    seen
        ``(N, V) bool`` to combine with the test above (e.g. the tracked transfer's ``seen``).
    fit
        Instead of the scan's colour at each vertex's point, the least-squares fit of the
        vertex colours to the scan's colour over its area
        (:func:`pano4d.ops.color.fit_vertex_colors`, :data:`~pano4d.ops.color.FIT_SAMPLES_PER_VERTEX`
        samples per scan vertex, those within ``max_distance`` of the tracked surface): the
        colours whose interpolation over the tracked (or ``at``) triangles is closest to the
        scan's. Unseen vertices are filled from other frames as without it.
    fit_prior_weight
        The fit's pull towards the point-sampled colour
        (:data:`~pano4d.ops.color.FIT_PRIOR_WEIGHT`).
    subdivide
        With ``at``: colour the mesh subdivided once instead (:mod:`pano4d.ops.subdivide`: the
        ``V`` vertices, then the ``E`` edge midpoints), four times the points (``bench/color.py``
        measures what that would give; the stream carries one colour per vertex). A midpoint
        counts as seen where both its ends do and its own surface point is near.

    Returns
    -------
    TrackedColors
        ``(N, V, 3)`` colours (``(N, V + E, 3)`` with ``subdivide``).

    Raises
    ------
    ValueError
        A frame without colour, or with other vertices than the tracked one.
    """
    from tqdm import tqdm

    N, V = tracked.n_frames, tracked.n_vertices
    get = frame_reader(frames, N)
    faces, conf, outlier = tracked.faces, tracked.confidence, tracked.outlier
    if subdivide:
        from pano4d.ops.subdivide import mesh_edges, subdivide_faces, subdivide_values

        if at is None:
            raise ValueError("subdivide needs at= (the positions to subdivide)")
        edges, face_edges = mesh_edges(tracked.faces)
        faces = subdivide_faces(tracked.faces, V, face_edges)
        at = subdivide_values(np.asarray(at), edges)
        conf = np.concatenate([conf, np.minimum(conf[:, edges[:, 0]], conf[:, edges[:, 1]])], axis=1)
        outlier = np.concatenate([outlier, outlier[:, edges[:, 0]] | outlier[:, edges[:, 1]]], axis=1)
        if seen is not None:
            seen = np.asarray(seen, bool)
            seen = np.concatenate([seen, seen[:, edges[:, 0]] & seen[:, edges[:, 1]]], axis=1)
        V += len(edges)
    colors = np.zeros((N, V, 3), np.float32)
    ok = np.zeros((N, V), bool)
    kinds = set()
    skipped = set(int(x) for x in skip)
    for n in tqdm(range(N), desc="colour", unit="frame", disable=not progress):
        if n in skipped:
            continue
        m = get(n)
        if m.color_kind is None:
            raise ValueError(f"{m.name or f'frame {n}'}: no colour")
        f = tracked.frame_face[n].astype(np.int64)
        if f.max(initial=-1) >= m.n_faces:
            raise ValueError(f"{m.name or f'frame {n}'}: {m.n_faces} faces, not the frame that was tracked")
        kinds.add(m.color_kind)
        if at is None:
            b = tracked.frame_bary[n].astype(np.float64)
            pts = barycentric_to_points(m.vertices, m.faces, f, b)
            dist = np.linalg.norm(pts - tracked.vertices[n], axis=1)
        else:
            f, b, _, dist = ClosestPoint(m.vertices, m.faces).query(np.asarray(at[n], np.float64))
        colors[n] = surface_colors(m, f, b)
        if fit:
            pts, cols = surface_samples(m, FIT_SAMPLES_PER_VERTEX * m.n_vertices, seed=n)
            colors[n] = fit_vertex_colors(tracked.vertices[n] if at is None else at[n], faces, pts, cols,
                                          colors[n], prior_weight=fit_prior_weight, max_distance=max_distance)
        ok[n] = (conf[n] >= min_confidence) & ~outlier[n] & (dist <= max_distance)
    if seen is not None:
        ok &= np.asarray(seen, bool)
    filled = fill_unseen(colors, ok, tracked.vertices if at is None else at)
    return TrackedColors(filled, ok, "texture" if "texture" in kinds else "vertex")
