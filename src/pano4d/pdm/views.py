"""What the descriptor network sees of a mesh: its 6 PDMs or perspective depth views.

One function for training (:mod:`pano4d.net.data`) and inference
(:meth:`pano4d.net.model.Descriptor.render`), so both render exactly alike.
"""

from __future__ import annotations

import numpy as np

from pano4d.errors import InputError
from pano4d.pdm.camera import DEFAULT_LATITUDES
from pano4d.pdm.perspective import render_perspective, viewpoints
from pano4d.pdm.render import PDMStack, render_pdms

VIEW_KINDS: tuple[str, ...] = ("pdm", "perspective")


def render_views(vertices: np.ndarray, faces: np.ndarray, kind: str = "pdm", size: int = 96,
                 n_views: int = 6, rng: np.random.Generator | None = None, up: str = "z",
                 center: np.ndarray | None = None) -> PDMStack:
    """The views the network sees for one mesh.

    Parameters
    ----------
    kind
        ``"pdm"``: the 6 PDMs (``n_views`` ignored). ``"perspective"``: ``n_views`` random
        viewpoints of the 144-view grid when ``rng`` is given, else all 144.
    size
        Image side, pixels.
    center
        ``(3,)`` PDM centre (``"pdm"`` only); the bounding-box centre by default.
    """
    if kind == "pdm":
        return render_pdms(vertices, faces, DEFAULT_LATITUDES, width=size, height=size, backend="raster", up=up,
                           center=center)
    if kind == "perspective":
        az, el = viewpoints()
        if rng is not None:
            pick = rng.choice(len(az), size=min(n_views, len(az)), replace=False)
            az, el = az[pick], el[pick]
        return render_perspective(vertices, faces, az, el, size=size, up=up)
    raise InputError(f"unknown view kind {kind!r}; known: {', '.join(VIEW_KINDS)}")
