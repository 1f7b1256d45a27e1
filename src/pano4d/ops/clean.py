"""Mesh clean-up before a mesh becomes the tracked one: needle triangles collapsed.

A marching-cubes or Poisson scan has needle triangles: a vertex that landed a fraction of a
millimetre from its neighbour (next to a grid corner) gives triangles of near-zero area whose
shape flips when either end moves a hair. As the reference, such a mesh passes them to every
tracked frame, where they show as specks in shading and count as crumpled: on the six
motions of ``bench/track.py`` 3.7-4.2 % of the references' triangles had a quality under 0.1,
and they were 48-67 % of the worst frame's crumpled triangles (``bench/track_worst.py``).
Collapsing the reference's edges shorter than a tenth of both its median edge and the longest
edge of their two triangles, each onto one of its two ends, removes 6-7 % of the vertices
there and leaves 0.8-0.9 % of the triangles under quality 0.1; tracked again, the worst
frame's crumpled share fell on all six motions (0.16-0.47 % -> 0.09-0.42 %, ``docs/track.md``
Results).

Written here because the libraries at hand do not offer it: trimesh has no edge collapse, and
``fast_simplification`` (quadric decimation) moves the vertices it keeps and aims at a vertex
count, where this keeps every kept vertex exactly where the scan has it (so it is still the
scan's vertex, with the scan's ground truth and colour) and touches only degenerate edges.
"""

from __future__ import annotations

import numpy as np

#: an edge shorter than this times the mesh's median edge length and the longest edge of its
#: triangles is collapsed
COLLAPSE_RATIO = 0.1
#: a triangle around the collapse whose normal would turn by more than 60 degrees (cosine
#: under this) blocks it: no collapse folds the surface
MIN_NORMAL_COS = 0.5


def collapse_short_edges(vertices: np.ndarray, faces: np.ndarray, ratio: float = COLLAPSE_RATIO,
                         min_cos: float = MIN_NORMAL_COS) -> tuple[np.ndarray, np.ndarray]:
    """Collapse the needle edges (shorter than ``ratio`` times both the median edge and the longest
    edge of their two triangles) onto one of their ends.

    Shortest edges first; an edge is collapsed only where the mesh stays a manifold of the same
    topology (an interior edge of exactly two triangles whose ends share exactly two neighbours,
    neither end on a boundary) and no triangle around it turns by more than ``arccos(min_cos)``
    or loses its area. Of the two ends the one that turns its triangles least stays, where it
    is: kept vertices do not move.

    Parameters
    ----------
    vertices
        ``(V, 3)`` positions, metres.
    faces
        ``(F, 3)`` triangles.
    ratio
        Edges shorter than ``ratio`` times the smaller of the median edge length and the longest
        edge of their triangles are collapsed (``0``: none): a dense region of well-shaped small
        triangles keeps its detail.
    min_cos
        Least cosine between a surrounding triangle's normal before and after a collapse.

    Returns
    -------
    kept
        ``(V',) int64`` the vertices kept, increasing indices into ``vertices``.
    faces
        ``(F', 3) int64`` the triangles, indexing ``vertices[kept]`` (``F - F' = 2 (V - V')``).
    """
    v = np.asarray(vertices, np.float64)
    f = np.array(faces, np.int64)
    if ratio <= 0 or len(f) < 8:
        return np.arange(len(v), dtype=np.int64), f
    e = np.sort(np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]]), axis=1)
    edges, inverse, count = np.unique(e, axis=0, return_inverse=True, return_counts=True)
    length = np.linalg.norm(v[edges[:, 0]] - v[edges[:, 1]], axis=1)
    # the longest edge of the triangles on each edge: a needle's short edge is a small part of it
    longest = np.zeros(len(edges))
    np.maximum.at(longest, inverse.ravel(), np.tile(length[inverse.ravel()].reshape(3, -1).max(axis=0), 3))
    median = float(np.median(length))
    tiny = 1e-3 * median**2  # twice a triangle's area under which its normal means nothing
    boundary = np.zeros(len(v), bool)
    boundary[edges[count != 2].ravel()] = True  # open (and non-manifold) edges' ends stay
    cand = np.flatnonzero((length < ratio * np.minimum(longest, median)) & (count == 2) & ~boundary[edges].any(axis=1))
    if not len(cand):
        return np.arange(len(v), dtype=np.int64), f
    cand = cand[np.argsort(length[cand], kind="stable")]
    # vertex -> its triangles (sets: a collapse moves a few between vertices)
    vf: list[set[int]] = [set() for _ in range(len(v))]
    for i, t in enumerate(f.tolist()):
        for x in t:
            vf[x].add(i)

    def ring(x: int) -> set[int]:
        out = {int(y) for i in vf[x] for y in f[i]}
        out.discard(x)
        return out

    def normal(t: np.ndarray) -> np.ndarray:
        p = v[t]
        return np.cross(p[1] - p[0], p[2] - p[0])

    alive = np.ones(len(f), bool)
    gone = np.zeros(len(v), bool)
    for k in cand:
        a, b = int(edges[k, 0]), int(edges[k, 1])
        if gone[a] or gone[b]:
            continue
        shared = vf[a] & vf[b]
        ra, rb = ring(a), ring(b)
        if len(shared) != 2 or len(ra & rb) != 2 or len(ra) < 4 or len(rb) < 4:
            continue  # not an interior edge of a manifold, or a collapse would change the topology
        best = None
        for keep, rem in ((a, b), (b, a)):
            worst = 1.0
            for i in vf[rem] - shared:
                n0 = normal(f[i])
                n1 = normal(np.where(f[i] == rem, keep, f[i]))
                l0, l1 = float(np.linalg.norm(n0)), float(np.linalg.norm(n1))
                if l1 <= 0:
                    worst = -1.0  # it would lose its area
                elif l0 > tiny:  # a needle's own normal says nothing of the surface
                    worst = min(worst, float(n0 @ n1) / (l0 * l1))
            if worst >= min_cos and (best is None or worst > best[0]):
                best = (worst, keep, rem)
        if best is None:
            continue
        _, keep, rem = best
        for i in shared:
            alive[i] = False
            for y in f[i]:
                vf[int(y)].discard(i)
        for i in vf[rem]:
            f[i][f[i] == rem] = keep
            vf[keep].add(i)
        vf[rem] = set()
        gone[rem] = True
    kept = np.flatnonzero(~gone).astype(np.int64)
    remap = np.full(len(v), -1, np.int64)
    remap[kept] = np.arange(len(kept))
    return kept, remap[f[alive]]


__all__ = ["COLLAPSE_RATIO", "MIN_NORMAL_COS", "collapse_short_edges"]
