"""Parameters of the tracker, nested by sub-stage (one frozen value, saved with every run).

``TrackSettings.frame`` is the per-frame stage (it keys the resumable work files),
``refine`` the paper's outlier re-solve, ``register`` the deformation-graph registration.
Temporal figures are given at 30 fps; :func:`per_frame_scale` is the one place where the
sequence's frame rate scales them.
"""

from __future__ import annotations

import json
import os
from dataclasses import asdict, dataclass, field, fields, is_dataclass, replace

from pano4d.match.zoomout import ZoomOutSettings
from pano4d.track.register import RegisterSettings


def per_frame_scale(fps: float) -> float:
    """``(30 / fps)^2``: how a per-frame acceleration set at 30 fps scales at ``fps`` (a true
    acceleration moves a point ``a / fps^2`` per frame)."""
    return (30.0 / float(fps)) ** 2


@dataclass(frozen=True)
class FrameSettings:
    """The per-frame stage (:func:`pano4d.track.frame.match_frame`; independent frames).

    Attributes
    ----------
    zoomout
        ZoomOut of the reference -> frame map: the matcher's default. Coarser steps were
        as good on the tuning takes but lost on a turning one, where this map is weakest
        (spin kick: 3.64 against 3.10 cm, ``docs/benchmarks/track_zoomout.md``).
    neighbour_zoomout
        ZoomOut of the neighbour -> frame map: the matcher's default too. Coarser schedules
        gave the same mean map error in 0.3-0.7x the time (``docs/benchmarks/track_zoomout.md``),
        but in ``bench/track.py`` both (steps of 4 then 16, with and without local searches
        from 40 functions) lost the spin kick's last two frames (the scan 86-177 mm from the
        tracked surface, against 22.5 mm). The local searches made the whole tracker 0.82-0.86x
        the default's seconds per frame (dance, spin kick); the coarser steps alone were not
        faster at all in that run (1.12x, the run also compiling its kernels).
    neighbour_map
        Also match the neighbouring frame on the reference's side (``n - 1`` after the
        reference, ``n + 1`` before it) to this frame: a map between close poses, which the
        registration carries the previous tracked frame through. On the demo's 10-fps
        jumping jacks it was 0.76 cm off (0.1 % beyond 5 cm) where the reference's map was
        2.67 cm off (7.6 %).
    fit_k
        Laplace–Beltrami functions of the reference in which the displacement field
        ``frame point - reference vertex`` is fitted (a robust, smooth summary of the
        map; outliers are what it cannot explain).
    fit_ridge
        Ridge weight on the fit's coefficients, times their eigenvalues (unit-area mesh).
    fit_iterations
        Reweighted least-squares passes (Cauchy weights on the residuals).
    detail_iterations
        Averaging passes over the reference's edges that bring the fit's residual back in.
    map_outlier_cm
        A vertex whose matched point is farther than this from the fitted field is an
        outlier of the map (also: ``4`` robust standard deviations of the residuals).
    anchors
        Reference vertices (farthest-point sample) whose geodesic distances test geodesic
        consistency on each frame.
    geodesic_outlier
        Median relative geodesic distortion above which a vertex is an outlier.
    far_cm
        A point farther than this from the frame's surface before projection has no
        counterpart there (a merged or missing region): low confidence.
    reference_collapse
        The reference's edges shorter than this times both its median edge and the longest
        edge of their triangles are collapsed before
        anything is matched to it (:func:`pano4d.ops.clean.collapse_short_edges`: needle
        triangles of a marching-cubes or Poisson scan, whose shape flips when a vertex moves
        a hair, removed; every kept vertex stays the scan's). ``0``: the reference as read.
    """

    zoomout: ZoomOutSettings = field(default_factory=ZoomOutSettings)
    neighbour_zoomout: ZoomOutSettings = field(default_factory=ZoomOutSettings)
    neighbour_map: bool = True
    fit_k: int = 160
    fit_ridge: float = 1e-4
    fit_iterations: int = 3
    detail_iterations: int = 12
    map_outlier_cm: float = 4.0
    anchors: int = 32
    geodesic_outlier: float = 0.25
    far_cm: float = 2.0
    reference_collapse: float = 0.1

    def __post_init__(self) -> None:
        if not 0.0 <= self.reference_collapse < 1.0:
            raise ValueError("reference_collapse must be in [0, 1)")
        if self.fit_k < 2 or self.anchors < 3:
            raise ValueError(f"invalid frame settings {self}")
        if self.fit_ridge < 0:
            raise ValueError("fit_ridge must be >= 0")


