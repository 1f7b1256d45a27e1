"""Frame registration on the deformation graph: the maps give the pose, the scan the surface.

For one frame, from the node transforms of the nearest frame already tracked:

1. *Pose*: Gauss-Newton on the graph towards the per-frame map's points (robust Cauchy
   weights whose scale shrinks over the passes, so a map outlier - a patch sent to the
   wrong limb - is outvoted by its neighbours instead of tearing the surface).
2. *Surface*: iterative closest points in both directions, point-to-plane, with
   compatible normals only (a vertex of the inner arm never takes the torso facing it),
   never onto a hole's rim, plus the map's points with a smaller weight (they keep the
   surface from sliding tangentially).

   - model -> scan: each sampled tracked vertex to its closest point on the scan;
   - scan -> model: each sampled scan vertex to its closest point on the tracked mesh:
     the term that brings a limb left behind back into the scan (coverage).

3. *Detail* (:func:`cover_detail`): the graph's nodes are 5 cm apart, so a part smaller
   than that (a hand's fingers, a foot) keeps the reference's shape and leaves the scan's
   tips uncovered by 2-5 cm. Where scan points are still over 3 mm from the tracked
   surface (normals agreeing, within 3 cm), the tracked vertices within 4 cm of them move,
   as rigidly as possible against the graph's result (local-global ARAP, Sorkine and Alexa
   2007), towards those points; every other vertex stays where the graph put it.

4. *Smoothing in time* (:func:`register_sequence`, ``RegisterSettings.smooth_ms``): steps
   1-2 for every frame, their surfaces low-passed in time (:func:`smooth_in_time`), then
   steps 1-3 again for every frame with the smoothed surface as the only map: the scans'
   re-meshing no longer makes the surface slide along itself from frame to frame.

The tracked frame is the graph's deformation of the reference itself, not a projection
onto the scan: projecting every vertex onto its closest scan point is what tore limbs
(neighbouring vertices landing on an arm and on the torso beside it). A per-vertex detail
pass over the whole mesh (as-rigid-as-possible, or a smooth offset along the normals) was
tried and dropped: on marching-cubes scans, whose triangles include slivers, every
per-vertex move flipped or squashed some of them (2.7 % and 1 % of the triangles on the
demo, against 0.14 % for the graph alone; ``docs/track.md``). The detail step moves only
the patches around uncovered scan points, keeps the graph's shape as its rest and measures
what it costs (``docs/track.md``).
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import asdict, dataclass
from typing import TYPE_CHECKING

import numpy as np
from scipy.spatial import cKDTree

from pano4d.ops.normals import mesh_normals
from pano4d.ops.rigid import nearest_rotations
from pano4d.surface import Surface
from pano4d.track.deform import DeformationGraph, PointTerm, gauss_newton_step

if TYPE_CHECKING:
    from pano4d.eval.visible import Crumpling


@dataclass(frozen=True)
class RegisterSettings:
    """Parameters of :func:`register_frame` (distances in cm, weights relative).

    Attributes
    ----------
    reference_weight
        Weight of the reference's map (after the paper's outlier re-solve): the anchor that
        keeps a long sequence from drifting.
    neighbour_weight
        Weight of the previous tracked frame carried through the neighbour map (the map
        between close poses; 0 ignores it).
    spacing_cm
        Node spacing of the deformation graph.
    per_vertex
        Nodes each vertex follows.
    samples
        Tracked and scan vertices sampled for the data terms (each side).
    pose_iterations
        Gauss-Newton passes towards the map's points alone.
    icp_iterations
        Passes with the closest-point terms.
    reg_weight
        Weight of the graph regulariser (mean squared residual, like the data terms) in the
        pose passes and the first surface pass.
    reg_final
        Its weight at the last surface pass (geometric decrease in between: the graph
        loosens once the pose is found, as in non-rigid ICP's stiffness schedule).
    map_weight
        Weight of the map's points in the surface passes (1 in the pose passes).
    fit_weight, cover_weight
        Weights of the model -> scan and scan -> model point-to-plane terms.
    robust_cm
        Cauchy scale of the map term at the first / last pose pass.
    icp_robust_cm
        Cauchy scale of the closest-point terms.
    gate_cm
        Closest points farther than this are ignored (first / last surface pass).
    normal_cos
        Closest points whose normals disagree by more than ``acos(normal_cos)`` are ignored.
    cover_iterations
        Passes of the detail step after the graph (:func:`cover_detail`; 0: none).
    cover_mm
        Scan points farther than this from the tracked surface pull it there (detail step).
    cover_radius_cm
        The tracked vertices within this distance of such a point move (detail step).
    cover_stiffness
        Weight of the as-rigid-as-possible edges against the scan points (detail step).
    cover_fit_weight
        Weight of the moving vertices' own closest scan points (detail step).
    agree_cm
        Where the reference's map and the carried neighbour disagree by more than this (the
        carried point reliable: confidence over 0.5), the reference's point is dropped for
        that frame: a patch of the reference map sent to another limb, which the carried
        points (close poses) do not share. 0 (the default): no test. On a tube whose end the
        reference map sends 20 cm away it removes that patch's pull (``tests/test_track.py``),
        but on the held-out spin kick and dance it changed nothing that matters
        (``bench/track_register.py``, ``docs/track.md``): the registration's robust weights
        already outvote such patches, and where the tracker goes wrong both maps are wrong.
    reanchor_share
        Re-anchoring (:func:`register_sequence`): where over this share of the carried
        neighbour's reliable points (confidence over 0.5) lie more than 5 cm from the
        reference's map, that map failed on the frame (a pose the descriptor does not
        recognise: the body turned away, a limb in contact), and it is solved again for that
        frame: ZoomOut from the reference to the frame seeded by the carried points (the
        caller's ``reanchor``). Only the re-solved points within 5 cm of the carried ones
        replace the map's: a far move is the releasing's to judge (ZoomOut's map is
        unreliable inside a merged contact: trusted everywhere, it pulled a hand into one on
        the held-out spin kick, 45-48 mm off on two frames). 0: never. At 0.15 (the
        default), on a tuning spin kick (another subject than the benchmark's) it
        re-anchored the 7 frames whose map had lost 28-37 % of the body: mean 1.196 ->
        1.127 cm, worst frame 2.39 -> 2.13 cm with releasing; on the held-out spin kick 1.318
        -> 1.271 cm, the part farthest 21.8 -> 22.7 mm (``docs/track.md``).
    release_cm
        Releasing a part the chain lost (:func:`register_sequence`): the reference's map
        points farther than this from the carried neighbour's surface land on scan the
        chain does not cover (a hand carried along a thigh it touched, after the contact
        ends); where most of a graph node's vertices do, the node's vertices follow the
        reference's map instead of the chain (with the chain's weight, robust about their
        common motion). 0: never. On the tuning spin kick the hand that slapped the thigh
        stayed on it after the contact (the scan's hand 200-306 mm from the tracked surface
        on frames 37-39); released at 5 cm: 13-25 mm (``docs/track.md``).
    smooth_ms
        Temporal smoothing (:func:`register_sequence`): the graph's results of every frame
        low-passed by a Gaussian of this width in time (milliseconds, so that it means the
        same at every frame rate), then every frame registered again with that smoothed
        surface as its only map, then the detail step. 0, or under half a frame at the
        sequence's rate: one pass, no smoothing.
    """

    reference_weight: float = 0.3
    neighbour_weight: float = 1.0
    spacing_cm: float = 5.0
    per_vertex: int = 4
    samples: int = 6000
    pose_iterations: int = 6
    icp_iterations: int = 8
    reg_weight: float = 1.0
    reg_final: float = 0.3
    map_weight: float = 0.05
    fit_weight: float = 1.0
    cover_weight: float = 1.0
    robust_cm: tuple[float, float] = (8.0, 2.0)
    icp_robust_cm: float = 1.0
    gate_cm: tuple[float, float] = (8.0, 3.0)
    normal_cos: float = 0.5
    cover_iterations: int = 6
    cover_mm: float = 3.0
    cover_radius_cm: float = 4.0
    cover_stiffness: float = 1.0
    cover_fit_weight: float = 0.3
    smooth_ms: float = 33.0
    agree_cm: float = 0.0
    reanchor_share: float = 0.15
    release_cm: float = 5.0

    def to_json(self) -> dict:
        return asdict(self)


#: a carried point this far from the reference's map disagrees with it, and a re-solved point this far
#: from the carried one is not trusted (re-anchoring), metres
REANCHOR_APART_M = 0.05
#: a lost part is released only when the reference's map keeps its shape within this (RMS), metres
LOST_RIGID_M = 0.02


def _cauchy(r: np.ndarray, c: float) -> np.ndarray:
    return 1.0 / (1.0 + (r / c) ** 2)


def boundary_faces(faces: np.ndarray, n_vertices: int) -> np.ndarray:
    """``(F,) bool`` triangles with an edge no other triangle shares (a hole's rim)."""
    f = np.asarray(faces, np.int64)
    e = np.sort(np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]]), axis=1)
    key = e[:, 0] * n_vertices + e[:, 1]
    _, inv, cnt = np.unique(key, return_inverse=True, return_counts=True)
    lone = (cnt[inv] == 1).reshape(3, -1)
    return lone.any(axis=0)


