"""Panoramic depth maps (PDMs): inward-looking concentric mosaics of a mesh.

See :mod:`pano4d.pdm.camera` for the exact geometry. Backends: ``raycast`` (Embree, the
exact reference), ``raster`` (the paper's CM rasteriser) and ``composing`` (one
perspective image per column; slow test reference).
"""

from pano4d.pdm.camera import DEFAULT_LATITUDES, PDMCamera, make_camera
from pano4d.pdm.render import (
    BACKENDS,
    PDMStack,
    label_maps,
    pixel_values_to_vertices,
    render_pdms,
    save_stack,
    vertex_values_to_pixels,
    visible_area_fraction,
    visible_vertices,
)
from pano4d.pdm.views import VIEW_KINDS, render_views

__all__ = [
    "BACKENDS", "DEFAULT_LATITUDES", "VIEW_KINDS", "PDMCamera", "PDMStack", "label_maps", "make_camera",
    "pixel_values_to_vertices", "render_pdms", "render_views", "save_stack", "vertex_values_to_pixels", "visible_area_fraction",
    "visible_vertices",
]
