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
from pano4d.pdm.render import PDMStack
from pano4d.pdm.views import render_views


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
    group
        ``(S,) int32`` which training set each sample came from (:meth:`concat`; zeros
        for one set), so validation holds out subjects of every set.
    """

    inputs: np.ndarray
    template_vertex: np.ndarray
    subject: np.ndarray
    kind: str
    size: int
    group: np.ndarray | None = None

    def save(self, path: str | os.PathLike[str], compressed: bool = True) -> None:
        save_npz(path, compressed=compressed, inputs=self.inputs, template_vertex=self.template_vertex,
                 subject=self.subject, meta=np.array(json.dumps({"kind": self.kind, "size": self.size})))

    @classmethod
    def load(cls, path: str | os.PathLike[str]) -> Cache:
        z = load_npz(path)
        meta = json.loads(str(z["meta"]))
        return cls(z["inputs"], z["template_vertex"], z["subject"], meta["kind"], int(meta["size"]))

    @classmethod
    def concat(cls, caches: list[Cache]) -> Cache:
        """One cache of several (training sets of different kinds); subjects stay apart."""
        if not caches:
            raise ValueError("no caches to join")
        if len({(c.kind, c.size, c.inputs.shape[1]) for c in caches}) > 1:
            raise InputError("caches to join differ in view kind, size or view count")
        if len(caches) == 1:
            return caches[0]
        subjects, offset = [], 0
        for c in caches:
            subjects.append(c.subject.astype(np.int64) + offset)
            offset += int(c.subject.max()) + 1 if len(c.subject) else 0
        group = np.concatenate([np.full(len(c.subject), i, np.int32) for i, c in enumerate(caches)])
        return cls(np.concatenate([c.inputs for c in caches]),
                   np.concatenate([c.template_vertex for c in caches]),
                   np.concatenate(subjects).astype(np.int32), caches[0].kind, caches[0].size, group)


def jitter_pose(vertices: np.ndarray, rng: np.random.Generator, centre_cm: float, tilt_deg: float
                ) -> tuple[np.ndarray, np.ndarray | None]:
    """An imperfect capture set-up: the body tilted and the PDM centre moved.

    Returns the vertices ``(V, 3)`` tilted by ``N(0, tilt_deg)`` degrees about a random
    horizontal axis through the bounding-box centre, and the PDM centre ``(3,)``: that
    centre plus ``N(0, centre_cm)`` centimetres per axis (``None`` when both are 0).
    """
    v = np.asarray(vertices, np.float64)
    if centre_cm <= 0 and tilt_deg <= 0:
        return v, None
    c = 0.5 * (v.min(0) + v.max(0))
    if tilt_deg > 0:
        from scipy.spatial.transform import Rotation

        a = rng.uniform(0, 2 * np.pi)
        axis = np.array([np.cos(a), np.sin(a), 0.0])
        R = Rotation.from_rotvec(axis * np.deg2rad(rng.normal(0, tilt_deg))).as_matrix()
        v = (v - c) @ R.T + c
    return v, c + rng.normal(0, centre_cm / 100.0, 3)


def build_cache(samples: str | os.PathLike[str], kind: str = "pdm", size: int = 96, n_views: int = 6,
                template_faces: np.ndarray | None = None, seed: int = 0, limit: int | None = None,
                progress: bool = True, jitter_cm: float = 0.0, jitter_deg: float = 0.0) -> Cache:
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
    jitter_cm, jitter_deg
        Per-sample centre and tilt jitter (:func:`jitter_pose`; PDMs only).
    """
    listed = training_samples(samples)
    if limit is not None:
        listed = listed[:limit]
    if template_faces is None:
        from pano4d.synth import get_body_model

        template_faces = get_body_model().faces
    P = 6 if kind == "pdm" else n_views
    inputs = np.zeros((len(listed), P, 2, size, size), np.float16)
    tv = np.full((len(listed), P, size, size), -1, np.int16)
    subject = np.array([subj for _, subj, _ in listed], np.int32)
    for i, (k, _, p) in enumerate(tqdm(listed, desc=f"rendering {kind} views", unit="sample", disable=not progress)):
        z = load_npz(p)
        inputs[i], tv[i] = render_sample(z["vertices"], z["faces"],
                                         scan_template_vertices(z["gt_face"], z["gt_bary"], template_faces),
                                         kind, size, n_views, sample_rng(seed, k), jitter_cm, jitter_deg)
    return Cache(inputs, tv, subject, kind, size)


def training_samples(samples: str | os.PathLike[str]) -> list[tuple[int, int, Path]]:
    """The samples of a training set (a folder of ``pano4d synth train``), in order:
    ``(number, subject, path)``, the subject from ``meta.json``'s poses per subject."""
    folder = Path(samples)
    paths = sorted(folder.glob("sample_*.npz"))
    if not paths:
        raise InputError(f"{folder}: no sample_*.npz files (make them with `pano4d synth train`)")
    meta_path = folder / "meta.json"
    per_subject = json.loads(meta_path.read_text())["poses_per_subject"] if meta_path.exists() else 1
    numbers = [int(p.stem.split("_")[1]) for p in paths]
    return [(k, k // per_subject, p) for k, p in zip(numbers, paths)]


def sample_rng(seed: int, k: int) -> np.random.Generator:
    """The generator of training sample ``k``'s views and jitter (its own stream of ``seed``)."""
    return np.random.default_rng(np.random.SeedSequence(entropy=seed, spawn_key=(k,)))


def render_sample(vertices: np.ndarray, faces: np.ndarray, scan_template: np.ndarray, kind: str, size: int,
                  n_views: int, rng: np.random.Generator, jitter_cm: float = 0.0, jitter_deg: float = 0.0
                  ) -> tuple[np.ndarray, np.ndarray]:
    """One training sample's cache rows.

    Parameters
    ----------
    vertices, faces
        ``(V, 3)`` metres and ``(F, 3)``: the scan.
    scan_template
        ``(V,)`` template vertex of each scan vertex (:func:`scan_template_vertices`).
    kind, size, n_views
        See :func:`render_views`.
    rng
        Draws the jitter (PDMs) or the viewpoints (perspective); :func:`sample_rng`.
    jitter_cm, jitter_deg
        See :func:`jitter_pose`.

    Returns
    -------
    inputs : ``(P, 2, size, size) float16`` network inputs.
    template_vertex : ``(P, size, size) int16`` template vertex per pixel, -1 background.
    """
    v, centre = vertices, None
    if kind == "pdm":
        v, centre = jitter_pose(v, rng, jitter_cm, jitter_deg)
    stack = render_views(v, faces, kind, size, n_views, rng, center=centre)
    return (input_of(stack).astype(np.float16),
            pixel_template_vertices(stack, scan_template).astype(np.int16))
