"""Colour-guided refinement of a tracked sequence: each tracked vertex slides along its
frame's surface until the scan's colour there is the reference's colour at that vertex.

The tracker's maps and registration fix where a vertex lies *across* the surface (it hugs
the scan), but along the surface they drift: on the 48-frame coloured kick of
``bench/color.py`` the tracked vertices were 6.3 mm from their true points on average,
nearly all of it tangential. A capture with colour says where each point is: the albedo is
fixed to the body. Per frame, the correction ``D = W N`` (``W (V, K)`` the skinning weights of
a deformation graph's nodes on the reference, :func:`correction_basis`; ``N (K, 3)`` the
nodes' correction) minimises

``sum_v w_v |c_t(x_v) - g_t * a_v|^2 + k s sum_v (n_v . d_v)^2
+ alpha s' sum_node-edges |N_i - N_j|^2 + beta s' |N - N'|^2``, ``x = project(x_tracked + W N)``

- ``c_t`` is the frame's colour field (its vertex colours, or its texture at its vertices,
  interpolated over its triangles) diffused on its surface at a coarse-to-fine sequence of
  scales (:attr:`PhotometricSettings.scales_m`, the scan's robust Laplacian), linearised at
  the current points (Gauss-Newton, :attr:`PhotometricSettings.iterations` steps per scale,
  each projected back onto the scan);
- ``a_v`` the reference scan's colour at the vertex (smoothed the same way), ``g_t`` the
  frame's per-channel exposure / white-balance gain (the median ratio);
- ``w_v`` a robust (Cauchy) weight of the colour residual, zero where the tracking flags the
  vertex (low confidence; for colour also the maps' outliers): a merged contact or a hole
  shows another surface's colour;
- ``k`` (:data:`NORMAL_STIFFNESS`) holds each step ``d_v`` in the scan's tangent plane;
- ``alpha`` keeps the nodes' correction smooth (a region slides as a whole, so a uniform patch
  of skin follows its textured neighbours), ``beta`` (light) close to the neighbouring
  frame's ``N'`` (the smoothing in time below holds the jitter);
- ``s`` is the median of the colour term's curvature, ``s'`` that times the vertices per
  node, so the weights mean the same at every scale, on any pattern and node spacing.

A correction free per vertex crumpled 2.8 % of the kick's triangles in its worst frame: the
node blend cannot fold below its spacing. Where it still crumples a triangle the tracking
had not (a region the tracking lost by more than the colour can pull back, of which only
part follows), the fold guard scales back the nodes there (:func:`_keep_folds_out`).

Frames are refined outward from the reference (whose vertices *are* its scan's), each
starting from its already-refined neighbour's node correction. Once the frames around one are
aligned, its correction is smoothed over theirs in time (:attr:`PhotometricSettings.smoothing_s`:
a Gaussian-weighted line through the window's corrections, :func:`local_linear_weights`, taken
at the frame and projected back onto its scan): a frame's own solve follows its colour's
noise, the drift it corrects is slow.

The same solver aligns on shape (``signal="shape"``, the tracker's last stage on every input,
:attr:`pano4d.track.TrackSettings.shape`): ``c_t`` is then the scan's mean curvature
(:func:`shape_signal`), fixed to the body as its albedo is and independent of the scan's
meshing, without an exposure gain; on coloured input the colour alignment follows from the
shape-aligned result (``docs/track.md``, step 6).
"""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, replace

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as sla

from pano4d.eval.visible import CrumpleMeter, Crumpling
from pano4d.io.mesh import Mesh
from pano4d.ops.closest import ClosestPoint, barycentric_to_points
from pano4d.ops.color import vertex_colors
from pano4d.ops.device import numpy_blas_single_thread
from pano4d.ops.normals import mesh_normals
from pano4d.surface import Surface
from pano4d.track.color import frame_reader
from pano4d.track.register import finish
from pano4d.track.segments import Segment
from pano4d.track.settings import PhotometricSettings, shape_settings
from pano4d.track.tracker import Tracked

#: A point's stiffness across its scan, relative to the colour term's median curvature.
NORMAL_STIFFNESS = 100.0

