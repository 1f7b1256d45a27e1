"""Stage ``match``: dense correspondences between two meshes by descriptor voting."""

from pano4d.match.matcher import Described, Matcher, map_colors
from pano4d.match.spectral import (
    SpectralBasis,
    ZoomOutSettings,
    laplacian_basis,
    zoomout,
    zoomout_refine,
)
from pano4d.match.voting import (
    Correspondence,
    match_by_vertex_features,
    match_by_voting,
    nearest_features,
    nearest_vertices,
    propagate,
    row_argmax,
    vote_matrix,
)

__all__ = ["Correspondence", "Described", "Matcher", "SpectralBasis", "ZoomOutSettings", "laplacian_basis",
           "map_colors", "match_by_vertex_features", "match_by_voting", "nearest_features", "nearest_vertices",
           "propagate", "row_argmax", "vote_matrix", "zoomout", "zoomout_refine"]
