"""Midpoint subdivision (pano4d.ops.subdivide): its canonical edge order, the subdivided mesh, and
colour transferred onto it (pano4d.track.color.transfer_colors with ``subdivide``)."""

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


def test_colour_transferred_onto_the_subdivided_mesh():
    """transfer_colors(subdivide=True): every vertex and edge midpoint of the mesh at ``at``
    takes the frame's colour at its closest scan point; a midpoint is unseen where one of its
    ends is (its colour then comes from the neighbouring frames)."""
    import pytest

    from pano4d.io.mesh import Mesh
    from pano4d.ops.closest import ClosestPoint
    from pano4d.track.color import transfer_colors
    from pano4d.track.tracker import Tracked

    def field(p):
        return np.clip(0.5 + 0.4 * np.stack([np.sin(9 * p[:, 0]), np.cos(7 * p[:, 1]), np.sin(8 * p[:, 2])], 1), 0, 1)

    ref = trimesh.creation.icosphere(3, radius=0.3)
    rv, rf = np.asarray(ref.vertices), np.asarray(ref.faces)
    offsets = [np.array([0.04 * n, 0.0, 0.0]) for n in range(4)]
    meshes, ff, fb = [], [], []
    for n, o in enumerate(offsets):
        fr = trimesh.creation.icosphere(4, radius=0.3)
        fr.apply_transform(trimesh.transformations.rotation_matrix(0.4 * n, [0, 0, 1]))
        v = np.asarray(fr.vertices) + o
        meshes.append(Mesh(v, np.asarray(fr.faces), f"f{n}", colors=field(v - o).astype(np.float32)))
        face, bary, _, _ = ClosestPoint(v, np.asarray(fr.faces)).query(rv + o)
        ff.append(face)
        fb.append(bary)
    verts = np.stack([rv + o for o in offsets]).astype(np.float32)
    tr = Tracked(rf, verts, 0, np.stack(ff), np.stack(fb).astype(np.float32), np.ones((4, len(rv)), np.float32),
                 np.zeros((4, len(rv)), bool), [f"f{n}" for n in range(4)])
    patch = rv[:, 0] > 0.2
    tr.confidence[2, patch] = 0.1
    edges, fe = mesh_edges(rf)
    got = transfer_colors(tr, meshes, at=verts, subdivide=True)
    assert got.colors.shape == (4, len(rv) + len(edges), 3) and got.seen.shape == got.colors.shape[:2]
    for n in (0, 1, 3):
        truth = field(subdivide_values(rv, edges))
        assert np.abs(got.colors[n] - truth).max() < 0.03, n
    mid_patch = patch[edges[:, 0]] | patch[edges[:, 1]]
    assert not got.seen[2, len(rv):][mid_patch].any() and got.seen[2, len(rv):][~mid_patch].all()
    np.testing.assert_allclose(got.colors[2, len(rv):][mid_patch],
                               0.5 * (got.colors[1, len(rv):][mid_patch] + got.colors[3, len(rv):][mid_patch]), atol=1e-6)
    with pytest.raises(ValueError, match="at="):
        transfer_colors(tr, meshes, subdivide=True)
