"""Reading and writing triangle meshes and mesh sequences (folders of frames).

Only geometry is kept: vertices ``(V, 3) float64`` in the file's units (metres for
pano4d's own data) and triangles ``(F, 3) int64``; polygons are triangulated by trimesh.
"""

from __future__ import annotations

import os
import warnings
from collections.abc import Iterable
from collections.abc import Sequence as SequenceABC
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import trimesh
from natsort import natsorted

from pano4d._atomic import atomic_path
from pano4d.errors import InputError

#: File suffixes recognised as meshes, in lower case.
MESH_SUFFIXES: tuple[str, ...] = (".ply", ".obj", ".off", ".glb")

#: A body-sized object has a bounding-box diagonal in this range when in metres.
PLAUSIBLE_DIAGONAL_M: tuple[float, float] = (0.05, 20.0)


class UnitsWarning(UserWarning):
    """The mesh's size suggests it is not in metres (millimetres, centimetres, ...)."""


@dataclass(frozen=True)
class Mesh:
    """A triangle mesh.

    Attributes
    ----------
    vertices
        ``(V, 3) float64`` vertex positions.
    faces
        ``(F, 3) int64`` vertex indices of each triangle.
    name
        A label (the file name for loaded meshes).
    """

    vertices: np.ndarray
    faces: np.ndarray
    name: str = ""

    @property
    def n_vertices(self) -> int:
        return int(self.vertices.shape[0])

    @property
    def n_faces(self) -> int:
        return int(self.faces.shape[0])

    def to_trimesh(self) -> trimesh.Trimesh:
        """A :class:`trimesh.Trimesh` view (no processing, no vertex merging)."""
        return trimesh.Trimesh(self.vertices, self.faces, process=False)


@dataclass(frozen=True)
class Sequence:
    """An ordered list of frames, each with its own vertices and connectivity.

    Attributes
    ----------
    frames
        The meshes, in playback order.
    names
        One label per frame (file names for loaded sequences).
    fps
        Frames per second, if known.
    """

    frames: list[Mesh]
    names: list[str] = field(default_factory=list)
    fps: float | None = None

    def __len__(self) -> int:
        return len(self.frames)

    def __getitem__(self, i: int) -> Mesh:
        return self.frames[i]

    def __iter__(self):
        return iter(self.frames)


def validate_mesh(vertices: np.ndarray, faces: np.ndarray, source: str | os.PathLike[str] | None = None,
                  check_units: bool = True) -> tuple[np.ndarray, np.ndarray]:
    """Check a triangle mesh and return it as ``(float64 (V,3), int64 (F,3))`` arrays.

    Parameters
    ----------
    vertices
        ``(V, 3)`` positions.
    faces
        ``(F, 3)`` triangle indices into ``vertices``.
    source
        File or label named in error messages.
    check_units
        Warn (:class:`UnitsWarning`) when the bounding box is not body-sized in metres.

    Raises
    ------
    InputError
        Empty mesh, no triangles, non-triangular faces, NaN/inf coordinates, indices out of range.
    """
    v = np.asarray(vertices)
    f = np.asarray(faces)
    if v.ndim != 2 or v.shape[1] != 3 or v.shape[0] == 0:
        raise InputError(f"expected vertices of shape (V, 3), got {v.shape}", source)
    if f.size == 0:
        raise InputError("mesh has no triangles", source)
    if f.ndim != 2 or f.shape[1] != 3:
        raise InputError(f"expected triangular faces of shape (F, 3), got {f.shape}", source)
    if not np.issubdtype(f.dtype, np.integer):
        if not np.all(np.equal(np.mod(f, 1), 0)):
            raise InputError("face indices are not integers", source)
    f = f.astype(np.int64)
    v = v.astype(np.float64)
    if not np.all(np.isfinite(v)):
        bad = int(np.count_nonzero(~np.isfinite(v).all(axis=1)))
        raise InputError(f"{bad} vertices have NaN or infinite coordinates", source)
    if f.min() < 0 or f.max() >= v.shape[0]:
        raise InputError(f"face indices out of range [0, {v.shape[0]})", source)
    if check_units:
        diag = float(np.linalg.norm(v.max(axis=0) - v.min(axis=0)))
        lo, hi = PLAUSIBLE_DIAGONAL_M
        if not lo <= diag <= hi:
            hint = "millimetres or centimetres?" if diag > hi else "not metres?"
            warnings.warn(f"{source or 'mesh'}: bounding-box diagonal is {diag:.4g}, "
                          f"absurd for a body in metres ({hint})", UnitsWarning, stacklevel=2)
    return v, f