class ScanSide:
    """What the registration reads of one frame: closest points, normals, rims, a sample."""

    def __init__(self, surface: Surface, samples: int, seed: int) -> None:
        self.surface = surface
        self.face_normals = surface.face_normals
        self.vertex_normals = surface.vertex_normals
        self.rim = boundary_faces(surface.faces, surface.n_vertices)
        used = np.flatnonzero(surface.used)
        rng = np.random.default_rng(seed)
        self.sample = np.sort(rng.choice(used, size=min(samples, len(used)), replace=False))


def register_frame(graph: DeformationGraph, faces: np.ndarray, R: np.ndarray, t: np.ndarray, scan: ScanSide,
                   priors: list[tuple[np.ndarray, np.ndarray, float]], sample: np.ndarray, st: RegisterSettings,
                   rim: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray, dict]:
    """Register the graph onto one frame (module docstring, steps 1-2).

    Parameters
    ----------
    graph
        The reference's deformation graph.
    faces
        ``(F, 3)`` the reference's triangles.
    R, t
        ``(K, 3, 3)``, ``(K, 3)`` the start (the nearest tracked frame's transforms).
    scan
        The frame (:class:`ScanSide`).
    priors
        ``(points (V, 3), confidence (V,), weight)`` per map: where each reference vertex
        goes on this frame by that map (the reference's, the previous frame's), metres; 0
        confidence ignores a vertex; ``weight`` scales the whole map. A fourth element
        ``True`` marks a part that moves as one (a released limb, :func:`register_sequence`):
        its robust weights measure each point's residual less the part's median residual, so
        the whole part may move far while a stray point in it is still outvoted.
    sample
        ``(S,)`` reference vertices used by the data terms.
    rim
        ``(F,) bool`` the reference's hole-rim triangles (:func:`boundary_faces`): their
        vertices take no scan point (the scan beyond a hole is not theirs).

    Returns
    -------
    R, t : the node transforms; info : per-pass figures.
    """
    S = scan.surface
    rim_vertex = np.zeros(len(graph.rest), bool)
    if rim is not None:
        rim_vertex[faces[rim].ravel()] = True
    info: dict = {"pose_energy": [], "icp_energy": []}
    c0, c1 = (x / 100.0 for x in st.robust_cm)

    def map_terms(x: np.ndarray, c: float, scale: float) -> list[PointTerm]:
        out = []
        for prior in priors:
            pts, conf, weight = prior[:3]
            conf = np.asarray(conf, np.float64)[sample]
            r = pts[sample] - x[sample]
            if len(prior) > 3 and prior[3]:  # a released part: robust about its common motion
                on = conf > 0
                if not on.any():
                    continue
                r = r - np.median(r[on], axis=0)
            w = conf * _cauchy(np.linalg.norm(r, axis=1), c)
            out.append(PointTerm(sample, pts[sample], None, scale * weight * w / max(w.sum(), 1e-12)))
        return out

    for it in range(st.pose_iterations):
        x = graph.apply(R, t)
        c = c0 * (c1 / c0) ** (it / max(st.pose_iterations - 1, 1))
        R, t, e = gauss_newton_step(graph, R, t, map_terms(x, c, 1.0), st.reg_weight)
        info["pose_energy"].append(e)
    g0, g1 = (x / 100.0 for x in st.gate_cm)
    ci = st.icp_robust_cm / 100.0
    sp_pts = S.vertices[scan.sample]
    sp_nrm = scan.vertex_normals[scan.sample]
    for it in range(st.icp_iterations):
        x = graph.apply(R, t)
        _, vn = mesh_normals(x, faces)
        gate = g0 * (g1 / g0) ** (it / max(st.icp_iterations - 1, 1))
        terms = []
        # model -> scan
        f, _, p, d = S.closest.query(x[sample])
        ok = (d < gate) & (np.einsum("ia,ia->i", vn[sample], scan.face_normals[f]) > st.normal_cos) & ~scan.rim[f]
        w = _cauchy(d[ok], ci)
        terms.append(PointTerm(sample[ok], p[ok], scan.face_normals[f[ok]], st.fit_weight * w / max(len(sample), 1)))
        # scan -> model: each scan point pulls its nearest tracked vertex along the scan's normal
        # (point-to-plane: the vertex need not be the closest point itself; a KD-tree on the
        # vertices cost a tenth of exact closest points on a mesh rebuilt every pass)
        d2, j = cKDTree(x).query(sp_pts, workers=-1)
        ok2 = (d2 < gate) & (np.einsum("ia,ia->i", vn[j], sp_nrm) > st.normal_cos) & ~rim_vertex[j]
        w2 = _cauchy(d2[ok2], ci)
        terms.append(PointTerm(j[ok2], sp_pts[ok2], sp_nrm[ok2], st.cover_weight * w2 / max(len(sp_pts), 1)))
        terms += map_terms(x, c1, st.map_weight)  # the maps, weaker
        reg = st.reg_weight * (st.reg_final / st.reg_weight) ** (it / max(st.icp_iterations - 1, 1))
        R, t, e = gauss_newton_step(graph, R, t, terms, reg)
        info["icp_energy"].append(e)
        info["fit_share"] = float(ok.mean())
        info["cover_share"] = float(ok2.mean())
    return R, t, info


