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

from pano4d.codec.layout import DecoderLayout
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
    def init_from_pca(self, x: torch.Tensor, channel_weight: tuple[float, float, float] | None = None) -> None:
        """Set the linear paths to the PCA of ``x (V, 3, N)``; zero the nonlinear outputs.

        ``channel_weight`` ``(3,)``: the PCA of the branches' trajectories scaled by the
        square roots of these weights (the directions that minimise the weighted error the
        training then minimises); the paths are mapped back to unscaled values.
        """
        v = x.shape[0]
        n = self.n_frames
        flat = x.reshape(v, -1).double()
        d = torch.ones(flat.shape[1], dtype=torch.float64)
        if channel_weight is not None:
            d = torch.tensor(channel_weight, dtype=torch.float64).sqrt().repeat_interleave(n)
        mu_np, _, vh_np = principal_directions((flat * d).numpy())
        mu, vh = torch.from_numpy(mu_np) / d, torch.from_numpy(vh_np)
        k = min(self.code_size, vh.shape[0])
        basis = torch.zeros(self.code_size, flat.shape[1], dtype=torch.float64)
        basis[:k] = vh[:k]
        # code = (basis * d) . (x - mu); x ~ mu + code (basis / d): the scaled PCA, unscaled
        self.skip.weight.copy_((basis * d).float())
        self.skip.bias.copy_(-((basis * d) @ mu).float())
        self.merge.weight.mul_(1e-3)
        self.merge.bias.zero_()
        self.lin.weight.copy_((basis / d).reshape(self.code_size, 3, n).permute(1, 0, 2).float())
        self.lin.bias.copy_(mu.reshape(3, n).float())
        self.dec3.weight.zero_()
        self.dec3.bias.zero_()

    def encode(self, x: torch.Tensor) -> torch.Tensor:
        """``(B, 3, N)`` normalised trajectories -> ``(B, k)`` codes."""
        h = torch.relu(self.enc2(torch.relu(self.enc1(x))))
        return self.merge(h.reshape(h.shape[0], -1)) + self.skip(x.reshape(x.shape[0], -1))

    def decode(self, c: torch.Tensor) -> torch.Tensor:
        """``(B, k)`` codes -> ``(B, 3, N)`` trajectories."""
        return _decode_with(dict(self.decoder_tensors()), c)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.decode(self.encode(x))

    def decoder_tensors(self) -> list[tuple[str, torch.Tensor]]:
        """The decoder's parameters in bitstream order."""
        return [(n, p) for n, p in self.named_parameters() if n.startswith(("dec", "lin"))]


