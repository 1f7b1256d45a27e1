"""Frames that read fine but do not belong: checks of a sequence before it is tracked.

A studio's folder can hold a valid mesh with the wrong content: another person's scan, a
frame exported in another place or orientation, a missing frame number, two people, a
frame a hundred times finer than the others, or the usual mesh defects. None of these is
an error (the frame is tracked), but each is *flagged*: ``Tracked.stats["flags"]``,
``run.json`` ``per_frame[i].flags`` and the report list short names per frame, so nothing
is silently wrong.

Every test is relative to the sequence itself (its median, or the frame's neighbours), so
it holds for any body, clothing and tessellation; the thresholds are wide enough that
ordinary motion never reaches them (measured on the synthetic motions of
``bench/hardening.py``, and stated below).

=====================  =========================================================================
flag                   when
=====================  =========================================================================
``numbering_gap``      the file's frame number is more than one after the previous file's
``teleported``         its centroid is farther from the median centroid of its neighbours (3 each
                       side) than a body moves in that time (5 m/s) plus 0.25 m
``rotated``            its long axis (largest variance) is over 60° from up where its neighbours'
                       is within 37°, or the share of its variance along up is below half its
                       neighbours' median (lying down, tipped over)
``other_body``         its enclosed volume is more than 10 % off the sequence's median, or its
                       surface area more than 25 % (another person, a part added or missing);
                       over the synthetic motions (boxing, dance, kicks, jumping jacks, one
                       actor each) a frame's volume stays within 3.1 % of the median and its
                       area within 6 % (contacts merge skin, not volume); a heavy man among
                       an average woman's frames is 18 % off in volume, 8 % in area
``several_bodies``     it has more large pieces (each over 15 % of its area) than the sequence's
                       median frame
``decimated``          it had more than :data:`MAX_RELATIVE_VERTICES` times the sequence's median
                       vertex count, or more than :data:`MAX_FRAME_VERTICES`, and was
                       simplified to about the median (at most the cap)
``zero_area_faces``, ``duplicate_vertices``, ``non_manifold_edges``, ``unreferenced_vertices``,
``inconsistent_winding``: mesh defects (counts in the details)
=====================  =========================================================================

Frames flagged ``teleported``, ``rotated``, ``other_body`` or ``several_bodies``
(:data:`FOREIGN`), or ``decimated`` (its simplified surface is not the capture's), are not
chosen as the reference; a frame with mesh defects (:data:`DEFECTS`) only when every other
frame fit to be the reference has some too (its faces would become every frame's, and
faces added on existing vertices also lower the genus the choice rests on: 50 degenerate
faces made such a frame the reference in ``bench/hardening.py``).
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from pano4d.surface import Surface, SurfaceFiles

#: Frames above this many vertices are simplified before tracking (flag ``decimated``):
#: the per-frame stage's spectral basis and geodesics grow faster than linearly with the
#: vertex count (a 1.2M-vertex frame took a 24 GB machine down).
MAX_FRAME_VERTICES = 250_000
#: ... and so are frames over this many times the sequence's median vertex count, down to
#: about the median: one frame subdivided to 4.4 million vertices among 17k-vertex frames,
#: simplified to 250k only, was bounded in memory (5.7 GB) but took over 50 minutes of
#: tracking on 2 cores (bench/hardening.py); ordinary scans of one sequence differ by under 3x.
MAX_RELATIVE_VERTICES = 4.0
#: Flags that say the frame's content does not belong to the sequence's actor and pose.
FOREIGN: frozenset[str] = frozenset({"teleported", "rotated", "other_body", "several_bodies"})
#: Mesh defects: such a frame is tracked as it is, but not taken as the reference while a
#: frame without them is fit to be (the reference's faces become every frame's).
DEFECTS: frozenset[str] = frozenset({"zero_area_faces", "duplicate_vertices", "non_manifold_edges",
                                     "unreferenced_vertices", "inconsistent_winding"})
#: Everything :func:`check_frames` may report, in the order it reports them.
FLAGS: tuple[str, ...] = ("numbering_gap", "teleported", "rotated", "other_body", "several_bodies", "decimated",
                          "zero_area_faces", "duplicate_vertices", "non_manifold_edges", "unreferenced_vertices",
                          "inconsistent_winding")

_WINDOW = 3  # neighbours on each side for the temporal tests
_SPEED_MPS = 5.0  # faster than a body's centroid moves (a sprint is ~9 m/s for the legs, the centroid less)
_JUMP_M = 0.25
_VOLUME_TOL = 0.10  # the module docstring gives the measured spread
_AREA_TOL = 0.25
_PIECE_SHARE = 0.15


@dataclass
class FrameCheck:
    """What :func:`check_frames` found in one frame.

    Attributes
    ----------
    flags
        Short names (:data:`FLAGS`), empty when nothing is wrong.
    details
        One human-readable line per flag (same order).
    """

    flags: list[str] = field(default_factory=list)
    details: list[str] = field(default_factory=list)

    def add(self, flag: str, detail: str) -> None:
        self.flags.append(flag)
        self.details.append(detail)

    @property
    def foreign(self) -> bool:
        """The frame's content does not belong (:data:`FOREIGN`)."""
        return any(f in FOREIGN for f in self.flags)

    @property
    def unfit_reference(self) -> bool:
        """Not to be chosen as the reference: foreign, or ``decimated`` (its simplified surface
        is not the capture's: the tracked mesh of every frame would inherit it)."""
        return self.foreign or "decimated" in self.flags

    @property
    def defective(self) -> bool:
        """It has mesh defects (:data:`DEFECTS`): the reference only when no fit frame is free of them."""
        return any(f in DEFECTS for f in self.flags)


