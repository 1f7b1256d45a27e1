from __future__ import annotations

import numpy as np
import pytest
import trimesh

from pano4d.ops import RayCaster
from pano4d.ops.closest import ClosestPoint, barycentric_to_points, closest_point_triangles


def test_closest_point_matches_trimesh(sphere, posed, body_model):
    rng = np.random.default_rng(0)
    m = trimesh.Trimesh(posed[1], body_model.faces, process=False)
    q = m.vertices[rng.choice(len(m.vertices), 1500)] + rng.normal(0, 3e-3, (1500, 3))
    q = np.concatenate([q, rng.normal(0, 0.4, (200, 3))])
    face, bary, point, dist = ClosestPoint(m.vertices, m.faces).query(q)
    ref_p, ref_d, _ = trimesh.proximity.closest_point(m, q)
    # never farther than trimesh's answer, near the surface or far from it (trimesh's own
    # R-tree search is itself approximate and sometimes misses a closer face)
    assert np.all(dist <= ref_d + 1e-9)
    assert np.mean(np.isclose(dist, ref_d, atol=1e-9)) > 0.95
    assert np.allclose(barycentric_to_points(m.vertices, m.faces, face, bary), point)
    assert np.all(bary >= -1e-9) and np.allclose(bary.sum(1), 1)


def test_raycast_sphere_depth(sphere):
    rc = RayCaster(sphere.vertices, sphere.faces)
    o = np.array([[0, 0, -2.0], [5, 5, -2.0]])
    d = np.array([[0, 0, 1.0], [0, 0, 1.0]])
    face, t, uv = rc.first_hit(o, d)
    assert face[0] >= 0 and face[1] == -1
    assert abs(t[0] - 1.5) < 2e-3 and np.isinf(t[1])


def test_closest_point_handles_degenerate_triangles():
    v = np.array([[0, 0, 0], [1, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 0.0]])
    f = np.array([[0, 1, 2], [0, 1, 3], [4, 4, 4]])  # a sliver, a real triangle, a point
    q = np.array([[0.5, -0.2, 0.1], [0.2, 0.2, 0.3], [1.0, 0.0, 0.0]])
    face, bary, point, dist = ClosestPoint(v, f).query(q)
    assert np.all(np.isfinite(bary)) and np.all(np.isfinite(dist))
    assert np.isclose(dist[1], 0.3) and np.isclose(dist[2], 0.0)
    with pytest.raises(ValueError, match="without triangles"):
        ClosestPoint(v, np.zeros((0, 3), np.int64))
    with pytest.raises(ValueError, match="outside"):
        ClosestPoint(v, [[0, 1, 5]])


def test_moved_index_answers_as_a_fresh_one():
    """``ClosestPoint.moved`` (the registration's detail step re-queries a deforming mesh pass
    after pass) shares the triangles and answers exactly as an index built anew."""
    m = trimesh.creation.icosphere(subdivisions=3)
    v, f = np.asarray(m.vertices), np.asarray(m.faces)
    rng = np.random.default_rng(0)
    cp = ClosestPoint(v, f)
    w = v * (1 + 0.3 * v[:, :1]) + rng.normal(0, 0.01, v.shape)  # bent and noisy
    q = rng.normal(0, 0.7, (500, 3))
    moved, fresh = cp.moved(w), ClosestPoint(w, f)
    assert moved.faces is cp.faces and moved.vertices is not cp.vertices
    for a, b in zip(moved.query(q), fresh.query(q), strict=True):
        assert np.array_equal(a, b)
    assert np.array_equal(cp.query(q)[0], ClosestPoint(v, f).query(q)[0])  # the original is untouched
    with pytest.raises(ValueError, match="vertices for a mesh of"):
        cp.moved(w[:-1])


def test_closest_point_triangles_against_dense_sampling():
    rng = np.random.default_rng(0)
    n = 400
    p, a, b, c = rng.standard_normal((4, n, 3))
    c[:20] = a[:20]  # collapsed to a segment
    b[20:40] = a[20:40]
    c[20:40] = a[20:40]  # collapsed to a point
    w = closest_point_triangles(p, a, b, c)
    assert w.shape == (n, 3) and np.isfinite(w).all()
    assert np.all(w >= -1e-12) and np.allclose(w.sum(1), 1.0)  # a point of the triangle
    q = w[:, :1] * a + w[:, 1:2] * b + w[:, 2:] * c
    d = np.linalg.norm(q - p, axis=1)
    # dense barycentric samples of every triangle are never closer
    s = np.linspace(0, 1, 41)
    u, v = np.meshgrid(s, s)
    keep = u + v <= 1
    u, v = u[keep], v[keep]
    pts = a[:, None] + u[None, :, None] * (b - a)[:, None] + v[None, :, None] * (c - a)[:, None]
    dense = np.linalg.norm(pts - p[:, None], axis=2).min(1)
    assert np.all(d <= dense + 1e-12)
    assert np.allclose(closest_point_triangles(a, a, b, c)[40:, 0], 1.0)  # a corner is its own closest point


