"""Reading and writing triangle meshes and mesh sequences (folders of frames).

Vertices ``(V, 3) float64`` in the file's units (metres for pano4d's own data) and
triangles ``(F, 3) int64``; polygons are triangulated by trimesh. Colour is kept when the
file has it, in one of two forms (:class:`Mesh`):

* per-vertex colour: PLY ``red green blue [alpha]`` (uchar or float), OBJ ``v x y z r g b``,
  glTF ``COLOR_0``;
* a texture: OBJ + MTL + image (``map_Kd``), glTF ``baseColorTexture``. A texture atlas
  splits UVs at its seams, not positions: the file's loader (trimesh) duplicates the seam
  vertices, and :func:`load_mesh` merges them back (same position, same vertex), keeping
  the UVs per triangle corner, so the geometry is the one the scanner made.

Normals and other material properties are dropped.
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


class ColorWarning(UserWarning):
    """The file's colour could not be used (texture image missing or unreadable, UVs out of
    range, colours not finite) and was dropped; the geometry is read as usual."""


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
    colors
        ``(V, 3) float32`` per-vertex colour, sRGB in [0, 1], or ``None``.
    uv
        ``(F, 3, 2) float32`` texture coordinates of each triangle corner (OBJ convention:
        ``v = 0`` is the image's bottom row), or ``None``.
    texture
        ``(H, W, 3) uint8`` sRGB texture image (row 0 at the top), with ``uv``, or ``None``.
    """

    vertices: np.ndarray
    faces: np.ndarray
    name: str = ""
    colors: np.ndarray | None = None
    uv: np.ndarray | None = None
    texture: np.ndarray | None = None

    @property
    def n_vertices(self) -> int:
        return int(self.vertices.shape[0])

    @property
    def n_faces(self) -> int:
        return int(self.faces.shape[0])

    @property
    def color_kind(self) -> str | None:
        """``"vertex"``, ``"texture"`` or ``None`` (grey)."""
        return "texture" if self.texture is not None else "vertex" if self.colors is not None else None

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