def frame_number(name: str) -> int | None:
    """The last integer in a file name's stem (``frame_0012.ply`` -> 12), or ``None``."""
    stem = name.rsplit("/", 1)[-1].split(".", 1)[0]
    m = re.findall(r"\d+", stem)
    return int(m[-1]) if m else None


def mesh_defects(vertices: np.ndarray, faces: np.ndarray, area: np.ndarray | None = None) -> dict[str, int]:
    """Counts of the usual mesh defects: ``zero_area_faces`` (a repeated index, or corners
    on one line or one point: area at most 1e-9 of its longest edge squared; a tiny but
    well-shaped triangle, as marching cubes makes, is not one), ``duplicate_vertices`` (vertices at exactly the position of another),
    ``non_manifold_edges`` (shared by more than two faces), ``unreferenced_vertices`` and
    ``inconsistent_winding`` (manifold edges that both faces traverse in the same direction).

    Parameters
    ----------
    vertices, faces
        ``(V, 3)`` metres, ``(F, 3)`` indices.
    area
        ``(F,)`` the triangles' areas, if the caller has them already (:func:`check_frames`).
    """
    v = np.asarray(vertices, np.float64)
    f = np.asarray(faces, np.int64)
    tri = v[f]
    if area is None:
        area = 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)
    longest = np.max([((tri[:, i] - tri[:, (i + 1) % 3]) ** 2).sum(1) for i in range(3)], axis=0)
    degenerate = (area <= 1e-9 * longest) | (f[:, 0] == f[:, 1]) | (f[:, 1] == f[:, 2]) | (f[:, 0] == f[:, 2])
    _, first = np.unique(v, axis=0, return_index=True)
    used = np.zeros(len(v), bool)
    used[f.ravel()] = True
    # directed half-edges; an undirected edge is manifold when it has exactly two
    he = np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]])
    und = np.sort(he, axis=1)
    key = und[:, 0] * np.int64(len(v)) + und[:, 1]
    uk, inv, cnt = np.unique(key, return_inverse=True, return_counts=True)
    forward = he[:, 0] < he[:, 1]
    fwd = np.bincount(inv, weights=forward, minlength=len(uk))
    two = cnt == 2
    return {"zero_area_faces": int(degenerate.sum()), "duplicate_vertices": int(len(v) - len(first)),
            "non_manifold_edges": int((cnt > 2).sum()), "unreferenced_vertices": int((~used).sum()),
            "inconsistent_winding": int((two & (fwd != 1)).sum())}


