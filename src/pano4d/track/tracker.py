"""``track``: a folder of uncorrelated scans -> one tracked animation of the reference frame."""

from __future__ import annotations

import hashlib
import json
import os
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from pano4d._atomic import load_npz, save_npz
from pano4d.errors import InputError
from pano4d.io.animation import Animation
from pano4d.io.mesh import Mesh
from pano4d.surface import Surface, Topology
from pano4d.track.frame import FrameResult, ReferenceContext, match_frame
from pano4d.track.reference import choose_reference
from pano4d.track.settings import TrackSettings
from pano4d.track.temporal import (
    register_frames,
    resolve_outliers,
    smooth_and_project,
    temporal_outliers,
)

#: Keys of a tracked ``.npz`` (``pano4d track --out``).
TRACKED_KEYS: tuple[str, ...] = ("faces", "vertices", "reference", "frame_face", "frame_bary", "confidence",
                                 "outlier", "frames")


@dataclass
class Tracked:
    """A tracked sequence: the reference mesh moving through every frame.

    Attributes
    ----------
    faces
        ``(F, 3) int64`` the reference frame's triangles.
    vertices
        ``(N, V, 3) float32`` metres; ``vertices[reference]`` is the reference scan.
    reference
        Index of the reference frame.
    frame_face
        ``(N, V) int64`` face of frame ``n`` holding reference vertex ``i``'s point.
    frame_bary
        ``(N, V, 3) float32`` its barycentric coordinates in that face.
    confidence
        ``(N, V) float32`` in ``[0, 1]``: low where the map was doubtful (outlier, far from
        the frame's surface, moved by the refinement).
    outlier
        ``(N, V) bool`` points flagged as outliers (re-solved by the refinement).
    frames
        ``N`` frame names (file names).
    topology
        Per frame :class:`~pano4d.surface.Topology`.
    stats
        Per-frame figures and timings (JSON-able).
    raw
        ``(N, V, 3) float32`` the per-frame stage's points before the sequence refinement
        (for comparisons), or ``None``.
    matched
        ``(N, V) int64`` the matcher's vertex-to-vertex map per frame (baseline (a)).
    """

    faces: np.ndarray
    vertices: np.ndarray
    reference: int
    frame_face: np.ndarray
    frame_bary: np.ndarray
    confidence: np.ndarray
    outlier: np.ndarray
    frames: list[str]
    topology: list[Topology] = field(default_factory=list)
    stats: dict = field(default_factory=dict)
    raw: np.ndarray | None = None
    matched: np.ndarray | None = None
    fps: float = 30.0

    @property
    def n_frames(self) -> int:
        return int(self.vertices.shape[0])

    @property
    def n_vertices(self) -> int:
        return int(self.vertices.shape[1])

    def animation(self) -> Animation:
        """The tracked mesh as an :class:`~pano4d.io.animation.Animation`."""
        return Animation(self.faces, self.vertices.astype(np.float32), self.fps)

    def save(self, path: str | os.PathLike[str]) -> None:
        """Write the ``.npz`` with exactly :data:`TRACKED_KEYS` (plus ``fps``, ``stats``), atomically."""
        save_npz(path, faces=self.faces.astype(np.int64), vertices=self.vertices.astype(np.float32),
                 reference=np.int64(self.reference), frame_face=self.frame_face.astype(np.int64),
                 frame_bary=self.frame_bary.astype(np.float32), confidence=self.confidence.astype(np.float32),
                 outlier=self.outlier.astype(bool), frames=np.array(self.frames, dtype=str),
                 fps=np.float64(self.fps),
                 stats=np.array(json.dumps({"topology": [t.to_json() for t in self.topology], **self.stats})))


