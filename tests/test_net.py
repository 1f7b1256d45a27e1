"""The descriptor network: shapes, losses, segmentations, training, checkpoints."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
import torch
import trimesh

from pano4d.errors import InputError
from pano4d.net import DescriptorNet, NetConfig, data_loss, fps_segmentation, reg_loss
from pano4d.net.data import Cache, pixel_template_vertices
from pano4d.net.inputs import input_of
from pano4d.net.train import TrainConfig, load_checkpoint, train
from pano4d.pdm.views import render_views

TINY = NetConfig(width=8, depth=2, stacks=2, descriptor_dim=4, n_labels=12, n_segmentations=2)


# ---------------------------------------------------------------- network

@pytest.mark.parametrize("hw", [(32, 32), (16, 48)])
def test_output_shape_and_unit_norm(hw):
    torch.manual_seed(0)
    net = DescriptorNet(NetConfig(width=8, depth=3, descriptor_dim=16, n_labels=5, n_segmentations=3)).eval()
    x = torch.randn(2, 2, *hw)
    outs = net.forward_all(x)
    assert len(outs) == 2
    for o in outs:
        assert o.shape == (2, 16, *hw)  # output resolution = input resolution
        np.testing.assert_allclose(o.norm(dim=1).detach().numpy(), 1.0, atol=1e-5)
    logits = net.classify(outs[-1].permute(0, 2, 3, 1).reshape(-1, 16))
    assert logits.shape == (3, 2 * hw[0] * hw[1], 5)


def test_input_sides_must_divide():
    net = DescriptorNet(NetConfig(width=8, depth=3, n_labels=5, n_segmentations=1))
    with pytest.raises(ValueError, match="divisible by 8"):
        net(torch.zeros(1, 2, 20, 32))


# ---------------------------------------------------------------- losses

def test_data_loss_hand_made():
    K = 7
    labels = torch.tensor([[0, 3, 6]])
    assert float(data_loss(torch.zeros(1, 3, K), labels)) == pytest.approx(math.log(K))
    perfect = torch.full((1, 3, K), -30.0)
    perfect[0, torch.arange(3), labels[0]] = 30.0
    assert float(data_loss(perfect, labels)) < 1e-6
    assert float(data_loss(torch.zeros(2, 0, K), torch.zeros(2, 0, dtype=torch.long))) == 0.0


def test_reg_loss_sign_and_bounds():
    e = torch.tensor([[1.0, 0.0], [1.0, 0.0], [-1.0, 0.0], [-1.0, 0.0]])
    lab = torch.tensor([0, 0, 1, 1])
    img = torch.zeros(4, dtype=torch.long)
    # Antipodal, concentrated segments reach the bound -4.
    assert float(reg_loss(e, lab, img, 2)) == pytest.approx(-4.0)
    # Identical segment means: 0 (no reward).
    same = torch.tensor([[1.0, 0.0], [0.0, 1.0], [1.0, 0.0], [0.0, 1.0]])
    assert float(reg_loss(same, lab, img, 2)) == pytest.approx(0.0, abs=1e-7)
    # Orthogonal unit means: ||m0 - m1||^2 = 2.
    orth = torch.tensor([[1.0, 0.0], [1.0, 0.0], [0.0, 1.0], [0.0, 1.0]])
    assert float(reg_loss(orth, lab, img, 2)) == pytest.approx(-2.0)
    # Means are per image: two images with one segment each give no pair.
    assert float(reg_loss(e, lab, torch.tensor([0, 0, 1, 1]), 2)) == 0.0
    # Mean over pairs equals the brute-force mean of squared distances; always in [-4, 0].
    g = torch.Generator().manual_seed(0)
    for _ in range(5):
        d = torch.nn.functional.normalize(torch.randn(200, 5, generator=g), dim=1)
        lab = torch.randint(0, 9, (200,), generator=g)
        img = torch.randint(0, 3, (200,), generator=g)
        val = float(reg_loss(d, lab, img, 9))
        brute = []
        for i in range(3):
            ms = [d[(lab == k) & (img == i)].mean(0) for k in range(9) if bool(((lab == k) & (img == i)).any())]
            brute.append(np.mean([float(((a - b) ** 2).sum()) for x, a in enumerate(ms) for b in ms[x + 1:]]))
        assert val == pytest.approx(-np.mean(brute), rel=1e-5)
        assert -4.0 <= val <= 0.0


def test_reg_loss_gradient_pushes_means_apart():
    d = torch.tensor([[1.0, 0.1], [1.0, -0.1]], requires_grad=True)
    loss = reg_loss(torch.nn.functional.normalize(d, dim=1), torch.tensor([0, 1]), torch.zeros(2, dtype=torch.long), 2)
    loss.backward()
    # Descending the gradient moves the two vectors' y components apart.
    assert float(d.grad[0, 1]) < 0 < float(d.grad[1, 1])


# ---------------------------------------------------------------- segmentation

def test_fps_segmentation_on_sphere(sphere):
    v, f = np.asarray(sphere.vertices), np.asarray(sphere.faces)
    lab = fps_segmentation(v, f, n_labels=40, n_random=10, rng=np.random.default_rng(3))
    assert lab.shape == (len(v),) and lab.dtype == np.int16
    counts = np.bincount(lab, minlength=40)
    assert counts.min() >= 1 and counts.sum() == len(v)
    # Roughly uniform patches on a uniform sphere.
    assert counts.max() < 4 * len(v) / 40
    again = fps_segmentation(v, f, n_labels=40, n_random=10, rng=np.random.default_rng(3))
    np.testing.assert_array_equal(lab, again)
    # Patches are connected-ish: neighbours mostly share labels.
    e = sphere.edges_unique
    assert np.mean(lab[e[:, 0]] == lab[e[:, 1]]) > 0.6
    with pytest.raises(ValueError):
        fps_segmentation(v, f, n_labels=5, n_random=10)


# ---------------------------------------------------------------- inputs

@pytest.mark.parametrize("views", ["pdm", "perspective"])
def test_input_is_scale_invariant(sphere, views):
    v, f = np.asarray(sphere.vertices), np.asarray(sphere.faces)
    a = input_of(render_views(v, f, views, 32, n_views=4, rng=np.random.default_rng(0)))
    b = input_of(render_views(v * 1000.0, f, views, 32, n_views=4, rng=np.random.default_rng(0)))
    assert a.shape == (6 if views == "pdm" else 4, 2, 32, 32)
    np.testing.assert_allclose(a, b, atol=1e-4)
    fg = a[:, 1] > 0
    assert fg.any() and (a[:, 0][~fg] == 0).all()
    assert np.abs(a[:, 0][fg]).max() <= 1.0 + 1e-3


def test_perspective_sphere_depth(sphere):
    from pano4d.pdm.perspective import render_perspective

    v, f = np.asarray(sphere.vertices), np.asarray(sphere.faces)
    st = render_perspective(v, f, np.array([0.0, 90.0]), np.array([0.0, 45.0]), size=33)
    R = st.camera.radius
    r_b = np.linalg.norm(v - (v.min(0) + v.max(0)) / 2, axis=1).max()
    assert R == pytest.approx(2 * r_b)
    # The centre pixel looks straight at the centre: depth R - radius (sag of the icosphere).
    assert st.depth[:, 16, 16] == pytest.approx(R - 0.5, abs=5e-3)
    assert st.mask[:, 0, 0].sum() == 0  # corners miss the sphere
    on = st.mask
    np.testing.assert_allclose(np.linalg.norm(st.points[on] - (v.min(0) + v.max(0)) / 2, axis=1), 0.5, atol=6e-3)


# ---------------------------------------------------------------- training

def _tiny_cache(sphere, n_samples: int = 6) -> tuple[Cache, np.ndarray]:
    """PDMs of scaled, slightly turned ellipsoids; 'template' = the sphere's own vertices."""
    v0, f = np.asarray(sphere.vertices), np.asarray(sphere.faces)
    segs = np.stack([fps_segmentation(v0, f, 12, 4, np.random.default_rng(m)) for m in range(2)])
    rng = np.random.default_rng(0)
    ins, tvs = [], []
    for s in range(n_samples):
        R = trimesh.transformations.rotation_matrix(0.2 * rng.standard_normal(), [0, 0, 1])[:3, :3]
        v = (v0 * (1 + 0.2 * s)) @ R.T * np.array([1.0, 1.0, 1.6])  # an ellipsoid, so views differ
        st = render_views(v, f, "pdm", 16)
        ins.append(input_of(st).astype(np.float16))
        tvs.append(pixel_template_vertices(st, np.arange(len(v0))).astype(np.int16))
    return Cache(np.stack(ins), np.stack(tvs), np.arange(n_samples, dtype=np.int32), "pdm", 16), segs