@dataclass(frozen=True)
class RefineSettings:
    """The paper's outlier re-solve on the reference map's trajectories (``pano4d.track.temporal``).

    Attributes
    ----------
    temporal_outlier
        A point whose jump from the midpoint of its neighbours in time exceeds this many
        times the vertex's median jump (and ``temporal_floor_cm``) is a temporal outlier.
    temporal_floor_cm
        Jumps below this are never outliers (at 30 fps; scaled by :func:`per_frame_scale`).
    candidates
        Candidate surface points searched per outlier (nearest frame vertices around the
        prediction), the paper's *K*.
    candidate_radius_cm
        Candidates lie within this distance of the prediction.
    geodesic_weight
        Weight of ``E_geodesic`` against ``E_temporal`` (both in m^2; E_geodesic is
        averaged over the anchors).
    iterations
        Outlier detection + re-solve passes (0: the maps as they are).
    """

    temporal_outlier: float = 4.0
    temporal_floor_cm: float = 1.5
    candidates: int = 24
    candidate_radius_cm: float = 5.0
    geodesic_weight: float = 1.0
    iterations: int = 2

    def __post_init__(self) -> None:
        if self.candidates < 1 or self.geodesic_weight < 0 or self.iterations < 0:
            raise ValueError(f"invalid refine settings {self}")


@dataclass(frozen=True)
class SegmentSettings:
    """Where one reference cannot serve: the split into segments (:mod:`pano4d.track.segments`).

    A tracked frame *fails* when the scan's farthest point is over ``farthest_mm`` from the
    tracked surface and over ``uncovered`` of the scan's vertices lie beyond 1 cm (a part the
    reference lacks: a prop picked up, a garment opening, a second person), or when over
    ``crumpled`` of its triangles are crumpled. Failing runs shorter than the minimum length
    (and gaps between failing runs shorter than it) do not split.

    Attributes
    ----------
    enabled
        Split at all (``False``: one reference for the whole sequence).
    farthest_mm
        The scan's farthest point from the tracked surface, millimetres.
    uncovered
        Share of the scan's vertices farther than 1 cm. The tracker's worst frames on the
        held-out motions without new parts stay under 0.9 % (``docs/benchmarks/track.md``).
    crumpled
        Share of crumpled triangles (the worst tracked frame on the held-out motions: 0.26 %).
    min_seconds, min_frames
        A failing run (and a segment) lasts at least ``max(min_frames, min_seconds * fps)``
        frames.
    max_segments
        At most this many segments per sequence.
    """

    enabled: bool = True
    farthest_mm: float = 10.0
    uncovered: float = 0.02
    crumpled: float = 0.01
    min_seconds: float = 0.2
    min_frames: int = 3
    max_segments: int = 16

    def __post_init__(self) -> None:
        if self.min_frames < 1 or self.max_segments < 1 or self.min_seconds < 0:
            raise ValueError(f"invalid segment settings {self}")

    def min_length(self, fps: float) -> int:
        """The shortest failing run that splits, in frames."""
        return max(int(self.min_frames), int(round(self.min_seconds * float(fps))))


