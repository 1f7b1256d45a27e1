"""Network input from a depth-map stack, independent of the subject's size and camera radius.

Every camera of a PDM stack and of the perspective views sits at distance ``R`` from
the centre and its field of view just holds the bounding sphere of radius
``r_b = R sin(fov/2)``. The input channel 0 is the depth measured from the centre's
distance in units of ``r_b``, ``(depth - R) / r_b`` (about ``[-1, 1]`` on the body,
whatever its size, ``R`` or the metric unit), set to 0 on background; channel 1 is the
foreground mask, so background is explicit rather than a magic depth.
"""

from __future__ import annotations

import numpy as np


def stack_to_input(depth: np.ndarray, mask: np.ndarray, radius: float, fov_deg: float) -> np.ndarray:
    """Normalised network input.

    Parameters
    ----------
    depth
        ``(P, H, W)`` depth maps, metres (any unit: only ratios matter).
    mask
        ``(P, H, W) bool`` foreground.
    radius, fov_deg
        The stack's camera distance ``R`` and field of view.

    Returns
    -------
    ``(P, 2, H, W) float32``: normalised depth, mask.
    """
    r_b = float(radius) * float(np.sin(np.deg2rad(fov_deg) / 2))
    x = np.where(mask, (np.asarray(depth, np.float64) - radius) / r_b, 0.0)
    return np.stack([x, mask.astype(np.float64)], axis=1).astype(np.float32)


def input_of(stack) -> np.ndarray:
    """``(P, 2, H, W) float32`` network input of a :class:`~pano4d.pdm.render.PDMStack`."""
    return stack_to_input(stack.depth, stack.mask, stack.camera.radius, stack.camera.fov_deg)
