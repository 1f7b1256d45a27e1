"""Random segmentations of the template body (the classifiers' labels).

Each segmentation draws 10 random seed vertices, adds centres by farthest-point
sampling until there are ``K``, and gives every vertex the label of its nearest centre.
Distances are **geodesic** on the template surface (heat method, ``potpourri3d``); the
farthest-point loop keeps the running minimum distance and its argmin, so the Voronoi
assignment comes out of the same ``K`` solves. Every synthetic body shares the
template's vertices, so a segmentation carries exactly to every subject and pose; scans
get their labels through their ground truth.
"""

from __future__ import annotations

import numpy as np
from tqdm import tqdm


def fps_segmentation(vertices: np.ndarray, faces: np.ndarray, n_labels: int = 500, n_random: int = 10,
                     rng: np.random.Generator | None = None, solver=None) -> np.ndarray:
    """One segmentation by geodesic farthest-point sampling.

    Parameters
    ----------
    vertices
        ``(V, 3)`` template vertices, metres.
    faces
        ``(F, 3)`` triangles.
    n_labels
        ``K`` centres (``n_random <= K <= V``).
    n_random
        Centres drawn uniformly at random before farthest-point sampling.
    rng
        Random generator (seeded by the caller).
    solver
        A prebuilt ``potpourri3d.MeshHeatMethodDistanceSolver`` of this mesh.

    Returns
    -------
    ``(V,) int16`` label of every vertex, in ``[0, K)``; label ``k`` is centre ``k``.
    """
    import potpourri3d as pp3d

    V = len(vertices)
    if not 1 <= n_random <= n_labels <= V:
        raise ValueError(f"need 1 <= n_random <= n_labels <= V, got {n_random}, {n_labels}, {V}")
    rng = rng or np.random.default_rng(0)
    solver = solver or pp3d.MeshHeatMethodDistanceSolver(np.asarray(vertices, np.float64), np.asarray(faces, np.int64))
    centres = list(rng.choice(V, size=n_random, replace=False))
    best = np.full(V, np.inf)
    label = np.zeros(V, np.int64)
    for k, c in enumerate(centres):
        d = solver.compute_distance(int(c))
        closer = d < best
        best[closer] = d[closer]
        label[closer] = k
    while len(centres) < n_labels:
        c = int(np.argmax(best))
        d = solver.compute_distance(c)
        d[c] = 0.0
        closer = d < best
        best[closer] = d[closer]
        label[closer] = len(centres)
        centres.append(c)
    return label.astype(np.int16)


def make_segmentations(vertices: np.ndarray, faces: np.ndarray, n_segmentations: int = 8, n_labels: int = 500,
                       seed: int = 0, progress: bool = True) -> np.ndarray:
    """``M`` independent segmentations, ``(M, V) int16``, deterministic given ``seed``."""
    import potpourri3d as pp3d

    solver = pp3d.MeshHeatMethodDistanceSolver(np.asarray(vertices, np.float64), np.asarray(faces, np.int64))
    out = []
    for m in tqdm(range(n_segmentations), desc="segmentations", disable=not progress):
        rng = np.random.default_rng(np.random.SeedSequence(entropy=seed, spawn_key=(m,)))
        out.append(fps_segmentation(vertices, faces, n_labels, 10, rng, solver))
    return np.stack(out)