#: The shape signal (:func:`shape_signal`): the mean curvature, 1/m, that it maps to
#: ``tanh(1)`` of its half-range (a 5 cm radius of curvature in one direction and a flat other
#: one, a forearm's); the torso's sides and front differ by about this much.
SHAPE_CURVATURE = 20.0
#: Diffusion length, metres, that takes a scan's meshing noise (marching cubes' stair-steps,
#: slivers) off its mean curvature before the alignment's own scales.
SHAPE_DENOISE_M = 0.005

#: What the alignment compares: the scans' colours, or their shape (:func:`shape_signal`).
SIGNALS = ("color", "shape")


def shape_signal(vertices: np.ndarray, faces: np.ndarray, laplacian: tuple | None = None) -> np.ndarray:
    """A mesh's mean curvature as a field the alignment can slide on, as it slides on colour.

    ``H = (L x / m) . n / 2`` with the robust Laplacian ``L``, lumped mass ``m`` and
    area-weighted vertex normals ``n`` (``robust_laplacian``: scans need not be manifold),
    signed so that the mesh's total mean curvature is positive (outward: a scan wound
    inwards gives the same field), diffused over ``SHAPE_DENOISE_M`` and mapped to
    ``0.5 + 0.5 tanh(H / SHAPE_CURVATURE)``. Mean curvature depends on the surface's shape,
    not on its meshing or on a rigid motion, and it differs around a body's torso (flat
    front and back, curved sides) where the maps have least to hold on to.

    Parameters
    ----------
    vertices, faces
        ``(V, 3)`` metres, ``(F, 3)``.
    laplacian
        The mesh's ``robust_laplacian.mesh_laplacian`` ``(L, M)``, when the caller has it.

    Returns
    -------
    ``(V, 1) float64`` in ``(0, 1)``; 0.5 at vertices no triangle uses.
    """
    import robust_laplacian

    v = np.asarray(vertices, np.float64)
    f = np.asarray(faces, np.int64)
    lap = laplacian if laplacian is not None else robust_laplacian.mesh_laplacian(v, f)
    L, M = lap
    m = M.diagonal()
    n = mesh_normals(v, f)[1]  # area-weighted, outward for counter-clockwise triangles
    h = 0.5 * np.einsum("vd,vd->v", (L @ v) / np.maximum(m, 1e-30)[:, None], n)
    h[m <= 0] = 0.0
    if float(np.dot(h, m)) < 0:  # wound inwards
        h = -h
    h = smoothed_colors(v, f, h[:, None], [SHAPE_DENOISE_M], lap)[0][:, 0]
    return 0.5 + 0.5 * np.tanh(h / SHAPE_CURVATURE)[:, None]


def _laplacian(vertices: np.ndarray, faces: np.ndarray, signal: str, scales: Sequence[float]) -> tuple | None:
    """The mesh's robust ``(L, M)`` where its signal or one of the scales needs it, else ``None``."""
    if signal != "shape" and not any(s > 0 for s in scales):
        return None
    import robust_laplacian

    return robust_laplacian.mesh_laplacian(np.asarray(vertices, np.float64), np.asarray(faces, np.int64))


def surface_signal(mesh: Mesh | Surface, signal: str = "color", laplacian: tuple | None = None) -> np.ndarray:
    """``(V, C)`` what the alignment compares on a mesh: its colour (``(V, 3)``, sRGB in
    [0, 1]: vertex colours, or the texture at the vertices) or :func:`shape_signal` (``(V, 1)``;
    ``laplacian``: the mesh's ``(L, M)``, when the caller has it)."""
    if signal == "shape":
        return shape_signal(mesh.vertices, mesh.faces, laplacian)
    if signal != "color":
        raise ValueError(f"signal must be one of {', '.join(SIGNALS)}, not {signal!r}")
    return vertex_colors(mesh)[:, :3]