@dataclass(frozen=True)
class PhotometricSettings:
    """Settings of :func:`pano4d.track.photometric.refine_with_colors` (its module docstring):
    the colour-guided slide of coloured sequences' tracked points along their scans.

    Attributes
    ----------
    enabled
        Refine sequences with vertex colours (``pano4d run`` / ``pano4d track``).
    textured
        Refine textured sequences too. Off by default for its time: on the 20-frame textured
        wave of ``bench/color.py`` it added 18 points to the colour's share of the run's time
        (41 % against the goal's 30 %). It brought the mean error from 0.244 to 0.194 cm and
        the worst frame's from 0.45 to 0.27 cm, but the jitter from 1.33 to 2.80 mm (goal 2);
        with ``smoothing_s`` and the lighter ``temporal`` (a dev replay of the same tracked
        result): 0.178 / 0.41 / 0.277 cm mean / p95 / worst frame, jitter 1.73 mm. The texture
        is sampled at the scan's vertices, which aliases its finer detail.
    scales_m
        Smoothing scales of the colour field, coarse to fine, metres (``0``: the scan's own).
    iterations
        Gauss-Newton steps per scale.
    node_spacing_m
        The correction is a blend of nodes this far apart on the reference
        (:func:`pano4d.track.photometric.correction_basis`): smooth below it, so no triangle can fold.
    smoothness
        ``alpha``: the nodes' correction's smoothness over their graph.
    temporal
        ``beta``: its pull towards the neighbouring frame's correction (0.5 before
        ``smoothing_s`` took over the jitter).
    damping
        A step's own penalty (trust region), relative to ``s``.
    max_step_m
        Largest move of one step, metres.
    robust
        Colour residual (sRGB, [0, 1] scale) at which a vertex's weight halves.
    min_confidence
        Vertices below this tracking confidence take no colour term.
    skip_outliers
        Vertices the tracking flags as outliers of the reference's maps take none either (a
        merged contact or a hole shows another surface's colour). The shape alignment does not
        skip them: the flags describe the per-frame maps, which the registration had already
        set aside there, while the tracked point's confidence describes where it lies.
    smoothing_s
        Standard deviation, seconds, of the Gaussian over neighbouring frames with which each
        frame's correction is smoothed once they are aligned: a line fitted to the window's
        corrections by weighted least squares, taken at the frame (the weighted mean on a whole
        window; a window that the sequence's end or the reference cuts keeps a trend). Windows
        end at the reference, whose correction is zero; ``0``, or under a quarter of a frame
        (the default at 10 fps), turns it off. Each frame's own solve follows its colour's
        noise, while the drift it corrects is slow. On the 48-frame boxing and kick of
        ``bench/color.py`` (dev replays of the runs' tracked results) the default, 0.75
        frames at 30 fps, brought the jitter from 1.89 and 1.78 mm to 1.40 and 1.35 mm at the
        same mean error, and let ``temporal`` drop from 0.5 to 0.05 (mean 0.282 -> 0.266 and
        0.359 -> 0.335 cm at the same jitter).
    """

    enabled: bool = True
    textured: bool = False
    scales_m: tuple[float, ...] = (0.008, 0.004, 0.0)
    iterations: int = 2
    node_spacing_m: float = 0.02
    smoothness: float = 1.0
    temporal: float = 0.05
    damping: float = 0.1
    max_step_m: float = 0.004
    robust: float = 0.05
    min_confidence: float = 0.5
    smoothing_s: float = 0.025
    skip_outliers: bool = True


def shape_settings() -> PhotometricSettings:
    """The defaults of :attr:`TrackSettings.shape`: the colour alignment's solver with a coarser
    first scale (2 cm), denser nodes (1.5 cm), a longer smoothing in time (35 ms) and the maps'
    outliers kept.

    Dev replays on the shape-less tracked results of ``bench/track.py``'s motions, 2026-12-24,
    against the colour's defaults (mean / p95 / worst frame cm, jitter mm): spin kick 0.664 /
    2.72 / 1.03 / 3.31 -> 0.647 / 2.64 / 1.00 / 3.03; kick 0.482 / 1.97 / 1.12 / 1.93 -> 0.461 /
    1.77 / 0.99 / 1.81; the dance 0.259 / 0.71 / 0.51 / 1.50 -> 0.252 / 0.65 / 0.45 / 1.45, its
    worst frame's crumpled triangles 0.09 -> 0.11 %; the jumping jacks with holes 0.294 / 0.85 /
    0.50 / 3.0 -> 0.303 / 0.81 / 0.54 / 3.12 (``docs/track.md``, step 6). One change at a time:
    the 2 cm scale helped the twisting dance (0.53 -> 0.51 cm) and nothing else; the 1.5 cm
    nodes helped the kicks and the dances but raised the jitter by 0.1-0.2 mm and the dance's
    crumpling; 1.2 cm nodes crumpled more (0.30 -> 0.43 % on the twisting dance). A longer
    smoothing took the jitter back on the kicks and the twisting dance (50 ms: spin kick 3.54 ->
    2.91 mm, 80 ms worse on both kicks) but cost the jumping jacks' fast arms (25 / 35 / 50 ms:
    mean 0.297 / 0.303 / 0.313 cm, jitter 3.06 / 3.12 / 3.24 mm): 35 ms between them. Keeping the
    outliers helped a little everywhere (kick's worst frame 1.12 -> 1.06 cm).
    """
    return PhotometricSettings(scales_m=(0.02, 0.008, 0.004, 0.0), node_spacing_m=0.015, smoothing_s=0.035,
                               skip_outliers=False)


