"""``Surface``: one triangle mesh and everything derived from it, computed on first use and kept.

Tracking matches one reference against hundreds of frames and re-reads every frame
several times (closest points, geodesics, neighbours); a :class:`Surface` validates its
arrays once and caches each derived structure the first time it is asked for, like
trimesh's cached properties (``Trimesh.kdtree``) and potpourri3d's precomputing solvers.

Everything here is plain geometry, except :meth:`Surface.described`, which keeps the
rendered views and per-pixel descriptors of each descriptor model it was given.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cached_property
from typing import TYPE_CHECKING

import numpy as np
import scipy.sparse as sp
from scipy.spatial import cKDTree

from pano4d.io.mesh import validate_mesh

if TYPE_CHECKING:  # pragma: no cover
    from pano4d.ops.closest import ClosestPoint
    from pano4d.ops.spectral import SpectralBasis


@dataclass(frozen=True)
class Topology:
    """Topological summary of a mesh.

    Attributes
    ----------
    genus
        Genus of the largest connected component (by vertex count), from its Euler
        characteristic ``chi = V - E + F = 2 - 2 g - b`` with ``b`` its boundary loops.
    boundaries
        Boundary loops of the whole mesh (holes).
    components
        Connected components (of faces, through shared vertices).
    vertices
        Vertices referenced by a face.
    """

    genus: int
    boundaries: int
    components: int
    vertices: int

    def to_json(self) -> dict:
        return {"genus": self.genus, "boundaries": self.boundaries, "components": self.components,
                "vertices": self.vertices}


def mesh_topology(faces: np.ndarray, n_vertices: int | None = None) -> Topology:
    """Genus, boundary loops and components of a triangle mesh.

    Parameters
    ----------
    faces
        ``(F, 3)`` triangles.
    n_vertices
        Vertex count (default: ``faces.max() + 1``); unreferenced vertices are ignored.

    Returns
    -------
    :class:`Topology`. Non-manifold edges (shared by more than two faces) count as
    interior; a boundary loop is a connected set of boundary edges.
    """
    from scipy.sparse.csgraph import connected_components

    f = np.asarray(faces, np.int64)
    V = int(n_vertices if n_vertices is not None else f.max() + 1)
    e = np.sort(np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]]), axis=1)
    key = e[:, 0] * V + e[:, 1]
    ukey, count = np.unique(key, return_counts=True)
    eu = np.stack([ukey // V, ukey % V], 1)
    used = np.zeros(V, bool)
    used[f.ravel()] = True
    g = sp.coo_matrix((np.ones(len(eu)), (eu[:, 0], eu[:, 1])), shape=(V, V))
    _, label = connected_components(g, directed=False)
    comp_ids, comp_size = np.unique(label[used], return_counts=True)
    n_components = len(comp_ids)
    big = comp_ids[np.argmax(comp_size)]
    # boundary edges and their loops
    bnd = eu[count == 1]
    if len(bnd):
        gb = sp.coo_matrix((np.ones(len(bnd)), (bnd[:, 0], bnd[:, 1])), shape=(V, V))
        _, bl = connected_components(gb, directed=False)
        on_b = np.zeros(V, bool)
        on_b[bnd.ravel()] = True
        loop_of_edge = bl[bnd[:, 0]]
        boundaries = len(np.unique(bl[on_b]))
    else:
        loop_of_edge = np.zeros(0, np.int64)
        boundaries = 0
    # Euler characteristic of the largest component
    in_big_v = used & (label == big)
    in_big_f = label[f[:, 0]] == big
    in_big_e = label[eu[:, 0]] == big
    chi = int(in_big_v.sum()) - int(in_big_e.sum()) + int(in_big_f.sum())
    b_big = len(np.unique(loop_of_edge[label[bnd[:, 0]] == big])) if len(bnd) else 0
    genus = max(0, (2 - chi - b_big) // 2)
    return Topology(int(genus), int(boundaries), int(n_components), int(used.sum()))


class Surface:
    """A triangle mesh with cached derived structures.

    Parameters
    ----------
    vertices
        ``(V, 3)`` positions, metres (any unit for the scale-free parts).
    faces
        ``(F, 3)`` triangle indices.
    name
        A label (file name) used in error messages.
    validate
        Check the arrays (:func:`~pano4d.io.mesh.validate_mesh`); pass ``False`` only for
        arrays already validated.
    color_kind
        What colour the file had (``"vertex"``, ``"texture"`` or ``None``): the geometry
        stages ignore it; the colour stage reads the colour itself from the file.

    Attributes computed on first use: :attr:`kdtree`, :attr:`edge_graph`, :attr:`closest`,
    :attr:`heat_solver`, :attr:`face_areas`, :attr:`face_normals`, :attr:`vertex_normals`,
    :attr:`topology`; :meth:`basis` per ``(k, resolution)``; :meth:`described` per model.
    """

    def __init__(self, vertices: np.ndarray, faces: np.ndarray, name: str = "",
                 validate: bool = True, color_kind: str | None = None) -> None:
        if validate:
            v, f = validate_mesh(vertices, faces, name or None, check_units=False)
        else:
            v, f = np.asarray(vertices, np.float64), np.asarray(faces, np.int64)
        v.setflags(write=False)
        f.setflags(write=False)
        self.vertices: np.ndarray = v
        self.faces: np.ndarray = f
        self.name = name
        self.color_kind = color_kind
        self._bases: dict = {}
        self._described: dict = {}

    #: caches that hold solver objects (not picklable) or are cheap to rebuild: dropped when a
    #: surface is pickled (e.g. broadcast to Dask workers) and rebuilt there on first use
    _UNPICKLED = ("heat_solver", "closest", "kdtree")

    def __getstate__(self) -> dict:
        return {k: v for k, v in self.__dict__.items() if k not in self._UNPICKLED}

    def __setstate__(self, state: dict) -> None:
        self.__dict__.update(state)
        for a in ("vertices", "faces"):
            getattr(self, a).setflags(write=False)

    def __repr__(self) -> str:
        return f"Surface({self.name or 'mesh'}: {self.n_vertices} vertices, {self.n_faces} faces)"

    @classmethod
    def load(cls, path: str | os.PathLike[str], check_units: bool = True) -> Surface:
        """Read a mesh file (:func:`~pano4d.io.mesh.load_mesh`) into a :class:`Surface`."""
        from pano4d.io.mesh import load_mesh

        m = load_mesh(path, check_units=check_units)
        return cls(m.vertices, m.faces, m.name, validate=False, color_kind=m.color_kind)

    @property
    def n_vertices(self) -> int:
        return int(self.vertices.shape[0])

    @property
    def n_faces(self) -> int:
        return int(self.faces.shape[0])

    @cached_property
    def kdtree(self) -> cKDTree:
        """KD-tree of the vertices."""
        return cKDTree(self.vertices)

    @cached_property
    def edge_graph(self) -> sp.csr_matrix:
        """Symmetric ``(V, V)`` CSR graph of the edges weighted by length."""
        from pano4d.ops.graph import edge_graph

        return edge_graph(self.vertices, self.faces)

    @cached_property
    def closest(self) -> ClosestPoint:
        """Closest-point index (:class:`~pano4d.ops.closest.ClosestPoint`)."""
        from pano4d.ops.closest import ClosestPoint

        return ClosestPoint(self.vertices, self.faces)

    @cached_property
    def used(self) -> np.ndarray:
        """``(V,) bool`` vertices referenced by a face."""
        u = np.zeros(self.n_vertices, bool)
        u[self.faces.ravel()] = True
        return u

    @cached_property
    def _compact(self) -> tuple[np.ndarray, np.ndarray]:
        """``(keep (U,), remap (V,))``: the referenced vertices and each vertex's index among
        them (-1 for unreferenced ones)."""
        keep = np.flatnonzero(self.used)
        remap = np.full(self.n_vertices, -1, np.int64)
        remap[keep] = np.arange(len(keep))
        return keep, remap

    @cached_property
    def heat_solver(self):
        """``potpourri3d.MeshHeatMethodDistanceSolver`` of the mesh's referenced vertices
        (factorised once; geometry-central refuses unreferenced vertices), or ``None`` where
        it refuses the mesh (then :meth:`geodesics` measures along the edges)."""
        import potpourri3d as pp3d

        keep, remap = self._compact
        try:
            return pp3d.MeshHeatMethodDistanceSolver(self.vertices[keep], remap[self.faces])
        except RuntimeError:  # e.g. degenerate input geometry-central cannot build
            return None

    @cached_property
    def _face_cross(self) -> np.ndarray:
        """``(F, 3)`` ``(b - a) x (c - a)`` per triangle: twice its area along its normal."""
        tri = self.vertices[self.faces]
        return np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])

    @cached_property
    def face_areas(self) -> np.ndarray:
        """``(F,)`` triangle areas."""
        return 0.5 * np.linalg.norm(self._face_cross, axis=1)

    @cached_property
    def face_normals(self) -> np.ndarray:
        """``(F, 3)`` unit normals (zero for collapsed triangles)."""
        n = self._face_cross
        return n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-300)

    @cached_property
    def vertex_normals(self) -> np.ndarray:
        """``(V, 3)`` area-weighted unit vertex normals."""
        out = np.zeros_like(self.vertices)
        for j in range(3):
            np.add.at(out, self.faces[:, j], self._face_cross)
        return out / np.maximum(np.linalg.norm(out, axis=1, keepdims=True), 1e-300)

    @cached_property
    def topology(self) -> Topology:
        """Genus, boundaries and components (:func:`mesh_topology`)."""
        return mesh_topology(self.faces, self.n_vertices)

    @cached_property
    def shape_distribution(self) -> np.ndarray:
        """``(D2_BINS,)`` the D2 shape distribution (:func:`pano4d.ops.shape.d2_distribution`):
        a correspondence-free signature of the pose, for choosing the reference."""
        from pano4d.ops.shape import d2_distribution

        return d2_distribution(self.vertices, self.faces)

    @cached_property
    def diagonal(self) -> float:
        """Bounding-box diagonal."""
        return float(np.linalg.norm(self.vertices.max(0) - self.vertices.min(0)))

    def basis(self, k: int, resolution: int | None = None) -> SpectralBasis:
        """The first ``k`` Laplace–Beltrami eigenpairs (:func:`~pano4d.match.zoomout.laplacian_basis`),
        computed once per ``resolution``; a request for fewer functions reuses a larger basis."""
        from pano4d.ops.spectral import SpectralBasis, laplacian_basis

        k = min(int(k), self.n_vertices - 2)  # what the eigensolver can give
        have = self._bases.get(resolution)
        if have is None or have.vectors.shape[1] < k:
            have = laplacian_basis(self.vertices, self.faces, k, resolution=resolution)
            self._bases[resolution] = have
        if have.vectors.shape[1] == k:
            return have
        return SpectralBasis(have.vectors[:, :k], have.values[:k], have.sample)

    def geodesics(self, sources: np.ndarray) -> np.ndarray:
        """``(V, S)`` geodesic distances from each of ``sources (S,)`` vertex indices, metres.

        The heat method (:attr:`heat_solver`); edge-path lengths (Dijkstra) where the
        solver refuses the mesh. ``inf`` for unreferenced vertices and for vertices in other
        components than the source.
        """
        src = np.asarray(sources, np.int64)
        solver = self.heat_solver
        if solver is None:
            from scipy.sparse.csgraph import dijkstra

            return dijkstra(self.edge_graph, directed=False, indices=src).T
        keep, remap = self._compact
        _, lab = self.components
        out = np.full((self.n_vertices, len(src)), np.inf)
        for j, s in enumerate(src):
            if remap[s] < 0:
                continue
            out[keep, j] = solver.compute_distance(int(remap[s]))
            out[lab != lab[s], j] = np.inf  # other components: the heat method gives junk there
        return out

    @cached_property
    def components(self) -> tuple[int, np.ndarray]:
        """``(count, (V,) label)`` connected components along the edges (unreferenced vertices
        are components of their own)."""
        from scipy.sparse.csgraph import connected_components

        n, lab = connected_components(self.edge_graph, directed=False)
        return int(n), lab

    @property
    def stack(self):
        """The rendered views of the one model that described this surface (see :meth:`described`)."""
        return self._only_described()[0]

    @property
    def features(self) -> np.ndarray:
        """``(P, H, W, d)`` descriptors of the one model that described this surface."""
        return self._only_described()[1]

    def _only_described(self) -> tuple:
        if len(self._described) != 1:
            raise AttributeError(f"{self!r} was described by {len(self._described)} models; "
                                 "use described(key)")
        return next(iter(self._described.values()))

    def described(self, key: object) -> tuple | None:
        """``(stack, features)`` kept for a descriptor model ``key``, or ``None``."""
        return self._described.get(key)

    def keep_described(self, key: object, stack, features: np.ndarray) -> None:
        """Keep the rendered views and ``(P, H, W, d)`` descriptors for the model ``key``."""
        self._described[key] = (stack, features)

    def drop_described(self) -> None:
        """Forget the kept views and descriptors (the largest cached item)."""
        self._described.clear()

    #: small summaries :meth:`drop_caches` keeps
    _SMALL = ("topology", "diagonal", "used", "components", "_compact")

    def drop_caches(self) -> None:
        """Forget every derived structure but the small summaries (:attr:`topology`,
        :attr:`diagonal`, :attr:`used`, :attr:`components`): a long sequence keeps its frames'
        arrays, not their indices, solvers, bases and descriptors (rebuilt on next use)."""
        for name, value in list(vars(type(self)).items()):
            if isinstance(value, cached_property) and name not in self._SMALL:
                self.__dict__.pop(name, None)
        self._bases.clear()
        self._described.clear()


class SurfaceFiles(Sequence):
    """A sequence of mesh files read as :class:`Surface` objects when an item is asked for.

    A long take does not stay in memory: the last ``keep`` frames asked for are kept (with
    their caches, so a stage that goes frame by frame and looks back one frame reads each
    file once), the frames :meth:`pin`-ned stay, and every other frame is read again when
    it is next asked for (a binary ``.ply`` of 20k vertices reads in about 4 ms), with its
    small summaries (:attr:`Surface.topology`, :attr:`Surface.diagonal`,
    :attr:`Surface.shape_distribution`, the colour kind)
    remembered.

    Parameters
    ----------
    paths
        ``N`` mesh files, in frame order (:func:`~pano4d.io.mesh.load_mesh`'s formats).
    keep
        How many frames read last stay in memory.

    Notes
    -----
    Indexing gives the same :class:`Surface` object while it is kept, a fresh one (the same
    arrays) after. A slice or :meth:`copy` shares the kept frames and the summaries with
    this one (the ``keep`` frames are kept once, for all of them) and starts with this
    one's pins; its own pins are its own. Assigning ``files[n] = surface`` pins ``surface``
    in place of the file (a frame simplified before tracking).
    """

    _SUMMARY = ("topology", "diagonal", "shape_distribution")

    def __init__(self, paths: Sequence[str | os.PathLike[str]], keep: int = 3) -> None:
        from collections import OrderedDict
        from pathlib import Path

        self.paths = [Path(p) for p in paths]
        self.keep = max(1, int(keep))
        self._recent: OrderedDict = OrderedDict()  # path -> Surface, shared by slices and copies
        self._summary: dict = {}  # path -> {name: value}, shared too
        self._pinned: dict[int, Surface] = {}

    def _view(self, idx: Sequence[int]) -> SurfaceFiles:
        out = SurfaceFiles([self.paths[i] for i in idx], self.keep)
        out._recent, out._summary = self._recent, self._summary
        out._pinned = {k: self._pinned[i] for k, i in enumerate(idx) if i in self._pinned}
        return out

    @property
    def names(self) -> list[str]:
        """The files' names."""
        return [p.name for p in self.paths]

    def __len__(self) -> int:
        return len(self.paths)

    def __repr__(self) -> str:
        return f"SurfaceFiles({len(self)} files, {len(self._pinned)} pinned)"

    def __getitem__(self, n):  # type: ignore[override]
        if isinstance(n, slice):
            return self._view(range(len(self))[n])
        n = int(n)
        if n < 0:
            n += len(self)
        if not 0 <= n < len(self):
            raise IndexError(f"frame {n} out of range (0..{len(self) - 1})")
        if n in self._pinned:
            return self._pinned[n]
        path = self.paths[n]
        got = self._recent.get(path)
        if got is not None:
            self._recent.move_to_end(path)
            return got
        import warnings

        from pano4d.io.mesh import load_mesh

        known = self._summary.setdefault(path, {})
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # units are checked for the whole sequence, not per file
            # the colour is read once, for its kind (a texture is not decoded at every read)
            m = load_mesh(path, check_units=False, color="color_kind" not in known)
        got = Surface(m.vertices, m.faces, m.name, validate=False, color_kind=known.get("color_kind", m.color_kind))
        known["color_kind"] = got.color_kind
        got.__dict__.update({k: v for k, v in known.items() if k in self._SUMMARY})
        self._recent[path] = got
        while len(self._recent) > self.keep:
            old_path, old = self._recent.popitem(last=False)
            self._summary.setdefault(old_path, {}).update(
                {k: old.__dict__[k] for k in self._SUMMARY if k in old.__dict__})
        return got

    def __setitem__(self, n: int, surface: Surface) -> None:
        self._pinned[int(n)] = surface

    def pin(self, n: int) -> Surface:
        """Keep frame ``n`` in memory in this sequence from now on (e.g. the reference); returns it."""
        s = self[n]
        self._pinned[n] = s
        return s

    def read_all(self, progress: bool = False) -> SurfaceFiles:
        """Read every file once now (a bad file's one-line :class:`~pano4d.errors.InputError`
        comes before any work), remembering each frame's summaries; returns ``self``."""
        from tqdm import tqdm

        # the bar is closed before an error propagates, so the one-line error stands on its own line
        with tqdm(total=len(self), desc="reading scans", unit="scan", disable=not progress) as bar:
            for n in range(len(self)):
                s = self[n]
                s.diagonal, s.topology  # noqa: B018 (computed once, remembered)
                bar.update()
        return self

    def copy(self) -> SurfaceFiles:
        """The same files and pins, sharing the kept frames and summaries."""
        return self[:]
