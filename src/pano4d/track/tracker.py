"""``track``: a folder of uncorrelated scans -> one tracked animation of the reference frame."""

from __future__ import annotations

import contextlib
import hashlib
import json
import os
import time
from collections import OrderedDict
from collections.abc import Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from pano4d._atomic import load_npz, save_npz
from pano4d.errors import InputError
from pano4d.io.animation import Animation
from pano4d.io.mesh import Mesh
from pano4d.match.zoomout import ZoomOutSettings, zoomout_refine
from pano4d.ops.nn import nearest_vertices
from pano4d.surface import Surface, SurfaceFiles, Topology
from pano4d.track.checks import check_frames, limit_size
from pano4d.track.frame import FrameResult, ReferenceContext, match_frame
from pano4d.track.reference import pick_reference
from pano4d.track.register import register_sequence
from pano4d.track.settings import FrameSettings, RefineSettings, TrackSettings
from pano4d.track.temporal import resolve_outliers, temporal_outliers

if TYPE_CHECKING:
    import torch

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
        ``(N, V, 3) float32`` metres: the reference mesh deformed onto each frame (it hugs
        the frame's surface, but is not projected onto it); ``vertices[reference]`` is the
        reference scan's vertices :attr:`reference_vertices`.
    reference
        Index of the reference frame.
    frame_face
        ``(N, V) int64`` face of frame ``n`` holding the closest point of tracked vertex ``i``
        on that frame's surface.
    frame_bary
        ``(N, V, 3) float32`` its barycentric coordinates in that face.
    confidence
        ``(N, V) float32`` in ``[0, 1]``: low where the tracked vertex is far from the
        frame's surface (a part the frame lacks, or a part the tracking lost), where one of
        its triangles is crumpled, and where the maps flagged an outlier.
    outlier
        ``(N, V) bool`` points the maps or the refinement flagged as outliers.
    frames
        ``N`` frame names (file names).
    topology
        Per frame :class:`~pano4d.surface.Topology`.
    stats
        Per-frame figures and timings (JSON-able); ``stats["visible"][n]`` holds frame ``n``'s
        visible-failure figures (:func:`pano4d.eval.visible.visible_failures`: ``crumpled``,
        ``flipped``, ``scan_farthest_mm``, ``uncovered_5mm``, ``uncovered_10mm``).
    raw
        ``(N, V, 3) float32`` the per-frame stage's points before the sequence refinement
        (for comparisons), or ``None``.
    matched
        ``(N, V) int64`` the matcher's vertex-to-vertex map per frame (baseline (a)).
    reference_vertices
        ``(V,) int64`` the reference scan's vertex each tracked vertex is (increasing): the
        reference's needle edges are collapsed before tracking
        (:attr:`~pano4d.track.settings.FrameSettings.reference_collapse`), so ``V`` can be
        below the scan's vertex count. ``None``: all of them, in order.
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
    reference_vertices: np.ndarray | None = None

    def scan_vertices(self) -> np.ndarray:
        """``(V,) int64`` :attr:`reference_vertices`, ``arange(V)`` where it is ``None``."""
        if self.reference_vertices is None:
            return np.arange(self.n_vertices, dtype=np.int64)
        return np.asarray(self.reference_vertices, np.int64)

    @property
    def n_frames(self) -> int:
        return int(self.vertices.shape[0])

    @property
    def n_vertices(self) -> int:
        return int(self.vertices.shape[1])

    def animation(self) -> Animation:
        """The tracked mesh as an :class:`~pano4d.io.animation.Animation`."""
        return Animation(self.faces, self.vertices.astype(np.float32), self.fps)

    def slice(self, a: int, b: int) -> Tracked:
        """Frames ``a:b`` (``a <= reference < b``), the reference's index and the per-frame
        stats shifted with them."""
        if not 0 <= a <= self.reference < b <= self.n_frames:
            raise ValueError(f"frames {a}:{b} must hold the reference frame {self.reference}")
        stats = dict(self.stats)
        for k in ("frames", "visible", "flags", "flag_details"):
            if isinstance(stats.get(k), list) and len(stats[k]) == self.n_frames:
                stats[k] = stats[k][a:b]
        stats["reference"] = self.reference - a
        return Tracked(self.faces, self.vertices[a:b], self.reference - a, self.frame_face[a:b], self.frame_bary[a:b],
                       self.confidence[a:b], self.outlier[a:b], self.frames[a:b], self.topology[a:b], stats,
                       None if self.raw is None else self.raw[a:b],
                       None if self.matched is None else self.matched[a:b], self.fps, self.reference_vertices)

    def arrays(self, prefix: str = "") -> dict[str, np.ndarray]:
        """What :meth:`save` writes: :data:`TRACKED_KEYS` plus ``fps`` and ``stats``, each key prefixed."""
        got = {"faces": self.faces.astype(np.int64, copy=False), "vertices": self.vertices.astype(np.float32, copy=False),
               "reference": np.int64(self.reference), "frame_face": self.frame_face.astype(np.int64, copy=False),
               "frame_bary": self.frame_bary.astype(np.float32, copy=False),
               "confidence": self.confidence.astype(np.float32, copy=False),
               "outlier": self.outlier.astype(bool, copy=False), "frames": np.array(self.frames, dtype=str),
               "fps": np.float64(self.fps), "reference_vertices": self.scan_vertices(),
               "stats": np.array(json.dumps({"topology": [t.to_json() for t in self.topology], **self.stats}))}
        return {prefix + k: v for k, v in got.items()}

    def save(self, path: str | os.PathLike[str]) -> None:
        """Write the ``.npz`` with exactly :data:`TRACKED_KEYS` (plus ``fps``, ``reference_vertices``,
        ``stats``), atomically."""
        save_npz(path, **self.arrays())


def load_tracked(path: str | os.PathLike[str]) -> Tracked:
    """Read a tracked ``.npz`` written by :meth:`Tracked.save`."""
    return tracked_from(load_npz(path), path=path)


def tracked_from(z: dict[str, np.ndarray], prefix: str = "", path=None) -> Tracked:
    """A :class:`Tracked` from the arrays :meth:`Tracked.arrays` gave (keys prefixed ``prefix``)."""
    missing = [prefix + k for k in TRACKED_KEYS if prefix + k not in z]
    if missing:
        raise InputError(f"not a tracked animation (missing {', '.join(missing)})", path)
    stats = json.loads(str(z[prefix + "stats"])) if prefix + "stats" in z else {}
    topo = [Topology(**t) for t in stats.pop("topology", [])]
    return Tracked(z[prefix + "faces"].astype(np.int64), z[prefix + "vertices"], int(z[prefix + "reference"]),
                   z[prefix + "frame_face"].astype(np.int64), z[prefix + "frame_bary"], z[prefix + "confidence"],
                   z[prefix + "outlier"].astype(bool), [str(s) for s in z[prefix + "frames"]], topo, stats,
                   fps=float(z[prefix + "fps"]) if prefix + "fps" in z else 30.0,
                   reference_vertices=(z[prefix + "reference_vertices"].astype(np.int64)
                                       if prefix + "reference_vertices" in z else None))


def _as_surfaces(frames: Sequence[Surface | Mesh | tuple[np.ndarray, np.ndarray]], names: Sequence[str] | None
                 ) -> tuple[Sequence[Surface], list[str]]:
    if isinstance(frames, SurfaceFiles):  # read as they are needed, not all held
        return frames, list(names) if names else frames.names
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


def _frame_key(settings: FrameSettings, reference: int, ref_name: str, model_id: str) -> str:
    """Key of the per-frame work files: what the per-frame stage depends on (its settings,
    the reference, the model), not the sequence stages after it."""
    blob = json.dumps({"frame": asdict(settings), "reference": reference, "ref": ref_name, "model": model_id},
                      sort_keys=True, default=str)
    return hashlib.sha256(blob.encode()).hexdigest()[:16]


def _digest(surface: Surface) -> str:
    """A short content hash of a mesh (a rewritten scan under the same name is not reused)."""
    h = hashlib.blake2b(digest_size=6)
    h.update(np.ascontiguousarray(surface.vertices).tobytes())
    h.update(np.ascontiguousarray(surface.faces).tobytes())
    return h.hexdigest()


class FrameStore:
    """The per-frame results on disk, one atomically written ``.npz`` per frame, read back
    on demand: a sequence of any length holds one or two frames' results in memory at a
    time, an interrupted run resumes, a rerun skips the frames already done.

    A file's name carries the frame's index and name, the key of everything the per-frame
    stage depends on, and the content hash of the frame (and of its neighbour, whose map
    it holds), so an edited scan is recomputed.
    """

    def __init__(self, folder: Path, key: str, names: Sequence[str], digests: Sequence[str],
                 neighbours: Sequence[int], first: int = 0) -> None:
        self.folder = folder
        self.first = int(first)  # the sequence index of frame 0 (a segment's frames keep their numbers)
        folder.mkdir(parents=True, exist_ok=True)
        self.key = key
        self.names = list(names)
        self.digests = list(digests)
        self.neighbours = list(neighbours)

    def path(self, n: int) -> Path:
        safe = "".join(c if c.isalnum() or c in "._-" else "_" for c in self.names[n])
        nb = self.neighbours[n]
        tag = self.digests[n] + ("" if nb < 0 else "-" + self.digests[nb])
        return self.folder / f"frame_{self.first + n:05d}_{safe}_{self.key}_{tag}.npz"

    def get(self, n: int, n_vertices: int | None = None) -> FrameResult | None:
        """Frame ``n``'s result, or ``None`` when it is missing, damaged or of another reference size."""
        path = self.path(n)
        if not path.exists():
            return None
        r = _load_frame(path)
        if r is None or (n_vertices is not None and len(r.face) != n_vertices):
            return None
        return r

    def neighbour_map(self, n: int, n_vertices: int) -> np.ndarray | None:
        """Frame ``n``'s ``(V_prev,) int64`` map from its neighbour's scan, read alone (the file's
        distance fields are not read); ``None`` as :meth:`get` gives it, or when the file
        holds no map from this store's neighbour of ``n``."""
        if self.neighbours[n] < 0:
            return None
        try:
            z = load_npz(self.path(n), ["neighbour", "neighbour_map", "face"])
        except (InputError, KeyError):
            return None
        if int(z["neighbour"]) != self.neighbours[n] or len(z["face"]) != n_vertices:
            return None
        return z["neighbour_map"].astype(np.int64)

    def put(self, n: int, r: FrameResult) -> None:
        # stored, not deflated: floats barely compress (a 19k-vertex march frame 6.3 MB stored,
        # 5.4 MB at the default level, 5.5 at level 1) and deflating took 0.38 s (level 1: 0.22)
        # against 0.01 s per frame
        save_npz(self.path(n), compressed=False, stats=np.array(json.dumps(r.stats)), **r.arrays())

    def frame_geodesic(self) -> _LazyField:
        """A sequence whose item ``n`` reads frame ``n``'s distance fields from its file."""
        return _LazyField(self, "frame_geodesic")


class _LazyField:
    """``store_field[n]``: one array of frame ``n``'s file, read when asked for."""

    def __init__(self, store: FrameStore, name: str) -> None:
        self.store, self.name = store, name

    def __len__(self) -> int:
        return len(self.store.names)

    def __getitem__(self, n: int) -> np.ndarray:
        return load_npz(self.store.path(n), [self.name])[self.name]


class _StoredRows:
    """An ``(N, V, A)`` array kept in an unnamed temporary file (in the work folder) and read
    a frame at a time: ``rows.put(n, a)`` fills frame ``n``, ``rows[frames, idx]`` gives
    ``(m, A)`` (``frames`` one frame or one per row), ``rows[n, idx] = values`` writes. It
    stands in for an in-memory array of ``dtype`` (the same values) without holding ``N``
    frames' rows: :func:`~pano4d.track.temporal.resolve_outliers` reads each frame's inlier
    neighbours, a window of frames that moves with it. The file is gone when it is closed
    or the process ends.
    """

    def __init__(self, folder: Path, shape: tuple[int, int, int], dtype=np.float16, keep: int = 4) -> None:
        import tempfile

        self.shape, self.dtype, self.keep = tuple(int(x) for x in shape), np.dtype(dtype), keep
        self._row = self.shape[1] * self.shape[2]
        self._fh = tempfile.TemporaryFile(dir=folder)
        self._fh.truncate(self.shape[0] * self._row * self.dtype.itemsize)
        self._cache: OrderedDict[int, np.ndarray] = OrderedDict()

    def close(self) -> None:
        self._fh.close()
        self._cache.clear()

    def put(self, n: int, values: np.ndarray) -> None:
        """Frame ``n``'s ``(V, A)`` rows."""
        a = np.ascontiguousarray(np.asarray(values).astype(self.dtype).reshape(self.shape[1:]))
        self._fh.seek(n * self._row * self.dtype.itemsize)
        self._fh.write(a.tobytes())
        if n in self._cache:
            self._cache[n] = a

    def frame(self, n: int) -> np.ndarray:
        """``(V, A)`` frame ``n``'s rows."""
        got = self._cache.get(n)
        if got is not None:
            self._cache.move_to_end(n)
            return got
        self._fh.seek(n * self._row * self.dtype.itemsize)
        got = np.frombuffer(self._fh.read(self._row * self.dtype.itemsize), self.dtype).reshape(self.shape[1:]).copy()
        self._cache[n] = got
        if len(self._cache) > self.keep:
            self._cache.popitem(last=False)
        return got

    def __getitem__(self, key: tuple) -> np.ndarray:
        frames, idx = key
        idx = np.asarray(idx, np.int64)
        frames = np.broadcast_to(np.asarray(frames, np.int64), idx.shape)
        out = np.empty((len(idx), self.shape[2]), self.dtype)
        for m in np.unique(frames):
            sel = frames == m
            out[sel] = self.frame(int(m))[idx[sel]]
        return out

    def __setitem__(self, key: tuple, values: np.ndarray) -> None:
        n, idx = int(key[0]), np.asarray(key[1], np.int64)
        a = self.frame(n)
        a[idx] = values
        self.put(n, a)


def _load_frame(path: Path) -> FrameResult | None:
    try:
        z = load_npz(path)
        return FrameResult(z["face"].astype(np.int64), z["bary"].astype(np.float64), z["points"].astype(np.float64),
                           z["confidence"], z["outlier"].astype(bool), z["geodesic"], z["matched"].astype(np.int64),
                           z["frame_geodesic"], json.loads(str(z["stats"])), int(z["neighbour"]),
                           z["neighbour_map"].astype(np.int64))
    except (InputError, KeyError):
        return None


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


def _frame_task(ctx: ReferenceContext, vertices: np.ndarray, faces: np.ndarray, name: str, n: int,
                neighbour: tuple[np.ndarray, np.ndarray, str, int] | None = None) -> FrameResult:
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
    nb = None if neighbour is None else Surface(neighbour[0], neighbour[1], neighbour[2], validate=False)
    with threadpool_limits(threads):
        return match_frame(ctx, Surface(vertices, faces, name, validate=False), n, nb,
                           -1 if neighbour is None else neighbour[3])


def neighbour_of(n: int, reference: int, skip: frozenset[int] | set[int] = frozenset()) -> int:
    """The frame a frame is registered from: the nearest one on the reference's side that is
    not in ``skip`` (frames whose content does not belong: their fit would lead the next
    frames astray; ``bench/hardening.py`` measured a frame lying down sending the frames after
    it 388 mm off before they stepped over it)."""
    if n == reference:
        return -1
    step = -1 if n > reference else 1
    m = n + step
    while m != reference and m in skip:
        m += step
    return m


#: per-frame tasks in flight on a Dask cluster, per worker thread (the others wait here as
#: file names, so memory stays flat however many frames the take has)
IN_FLIGHT_PER_THREAD = 2


def _match_frames(ctx: ReferenceContext, surfaces: list[Surface], store: FrameStore, reference: int,
                  ident: FrameResult, client, progress: bool) -> None:
    """The per-frame stage for every frame not in ``store`` yet (in order here, or as Dask
    tasks on ``client``); each result goes to its file as soon as it is done and every
    frame's caches are dropped, so memory stays flat in the number of frames."""
    N = len(surfaces)
    V = ctx.n_vertices
    use_nb = ctx.settings.neighbour_map
    todo = [n for n in range(N) if store.get(n, V) is None]
    if reference in todo:
        store.put(reference, ident)
        todo.remove(reference)
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=N, initial=N - len(todo), desc="tracking frames", unit="frame")

    def done(n: int, r: FrameResult) -> None:
        store.put(n, r)
        surfaces[n].drop_caches()
        if bar is not None:
            bar.update()

    if client is None:
        # from the reference outwards: each frame's neighbour is the frame just matched, whose
        # descriptors and basis are still there (kept one frame longer, then dropped)
        order = sorted(todo, key=lambda n: (n < reference, abs(n - reference)))
        kept = -1
        for n in order:
            nb = store.neighbours[n] if use_nb else -1
            store.put(n, match_frame(ctx, surfaces[n], n, surfaces[nb] if nb >= 0 else None, nb))
            if kept >= 0 and kept != reference:
                surfaces[kept].drop_caches()
            kept = n
            if bar is not None:
                bar.update()
        if kept >= 0 and kept != reference:
            surfaces[kept].drop_caches()
    else:
        from distributed import as_completed

        shared = _broadcast(client, ctx)

        def arrays(n: int):
            nb = store.neighbours[n] if use_nb else -1
            if nb < 0:
                return None
            return surfaces[nb].vertices, surfaces[nb].faces, surfaces[nb].name, nb

        # a bounded number of frames in flight (IN_FLIGHT_PER_THREAD per thread the cluster
        # has now: workers may join or leave): the frames' arrays go out as the workers free
        # up, not all at once
        pending = list(reversed(todo))
        futures: dict = {}
        running = as_completed()

        def top_up() -> None:
            window = max(2, IN_FLIGHT_PER_THREAD * sum(client.nthreads().values()))
            while pending and len(futures) < window:
                n = pending.pop()
                fut = client.submit(_frame_task, shared, surfaces[n].vertices, surfaces[n].faces, store.names[n], n,
                                    arrays(n), pure=False)
                futures[fut] = n
                running.add(fut)

        top_up()
        for fut in running:
            done(futures.pop(fut), fut.result())
            fut.release()
            top_up()
    if bar is not None:
        bar.close()


