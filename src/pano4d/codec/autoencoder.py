"""The paper's trajectory autoencoder: three parallel (x, y, z) branches, a shared code.

Encoder: each coordinate's trajectory ``(N,)`` -> ``h1`` -> ``h2`` (ReLU), the three
``h2`` vectors concatenated -> code ``C`` (``k``, linear). Decoder, per coordinate:
``C`` -> ``h2`` -> ``h1`` (ReLU) -> ``N`` (linear). Input, E1, E2, C, D1, D2, D3: seven
layers as in the paper. Only the decoder and the per-vertex codes go in the bitstream.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import torch
from torch import nn

from pano4d.ops.device import resolve_device


class BranchLinear(nn.Module):
    """Three independent linear maps applied to ``(B, 3, in)`` -> ``(B, 3, out)``."""

    def __init__(self, n_in: int, n_out: int) -> None:
        super().__init__()
        bound = 1.0 / math.sqrt(n_in)
        self.weight = nn.Parameter(torch.empty(3, n_in, n_out).uniform_(-bound, bound))
        self.bias = nn.Parameter(torch.empty(3, n_out).uniform_(-bound, bound))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return torch.einsum("bci,cio->bco", x, self.weight) + self.bias


class TrajectoryAE(nn.Module):
    """Autoencoder of vertex trajectories.

    On top of the paper's layers the encoder and the decoder each carry a *linear* path
    (``skip`` and ``lin``), initialised from the trajectory PCA of the sequence with the
    nonlinear parts starting at zero: training starts from the PCA reconstruction of the
    same code size and can only improve on it (the nonlinear decoder adds what linear
    trajectories cannot express).

    Parameters
    ----------
    n_frames
        ``N``, trajectory length.
    code_size
        ``k``, code entries per vertex.
    hidden
        ``(h1, h2)``: widths next to the trajectories and next to the code.
    """

    def __init__(self, n_frames: int, code_size: int, hidden: tuple[int, int] = (64, 64)) -> None:
        super().__init__()
        h1, h2 = hidden
        self.n_frames, self.code_size, self.hidden = n_frames, code_size, (h1, h2)
        self.enc1 = BranchLinear(n_frames, h1)
        self.enc2 = BranchLinear(h1, h2)
        self.merge = nn.Linear(3 * h2, code_size)
        self.skip = nn.Linear(3 * n_frames, code_size)
        self.dec1 = BranchLinear(code_size, h2)
        self.dec2 = BranchLinear(h2, h1)
        self.dec3 = BranchLinear(h1, n_frames)
        self.lin = BranchLinear(code_size, n_frames)

    @torch.no_grad()
    def init_from_pca(self, x: torch.Tensor) -> None:
        """Set the linear paths to the PCA of ``x (V, 3, N)``; zero the nonlinear outputs."""
        v = x.shape[0]
        flat = x.reshape(v, -1).double()
        mu = flat.mean(0)
        # principal directions of the trajectories (top k right singular vectors)
        sample = flat[torch.randperm(v, generator=torch.Generator().manual_seed(0))[: min(v, 20000)]] - mu
        _, _, vh = torch.linalg.svd(sample, full_matrices=False)
        k = min(self.code_size, vh.shape[0])
        basis = torch.zeros(self.code_size, flat.shape[1], dtype=torch.float64)
        basis[:k] = vh[:k]
        self.skip.weight.copy_(basis.float())
        self.skip.bias.copy_(-(basis @ mu).float())
        self.merge.weight.mul_(1e-3)
        self.merge.bias.zero_()
        n = self.n_frames
        self.lin.weight.copy_(basis.reshape(self.code_size, 3, n).permute(1, 0, 2).float())
        self.lin.bias.copy_(mu.reshape(3, n).float())
        self.dec3.weight.zero_()
        self.dec3.bias.zero_()

    def encode(self, x: torch.Tensor) -> torch.Tensor:
        """``(B, 3, N)`` normalised trajectories -> ``(B, k)`` codes."""
        h = torch.relu(self.enc2(torch.relu(self.enc1(x))))
        return self.merge(h.reshape(h.shape[0], -1)) + self.skip(x.reshape(x.shape[0], -1))

    def decode(self, c: torch.Tensor) -> torch.Tensor:
        """``(B, k)`` codes -> ``(B, 3, N)`` trajectories."""
        x = c[:, None, :].expand(-1, 3, -1)
        return self.dec3(torch.relu(self.dec2(torch.relu(self.dec1(x))))) + self.lin(x)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.decode(self.encode(x))

    def decoder_tensors(self) -> list[tuple[str, torch.Tensor]]:
        """The decoder's parameters in bitstream order."""
        return [(n, p) for n, p in self.named_parameters() if n.startswith(("dec", "lin"))]


