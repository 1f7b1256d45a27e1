"""The descriptor network: a stacked hourglass (Newell et al. 2016) on depth maps.

Changes from the pose-estimation original, as in the paper: the first max-pooling is
removed (the stem keeps the input resolution, so descriptors are per input pixel),
upsampling is nearest-neighbour with residual additions across scales, and the heads
are a ``d``-dimensional descriptor (unit length, see :mod:`pano4d.net.loss`) followed
by one 1x1-convolution classifier per segmentation.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import torch
import torch.nn.functional as F
from torch import nn


@dataclass
class NetConfig:
    """Architecture of :class:`DescriptorNet`.

    Attributes
    ----------
    in_channels
        Input channels: normalised depth and foreground mask (see :mod:`pano4d.net.inputs`).
    width
        Channels inside the hourglasses.
    depth
        Down-sampling levels per hourglass (input sides must be divisible by ``2**depth``).
    stacks
        Hourglasses in sequence (intermediate supervision on each).
    descriptor_dim
        ``d``, the descriptor dimension.
    n_labels
        ``K``, labels per segmentation.
    n_segmentations
        ``M``, one classifier each.
    n_coarse
        Coarse segmentations (few large patches, one classifier each, ``coarse_labels``
        labels): a label hierarchy next to the 500-patch ones, whose patches are large
        enough (a forearm, a thigh) that telling left from right and front from back is
        the whole task. 0 (the older models) for none.
    coarse_labels
        Labels per coarse segmentation.
    logit_scale
        ``s``: logits are ``s (W f + b)`` with ``f`` unit descriptors and ``W`` rows of
        norm about 1 at start. Without it, unit-length descriptors cap the logits at the
        weights' norm and 500-way softmaxes start almost flat and learn slowly (the
        temperature of cosine classifiers, as in NormFace).
    """

    in_channels: int = 2
    width: int = 48
    depth: int = 4
    stacks: int = 2
    descriptor_dim: int = 16
    n_labels: int = 500
    n_segmentations: int = 8
    logit_scale: float = 32.0
    n_coarse: int = 0
    coarse_labels: int = 24

    def to_json(self) -> dict:
        return asdict(self)

    def backbone(self) -> dict:
        """The fields that shape the network and its fine classifiers (all but the coarse
        heads): two configs with the same backbone share every weight but those heads."""
        return {k: v for k, v in asdict(self).items() if k not in ("n_coarse", "coarse_labels")}


class Residual(nn.Module):
    """Pre-activation bottleneck residual module: BN-ReLU-1x1, BN-ReLU-3x3, BN-ReLU-1x1."""

    def __init__(self, cin: int, cout: int) -> None:
        super().__init__()
        mid = max(cout // 2, 1)
        self.body = nn.Sequential(
            nn.BatchNorm2d(cin), nn.ReLU(inplace=True), nn.Conv2d(cin, mid, 1, bias=False),
            nn.BatchNorm2d(mid), nn.ReLU(inplace=True), nn.Conv2d(mid, mid, 3, padding=1, bias=False),
            nn.BatchNorm2d(mid), nn.ReLU(inplace=True), nn.Conv2d(mid, cout, 1))
        self.skip = nn.Identity() if cin == cout else nn.Conv2d(cin, cout, 1)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.skip(x) + self.body(x)


class Hourglass(nn.Module):
    """One hourglass of ``depth`` levels: ``(B, C, H, W) -> (B, C, H, W)``."""

    def __init__(self, depth: int, width: int) -> None:
        super().__init__()
        self.up = Residual(width, width)  # the branch that stays at this scale
        self.down = Residual(width, width)
        self.inner = Hourglass(depth - 1, width) if depth > 1 else Residual(width, width)
        self.out = Residual(width, width)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        skip = self.up(x)
        y = self.down(F.max_pool2d(x, 2))
        y = self.out(self.inner(y))
        return skip + F.interpolate(y, scale_factor=2, mode="nearest")


class DescriptorNet(nn.Module):
    """Stacked hourglass with a descriptor head and ``M`` classifiers.

    ``forward(x)`` maps input ``(B, in_channels, H, W)`` to unit descriptors
    ``(B, d, H, W)`` of the last stack; :meth:`forward_all` also returns those of every
    stack for intermediate supervision. ``H`` and ``W`` must be divisible by
    ``2**depth``.
    """

    def __init__(self, config: NetConfig | None = None) -> None:
        super().__init__()
        c = config or NetConfig()
        self.config = c
        w = c.width
        # Stem at full resolution (the original's stride-2 7x7 conv and first max-pool
        # are dropped so the output has the input's resolution).
        self.stem = nn.Sequential(nn.Conv2d(c.in_channels, w, 5, padding=2, bias=False), nn.BatchNorm2d(w),
                                  nn.ReLU(inplace=True), Residual(w, w))
        self.hourglasses = nn.ModuleList([Hourglass(c.depth, w) for _ in range(c.stacks)])
        self.features = nn.ModuleList([nn.Sequential(Residual(w, w), nn.BatchNorm2d(w), nn.ReLU(inplace=True),
                                                     nn.Conv2d(w, w, 1)) for _ in range(c.stacks)])
        self.heads = nn.ModuleList([nn.Conv2d(w, c.descriptor_dim, 1) for _ in range(c.stacks)])
        # Newell's re-injection of the prediction and the features into the next stack.
        self.merge_feat = nn.ModuleList([nn.Conv2d(w, w, 1) for _ in range(c.stacks - 1)])
        self.merge_pred = nn.ModuleList([nn.Conv2d(c.descriptor_dim, w, 1) for _ in range(c.stacks - 1)])
        # One 1x1 convolution per segmentation, stored as one weight tensor so the
        # classifiers run as a single matmul on foreground pixels.
        self.cls_weight = nn.Parameter(torch.randn(c.n_segmentations, c.n_labels, c.descriptor_dim) / (c.descriptor_dim ** 0.5 * c.logit_scale))
        self.cls_bias = nn.Parameter(torch.zeros(c.n_segmentations, c.n_labels))
        if c.n_coarse:
            self.coarse_weight = nn.Parameter(torch.randn(c.n_coarse, c.coarse_labels, c.descriptor_dim)
                                              / (c.descriptor_dim ** 0.5 * c.logit_scale))
            self.coarse_bias = nn.Parameter(torch.zeros(c.n_coarse, c.coarse_labels))

    def forward_all(self, x: torch.Tensor) -> list[torch.Tensor]:
        """Descriptors of every stack, each ``(B, d, H, W)``, unit length per pixel."""
        d = 2 ** self.config.depth
        if x.shape[-1] % d or x.shape[-2] % d:
            raise ValueError(f"input sides {tuple(x.shape[-2:])} must be divisible by {d}")
        y = self.stem(x)
        outs = []
        for s, hg in enumerate(self.hourglasses):
            feat = self.features[s](hg(y))
            pred = F.normalize(self.heads[s](feat), dim=1)
            outs.append(pred)
            if s + 1 < len(self.hourglasses):
                y = y + self.merge_feat[s](feat) + self.merge_pred[s](pred)
        return outs

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.forward_all(x)[-1]

    def classify(self, desc: torch.Tensor) -> torch.Tensor:
        """Logits of every classifier for descriptors ``(N, d)`` -> ``(M, N, K)``."""
        s = self.config.logit_scale
        return s * (torch.einsum("nd,mkd->mnk", desc, self.cls_weight) + self.cls_bias[:, None, :])

    def classify_coarse(self, desc: torch.Tensor) -> torch.Tensor:
        """Logits of the coarse classifiers for ``(N, d)`` -> ``(M_c, N, K_c)``."""
        if not self.config.n_coarse:
            raise ValueError("this network has no coarse classifiers (n_coarse = 0)")
        s = self.config.logit_scale
        return s * (torch.einsum("nd,mkd->mnk", desc, self.coarse_weight) + self.coarse_bias[:, None, :])