def test_farthest_points_against_definition():
    from pano4d.ops.sampling import farthest_points

    rng = np.random.default_rng(3)
    p = rng.normal(size=(300, 3))
    p[17] = p[5]  # a duplicate point must never be picked twice while others remain
    idx = farthest_points(p, 300, first=7)
    assert idx[0] == 7 and len(np.unique(idx[:299])) == 299
    d2 = ((p[:, None] - p[None]) ** 2).sum(-1)
    for s in range(1, 60):  # each pick: the point farthest from all earlier picks (first on ties)
        assert idx[s] == np.argmax(d2[idx[:s]].min(0))
    assert np.array_equal(farthest_points(p, 10, first=7), idx[:10])  # prefixes
    assert len(farthest_points(p, 1000)) == 300 and len(farthest_points(p[:0], 5)) == 0
    q = rng.normal(size=(50, 2))  # other dimensions (ZoomOut samples spectral coordinates too)
    i2 = farthest_points(q, 5)
    d2q = ((q[:, None] - q[None]) ** 2).sum(-1)
    assert all(i2[s] == np.argmax(d2q[i2[:s]].min(0)) for s in range(1, 5))
    with pytest.raises(ValueError):
        farthest_points(rng.normal(size=(10, 4)), 3)


def test_numpy_blas_single_thread_restores():
    from threadpoolctl import threadpool_info

    from pano4d.ops.device import numpy_blas_single_thread

    def blas_threads():
        return [i["num_threads"] for i in threadpool_info() if i["user_api"] == "blas"]

    before = blas_threads()
    with numpy_blas_single_thread():
        assert all(n == 1 for n in blas_threads())
    assert blas_threads() == before


def _brute_closest(q, v, f):
    """Closest point over every triangle (chunked brute force)."""
    from pano4d.ops.closest import closest_point_triangles

    best = np.full(len(q), np.inf)
    for s in range(0, len(q), 64):
        qq = q[s:s + 64]
        n = len(qq)
        p = np.repeat(qq, len(f), axis=0)
        a, b, c = (np.tile(v[f[:, j]], (n, 1)) for j in range(3))
        w = closest_point_triangles(p, a, b, c)
        pts = w[:, :1] * a + w[:, 1:2] * b + w[:, 2:] * c
        best[s:s + n] = np.linalg.norm(pts - p, axis=1).reshape(n, len(f)).min(1)
    return best


@pytest.mark.parametrize("which", ["small", "stretched", "body"])
def test_exact_closest_point_equals_brute_force(which, posed, body_model):
    """The distance over all triangles, for points near, inside and far from the surface.
    "stretched": a few vertices pulled far out (the long triangles of a merged contact)."""
    rng = np.random.default_rng(1)
    if which in ("small", "stretched"):
        m = trimesh.creation.icosphere(3 if which == "stretched" else 2)
        m.vertices = m.vertices * [1.0, 0.4, 0.2] + rng.normal(0, 0.02, m.vertices.shape)  # thin, uneven
        v, f = np.asarray(m.vertices), np.asarray(m.faces)
        if which == "stretched":
            v = v.copy()
            v[rng.choice(len(v), 4, replace=False)] *= [3.0, 6.0, 9.0]
    else:
        v, f = posed[1], np.asarray(body_model.faces)
    n = 300
    near = v[rng.choice(len(v), n)] + rng.normal(0, 0.004, (n, 3))
    far = rng.normal(0, 0.6, (n, 3)) + v.mean(0)
    q = np.concatenate([near, far])
    ref = _brute_closest(q, v, f)
    cp = ClosestPoint(v, f)
    face, bary, point, d = cp.query(q)
    np.testing.assert_allclose(d, ref, rtol=0, atol=1e-12)
    np.testing.assert_allclose(barycentric_to_points(v, f, face, bary), point, rtol=0, atol=1e-12)


def test_closest_points_far_from_the_mesh_are_exact_and_bounded_in_memory():
    """A frame 10 m from its scan (a teleported frame): exact, and no per-query lists of the
    mesh's triangles."""
    import tracemalloc

    m = trimesh.creation.icosphere(subdivisions=5, radius=0.5)  # 20k triangles
    v, f = np.asarray(m.vertices), np.asarray(m.faces)
    cp = ClosestPoint(v, f)
    rng = np.random.default_rng(3)
    q = rng.normal(size=(8000, 3))
    q = 10.0 * q / np.linalg.norm(q, axis=1, keepdims=True) + [10.0, 0, 0]
    tracemalloc.start()
    face, bary, _, d = cp.query(q)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    assert peak < 300e6, peak  # 8000 lists of 20,480 triangles would be 1.3 GB
    tri = v[f]
    for i in rng.choice(len(q), 24, replace=False):  # brute force over every triangle
        b = closest_point_triangles(np.repeat(q[i][None], len(f), 0), tri[:, 0], tri[:, 1], tri[:, 2])
        best = np.linalg.norm(np.einsum("fc,fca->fa", b, tri) - q[i], axis=1).min()
        assert d[i] == pytest.approx(best, abs=1e-12)


