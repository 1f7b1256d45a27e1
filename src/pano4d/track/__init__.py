"""Stage ``track``: a sequence of uncorrelated meshes -> one tracked animation.

The paper's correspondence refinement: a reference frame of low genus (here: of about the
lowest, the pose in the middle of the take, :mod:`pano4d.track.reference`), the map from
it to every frame (not chained, which drifts), the trajectory matrix ``A`` as surface
points, outliers by geodesic and temporal consistency re-solved with
``E_temporal + E_geodesic``; then every frame registered from its tracked neighbour with a
deformation graph that cannot tear (``docs/track.md``). On coloured scans, the tracked points
then slide along each scan onto the reference's colours (:mod:`pano4d.track.photometric`).
"""

from pano4d.track.deform import DeformationGraph, build_graph
from pano4d.track.frame import (
           FrameResult,
           ReferenceContext,
           fit_displacement,
           geodesic_check,
           match_frame,
)
from pano4d.track.photometric import refine_segments, refine_with_colors
from pano4d.track.reference import choose_reference, pick_reference
from pano4d.track.register import RegisterSettings, carry_points, register_frame, register_sequence
from pano4d.track.segments import Segment, failing_frames, failing_runs, load_segments, save_segments, track_segments
from pano4d.track.settings import FrameSettings, PhotometricSettings, RefineSettings, SegmentSettings, TrackSettings
from pano4d.track.temporal import resolve_outliers, temporal_outliers
from pano4d.track.tracker import TRACKED_KEYS, Tracked, check_units, load_tracked, track

__all__ = ["TRACKED_KEYS", "DeformationGraph", "FrameResult", "FrameSettings", "PhotometricSettings", "ReferenceContext", "RefineSettings",
           "RegisterSettings", "Segment", "SegmentSettings", "TrackSettings", "Tracked", "build_graph", "carry_points", "check_units",
           "choose_reference", "failing_frames", "failing_runs", "fit_displacement", "geodesic_check", "load_segments", "load_tracked", "match_frame", "pick_reference", "refine_segments", "refine_with_colors", "register_frame",
           "register_sequence", "resolve_outliers", "save_segments", "temporal_outliers", "track",
           "track_segments"]
