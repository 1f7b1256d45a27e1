"""Midpoint subdivision (pano4d.ops.subdivide): its canonical edge order and the subdivided mesh
(colour transferred onto it: tests/test_color.py)."""

from __future__ import annotations

import numpy as np
import trimesh

from pano4d.ops.subdivide import mesh_edges, subdivide_faces, subdivide_values


def _mesh():
    m = trimesh.creation.icosphere(2, radius=0.2)
    return np.asarray(m.vertices), np.asarray(m.faces)


def test_edges_are_canonical_whatever_the_face_order():
    v, f = _mesh()
    edges, fe = mesh_edges(f)
    assert len(edges) == 3 * len(f) // 2  # a closed mesh: every edge in two faces
    assert (edges[:, 0] < edges[:, 1]).all()
    key = edges[:, 0] * len(v) + edges[:, 1]
    assert (np.diff(key) > 0).all()  # sorted by (min, max), each once
    for c in range(3):  # face_edges names each face's edges (ab, bc, ca)
        a, b = f[:, c], f[:, (c + 1) % 3]
        np.testing.assert_array_equal(edges[fe[:, c]], np.stack([np.minimum(a, b), np.maximum(a, b)], 1))
    rng = np.random.default_rng(0)
    shuffled = np.roll(f[rng.permutation(len(f))], 1, axis=1)  # other face order, other first corners
    np.testing.assert_array_equal(mesh_edges(shuffled)[0], edges)


def test_subdivided_mesh_is_the_same_closed_surface_with_four_times_the_triangles():
    v, f = _mesh()
    edges, fe = mesh_edges(f)
    sv = subdivide_values(v, edges)
    sf = subdivide_faces(f, len(v), fe)
    assert sv.shape == (len(v) + len(edges), 3) and sf.shape == (4 * len(f), 3)
    np.testing.assert_array_equal(sv[: len(v)], v)
    np.testing.assert_allclose(sv[len(v) + 5], 0.5 * (v[edges[5, 0]] + v[edges[5, 1]]))
    coarse, fine = trimesh.Trimesh(v, f, process=False), trimesh.Trimesh(sv, sf, process=False)
    assert fine.is_watertight and fine.is_winding_consistent
    assert np.isclose(fine.area, coarse.area) and np.isclose(fine.volume, coarse.volume)
    # every fine triangle keeps its coarse face's orientation
    n_coarse = np.tile(coarse.face_normals, (4, 1))
    assert (np.einsum("ij,ij->i", fine.face_normals, n_coarse) > 0.99).all()
    # leading axes: a stack of frames subdivides frame by frame
    stack = np.stack([v, 2 * v])
    np.testing.assert_allclose(subdivide_values(stack, edges)[1], 2 * sv)