def _cfg(**kw) -> TrainConfig:
    base = dict(net=TINY, size=16, steps=12, batch=4, lr=5e-3, warmup=2, val_every=6, val_images=8, pixels=512,
                val_fraction=0.2, checkpoint_minutes=0.0)
    base.update(kw)
    return TrainConfig(**base)


def test_training_reduces_loss(tmp_path, sphere):
    cache, segs = _tiny_cache(sphere)
    cache.save(tmp_path / "cache.npz")
    torch.set_num_threads(1)
    info = train(tmp_path / "cache.npz", tmp_path / "run", _cfg(steps=60, val_every=15), device="cpu",
                 progress=False, segmentations=segs)
    rows = [json.loads(x) for x in (tmp_path / "run" / "metrics.jsonl").read_text().splitlines()]
    assert len(rows) == 4
    assert rows[-1]["loss_data"] < rows[0]["loss_data"] - 0.1
    assert rows[-1]["val"]["loss_data"] < rows[0]["val"]["loss_data"] - 0.1
    assert rows[-1]["val"]["mean_accuracy"] > 2 / 12  # chance is 1/12
    assert info["steps"] == 60
    for name in ("model.safetensors", "model.json", "checkpoint.safetensors", "curves.png", "config.json"):
        assert (tmp_path / "run" / name).is_file()