def smoothed_colors(vertices: np.ndarray, faces: np.ndarray, colors: np.ndarray, scales: Sequence[float],
                    laplacian: tuple | None = None) -> list[np.ndarray]:
    """A mesh's vertex colours diffused over its surface at several scales.

    Parameters
    ----------
    vertices, faces
        ``(V, 3)`` metres, ``(F, 3)``.
    colors
        ``(V, C)`` values.
    scales
        Diffusion lengths ``sigma``, metres: ``(M + sigma^2 L) c' = M c`` with the robust
        Laplacian ``L`` and lumped mass ``M`` (``robust_laplacian``: scans need not be
        manifold); ``0`` returns the colours unchanged.
    laplacian
        The mesh's ``robust_laplacian.mesh_laplacian`` ``(L, M)``, when the caller has it.

    Returns
    -------
    One ``(V, C) float64`` per scale.
    """
    import robust_laplacian

    c = np.asarray(colors, np.float64)
    out: list[np.ndarray] = []
    lap = laplacian
    for sigma in scales:
        if sigma <= 0:
            out.append(c.copy())
            continue
        if lap is None:
            lap = robust_laplacian.mesh_laplacian(np.asarray(vertices, np.float64), np.asarray(faces, np.int64))
        L, M = lap
        # symmetric positive definite: SuperLU's symmetric mode on A + A^T's minimum degree
        # ordering factorises it in 0.8x the time of the default (the same solution to 1e-13)
        lu = sla.splu((M + sigma**2 * L).tocsc(), permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0,
                      options={"SymmetricMode": True})
        out.append(lu.solve(M @ c))
    return out


def vertex_gradients(vertices: np.ndarray, faces: np.ndarray, values: np.ndarray) -> np.ndarray:
    """Per-vertex surface gradient of a piecewise-linear field: each triangle's gradient,
    averaged over a vertex's triangles by area.

    Parameters
    ----------
    vertices, faces
        ``(V, 3)`` metres, ``(F, 3)``.
    values
        ``(V, C)`` the field at the vertices.

    Returns
    -------
    ``(V, C, 3) float64``: per channel, the gradient (units of ``values`` per metre), tangent
    to the surface; zero at vertices of degenerate triangles only.
    """
    p = np.asarray(vertices, np.float64)
    f = np.asarray(faces, np.int64)
    n = np.cross(p[f[:, 1]] - p[f[:, 0]], p[f[:, 2]] - p[f[:, 0]])
    a2 = np.linalg.norm(n, axis=1)
    good = a2 > 1e-14
    a2s = np.where(good, a2, 1.0)
    nu = n / a2s[:, None]
    val = np.asarray(values, np.float64)
    grad = np.zeros((len(f), val.shape[1], 3))
    for i, j, k in ((0, 1, 2), (1, 2, 0), (2, 0, 1)):
        # the gradient of corner i's hat function: the opposite edge turned in the plane
        g = np.cross(nu, p[f[:, k]] - p[f[:, j]]) / a2s[:, None]
        grad += val[f[:, i]][:, :, None] * g[:, None, :]
    grad[~good] = 0.0
    # the area-weighted sums over each vertex's triangles, as one sparse product (np.add.at took
    # half of this function's time)
    corners = sp.csr_matrix((np.ones(3 * len(f)), (f.ravel(), np.repeat(np.arange(len(f)), 3))), shape=(len(p), len(f)))
    out = np.asarray(corners @ (grad * a2[:, None, None]).reshape(len(f), -1)).reshape(len(p), val.shape[1], 3)
    wsum = corners @ a2
    return out / np.maximum(wsum, 1e-30)[:, None, None]


def correction_basis(vertices: np.ndarray, faces: np.ndarray, spacing: float) -> tuple[sp.csr_matrix, sp.csr_matrix]:
    """The smooth basis a correction lives in: a deformation graph's nodes on the reference
    (:func:`pano4d.track.deform.build_graph`), each vertex a blend of its nearest nodes.

    Parameters
    ----------
    vertices, faces
        ``(V, 3)`` the reference, metres, and ``(F, 3)`` its triangles.
    spacing
        Distance between nodes, metres.

    Returns
    -------
    weights : ``(V, K)`` sparse
        Each vertex's node weights (rows sum to 1).
    laplacian : ``(K, K)`` sparse
        The node graph's Laplacian (neighbouring cells).
    """
    from pano4d.track.deform import build_graph

    g = build_graph(vertices, faces, spacing=spacing)
    v, m = g.skin.shape
    weights = sp.csr_matrix((g.weights.ravel(), (np.repeat(np.arange(v), m), g.skin.ravel())),
                            shape=(v, g.n_nodes))
    k = g.n_nodes
    e = np.asarray(g.edges, np.int64).reshape(-1, 2)
    adj = sp.csr_matrix((np.ones(2 * len(e)), (np.r_[e[:, 0], e[:, 1]], np.r_[e[:, 1], e[:, 0]])), shape=(k, k))
    adj.data[:] = 1.0
    laplacian = (sp.diags(np.asarray(adj.sum(axis=1)).ravel()) - adj).tocsr()
    return weights, laplacian