def _shape(s: Surface, up: int) -> tuple[np.ndarray, float, float, int, float, float, np.ndarray]:
    """Area-weighted centroid, area, share of the variance along up, large pieces,
    ``|cos|`` of the principal axis (largest variance) with the up axis, the enclosed
    volume (divergence theorem about the centroid: small holes change it little), and the
    triangles' areas (for :func:`mesh_defects`). Computed
    here rather than through the surface's cached properties, so checking a long sequence
    leaves nothing behind in memory."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    v, f = s.vertices, s.faces
    tri = v[f]
    a = 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)
    total = float(a.sum())
    c = tri.mean(axis=1)
    w = a / max(total, 1e-300)
    mu = (w[:, None] * c).sum(0)
    d = c - mu
    cov = (w[:, None] * d).T @ d
    var = np.diag(cov)
    share = float(var[up] / max(var.sum(), 1e-300))
    axis_cos = float(abs(np.linalg.eigh(cov)[1][up, -1]))
    nv = len(v)
    g = coo_matrix((np.ones(2 * len(f)), (np.concatenate([f[:, 0], f[:, 1]]), np.concatenate([f[:, 1], f[:, 2]]))),
                   shape=(nv, nv))
    n, label = connected_components(g, directed=False)
    pieces = 1
    if n > 1:
        per = np.bincount(label[f[:, 0]], weights=a, minlength=n)
        pieces = max(1, int((per > _PIECE_SHARE * total).sum()))
    r = tri - mu
    volume = abs(float(np.einsum("ij,ij->i", r[:, 0], np.cross(r[:, 1], r[:, 2])).sum()) / 6.0)
    return mu, total, share, pieces, axis_cos, volume, a


def _neighbours(n: int, N: int) -> np.ndarray:
    return np.array([m for m in range(max(0, n - _WINDOW), min(N, n + _WINDOW + 1)) if m != n], np.int64)


def check_frames(surfaces: Sequence[Surface], names: Sequence[str], fps: float = 30.0, up: str = "z",
                 decimated: Sequence[int] = ()) -> list[FrameCheck]:
    """Flag the frames of a sequence whose content does not belong (module docstring).

    Parameters
    ----------
    surfaces
        ``N`` frames (metres).
    names
        Their file names (frame numbers are read from them for ``numbering_gap``).
    fps
        Frame rate (the ``teleported`` test allows what a body moves in the time between).
    up
        The up axis, ``"x"``, ``"y"`` or ``"z"``.
    decimated
        Frames already simplified by :func:`limit_size` (flag ``decimated``).

    Returns
    -------
    ``N`` :class:`FrameCheck`.
    """
    N = len(surfaces)
    ax = "xyz".index(up)
    out = [FrameCheck() for _ in range(N)]
    nums = [frame_number(x) for x in names]
    if all(x is not None for x in nums):
        for n in range(1, N):
            gap = nums[n] - nums[n - 1]
            if gap > 1:
                out[n].add("numbering_gap", f"frame number {nums[n]} follows {nums[n - 1]}: {gap - 1} missing")
    shapes, defects = [], []
    for s in surfaces:  # one frame at a time: its per-triangle areas serve both and are dropped
        sh = _shape(s, ax)
        defects.append(mesh_defects(s.vertices, s.faces, area=sh[6]))
        shapes.append(sh[:6])
    mu = np.array([x[0] for x in shapes])
    area = np.array([x[1] for x in shapes])
    share = np.array([x[2] for x in shapes])
    pieces = np.array([x[3] for x in shapes])
    axis = np.array([x[4] for x in shapes])
    volume = np.array([x[5] for x in shapes])
    med_area = float(np.median(area))
    med_volume = float(np.median(volume))
    med_pieces = float(np.median(pieces))
    if N >= 2:
        for n in range(N):
            nb = _neighbours(n, N)
            span = float(np.abs(nb - n).max())
            centre = np.median(mu[nb], axis=0)
            jump = float(np.linalg.norm(mu[n] - centre))
            allowed = _JUMP_M + _SPEED_MPS * span / max(fps, 1e-6)
            if jump > allowed:
                out[n].add("teleported", f"centroid {jump:.2f} m from its neighbours' (allowed {allowed:.2f} m)")
            s_nb, a_nb = float(np.median(share[nb])), float(np.median(axis[nb]))
            if share[n] < 0.5 * s_nb or (a_nb > 0.8 and axis[n] < 0.5):
                tilt = float(np.degrees(np.arccos(np.clip(axis[n], 0, 1))))
                out[n].add("rotated", f"lying down or tipped over: its long axis {tilt:.0f}° from {up}, "
                                      f"{100 * share[n]:.0f} % of its spread along {up} (its neighbours "
                                      f"{float(np.degrees(np.arccos(np.clip(a_nb, 0, 1)))):.0f}°, {100 * s_nb:.0f} %)")
    for n in range(N):
        r = area[n] / med_area if med_area > 0 else 1.0
        rv = volume[n] / med_volume if med_volume > 0 else 1.0
        if abs(rv - 1.0) > _VOLUME_TOL:
            out[n].add("other_body", f"enclosed volume {1e3 * volume[n]:.1f} L, {100 * (rv - 1):+.0f} % off the "
                                     f"sequence's median {1e3 * med_volume:.1f} L (another person, or a part added "
                                     "or missing)")
        elif abs(r - 1.0) > _AREA_TOL:
            out[n].add("other_body", f"surface area {area[n]:.2f} m², {100 * (r - 1):+.0f} % off the sequence's "
                                     f"median {med_area:.2f} m² (another person, or a part added or missing)")
        if pieces[n] > max(med_pieces, 1.0):
            out[n].add("several_bodies", f"{pieces[n]} large separate pieces (the sequence's frames have "
                                         f"{med_pieces:.0f})")
    med_v = float(np.median([x.n_vertices for x in surfaces]))
    for n in decimated:
        out[n].add("decimated", f"far more vertices than the sequence's frames (median {med_v:,.0f}): simplified to "
                                f"{surfaces[n].n_vertices:,} before tracking")
    for n in range(N):
        for k, c in defects[n].items():
            if c:
                out[n].add(k, f"{c} {k.replace('_', ' ')}")
    return out


def limit_size(surfaces: Sequence[Surface], max_vertices: int = MAX_FRAME_VERTICES,
               relative: float = MAX_RELATIVE_VERTICES) -> tuple[Sequence[Surface], list[int]]:
    """Simplify the frames with more than ``relative`` times the sequence's median vertex
    count, or more than ``max_vertices``, to about the median (at most ``max_vertices``)
    (``fast_simplification``, quadric decimation, after :func:`cluster_vertices` where the
    frame is over :data:`CLUSTER_FIRST` times the target); returns the frames and the
    indices of those simplified. Memory and time then stay bounded whatever one file holds."""
    counts = np.array([s.n_vertices for s in surfaces], np.float64)
    med = float(np.median(counts)) if len(counts) else 0.0
    limit = min(float(max_vertices), relative * med) if med > 0 else float(max_vertices)
    target = max(100.0, min(float(max_vertices), med))
    out, done = (surfaces.copy() if isinstance(surfaces, SurfaceFiles) else list(surfaces)), []  # files stay unread
    for n, s in enumerate(surfaces):
        if s.n_vertices > limit:
            v, f = simplify(s.vertices, s.faces, int(target))
            out[n] = Surface(v, f, s.name)
            done.append(n)
    return out, done


#: :func:`simplify` clusters vertices on a grid first when a mesh has more than this many
#: times the target: ``fast_simplification`` alone stalls far above the target on such
#: meshes (a 17k-vertex scan subdivided to 4.4M vertices stopped at 287k vertices, and
#: further passes at 128k; bench/hardening.py's ``very_large`` case).
CLUSTER_FIRST = 16.0


def simplify(vertices: np.ndarray, faces: np.ndarray, target: int) -> tuple[np.ndarray, np.ndarray]:
    """A mesh simplified to about ``target`` vertices (95 % of it, quadric decimation by
    ``fast_simplification``; very large meshes are first brought to about 4x the target by
    :func:`cluster_vertices`). ``(V, 3)``, ``(F, 3)`` in, ``(V', 3) float64``, ``(F', 3)
    int64`` out."""
    import fast_simplification

    v, f = np.asarray(vertices, np.float64), np.asarray(faces, np.int64)
    if len(v) > CLUSTER_FIRST * target:
        v, f = cluster_vertices(v, f, 4 * target)
    if len(v) > target:
        v, f = fast_simplification.simplify(v.astype(np.float32), f.astype(np.int32),
                                            target_reduction=1.0 - 0.95 * target / len(v))
    return np.asarray(v, np.float64), np.asarray(f, np.int64)


def cluster_vertices(vertices: np.ndarray, faces: np.ndarray, target: int) -> tuple[np.ndarray, np.ndarray]:
    """Vertex clustering on a regular grid (Rossignac and Borrel 1993): every vertex of a
    cell merges into the cell's mean, triangles that collapse are dropped and duplicates
    kept once (first winding). The cell is sized so that about ``target`` cells hold the
    surface (side ``sqrt(area / target)``). Coarse (thin parts may merge) but linear in the
    mesh and never stalls: the first stage of :func:`simplify` for meshes the quadric
    decimator cannot reduce. Written here since neither trimesh nor fast_simplification has
    it. ``(V, 3)``, ``(F, 3)`` in; ``(V', 3) float64`` (unused cells dropped),
    ``(F', 3) int64`` out."""
    v, f = np.asarray(vertices, np.float64), np.asarray(faces, np.int64)
    area = 0.5 * np.linalg.norm(np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]]), axis=1).sum()
    cell = max(float(np.sqrt(area / max(int(target), 1))), 1e-12)
    key = np.floor((v - v.min(0)) / cell).astype(np.int64)
    dims = key.max(0) + 1
    _, inv = np.unique((key[:, 0] * dims[1] + key[:, 1]) * dims[2] + key[:, 2], return_inverse=True)
    inv = inv.ravel()
    nv = int(inv.max()) + 1
    cnt = np.bincount(inv, minlength=nv).astype(np.float64)
    vc = np.stack([np.bincount(inv, weights=v[:, i], minlength=nv) for i in range(3)], 1) / cnt[:, None]
    fc = inv[f]
    fc = fc[(fc[:, 0] != fc[:, 1]) & (fc[:, 1] != fc[:, 2]) & (fc[:, 0] != fc[:, 2])]
    _, first = np.unique(np.sort(fc, axis=1), axis=0, return_index=True)
    fc = fc[np.sort(first)]
    used = np.zeros(nv, bool)
    used[fc.ravel()] = True
    remap = np.cumsum(used) - 1
    return vc[used], remap[fc]
