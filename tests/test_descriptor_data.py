"""Issue 17's data and training additions: capture scans, mixed training sets, jitter,
joined caches, coarse classifiers and the limb-swap measure."""

from __future__ import annotations

import json

import numpy as np
import pytest
import torch
import trimesh

from pano4d.errors import InputError
from pano4d.eval.metrics import OPPOSITE_LIMB, limb_swaps
from pano4d.net.data import Cache, jitter_pose
from pano4d.net.hourglass import DescriptorNet, NetConfig
from pano4d.net.train import TrainConfig, split_samples, train
from pano4d.ops.closest import ClosestPoint
from pano4d.synth import ScanOptions, make_training_set, simulate_scan

pytestmark = pytest.mark.slow


def test_capture_scan_is_a_closed_poisson_surface_near_the_body(body_model, posed):
    pytest.importorskip("pymeshlab")
    a = simulate_scan(posed[0], body_model.faces, ScanOptions(method="capture", noise_mm=1.0), rng=3,
                      n_vertices=12_000)
    b = simulate_scan(posed[0], body_model.faces, ScanOptions(method="capture", noise_mm=1.0), rng=3,
                      n_vertices=12_000)
    assert np.array_equal(a.vertices, b.vertices)  # deterministic given the seed
    assert abs(len(a.vertices) - 12_000) < 0.15 * 12_000
    assert a.info["method"] == "capture" and a.info["points"] > 50_000
    # scan -> body: the reconstruction hugs the body where the cameras saw it
    d = ClosestPoint(posed[0], body_model.faces).query(a.vertices)[3]
    assert np.median(d) < 0.004 and np.percentile(d, 90) < 0.015
    # body -> scan: unseen regions are bridged, not missing (Poisson closes the surface)
    d_b = ClosestPoint(a.vertices, a.faces).query(posed[0])[3]
    assert np.median(d_b) < 0.004 and np.percentile(d_b, 95) < 0.03
    tm = trimesh.Trimesh(a.vertices, a.faces, process=False)
    assert tm.area > 0.8 * trimesh.Trimesh(posed[0], body_model.faces, process=False).area


def test_capture_without_pymeshlab_says_so(body_model, posed, monkeypatch):
    import builtins

    from pano4d.errors import InputError

    real = builtins.__import__

    def fake(name, *a, **k):
        if name == "pymeshlab":
            raise ImportError("no")
        return real(name, *a, **k)

    monkeypatch.setattr(builtins, "__import__", fake)
    with pytest.raises(InputError, match="capture"):
        simulate_scan(posed[0], body_model.faces, ScanOptions(method="capture"), rng=0, n_vertices=5000)


def test_mixed_training_set_draws_methods_and_varies(tmp_path):
    opts = [ScanOptions(method="fast", vertices=(4000, 6000), noise_mm=2.0, holes=2),
            ScanOptions(method="mc", vertices=(4000, 6000), noise_mm=2.0, holes=2)]
    paths = make_training_set(tmp_path / "t", subjects=3, poses_per_subject=2, options=opts, seed=4,
                              progress=False, vary=True)
    info = [json.loads(str(np.load(p)["scan"])) for p in paths]
    assert {i["method"] for i in info} == {"fast", "mc"}
    assert len({round(i["noise_mm"], 6) for i in info}) == len(info)  # drawn per sample
    assert all(0 <= i["noise_mm"] <= 2.0 and 0 <= i["holes"] <= 2 for i in info)
    meta = json.loads((tmp_path / "t" / "meta.json").read_text())
    assert meta["vary"] and len(meta["scan_options"]) == 2


def test_jitter_tilts_and_moves_the_centre():
    rng = np.random.default_rng(0)
    v = rng.normal(size=(500, 3))
    same, c = jitter_pose(v, rng, 0.0, 0.0)
    assert c is None and np.array_equal(same, v)
    w, c = jitter_pose(v, np.random.default_rng(1), 2.0, 3.0)
    centre = 0.5 * (v.min(0) + v.max(0))
    # a rigid rotation about the centre: distances to it are kept, positions are not
    np.testing.assert_allclose(np.linalg.norm(w - centre, axis=1), np.linalg.norm(v - centre, axis=1), atol=1e-12)
    assert np.abs(w - v).max() > 1e-3
    assert 0 < np.linalg.norm(c - centre) < 0.2


