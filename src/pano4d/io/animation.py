"""Mesh animations with one connectivity: the value the tracker produces and the codec eats."""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from pano4d._atomic import load_npz, save_npz
from pano4d.errors import InputError
from pano4d.io.mesh import list_mesh_files, load_mesh, save_mesh, validate_mesh


@dataclass
class Animation:
    """A temporally coherent mesh sequence.

    Attributes
    ----------
    faces
        ``(F, 3) int64`` triangles shared by all frames.
    vertices
        ``(N, V, 3) float32`` positions per frame, metres.
    fps
        Frames per second (metadata).
    """

    faces: np.ndarray
    vertices: np.ndarray
    fps: float = 30.0

    @property
    def n_frames(self) -> int:
        return int(self.vertices.shape[0])

    @property
    def n_vertices(self) -> int:
        return int(self.vertices.shape[1])


def validate_animation(faces: np.ndarray, vertices: np.ndarray, source: str | os.PathLike[str] | None = None
                       ) -> Animation:
    """Check shapes, indices and finiteness; return an :class:`Animation`."""
    v = np.asarray(vertices)
    if v.ndim != 3 or v.shape[-1] != 3 or v.shape[0] < 1 or v.shape[1] < 3:
        raise InputError(f"expected vertices of shape (N, V, 3), got {v.shape}", source)
    if not np.all(np.isfinite(v)):
        raise InputError("vertices contain NaN or infinite coordinates", source)
    _, f = validate_mesh(v[0], faces, source, check_units=False)
    return Animation(f, v.astype(np.float32))


def load_animation(path: str | os.PathLike[str]) -> Animation:
    """Read an animation: an ``.npz`` with ``faces (F,3)`` and ``vertices (N,V,3)`` (optional
    ``fps``), or a folder of frames that all share one connectivity.

    Raises
    ------
    InputError
        Missing keys, bad shapes, frames with differing connectivity.
    """
    p = Path(path)
    if p.is_dir():
        files = list_mesh_files(p)
        first = load_mesh(files[0])
        frames = [first.vertices]
        for q in files[1:]:
            m = load_mesh(q)
            if m.faces.shape != first.faces.shape or not np.array_equal(m.faces, first.faces):
                raise InputError(f"connectivity differs from {files[0].name} (not an animation; track it first)", q)
            frames.append(m.vertices)
        return validate_animation(first.faces, np.stack(frames), p)
    z = load_npz(p)
    if "segment_starts" in z:
        raise InputError(f"a sequence in {len(z['segment_starts'])} segments (different meshes, starting at frames "
                         f"{', '.join(str(int(x)) for x in z['segment_starts'])}): one animation is asked for here "
                         "(pano4d export and decompress take segments)", p)
    missing = [k for k in ("faces", "vertices") if k not in z]
    if missing:
        raise InputError(f"animation .npz needs keys faces and vertices (missing {', '.join(missing)})", p)
    anim = validate_animation(z["faces"], z["vertices"], p)
    if "fps" in z:
        anim.fps = float(z["fps"])
    return anim


def save_animation(path: str | os.PathLike[str], anim: Animation, frame_pattern: str = "frame_{:04d}.ply",
                   first_frame: int = 0, colors: np.ndarray | None = None) -> None:
    """Write an ``.npz`` (``faces``, ``vertices``, ``fps``, and ``colors (N, V, 3) uint8`` when
    ``colors`` (sRGB in [0, 1]) are given) or, for a folder path, one mesh per frame (PLY with
    vertex RGB)."""
    p = Path(path)
    c8 = None if colors is None else np.clip(np.rint(np.asarray(colors) * 255), 0, 255).astype(np.uint8)
    if p.suffix.lower() == ".npz":
        save_npz(p, faces=anim.faces.astype(np.int64), vertices=anim.vertices.astype(np.float32),
                 fps=np.float64(anim.fps), **({} if c8 is None else {"colors": c8}))
        return
    p.mkdir(parents=True, exist_ok=True)
    for n in range(anim.n_frames):
        save_mesh(p / frame_pattern.format(first_frame + n), anim.vertices[n], anim.faces,
                  colors=None if c8 is None else c8[n])


def load_animation_segments(path: str | os.PathLike[str]) -> list[tuple[int, Animation, int, list[str] | None,
                                                                        np.ndarray | None]]:
    """Read an animation that may come in segments (``pano4d run``'s ``anim.npz`` or
    ``decoded.npz``, ``pano4d track``'s output, ``pano4d decompress``'s ``.npz``): per segment
    ``(first frame, Animation, reference frame in it (0 when not stored), frame names or
    None, colours (N_k, V_k, 3) sRGB in [0, 1] or None)``. A file without segments gives one
    (:func:`load_animation` and its optional ``reference``, ``frames``, ``colors``)."""
    p = Path(path)
    if p.is_dir():
        return [(0, load_animation(p), 0, None, None)]
    z = load_npz(p)
    keys = ["" if "segment_starts" not in z else f"s{k}." for k in range(len(z.get("segment_starts", [0])))]
    starts = [0] if "segment_starts" not in z else [int(x) for x in z["segment_starts"]]
    fps = float(z["fps"]) if "fps" in z else None
    out = []
    for a, pre in zip(starts, keys, strict=True):
        missing = [k for k in ("faces", "vertices") if pre + k not in z]
        if missing:
            raise InputError(f"animation .npz needs keys faces and vertices (missing {', '.join(pre + k for k in missing)})",
                             p)
        anim = validate_animation(z[pre + "faces"], z[pre + "vertices"], p)
        f = z.get(pre + "fps", fps)
        if f is not None:
            anim.fps = float(f)
        base = int(z[pre + "reference"]) if pre + "reference" in z else 0
        names = [str(x) for x in z[pre + "frames"]] if pre + "frames" in z else None
        colors = None
        if pre + "colors" in z and z[pre + "colors"].shape == anim.vertices.shape:
            c = z[pre + "colors"]
            colors = c / 255.0 if c.dtype == np.uint8 else c
        out.append((a, anim, base, names, colors))
    if [a for a, *_ in out] != [0] + [a + an.n_frames for a, an, *_ in out[:-1]]:
        raise InputError("segments are not contiguous from frame 0", p)
    return out
