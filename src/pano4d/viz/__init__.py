"""Pictures: shaded mesh renders, image grids, PDM figures."""

from pano4d.viz.render import image_grid, look_at_rays, render_mesh, save_png

__all__ = ["image_grid", "look_at_rays", "render_mesh", "save_png"]
