"""Quality and size metrics of mesh animations, shared by tests, benchmarks and reports."""

from __future__ import annotations

import numpy as np

from pano4d.ops.closest import ClosestPoint


def kg_error(original: np.ndarray, decoded: np.ndarray) -> float:
    """KG error (Karni & Gotsman 2004), exactly as the paper defines it.

    ``D_KG = 100 * ||B - B_hat|| / ||B - E(B)||`` with ``B`` the ``3V x N`` matrix of the
    sequence (one column per frame) and ``E(B)`` its per-vertex temporal mean
    (every column replaced by the mean column). Frobenius norms.

    Parameters
    ----------
    original, decoded
        ``(N, V, 3)`` vertex positions of the same animation (same vertex order), metres.

    Returns
    -------
    float
        Percent; 0 is lossless.
    """
    b = np.asarray(original, np.float64)
    bh = np.asarray(decoded, np.float64)
    if b.shape != bh.shape or b.ndim != 3 or b.shape[-1] != 3:
        raise ValueError(f"expected two (N, V, 3) arrays of equal shape, got {b.shape} and {bh.shape}")
    mean = b.mean(axis=0, keepdims=True)
    denom = np.linalg.norm(b - mean)
    if denom == 0:
        return 0.0 if np.allclose(b, bh) else float("inf")
    return float(100.0 * np.linalg.norm(b - bh) / denom)


def max_vertex_error(original: np.ndarray, decoded: np.ndarray) -> float:
    """Largest Euclidean error of any vertex in any frame, metres."""
    d = np.linalg.norm(np.asarray(original, np.float64) - np.asarray(decoded, np.float64), axis=-1)
    return float(d.max())


def hausdorff(va: np.ndarray, fa: np.ndarray, vb: np.ndarray, fb: np.ndarray) -> float:
    """Symmetric Hausdorff distance between two meshes (vertex-to-surface, both ways, exact
    closest points; vertices no triangle uses are not on the surface), metres: the
    ``"hausdorff"`` of :func:`scan_distances`."""
    return scan_distances(va, fa, (vb, fb))["hausdorff"]


def mean_hausdorff(frames_a: list[tuple[np.ndarray, np.ndarray]], frames_b: list[tuple[np.ndarray, np.ndarray]]
                   ) -> float:
    """Mean over frames of the symmetric Hausdorff distance (the paper's D_Hausdorff / N), metres.

    Parameters
    ----------
    frames_a, frames_b
        Equal-length lists of ``(vertices (V_n, 3), faces (F_n, 3))``; connectivity may differ
        between the two lists (decoded animation vs uncorrelated originals).
    """
    if len(frames_a) != len(frames_b):
        raise ValueError("both sequences need the same number of frames")
    return float(np.mean([hausdorff(va, fa, vb, fb) for (va, fa), (vb, fb) in zip(frames_a, frames_b)]))


def bpvf(n_bytes: int, n_vertices: int, n_frames: int) -> float:
    """Bits per vertex per frame: ``8 * bytes / (V * N)``."""
    return 8.0 * n_bytes / (n_vertices * n_frames)


def scan_distances(vertices: np.ndarray, faces: np.ndarray, scan, keep_closest: bool = False) -> dict:
    """Distances between one frame of an animation and the input scan of that frame.

    Parameters
    ----------
    vertices
        ``(V, 3)`` the animation's frame (e.g. decoded), metres.
    faces
        ``(F, 3)`` its triangles.
    scan
        The input scan: a :class:`~pano4d.surface.Surface` (its closest-point index is
        built once and kept) or ``(vertices (V_s, 3), faces (F_s, 3))``.

    Returns
    -------
    ``to_scan_mean``, ``to_scan_max`` (the frame's vertices to the scan's surface),
    ``from_scan_mean``, ``from_scan_max`` (the scan's vertices to the frame's surface), and
    ``mean`` (the average of the two means) and ``hausdorff`` (the larger maximum, the
    symmetric Hausdorff distance); metres. With ``keep_closest``, also ``scan_used`` (the
    scan's vertices a face uses, ``(V_s,) bool``) and, for those, their closest points on the
    frame: ``closest_face (U,)``, ``closest_bary (U, 3)`` (the colour measure reuses them).
    Closest points are exact over all triangles
    (:meth:`~pano4d.ops.closest.ClosestPoint.query`): a maximum is where a near-optimal
    triangle would show.
    """
    from pano4d.surface import Surface

    s = scan if isinstance(scan, Surface) else Surface(scan[0], scan[1], validate=False)
    used = np.zeros(len(vertices), bool)
    used[np.asarray(faces).ravel()] = True  # vertices no triangle uses are not on the surface
    d_to = s.closest.query(np.asarray(vertices, np.float64)[used])[3]
    f_from, b_from, _, d_from = ClosestPoint(vertices, faces).query(s.vertices[s.used])
    out = {"to_scan_mean": float(d_to.mean()), "to_scan_max": float(d_to.max()),
           "from_scan_mean": float(d_from.mean()), "from_scan_max": float(d_from.max()),
           "mean": float(0.5 * (d_to.mean() + d_from.mean())), "hausdorff": float(max(d_to.max(), d_from.max()))}
    if keep_closest:
        out.update({"scan_used": s.used, "closest_face": f_from, "closest_bary": b_from})
    return out


#: the limb on the other side of each limb label (:data:`pano4d.synth.body.LIMBS`)
OPPOSITE_LIMB = np.array([0, 2, 1, 4, 3], np.int8)


def limb_swaps(source_limb: np.ndarray, matched_limb: np.ndarray, threshold: float = 0.3) -> dict:
    """How much of each limb a map sends to the limb on the other side.

    Parameters
    ----------
    source_limb
        ``(V_src,) int`` limb of every source vertex (0 torso, 1 left arm, 2 right arm,
        3 left leg, 4 right leg), from the ground truth.
    matched_limb
        ``(V_src,) int`` true limb of the target point each source vertex is mapped to.
    threshold
        A limb counts as swapped when more than this share of its vertices lands on the
        opposite limb.

    Returns
    -------
    ``{"share": [4 floats, left arm .. right leg], "swapped": [limb names], "flipped": bool}``:
    the share of each limb's vertices on the opposite limb, the limbs above ``threshold``
    and whether the pair is flipped (any limb swapped).
    """
    from pano4d.synth.body import LIMBS

    s = np.asarray(source_limb)
    m = np.asarray(matched_limb)
    share = []
    for limb in range(1, 5):
        mine = s == limb
        share.append(float(np.mean(m[mine] == OPPOSITE_LIMB[limb])) if mine.any() else 0.0)
    swapped = [LIMBS[i + 1] for i, x in enumerate(share) if x > threshold]
    return {"share": share, "swapped": swapped, "flipped": bool(swapped)}
