"""The parametric body: a thin wrapper around ``anny`` (the only module that imports it).

Conventions of the wrapped model (checked, see ``tests/test_synth.py``): metres, Z up,
the body faces -Y, its left side is +X, rest pose is an A-pose with the pelvis at the
origin. Poses are per-bone rotations about *world-aligned* axes carried by the parent
bone ("local-ref" parameterisation of anny).

Only the body surface is kept: anny's mesh has four components (body, two eyeballs,
tongue); pano4d's template is the body component, re-indexed.
"""

from __future__ import annotations

import contextlib
import os
import sys
import threading
import warnings
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import numpy as np

from pano4d.errors import UnknownNameError

_LOCK = threading.Lock()
_MODEL: BodyModel | None = None


def cache_dir() -> Path:
    """pano4d's cache folder (``$PANO4D_CACHE`` or ``~/.cache/pano4d``)."""
    return Path(os.environ.get("PANO4D_CACHE", Path.home() / ".cache" / "pano4d"))


@contextlib.contextmanager
def _stderr_silenced():
    """File descriptor 2 to /dev/null for the block (C libraries print past ``sys.stderr``)."""
    sys.stderr.flush()
    saved = os.dup(2)
    try:
        with open(os.devnull, "w") as null:
            os.dup2(null.fileno(), 2)
            yield
    finally:
        os.dup2(saved, 2)
        os.close(saved)


def _import_anny():
    # anny's first model build writes ~0.8 GB of cache: keep it in pano4d's cache folder.
    os.environ.setdefault("ANNY_CACHE_DIR", str(cache_dir() / "anny"))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        import warp  # noqa: PLC0415

        # anny's warp prints a banner, module-load lines and (from C, on stderr) a CUDA-driver
        # warning on every CPU machine, where it works: initialise it quietly, once
        warp.config.quiet = True
        warp.config.verbose = False
        if hasattr(warp.config, "log_level") and hasattr(warp, "LOG_WARNING"):
            warp.config.log_level = warp.LOG_WARNING
        with _stderr_silenced():
            warp.init()
        import anny  # noqa: PLC0415
    return anny


@dataclass(frozen=True)
class PosedBatch:
    """Posed bodies of one batch.

    Attributes
    ----------
    vertices
        ``(B, V, 3) float64`` body-template vertices, metres.
    joints
        ``(B, J, 3) float64`` bone head positions, metres (``BodyModel.bone_labels`` order).
    """

    vertices: np.ndarray
    joints: np.ndarray


