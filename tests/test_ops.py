from __future__ import annotations

import numpy as np
import trimesh

from pano4d.ops import RayCaster
from pano4d.ops.closest import ClosestPoint, barycentric_to_points


def test_closest_point_matches_trimesh(sphere, posed, body_model):
    rng = np.random.default_rng(0)
    m = trimesh.Trimesh(posed[1], body_model.faces, process=False)
    q = m.vertices[rng.choice(len(m.vertices), 1500)] + rng.normal(0, 3e-3, (1500, 3))
    q = np.concatenate([q, rng.normal(0, 0.4, (200, 3))])
    face, bary, point, dist = ClosestPoint(m.vertices, m.faces).query(q)
    ref_p, ref_d, _ = trimesh.proximity.closest_point(m, q)
    # near-surface queries (what ground truth needs): never farther than trimesh's answer
    # (trimesh's own R-tree search is itself approximate and sometimes misses a closer face)
    near = ref_d < 0.05
    assert np.all(dist[near] <= ref_d[near] + 1e-9)
    assert np.mean(np.isclose(dist[near], ref_d[near], atol=1e-9)) > 0.95
    assert np.all(dist <= ref_d + 1e-3)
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
