from __future__ import annotations

import numpy as np
import pytest
import trimesh

from pano4d.eval import bpvf, hausdorff, kg_error, max_vertex_error, mean_hausdorff


def test_kg_error_definition():
    rng = np.random.default_rng(0)
    b = rng.normal(size=(10, 50, 3))
    assert kg_error(b, b) == 0.0
    # decoding every frame as the temporal mean gives exactly 100
    assert kg_error(b, np.broadcast_to(b.mean(0), b.shape)) == pytest.approx(100.0)
    noise = rng.normal(size=b.shape) * 0.01
    expect = 100 * np.linalg.norm(noise) / np.linalg.norm(b - b.mean(0))
    assert kg_error(b, b + noise) == pytest.approx(expect)
    with pytest.raises(ValueError):
        kg_error(b, b[:5])


def test_hausdorff_and_rate(sphere):
    v2 = sphere.vertices * 1.01
    h = hausdorff(sphere.vertices, sphere.faces, v2, sphere.faces)
    assert 0.004 < h <= 0.0051
    assert mean_hausdorff([(sphere.vertices, sphere.faces)] * 2, [(v2, sphere.faces)] * 2) == pytest.approx(h)
    moved = trimesh.creation.icosphere(2, 0.5)
    assert hausdorff(moved.vertices, moved.faces, moved.vertices + [0, 0, 0.1], moved.faces) == pytest.approx(0.1, abs=2e-3)
    assert bpvf(1000, 100, 10) == 8.0
    assert max_vertex_error(np.zeros((2, 3, 3)), np.ones((2, 3, 3))) == pytest.approx(np.sqrt(3))


# ----------------------------------------------------------------------------- visible failures

def test_crumpling_is_zero_for_rigid_motion_and_sees_folds_and_squashes(sphere):
    from scipy.spatial.transform import Rotation

    from pano4d.eval.visible import CrumpleMeter, crumpling

    v, f = np.asarray(sphere.vertices), np.asarray(sphere.faces)
    meter = CrumpleMeter(v, f)
    R = Rotation.from_euler("xyz", [30, -50, 100], degrees=True).as_matrix()
    moved = v @ R.T + [0.3, -0.1, 2.0]
    c = meter(moved)
    assert c.share == 0.0 and not c.flipped.any()
    np.testing.assert_allclose(c.area_ratio, 1.0, rtol=1e-9)
    # a smooth stretch to twice the size stays within [1/3, 3] of the area: not crumpled
    assert crumpling(v, f, v * 1.6).share == 0.0
    # one vertex dragged along the surface past a neighbour folds the triangles between them
    # over (a dent, by contrast, only tilts them)
    folded = moved.copy()
    k = 5
    ring = np.flatnonzero((f == k).any(1))
    a = f[ring[0]][f[ring[0]] != k][0]
    folded[k] = moved[a] + 1.0 * (moved[a] - moved[k])
    c = meter(folded)
    assert c.flipped[ring].any() and not c.flipped[np.setdiff1d(np.arange(len(f)), ring)].any()
    assert (c.crumpled >= c.flipped).all() and 0 < c.share <= len(ring) / len(f) + 1e-12
    assert c.vertex_flags(f, len(v))[k]
    # a collapsed patch: its triangles' areas fall below a third
    squashed = moved.copy()
    near = np.linalg.norm(v - v[0], axis=1) < 0.12
    squashed[near] = moved[0] + 0.2 * (moved[near] - moved[0])
    c = meter(squashed)
    inner = near[f].all(1)
    assert (c.area_ratio[inner] < 1 / 3).all() and c.crumpled[inner].all()


def test_coverage_measures_the_scan_part_the_tracked_surface_misses(sphere):
    from pano4d.eval.visible import CrumpleMeter, coverage, visible_failures

    v, f = np.asarray(sphere.vertices), np.asarray(sphere.faces)
    scan = trimesh.creation.icosphere(subdivisions=4, radius=0.5)
    sv, sf = np.asarray(scan.vertices), np.asarray(scan.faces)
    c = coverage(v, f, sv, sf)
    assert c.farthest < 0.004  # both are the same sphere, tessellated differently
    # the scan grows a 3 cm bump the tracked sphere does not have
    top = sv[:, 2] > 0.45
    bumped = sv.copy()
    bumped[top] *= 1 + 0.06 * (sv[top, 2:3] - 0.45) / 0.05
    c = coverage(v, f, bumped, sf)
    assert 0.025 < c.farthest < 0.035
    assert c.share_over(0.005) > 0 and c.share_over(0.005) <= top.mean() + 1e-12
    s = c.summary()
    assert s["scan_farthest_mm"] == pytest.approx(1000 * c.farthest)
    assert s["uncovered_10mm"] <= s["uncovered_5mm"]
    # a scan vertex no triangle uses is not part of the scan
    extra = np.concatenate([sv, [[0, 0, 3.0]]])
    assert coverage(v, f, extra, sf).farthest == pytest.approx(coverage(v, f, sv, sf).farthest)
    r = visible_failures(CrumpleMeter(v, f), v, bumped, sf)
    assert r["crumpled"] == 0.0 and r["scan_farthest_mm"] == pytest.approx(s["scan_farthest_mm"])
    # over the scan the reference has a part for (here: all but the bump), the bump is left out
    r = visible_failures(CrumpleMeter(v, f), v, bumped, sf, where=~top)
    assert r["scan_farthest_mm"] == pytest.approx(s["scan_farthest_mm"]) and r["part_farthest_mm"] < 5.0
    assert r["part_uncovered_5mm"] == 0.0