def _broadcast(client, value, tries: int = 5, wait_s: float = 1.0):
    """``client.scatter(value, broadcast=True)``, tried again while a worker that has just died
    is still on the scheduler's list: the scheduler's ``replicate`` then raises a ``KeyError``
    naming the dead worker's address (seen in CI with a worker killed mid-run), or the comm
    to it closes (``CommClosedError``, an ``OSError``). The scheduler drops the worker within
    its heartbeat, so a later try lands."""
    for k in range(tries - 1):
        try:
            return client.scatter(value, broadcast=True, hash=False)
        except (KeyError, OSError):
            time.sleep(wait_s * (k + 1))
    return client.scatter(value, broadcast=True, hash=False)  # the last try raises what it meets


@dataclass
class _Maps:
    """The per-frame stage's results of a whole sequence (``N`` frames, ``V`` reference
    vertices), gathered from the store: ``points``, ``bary`` ``(N, V, 3)``, ``face``,
    ``matched`` ``(N, V)``, ``confidence``, ``outlier`` ``(N, V)``, ``geodesic`` ``(N, V, A)
    float16`` (read from the store as it is needed, :class:`_StoredRows`) and the per-frame stats."""

    points: np.ndarray
    face: np.ndarray
    bary: np.ndarray
    confidence: np.ndarray
    outlier: np.ndarray
    geodesic: _StoredRows | None
    matched: np.ndarray
    stats: list[dict]


