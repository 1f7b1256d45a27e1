"""Parameters of the tracker (one frozen value, saved with every run)."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field

from pano4d.match.zoomout import ZoomOutSettings


@dataclass(frozen=True)
class TrackSettings:
    """How :func:`pano4d.track.track` turns per-frame maps into trajectories.

    The defaults were chosen on a synthetic motion outside the benchmark (``march``,
    seed 3, 40 frames at 30 fps); ``docs/track.md`` lists what was tried. Temporal
    figures are given at 30 fps and scaled with the sequence's frame rate.

    Attributes
    ----------
    zoomout
        The per-frame matcher's ZoomOut refinement (reference -> frame).
    fit_k
        Laplace–Beltrami functions of the reference in which the displacement field
        ``frame point - reference vertex`` is fitted (a robust, smooth summary of the
        map; outliers are what it cannot explain).
    fit_ridge
        Ridge weight on the fit's coefficients, times their eigenvalues (unit-area mesh).
    fit_iterations
        Reweighted least-squares passes (Cauchy weights on the residuals).
    detail_iterations
        Averaging passes over the reference's edges that bring the fit's residual back in
        (recovers what ``fit_k`` functions cannot represent, while averaging the map's
        per-vertex snapping noise; about ``sqrt(passes)`` edges of support).
    map_outlier_cm
        A vertex whose matched point is farther than this from the fitted field is an
        outlier of the map (also: ``4`` robust standard deviations of the residuals).
    anchors
        Reference vertices (farthest-point sample) whose geodesic distances to every
        vertex test geodesic consistency on each frame.
    geodesic_outlier
        Median relative geodesic distortion above which a vertex is an outlier.
    far_cm
        A point farther than this from the frame's surface before projection has no
        counterpart there (a merged or missing region): low confidence.
    temporal_outlier
        A point whose jump from the midpoint of its neighbours in time exceeds this many
        times the vertex's median jump (and ``temporal_floor_cm``) is a temporal outlier.
    temporal_floor_cm
        Jumps below this are never outliers (at 30 fps; scaled by ``(30 / fps)^2``).
    candidates
        Candidate surface points searched per outlier (nearest frame vertices around the
        prediction), paper's *K*.
    candidate_radius_cm
        Candidates lie within this distance of the prediction.
    geodesic_weight
        Weight of ``E_geodesic`` against ``E_temporal`` (both in m^2; E_geodesic is
        averaged over the anchors).
    refine_iterations
        Outlier detection + re-solve passes.
    smooth
        Weight ``mu`` of the temporal smoother ``sum w ||z - p||^2 + mu ||D2 z||^2`` (per
        vertex) at 30 fps, scaled by ``(fps / 30)^4`` (the same cut-off in Hz); 0
        disables it.
    smooth_iterations
        Smooth + re-project passes.
    coherent
        Frame-to-frame registration anchored by the per-frame maps
        (:func:`~pano4d.track.temporal.register_frames`) before smoothing.
    icp_iterations
        Closest-point passes per frame in that registration.
    icp_k
        Laplace–Beltrami functions of its smooth motion field.
    icp_robust_cm
        Cauchy scale of its closest-point distances.
    prior_pull
        Weight of the per-frame map's point against the closest point (1) at every pass.
    registration
        ``"arap"`` (as-rigid-as-possible solves) or ``"smooth"`` (smooth-field moves).
    stiffness
        Weight of the as-rigid-as-possible energy.
    prior_motion
        Share of the maps' frame-to-frame motion used to start each frame (0: start from
        the previous frame).
    """

    zoomout: ZoomOutSettings = field(default_factory=ZoomOutSettings)
    fit_k: int = 160
    fit_ridge: float = 1e-4
    fit_iterations: int = 3
    detail_iterations: int = 12
    map_outlier_cm: float = 4.0
    anchors: int = 32
    geodesic_outlier: float = 0.25
    far_cm: float = 2.0
    temporal_outlier: float = 4.0
    temporal_floor_cm: float = 1.5
    candidates: int = 24
    candidate_radius_cm: float = 5.0
    geodesic_weight: float = 1.0
    refine_iterations: int = 2
    smooth: float = 0.5
    smooth_iterations: int = 2
    coherent: bool = True
    icp_iterations: int = 4
    icp_k: int = 60
    icp_robust_cm: float = 2.0
    prior_pull: float = 0.05
    registration: str = "arap"
    stiffness: float = 2.0
    prior_motion: float = 1.0

    def __post_init__(self) -> None:
        if self.fit_k < 2 or self.anchors < 3 or self.candidates < 1:
            raise ValueError(f"invalid track settings {self}")
        if self.registration not in ("arap", "smooth"):
            raise ValueError(f"registration must be 'arap' or 'smooth', got {self.registration!r}")
        if self.smooth < 0 or self.fit_ridge < 0 or self.geodesic_weight < 0:
            raise ValueError("smooth, fit_ridge and geodesic_weight must be >= 0")

    def to_json(self) -> dict:
        return asdict(self)

    @staticmethod
    def from_json(d: dict) -> TrackSettings:
        d = dict(d)
        if isinstance(d.get("zoomout"), dict):
            d["zoomout"] = ZoomOutSettings(**d["zoomout"])
        return TrackSettings(**d)