def test_checkpoint_round_trip_and_resume(tmp_path, sphere):
    from pano4d.net.model import load_descriptor

    cache, segs = _tiny_cache(sphere)
    cache.save(tmp_path / "cache.npz")
    torch.set_num_threads(1)
    cfg = _cfg()
    train(tmp_path / "cache.npz", tmp_path / "full", cfg, device="cpu", progress=False, segmentations=segs)
    train(tmp_path / "cache.npz", tmp_path / "split", cfg, device="cpu", progress=False, segmentations=segs, max_steps=6)
    assert json.loads((tmp_path / "split" / "checkpoint.json").read_text())["step"] == 6
    assert not (tmp_path / "split" / "model.safetensors").exists()  # unfinished runs export nothing
    with pytest.raises(InputError, match="resume"):
        train(tmp_path / "cache.npz", tmp_path / "split", cfg, device="cpu", progress=False, segmentations=segs)
    train(tmp_path / "cache.npz", tmp_path / "split", None, device="cpu", resume=True, progress=False)
    a = DescriptorNet(TINY)
    b = DescriptorNet(TINY)
    load_checkpoint(tmp_path / "full", a, None, torch.device("cpu"))
    load_checkpoint(tmp_path / "split", b, None, torch.device("cpu"))
    for (k, x), y in zip(a.state_dict().items(), b.state_dict().values()):
        torch.testing.assert_close(x, y, rtol=1e-4, atol=1e-5, msg=k)
    # The exported model gives the checkpoint's outputs.
    d = load_descriptor(tmp_path / "full", device="cpu")
    st = render_views(np.asarray(sphere.vertices), np.asarray(sphere.faces), "pdm", 16)
    a.eval()
    with torch.no_grad():
        ref = a(torch.from_numpy(input_of(st))).permute(0, 2, 3, 1).numpy()
    np.testing.assert_allclose(d(st), ref, atol=1e-6)
    metrics = [json.loads(x)["step"] for x in (tmp_path / "split" / "metrics.jsonl").read_text().splitlines()]
    assert metrics == [6, 12]