def n_decoder_params(n_frames: int, code_size: int, hidden: tuple[int, int]) -> int:
    h1, h2 = hidden
    return 3 * (code_size * h2 + h2 + h2 * h1 + h1 + h1 * n_frames + n_frames + code_size * n_frames + n_frames)


def fake_quant_sym(w: torch.Tensor, bits: int) -> torch.Tensor:
    """Symmetric per-tensor quantisation with a straight-through gradient."""
    qmax = 2 ** (bits - 1) - 1
    scale = w.detach().abs().max().clamp_min(1e-12) / qmax
    return w + (torch.round(w / scale).clamp(-qmax, qmax) * scale - w).detach()


def code_step(c: torch.Tensor | np.ndarray, bits: int) -> float:
    """One quantisation step for every code entry: the widest entry's range over ``2^bits - 1``.

    A common step spends bits where the codes vary (low-variance entries cost little after
    entropy coding), like reverse water-filling for orthonormal PCA coefficients.
    """
    a = c.detach().cpu().numpy() if isinstance(c, torch.Tensor) else np.asarray(c)
    return max(float((a.max(0) - a.min(0)).max()) / (2**bits - 1), 1e-12)


@dataclass
class TrainLog:
    losses: list[float]
    seconds: float


def train_autoencoder(x: np.ndarray, code_size: int, hidden: tuple[int, int] = (64, 64), iterations: int = 3000,
                      batch: int = 512, lr: float = 2e-3, seed: int = 0, device: str = "auto",
                      progress: bool = False) -> tuple[TrajectoryAE, TrainLog]:
    """Fit the autoencoder to one sequence.

    Parameters
    ----------
    x
        ``(V, 3, N) float32`` normalised trajectories.
    iterations, batch, lr
        Adam steps, vertices per step (the paper: 200 per batch, ~6,000 steps), peak
        learning rate (one-cycle schedule).
    seed
        Seeds initialisation and batch order (deterministic given the seed).
    """
    import time

    from tqdm import tqdm

    dev = resolve_device(device)
    g = torch.Generator().manual_seed(seed)
    torch.manual_seed(seed)
    model = TrajectoryAE(x.shape[2], code_size, hidden)
    data = torch.from_numpy(np.ascontiguousarray(x, np.float32))
    model.init_from_pca(data)
    model = model.to(dev)
    data = data.to(dev)
    # The linear (PCA) paths start at the optimum of their own kind: move them gently, and
    # let the nonlinear layers learn the residual at the full rate.
    linear = [p for n, p in model.named_parameters() if n.startswith(("skip", "lin"))]
    others = [p for n, p in model.named_parameters() if not n.startswith(("skip", "lin"))]
    opt = torch.optim.Adam([{"params": others, "lr": lr}, {"params": linear, "lr": lr * 0.02}])
    sched = torch.optim.lr_scheduler.OneCycleLR(opt, max_lr=[lr, lr * 0.02], total_steps=iterations, pct_start=0.1)
    init_state = {k: t.detach().clone() for k, t in model.state_dict().items()}
    with torch.no_grad():
        init_mse = _full_mse(model, data)
    v = data.shape[0]
    b = min(batch, v)
    losses: list[float] = []
    t0 = time.perf_counter()
    it = tqdm(range(iterations), desc="training codec", unit="it", disable=not progress, leave=False)
    perm = torch.randperm(v, generator=g).to(dev)
    pos = 0
    for step in it:
        if pos + b > v:
            perm = torch.randperm(v, generator=g).to(dev)
            pos = 0
        idx = perm[pos : pos + b]
        pos += b
        xb = data[idx]
        loss = torch.mean((model(xb) - xb) ** 2)
        opt.zero_grad(set_to_none=True)
        loss.backward()
        opt.step()
        sched.step()
        if step % 50 == 0 or step == iterations - 1:
            losses.append(float(loss.detach()))
            it.set_postfix(mse=f"{losses[-1]:.2e}")
    with torch.no_grad():
        final_mse = _full_mse(model, data)
    if final_mse > init_mse:  # never end worse than the PCA start
        model.load_state_dict(init_state)
        losses.append(init_mse)
    return model, TrainLog(losses, time.perf_counter() - t0)


