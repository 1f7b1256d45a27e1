"""Texture through the tracking: one atlas on the reference mesh, re-filled every frame.

A textured capture brings a fresh UV atlas with every frame: nothing in frame 8's image is
where it was in frame 7's, so a video codec finds no motion to exploit. The tracked mesh
has one connectivity for the whole segment, so it can have one atlas
(:func:`pano4d.ops.atlas.uv_atlas` on the reference frame): every texel then shows the same
point of the body in every frame, and the frames of that atlas form a video whose motion is
the lighting's, not the layout's (the property that makes texture video compress).

Every frame's atlas is filled from that frame's scan: each texel's point on the tracked
(or decoded) surface, its closest point on the scan, the scan's texture (or vertex colour)
there. Where a texel has no counterpart (its triangle has a vertex not seen in the frame:
a hole, a merged contact, :mod:`pano4d.track.color`; or the scan is farther than
``max_distance``), its colour comes from the same texel in the neighbouring frames where it
was seen (linear in time between the nearest two); a texel seen in no frame takes the
per-vertex colour of its triangle.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from pano4d.io.mesh import Mesh
from pano4d.ops.atlas import dequantize_uv, quantize_uv, texel_map, uv_atlas, uv_bits
from pano4d.ops.closest import ClosestPoint
from pano4d.ops.color import surface_colors
from pano4d.track.color import fill_unseen

#: The reference atlas's side, texels (a body's 1024^2 atlas has texels of about 1.5 mm).
ATLAS_SIZE = 1024
#: A texel counts as seen when its closest scan point lies within this distance, metres.
MAX_DISTANCE_M = 0.02
#: Texels filled in time per block (memory: frames x block x 3 x 4 bytes).
_BLOCK = 65_536


def reference_atlas(vertices: np.ndarray, faces: np.ndarray, size: int = ATLAS_SIZE) -> np.ndarray:
    """One atlas for a tracked segment: xatlas on its reference frame, UVs as stored.

    Parameters
    ----------
    vertices, faces
        ``(V, 3)`` the reference frame, metres; ``(F, 3)`` the tracked connectivity.
    size
        The atlas's side, texels.

    Returns
    -------
    ``(F, 3, 2) float32`` corner UVs, already on the bits a stream stores them with
    (:func:`pano4d.ops.atlas.uv_bits`: what a decoder reads, so the atlas is filled where the
    player looks it up).
    """
    bits = uv_bits(size)
    return dequantize_uv(quantize_uv(uv_atlas(vertices, faces, size), bits), bits)


@dataclass
class TrackedTexture:
    """The atlas frames of a tracked segment.

    Attributes
    ----------
    uv
        ``(F, 3, 2) float32`` the reference atlas's corner UVs (:func:`reference_atlas`).
    frames
        ``(N, S, S, 3) uint8`` one atlas image per frame, row 0 at the top (an ``np.memmap``
        when written to a file).
    seen
        ``(N,)`` share of the used texels that were seen in their own frame.
    """

    uv: np.ndarray
    frames: np.ndarray
    seen: np.ndarray

    @property
    def size(self) -> int:
        return int(self.frames.shape[1])


def transfer_texture(points: Callable[[int], np.ndarray] | np.ndarray, faces: np.ndarray, uv: np.ndarray,
                     frames: Callable[[int], Mesh], n_frames: int, vertex_seen: np.ndarray,
                     vertex_colors: np.ndarray, size: int = ATLAS_SIZE, max_distance: float = MAX_DISTANCE_M,
                     skip: tuple[int, ...] | list[int] = (), store: str | Path | None = None,
                     progress: bool = False) -> TrackedTexture:
    """Fill the reference atlas from every frame's scan (module docstring).

    Parameters
    ----------
    points
        ``(N, V, 3)`` the tracked (or decoded) vertices, metres, or a function of the frame
        index that returns frame ``n``'s ``(V, 3)``.
    faces
        ``(F, 3)`` the tracked connectivity.
    uv
        ``(F, 3, 2)`` the atlas (:func:`reference_atlas`).
    frames
        Frame ``n``'s scan (the mesh it was tracked with), coloured (texture or vertex colour).
    n_frames
        ``N``.
    vertex_seen
        ``(N, V) bool`` whether each vertex had a counterpart in its frame
        (:class:`~pano4d.track.color.TrackedColors`).
    vertex_colors
        ``(N, V, 3)`` sRGB in [0, 1], every vertex filled (texels seen in no frame use it).
    size
        The atlas's side, texels.
    max_distance
        When a texel's closest scan point counts as its counterpart, metres.
    skip
        Frames whose texture comes from their neighbours only.
    store
        A file for the ``(N, S, S, 3)`` frames (an ``np.memmap``: memory does not grow with
        the sequence); ``None`` keeps them in memory.
    progress
        A progress bar.

    Returns
    -------
    TrackedTexture
    """
    from tqdm import tqdm

    faces = np.asarray(faces, np.int64)
    tm = texel_map(uv, size)
    T = len(tm.face)
    get_points = points if callable(points) else (lambda n: points[n])
    shape = (n_frames, size, size, 3)
    out = (np.lib.format.open_memmap(str(store), mode="w+", dtype=np.uint8, shape=shape) if store is not None
           else np.zeros(shape, np.uint8))
    # the used texels' values of every frame, and whether each was seen, before the fill in time
    vals = (np.lib.format.open_memmap(str(store) + ".texels.npy", mode="w+", dtype=np.uint8, shape=(n_frames, T, 3))
            if store is not None else np.zeros((n_frames, T, 3), np.uint8))
    seen = np.zeros((n_frames, T), bool)
    tri_seen = np.asarray(vertex_seen, bool)[:, faces[tm.face]].all(axis=2)  # (N, T)
    skipped = {int(x) for x in skip}
    for n in tqdm(range(n_frames), desc="texture", unit="frame", disable=not progress):
        if n in skipped:
            continue
        scan = frames(n)
        p = tm.points(get_points(n), faces)
        f, b, _, dist = ClosestPoint(scan.vertices, scan.faces).query(p)
        vals[n] = np.rint(np.clip(surface_colors(scan, f, b), 0, 1) * 255).astype(np.uint8)
        seen[n] = tri_seen[n] & (dist <= max_distance)
    never = ~seen.any(axis=0)
    for lo in range(0, T, _BLOCK):
        sl = slice(lo, min(lo + _BLOCK, T))
        block = fill_unseen(vals[:, sl].astype(np.float32), seen[:, sl])
        nv = never[sl]
        if nv.any():  # seen in no frame: the triangle's per-vertex colour
            f = faces[tm.face[sl][nv]]
            w = tm.bary[sl][nv]
            for n in range(n_frames):
                block[n, nv] = 255.0 * np.einsum("tk,tkj->tj", w, np.asarray(vertex_colors[n], np.float64)[f])
        vals[:, sl] = np.rint(np.clip(block, 0, 255)).astype(np.uint8)
    for n in range(n_frames):
        out[n] = tm.image(np.asarray(vals[n]))
    if store is not None:
        out.flush()
        del vals
        Path(str(store) + ".texels.npy").unlink(missing_ok=True)
    return TrackedTexture(np.asarray(uv, np.float32), out, seen.mean(axis=1) if T else np.zeros(n_frames))