def _needled_sphere(n_needles: int = 12, seed: int = 0):
    """An icosphere with ``n_needles`` vertices moved next to a neighbour (1 % of the edge along
    it, as marching cubes leaves them near a grid corner), and the moved vertices."""
    s = trimesh.creation.icosphere(subdivisions=3, radius=0.5)
    v, f = np.array(s.vertices), np.array(s.faces)
    rng = np.random.default_rng(seed)
    edges = s.edges_unique
    moved: list[int] = []
    for k in rng.permutation(len(edges)):
        a, b = map(int, edges[k])
        if len(moved) == n_needles:
            break
        if {a, b} & set(moved) or any(np.linalg.norm(v[a] - v[m]) < 0.25 for m in moved):
            continue  # needles apart from each other
        v[b] = v[a] + 0.01 * (v[b] - v[a])
        moved.append(b)
    return v, f, np.array(moved)


def test_collapse_short_edges_removes_needles_keeps_the_rest_in_place():
    from pano4d.ops.clean import collapse_short_edges

    v, f, moved = _needled_sphere()
    kept, f2 = collapse_short_edges(v, f)
    assert len(kept) == len(v) - len(moved) and len(f2) == len(f) - 2 * len(moved)
    # each needle lost one of its two ends (whichever folds its triangles least)
    assert np.all(np.diff(kept) > 0) and len(np.setdiff1d(np.arange(len(v)), kept)) == len(moved)
    m = trimesh.Trimesh(v[kept], f2, process=False)
    assert m.is_watertight and m.is_winding_consistent and m.euler_number == 2  # still a sphere
    assert len(np.unique(np.sort(f2, axis=1), axis=0)) == len(f2)
    # every kept vertex is where the input has it, every triangle faces out, none degenerate
    n = m.face_normals
    assert (np.einsum("ij,ij->i", n, m.triangles_center) > 0).all() and m.area_faces.min() > 1e-6
    e = m.edges_unique_length
    assert e.min() > 0.1 * np.median(e)


def test_collapse_short_edges_leaves_good_meshes_and_boundaries_alone():
    from pano4d.ops.clean import collapse_short_edges

    s = trimesh.creation.icosphere(subdivisions=3, radius=0.5)
    kept, f2 = collapse_short_edges(s.vertices, s.faces)
    assert np.array_equal(kept, np.arange(len(s.vertices))) and np.array_equal(f2, s.faces)
    kept, f2 = collapse_short_edges(s.vertices, s.faces, ratio=0.0)
    assert len(kept) == len(s.vertices)
    # an open hemisphere whose needles all touch its rim: the rim stays as it is
    v, f, _ = _needled_sphere(0)
    keep = v[f].mean(1)[:, 2] > 0.0
    f = f[keep]
    edges = trimesh.Trimesh(v, f, process=False).edges_sorted
    uniq, cnt = np.unique(edges, axis=0, return_counts=True)
    a, b = uniq[cnt == 1][0]
    v[b] = v[a] + 0.01 * (v[b] - v[a])
    kept, f2 = collapse_short_edges(v, f)
    assert a in kept and b in kept


def test_nearest_rotations_are_the_procrustes_solution():
    """Horn's quaternion kernel against the SVD's ``V U^T`` with the reflection fixed: random,
    rank-2 (a flat ring) and reflecting covariances; a known rotation is recovered exactly."""
    from scipy.spatial.transform import Rotation

    from pano4d.ops.rigid import nearest_rotations

    rng = np.random.default_rng(3)
    S = rng.normal(size=(3000, 3, 3))
    S[:1000, 2, :] *= 1e-7  # rest edges in a plane
    S[1000:2000, :, 0] *= -1  # det < 0: the best proper rotation is not the polar factor
    U, _, Vt = np.linalg.svd(S)
    d = np.sign(np.linalg.det(np.einsum("kba,kcb->kac", Vt, U)))
    Vt[:, 2] *= d[:, None]
    expected = np.einsum("kba,kcb->kac", Vt, U)
    R = nearest_rotations(S)
    assert np.allclose(R, expected, atol=1e-9)
    assert np.allclose(np.linalg.det(R), 1.0)
    truth = Rotation.random(50, random_state=4).as_matrix()
    e0 = rng.normal(size=(50, 6, 3))
    cov = np.einsum("kea,keb->kab", e0, np.einsum("kab,keb->kea", truth, e0))  # sum e0 (R e0)^T
    assert np.allclose(nearest_rotations(cov), truth, atol=1e-10)