def mesh_edges(faces: np.ndarray) -> np.ndarray:
    """``(E, 2) int64`` the unique edges of a triangle mesh (smaller index first)."""
    f = np.asarray(faces, np.int64)
    return np.unique(np.sort(np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]]), axis=1), axis=0)


def cover_detail(x: np.ndarray, faces: np.ndarray, edges: np.ndarray, scan: Surface, rim_vertex: np.ndarray,
                 st: RegisterSettings) -> tuple[np.ndarray, int]:
    """The registration's detail step (module docstring, step 3).

    Each pass: the scan's vertices farther than ``cover_mm`` (and under ``gate_cm[1]``) from
    the tracked surface, whose normal agrees with the tracked triangle's and whose closest
    point is on no hole rim, pull that closest point (barycentric in its triangle's corners)
    onto themselves; the tracked vertices within ``cover_radius_cm`` of those closest points
    are free, the others fixed. Free vertices also take their own closest scan point (weight
    ``cover_fit_weight``), and every edge touching them keeps its vector in the graph's
    result up to a rotation per vertex (ARAP, weight ``cover_stiffness``: two local-global
    rounds a pass, the rotations by SVD). Linear least squares in scipy (no ARAP solver in
    the field's libraries takes point constraints with barycentric rows).

    Parameters
    ----------
    x
        ``(V, 3)`` the graph's result, metres (the ARAP rest shape).
    faces, edges
        ``(F, 3)`` the reference's triangles and ``(E, 2)`` their edges (:func:`mesh_edges`).
    scan
        The frame.
    rim_vertex
        ``(V,) bool`` vertices of the reference's hole rims.

    Returns
    -------
    ``(V, 3)`` the tracked frame; the number of scan points that pulled in the first pass.
    """
    import scipy.sparse as sp
    from scipy.sparse.linalg import splu

    from pano4d.ops.closest import ClosestPoint

    x0 = np.asarray(x, np.float64)
    out = x0.copy()
    V = len(x0)
    used = scan.used
    sv, snrm = scan.vertices[used], scan.vertex_normals[used]
    gate, far = st.gate_cm[1] / 100.0, st.cover_mm / 1000.0
    pulled = 0
    e0 = x0[edges[:, 0]] - x0[edges[:, 1]]
    moved = np.zeros(V, bool)  # the vertices the last pass moved
    for it in range(st.cover_iterations):
        fn, vn = mesh_normals(out, faces)
        if it == 0:
            cp = ClosestPoint(out, faces)
            f, b, p, d = cp.query(sv)
        else:
            # Only the scan points the last pass can have changed are queried again (measured:
            # the whole scan's query was over half of this step's time): those whose closest
            # triangle moved, and those within gate + the longest edge of a moved vertex (any
            # moved triangle that came within the gate of a point has a corner that near).
            # For every other point the closest triangle is fixed and no moved one came within
            # the gate, so its answer and its test below stay as they were.
            cp = cp.moved(out)
            reach = gate + float(np.linalg.norm(out[edges[:, 0]] - out[edges[:, 1]], axis=1).max())
            close = cKDTree(out[moved]).query(sv, distance_upper_bound=reach, workers=-1)[0] < np.inf
            redo = np.flatnonzero(close | moved[faces[f]].any(1))
            f[redo], b[redo], p[redo], d[redo] = cp.query(sv[redo])
        ok = (d > far) & (d < gate) & (np.einsum("ia,ia->i", fn[f], snrm) > st.normal_cos) & ~rim_vertex[faces[f]].any(1)
        if it == 0:
            pulled = int(ok.sum())
        if not ok.any():
            break
        free = np.zeros(V, bool)
        for near in cKDTree(out).query_ball_point(p[ok], st.cover_radius_cm / 100.0):
            free[near] = True
        idx = np.flatnonzero(free)
        moved = free
        n_ok = int(ok.sum())
        A1 = sp.csr_matrix((b[ok].ravel(), (np.repeat(np.arange(n_ok), 3), faces[f[ok]].ravel())), shape=(n_ok, V))
        fs, _, ps, ds = scan.closest.query(out[idx])
        okf = (ds < gate) & (np.einsum("ia,ia->i", vn[idx], scan.face_normals[fs]) > st.normal_cos)
        vi = idx[okf]
        A2 = sp.csr_matrix((np.full(len(vi), st.cover_fit_weight), (np.arange(len(vi)), vi)), shape=(len(vi), V))
        sel = free[edges[:, 0]] | free[edges[:, 1]]
        ee, er = edges[sel], e0[sel]
        ne, w = len(ee), st.cover_stiffness
        # the edges' signed incidence (ne, V): the stiffness rows, and (its free columns, unsigned)
        # each free vertex's sum of its edges' covariances in the rotation fit below
        D = sp.csr_matrix((np.concatenate([np.ones(ne), -np.ones(ne)]),
                           (np.tile(np.arange(ne), 2), np.concatenate([ee[:, 0], ee[:, 1]]))), shape=(ne, V))
        A3 = w * D
        A = sp.vstack([A1, A2, A3]).tocsc()
        Ap, Af = A[:, idx], A[:, ~free]
        fixed_part = Af @ out[~free]
        lu = splu((Ap.T @ Ap).tocsc())
        inc = abs(D[:, idx]).T.tocsr()  # (free, ne); np.add.at over the edges was a few per cent of the step
        for _ in range(2):  # local (rotations) / global (positions) rounds
            e1 = out[ee[:, 0]] - out[ee[:, 1]]
            cov = np.einsum("ea,eb->eab", er, e1).reshape(ne, 9)
            R = np.tile(np.eye(3), (V, 1, 1))
            R[idx] = nearest_rotations(np.asarray(inc @ cov).reshape(-1, 3, 3))  # maps rest edges onto current ones
            rij = 0.5 * (np.einsum("eab,eb->ea", R[ee[:, 0]], er) + np.einsum("eab,eb->ea", R[ee[:, 1]], er))
            rhs = np.vstack([sv[ok], st.cover_fit_weight * ps[okf], w * rij]) - fixed_part
            out[idx] = lu.solve(np.asarray(Ap.T @ rhs))
    return out, pulled