def align_frame(scan: Mesh, face: np.ndarray, bary: np.ndarray, reference_colors: Sequence[np.ndarray],
                basis: tuple[sp.csr_matrix, sp.csr_matrix], usable: np.ndarray, previous: np.ndarray | None = None,
                settings: PhotometricSettings | None = None, closest: ClosestPoint | None = None,
                signal: str = "color") -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """One frame of :func:`refine_with_colors`: the tracked points slid along the scan until
    its colour matches the reference's (module docstring).

    Parameters
    ----------
    scan
        The frame, with colour (vertex colours or a texture).
    face, bary
        ``(V,)``, ``(V, 3)`` the tracked vertices' points on it (``Tracked.frame_face`` / ``frame_bary``).
    reference_colors
        Per scale of ``settings.scales_m``, ``(V, 3)`` the reference's colour at each tracked
        vertex, smoothed at that scale.
    basis
        :func:`correction_basis` on the reference: ``(V, K)`` node weights, ``(K, K)`` node Laplacian.
    usable
        ``(V,) bool`` vertices whose colour may be compared.
    previous
        ``(K, 3)`` the neighbouring frame's node correction (metres), or ``None``.
    settings
        :class:`PhotometricSettings`.
    closest
        The scan's :class:`~pano4d.ops.closest.ClosestPoint` index, when the caller has one.
    signal
        ``"color"``: the scan's colour (``reference_colors`` the reference's, ``(V, 3)``), under
        a per-frame gain; ``"shape"``: its :func:`shape_signal` (``(V, 1)``), without one.

    Returns
    -------
    face : ``(V,) int64``
    bary : ``(V, 3) float64``
        The refined points on the scan.
    correction : ``(V, 3) float64``
        Refined minus tracked point, metres.
    nodes : ``(K, 3) float64``
        The node correction (the next frame's ``previous``).
    """
    opt = settings or PhotometricSettings()
    weights, node_lap = basis
    sv = np.asarray(scan.vertices, np.float64)
    sf = np.asarray(scan.faces, np.int64)
    v, k = weights.shape
    face = np.asarray(face, np.int64)
    bary = np.asarray(bary, np.float64)
    start = barycentric_to_points(sv, sf, face, bary)
    cp = closest if closest is not None else ClosestPoint(sv, sf)
    prev = np.zeros((k, 3)) if previous is None else np.asarray(previous, np.float64)
    nodes = prev.copy()
    x = start
    if np.any(nodes):
        face, bary, x, _ = cp.query(start + weights @ nodes)
    fn = mesh_normals(sv, sf)[0]
    w3 = sp.kron(weights, sp.eye(3), format="csr")  # (3V, 3K)
    w3t = w3.T.tocsr()  # products with a CSR transpose: a third faster than with the CSC view
    lap3 = sp.kron(node_lap, sp.eye(3), format="csr")
    per_node = v / k  # node terms weigh as much as the vertices a node carries
    br = np.repeat(np.arange(3 * v).reshape(v, 3), 3, axis=1).ravel()
    bc = np.tile(np.arange(3 * v).reshape(v, 3), (1, 3)).ravel()
    if usable.sum() >= 3:
        lap = _laplacian(sv, sf, signal, opt.scales_m)  # one for the scan's signal and its scales
        fields = smoothed_colors(sv, sf, surface_signal(scan, signal, lap), opt.scales_m, lap)
        # every scale's gradients in one pass over the scan's triangles (the channels are independent)
        grads = np.split(vertex_gradients(sv, sf, np.concatenate(fields, axis=1)), len(fields), axis=1)
        for level, (c_s, grad) in enumerate(zip(fields, grads)):
            a = reference_colors[level]
            for _ in range(opt.iterations):
                c = np.einsum("vi,vic->vc", bary, c_s[sf[face]])
                jac = np.einsum("vi,vicd->vcd", bary, grad[sf[face]])  # (V, C, 3)
                # the frame's exposure / white balance; a shape has none
                gain = np.median(c[usable] / np.maximum(a[usable], 0.02), axis=0) if signal == "color" else 1.0
                r = c - gain * a
                w = usable / (1.0 + (np.linalg.norm(r, axis=1) / opt.robust) ** 2)
                jtj = np.einsum("vcd,vce->vde", jac, jac) * w[:, None, None]
                s = float(np.median(np.trace(jtj[usable], axis1=1, axis2=2))) + 1e-12
                n = fn[face]
                # the colour's curvature, and a stiff normal: the points slide, the scan holds them
                hv = jtj + s * NORMAL_STIFFNESS * np.einsum("vd,ve->vde", n, n)
                h = sp.csr_matrix((hv.ravel(), (br, bc)), shape=(3 * v, 3 * v))
                reg = per_node * s
                a_mat = (w3t @ h @ w3 + reg * opt.smoothness * lap3
                         + reg * (opt.damping + opt.temporal) * sp.eye(3 * k)).tocsr()
                rhs = (-(w3t @ (np.einsum("vcd,vc->vd", jac, r) * w[:, None]).ravel())
                       - reg * opt.smoothness * (lap3 @ nodes.ravel()) - reg * opt.temporal * (nodes - prev).ravel())
                # conjugate gradients, Jacobi-preconditioned: symmetric positive definite and
                # well conditioned (the damping); SuperLU's direct solve was 5-10x slower here
                diag = a_mat.diagonal()
                step, _ = sla.cg(a_mat, rhs, rtol=1e-4, maxiter=300, M=sp.diags(1.0 / diag))
                step = step.reshape(k, 3)
                norm = np.linalg.norm(step, axis=1, keepdims=True)
                nodes += step * np.minimum(1.0, opt.max_step_m / np.maximum(norm, 1e-12))
                face, bary, x, _ = cp.query(start + weights @ nodes)
    return face, bary, x - start, nodes


