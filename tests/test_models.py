"""The shipped descriptor models: they load, and they match two bodies sensibly."""

from __future__ import annotations

import numpy as np
import pytest

from pano4d.net.model import SHIPPED, load_descriptor


@pytest.mark.parametrize("views", SHIPPED)
def test_shipped_models_load(views):
    m = load_descriptor(views, device="cpu")
    assert m.views == views.split("_")[0] and m.dim == 16 and m.size % 16 == 0
    net = m.meta["net"]
    assert m.segmentations.shape == (net["n_segmentations"] + net.get("n_coarse", 0), 13348)
    assert m.meta["train"]["net"]["n_labels"] == 500 and m.meta["steps"] == m.meta["train"]["steps"]


@pytest.mark.slow
def test_shipped_model_matches_two_subjects(posed, body_model):
    """Subject 0 (a-pose) -> subject 1 (a-pose): the truth is the identity on the shared template."""
    from pano4d.match import Matcher

    src, tgt, f = posed[0], posed[2], body_model.faces
    m = Matcher("pdm", device="cpu")
    c = m.match((src, f), (tgt, f), zoomout=False)  # voting alone
    err = np.linalg.norm(tgt[c.target_vertex] - tgt, axis=1)
    assert np.median(err) < MEDIAN_CM / 100
    # Left/right: vertices on the body's left (+X) land on the target's left.
    left = src[:, 0] > 0.12
    right = src[:, 0] < -0.12
    assert np.mean(tgt[c.target_vertex[left], 0] > 0) > 0.85
    assert np.mean(tgt[c.target_vertex[right], 0] < 0) > 0.85
    r = m.match((src, f), (tgt, f), refine=True)
    err_r = np.linalg.norm(tgt[r.target_vertex] - tgt, axis=1)
    assert np.median(err_r) < MEDIAN_REFINED_CM / 100
    assert np.mean(tgt[r.target_vertex[left], 0] > 0) > 0.95 and np.mean(tgt[r.target_vertex[right], 0] < 0) > 0.95
    z = m.match((src, f), (tgt, f), zoomout=True)
    err_z = np.linalg.norm(tgt[z.target_vertex] - tgt, axis=1)
    assert np.median(err_z) < MEDIAN_ZOOMOUT_CM / 100
    assert np.mean(tgt[z.target_vertex[left], 0] > 0) > 0.95 and np.mean(tgt[z.target_vertex[right], 0] < 0) > 0.95


# Regression guards for the shipped model (measured when v2 shipped: voting median
# 2.68 cm, left/right 94.9 % / 99.8 % on the right side; refined median 2.04 cm,
# 100 % / 100 %; ZoomOut median 0.87 cm, 100 % / 100 %; v1 read 2.85, 2.15 and 0.87 cm).
MEDIAN_CM = 4.0
MEDIAN_REFINED_CM = 3.0
MEDIAN_ZOOMOUT_CM = 1.5
