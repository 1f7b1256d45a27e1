"""Figures of PDM stacks: depth colour-mapped, one panel per latitude."""

from __future__ import annotations

import io
import os

import numpy as np


def pdm_figure(stack, title: str | None = None, cmap: str = "turbo", labels: np.ndarray | None = None) -> bytes:
    """PNG bytes showing every PDM of a stack.

    Parameters
    ----------
    stack
        A :class:`pano4d.pdm.PDMStack`.
    title
        Figure title.
    cmap
        Matplotlib colour map for depth (near = dark blue ... far = red); background white.
    labels
        Optional ``(P, H, W) int`` label maps drawn instead of depth (random colours).
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    P, H, W = stack.depth.shape
    cols = 2 if P > 1 else 1
    rows = (P + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(cols * 5.2 * W / max(W, H) + 0.6, rows * 5.0 * H / max(W, H) / 1.0 + 0.6),
                             squeeze=False)
    mask = stack.face >= 0
    d = stack.depth[mask]
    lo, hi = (float(d.min()), float(d.max())) if d.size else (0.0, 1.0)
    rng = np.random.default_rng(0)
    im = None
    for p in range(rows * cols):
        ax = axes[p // cols][p % cols]
        ax.set_axis_off()
        if p >= P:
            continue
        if labels is not None:
            lab = labels[p]
            pal = rng.uniform(0.15, 1.0, (int(lab.max()) + 2, 3))
            img = np.ones((H, W, 3))
            img[lab >= 0] = pal[lab[lab >= 0]]
            ax.imshow(img, interpolation="nearest")
        else:
            img = np.ma.masked_where(~mask[p], stack.depth[p])
            im = ax.imshow(img, cmap=cmap, vmin=lo, vmax=hi, interpolation="nearest")
        ax.set_title(f"latitude {stack.camera.latitudes_deg[p]:g}°", fontsize=10)
    if im is not None:
        fig.colorbar(im, ax=axes.ravel().tolist(), shrink=0.6, label="depth (m)")
    if title:
        fig.suptitle(title)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=90)
    plt.close(fig)
    return buf.getvalue()


def save_pdm_figure(path: str | os.PathLike[str], stack, title: str | None = None, **kw) -> None:
    """Write :func:`pdm_figure` atomically."""
    from pano4d._atomic import atomic_path

    data = pdm_figure(stack, title, **kw)
    with atomic_path(path) as tmp:
        tmp.write_bytes(data)