def lost_parts(ref_points: np.ndarray, ref_conf: np.ndarray, carried: np.ndarray, faces: np.ndarray,
               cell: np.ndarray, far: float, rest: np.ndarray, rigid: float = LOST_RIGID_M) -> np.ndarray:
    """``(V,) bool``: the reference vertices whose part the chain lost.

    A reference-map point (``ref_points (V, 3)``, ``ref_conf (V,)`` above 0) farther than
    ``far`` (metres) from the carried surface (``carried (V, 3)`` on the reference's
    ``faces``) lands on scan that the chain does not cover. A part is a graph node's cell
    (``cell (V,)``, each vertex's nearest node); it is lost when most of its vertices' points
    are, and when those points keep the cell's shape on the reference (``rest (V, 3)``): the
    rigid motion that best carries them there leaves under ``rigid`` (metres, RMS). A few stray
    map points release nothing, nor does a map that scatters a part (a featureless ball, whose
    descriptor matches any of its points)."""
    from pano4d.ops.closest import ClosestPoint

    d = ClosestPoint(carried, faces).query(ref_points)[3]
    sure = np.asarray(ref_conf) > 0
    out = (d > far) & sure
    k = int(cell.max()) + 1
    share = np.bincount(cell, out.astype(np.float64), k) / np.maximum(np.bincount(cell, minlength=k), 1)
    for c in np.flatnonzero(share > 0.5):
        idx = np.flatnonzero((cell == c) & sure)
        if len(idx) < 3 or _rigid_rms(rest[idx], ref_points[idx]) > rigid:
            share[c] = 0.0
    return share[cell] > 0.5