def test_init_continues_from_a_model(tmp_path, sphere):
    from safetensors.torch import load_file

    cache, segs = _tiny_cache(sphere)
    cache.save(tmp_path / "cache.npz")
    torch.set_num_threads(1)
    train(tmp_path / "cache.npz", tmp_path / "first", _cfg(steps=40, val_every=20), device="cpu", progress=False,
          segmentations=segs)
    first = [json.loads(x) for x in (tmp_path / "first" / "metrics.jsonl").read_text().splitlines()]
    # Zero steps of learning (lr 0) from the init: the weights and segmentations are the init's.
    cfg = _cfg(steps=2, lr=0.0, init=str(tmp_path / "first"))
    train(tmp_path / "cache.npz", tmp_path / "second", cfg, device="cpu", progress=False)
    a, b = load_file(str(tmp_path / "first" / "model.safetensors")), load_file(str(tmp_path / "second" / "model.safetensors"))
    for k in a:
        if "running" in k or "num_batches" in k:  # batch-norm statistics still move in train mode
            continue
        torch.testing.assert_close(a[k], b[k], msg=k)
    cont = [json.loads(x) for x in (tmp_path / "second" / "metrics.jsonl").read_text().splitlines()]
    assert cont[0]["val"]["loss_data"] < first[0]["val"]["loss_data"]  # starts where the first run got to
    assert json.loads((tmp_path / "second" / "config.json").read_text())["init"] == str(tmp_path / "first")
    assert json.loads((tmp_path / "second" / "model.json").read_text())["init_steps"] == 40  # the whole budget
    with pytest.raises(InputError, match="differs"):
        train(tmp_path / "cache.npz", tmp_path / "third", _cfg(init=str(tmp_path / "first"),
              net=NetConfig(**{**TINY.to_json(), "descriptor_dim": 6})), device="cpu", progress=False)


def test_bad_model_files(tmp_path):
    from pano4d.net.model import load_descriptor

    with pytest.raises(InputError, match="no such model"):
        load_descriptor(tmp_path / "nope.safetensors")
    (tmp_path / "m.safetensors").write_bytes(b"garbage")
    (tmp_path / "m.json").write_text(json.dumps({"format": "pano4d-descriptor", "net": {}, "views": "pdm", "size": 16}))
    with pytest.raises(InputError, match="not a usable descriptor model"):
        load_descriptor(tmp_path / "m.safetensors")


def test_config_rejects_unknown_keys():
    with pytest.raises(InputError, match="unknown training config keys: bogus"):
        TrainConfig.from_json({"bogus": 1})
    with pytest.raises(InputError, match="unknown network config keys"):
        TrainConfig.from_json({"net": {"widht": 3}})


def test_torchrun_ddp_two_processes(tmp_path, sphere):
    """Two CPU ranks (gloo) through torchrun and the CLI: one run folder, a finished model."""
    import os
    import subprocess
    import sys
    from pathlib import Path

    cache, segs = _tiny_cache(sphere, 8)
    cache.save(tmp_path / "cache.npz")
    (tmp_path / "cfg.json").write_text(json.dumps({"net": TINY.to_json(), "size": 16, "steps": 4, "batch": 2,
                                                   "val_every": 2, "val_images": 4, "pixels": 256}))
    torchrun = Path(sys.executable).with_name("torchrun")
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    p = subprocess.run([str(torchrun), "--nproc_per_node", "2", "-m", "pano4d.cli", "train", "--data",
                        str(tmp_path / "cache.npz"), "--out", str(tmp_path / "run"), "--config", str(tmp_path / "cfg.json"),
                        "--device", "cpu", "--threads", "1"], capture_output=True, text=True, env=env, timeout=300)
    assert p.returncode == 0, p.stderr[-2000:]
    assert p.stdout.count("4 steps") == 1  # rank 0 reports
    meta = json.loads((tmp_path / "run" / "model.json").read_text())
    assert meta["world_size"] == 2 and meta["steps"] == 4
