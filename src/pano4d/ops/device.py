"""Where torch work runs: ``--device auto|cpu|cuda``."""

from __future__ import annotations

from contextlib import AbstractContextManager

import torch


def resolve_device(device: str = "auto") -> torch.device:
    """``"auto"`` picks CUDA when present, else the CPU; anything else is ``torch.device(device)``."""
    if device == "auto":
        return torch.device("cuda" if torch.cuda.is_available() else "cpu")
    return torch.device(device)


def numpy_blas_single_thread() -> AbstractContextManager:
    """Context in which NumPy's and SciPy's BLAS (OpenBLAS) run on one thread (``threadpoolctl``).

    For loops where torch's products and small NumPy BLAS calls alternate: both
    libraries keep a pool with a thread per core, and OpenBLAS's threads keep spinning
    for a while after each call, so on a small machine the two pools fight for the same
    cores: ZoomOut's iterations (torch searches, NumPy least-squares fits) ran more than
    twice as fast inside this context (``docs/design-notes.md``, single-blas). torch's own
    threads are not affected.
    """
    from threadpoolctl import threadpool_limits

    return threadpool_limits(limits=1, user_api="blas")