def test_joined_caches_keep_subjects_apart_and_validate_from_each():
    def cache(n_subjects, per, value):
        s = n_subjects * per
        return Cache(np.full((s, 6, 2, 16, 16), value, np.float16), np.zeros((s, 6, 16, 16), np.int16),
                     np.repeat(np.arange(n_subjects), per).astype(np.int32), "pdm", 16)

    a, b = cache(10, 2, 0.0), cache(10, 3, 1.0)
    j = Cache.concat([a, b])
    assert len(j.subject) == 50 and len(np.unique(j.subject)) == 20
    assert j.inputs[20:].min() == 1.0 and list(np.unique(j.group)) == [0, 1]
    tr, va = split_samples(j.subject, 0.1, j.group)
    assert set(j.group[va]) == {0, 1}  # validation subjects from both sets
    assert not set(j.subject[tr]) & set(j.subject[va])
    with pytest.raises(InputError):
        Cache.concat([a, Cache(a.inputs, a.template_vertex, a.subject, "perspective", 16)])


def test_coarse_classifiers_train_and_init_from_a_model_without_them(tmp_path):
    """A network with coarse heads trains (both accuracies logged), and a model without them
    initialises it (fine weights copied, coarse heads fresh)."""
    rng = np.random.default_rng(0)
    S, V = 12, 40
    tv = rng.integers(-1, V, size=(S, 6, 16, 16)).astype(np.int16)
    x = np.stack([(tv >= 0).astype(np.float16)] * 2, axis=2)
    cache = Cache(x, tv, np.repeat(np.arange(6), 2).astype(np.int32), "pdm", 16)
    cache.save(tmp_path / "c.npz")
    fine = rng.integers(0, 5, size=(2, V))
    coarse = rng.integers(0, 3, size=(1, V))
    base = dict(width=8, depth=2, stacks=1, descriptor_dim=4, n_labels=5, n_segmentations=2)
    cfg0 = TrainConfig(net=NetConfig(**base), size=16, steps=4, batch=4, val_every=2, val_images=8, warmup=1,
                       pixels=64, reg_weight=0.0)
    train(tmp_path / "c.npz", tmp_path / "r0", cfg0, device="cpu", progress=False, segmentations=fine)
    cfg1 = TrainConfig(net=NetConfig(**base, n_coarse=1, coarse_labels=3), size=16, steps=4, batch=4, val_every=2,
                       val_images=8, warmup=1, pixels=64, reg_weight=0.0, channels_last=True,
                       init=str(tmp_path / "r0" / "model.safetensors"))
    info = train([tmp_path / "c.npz", tmp_path / "c.npz"], tmp_path / "r1", cfg1, device="cpu", progress=False,
                 segmentations=np.concatenate([fine, coarse]))
    assert "coarse_accuracy" in info["validation"] and 0 <= info["validation"]["coarse_accuracy"] <= 1
    net = DescriptorNet(cfg1.net)
    with torch.no_grad():
        d = torch.nn.functional.normalize(torch.randn(7, 4), dim=1)
        assert net.classify_coarse(d).shape == (1, 7, 3)
    with pytest.raises(ValueError):
        DescriptorNet(NetConfig(**base)).classify_coarse(d)


def test_limb_labels_and_swaps(body_model):
    limbs = body_model.limb_labels
    assert limbs.shape == (body_model.n_vertices,) and set(np.unique(limbs)) == {0, 1, 2, 3, 4}
    rest = body_model.forward({}).vertices[0]
    # left and right are mirror images: their lateral means have opposite signs, the same size
    for a, b in ((1, 2), (3, 4)):
        xa, xb = rest[limbs == a, 0].mean(), rest[limbs == b, 0].mean()
        assert xa * xb < 0 and abs(abs(xa) - abs(xb)) < 0.02
        assert abs((limbs == a).sum() - (limbs == b).sum()) < 0.05 * (limbs == a).sum()
    ok = limb_swaps(limbs, limbs)
    assert not ok["flipped"] and max(ok["share"]) == 0
    flipped_arms = np.where(np.isin(limbs, (1, 2)), OPPOSITE_LIMB[limbs], limbs)
    r = limb_swaps(limbs, flipped_arms)
    assert r["flipped"] and r["swapped"] == ["left arm", "right arm"] and r["share"][:2] == [1.0, 1.0]