def load_tracked(path: str | os.PathLike[str]) -> Tracked:
    """Read a tracked ``.npz`` written by :meth:`Tracked.save`."""
    z = load_npz(path)
    missing = [k for k in TRACKED_KEYS if k not in z]
    if missing:
        raise InputError(f"not a tracked animation (missing {', '.join(missing)})", path)
    stats = json.loads(str(z["stats"])) if "stats" in z else {}
    topo = [Topology(**t) for t in stats.pop("topology", [])]
    return Tracked(z["faces"].astype(np.int64), z["vertices"], int(z["reference"]), z["frame_face"].astype(np.int64),
                   z["frame_bary"], z["confidence"], z["outlier"].astype(bool), [str(s) for s in z["frames"]],
                   topo, stats, fps=float(z["fps"]) if "fps" in z else 30.0)


def _as_surfaces(frames: Sequence[Surface | Mesh | tuple[np.ndarray, np.ndarray]], names: Sequence[str] | None
                 ) -> tuple[list[Surface], list[str]]:
    out, nm = [], []
    for n, fr in enumerate(frames):
        if isinstance(fr, Surface):
            s = fr
        elif isinstance(fr, Mesh):
            s = Surface(fr.vertices, fr.faces, fr.name, validate=False)
        else:
            v, f = fr
            s = Surface(v, f, names[n] if names else f"frame {n}")
        out.append(s)
        nm.append(names[n] if names else (s.name or f"frame_{n:04d}"))
    return out, nm


def check_units(surfaces: Sequence[Surface], names: Sequence[str]) -> None:
    """Refuse a sequence whose frames differ in size by more than 20x (mixed units: mm beside m)."""
    diag = np.array([s.diagonal for s in surfaces])
    med = float(np.median(diag))
    for d, name in zip(diag, names, strict=True):
        if med > 0 and not (med / 20.0 <= d <= med * 20.0):
            raise InputError(f"frame is {d / med:.3g}x the size of the others (bounding-box diagonal "
                             f"{d:.4g} vs median {med:.4g}): frames in different units?", name)


def _settings_key(settings: TrackSettings, reference: int, ref_name: str, model_id: str) -> str:
    blob = json.dumps({"settings": settings.to_json(), "reference": reference, "ref": ref_name, "model": model_id},
                      sort_keys=True, default=str)
    return hashlib.sha256(blob.encode()).hexdigest()[:16]


def _digest(surface: Surface) -> str:
    """A short content hash of a mesh (a rewritten scan under the same name is not reused)."""
    h = hashlib.blake2b(digest_size=6)
    h.update(np.ascontiguousarray(surface.vertices).tobytes())
    h.update(np.ascontiguousarray(surface.faces).tobytes())
    return h.hexdigest()


def _work_file(work: Path, key: str, n: int, name: str, digest: str) -> Path:
    safe = "".join(c if c.isalnum() or c in "._-" else "_" for c in name)
    return work / f"frame_{n:05d}_{safe}_{key}_{digest}.npz"


def _load_frame(path: Path) -> FrameResult | None:
    try:
        z = load_npz(path)
        return FrameResult(z["face"].astype(np.int64), z["bary"].astype(np.float64), z["points"].astype(np.float64),
                           z["confidence"], z["outlier"].astype(bool), z["geodesic"], z["matched"].astype(np.int64),
                           z["frame_geodesic"], json.loads(str(z["stats"])))
    except (InputError, KeyError):
        return None


def _save_frame(path: Path, r: FrameResult) -> None:
    save_npz(path, stats=np.array(json.dumps(r.stats)), **r.arrays())


def _identity_result(ctx: ReferenceContext, n: int) -> FrameResult:
    """The reference frame tracked onto itself: every vertex is its own point."""
    s = ctx.surface
    V = s.n_vertices
    face = np.zeros(V, np.int64)
    bary = np.zeros((V, 3))
    corner = np.zeros(V, np.int64)
    for j in range(3):  # a face containing each vertex, and the vertex's corner in it
        face[s.faces[:, j]] = np.arange(s.n_faces)
        corner[s.faces[:, j]] = j
    bary[np.arange(V), corner] = 1.0
    used = s.used
    if not used.all():  # an unreferenced vertex: its closest surface point
        f, b, _, _ = s.closest.query(s.vertices[~used])
        face[~used], bary[~used] = f, b
    conf = used.astype(np.float32)
    geo = ctx.geodesic.astype(np.float32)
    return FrameResult(face, bary, s.vertices.copy(), conf, np.zeros(V, bool), geo, np.arange(V, dtype=np.int64),
                       geo, {"frame": n, "reference": True, "seconds": {}})


