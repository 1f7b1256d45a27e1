"""What a person sees in a tracked frame: crumpled triangles and parts of the scan left uncovered.

Mean per-vertex errors hide a torn limb: every tracked vertex may sit on the scan while
neighbouring vertices land on different body parts (arm and torso) and the surface folds
between them. Two measures see it:

- **crumpling** (:func:`crumpling`): a tracked triangle is crumpled when its area leaves
  ``[1/3, 3]`` times the same triangle's area on the reference, or when its normal points
  away from the reference triangle's normal carried by the local rotation (the
  as-rigid-as-possible rotation of the triangle's corners' edge rings, reference ->
  tracked): a fold.
- **coverage** (:func:`coverage`): the exact distance of every scan vertex to the tracked
  surface; its maximum (how far the worst uncovered part sticks out) and the shares above
  5 mm and 1 cm (how much of the scan is uncovered).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pano4d.ops.closest import ClosestPoint
from pano4d.ops.rigid import edge_lists, nearest_rotations, ring_covariances

#: a tracked triangle's area must stay within this factor of the reference's
AREA_FACTOR = 3.0


@dataclass
class Crumpling:
    """Per-triangle crumpling of one tracked frame against the reference.

    Attributes
    ----------
    area_ratio
        ``(F,)`` tracked area / reference area (``nan`` where the reference triangle has none).
    flipped
        ``(F,) bool`` the normal points away from the rotated reference normal.
    crumpled
        ``(F,) bool`` ``area_ratio`` outside ``[1/3, 3]`` or flipped.
    """

    area_ratio: np.ndarray
    flipped: np.ndarray
    crumpled: np.ndarray

    @property
    def share(self) -> float:
        """Share of the reference's non-degenerate triangles that are crumpled."""
        valid = np.isfinite(self.area_ratio)
        return float(self.crumpled[valid].mean()) if valid.any() else 0.0

    def vertex_flags(self, faces: np.ndarray, n_vertices: int) -> np.ndarray:
        """``(V,) bool`` vertices of a crumpled triangle."""
        out = np.zeros(n_vertices, bool)
        out[np.asarray(faces)[self.crumpled].ravel()] = True
        return out


class CrumpleMeter:
    """:func:`crumpling` for many frames of one reference (its edges, areas and normals once).

    Parameters
    ----------
    rest
        ``(V, 3)`` the reference's vertices, metres.
    faces
        ``(F, 3)`` its triangles (the tracked mesh's).
    factor
        Area factor (default :data:`AREA_FACTOR`).
    """

    def __init__(self, rest: np.ndarray, faces: np.ndarray, factor: float = AREA_FACTOR) -> None:
        self.rest = np.asarray(rest, np.float64)
        self.faces = np.asarray(faces, np.int64)
        self.factor = float(factor)
        self.i, self.j = edge_lists(self.faces, len(self.rest))
        c = self._cross(self.rest)
        self.area0 = 0.5 * np.linalg.norm(c, axis=1)
        self.normal0 = c / np.maximum(2 * self.area0, 1e-300)[:, None]

    def _cross(self, v: np.ndarray) -> np.ndarray:
        t = v[self.faces]
        return np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0])

    def __call__(self, vertices: np.ndarray) -> Crumpling:
        """Crumpling of one frame ``vertices (V, 3)``."""
        x = np.asarray(vertices, np.float64)
        c = self._cross(x)
        area = 0.5 * np.linalg.norm(c, axis=1)
        valid = self.area0 > 1e-14
        ratio = np.full(len(area), np.nan)
        ratio[valid] = area[valid] / self.area0[valid]
        cov = ring_covariances(self.rest, x, self.i, self.j)
        R = nearest_rotations(cov[self.faces].sum(axis=1))  # one rotation per triangle: its corners' rings
        n0 = np.einsum("fab,fb->fa", R, self.normal0)
        flipped = valid & (np.einsum("fa,fa->f", n0, c) < 0)
        with np.errstate(invalid="ignore"):
            bad = valid & ((ratio < 1.0 / self.factor) | (ratio > self.factor))
        return Crumpling(ratio, flipped, bad | flipped)