@dataclass(frozen=True)
class TrackSettings:
    """How :func:`pano4d.track.track` turns uncorrelated frames into one moving mesh.

    Attributes
    ----------
    frame
        :class:`FrameSettings`: the per-frame maps.
    refine
        :class:`RefineSettings`: the paper's outlier re-solve of the reference's maps.
    register
        :class:`~pano4d.track.register.RegisterSettings`: the deformation-graph
        registration of every frame from its tracked neighbour.
    segments
        :class:`SegmentSettings`: where the sequence is split, each segment with its own
        reference (:func:`pano4d.track.track_segments`).
    photometric
        :class:`PhotometricSettings`: on coloured input, the tracked points slid along each
        scan onto the reference's colours (:mod:`pano4d.track.photometric`).
    shape
        :class:`PhotometricSettings` of the shape alignment, the last stage of
        :func:`pano4d.track.track` on every input: the tracked points slid along each scan
        onto the reference's mean curvature (``refine_with_colors(..., signal="shape")``;
        ``enabled`` turns it on, ``textured`` is not read; defaults :func:`shape_settings`).
        With the colour's defaults, on the 48-frame grey-tracked
        boxing, kick and dance of ``bench/color.py`` (dev replays of the tracker's results,
        2026-12-24) it brought the mean error from 0.501 / 0.632 / 1.117 cm to 0.327 / 0.404 /
        0.690 cm at the same jitter and crumpling, for 1.4-1.7 s per frame.
    """

    frame: FrameSettings = field(default_factory=FrameSettings)
    refine: RefineSettings = field(default_factory=RefineSettings)
    register: RegisterSettings = field(default_factory=RegisterSettings)
    segments: SegmentSettings = field(default_factory=SegmentSettings)
    photometric: PhotometricSettings = field(default_factory=PhotometricSettings)
    shape: PhotometricSettings = field(default_factory=shape_settings)

    def to_json(self) -> dict:
        return asdict(self)

    @staticmethod
    def from_json(d: dict, base: TrackSettings | None = None) -> TrackSettings:
        """Settings from a (possibly partial) JSON object, over ``base`` (default: the defaults).

        Unknown keys raise ``ValueError`` naming them (a typo must not be silently ignored).
        """
        return _merge(base if base is not None else TrackSettings(), d, "")

    @staticmethod
    def load(path: str | os.PathLike[str]) -> TrackSettings:
        """Settings from a JSON file (partial: the rest are the defaults).

        Raises
        ------
        InputError
            The file is missing, not JSON, or names a setting that does not exist.
        """
        from pano4d.errors import InputError

        try:
            d = json.loads(open(path, encoding="utf-8").read())
        except FileNotFoundError:
            raise InputError("no such settings file", path) from None
        except (OSError, ValueError) as e:
            raise InputError(f"not a JSON settings file ({e})", path) from None
        if not isinstance(d, dict):
            raise InputError("a settings file holds one JSON object", path)
        try:
            return TrackSettings.from_json(d)
        except (TypeError, ValueError) as e:
            raise InputError(str(e), path) from None


def _merge(obj, d: dict, where: str):
    """``obj`` (a frozen dataclass) with the values of ``d`` replaced, recursively."""
    known = {f.name: f for f in fields(obj)}
    bad = [k for k in d if k not in known]
    if bad:
        raise ValueError(f"unknown setting{'s' if len(bad) > 1 else ''} {', '.join(where + k for k in bad)}")
    new = {}
    for k, v in d.items():
        cur = getattr(obj, k)
        if is_dataclass(cur) and isinstance(v, dict):
            new[k] = _merge(cur, v, f"{where}{k}.")
        elif isinstance(cur, tuple) and isinstance(v, list):
            new[k] = tuple(v)
        else:
            new[k] = v
    return replace(obj, **new)