def _rigid_rms(a: np.ndarray, b: np.ndarray) -> float:
    """RMS residual of the best rigid motion ``a (n, 3) -> b (n, 3)`` (Kabsch), metres."""
    a0, b0 = a - a.mean(0), b - b.mean(0)
    u, _, vt = np.linalg.svd(a0.T @ b0)
    if np.linalg.det(u @ vt) < 0:
        u[:, -1] *= -1
    return float(np.sqrt(np.mean(np.sum((a0 @ (u @ vt) - b0) ** 2, axis=1))))


def carry_points(points: np.ndarray, scan_prev: Surface, scan_map: np.ndarray, scan_next: Surface,
                 far: float = 0.01) -> tuple[np.ndarray, np.ndarray]:
    """Points near one scan carried to the next scan through a vertex-to-vertex map.

    Each point takes its closest point on ``scan_prev`` and moves by the barycentric blend
    of its triangle's corners' motions ``scan_next[map[j]] - scan_prev[j]``.

    Parameters
    ----------
    points
        ``(V, 3)`` points on or near ``scan_prev`` (the previous frame's tracked mesh), metres.
    scan_map
        ``(V_prev,) int64`` the map ``scan_prev -> scan_next``.

    Returns
    -------
    carried : ``(V, 3)``; confidence : ``(V,)`` in ``[0, 1]``, low where the point was far
    from ``scan_prev`` or its corners moved apart (a map torn there).
    """
    f, b, p, d = scan_prev.closest.query(points)
    motion = scan_next.vertices[scan_map] - scan_prev.vertices  # (V_prev, 3)
    corners = motion[scan_prev.faces[f]]  # (V, 3, 3)
    m = np.einsum("vc,vca->va", b, corners)
    spread = np.linalg.norm(corners - m[:, None, :], axis=2).max(1)
    conf = _cauchy(d, far) * _cauchy(spread, 0.02)
    return points + m, conf



