"""Pictures: shaded mesh renders, image grids, PDM figures, tracked strips."""

from pano4d.viz.render import image_grid, look_at_rays, render_mesh, save_png
from pano4d.viz.track import reference_texture, save_track_strip, track_strip

__all__ = ["image_grid", "look_at_rays", "reference_texture", "render_mesh", "save_png", "save_track_strip",
           "track_strip"]