def principal_directions(flat: np.ndarray, max_rows: int = 20000, seed: int = 0
                         ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Trajectory PCA of ``flat (V, D)``: mean ``(D,)``, energies ``(D,)`` (descending,
    scaled to all ``V`` rows) and directions ``(D, D)`` (rows), from a random sample of
    at most ``max_rows`` rows.

    By the eigendecomposition of the ``D x D`` scatter matrix rather than an SVD of the
    sample (several times faster; float64, so the squared condition number costs nothing
    at the precision the codec keeps: ``docs/design-notes.md``, pca-eigh).
    """
    v = flat.shape[0]
    mu = flat.mean(0)
    rows = np.random.default_rng(seed).permutation(v)[: min(v, max_rows)]
    sub = flat[rows] - mu
    w, vec = np.linalg.eigh(sub.T @ sub)
    order = np.argsort(w)[::-1]
    energy = np.clip(w[order], 0, None) * (v / len(rows))
    return mu, energy, vec[:, order].T


def fake_quant_sym(w: torch.Tensor, bits: int) -> torch.Tensor:
    """Symmetric quantisation with one scale per row (all axes but the last), with a
    straight-through gradient: what the stream stores (:func:`pano4d.codec.layout.row_scales`)."""
    qmax = 2 ** (bits - 1) - 1
    scale = w.detach().abs().amax(dim=-1, keepdim=True).clamp_min(1e-12) / qmax
    return w + (torch.round(w / scale).clamp(-qmax, qmax) * scale - w).detach()


def code_step(c: torch.Tensor | np.ndarray, bits: float) -> float:
    """One quantisation step for every code entry: the widest entry's range over ``2^bits - 1``
    (``bits`` may be fractional: rate control's fine precision, :func:`pano4d.codec.rate.land_under`).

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
                      progress: bool = False, channel_weight: tuple[float, float, float] | None = None
                      ) -> tuple[TrajectoryAE, TrainLog]:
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
    channel_weight
        ``(3,)`` weights of the three branches' squared errors (normalised to mean 1;
        ``None``: equal): colour weighs its luma above its chroma (:func:`channel_weights`).
    """
    import time

    from tqdm import tqdm

    dev = resolve_device(device)
    g = torch.Generator().manual_seed(seed)
    torch.manual_seed(seed)
    w = channel_weights(channel_weight, dev)  # checked before the PCA start uses them
    model = TrajectoryAE(x.shape[2], code_size, hidden)
    data = torch.from_numpy(np.ascontiguousarray(x, np.float32))
    model.init_from_pca(data, channel_weight)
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
        init_mse = _full_mse(model, data, w)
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
        loss = torch.mean(w * (model(xb) - xb) ** 2)
        opt.zero_grad(set_to_none=True)
        loss.backward()
        opt.step()
        sched.step()
        if step % 50 == 0 or step == iterations - 1:
            losses.append(float(loss.detach()))
            it.set_postfix(mse=f"{losses[-1]:.2e}")
    with torch.no_grad():
        final_mse = _full_mse(model, data, w)
    if final_mse > init_mse:  # never end worse than the PCA start
        model.load_state_dict(init_state)
        losses.append(init_mse)
    return model, TrainLog(losses, time.perf_counter() - t0)


def channel_weights(channel_weight: tuple[float, float, float] | None, device: torch.device | str = "cpu"
                    ) -> torch.Tensor:
    """``(1, 3, 1)`` per-branch weights of the squared error, normalised to mean 1 (ones for ``None``)."""
    if channel_weight is None:
        return torch.ones(1, 3, 1, device=device)
    w = torch.tensor(channel_weight, dtype=torch.float32)
    if w.shape != (3,) or not bool((w > 0).all()):
        raise ValueError(f"channel weights must be three positive numbers, got {channel_weight}")
    return (w / w.mean()).view(1, 3, 1).to(device)


def _full_mse(model: TrajectoryAE, data: torch.Tensor, w: torch.Tensor) -> float:
    tot = 0.0
    for s in range(0, data.shape[0], 8192):
        xb = data[s : s + 8192]
        tot += float((w * (model(xb) - xb) ** 2).sum())
    return tot / data.numel()


def finetune_quantised(model: TrajectoryAE, x: np.ndarray, q_code: float, layout: DecoderLayout, iterations: int = 600,
                       lr: float = 2e-4, seed: int = 0, progress: bool = False,
                       channel_weight: tuple[float, float, float] | None = None) -> torch.Tensor:
    """Quantisation-aware fine-tuning: decoder weights and the codes themselves.

    The codes become free parameters (the decoder never needs the encoder), optimised
    with the decoder through straight-through fake quantisation of both, on the error
    weighted by ``channel_weight`` as in :func:`train_autoencoder`.

    Returns
    -------
    ``(V, k)`` float codes (to be quantised with ``q_code`` bits, possibly fractional:
    :func:`code_step`); the model's decoder is
    updated in place.
    """
    from tqdm import tqdm

    dev = next(model.parameters()).device
    data = torch.from_numpy(np.ascontiguousarray(x, np.float32)).to(dev)
    w = channel_weights(channel_weight, dev)
    with torch.no_grad():
        codes0 = torch.cat([model.encode(data[s : s + 8192]) for s in range(0, data.shape[0], 8192)])
    # The codes as a sparse embedding: each step touches only its batch's rows (lazy Adam),
    # where a dense Adam would update all V x k entries (and keep moving untouched rows
    # with stale momentum); a little faster too, the decoder's matmuls dominate the step
    # (docs/design-notes.md, sparse-codes).
    table = nn.Embedding.from_pretrained(codes0, freeze=False, sparse=True)
    codes = table.weight
    dec_params = [p for _, p in model.decoder_tensors()]

    def quantised_mse() -> float:
        return _quantised_mse(model, codes, q_code, layout, data, w)

    v = data.shape[0]
    start_mse = quantised_mse()
    start_state = ({k: t.detach().clone() for k, t in model.state_dict().items()}, codes.detach().clone())
    opt = torch.optim.Adam(dec_params, lr=lr * 0.3)
    opt_codes = torch.optim.SparseAdam([codes], lr=lr)
    scheds = [torch.optim.lr_scheduler.CosineAnnealingLR(o, T_max=max(1, iterations)) for o in (opt, opt_codes)]
    g = torch.Generator().manual_seed(seed + 1)
    b = min(1024, v)
    it = tqdm(range(iterations), desc="quantisation-aware fine-tuning", unit="it", disable=not progress, leave=False)
    for _ in it:
        idx = torch.randint(0, v, (b,), generator=g).to(dev)
        with torch.no_grad():
            lo = codes.amin(dim=0)
            step = ((codes.amax(dim=0) - lo).max() / (2**q_code - 1)).clamp_min(1e-12)
        cb = table(idx)
        cq = cb + (torch.round((cb - lo) / step) * step + lo - cb).detach()
        params = _fake_quantised(model, layout)
        y = _decode_with(params, cq)
        loss = torch.mean(w * (y - data[idx]) ** 2)
        opt.zero_grad(set_to_none=True)
        opt_codes.zero_grad(set_to_none=True)
        loss.backward()
        opt.step()
        opt_codes.step()
        for sc in scheds:
            sc.step()
    if quantised_mse() > start_mse:  # fine-tuning must not make the quantised stream worse
        model.load_state_dict(start_state[0])
        return start_state[1]
    return codes.detach()


def quantised_error(model: TrajectoryAE, codes: torch.Tensor, bits: float, layout: DecoderLayout, x: np.ndarray,
                    channel_weight: tuple[float, float, float] | None = None) -> float:
    """Mean squared error of the stream as it is stored: ``codes (V, k)`` quantised at ``bits``
    (:func:`code_step` over the widest entry, each entry from its minimum), the decoder's
    weights at the layout's bits, against ``x (V, 3, N)``; each branch's error weighted by
    ``channel_weight`` (normalised, :func:`channel_weights`). In ``x``'s units squared."""
    dev = next(model.parameters()).device
    data = torch.from_numpy(np.ascontiguousarray(x, np.float32)).to(dev)
    return _quantised_mse(model, codes.to(dev), bits, layout, data, channel_weights(channel_weight, dev))


