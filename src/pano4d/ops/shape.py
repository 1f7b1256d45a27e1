"""Correspondence-free shape signatures: how alike two frames' poses are before anything is matched.

The D2 shape distribution (Osada, Funkhouser, Chazelle and Dobkin, "Shape distributions",
ACM TOG 2002) is the distribution of the distance between two random points on a surface.
It does not change under rigid motions or re-meshing, and it needs no correspondence. Two
frames of one body whose limbs are placed alike have close distributions: an arm raised
moves mass from the short distances to the long ones. The tracker uses it to choose a
reference in the middle of the take's poses (:func:`pano4d.track.reference.choose_reference`).
"""

from __future__ import annotations

import numpy as np
import trimesh
from scipy.spatial.distance import cdist

#: Distances binned over ``[0, D2_RANGE_M]`` metres (a body with its arms overhead spans under 2.5 m).
D2_RANGE_M = 2.5
#: Number of bins.
D2_BINS = 100
#: Surface points drawn (half against half: ``(D2_SAMPLES / 2)^2`` pair distances).
D2_SAMPLES = 3000


def d2_distribution(vertices: np.ndarray, faces: np.ndarray, samples: int = D2_SAMPLES, seed: int = 0
                    ) -> np.ndarray:
    """The D2 shape distribution of a surface, as a cumulative distribution.

    Parameters
    ----------
    vertices
        ``(V, 3)`` positions, metres.
    faces
        ``(F, 3)`` triangles.
    samples
        Points drawn uniformly by area (``trimesh.sample.sample_surface``); the first half's
        distances to the second half are binned.
    seed
        Random seed of the points (the same surface always gives the same distribution).

    Returns
    -------
    ``(D2_BINS,) float64``: the share of point pairs closer than each bin's upper edge
    (``D2_RANGE_M / D2_BINS`` apart; pairs beyond the range count in no bin, so the last
    value is below 1 for a surface larger than the range). All zeros for a surface without area.
    """
    mesh = trimesh.Trimesh(np.asarray(vertices, np.float64), np.asarray(faces, np.int64), process=False)
    if not np.isfinite(mesh.area) or mesh.area <= 0 or samples < 2:
        return np.zeros(D2_BINS)
    pts, _ = trimesh.sample.sample_surface(mesh, int(samples), seed=seed)
    half = len(pts) // 2
    d = cdist(pts[:half], pts[half:2 * half])
    hist, _ = np.histogram(d, bins=D2_BINS, range=(0.0, D2_RANGE_M))
    return np.cumsum(hist) / float(d.size)


def d2_distance(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Earth mover's distance between D2 distributions, metres.

    Parameters
    ----------
    a, b
        ``(..., D2_BINS)`` cumulative distributions (:func:`d2_distribution`), broadcast
        against each other.

    Returns
    -------
    ``(...)`` the L1 distance between the cumulative distributions times the bin width: how
    far, on average, pair distances must move to turn one distribution into the other.
    """
    return np.abs(np.asarray(a, np.float64) - np.asarray(b, np.float64)).sum(-1) * (D2_RANGE_M / D2_BINS)
