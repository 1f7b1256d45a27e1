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