def _gather(store: FrameStore, N: int, V: int, stack: contextlib.ExitStack) -> _Maps:
    """The per-frame results of every frame in ``store``, each file read once; the distance
    fields go to a temporary file (:class:`_StoredRows`, closed with ``stack``), read as the
    refinement needs them."""
    A = load_npz(store.path(0), ["geodesic"])["geodesic"].shape[1]
    geo = _StoredRows(store.folder, (N, V, A))
    stack.callback(geo.close)
    m = _Maps(np.empty((N, V, 3)), np.empty((N, V), np.int64), np.empty((N, V, 3)), np.empty((N, V), np.float32),
              np.empty((N, V), bool), geo, np.empty((N, V), np.int64), [])
    keys = ("points", "face", "bary", "confidence", "outlier", "matched", "geodesic", "stats")
    for n in range(N):
        z = load_npz(store.path(n), keys)
        m.points[n], m.face[n], m.bary[n] = z["points"], z["face"], z["bary"]
        m.confidence[n], m.outlier[n], m.matched[n] = z["confidence"], z["outlier"], z["matched"]
        geo.put(n, z["geodesic"])
        m.stats.append(json.loads(str(z["stats"])))
    return m


def _refine_maps(surfaces: list[Surface], maps: _Maps, store: FrameStore, ctx: ReferenceContext, reference: int,
                 st: RefineSettings, fps: float) -> tuple[np.ndarray, dict]:
    """The paper's refinement of the reference maps in place (temporal outliers, re-solve);
    returns every point flagged on the way ``(N, V) bool`` and per-pass figures."""
    flagged = maps.outlier.copy()
    info: dict = {}
    fg = store.frame_geodesic()
    for it in range(st.iterations):
        tout = temporal_outliers(maps.points, reference, st, fps=fps)
        out = (maps.outlier if it == 0 else np.zeros_like(maps.outlier)) | tout
        out[reference] = False
        flagged |= out
        moved = resolve_outliers(surfaces, maps.points, maps.face, maps.bary, out, maps.geodesic, fg,
                                 ctx.geodesic.astype(np.float64), st, release=True)
        info[f"pass_{it}"] = {"temporal_outliers": float(tout.mean()), "resolved": int(moved)}
    return flagged, info