#: The fold guard: passes, and the scale of a new fold's nodes' correction per pass.
GUARD_PASSES = 4
GUARD_SCALE = 0.5


def _keep_folds_out(meter: CrumpleMeter, weights: sp.csr_matrix, adjacency: sp.csr_matrix, closest: ClosestPoint,
                    base: np.ndarray, start: np.ndarray, face: np.ndarray, bary: np.ndarray, correction: np.ndarray,
                    nodes: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, float, Crumpling | None]:
    """Where the correction crumples triangles the tracking had not (a region the tracking
    lost by more than the colour can pull back, so only part of it follows), scale back the
    correction of the nodes those vertices blend and of their neighbours on the node graph
    (``adjacency``) by ``GUARD_SCALE ** 0.5`` each pass, twice for a node that is both, until no
    new crumpled triangle is left (:data:`GUARD_PASSES`); the correction stays a smooth blend.
    ``base`` is the tracked frame (``(V, 3)``), ``start`` its points on the scan, which
    ``closest`` indexes. Returns the points, the correction, the nodes' correction as kept,
    the share of nodes scaled back and the crumpling of ``base + correction`` where it was
    measured last (``None``: the passes ran out)."""
    was = meter(base).crumpled
    factor = np.ones(weights.shape[1])
    now = None
    for _ in range(GUARD_PASSES):
        now = meter(base + correction)
        new = now.crumpled & ~was
        if not new.any():
            break
        now = None
        bad = np.zeros(len(base))
        bad[meter.faces[new].ravel()] = 1.0
        core = (weights.T @ bad) > 0
        near = (adjacency @ core.astype(np.float64)) != 0
        factor[near] *= GUARD_SCALE ** 0.5
        factor[core] *= GUARD_SCALE ** 0.5  # a core node next to another core node: scaled twice
        face, bary, x, _ = closest.query(start + weights @ (factor[:, None] * nodes))
        correction = x - start
    return face, bary, correction, factor[:, None] * nodes, float((factor < 1.0).mean()), now


