"""Training the descriptor network (``pano4d train``).

One run folder holds everything: ``config.json``, ``segmentations.npz`` (the ``M x V``
labels of the template), ``checkpoint.safetensors`` + ``checkpoint.json`` (model,
optimiser, step; written atomically every few minutes and at the end),
``metrics.jsonl`` (one JSON object per logged step), ``curves.png`` and the exported
``model.safetensors`` + ``model.json`` (what :func:`pano4d.net.load_descriptor` reads).

Determinism: the batch of step ``t`` is drawn from a generator seeded by
``(seed, t, rank)`` and the learning rate is a pure function of ``t``, so a resumed run
follows the same path as an uninterrupted one.

Multi-GPU / multi-node: launch with ``torchrun --nproc_per_node N -m pano4d.cli train
...``; each rank draws its own batches, gradients are averaged by DDP
(``gloo`` on CPU, ``nccl`` on CUDA) and rank 0 writes the run folder.
"""

from __future__ import annotations

import json
import math
import os
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
import torch
from torch import nn
from tqdm import tqdm

from pano4d._atomic import atomic_path, load_npz, save_npz, write_text
from pano4d.errors import InputError
from pano4d.net.data import Cache
from pano4d.net.hourglass import DescriptorNet, NetConfig
from pano4d.net.loss import data_loss, reg_loss
from pano4d.ops.device import resolve_device


@dataclass
class TrainConfig:
    """Hyper-parameters of a run (``--config FILE`` is this as JSON; unknown keys are refused).

    Attributes
    ----------
    net
        Architecture.
    views
        ``"pdm"`` or ``"perspective"`` (see :mod:`pano4d.net.data`).
    size
        Image side, pixels (divisible by ``2**net.depth``).
    steps
        Optimiser steps.
    batch
        Images per step (per rank).
    lr, weight_decay
        AdamW; cosine decay to 2 % after a linear warm-up of ``warmup`` steps.
    reg_weight
        ``lambda`` in ``L_data + lambda L_reg``.
    pixels
        Foreground pixels per step that enter ``L_data`` (all enter ``L_reg``).
    val_fraction
        Fraction of the subjects held out for validation.
    val_every
        Steps between validations (and metric lines).
    val_images
        Validation images (fixed set).
    checkpoint_minutes
        Wall-clock minutes between checkpoints.
    shift
        Random circular azimuth shift of PDMs (a rotation of the cameras about the up axis).
    coarse_weight
        Weight of the coarse classifiers' cross-entropy in ``L_data`` (networks with
        ``net.n_coarse > 0``).
    jitter_cm, jitter_deg
        Rendering jitter of the cache: the PDM centre moves by ``N(0, jitter_cm)`` per
        axis and the body tilts by ``N(0, jitter_deg)`` about a random horizontal axis, once
        per sample, so the descriptor survives an imperfect centre and up axis.
    channels_last
        Channels-last memory format (faster on CPU: ``bench/train_budget.py``).
    seed
        Everything random.
    segmentation_seed
        Seed of the segmentations.
    init
        A model (``.safetensors`` or run folder) whose weights, classifiers and
        segmentations start this run (continued training with a fresh schedule);
        empty for a random start.
    """

    net: NetConfig = field(default_factory=NetConfig)
    views: str = "pdm"
    size: int = 96
    steps: int = 1000
    batch: int = 8
    lr: float = 2e-3
    weight_decay: float = 1e-4
    warmup: int = 100
    reg_weight: float = 1.0
    pixels: int = 2048
    val_fraction: float = 0.1
    val_every: int = 100
    val_images: int = 96
    checkpoint_minutes: float = 5.0
    shift: bool = True
    coarse_weight: float = 1.0
    jitter_cm: float = 0.0
    jitter_deg: float = 0.0
    channels_last: bool = False
    seed: int = 0
    segmentation_seed: int = 0
    init: str = ""

    def to_json(self) -> dict:
        d = asdict(self)
        d["net"] = self.net.to_json()
        return d

    @classmethod
    def from_json(cls, d: dict) -> TrainConfig:
        d = dict(d)
        known = {f for f in cls.__dataclass_fields__}
        bad = set(d) - known
        if bad:
            raise InputError(f"unknown training config keys: {', '.join(sorted(bad))}")
        net = d.pop("net", {})
        nbad = set(net) - set(NetConfig.__dataclass_fields__)
        if nbad:
            raise InputError(f"unknown network config keys: {', '.join(sorted(nbad))}")
        return cls(net=NetConfig(**net), **d)