class BodyModel:
    """The anny body restricted to its body surface.

    Build it once with :func:`get_body_model` (the first build on a machine takes a
    few minutes and is cached; later loads take about a second).

    Attributes
    ----------
    faces
        ``(F, 3) int64`` triangles of the body template (about 26.7k).
    n_vertices
        Number of template vertices (about 13.4k).
    bone_labels
        The rig's bone names (104), e.g. ``"upperarm01.L"``.
    """

    def __init__(self) -> None:
        anny = _import_anny()
        import torch  # noqa: PLC0415

        self._torch = torch
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            self._anny = anny.Anny(topology="anny", rig="anny", phenotypes="all", local_changes="default")
        self.dtype = self._anny.dtype
        self.bone_labels: list[str] = list(self._anny.bone_labels)
        self.phenotype_labels: list[str] = list(self._anny.phenotype_labels)
        faces_all = self._anny.get_triangular_faces().cpu().numpy().astype(np.int64)
        self._faces_all = faces_all
        self._body_vertex_index, self.faces = _largest_component(faces_all, int(self._anny.template_vertices.shape[0]))

    @property
    def n_vertices(self) -> int:
        return int(self._body_vertex_index.shape[0])

    @property
    def body_vertex_index(self) -> np.ndarray:
        """``(V,) int64`` indices of the body-template vertices in anny's full mesh."""
        return self._body_vertex_index

    @cached_property
    def bone_index(self) -> dict[str, int]:
        return {b: i for i, b in enumerate(self.bone_labels)}

    @cached_property
    def limb_labels(self) -> np.ndarray:
        """``(V,) int8`` limb of every body-template vertex, by its heaviest skinning bone:
        0 torso and head, 1 left arm, 2 right arm, 3 left leg, 4 right leg (:data:`LIMBS`;
        arms from the upper arm to the fingertips, legs from the upper leg to the toes)."""
        idx = self._anny.vertex_bone_indices.cpu().numpy()
        w = self._anny.vertex_bone_weights.cpu().numpy()
        bone = idx[np.arange(len(idx)), np.argmax(w, axis=1)][self._body_vertex_index]
        of_bone = np.zeros(len(self.bone_labels), np.int8)
        arm = ("upperarm", "lowerarm", "wrist", "finger", "metacarpal")
        leg = ("upperleg", "lowerleg", "foot", "toe")
        for i, name in enumerate(self.bone_labels):
            side = name.rsplit(".", 1)[-1] if "." in name else ""
            if side not in ("L", "R"):
                continue
            if name.startswith(arm):
                of_bone[i] = 1 if side == "L" else 2
            elif name.startswith(leg):
                of_bone[i] = 3 if side == "L" else 4
        return of_bone[bone]

    def forward(self, phenotypes: list[dict[str, float]] | dict[str, float],
                rotations: dict[str, np.ndarray] | None = None,
                translation: np.ndarray | None = None) -> PosedBatch:
        """Pose a batch of bodies.

        Parameters
        ----------
        phenotypes
            One dict of anny phenotype values in [0, 1] per body (a single dict is
            broadcast); missing keys take anny's default 0.5.
        rotations
            ``bone -> (B, 3, 3)`` rotation matrices about world-aligned axes (anny's
            "local-ref" deltas); missing bones stay at rest.
        translation
            ``(B, 3)`` root translation in metres.

        Returns
        -------
        PosedBatch
        """
        torch = self._torch
        rotations = rotations or {}
        b = 1
        for r in rotations.values():
            b = max(b, np.asarray(r).shape[0])
        if translation is not None:
            b = max(b, np.asarray(translation).shape[0])
        if isinstance(phenotypes, dict):
            phenotypes = [phenotypes] * b
        if len(phenotypes) != 1 and b != 1 and len(phenotypes) != b:
            raise ValueError(f"got {len(phenotypes)} phenotype sets for a batch of {b}")
        b = max(b, len(phenotypes))
        phen = {k: torch.tensor([float(p.get(k, 0.5)) for p in phenotypes], dtype=self.dtype)
                for k in self.phenotype_labels}
        pose = None
        if rotations or translation is not None:
            pose = {}
            for bone, r in rotations.items():
                if bone not in self.bone_index:
                    raise UnknownNameError(f"unknown bone {bone!r}")
                rr = np.broadcast_to(np.asarray(r, dtype=np.float64), (b, 3, 3))
                t = torch.eye(4, dtype=self.dtype).repeat(b, 1, 1)
                t[:, :3, :3] = torch.from_numpy(np.array(rr))
                pose[bone] = t
            if translation is not None:
                t = pose.get("root", torch.eye(4, dtype=self.dtype).repeat(b, 1, 1)).clone()
                t[:, :3, 3] = torch.from_numpy(np.broadcast_to(np.asarray(translation, np.float64), (b, 3)).copy())
                pose["root"] = t
            if not pose:
                pose = None
        with torch.no_grad():
            out = self._anny(pose_parameters=pose, phenotype_kwargs=phen)
        v = out["vertices"].cpu().numpy()[:, self._body_vertex_index]
        j = out["bone_poses"][:, :, :3, 3].cpu().numpy()
        if v.shape[0] != b:
            v = np.broadcast_to(v, (b, *v.shape[1:])).copy()
            j = np.broadcast_to(j, (b, *j.shape[1:])).copy()
        return PosedBatch(v.astype(np.float64), j.astype(np.float64))


def _largest_component(faces: np.ndarray, n_vertices: int) -> tuple[np.ndarray, np.ndarray]:
    """Vertices and re-indexed faces of the largest face-connected component."""
    import scipy.sparse as sp  # noqa: PLC0415
    from scipy.sparse.csgraph import connected_components  # noqa: PLC0415

    rows = np.repeat(np.arange(len(faces)), 3)
    inc = sp.coo_matrix((np.ones(rows.size), (rows, faces.ravel())), shape=(len(faces), n_vertices)).tocsr()
    _, labels = connected_components(inc.T @ inc, directed=False)
    vlab = labels
    used = np.zeros(n_vertices, bool)
    used[faces.ravel()] = True
    counts = np.bincount(vlab[faces[:, 0]], minlength=labels.max() + 1)
    big = int(np.argmax(counts))
    keep_v = np.flatnonzero(used & (vlab == big))
    remap = -np.ones(n_vertices, np.int64)
    remap[keep_v] = np.arange(keep_v.size)
    keep_f = faces[vlab[faces[:, 0]] == big]
    return keep_v, remap[keep_f]


LIMBS: tuple[str, ...] = ("torso", "left arm", "right arm", "left leg", "right leg")


def get_body_model() -> BodyModel:
    """The process-wide :class:`BodyModel` (built on first use, thread-safe)."""
    global _MODEL
    with _LOCK:
        if _MODEL is None:
            _MODEL = BodyModel()
        return _MODEL