def temporal_kernel(sigma_s: float, fps: float) -> np.ndarray:
    """``(2r + 1,)`` weights of a Gaussian of ``sigma_s`` seconds over frames ``fps`` apart,
    out to twice its width (``r = ceil(2 sigma)`` frames), not normalised (a window cut by the
    sequence's end or the reference is normalised over what it holds); ``(1,)`` for ``sigma_s``
    ``<= 0`` or a width under a quarter of a frame."""
    sigma = float(sigma_s) * float(fps)
    if not sigma > 0.25:
        return np.ones(1)
    k = np.arange(-int(np.ceil(2 * sigma)), int(np.ceil(2 * sigma)) + 1)
    return np.exp(-0.5 * (k / sigma) ** 2)


def local_linear_weights(offsets: np.ndarray, weights: np.ndarray) -> np.ndarray:
    """``(m,)`` coefficients ``c`` with ``sum_j c_j y_j`` the value at offset 0 of the line fitted
    to values ``y_j`` at ``offsets (m,)`` by least squares weighted by ``weights (m,)``: the
    weighted mean ``w / sum(w)`` where the offsets balance (a whole window), and no bias on a
    linear trend where they do not (a window cut by the sequence's end or the reference); the
    weighted mean where a line is not determined (one offset)."""
    u, w = np.asarray(offsets, np.float64), np.asarray(weights, np.float64)
    sw, su, suu = w.sum(), (w * u).sum(), (w * u * u).sum()
    det = sw * suu - su * su
    if det <= 1e-9 * sw * sw:
        return w / sw
    return w * (suu - su * u) / det


@dataclass
class _Aligned:
    """One frame aligned by :func:`_align`, waiting for its neighbours' corrections."""

    t: int
    face: np.ndarray  #: (V,) the refined surface points' triangles
    bary: np.ndarray  #: (V, 3) and barycentric coordinates
    step: np.ndarray  #: (V, 3) metres: their move from the tracked points
    nodes: np.ndarray  #: (K, 3) the node correction (the next frame's start)
    scaled_back: float  #: share of nodes the fold guard scaled back
    crumpling: Crumpling | None  #: the guard's measure of the frame as aligned
    start: np.ndarray  #: (V, 3) the tracked points on the scan
    x0: np.ndarray  #: (V, 3) float64 the tracked vertices
    surface: Surface  #: the frame's scan
    closest: ClosestPoint  #: its closest-point index


def _align(tracked: Tracked, scan: Mesh, t: int, ref_colors: list[np.ndarray], basis, adjacency, meter: CrumpleMeter,
           previous: np.ndarray | None, opt: PhotometricSettings, signal: str = "color") -> _Aligned:
    """Frame ``t`` aligned to the reference's colours (or shape) from the neighbour's node
    correction ``previous`` (``(K, 3)`` or ``None``), the fold guard applied."""
    if signal == "color" and scan.color_kind is None:
        raise ValueError(f"{scan.name or f'frame {t}'}: no colour")
    if tracked.frame_face[t].max(initial=-1) >= scan.n_faces:
        raise ValueError(f"{scan.name or f'frame {t}'}: {scan.n_faces} faces, not the frame that was tracked")
    usable = tracked.confidence[t] >= opt.min_confidence
    if opt.skip_outliers:
        usable &= ~tracked.outlier[t]
    surface = Surface(scan.vertices, scan.faces, scan.name, validate=False)
    cp = surface.closest  # one index of the scan for the steps, the guard, the smoothing and the figures
    f, b, d, nodes = align_frame(scan, tracked.frame_face[t], tracked.frame_bary[t], ref_colors, basis, usable,
                                 previous, opt, closest=cp, signal=signal)
    start = barycentric_to_points(scan.vertices, scan.faces, tracked.frame_face[t], tracked.frame_bary[t])
    x0 = tracked.vertices[t].astype(np.float64)
    f, b, d, nodes, back, crumpling = _keep_folds_out(meter, basis[0], adjacency, cp, x0, start, f, b, d, nodes)
    return _Aligned(t, f, b, d, nodes, back, crumpling, start, x0, surface, cp)


