"""Geometry kernels shared by the stages (ray casting, closest points, sampling)."""

from pano4d.ops.raycast import RayCaster

__all__ = ["RayCaster"]