@dataclass
class FrameFit:
    """One registered frame.

    Attributes
    ----------
    vertices
        ``(V, 3)`` the tracked mesh, metres.
    face, bary
        ``(V,)``, ``(V, 3)`` each vertex's closest point on the frame's surface.
    distance
        ``(V,)`` distance of each vertex to that point, metres.
    confidence
        ``(V,)`` in ``[0, 1]``: low where the tracked surface left the scan or crumpled.
    stats
        The frame's visible-failure figures (:func:`pano4d.eval.visible.visible_failures`)
        and the registration's own.
    """

    vertices: np.ndarray
    face: np.ndarray
    bary: np.ndarray
    distance: np.ndarray
    confidence: np.ndarray
    stats: dict


class Registration:
    """The reference's deformation graph, samples and rims, registering frames one by one.

    Parameters
    ----------
    reference
        The reference frame.
    settings
        :class:`RegisterSettings`.
    """

    def __init__(self, reference: Surface, settings: RegisterSettings) -> None:
        from pano4d.eval.visible import CrumpleMeter
        from pano4d.track.deform import build_graph

        self.reference = reference
        self.settings = settings
        self.faces = np.asarray(reference.faces, np.int64)
        self.graph = build_graph(reference.vertices, self.faces, settings.spacing_cm / 100.0, settings.per_vertex)
        self.rim = boundary_faces(self.faces, reference.n_vertices)
        self.rim_vertex = np.zeros(reference.n_vertices, bool)
        self.rim_vertex[self.faces[self.rim].ravel()] = True
        self.edges = mesh_edges(self.faces)
        used = np.flatnonzero(reference.used)
        rng = np.random.default_rng(0)
        self.sample = np.sort(rng.choice(used, size=min(settings.samples, len(used)), replace=False))
        self.meter = CrumpleMeter(reference.vertices, self.faces)

    def fit(self, state: tuple[np.ndarray, np.ndarray], scan: Surface, priors: list, index: int
            ) -> tuple[tuple[np.ndarray, np.ndarray], FrameFit]:
        """Register one frame from ``state`` (the nearest tracked frame's node transforms)
        and measure what a person sees (:func:`finish`)."""
        import time

        t0 = time.perf_counter()
        state, x, info = self.fit_graph(state, scan, priors, index)
        td = time.perf_counter()
        pulled = 0
        if self.settings.cover_iterations > 0:
            x, pulled = cover_detail(x, self.faces, self.edges, scan, self.rim_vertex, self.settings)
        t1 = time.perf_counter()
        out = finish(x, self.faces, scan, self.meter)
        out.stats.update({"seconds_register": t1 - t0, "seconds_detail": t1 - td,
                          "seconds_measure": time.perf_counter() - t1, "fit_share": info.get("fit_share", 0.0),
                          "cover_share": info.get("cover_share", 0.0), "detail_points": pulled})
        return state, out

    def fit_graph(self, state: tuple[np.ndarray, np.ndarray], scan: Surface, priors: list, index: int
                  ) -> tuple[tuple[np.ndarray, np.ndarray], np.ndarray, dict]:
        """The graph alone (:func:`register_frame`, no detail step): the node transforms,
        ``(V, 3)`` the deformed reference, and the passes' figures."""
        R, t, info = register_frame(self.graph, self.faces, *state, ScanSide(scan, self.settings.samples, index),
                                    priors, self.sample, self.settings, self.rim)
        return (R, t), self.graph.apply(R, t), info


