"""Training data for the descriptor network: rendered inputs and per-pixel template vertices.

A *cache* holds, for every training sample (a scan from ``pano4d synth train``), the
network input of ``P`` views and, per pixel, the template vertex it shows (through the
scan's ground truth). Labels of any segmentation follow by lookup,
``labels = segmentation[template_vertex]``, so one cache serves every segmentation.

Two view kinds: ``"pdm"`` (the 6 PDMs at the paper's latitudes, raster backend) and
``"perspective"`` (``P`` viewpoints drawn per sample from the 144-view grid of
:mod:`pano4d.pdm.perspective`, the input of Wei et al. 2016).
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from tqdm import tqdm

from pano4d._atomic import load_npz, save_npz
from pano4d.errors import InputError
from pano4d.net.inputs import input_of
from pano4d.pdm.camera import DEFAULT_LATITUDES
from pano4d.pdm.perspective import render_perspective, viewpoints
from pano4d.pdm.render import PDMStack, render_pdms

VIEW_KINDS: tuple[str, ...] = ("pdm", "perspective")


def scan_template_vertices(gt_face: np.ndarray, gt_bary: np.ndarray, template_faces: np.ndarray) -> np.ndarray:
    """``(V_scan,) int32``: the template vertex nearest to each scan vertex's ground-truth point.

    ``gt_face (V_scan,)`` and ``gt_bary (V_scan, 3)`` locate each scan vertex on the template
    (``pano4d.synth.scan_ground_truth``); the corner with the largest weight wins.
    """
    tf = np.asarray(template_faces)
    return tf[np.asarray(gt_face), np.argmax(np.asarray(gt_bary), axis=1)].astype(np.int32)


def pixel_template_vertices(stack: PDMStack, scan_template: np.ndarray) -> np.ndarray:
    """``(P, H, W) int32`` template vertex seen by each pixel (-1 on background)."""
    return np.where(stack.mask, np.asarray(scan_template)[np.where(stack.mask, stack.vertex, 0)], -1).astype(np.int32)


def render_views(vertices: np.ndarray, faces: np.ndarray, kind: str = "pdm", size: int = 96,
                 n_views: int = 6, rng: np.random.Generator | None = None, up: str = "z") -> PDMStack:
    """The views the network sees for one mesh.

    Parameters
    ----------
    kind
        ``"pdm"``: the 6 PDMs (``n_views`` ignored). ``"perspective"``: ``n_views`` random
        viewpoints of the 144-view grid when ``rng`` is given, else all 144.
    size
        Image side, pixels.
    """
    if kind == "pdm":
        return render_pdms(vertices, faces, DEFAULT_LATITUDES, width=size, height=size, backend="raster", up=up)
    if kind == "perspective":
        az, el = viewpoints()
        if rng is not None:
            pick = rng.choice(len(az), size=min(n_views, len(az)), replace=False)
            az, el = az[pick], el[pick]
        return render_perspective(vertices, faces, az, el, size=size, up=up)
    raise InputError(f"unknown view kind {kind!r}; known: {', '.join(VIEW_KINDS)}")


@dataclass
class Cache:
    """Rendered training data.

    Attributes
    ----------
    inputs
        ``(S, P, 2, H, W) float16`` network inputs.
    template_vertex
        ``(S, P, H, W) int16`` template vertex per pixel, -1 background.
    subject
        ``(S,) int32`` subject index of each sample (for the train/validation split).
    kind, size
        View kind and image side.
    """

    inputs: np.ndarray
    template_vertex: np.ndarray
    subject: np.ndarray
    kind: str
    size: int

    def save(self, path: str | os.PathLike[str]) -> None:
        save_npz(path, inputs=self.inputs, template_vertex=self.template_vertex, subject=self.subject,
                 meta=np.array(json.dumps({"kind": self.kind, "size": self.size})))

    @classmethod
    def load(cls, path: str | os.PathLike[str]) -> Cache:
        z = load_npz(path)
        meta = json.loads(str(z["meta"]))
        return cls(z["inputs"], z["template_vertex"], z["subject"], meta["kind"], int(meta["size"]))


def build_cache(samples: str | os.PathLike[str], kind: str = "pdm", size: int = 96, n_views: int = 6,
                template_faces: np.ndarray | None = None, seed: int = 0, limit: int | None = None,
                progress: bool = True) -> Cache:
    """Render every sample of a training set (``sample_*.npz`` from ``pano4d synth train``).

    Parameters
    ----------
    samples
        Folder of samples.
    kind, size, n_views
        See :func:`render_views`.
    template_faces
        ``(F, 3)`` the template's triangles; the synthetic body's by default.
    seed
        Seeds the perspective viewpoints (sample ``k`` uses ``(seed, k)``).
    limit
        Use only the first ``limit`` samples.
    """
    folder = Path(samples)
    paths = sorted(folder.glob("sample_*.npz"))
    if not paths:
        raise InputError(f"{folder}: no sample_*.npz files (make them with `pano4d synth train`)")
    if limit is not None:
        paths = paths[:limit]
    meta_path = folder / "meta.json"
    per_subject = json.loads(meta_path.read_text())["poses_per_subject"] if meta_path.exists() else 1
    if template_faces is None:
        from pano4d.synth import get_body_model

        template_faces = get_body_model().faces
    P = 6 if kind == "pdm" else n_views
    inputs = np.zeros((len(paths), P, 2, size, size), np.float16)
    tv = np.full((len(paths), P, size, size), -1, np.int16)
    subject = np.zeros(len(paths), np.int32)
    for i, p in enumerate(tqdm(paths, desc=f"rendering {kind} views", unit="sample", disable=not progress)):
        z = load_npz(p)
        k = int(p.stem.split("_")[1])
        rng = np.random.default_rng(np.random.SeedSequence(entropy=seed, spawn_key=(k,)))
        stack = render_views(z["vertices"], z["faces"], kind, size, n_views, rng)
        inputs[i] = input_of(stack)
        tv[i] = pixel_template_vertices(stack, scan_template_vertices(z["gt_face"], z["gt_bary"], template_faces))
        subject[i] = k // per_subject
    return Cache(inputs, tv, subject, kind, size)
