"""The training loss ``L_data + lambda * L_reg`` (the paper's equations 1 and 3).

``L_data`` is the cross-entropy of every segmentation's classifier over the labelled
(foreground) pixels, averaged over pixels and classifiers.

``L_reg`` as printed, ``-sum_i sum_{mu<nu} ||avg f(I_i^mu) - avg f(I_i^nu)||^2``, is
unbounded below for unconstrained ``f``: scaling the descriptors up lowers it without
end. We make it well-posed by (1) unit-length descriptors (the network normalises its
output) and (2) averaging over the pairs instead of summing. Then every segment mean
lies in the unit ball, each squared distance is in ``[0, 4]`` and ``L_reg`` in
``[-4, 0]``; ``-4`` is reached only by two antipodal, perfectly concentrated segments.
The pair sum uses ``sum_{mu<nu} ||m_mu - m_nu||^2 = n sum ||m_mu||^2 - ||sum m_mu||^2``, so
it costs ``O(n d)``, not ``O(n^2 d)``.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F


def data_loss(logits: torch.Tensor, labels: torch.Tensor) -> torch.Tensor:
    """Mean cross-entropy over classifiers and pixels.

    Parameters
    ----------
    logits
        ``(M, N, K)`` classifier outputs for ``N`` foreground pixels.
    labels
        ``(M, N) int64`` the label of every pixel in every segmentation, in ``[0, K)``.

    Returns
    -------
    Scalar tensor, ``>= 0`` (``log K`` for uniform logits).
    """
    M, N, K = logits.shape
    if N == 0:
        return logits.sum() * 0.0
    return F.cross_entropy(logits.reshape(M * N, K), labels.reshape(M * N))


def segment_means(desc: torch.Tensor, labels: torch.Tensor, n_labels: int) -> tuple[torch.Tensor, torch.Tensor]:
    """Mean descriptor of each label.

    Parameters
    ----------
    desc
        ``(N, d)`` descriptors.
    labels
        ``(N,) int64`` in ``[0, n_labels)``.

    Returns
    -------
    means : ``(n_labels, d)`` (zeros for absent labels).
    present : ``(n_labels,) bool``.
    """
    d = desc.shape[1]
    sums = desc.new_zeros(n_labels, d).index_add_(0, labels, desc)
    counts = torch.bincount(labels, minlength=n_labels).to(desc.dtype)
    present = counts > 0
    return sums / counts.clamp_min(1)[:, None], present


def reg_loss(desc: torch.Tensor, labels: torch.Tensor, image: torch.Tensor, n_labels: int) -> torch.Tensor:
    """The well-posed ``L_reg``: minus the mean squared distance between the segment means of each image.

    Parameters
    ----------
    desc
        ``(N, d)`` unit descriptors of foreground pixels.
    labels
        ``(N,) int64`` their labels in one segmentation.
    image
        ``(N,) int64`` which image of the batch each pixel belongs to (means are per image,
        as in the paper).
    n_labels
        ``K``.

    Returns
    -------
    Scalar in ``[-4, 0]`` (``0`` when no image has two segments).
    """
    if desc.shape[0] == 0:
        return desc.sum() * 0.0
    n_img = int(image.max()) + 1
    means, present = segment_means(desc, image * n_labels + labels, n_img * n_labels)
    means = means.view(n_img, n_labels, -1)
    present = present.view(n_img, n_labels)
    n = present.sum(1).to(desc.dtype)  # segments per image
    sq = (means * means).sum(-1).sum(1)  # sum ||m||^2 (absent rows are 0)
    tot = means.sum(1)  # sum m
    pair_sum = n * sq - (tot * tot).sum(-1)
    pairs = n * (n - 1) / 2
    ok = pairs > 0
    if not bool(ok.any()):
        return desc.sum() * 0.0
    return -(pair_sum[ok] / pairs[ok]).mean()
