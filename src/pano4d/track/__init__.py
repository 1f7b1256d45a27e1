"""Stage ``track``: a sequence of uncorrelated meshes -> one tracked animation.

The paper's correspondence refinement: a reference frame of lowest genus, the map from
it to every frame (not chained, which drifts), the trajectory matrix ``A`` as surface
points, outliers by geodesic and temporal consistency re-solved with
``E_temporal + E_geodesic``, and temporal smoothing (``docs/track.md``).
"""

from pano4d.track.frame import (
           FrameResult,
           ReferenceContext,
           fit_displacement,
           match_frame,
)
from pano4d.track.reference import choose_reference
from pano4d.track.settings import TrackSettings
from pano4d.track.temporal import (
           resolve_outliers,
           smooth_and_project,
           smoothing_matrix,
           temporal_outliers,
)
from pano4d.track.tracker import TRACKED_KEYS, Tracked, check_units, load_tracked, track

__all__ = ["TRACKED_KEYS", "FrameResult", "ReferenceContext", "TrackSettings", "Tracked", "check_units",
           "choose_reference", "fit_displacement", "load_tracked", "match_frame", "register_frames", "resolve_outliers",
           "smooth_and_project", "smoothing_matrix", "temporal_outliers", "track"]