def _full_mse(model: TrajectoryAE, data: torch.Tensor) -> float:
    tot = 0.0
    for s in range(0, data.shape[0], 8192):
        xb = data[s : s + 8192]
        tot += float(((model(xb) - xb) ** 2).sum())
    return tot / data.numel()


def finetune_quantised(model: TrajectoryAE, x: np.ndarray, q_code: int, q_weight: int, iterations: int = 600,
                       lr: float = 2e-4, seed: int = 0, progress: bool = False, q_linear: int = 14) -> torch.Tensor:
    """Quantisation-aware fine-tuning: decoder weights and the codes themselves.

    The codes become free parameters (the decoder never needs the encoder), optimised
    with the decoder through straight-through fake quantisation of both.

    Returns
    -------
    ``(V, k)`` float codes (to be quantised with ``q_code`` bits); the model's decoder is
    updated in place.
    """
    from tqdm import tqdm

    dev = next(model.parameters()).device
    data = torch.from_numpy(np.ascontiguousarray(x, np.float32)).to(dev)
    with torch.no_grad():
        codes = torch.cat([model.encode(data[s : s + 8192]) for s in range(0, data.shape[0], 8192)])
    codes = nn.Parameter(codes)
    dec_params = [p for _, p in model.decoder_tensors()]

    def quantised_mse() -> float:
        with torch.no_grad():
            lo = codes.amin(dim=0)
            step = ((codes.amax(dim=0) - lo).max() / (2**q_code - 1)).clamp_min(1e-12)
            cq = torch.round((codes - lo) / step) * step + lo
            params = {n: fake_quant_sym(p, q_linear if n.startswith("lin") else q_weight) if n.endswith("weight")
                      else p for n, p in model.decoder_tensors()}
            tot = 0.0
            for s in range(0, v, 8192):
                tot += float(((_decode_with(params, cq[s : s + 8192]) - data[s : s + 8192]) ** 2).sum())
            return tot / data.numel()

    v = data.shape[0]
    start_mse = quantised_mse()
    start_state = ({k: t.detach().clone() for k, t in model.state_dict().items()}, codes.detach().clone())
    opt = torch.optim.Adam([{"params": dec_params, "lr": lr * 0.3}, {"params": [codes], "lr": lr}])
    sched = torch.optim.lr_scheduler.CosineAnnealingLR(opt, T_max=max(1, iterations))
    g = torch.Generator().manual_seed(seed + 1)
    b = min(2048, v)
    it = tqdm(range(iterations), desc="quantisation-aware fine-tuning", unit="it", disable=not progress, leave=False)
    for _ in it:
        idx = torch.randint(0, v, (b,), generator=g).to(dev)
        with torch.no_grad():
            lo = codes.amin(dim=0)
            step = ((codes.amax(dim=0) - lo).max() / (2**q_code - 1)).clamp_min(1e-12)
        cb = codes[idx]
        cq = cb + (torch.round((cb - lo) / step) * step + lo - cb).detach()
        params = {n: fake_quant_sym(p, q_linear if n.startswith("lin") else q_weight) if n.endswith("weight") else p
                  for n, p in model.decoder_tensors()}
        y = _decode_with(params, cq)
        loss = torch.mean((y - data[idx]) ** 2)
        opt.zero_grad(set_to_none=True)
        loss.backward()
        opt.step()
        sched.step()
    if quantised_mse() > start_mse:  # fine-tuning must not make the quantised stream worse
        model.load_state_dict(start_state[0])
        return start_state[1]
    return codes.detach()


def _decode_with(p: dict[str, torch.Tensor], c: torch.Tensor) -> torch.Tensor:
    x = c[:, None, :].expand(-1, 3, -1)
    h = torch.relu(torch.einsum("bci,cio->bco", x, p["dec1.weight"]) + p["dec1.bias"])
    h = torch.relu(torch.einsum("bci,cio->bco", h, p["dec2.weight"]) + p["dec2.bias"])
    return (torch.einsum("bci,cio->bco", h, p["dec3.weight"]) + p["dec3.bias"]
            + torch.einsum("bci,cio->bco", x, p["lin.weight"]) + p["lin.bias"])