def finish(x: np.ndarray, faces: np.ndarray, scan: Surface, meter, far: float = 0.01,
           crumpling: Crumpling | None = None) -> FrameFit:
    """Surface points, confidence and visible-failure figures of one tracked frame.

    The confidence of a vertex is ``exp(-(d / far)^2)`` for its distance ``d`` to the scan,
    times 0.25 where one of its triangles is crumpled (:class:`~pano4d.eval.visible.CrumpleMeter`;
    ``crumpling``: ``meter(x)`` where the caller has it already).
    """
    from pano4d.eval.visible import coverage

    f, b, _, d = scan.closest.query(x)
    c = meter(x) if crumpling is None else crumpling
    crumpled = c.vertex_flags(faces, len(x))
    conf = (np.exp(-(d / far) ** 2) * np.where(crumpled, 0.25, 1.0)).astype(np.float32)
    cov = coverage(x, faces, scan.vertices, scan.faces)
    valid = np.isfinite(c.area_ratio)
    stats = {"crumpled": c.share, "flipped": float(c.flipped[valid].mean()) if valid.any() else 0.0,
             **cov.summary(), "to_scan_mean_mm": float(1000 * d.mean())}
    return FrameFit(x, f, b, d, conf, stats)


def smooth_in_time(x: np.ndarray, sigma: float, reference: int, skip=frozenset(), block: int = 4096) -> np.ndarray:
    """``(N, V, 3)`` a Gaussian low-pass over frames (``sigma`` in frames, the ends held),
    frames in ``skip`` given no weight and kept as they are, the reference kept exactly; in
    blocks of ``block`` vertices (no full-size temporaries)."""
    from scipy.ndimage import gaussian_filter1d

    N = len(x)
    skipped = [n for n in skip if 0 <= n < N]
    w = np.ones(N)
    w[skipped] = 0.0
    den = gaussian_filter1d(w, sigma, mode="nearest")
    out = np.empty_like(x)
    for a in range(0, x.shape[1], block):
        part = np.asarray(x[:, a:a + block], np.float64)
        num = gaussian_filter1d(part * w[:, None, None], sigma, axis=0, mode="nearest")
        out[:, a:a + block] = np.where(den[:, None, None] > 1e-6, num / np.maximum(den, 1e-6)[:, None, None], part)
    keep = skipped + [reference]
    out[keep] = x[keep]
    return out