def load_mesh(path: str | os.PathLike[str], check_units: bool = True) -> Mesh:
    """Read a triangle mesh (``.ply``, ``.obj``, ``.off``, ``.glb``) with trimesh.

    Scenes (``.glb``) are flattened with their node transforms; polygons are
    triangulated; colours, normals and textures are dropped. Vertices are *not*
    merged or reordered, so indices refer to the file's vertex order.

    Parameters
    ----------
    path
        Mesh file.
    check_units
        Warn when the size is absurd for a body in metres.

    Returns
    -------
    Mesh
        ``vertices (V, 3) float64``, ``faces (F, 3) int64``, ``name`` = file name.

    Raises
    ------
    InputError
        Missing or unreadable file, unknown suffix, no triangles, NaN/inf coordinates.
    """
    p = Path(path)
    if not p.is_file():
        raise InputError("no such file", p)
    suffix = p.suffix.lower()
    if suffix not in MESH_SUFFIXES:
        raise InputError(f"unsupported mesh format {suffix!r} (expected one of {', '.join(MESH_SUFFIXES)})", p)
    if p.stat().st_size == 0:
        raise InputError("file is empty", p)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            loaded = trimesh.load(p, process=False, force="mesh" if suffix == ".glb" else None,
                                  skip_materials=True)
    except Exception as exc:  # trimesh raises many types on malformed input
        raise InputError(f"unreadable mesh ({exc.__class__.__name__}: {str(exc)[:120]})", p) from None
    if isinstance(loaded, trimesh.Scene):
        geoms = [g for g in loaded.dump() if isinstance(g, trimesh.Trimesh)]
        if not geoms:
            raise InputError("file holds no triangle geometry", p)
        loaded = trimesh.util.concatenate(geoms)
    if isinstance(loaded, trimesh.PointCloud) or not isinstance(loaded, trimesh.Trimesh):
        raise InputError("mesh has no triangles (point cloud or lines only)", p)
    v, f = validate_mesh(np.asarray(loaded.vertices), np.asarray(loaded.faces), p, check_units=check_units)
    return Mesh(v, f, p.name)


def save_mesh(path: str | os.PathLike[str], vertices: np.ndarray, faces: np.ndarray) -> Path:
    """Write a triangle mesh atomically; the format follows the suffix.

    Parameters
    ----------
    path
        Output file (``.ply`` binary, ``.obj``, ``.off`` or ``.glb``).
    vertices
        ``(V, 3)`` positions.
    faces
        ``(F, 3)`` triangle indices.
    """
    p = Path(path)
    if p.suffix.lower() not in MESH_SUFFIXES:
        raise InputError(f"unsupported mesh format {p.suffix!r}", p)
    v, f = validate_mesh(vertices, faces, p, check_units=False)
    tm = trimesh.Trimesh(v, f, process=False)
    with atomic_path(p) as tmp:
        tm.export(tmp, file_type=p.suffix.lower().lstrip("."))
    return p


def list_mesh_files(folder: str | os.PathLike[str]) -> list[Path]:
    """Mesh files of a folder, in natural sort order (``frame2`` before ``frame10``)."""
    d = Path(folder)
    if not d.exists():
        raise InputError("no such folder", d)
    if not d.is_dir():
        raise InputError("not a folder", d)
    files = [q for q in d.iterdir() if q.is_file() and q.suffix.lower() in MESH_SUFFIXES
             and not q.name.startswith(".")]
    if not files:
        raise InputError(f"folder holds no mesh files ({', '.join(MESH_SUFFIXES)})", d)
    return [Path(q) for q in natsorted(files, key=lambda q: q.name)]


def load_sequence(folder: str | os.PathLike[str], fps: float | None = None, check_units: bool = True,
                  progress: bool = False) -> Sequence:
    """Read a folder of per-frame meshes as a :class:`Sequence`, naturally sorted by file name.

    Raises
    ------
    InputError
        Empty or missing folder, or any bad frame (the message names the file).
    """
    files = list_mesh_files(folder)
    it: Iterable[Path] = files
    if progress:
        from tqdm import tqdm

        it = tqdm(files, desc="reading frames", unit="frame")
    frames = [load_mesh(q, check_units=check_units) for q in it]
    return Sequence(frames, [q.name for q in files], fps)


def save_sequence(folder: str | os.PathLike[str], frames: SequenceABC[Mesh] | Sequence,
                  pattern: str = "frame_{:04d}.ply") -> list[Path]:
    """Write every frame as its own mesh file in ``folder`` (created if missing).

    Parameters
    ----------
    folder
        Output folder.
    frames
        The meshes.
    pattern
        File name pattern formatted with the frame index; the suffix picks the format.
    """
    d = Path(folder)
    d.mkdir(parents=True, exist_ok=True)
    return [save_mesh(d / pattern.format(i), m.vertices, m.faces) for i, m in enumerate(frames)]
