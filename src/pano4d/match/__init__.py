"""Stage ``match``: dense correspondences between two meshes by descriptor voting, refined by
ZoomOut (:mod:`pano4d.match.zoomout`) or geodesic consistency (:mod:`pano4d.match.refine`)."""

from pano4d.match.matcher import Matcher
from pano4d.match.voting import Correspondence, match_by_vertex_features, match_by_voting, row_argmax, vote_matrix
from pano4d.match.zoomout import SamplingPlan, ZoomOutSettings, sampling_plan, zoomout, zoomout_refine
from pano4d.ops.graph import propagate
from pano4d.ops.nn import nearest_features, nearest_vertices
from pano4d.ops.spectral import SpectralBasis, laplacian_basis

__all__ = ["Correspondence", "Matcher", "SamplingPlan", "SpectralBasis", "ZoomOutSettings", "laplacian_basis",
           "match_by_vertex_features", "match_by_voting", "nearest_features", "nearest_vertices",
           "propagate", "row_argmax", "sampling_plan", "vote_matrix", "zoomout", "zoomout_refine"]