def _merge_seams(v: np.ndarray, f: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Merge vertices of identical position (a texture seam's copies), first occurrence first."""
    _, first, inv = np.unique(v, axis=0, return_index=True, return_inverse=True)
    order = np.argsort(first, kind="stable")
    rank = np.empty_like(order)
    rank[order] = np.arange(len(order))
    return v[first[order]], rank[inv.ravel()][f]


def _file_order(p: Path, v: np.ndarray, f: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Positions of a textured mesh with its seam copies merged: an OBJ's in the file's vertex
    order (trimesh's ``maintain_order`` read, whose triangles are the same), a glTF's (split
    at seams in the file itself) in first-occurrence order."""
    if p.suffix.lower() == ".obj":
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                o = trimesh.load(p, process=False, maintain_order=True, skip_materials=True)
            ov, of = np.asarray(o.vertices), np.asarray(o.faces)
            if of.shape == f.shape and np.array_equal(ov[of], v[f]):
                return ov, of
        except Exception:  # fall back on the merge below
            pass
    return _merge_seams(v, f)


def _texture_image(visual) -> np.ndarray | None:
    mat = getattr(visual, "material", None)
    img = getattr(mat, "image", None)
    if img is None:
        img = getattr(mat, "baseColorTexture", None)
    if img is None:
        return None
    try:
        a = np.asarray(img.convert("RGB"), np.uint8)
    except Exception:  # PIL raises many types on a damaged image
        return None
    factor = getattr(mat, "baseColorFactor", None)
    if factor is not None and np.any(np.asarray(factor)[:3] != 255):
        a = np.clip(a * (np.asarray(factor[:3], np.float64) / 255.0), 0, 255).astype(np.uint8)
    return a if a.ndim == 3 and a.shape[0] > 0 and a.shape[1] > 0 else None


def _read_color(loaded: trimesh.Trimesh, p: Path) -> tuple[np.ndarray, np.ndarray, np.ndarray | None,
                                                            np.ndarray | None, np.ndarray | None]:
    """``(vertices, faces, colors, uv, texture)`` of a loaded trimesh; colour problems warn
    (:class:`ColorWarning`) and drop the colour, never the geometry."""
    v, f = np.asarray(loaded.vertices), np.asarray(loaded.faces)
    visual = loaded.visual
    kind = getattr(visual, "kind", None)
    if kind == "vertex":
        c = np.asarray(visual.vertex_colors)[:, :3].astype(np.float32) / 255.0
        return v, f, c, None, None
    if kind != "texture" or getattr(visual, "uv", None) is None:
        return v, f, None, None, None
    uv = np.asarray(visual.uv, np.float64)
    if len(uv) != len(v):
        warnings.warn(f"{p}: {len(uv)} texture coordinates for {len(v)} vertices; colour dropped",
                      ColorWarning, stacklevel=3)
        return v, f, None, None, None
    vm, fm = _file_order(p, v, f)
    img = _texture_image(visual)
    if img is None:
        warnings.warn(f"{p}: texture image missing or unreadable; colour dropped", ColorWarning, stacklevel=3)
        return vm, fm, None, None, None
    corner = uv[f]
    tol = 1e-3
    if not np.all(np.isfinite(corner)) or corner.min() < -tol or corner.max() > 1 + tol:
        lo, hi = float(np.nanmin(corner)), float(np.nanmax(corner))
        warnings.warn(f"{p}: texture coordinates out of [0, 1] (from {lo:.3g} to {hi:.3g}); colour dropped",
                      ColorWarning, stacklevel=3)
        return vm, fm, None, None, None
    return vm, fm, None, np.clip(corner, 0.0, 1.0).astype(np.float32), img


def load_mesh(path: str | os.PathLike[str], check_units: bool = True, color: bool = True) -> Mesh:
    """Read a triangle mesh (``.ply``, ``.obj``, ``.off``, ``.glb``) with trimesh.

    Scenes (``.glb``) are flattened with their node transforms; polygons are
    triangulated; normals are dropped. Vertices are *not* merged or reordered, so indices
    refer to the file's vertex order; the copies trimesh makes at an OBJ's UV seams are
    merged back, and a glTF's (split at seams in the file) merged in first-occurrence order.

    Parameters
    ----------
    path
        Mesh file.
    check_units
        Warn when the size is absurd for a body in metres.
    color
        Keep per-vertex colour or the texture (``False``: geometry only, the same vertices
        and faces). A texture that cannot be used warns (:class:`ColorWarning`) and is dropped.

    Returns
    -------
    Mesh
        ``vertices (V, 3) float64``, ``faces (F, 3) int64``, ``name`` = file name, and the
        colour if any (``colors (V, 3)``, or ``uv (F, 3, 2)`` with ``texture (H, W, 3)``).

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
                                  skip_materials=False)  # glTF seams are only known from the UVs
    except Exception as exc:  # trimesh raises many types on malformed input
        raise InputError(f"unreadable mesh ({exc.__class__.__name__}: {str(exc)[:120]})", p) from None
    if isinstance(loaded, trimesh.Scene):
        geoms = [g for g in loaded.dump() if isinstance(g, trimesh.Trimesh)]
        if not geoms:
            raise InputError("file holds no triangle geometry", p)
        loaded = trimesh.util.concatenate(geoms)
    if isinstance(loaded, trimesh.PointCloud) or not isinstance(loaded, trimesh.Trimesh):
        raise InputError("mesh has no triangles (point cloud or lines only)", p)
    with warnings.catch_warnings():
        if not color:
            warnings.simplefilter("ignore", ColorWarning)
        v, f, colors, uv, texture = _read_color(loaded, p)  # the geometry is the same either way
    if not color:
        colors = uv = texture = None
    v, f = validate_mesh(v, f, p, check_units=check_units)
    if colors is not None and not np.all(np.isfinite(colors)):
        warnings.warn(f"{p}: vertex colours are not finite; colour dropped", ColorWarning, stacklevel=2)
        colors = None
    return Mesh(v, f, p.name, colors, uv, texture)


def save_mesh(path: str | os.PathLike[str], vertices: np.ndarray, faces: np.ndarray,
              colors: np.ndarray | None = None) -> Path:
    """Write a triangle mesh atomically; the format follows the suffix.

    Parameters
    ----------
    path
        Output file (``.ply`` binary, ``.obj``, ``.off`` or ``.glb``).
    vertices
        ``(V, 3)`` positions.
    faces
        ``(F, 3)`` triangle indices.
    colors
        ``(V, 3)`` per-vertex colour, sRGB in [0, 1] (float) or ``uint8``: PLY ``red green
        blue alpha`` uchar, OBJ ``v x y z r g b``, glTF ``COLOR_0``.
    """
    p = Path(path)
    if p.suffix.lower() not in MESH_SUFFIXES:
        raise InputError(f"unsupported mesh format {p.suffix!r}", p)
    v, f = validate_mesh(vertices, faces, p, check_units=False)
    tm = trimesh.Trimesh(v, f, process=False)
    if colors is not None:
        c = np.asarray(colors)
        if c.shape != (len(v), 3):
            raise InputError(f"expected colours of shape ({len(v)}, 3), got {c.shape}", p)
        if c.dtype != np.uint8:
            c = np.clip(np.rint(np.asarray(c, np.float64) * 255.0), 0, 255).astype(np.uint8)
        tm.visual = trimesh.visual.ColorVisuals(tm, vertex_colors=np.concatenate([c, np.full((len(c), 1), 255, np.uint8)], 1))
    with atomic_path(p) as tmp:
        tm.export(tmp, file_type=p.suffix.lower().lstrip("."))
    return p


def save_textured_obj(path: str | os.PathLike[str], vertices: np.ndarray, faces: np.ndarray, uv: np.ndarray,
                      texture: np.ndarray, image_format: str = "png") -> Path:
    """Write a textured mesh as OBJ + MTL + image, as photogrammetry pipelines deliver it.

    Positions are shared across UV seams (``f v/vt``): each triangle corner has its own
    texture coordinate, each position is written once. The three files are written
    atomically; the MTL and the image share the OBJ's stem (``frame.obj``, ``frame.mtl``,
    ``frame.png``).

    Parameters
    ----------
    path
        ``.obj`` file.
    vertices
        ``(V, 3)`` positions, metres.
    faces
        ``(F, 3)`` triangles.
    uv
        ``(F, 3, 2)`` per-corner texture coordinates in [0, 1] (``v = 0`` at the image's bottom).
    texture
        ``(H, W, 3) uint8`` image.
    image_format
        ``"png"`` or ``"jpg"``.
    """
    from PIL import Image

    p = Path(path)
    if p.suffix.lower() != ".obj":
        raise InputError("a textured mesh is written as .obj", p)
    v, f = validate_mesh(vertices, faces, p, check_units=False)
    corner = np.asarray(uv, np.float32)
    if corner.shape != (len(f), 3, 2):
        raise InputError(f"expected texture coordinates of shape ({len(f)}, 3, 2), got {corner.shape}", p)
    vt, vti = np.unique(corner.reshape(-1, 2), axis=0, return_inverse=True)
    vti = vti.reshape(-1, 3) + 1
    ext = "jpg" if image_format.lower() in ("jpg", "jpeg") else "png"
    img_name, mtl_name = f"{p.stem}.{ext}", f"{p.stem}.mtl"
    with atomic_path(p.with_name(img_name)) as tmp:
        Image.fromarray(np.asarray(texture, np.uint8)).save(tmp, format="JPEG" if ext == "jpg" else "PNG",
                                                            **({"quality": 92} if ext == "jpg" else {}))
    with atomic_path(p.with_name(mtl_name)) as tmp:
        Path(tmp).write_text(f"newmtl material0\nKa 1 1 1\nKd 1 1 1\nmap_Kd {img_name}\n")
    fi = f + 1
    lines = [f"mtllib {mtl_name}\n", "".join(f"v {a:.6f} {b:.6f} {c:.6f}\n" for a, b, c in v),
             "".join(f"vt {a:.6f} {b:.6f}\n" for a, b in vt), "usemtl material0\n",
             "".join(f"f {a}/{x} {b}/{y} {c}/{z}\n" for (a, b, c), (x, y, z) in zip(fi, vti, strict=True))]
    with atomic_path(p) as tmp:
        Path(tmp).write_text("".join(lines))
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