def reanchor_map(reference: Surface, surface: Surface, points: np.ndarray, confidence: np.ndarray,
                 settings: ZoomOutSettings, device: str | torch.device = "cpu") -> tuple[np.ndarray, np.ndarray]:
    """The reference's map of one frame solved again from a seed: ZoomOut from ``reference``
    to ``surface`` (the per-frame stage's ``settings`` and both surfaces' cached bases),
    seeded by the frame vertex nearest each of ``points (V, 3)`` (the carried neighbour),
    weighted by ``confidence (V,)``.

    Returns ``(V, 3)`` the mapped frame vertices and ``(V,)`` their confidence (ZoomOut's:
    the seed's, halved where the map moved far from it)."""
    from pano4d.match.voting import Correspondence

    seed = nearest_vertices(surface.vertices, points, surface.kdtree)
    corr = Correspondence(seed, np.asarray(confidence, np.float32), np.ones(len(seed), bool))
    out = zoomout_refine(reference.vertices, reference.faces, surface.vertices, surface.faces, corr, settings,
                         src_basis=reference.basis(settings.k, settings.resolution),
                         tgt_basis=surface.basis(settings.k, settings.resolution), device=device)
    return surface.vertices[out.target_vertex], np.asarray(out.confidence, np.float64)


def track(frames: Sequence[Surface | Mesh | tuple[np.ndarray, np.ndarray]], matcher=None, reference: int | None = None,
          settings: TrackSettings | None = None, names: Sequence[str] | None = None, work: str | os.PathLike[str] | None = None,
          progress: bool = False, refine: bool = True, fps: float = 30.0, client=None,
          candidates: Sequence[int] | None = None, first: int = 0) -> Tracked:
    """Track a sequence of uncorrelated meshes: the reference frame moving through every frame.

    Three stages (``docs/track.md``): per frame, the reference's map and the neighbouring
    frame's map (independent frames: in parallel on ``client``); the paper's outlier
    re-solve of the reference maps; then, from the reference outwards, a deformation-graph
    registration of each frame from its tracked neighbour (:mod:`pano4d.track.register`),
    which cannot tear the surface.

    Parameters
    ----------
    frames
        ``N`` frames: :class:`~pano4d.surface.Surface`, :class:`~pano4d.io.mesh.Mesh` or
        ``(vertices (V_n, 3), faces (F_n, 3))``, metres; any connectivity per frame, holes
        and several components allowed.
    matcher
        A :class:`~pano4d.match.Matcher` (``None``: the shipped model on ``auto``, up ``z``).
    reference
        Reference frame index (``None``: low genus and the pose in the middle of the take,
        :func:`~pano4d.track.reference.pick_reference`).
    settings
        :class:`~pano4d.track.settings.TrackSettings`.
    names
        Frame names (file names), for messages and the output.
    work
        Folder for per-frame results, written atomically: an interrupted run resumes, a
        rerun skips the frames already done (keyed by the per-frame settings, the reference
        and the model). ``None``: a temporary folder, removed at the end.
    progress
        Progress bars.
    refine
        Run the sequence stages (outlier re-solve, registration); ``False`` gives the
        per-frame stage's surface points (for comparisons).
    fps
        Frame rate (scales the temporal thresholds; metadata of the output).
    client
        A ``distributed.Client``: the per-frame stage runs on its workers (the reference
        context is broadcast once, each task gets one frame's arrays and its neighbour's;
        work files are read and written here, so the workers need no shared disk).
        ``None``: in order, in this process. Both give the same result.
    candidates
        With ``reference=None``: choose the reference among these frames only (a segment's
        frames the previous reference could not cover, :mod:`pano4d.track.segments`).
    first
        The sequence index of ``frames[0]`` when these frames are a segment of a longer
        sequence: the work files are named and keyed by sequence index, so a segment that
        keeps a reference reuses the frames already matched to it.

    Returns
    -------
    :class:`Tracked`.

    Raises
    ------
    InputError
        No frames, a frame without triangles, frames in different units, ``reference`` out
        of range.
    """
    import tempfile

    from pano4d.match import Matcher

    st = settings if settings is not None else TrackSettings()
    if len(frames) == 0:
        raise InputError("no frames to track")
    surfaces, nm = _as_surfaces(frames, names)
    check_units(surfaces, nm)
    matcher = matcher if matcher is not None else Matcher(None)
    t_start = time.perf_counter()
    surfaces, simplified = limit_size(surfaces)
    checks = check_frames(surfaces, nm, fps, getattr(matcher, "up", "z"), simplified)
    # one read of each frame for both summaries (a comprehension: no loop variable keeps the
    # last frame alive afterwards)
    summaries = [(s.topology, s.shape_distribution if reference is None else None) for s in surfaces]
    topo = [t for t, _ in summaries]
    if reference is None:
        reference = pick_reference(topo, checks, candidates, distributions=[d for _, d in summaries])
    if not 0 <= reference < len(surfaces):
        raise InputError(f"reference frame {reference} out of range (0..{len(surfaces) - 1})")
    if isinstance(surfaces, SurfaceFiles):
        surfaces = surfaces.copy()  # this call's pins only
        surfaces.pin(reference)  # every stage comes back to it, with its caches
    scan = surfaces[reference]  # limit_size gave a copy: the caller's list keeps its frame
    kept = _collapse_reference(surfaces, reference, st.frame.reference_collapse)
    # the reference frame's points on the scan's own faces, for whoever reads the file (the
    # scan itself is not held: only the frames a stage needs are)
    scan_corners = _scan_corners(scan, kept) if kept is not None else None
    del scan
    t0 = time.perf_counter()
    ctx = ReferenceContext(surfaces[reference], matcher, st.frame)
    t_ref = time.perf_counter() - t0
    N, V = len(surfaces), ctx.n_vertices
    digests = [_digest(s) for s in surfaces]
    key = _frame_key(st.frame, first + reference, nm[reference] + digests[reference],
                     str(matcher.descriptor.meta.get("trained", "")) + str(matcher.descriptor.meta.get("net", "")))
    foreign = frozenset(n for n, c in enumerate(checks) if c.foreign)
    neighbours = [neighbour_of(n, reference, foreign) if st.frame.neighbour_map else -1 for n in range(N)]
    ident = _identity_result(ctx, reference)
    with contextlib.ExitStack() as stack:
        folder = Path(work) if work is not None else Path(stack.enter_context(tempfile.TemporaryDirectory()))
        store = FrameStore(folder, key, nm, digests, neighbours, first)
        _match_frames(ctx, surfaces, store, reference, ident, client, progress)
        t_frames = time.perf_counter() - t0 - t_ref
        maps = _gather(store, N, V, stack)
        raw = maps.points.astype(np.float32)
        t1 = time.perf_counter()
        refine_stats: dict = {}
        outlier = maps.outlier.copy()
        if refine and N >= 3:
            outlier, refine_stats = _refine_maps(surfaces, maps, store, ctx, reference, st.refine, fps)
        t_refine = time.perf_counter() - t1
        P, face, bary, conf = maps.points, maps.face, maps.bary, maps.confidence
        visible: list[dict] = []
        t2 = time.perf_counter()
        if refine and N >= 2:
            maps.geodesic = None  # the largest per-frame array; the registration does not read it
            weights = maps.confidence * ~outlier
            visible = [{} for _ in range(N)]
            # each frame's map row is read before that frame is yielded: the result takes its place
            for n, fit in register_sequence(surfaces, reference, P, weights, lambda n: store.neighbour_map(n, V),
                                            st.register, progress, fps=fps, skip=foreign,
                                            reanchor=lambda n, pts, conf: reanchor_map(ctx.surface, surfaces[n], pts, conf, st.frame.zoomout,
                                                                                         matcher.descriptor.device)):
                P[n], face[n], bary[n] = fit.vertices, fit.face, fit.bary
                conf[n] = fit.confidence * np.where(outlier[n], 0.75, 1.0)
                visible[n] = fit.stats
        t_register = time.perf_counter() - t2
    # the reference frame is the reference scan itself
    P[reference] = ident.points
    face[reference], bary[reference] = scan_corners if scan_corners is not None else (ident.face, ident.bary)
    if kept is not None and maps.matched is not None:
        maps.matched[reference] = kept  # the map's values are the frame's scan vertices, the reference's too
    conf[reference], outlier[reference] = ident.confidence, False
    stats = {"reference": int(reference), "frames": maps.stats, "visible": visible,
             "flags": [c.flags for c in checks], "flag_details": [c.details for c in checks],
             "seconds": {"reference": t_ref, "frames": t_frames, "refine": t_refine, "register": t_register},
             "refine": refine_stats, "settings": st.to_json()}
    out = Tracked(np.asarray(ctx.surface.faces, np.int64), P.astype(np.float32), int(reference), face,
                  bary.astype(np.float32), conf.astype(np.float32), outlier, list(nm), topo, stats, raw,
                  maps.matched, fps, kept)
    t3 = time.perf_counter()
    if refine and N >= 2 and st.shape.enabled:
        from pano4d.track.photometric import refine_with_colors

        # the points slid along each scan onto the reference's shape: what the registration's
        # point-to-plane closest points leave free (docs/track.md, step 6)
        out = refine_with_colors(out, lambda n: surfaces[n], st.shape, progress, skip=sorted(foreign),
                                 signal="shape")
    out.stats["seconds"]["shape"] = time.perf_counter() - t3
    out.stats["seconds"]["total"] = time.perf_counter() - t_start
    return out


