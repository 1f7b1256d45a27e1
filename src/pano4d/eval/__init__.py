"""Metrics shared by tests, benchmarks and reports (KG error, Hausdorff, bpvf, FAUST errors)."""

from pano4d.eval.metrics import (
    bpvf,
    hausdorff,
    kg_error,
    limb_swaps,
    max_vertex_error,
    mean_hausdorff,
    scan_distances,
)

__all__ = ["bpvf", "hausdorff", "kg_error", "limb_swaps", "max_vertex_error", "mean_hausdorff", "scan_distances"]