def refine_with_colors(tracked: Tracked, frames: Sequence[str | os.PathLike[str] | Mesh] | Callable[[int], Mesh],
                       settings: PhotometricSettings | None = None, progress: bool = False,
                       skip: Sequence[int] = (), signal: str = "color") -> Tracked:
    """The tracked sequence with every vertex slid along its frame's surface onto the point
    whose colour (or shape, ``signal="shape"``) is the reference's there (module docstring).

    Parameters
    ----------
    tracked
        ``N`` frames of ``V`` vertices (:func:`pano4d.track.track`).
    frames
        The ``N`` input frames (with colour for ``signal="color"``), in order: paths (read one
        at a time: memory does not grow with the sequence), meshes, or a function of the frame
        index; each with the vertices and faces it was tracked with. The reference frame may
        also be given as the tracked reference itself (its ``V`` vertices, the scan with its
        needle edges collapsed, as :func:`pano4d.track.track` holds it).
    settings
        :class:`PhotometricSettings` (``None``: its defaults for colour,
        :func:`~pano4d.track.settings.shape_settings` for the shape).
    progress
        A progress bar.
    skip
        Frames left as tracked.
    signal
        ``"color"``: slide onto the reference's colours (under a per-frame exposure gain);
        ``"shape"``: onto its mean curvature (:func:`shape_signal`; any input, grey included).

    Returns
    -------
    Tracked
        A copy: ``vertices`` moved by each point's correction, ``frame_face`` /
        ``frame_bary`` the refined points, ``confidence`` and ``stats["visible"]`` computed
        again; ``stats["photometric"]`` (``stats["shape_alignment"]`` for the shape) the
        mean and largest correction per frame (mm), the share of nodes the fold guard scaled
        back, and the settings. The reference frame is unchanged.

    Raises
    ------
    ValueError
        A frame without colour (``signal="color"``), or with other faces than the tracked one.
    """
    from tqdm import tqdm

    opt = settings or (shape_settings() if signal == "shape" else PhotometricSettings())
    n = tracked.n_frames
    get = frame_reader(frames, n)

    ref = tracked.reference
    ref_scan = get(ref)
    if signal == "color" and ref_scan.color_kind is None:
        raise ValueError(f"{ref_scan.name or f'frame {ref}'}: no colour")
    # the scan's kept vertices, unless it is the tracked reference already
    kept = tracked.scan_vertices() if len(ref_scan.vertices) != tracked.n_vertices else slice(None)
    lap = _laplacian(ref_scan.vertices, ref_scan.faces, signal, opt.scales_m)
    ref_colors = [c[kept] for c in smoothed_colors(ref_scan.vertices, ref_scan.faces,
                                                   surface_signal(ref_scan, signal, lap), opt.scales_m, lap)]
    basis = correction_basis(tracked.vertices[ref], tracked.faces, opt.node_spacing_m)
    adjacency = basis[1].copy()  # the node graph's neighbours, for the fold guard
    adjacency.setdiag(0)
    adjacency.eliminate_zeros()
    out = replace(tracked, vertices=tracked.vertices.copy(), frame_face=tracked.frame_face.copy(),
                  frame_bary=tracked.frame_bary.copy(), confidence=tracked.confidence.copy(),
                  stats=dict(tracked.stats))
    visible = [dict(x) for x in (tracked.stats.get("visible") or [{} for _ in range(n)])]
    meter = CrumpleMeter(tracked.vertices[ref], tracked.faces)
    corrections: dict[int, np.ndarray] = {ref: np.zeros((basis[0].shape[1], 3))}
    moved, largest, scaled_back = [0.0] * n, [0.0] * n, [0.0] * n
    skipped = {int(x) for x in skip}
    kernel = temporal_kernel(opt.smoothing_s, tracked.fps)
    r = len(kernel) // 2

    def settle(a: _Aligned, steps: dict[int, np.ndarray]) -> None:
        """Frame ``a.t``'s correction smoothed over its neighbours' (``steps``: frame -> its
        ``(V, 3)`` correction, the reference's zero), its surface points, confidence and
        figures; written into ``out``."""
        f, b, d, crumpling = a.face, a.bary, a.step, a.crumpling
        if r:
            near = [(k, wk) for k, wk in zip(range(-r, r + 1), kernel) if a.t + k in steps]
            c = local_linear_weights(np.array([k for k, _ in near], np.float64), np.array([w for _, w in near]))
            mean = sum(ck * steps[a.t + k] for ck, (k, _) in zip(c, near))
            f, b, p, _ = a.closest.query(a.start + mean)
            d, crumpling = p - a.start, None
        x = a.x0 + d
        # the frame's confidence and visible-failure figures again, as the tracker computes them
        fit = finish(x, tracked.faces, a.surface, meter, crumpling=crumpling)
        out.vertices[a.t] = x.astype(out.vertices.dtype)
        out.frame_face[a.t], out.frame_bary[a.t] = f, b.astype(out.frame_bary.dtype)
        out.confidence[a.t] = fit.confidence * np.where(tracked.outlier[a.t], 0.75, 1.0)
        visible[a.t] = fit.stats
        dist = np.linalg.norm(d, axis=1)
        moved[a.t], largest[a.t], scaled_back[a.t] = float(dist.mean() * 1e3), float(dist.max() * 1e3), a.scaled_back

    # two runs outward from the reference; a frame is settled once the frames within the
    # kernel's reach after it in its run are aligned, so that only those are held (memory
    # stays flat); a window ends at the reference (whose correction is zero) and skips
    # skipped frames
    runs = [range(ref + 1, n), range(ref - 1, -1, -1)]
    bar = tqdm(total=sum(len(run) for run in runs), desc="colour alignment" if signal == "color" else "shape alignment",
               unit="frame", disable=not progress)
    # small vectors and sparse products alternate with the closest-point queries: OpenBLAS's
    # spinning pool only slows them down (docs/design-notes.md, single-blas)
    with numpy_blas_single_thread(), bar:
        for run in runs:
            steps: dict[int, np.ndarray] = {ref: np.zeros((tracked.n_vertices, 3))}
            pending: list[_Aligned] = []
            for t in run:
                nb = t - 1 if t > ref else t + 1
                if t not in skipped:
                    a = _align(tracked, get(t), t, ref_colors, basis, adjacency, meter, corrections.get(nb), opt,
                               signal)
                    corrections[t] = a.nodes
                    older = nb - 1 if nb < t else nb + 1
                    if older != ref:
                        corrections.pop(older, None)  # only the neighbour is needed: memory stays flat
                    steps[t] = a.step
                    pending.append(a)
                while pending and abs(t - pending[0].t) >= r:
                    settle(pending.pop(0), steps)
                for k in [k for k in steps if abs(k - t) > 2 * r]:
                    del steps[k]
                bar.update()
            for a in pending:
                settle(a, steps)
    out.stats["visible"] = visible
    out.stats["photometric" if signal == "color" else "shape_alignment"] = {
        "mean_mm": moved, "max_mm": largest, "nodes_scaled_back": scaled_back, "settings": asdict(opt)}
    return out