def _frame_task(ctx: ReferenceContext, vertices: np.ndarray, faces: np.ndarray, name: str, n: int) -> FrameResult:
    """One frame on a Dask worker, with as many threads as the worker has."""
    import torch
    from threadpoolctl import threadpool_limits

    try:
        from distributed import get_worker

        threads = max(1, int(get_worker().state.nthreads))
    except (ImportError, ValueError):
        threads = 1
    import numba

    torch.set_num_threads(threads)
    numba.set_num_threads(min(threads, numba.config.NUMBA_NUM_THREADS))
    with threadpool_limits(threads):
        return match_frame(ctx, Surface(vertices, faces, name, validate=False), n)


def track(frames: Sequence[Surface | Mesh | tuple[np.ndarray, np.ndarray]], matcher=None, reference: int | None = None,
          settings: TrackSettings | None = None, names: Sequence[str] | None = None, work: str | os.PathLike[str] | None = None,
          progress: bool = False, refine: bool = True, fps: float = 30.0, client=None) -> Tracked:
    """Track a sequence of uncorrelated meshes: reference frame -> every frame.

    Parameters
    ----------
    frames
        ``N`` frames: :class:`~pano4d.surface.Surface`, :class:`~pano4d.io.mesh.Mesh` or
        ``(vertices (V_n, 3), faces (F_n, 3))``, metres; any connectivity per frame, holes
        and several components allowed.
    matcher
        A :class:`~pano4d.match.Matcher` (``None``: the shipped model on ``auto``, up ``z``).
    reference
        Reference frame index (``None``: lowest genus, :func:`choose_reference`).
    settings
        :class:`~pano4d.track.settings.TrackSettings`.
    names
        Frame names (file names), for messages and the output.
    work
        Folder for per-frame results, written atomically: an interrupted run resumes, a
        rerun skips the frames already done (keyed by settings, reference and model).
    progress
        Progress bar over frames.
    refine
        Run the sequence refinement (temporal outliers, re-solve, smoothing); ``False``
        gives the per-frame stage's points (for comparisons).
    fps
        Frame rate (metadata of the output).
    client
        A ``distributed.Client``: the frames are matched on its workers (the reference
        context is broadcast once, each task gets one frame's arrays; work files are read
        and written here, so the workers need no shared disk). ``None``: in order, in this
        process. Both give the same result.

    Returns
    -------
    :class:`Tracked`.

    Raises
    ------
    InputError
        No frames, a frame without triangles, frames in different units, ``reference`` out
        of range.
    """
    from pano4d.match import Matcher

    st = settings if settings is not None else TrackSettings()
    if len(frames) == 0:
        raise InputError("no frames to track")
    surfaces, nm = _as_surfaces(frames, names)
    check_units(surfaces, nm)
    t_start = time.perf_counter()
    topo = [s.topology for s in surfaces]
    if reference is None:
        reference = choose_reference(topo)
    if not 0 <= reference < len(surfaces):
        raise InputError(f"reference frame {reference} out of range (0..{len(surfaces) - 1})")
    matcher = matcher if matcher is not None else Matcher(None)
    t0 = time.perf_counter()
    ctx = ReferenceContext(surfaces[reference], matcher, st)
    t_ref = time.perf_counter() - t0
    wdir = Path(work) if work is not None else None
    key = _settings_key(st, reference, nm[reference] + _digest(surfaces[reference]),
                        str(matcher.descriptor.meta.get("trained", "")) + str(matcher.descriptor.meta.get("net", "")))
    if wdir is not None:
        wdir.mkdir(parents=True, exist_ok=True)

    def work_path(n: int) -> Path | None:
        return _work_file(wdir, key, n, nm[n], _digest(surfaces[n])) if wdir is not None else None

    def done(n: int) -> FrameResult | None:
        path = work_path(n)
        if path is not None and path.exists():
            r = _load_frame(path)
            if r is not None and len(r.face) == ctx.n_vertices:
                return r
        return None

    def keep(n: int, r: FrameResult) -> FrameResult:
        path = work_path(n)
        if path is not None:
            _save_frame(path, r)
        if n != reference:
            surfaces[n].drop_described()
        return r

    found: dict[int, FrameResult] = {}
    for n in range(len(surfaces)):
        r = done(n)
        if r is not None:
            found[n] = r
    if reference not in found:
        found[reference] = keep(reference, _identity_result(ctx, reference))
    todo = [n for n in range(len(surfaces)) if n not in found]
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=len(surfaces), initial=len(surfaces) - len(todo), desc="tracking frames", unit="frame")
    if client is None:
        for n in todo:
            found[n] = keep(n, match_frame(ctx, surfaces[n], n))
            if bar is not None:
                bar.update()
    else:
        from distributed import as_completed

        shared = client.scatter(ctx, broadcast=True, hash=False)
        futures = {client.submit(_frame_task, shared, surfaces[n].vertices, surfaces[n].faces, nm[n], n,
                                 pure=False): n for n in todo}
        for fut in as_completed(futures):
            n = futures[fut]
            found[n] = keep(n, fut.result())
            if bar is not None:
                bar.update()
    if bar is not None:
        bar.close()
    results = [found[n] for n in range(len(surfaces))]
    t_frames = time.perf_counter() - t0 - t_ref
    N = len(results)
    P = np.stack([r.points for r in results])
    face = np.stack([r.face for r in results])
    bary = np.stack([r.bary for r in results])
    conf = np.stack([r.confidence for r in results]).astype(np.float32)
    outlier = np.stack([r.outlier for r in results])
    geo = np.stack([r.geodesic for r in results]).astype(np.float64)
    raw = P.astype(np.float32)
    matched = np.stack([r.matched for r in results])
    t1 = time.perf_counter()
    refine_stats: dict = {}
    if refine and N >= 3:
        flagged = outlier.copy()
        for it_ in range(st.refine_iterations):
            tout = temporal_outliers(P, reference, st, fps=fps)
            out = (outlier if it_ == 0 else np.zeros_like(outlier)) | tout
            out[reference] = False
            flagged |= out
            moved = resolve_outliers(surfaces, P, face, bary, out, geo, [r.frame_geodesic for r in results],
                                     ctx.geodesic.astype(np.float64), st)
            refine_stats[f"pass_{it_}"] = {"temporal_outliers": float(tout.mean()), "resolved": int(moved)}
        if st.coherent:
            P, face, bary, _ = register_frames(ctx, surfaces, P, reference, st)
        for _ in range(st.smooth_iterations if st.smooth > 0 else 0):
            # mu is set for 30 fps: the same cut-off in Hz at another rate is mu (fps / 30)^4
            P, face, bary, _ = smooth_and_project(surfaces, P, reference, st.smooth * (fps / 30.0) ** 4)
        conf = np.where(flagged & ~outlier, 0.5 * conf, conf).astype(np.float32)
        outlier = flagged
    t_refine = time.perf_counter() - t1
    # the reference frame is the reference scan itself
    ident = results[reference]  # _identity_result, as computed (or read back) above
    P[reference], face[reference], bary[reference] = ident.points, ident.face, ident.bary
    conf[reference], outlier[reference] = ident.confidence, False
    stats = {"reference": int(reference), "frames": [r.stats for r in results],
             "seconds": {"reference": t_ref, "frames": t_frames, "refine": t_refine,
                         "total": time.perf_counter() - t_start},
             "refine": refine_stats, "settings": st.to_json()}
    return Tracked(np.asarray(ctx.surface.faces, np.int64), P.astype(np.float32), int(reference), face,
                   bary.astype(np.float32), conf, outlier, list(nm), topo, stats, raw, matched, fps)