def _collapse_reference(surfaces, reference: int, ratio: float) -> np.ndarray | None:
    """Put the reference scan with its needle edges collapsed in place of ``surfaces[reference]``
    (:func:`~pano4d.ops.clean.collapse_short_edges`); the scan's vertices kept, or ``None``
    where nothing was collapsed."""
    from pano4d.ops.clean import collapse_short_edges

    s = surfaces[reference]
    kept, faces = collapse_short_edges(s.vertices, s.faces, ratio)
    if len(kept) == s.n_vertices:
        return None
    surfaces[reference] = Surface(s.vertices[kept], faces, s.name, validate=False)
    return kept


def _scan_corners(scan: Surface, kept: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The reference frame's ``(V,)`` faces and ``(V, 3)`` barycentrics on the reference scan's
    own faces: a face of the scan at each kept vertex, a corner of weight one (an
    unreferenced vertex: its closest point on the scan)."""
    face = np.full(scan.n_vertices, -1, np.int64)
    corner = np.zeros(scan.n_vertices, np.int64)
    for j in range(3):
        face[scan.faces[:, j]] = np.arange(scan.n_faces)
        corner[scan.faces[:, j]] = j
    f, c = face[kept], corner[kept]
    bary = np.zeros((len(kept), 3))
    bary[np.arange(len(kept)), c] = 1.0
    loose = f < 0
    if loose.any():
        f[loose], bary[loose], _, _ = scan.closest.query(scan.vertices[kept[loose]])
    return f, bary