def learning_rate(cfg: TrainConfig, step: int) -> float:
    """Learning rate at ``step`` (warm-up, then cosine to 2 % of ``lr``)."""
    if step < cfg.warmup:
        return cfg.lr * (step + 1) / cfg.warmup
    t = (step - cfg.warmup) / max(1, cfg.steps - cfg.warmup)
    return cfg.lr * (0.02 + 0.98 * 0.5 * (1 + math.cos(math.pi * min(1.0, t))))


class _Objective(nn.Module):
    """The network plus its loss in one ``forward`` (what DDP wraps)."""

    def __init__(self, net: DescriptorNet, reg_weight: float, coarse_weight: float = 1.0) -> None:
        super().__init__()
        self.net = net
        self.reg_weight = reg_weight
        self.coarse_weight = coarse_weight

    def forward(self, x: torch.Tensor, fg: torch.Tensor, sel: torch.Tensor, labels: torch.Tensor,
                reg_labels: torch.Tensor, image: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        K, M = self.net.config.n_labels, self.net.config.n_segmentations
        ld = lr_ = x.new_zeros(())
        for out in self.net.forward_all(x):
            d = out.permute(0, 2, 3, 1).reshape(-1, out.shape[1])[fg]  # (N_fg, d)
            ld = ld + data_loss(self.net.classify(d[sel]), labels[:M])
            if self.net.config.n_coarse:
                ld = ld + self.coarse_weight * data_loss(self.net.classify_coarse(d[sel]), labels[M:])
            if self.reg_weight:
                lr_ = lr_ + reg_loss(d, reg_labels, image, K)
        return ld + self.reg_weight * lr_, ld.detach(), lr_.detach()


def split_samples(subject: np.ndarray, val_fraction: float, group: np.ndarray | None = None
                  ) -> tuple[np.ndarray, np.ndarray]:
    """Sample indices of the training and validation subjects: the last subjects of each
    ``group`` (training set) validate."""
    group = np.zeros(len(subject), np.int32) if group is None else np.asarray(group)
    is_val = np.zeros(len(subject), bool)
    for g in np.unique(group):
        mine = group == g
        subs = np.unique(subject[mine])
        n_val = max(1, int(round(len(subs) * val_fraction))) if len(subs) > 1 else 0
        is_val |= mine & np.isin(subject, subs[len(subs) - n_val:])
    return np.flatnonzero(~is_val), np.flatnonzero(is_val)


class _Batches:
    """Draws the images of a step from the cache, deterministically from ``(seed, step, rank)``."""

    def __init__(self, cache: Cache, samples: np.ndarray, segs: np.ndarray, cfg: TrainConfig, rank: int) -> None:
        self.cache, self.samples, self.segs, self.cfg, self.rank = cache, samples, segs, cfg, rank
        self.n_views = cache.inputs.shape[1]

    def images(self, idx: np.ndarray, rng: np.random.Generator | None) -> tuple[np.ndarray, np.ndarray]:
        s, v = idx // self.n_views, idx % self.n_views
        x = self.cache.inputs[s, v].astype(np.float32)
        tv = self.cache.template_vertex[s, v].astype(np.int64)
        if rng is not None and self.cfg.shift and self.cache.kind == "pdm":
            for i, k in enumerate(rng.integers(0, x.shape[-1], size=len(idx))):
                x[i] = np.roll(x[i], int(k), axis=-1)
                tv[i] = np.roll(tv[i], int(k), axis=-1)
        return x, tv

    def step(self, step: int) -> tuple[np.ndarray, ...]:
        cfg = self.cfg
        rng = np.random.default_rng(np.random.SeedSequence(entropy=cfg.seed, spawn_key=(step, self.rank)))
        items = self.samples[:, None] * self.n_views + np.arange(self.n_views)[None]
        idx = rng.choice(items.ravel(), size=cfg.batch, replace=len(items.ravel()) < cfg.batch)
        x, tv = self.images(idx, rng)
        return (x, *pixel_targets(tv, self.segs, cfg.pixels, rng, cfg.net.n_segmentations))


def pixel_targets(tv: np.ndarray, segs: np.ndarray, pixels: int, rng: np.random.Generator | None,
                  n_fine: int | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Targets of a batch.

    Parameters
    ----------
    tv
        ``(B, H, W) int64`` template vertex per pixel, -1 background.
    segs
        ``(M + M_c, V)`` segmentations: the ``M`` fine ones first, then any coarse ones.
    pixels
        Foreground pixels kept for ``L_data`` (all when ``rng`` is None).
    n_fine
        ``M`` (all rows when ``None``): ``L_reg`` uses fine segmentations only.

    Returns
    -------
    fg : ``(N,)`` flat indices of foreground pixels in ``(B, H, W)``.
    sel : ``(n,)`` the subset of ``range(N)`` entering ``L_data``.
    labels : ``(M + M_c, n)`` their labels in every segmentation.
    reg_labels : ``(N,)`` labels in segmentation ``m(i) = i mod M`` of each pixel's image ``i``.
    image : ``(N,)`` image index of each foreground pixel.
    """
    flat = tv.reshape(-1)
    fg = np.flatnonzero(flat >= 0)
    verts = flat[fg]
    if rng is not None and len(fg) > pixels:
        sel = np.sort(rng.choice(len(fg), size=pixels, replace=False))
    else:
        sel = np.arange(len(fg))
    labels = segs[:, verts[sel]].astype(np.int64)
    image = fg // (tv.shape[1] * tv.shape[2])
    reg_labels = segs[image % (n_fine or len(segs)), verts].astype(np.int64)
    return fg, sel, labels, reg_labels, image


# ---------------------------------------------------------------- checkpoints

def _flatten_optimizer(opt: torch.optim.Optimizer) -> tuple[dict[str, torch.Tensor], dict]:
    sd = opt.state_dict()
    tensors, scalars = {}, {}
    for pid, st in sd["state"].items():
        for k, v in st.items():
            if torch.is_tensor(v):
                tensors[f"opt.{pid}.{k}"] = v.detach().cpu().contiguous()
            else:
                scalars[f"{pid}.{k}"] = v
    return tensors, {"param_groups": sd["param_groups"], "scalars": scalars}


def _unflatten_optimizer(opt: torch.optim.Optimizer, tensors: dict[str, torch.Tensor], meta: dict) -> None:
    state: dict[int, dict] = {}
    for name, v in tensors.items():
        if not name.startswith("opt."):
            continue
        _, pid, k = name.split(".", 2)
        state.setdefault(int(pid), {})[k] = v
    for key, v in meta.get("scalars", {}).items():
        pid, k = key.split(".", 1)
        state.setdefault(int(pid), {})[k] = v
    opt.load_state_dict({"state": state, "param_groups": meta["param_groups"]})


def save_checkpoint(run: Path, net: DescriptorNet, opt: torch.optim.Optimizer, step: int, cfg: TrainConfig,
                    extra: dict | None = None) -> None:
    """Model + optimiser at ``step`` as ``checkpoint.safetensors`` + ``checkpoint.json`` (atomic)."""
    from safetensors.torch import save_file

    tensors = {f"net.{k}": v.detach().cpu().contiguous() for k, v in net.state_dict().items()}
    ot, ometa = _flatten_optimizer(opt)
    tensors.update(ot)
    with atomic_path(run / "checkpoint.safetensors") as tmp:
        save_file(tensors, str(tmp))
    write_text(run / "checkpoint.json", json.dumps({"step": step, "config": cfg.to_json(), "optimizer": ometa,
                                                    **(extra or {})}, indent=1))


def load_checkpoint(run: Path, net: DescriptorNet, opt: torch.optim.Optimizer | None, device: torch.device) -> dict:
    """Restore a checkpoint into ``net`` (and ``opt``); returns the JSON part."""
    from safetensors.torch import load_file

    meta = json.loads((run / "checkpoint.json").read_text())
    tensors = load_file(str(run / "checkpoint.safetensors"), device=str(device))
    net.load_state_dict({k[4:]: v for k, v in tensors.items() if k.startswith("net.")})
    if opt is not None:
        _unflatten_optimizer(opt, tensors, meta["optimizer"])
    return meta


def export_model(run: Path, net: DescriptorNet, cfg: TrainConfig, kind: str, size: int, info: dict,
                 segmentations: np.ndarray | None = None, out: Path | None = None) -> Path:
    """Write the model ``model.safetensors`` + ``model.json`` (``out`` overrides the path).

    The weights include the classifiers and, as tensor ``segmentations`` ``(M, V) int16``,
    the template segmentations they were trained on, so a model file alone reproduces
    the per-pixel accuracies of ``bench/descriptor.py``.
    """
    from safetensors.torch import save_file

    sd = {k: v.detach().cpu().contiguous() for k, v in net.state_dict().items()}
    if segmentations is not None:
        sd["segmentations"] = torch.from_numpy(np.ascontiguousarray(segmentations, np.int16))
    path = Path(out) if out is not None else run / "model.safetensors"
    with atomic_path(path) as tmp:
        save_file(sd, str(tmp))
    meta = {"format": "pano4d-descriptor", "version": 1, "net": cfg.net.to_json(), "views": kind, "size": size,
            "input": "channel 0: (depth - R) / r_b on foreground, 0 elsewhere; channel 1: foreground mask",
            "train": cfg.to_json(), **info}
    write_text(path.with_suffix(".json"), json.dumps(meta, indent=1))
    return path


# ---------------------------------------------------------------- validation and plots

@torch.no_grad()
def evaluate(net: DescriptorNet, cache: Cache, samples: np.ndarray, segs: np.ndarray, n_images: int,
             device: torch.device, batch: int = 12, channels_last: bool = False) -> dict:
    """Per-pixel accuracy of every classifier on a fixed set of images.

    Returns ``{"accuracy": [M floats], "mean_accuracy": float, "loss_data": float}`` for
    the fine classifiers, plus ``"coarse_accuracy"`` (mean over the coarse ones) when the
    network has them.
    """
    was = net.training
    net.eval()
    P = cache.inputs.shape[1]
    items = (samples[:, None] * P + np.arange(P)[None]).ravel()
    rng = np.random.default_rng(1234)
    items = np.sort(rng.choice(items, size=min(n_images, len(items)), replace=False))
    M = net.config.n_segmentations
    correct = np.zeros(M)
    coarse = np.zeros(max(net.config.n_coarse, 1))
    total = 0
    loss_sum = 0.0
    cl = torch.channels_last if channels_last else torch.contiguous_format
    for s in range(0, len(items), batch):
        idx = items[s:s + batch]
        x = cache.inputs[idx // P, idx % P].astype(np.float32)
        tv = cache.template_vertex[idx // P, idx % P].astype(np.int64)
        fg, sel, labels, _, _ = pixel_targets(tv, segs, 0, None)
        out = net(torch.from_numpy(x).to(device).contiguous(memory_format=cl))
        d = out.permute(0, 2, 3, 1).reshape(-1, out.shape[1])[torch.from_numpy(fg).to(device)]
        logits = net.classify(d)
        lab = torch.from_numpy(labels).to(device)
        correct += (logits.argmax(-1) == lab[:M]).sum(1).cpu().numpy()
        if net.config.n_coarse:
            coarse += (net.classify_coarse(d).argmax(-1) == lab[M:]).sum(1).cpu().numpy()
        loss_sum += float(data_loss(logits, lab[:M])) * len(fg)
        total += len(fg)
    net.train(was)
    acc = (correct / max(total, 1)).tolist()
    res = {"accuracy": acc, "mean_accuracy": float(np.mean(acc)), "loss_data": loss_sum / max(total, 1)}
    if net.config.n_coarse:
        res["coarse_accuracy"] = float(np.mean(coarse / max(total, 1)))
    return res


def plot_curves(run: Path) -> None:
    """``curves.png``: training loss terms and validation accuracy vs step."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    if not (run / "metrics.jsonl").exists():
        return
    rows = [json.loads(line) for line in (run / "metrics.jsonl").read_text().splitlines() if line.strip()]
    if not rows:
        return
    st = [r["step"] for r in rows]
    fig, ax = plt.subplots(1, 2, figsize=(10, 3.6))
    ax[0].plot(st, [r["loss_data"] for r in rows], label="train L_data")
    ax[0].plot(st, [r["val"]["loss_data"] for r in rows], label="val L_data")
    ax[0].plot(st, [r["loss_reg"] for r in rows], label="train L_reg")
    ax[0].set_xlabel("step")
    ax[0].legend()
    ax[0].grid(alpha=0.3)
    ax[1].plot(st, [100 * r["val"]["mean_accuracy"] for r in rows], color="C3")
    ax[1].set_xlabel("step")
    ax[1].set_ylabel("val per-pixel accuracy, % (mean over segmentations)")
    ax[1].grid(alpha=0.3)
    fig.suptitle(run.name)
    fig.tight_layout()
    with atomic_path(run / "curves.png") as tmp:
        fig.savefig(tmp, dpi=110)
    plt.close(fig)


# ---------------------------------------------------------------- the loop

def init_history(cfg: TrainConfig) -> dict:
    """What a warm-started run continued: the init model's own steps and seconds (summed
    over its history), so a model's JSON states its whole training budget."""
    if not cfg.init:
        return {}
    from pano4d.net.model import model_files

    meta = json.loads(model_files(cfg.init)[1].read_text())
    return {"init_steps": int(meta.get("steps", 0)) + int(meta.get("init_steps", 0)),
            "init_train_seconds": float(meta.get("train_seconds", 0.0)) + float(meta.get("init_train_seconds", 0.0))}


def _init_weights(cfg: TrainConfig) -> dict[str, torch.Tensor]:
    """The state dict of ``cfg.init`` (checked against ``cfg.net``)."""
    from safetensors.torch import load_file

    from pano4d.net.model import model_files

    p, js = model_files(cfg.init)
    if not p.is_file() or not js.is_file():
        raise InputError("init model needs a .safetensors file with its .json beside it", p)
    meta = json.loads(js.read_text())
    init_net = NetConfig(**meta.get("net", {}))
    # an init without coarse heads may gain them; one with heads must match them
    if init_net.backbone() != cfg.net.backbone() or (init_net.n_coarse and init_net != cfg.net):
        raise InputError(f"init model's network {meta.get('net')} differs from the config's {cfg.net.to_json()}", p)
    if meta.get("views") != cfg.views or int(meta.get("size", -1)) != cfg.size:
        raise InputError(f"init model is for {meta.get('views')} at {meta.get('size')} px, the config asks for "
                         f"{cfg.views} at {cfg.size}", p)
    return load_file(str(p), device="cpu")


def template_segmentations(cfg: TrainConfig, progress: bool = True, coarse_only: bool = False) -> np.ndarray:
    """``(M + M_c, V) int16`` segmentations of the synthetic template in its rest pose (the
    ``M`` fine ones, then the ``M_c`` coarse ones of ``cfg.net``; only the coarse ones with
    ``coarse_only``)."""
    from pano4d.net.segmentation import make_segmentations
    from pano4d.synth import get_body_model

    model = get_body_model()
    rest = model.forward({}).vertices[0]
    parts = []
    if not coarse_only:
        parts.append(make_segmentations(rest, model.faces, cfg.net.n_segmentations, cfg.net.n_labels,
                                        cfg.segmentation_seed, progress))
    if cfg.net.n_coarse:
        parts.append(make_segmentations(rest, model.faces, cfg.net.n_coarse, cfg.net.coarse_labels,
                                        cfg.segmentation_seed + 1000, progress))
    return np.concatenate(parts)


def cache_for(data: str | os.PathLike[str], cfg: TrainConfig, progress: bool = True) -> Path:
    """The rendered cache of a training set for ``cfg``'s views, size and jitter (built once,
    then reused).

    ``data`` is a folder of samples (the cache goes to
    ``DATA/cache_<views>_<size>[_j<cm>-<deg>].npz``) or a cache file.
    """
    from pano4d.net.data import build_cache

    d = Path(data)
    if d.is_file():
        return d
    if not d.is_dir():
        raise InputError("no such training-data folder", d)
    tag = f"_j{cfg.jitter_cm:g}-{cfg.jitter_deg:g}" if (cfg.jitter_cm or cfg.jitter_deg) else ""
    path = d / f"cache_{cfg.views}_{cfg.size}{tag}.npz"
    if not path.exists():
        build_cache(d, cfg.views, cfg.size, seed=cfg.seed, progress=progress, jitter_cm=cfg.jitter_cm,
                    jitter_deg=cfg.jitter_deg).save(path)
    return path


def export_checkpoint(run_dir: str | os.PathLike[str], out: str | os.PathLike[str] | None = None) -> Path:
    """The model of a run's last checkpoint, as a loadable model file (a run stopped, or still
    going, before its last step: its learning-rate schedule has not finished).

    Writes ``RUN/model_step<N>.safetensors`` + ``.json`` (or ``out``); the JSON's ``steps`` is
    the checkpoint's step and ``partial`` is true. Returns the path.
    """
    run = Path(run_dir)
    if not (run / "checkpoint.json").exists():
        raise InputError("no checkpoint in the run folder", run)
    cfg = TrainConfig.from_json(json.loads((run / "config.json").read_text()))
    net = DescriptorNet(cfg.net)
    meta = load_checkpoint(run, net, None, torch.device("cpu"))
    step = int(meta["step"])
    segs = load_npz(run / "segmentations.npz")["labels"]
    rows = [json.loads(ln) for ln in (run / "metrics.jsonl").read_text().splitlines() if ln.strip()] \
        if (run / "metrics.jsonl").exists() else []
    val = next((r["val"] for r in reversed(rows) if r["step"] <= step), {})
    info = {"steps": step, "train_seconds": float(meta.get("train_seconds", 0.0)), "partial": True,
            "planned_steps": cfg.steps, "validation": val, "device": "cpu", **init_history(cfg)}
    path = Path(out) if out is not None else run / f"model_step{step}.safetensors"
    return export_model(run, net, cfg, cfg.views, cfg.size, info, segs, out=path)


def train(cache_path: str | os.PathLike[str] | list, run_dir: str | os.PathLike[str], cfg: TrainConfig | None = None,
          device: str = "auto", resume: bool = False, progress: bool = True, segmentations: np.ndarray | None = None,
          max_steps: int | None = None) -> dict:
    """Train (or resume) a descriptor network on a rendered cache.

    Parameters
    ----------
    cache_path
        A cache written by :func:`pano4d.net.data.build_cache`, or a list of them (joined,
        their subjects kept apart).
    run_dir
        The run folder (created; an existing run needs ``resume=True``).
    cfg
        Hyper-parameters (on resume the run's own config is used).
    device
        ``"auto"``, ``"cpu"``, ``"cuda"``...
    segmentations
        ``(M, V)`` labels to use instead of the template's FPS segmentations (tests).
    max_steps
        Stop after this step even if ``cfg.steps`` is larger (an interrupted run, for tests).

    Returns
    -------
    The final validation metrics and timing.
    """
    run = Path(run_dir)
    world = int(os.environ.get("WORLD_SIZE", "1"))
    rank = int(os.environ.get("RANK", "0"))
    dev = resolve_device(device)
    if world > 1:
        import torch.distributed as dist

        if dev.type == "cuda":
            dev = torch.device("cuda", int(os.environ.get("LOCAL_RANK", "0")))
            torch.cuda.set_device(dev)
        dist.init_process_group("nccl" if dev.type == "cuda" else "gloo")
    if resume:
        if not (run / "checkpoint.json").exists():
            raise InputError("no checkpoint to resume from", run)
        cfg = TrainConfig.from_json(json.loads((run / "config.json").read_text()))
    else:
        if (run / "checkpoint.json").exists():
            raise InputError("run folder already holds a checkpoint; pass --resume or choose another --out", run)
        cfg = cfg or TrainConfig()
    paths = [Path(p) for p in (cache_path if isinstance(cache_path, (list, tuple)) else [cache_path])]
    caches = []
    for p in paths:
        c = Cache.load(p)
        if c.kind != cfg.views or c.size != cfg.size:
            raise InputError(f"cache holds {c.kind} views of {c.size} px, the config asks for "
                             f"{cfg.views} at {cfg.size}", p)
        caches.append(c)
    cache = Cache.concat(caches)
    del caches
    init_sd = _init_weights(cfg) if cfg.init and not resume else None
    if segmentations is None and init_sd is not None and "segmentations" in init_sd:
        segmentations = init_sd["segmentations"].numpy()
        if len(segmentations) == cfg.net.n_segmentations and cfg.net.n_coarse:
            # an init model without coarse classifiers: add them (fresh heads, new labels)
            coarse = template_segmentations(cfg, progress and rank == 0, coarse_only=True)
            segmentations = np.concatenate([segmentations, coarse])
    if segmentations is None:
        seg_file = run / "segmentations.npz"
        if seg_file.exists():
            segmentations = load_npz(seg_file)["labels"]
        else:
            segmentations = template_segmentations(cfg, progress and rank == 0)
    segs = np.asarray(segmentations)
    M, Mc = cfg.net.n_segmentations, cfg.net.n_coarse
    if (segs.shape[0] != M + Mc or int(segs[:M].max()) >= cfg.net.n_labels
            or (Mc and int(segs[M:].max()) >= cfg.net.coarse_labels)):
        raise InputError(f"segmentations {segs.shape} do not fit the network (M={M}, K={cfg.net.n_labels}, "
                         f"M_c={Mc}, K_c={cfg.net.coarse_labels})")
    if int(cache.template_vertex.max()) >= segs.shape[1]:
        raise InputError(f"cache shows template vertex {int(cache.template_vertex.max())} but the "
                         f"segmentations cover {segs.shape[1]}", paths[0])
    if rank == 0:
        run.mkdir(parents=True, exist_ok=True)
        write_text(run / "config.json", json.dumps(cfg.to_json(), indent=1))
        if not (run / "segmentations.npz").exists():
            save_npz(run / "segmentations.npz", labels=segs.astype(np.int16))
    tr, va = split_samples(cache.subject, cfg.val_fraction, cache.group)
    torch.manual_seed(cfg.seed)
    net = DescriptorNet(cfg.net)
    if init_sd is not None:
        missing, unexpected = net.load_state_dict({k: v for k, v in init_sd.items() if k != "segmentations"},
                                                  strict=False)
        if unexpected or set(missing) - {"coarse_weight", "coarse_bias"}:
            raise InputError(f"init model does not fit the network (missing {missing}, unexpected {unexpected})")
    net = net.to(dev)
    if cfg.channels_last:
        net = net.to(memory_format=torch.channels_last)
    opt = torch.optim.AdamW(net.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)
    start, elapsed = 0, 0.0
    if resume:
        meta = load_checkpoint(run, net, opt, dev)
        start, elapsed = int(meta["step"]), float(meta.get("train_seconds", 0.0))
        if rank == 0 and (run / "metrics.jsonl").exists():  # drop lines logged after the checkpoint
            keep = [ln for ln in (run / "metrics.jsonl").read_text().splitlines()
                    if ln.strip() and json.loads(ln)["step"] <= start]
            write_text(run / "metrics.jsonl", "".join(ln + "\n" for ln in keep))
    objective: nn.Module = _Objective(net, cfg.reg_weight, cfg.coarse_weight)
    if world > 1:
        from torch.nn.parallel import DistributedDataParallel

        objective = DistributedDataParallel(objective, device_ids=[dev.index] if dev.type == "cuda" else None)
    batches = _Batches(cache, tr, segs, cfg, rank)
    end = min(cfg.steps, max_steps) if max_steps is not None else cfg.steps
    t0, last_ckpt = time.time(), time.time()
    bar = tqdm(range(start, end), initial=start, total=cfg.steps, desc=f"training {run.name}",
               disable=not progress or rank != 0, unit="step")
    val = {}
    ema = None
    net.train()
    for step in bar:
        for g in opt.param_groups:
            g["lr"] = learning_rate(cfg, step)
        x, fg, sel, labels, reg_labels, image = batches.step(step)
        t = [torch.from_numpy(a).to(dev) for a in (x, fg, sel, labels, reg_labels, image)]
        if cfg.channels_last:
            t[0] = t[0].contiguous(memory_format=torch.channels_last)
        loss, ld, lr_ = objective(*t)
        opt.zero_grad(set_to_none=True)
        loss.backward()
        opt.step()
        ld_f, lr_f = float(ld) / cfg.net.stacks, float(lr_) / cfg.net.stacks
        ema = (ld_f, lr_f) if ema is None else (0.95 * ema[0] + 0.05 * ld_f, 0.95 * ema[1] + 0.05 * lr_f)
        done = step + 1
        last = done == end
        if rank == 0 and (done % cfg.val_every == 0 or last):
            val = evaluate(net, cache, va if len(va) else tr, segs, cfg.val_images, dev,
                           channels_last=cfg.channels_last)
            row = {"step": done, "lr": learning_rate(cfg, step), "loss_data": ema[0], "loss_reg": ema[1],
                   "val": val, "seconds": elapsed + time.time() - t0}
            with open(run / "metrics.jsonl", "a") as fh:
                fh.write(json.dumps(row) + "\n")
            bar.set_postfix(L_data=f"{ema[0]:.3f}", L_reg=f"{ema[1]:.3f}", val_acc=f"{100 * val['mean_accuracy']:.1f}%",
                            **({"coarse": f"{100 * val['coarse_accuracy']:.1f}%"} if "coarse_accuracy" in val else {}))
        if rank == 0 and (last or time.time() - last_ckpt > 60 * cfg.checkpoint_minutes):
            save_checkpoint(run, net, opt, done, cfg, {"train_seconds": elapsed + time.time() - t0})
            plot_curves(run)
            last_ckpt = time.time()
    bar.close()
    seconds = elapsed + time.time() - t0
    info = {"steps": end, "train_seconds": seconds, "device": str(dev), "world_size": world,
            "train_samples": len(tr), "val_samples": len(va), "validation": val, **init_history(cfg)}
    if rank == 0 and end == cfg.steps:
        export_model(run, net, cfg, cache.kind, cache.size, info, segs)
    if world > 1:
        import torch.distributed as dist

        dist.destroy_process_group()
    return info