def _quantised_mse(model: TrajectoryAE, codes: torch.Tensor, bits: float, layout: DecoderLayout, data: torch.Tensor,
                   w: torch.Tensor) -> float:
    with torch.no_grad():
        lo = codes.amin(dim=0)
        step = ((codes.amax(dim=0) - lo).max() / (2**bits - 1)).clamp_min(1e-12)
        cq = torch.round((codes - lo) / step) * step + lo
        params = _fake_quantised(model, layout)
        tot = 0.0
        for s in range(0, data.shape[0], 8192):
            tot += float((w * (_decode_with(params, cq[s : s + 8192]) - data[s : s + 8192]) ** 2).sum())
        return tot / data.numel()


def _fake_quantised(model: TrajectoryAE, layout: DecoderLayout) -> dict[str, torch.Tensor]:
    """The decoder's tensors as the stream will hold them (weights fake-quantised at the
    layout's bits, biases as they are)."""
    p = dict(model.decoder_tensors())
    return {t.name: fake_quant_sym(p[t.name], t.bits) if t.is_weight else p[t.name] for t in layout.tensors}


def _decode_with(p: dict[str, torch.Tensor], c: torch.Tensor) -> torch.Tensor:
    """The decoder on ``c (B, k)`` with parameters ``p`` (``dec1..3``, ``lin``) -> ``(B, 3, N)``.

    The code is shared by the three branches, so the first layer and the linear path are
    one ``(B, k) @ (k, 3 h)`` matmul each instead of a batched product over a broadcast
    code (as fast: ``docs/design-notes.md``, shared-code-matmul; one code path for
    training, fine-tuning and their checks).
    """
    b, k = c.shape
    w1, wl = p["dec1.weight"], p["lin.weight"]  # (3, k, h2), (3, k, N)
    h = torch.relu(c @ w1.permute(1, 0, 2).reshape(k, -1) + p["dec1.bias"].reshape(-1))  # (B, 3 h2)
    h = h.view(b, 3, -1).transpose(0, 1)  # (3, B, h2)
    h = torch.relu(torch.baddbmm(p["dec2.bias"][:, None, :], h, p["dec2.weight"]))  # (3, B, h1)
    y = torch.baddbmm(p["dec3.bias"][:, None, :], h, p["dec3.weight"])  # (3, B, N)
    lin = (c @ wl.permute(1, 0, 2).reshape(k, -1) + p["lin.bias"].reshape(-1)).view(b, 3, -1)
    return y.transpose(0, 1) + lin