def crumpling(rest: np.ndarray, faces: np.ndarray, vertices: np.ndarray, factor: float = AREA_FACTOR) -> Crumpling:
    """Crumpled triangles of a tracked frame (see the module docstring).

    Parameters
    ----------
    rest
        ``(V, 3)`` the reference's vertices, metres.
    faces
        ``(F, 3)`` triangles shared by the reference and the tracked frame.
    vertices
        ``(V, 3)`` the tracked frame.
    factor
        A triangle is crumpled when its area leaves ``[1/factor, factor]`` times the reference's.
    """
    return CrumpleMeter(rest, faces, factor)(vertices)


@dataclass
class Coverage:
    """How well a tracked frame covers its scan.

    Attributes
    ----------
    distance
        ``(V_s,)`` exact distance of each referenced scan vertex to the tracked surface, metres
        (``nan`` for scan vertices no triangle uses).
    """

    distance: np.ndarray

    @property
    def farthest(self) -> float:
        """The scan's farthest point from the tracked surface, metres."""
        d = self.distance[np.isfinite(self.distance)]
        return float(d.max()) if d.size else 0.0

    def share_over(self, metres: float) -> float:
        """Share of the scan's vertices farther than ``metres`` from the tracked surface."""
        d = self.distance[np.isfinite(self.distance)]
        return float((d > metres).mean()) if d.size else 0.0

    def summary(self) -> dict[str, float]:
        """``scan_farthest_mm``, ``uncovered_5mm``, ``uncovered_10mm`` (shares of the scan's vertices)."""
        return {"scan_farthest_mm": 1000.0 * self.farthest, "uncovered_5mm": self.share_over(0.005),
                "uncovered_10mm": self.share_over(0.010)}


def coverage(vertices: np.ndarray, faces: np.ndarray, scan_vertices: np.ndarray, scan_faces: np.ndarray | None = None
             ) -> Coverage:
    """Exact distances of a scan's vertices to a tracked frame's surface.

    Parameters
    ----------
    vertices, faces
        ``(V, 3)``, ``(F, 3)`` the tracked frame, metres.
    scan_vertices
        ``(V_s, 3)`` the scan's vertices.
    scan_faces
        ``(F_s, 3)`` the scan's triangles: vertices none of them uses are left out
        (``nan``); ``None`` measures every vertex.
    """
    sv = np.asarray(scan_vertices, np.float64)
    keep = np.ones(len(sv), bool)
    if scan_faces is not None:
        keep[:] = False
        keep[np.asarray(scan_faces).ravel()] = True
    d = np.full(len(sv), np.nan)
    d[keep] = ClosestPoint(vertices, faces).query(sv[keep])[3]
    return Coverage(d)


def visible_failures(meter: CrumpleMeter, vertices: np.ndarray, scan_vertices: np.ndarray, scan_faces: np.ndarray,
                     where: np.ndarray | None = None) -> dict[str, float]:
    """One frame's visible-failure figures: ``crumpled`` (share of triangles), ``flipped``,
    ``scan_farthest_mm``, ``uncovered_5mm``, ``uncovered_10mm``. With ``where`` (``(V_s,)
    bool``, e.g. the scan vertices the reference has a part for: near the ground truth's
    tracked surface), also ``part_farthest_mm`` and ``part_uncovered_5mm`` over those
    vertices only."""
    c = meter(vertices)
    valid = np.isfinite(c.area_ratio)
    cov = coverage(vertices, meter.faces, scan_vertices, scan_faces)
    out = {"crumpled": c.share, "flipped": float(c.flipped[valid].mean()) if valid.any() else 0.0, **cov.summary()}
    if where is not None:
        part = Coverage(np.where(np.asarray(where, bool), cov.distance, np.nan))
        out.update({"part_farthest_mm": 1000.0 * part.farthest, "part_uncovered_5mm": part.share_over(0.005)})
    return out