def test_export_checkpoint_of_an_unfinished_run(tmp_path):
    """A run stopped before its last step still yields a loadable model (marked partial)."""
    from pano4d.net.model import load_descriptor
    from pano4d.net.train import export_checkpoint

    rng = np.random.default_rng(1)
    tv = rng.integers(-1, 30, size=(8, 6, 16, 16)).astype(np.int16)
    x = np.stack([(tv >= 0).astype(np.float16)] * 2, axis=2)
    Cache(x, tv, np.repeat(np.arange(4), 2).astype(np.int32), "pdm", 16).save(tmp_path / "c.npz")
    cfg = TrainConfig(net=NetConfig(width=8, depth=2, stacks=1, descriptor_dim=4, n_labels=5, n_segmentations=1),
                      size=16, steps=6, batch=2, val_every=2, val_images=4, warmup=1, pixels=32, reg_weight=0.0)
    train(tmp_path / "c.npz", tmp_path / "r", cfg, device="cpu", progress=False, max_steps=4,
          segmentations=rng.integers(0, 5, size=(1, 30)))
    assert not (tmp_path / "r" / "model.safetensors").exists()
    path = export_checkpoint(tmp_path / "r")
    assert path.name == "model_step4.safetensors"
    d = load_descriptor(path, device="cpu")
    assert d.meta["partial"] and d.meta["steps"] == 4 and d.meta["planned_steps"] == 6
    with pytest.raises(InputError):
        export_checkpoint(tmp_path / "nothing")


def test_pack_renders_like_the_training_folder_and_keeps_sets_and_subjects(tmp_path, body_model):
    """A carried pack (Draco scans + template vertex per vertex) renders the cache the
    folder would give, up to the position quantisation, in one or several processes."""
    from pano4d.net.data import build_cache
    from pano4d.net.pack import cache_from_pack, load_pack, make_pack

    opts = [ScanOptions(method="fast", vertices=(4000, 6000), noise_mm=1.0, holes=1)]
    sets = []
    for k in range(2):
        make_training_set(tmp_path / f"s{k}", subjects=3, poses_per_subject=2, options=opts, seed=10 + k,
                          progress=False)
        sets.append(tmp_path / f"s{k}")
    segs = np.stack([np.arange(body_model.n_vertices) % 7, np.arange(body_model.n_vertices) % 5]).astype(np.int16)
    summary = make_pack(sets, tmp_path / "pack.npz", segs, max_mb=50, progress=False)
    assert summary["samples_per_set"] == [6, 6] and summary["subjects"] == 6
    pack = load_pack(tmp_path / "pack.npz")
    np.testing.assert_array_equal(pack.segmentations, segs)
    caches = cache_from_pack(pack, "pdm", 32, seed=3, jitter_cm=1.0, jitter_deg=2.0, workers=1, progress=False)
    assert [len(c.subject) for c in caches] == [6, 6]
    assert set(caches[0].subject.tolist()).isdisjoint(caches[1].subject.tolist())
    again = cache_from_pack(pack, "pdm", 32, seed=3, jitter_cm=1.0, jitter_deg=2.0, workers=2, progress=False)
    for a, b in zip(caches, again):  # the same in parallel
        np.testing.assert_array_equal(a.inputs, b.inputs)
        np.testing.assert_array_equal(a.template_vertex, b.template_vertex)
    for k, c in enumerate(caches):
        ref = build_cache(sets[k], "pdm", 32, seed=3, progress=False, jitter_cm=1.0, jitter_deg=2.0)
        fg = ref.template_vertex >= 0
        assert ((c.template_vertex >= 0) == fg).mean() > 0.99
        assert (c.template_vertex[fg] == ref.template_vertex[fg]).mean() > 0.97
        assert np.abs(c.inputs[:, :, 0][fg].astype(np.float32) - ref.inputs[:, :, 0][fg]).mean() < 0.01
    # a budget too small for one subject says so
    with pytest.raises(InputError, match="not one subject fits"):
        make_pack(sets, tmp_path / "tiny.npz", segs, max_mb=0.01, progress=False)