def register_sequence(surfaces, reference: int, points: np.ndarray, confidence: np.ndarray,
                      neighbour_map, settings: RegisterSettings, progress: bool = False, skip=frozenset(),
                      fps: float = 30.0, reanchor=None) -> Iterator[tuple[int, FrameFit]]:
    """Register every frame, from the reference outwards in both directions.

    Frame ``n`` starts from the node transforms of frame ``n -/+ 1`` (already tracked) and
    follows two maps (:func:`register_frame`): the reference's (``points[n]``, weight
    ``reference_weight``) and the previous tracked frame carried to frame ``n`` through the
    neighbour map (:func:`carry_points`, weight ``neighbour_weight``) where there is one.

    With temporal smoothing (``settings.smooth_ms`` of at least half a frame at ``fps``, and 3
    frames or more), that first pass is the graph alone (no detail step; the neighbour map
    carries the graph's surface); the graph's results are then low-passed in time
    (:func:`smooth_in_time`) and every frame is registered again, from the reference
    outwards, with the smoothed surface as its only map, then the detail step. The map keeps
    what the scans say along the surface from changing from frame to frame (each scan's
    re-meshing made the first pass slide by a few millimetres); the second pass's closest
    points keep the surface on each scan (``docs/track.md``).

    Parameters
    ----------
    surfaces
        ``N`` frames (:class:`~pano4d.surface.Surface`); each frame's caches are dropped once
        the next frame no longer needs them, so memory does not grow with ``N``.
    reference
        The reference frame.
    points, confidence
        ``(N, V, 3)``, ``(N, V)`` the reference's map per frame; row ``n`` is read before frame
        ``n`` is yielded and never again (the caller may overwrite it with the result).
    neighbour_map
        ``n -> (V_prev,) int64 | None``: the map from frame ``n -/+ 1`` to frame ``n``.
    settings
        :class:`RegisterSettings`.
    skip
        Frames whose content does not belong (``pano4d.track.checks.FOREIGN`` flags): each is
        fitted as usual, but the frames after it start from the last frame before it (their
        neighbour map too, :func:`~pano4d.track.tracker.neighbour_of`), not from its fit, and
        the smoothing gives it no weight.
    fps
        Frame rate (the smoothing's width is in milliseconds).
    reanchor
        ``(n, points (V, 3), confidence (V,)) -> (points (V, 3), confidence (V,))``: the
        reference's map of frame ``n`` solved again from the carried neighbour's points,
        called where ``settings.reanchor_share`` says the given map failed (``None``: never).

    Yields
    ------
    ``(n, FrameFit)``: the reference first (the reference itself), then the frames after it
    in order, then those before it backwards.
    """
    N = len(surfaces)
    ref = surfaces[reference]
    reg = Registration(ref, settings)
    first = finish(ref.vertices.copy(), reg.faces, ref, reg.meter)
    yield reference, first
    sigma = settings.smooth_ms / 1000.0 * float(fps)
    smooth = sigma >= 0.5 and N >= 3
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=(N - 1) * (2 if smooth else 1), desc="registering frames", unit="frame")

    def chain(fit_one):
        """Run ``fit_one(n, prev, (state, vertices) of prev) -> (state, vertices, result)``
        from the reference outwards (after it, then before it backwards), ``prev`` the last
        frame on that side not in ``skip``; yields ``(n, result)``; drops each scan's caches
        once no frame needs them."""
        for step in (1, -1):
            prev, start = reference, (reg.graph.identity(), ref.vertices)
            for n in range(reference + step, N if step > 0 else -1, step):
                state, x, result = fit_one(n, prev, start)
                if n in skip:  # fitted from the last good frame, and not carried on from
                    surfaces[n].drop_caches()
                else:
                    if prev != reference:
                        surfaces[prev].drop_caches()
                    prev, start = n, (state, x)
                if bar is not None:
                    bar.update()
                yield n, result
            if prev != reference:
                surfaces[prev].drop_caches()

    reanchored: dict[int, float] = {}  # frame -> the share of carried points the map had lost
    released: dict[int, float] = {}  # frame -> the share of vertices released from the chain

    def map_priors(n: int, prev: int, prev_vertices: np.ndarray) -> list:
        ref_pts, ref_conf = np.asarray(points[n], np.float64), np.asarray(confidence[n], np.float64)
        priors = []
        m = neighbour_map(n)
        if m is not None and settings.neighbour_weight > 0:
            pts, conf = carry_points(prev_vertices, surfaces[prev], m, surfaces[n])
            priors.append((pts, conf, settings.neighbour_weight))
            # release (below) reads the per-frame stage's map: a map ZoomOut re-solved from
            # the chain's points inherits what the chain lost (a featureless ball's points,
            # tests/test_segments.py)
            map_pts, map_conf = ref_pts, ref_conf
            sure = conf > 0.5
            if reanchor is not None and settings.reanchor_share > 0 and sure.any():
                lost = float((np.linalg.norm(ref_pts - pts, axis=1) > REANCHOR_APART_M)[sure].mean())
                if lost > settings.reanchor_share:
                    reanchored[n] = lost
                    new_pts, new_conf = reanchor(n, pts, conf)
                    # trusted only near the chain: a far move is the release's to judge (a
                    # re-solve that pulls a hand into a merged contact crumples it)
                    near = (np.linalg.norm(new_pts - pts, axis=1) <= REANCHOR_APART_M)[:, None]
                    ref_pts = np.where(near, new_pts, ref_pts)
                    ref_conf = np.where(near[:, 0], new_conf, ref_conf)
            if settings.agree_cm > 0:
                apart = np.linalg.norm(ref_pts - pts, axis=1) > settings.agree_cm / 100.0
                ref_conf = np.where(apart & sure, 0.0, ref_conf)
            if settings.release_cm > 0:
                free = lost_parts(map_pts, map_conf, pts, reg.faces, reg.graph.cell, settings.release_cm / 100.0,
                                  reg.graph.rest)
                if free.any():
                    priors[0] = (pts, np.where(free, 0.0, conf), settings.neighbour_weight)
                    priors.append((map_pts, np.where(free, map_conf, 0.0), settings.neighbour_weight, True))
                    released[n] = float(free.mean())
        return [(ref_pts, ref_conf, settings.reference_weight)] + priors

    def marked(n: int, fit: FrameFit) -> FrameFit:
        """``fit`` with the frame's re-anchored and released shares in its stats."""
        fit.stats["reanchored"] = reanchored.get(n, 0.0)
        fit.stats["released"] = released.get(n, 0.0)
        return fit

    if not smooth:
        def full(n, prev, held):
            state, fit = reg.fit(held[0], surfaces[n], map_priors(n, prev, held[1]), n)
            return state, fit.vertices, marked(n, fit)

        yield from chain(full)
    else:
        graph = np.empty((N, ref.n_vertices, 3), np.float32)  # the first pass's surfaces
        graph[reference] = ref.vertices

        def graph_only(n, prev, held):
            state, x, _ = reg.fit_graph(held[0], surfaces[n], map_priors(n, prev, held[1]), n)
            graph[n] = x
            return state, x, None

        for _ in chain(graph_only):
            pass
        target = smooth_in_time(graph, sigma, reference, skip)
        del graph
        ones = np.ones(ref.n_vertices)

        def again(n, prev, held):
            state, fit = reg.fit(held[0], surfaces[n], [(np.asarray(target[n], np.float64), ones, 1.0)], n)
            fit.stats["smoothed_ms"] = float(settings.smooth_ms)
            return state, fit.vertices, marked(n, fit)

        yield from chain(again)
    if bar is not None:
        bar.close()
