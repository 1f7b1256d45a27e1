"""Loading a trained descriptor network and computing descriptors of a mesh.

The package ships three trained models in ``pano4d/models/``: ``descriptor_pdm`` (the
default, on the 6 PDMs), ``descriptor_pdm_v1`` (the default before it, kept for
comparison) and ``descriptor_perspective`` (the first network on perspective depth maps
from 144 views, for the paper's self-evaluation). See ``docs/model.md``.
"""

from __future__ import annotations

import json
import os
import uuid
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path

import numpy as np
import torch

from pano4d.errors import InputError
from pano4d.net.hourglass import DescriptorNet, NetConfig
from pano4d.net.inputs import input_of

#: the shipped models by name: ``descriptor_<name>.safetensors`` in ``pano4d/models/``
SHIPPED: tuple[str, ...] = ("pdm", "pdm_v1", "perspective")


def shipped_model_path(views: str = "pdm") -> Path:
    """Path of a model shipped in the package (``"pdm"``, ``"pdm_v1"`` or ``"perspective"``)."""
    if views not in SHIPPED:
        raise InputError(f"no shipped model for views {views!r}; shipped: {', '.join(SHIPPED)}")
    return Path(str(resources.files("pano4d") / "models" / f"descriptor_{views}.safetensors"))


@dataclass
class Descriptor:
    """A descriptor network ready for inference.

    Attributes
    ----------
    net
        The network (eval mode, on ``device``).
    views
        ``"pdm"`` or ``"perspective"``: what the network was trained on.
    size
        Image side it was trained at, pixels.
    meta
        The model's JSON (training config, validation figures).
    device
        Where it runs.
    segmentations
        ``(M, V) int16`` the template segmentations of its classifiers, when the file has them.
    """

    net: DescriptorNet
    views: str
    size: int
    meta: dict
    device: torch.device
    segmentations: np.ndarray | None = None
    #: identity of this loaded model (kept by a pickled copy, e.g. on a Dask worker): the key
    #: under which a :class:`~pano4d.surface.Surface` keeps its descriptors
    token: str = field(default_factory=lambda: uuid.uuid4().hex, compare=False)

    @property
    def dim(self) -> int:
        return self.net.config.descriptor_dim

    @torch.no_grad()
    def __call__(self, stack, batch: int = 24) -> np.ndarray:
        """Unit descriptors of every pixel of a stack.

        Parameters
        ----------
        stack
            A :class:`~pano4d.pdm.render.PDMStack` (PDMs or perspective views) of
            ``(P, H, W)``, ``H`` and ``W`` divisible by ``2**depth``.

        Returns
        -------
        ``(P, H, W, d) float32`` (background pixels carry values too; mask them).
        """
        x = input_of(stack)
        out = []
        for s in range(0, len(x), batch):
            # channels-last (NHWC) activations: oneDNN's convolutions run faster on CPU
            # (docs/design-notes.md, channels-last-inference; descriptors equal to ~1e-6)
            xb = torch.from_numpy(x[s:s + batch]).to(self.device).contiguous(memory_format=torch.channels_last)
            y = self.net(xb)
            out.append(y.permute(0, 2, 3, 1).float().cpu().numpy())
        return np.concatenate(out)

    def render(self, vertices: np.ndarray, faces: np.ndarray, up: str = "z"):
        """The stack this model expects for a mesh (its view kind and size)."""
        from pano4d.pdm.views import render_views

        return render_views(vertices, faces, self.views, self.size, up=up)


def model_files(path: str | os.PathLike[str]) -> tuple[Path, Path]:
    """``(weights .safetensors, config .json)`` of a model file or of a run folder holding
    ``model.safetensors`` (existence not checked)."""
    p = Path(path)
    if p.is_dir():
        p = p / "model.safetensors"
    return p, p.with_suffix(".json")


def load_descriptor(path: str | os.PathLike[str] | None = None, device: str = "auto") -> Descriptor:
    """Load a model (``model.safetensors`` + ``model.json`` beside it); the shipped PDM model by default.

    Parameters
    ----------
    path
        The ``.safetensors`` file, a run folder holding ``model.safetensors``, or one of
        ``"pdm"`` / ``"pdm_v1"`` / ``"perspective"`` for the shipped models.
    device
        ``"auto"``, ``"cpu"``, ``"cuda"``.
    """
    from safetensors.torch import load_file

    from pano4d.ops.device import resolve_device

    if path is None or str(path) in SHIPPED:
        p = shipped_model_path(str(path) if path is not None else "pdm")
    else:
        p = Path(path)
    p, js = model_files(p)
    if not p.is_file():
        raise InputError("no such model file", p)
    if not js.is_file():
        raise InputError(f"model config {js.name} missing beside the weights", p)
    try:
        meta = json.loads(js.read_text())
        if meta.get("format") != "pano4d-descriptor":
            raise ValueError("not a pano4d descriptor config")
        cfg = NetConfig(**meta["net"])
        dev = resolve_device(device)
        net = DescriptorNet(cfg)
        sd = load_file(str(p), device="cpu")
        segs = sd.pop("segmentations", None)
        missing, unexpected = net.load_state_dict(sd, strict=False)
        if unexpected or any(not k.startswith("cls_") for k in missing):
            raise ValueError(f"weights do not fit the config (missing {missing[:3]}, unexpected {unexpected[:3]})")
    except InputError:
        raise
    except Exception as exc:
        raise InputError(f"not a usable descriptor model ({exc.__class__.__name__}: {exc})", p) from None
    net.to(dev, memory_format=torch.channels_last).eval()
    return Descriptor(net, meta["views"], int(meta["size"]), meta, dev,
                      None if segs is None else segs.numpy().astype(np.int16))