def refine_segments(segments: Sequence[Segment], frames: Sequence[str | os.PathLike[str]],
                    settings: PhotometricSettings | None = None, progress: bool = False,
                    skip: Sequence[int] = ()) -> list[Segment]:
    """:func:`refine_with_colors` on every segment of a tracked sequence.

    Parameters
    ----------
    segments
        :func:`pano4d.track.track_segments`' result.
    frames
        The whole sequence's frame files, in order (coloured).
    settings
        :class:`PhotometricSettings`.
    progress
        A progress bar.
    skip
        Frames of the sequence left as tracked, besides those the tracking flags
        ``decimated`` (simplified before tracking: their surface points are not on the
        file's triangles).

    Returns
    -------
    The segments, each refined.
    """
    files = list(frames)
    out = []
    for sg in segments:
        a, b = sg.start, sg.stop
        flags = sg.tracked.stats.get("flags") or []
        own = {k - a for k in skip if a <= k < b} | {n for n, fl in enumerate(flags) if "decimated" in fl}
        out.append(Segment(a, refine_with_colors(sg.tracked, files[a:b], settings, progress, skip=sorted(own))))
    return out


def aligns_colors(kinds: Sequence[str | None], settings: PhotometricSettings) -> bool:
    """Whether :func:`refine_segments` runs on frames of these colour kinds (``Mesh.color_kind``
    / ``Surface.color_kind`` per frame): every frame coloured, ``settings.enabled``, and for
    textures ``settings.textured``."""
    got = set(kinds)
    return bool(settings.enabled) and bool(got) and None not in got and (settings.textured or "texture" not in got)
