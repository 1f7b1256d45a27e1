"""Matching by voting: the algorithm's counting, self-maps, permutations, the CLI."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import trimesh

from pano4d.match import (
    Matcher,
    match_by_vertex_features,
    match_by_voting,
    nearest_features,
    propagate,
    row_argmax,
    vote_matrix,
)
from pano4d.pdm.render import PDMStack, render_pdms


def _fake_stack(points: np.ndarray, mask: np.ndarray) -> PDMStack:
    P, H, W = mask.shape
    face = np.where(mask, 0, -1).astype(np.int32)
    return PDMStack(np.where(mask, 1.0, 0.0).astype(np.float32), face, np.zeros((P, H, W, 3), np.float32),
                    np.where(mask, 0, -1).astype(np.int32), points.astype(np.float32), None)


def _random_views(seed: int, Vs: int, Vt: int, P: int, H: int, W: int, d: int, fill: float):
    """Random vertices, masks, back-projected points and features of two fake stacks."""
    rng = np.random.default_rng(seed)
    vs, vt = rng.random((Vs, 3)), rng.random((Vt, 3))
    ms, mt = rng.random((P, H, W)) < fill, rng.random((P, H, W)) < fill
    ps, pt = rng.random((P, H, W, 3)), rng.random((P, H, W, 3))
    fs, ft = rng.standard_normal((P, H, W, d)), rng.standard_normal((P, H, W, d))
    return vs, vt, ms, mt, ps, pt, fs, ft


def test_votes_are_counted_as_algorithm_1():
    Vs, Vt, P, H, W, d = 7, 9, 2, 3, 4, 5
    vs, vt, ms, mt, ps, pt, fs, ft = _random_views(0, Vs, Vt, P, H, W, d, 0.7)
    votes = vote_matrix(_fake_stack(ps, ms), fs, vs, _fake_stack(pt, mt), ft, vt).toarray()
    # Brute force, line by line of Algorithm 1.
    ref = np.zeros((Vs, Vt), int)
    for p in range(P):
        for q in range(P):
            src_pix = np.argwhere(ms[p])
            tgt_pix = np.argwhere(mt[q])
            for (i, j) in src_pix:
                vote_s = np.argmin(np.linalg.norm(vs - ps[p, i, j], axis=1))
                dists = [np.linalg.norm(ft[q, a, b] - fs[p, i, j]) for a, b in tgt_pix]
                a, b = tgt_pix[int(np.argmin(dists))]
                vote_t = np.argmin(np.linalg.norm(vt - pt[q, a, b], axis=1))
                ref[vote_s, vote_t] += 1
    np.testing.assert_array_equal(votes, ref)
    assert votes.sum() == ms.sum() * P  # every source pixel votes once per target view
    # Only some view pairs.
    one = vote_matrix(_fake_stack(ps, ms), fs, vs, _fake_stack(pt, mt), ft, vt, pairs=[(1, 0)]).toarray()
    assert one.sum() == ms[1].sum()


def test_row_argmax_ties_and_shares():
    import scipy.sparse as sp

    m = sp.csr_matrix(np.array([[0, 3, 3, 1], [0, 0, 0, 0], [5, 0, 0, 2]]))
    target, share, voted = row_argmax(m)
    np.testing.assert_array_equal(target, [1, -1, 0])  # tie -> lowest column
    np.testing.assert_allclose(share, [3 / 7, 0, 5 / 7], rtol=1e-6)
    np.testing.assert_array_equal(voted, [True, False, True])


def test_nearest_features_exact():
    import torch

    g = torch.Generator().manual_seed(0)
    q, b = torch.randn(1000, 8, generator=g), torch.randn(300, 8, generator=g)
    ref = torch.cdist(q, b).argmin(1)
    assert torch.equal(nearest_features(q, b, chunk=97), ref)


def test_propagate_along_edges():
    # A strip of 5 vertices in a row: known values at both ends.
    v = np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0], [4, 0, 0], [0, 1, 0], [4, 1, 0]], float)
    f = np.array([[0, 1, 5], [1, 2, 5], [2, 3, 6], [3, 4, 6]])
    known = np.array([True, False, False, False, True, False, False])
    out = propagate(np.array([10, 0, 0, 0, 40, 0, 0]), known, v, f)
    assert out[0] == 10 and out[1] == 10 and out[4] == 40 and out[3] == 40


def _positional_features(stack, scale: float = 1.0) -> np.ndarray:
    """Stand-in descriptors: the pixel's 3D point itself (perfectly discriminative)."""
    return stack.points * scale


@pytest.fixture(scope="module")
def blob():
    m = trimesh.creation.icosphere(subdivisions=3, radius=0.4)
    v = np.asarray(m.vertices) * np.array([1.0, 0.7, 2.0])  # an ellipsoid, 642 vertices
    return v, np.asarray(m.faces)


def test_identical_meshes_map_to_themselves(blob):
    v, f = blob
    st = render_pdms(v, f, width=64, height=64, backend="raster")
    fe = _positional_features(st)
    c = match_by_voting(st, fe, v, f, st, fe, v, keep_votes=True)
    assert c.target_vertex.shape == (len(v),) and c.target_vertex.dtype == np.int64
    same = c.target_vertex == np.arange(len(v))
    # Votes from views that do not see a point go to its nearest visible point, so a few
    # vertices seen by one view only lose to a neighbour; the rest map to themselves.
    assert same[c.voted].mean() > 0.97 and same.mean() > 0.93
    edge = np.linalg.norm(v[f[:, 0]] - v[f[:, 1]], axis=1).mean()
    assert np.median(np.linalg.norm(v[c.target_vertex] - v, axis=1)) == 0.0
    assert np.mean(np.linalg.norm(v[c.target_vertex] - v, axis=1) < 1.5 * edge) > 0.97
    assert c.confidence.dtype == np.float32 and (c.confidence[c.voted] > 0).all()
    assert (c.confidence <= 1).all() and c.n_unvoted == int((~c.voted).sum())
    # The ablation too.
    a = match_by_vertex_features(st, fe, v, f, st, fe, v, f)
    assert np.mean(a.target_vertex == np.arange(len(v))) > 0.93


def test_permuted_copy_maps_through_the_permutation(blob):
    v, f = blob
    rng = np.random.default_rng(1)
    perm = rng.permutation(len(v))  # new vertex k is old vertex perm[k]
    inv = np.argsort(perm)
    v2, f2 = v[perm], inv[f]
    s1 = render_pdms(v, f, width=64, height=64, backend="raster")
    s2 = render_pdms(v2, f2, width=64, height=64, backend="raster")
    c = match_by_voting(s1, _positional_features(s1), v, f, s2, _positional_features(s2), v2)
    assert np.mean(c.target_vertex == inv) > 0.93  # old vertex i is new vertex inv[i]
    self_map = match_by_voting(s1, _positional_features(s1), v, f, s1, _positional_features(s1), v)
    assert np.mean(c.target_vertex == inv[self_map.target_vertex]) > 0.98  # the same map, relabelled (up to raster ties)


def test_unseen_vertices_are_propagated():
    # A cube inside a bigger shell has a hidden part: build a mesh with an inner sphere.
    outer = trimesh.creation.icosphere(subdivisions=2, radius=0.5)
    inner = trimesh.creation.icosphere(subdivisions=1, radius=0.1)
    m = trimesh.util.concatenate([outer, inner])
    v, f = np.asarray(m.vertices), np.asarray(m.faces)
    st = render_pdms(v, f, width=32, height=32, backend="raster")
    fe = _positional_features(st)
    c = match_by_voting(st, fe, v, f, st, fe, v)
    n_inner = len(inner.vertices)
    assert not c.voted[-n_inner:].any()  # nothing sees the inner sphere
    assert (c.target_vertex >= 0).all() and (c.target_vertex < len(v)).all()
    assert (c.confidence[~c.voted] == 0).all()


# ---------------------------------------------------------------- with a (tiny, untrained) network

@pytest.fixture(scope="module")
def tiny_model(tmp_path_factory):
    import torch

    from pano4d.net import DescriptorNet, NetConfig
    from pano4d.net.train import TrainConfig, export_model

    d = tmp_path_factory.mktemp("model")
    cfg = TrainConfig(net=NetConfig(width=8, depth=2, descriptor_dim=8, n_labels=4, n_segmentations=1), size=32)
    torch.manual_seed(0)
    net = DescriptorNet(cfg.net).eval()
    return export_model(d, net, cfg, "pdm", 32, {}, np.zeros((1, 10), np.int16))


def test_matcher_with_a_model_file(tiny_model, blob):
    v, f = blob
    m = Matcher(tiny_model, device="cpu")
    assert m.descriptor.segmentations.shape == (1, 10)
    a, b = m.describe(v, f), m.describe(v * 1000.0, f)  # metres vs millimetres: descriptors are scale-free
    np.testing.assert_allclose(a.features[a.stack.mask], b.features[a.stack.mask], atol=2e-3)
    c = m.match(a, b, zoomout=False)  # the paper's voting alone
    assert c.target_vertex.shape == (len(v),) and 0 <= c.target_vertex.min() and c.target_vertex.max() < len(v)
    again = m.match((v, f), (v * 1000.0, f), zoomout=False).target_vertex
    np.testing.assert_array_equal(c.target_vertex, again)  # deterministic
    assert set(m.timings) == {"render", "network", "match"}
    m.timings.clear()
    m.match(a, b)  # the default is the best measured configuration: voting seeding ZoomOut
    assert set(m.timings) == {"match", "zoomout"}


def test_cli_match(tmp_path, tiny_model, blob):
    from typer.testing import CliRunner

    from pano4d.cli import app

    v, f = blob
    trimesh.Trimesh(v, f, process=False).export(tmp_path / "a.ply")
    trimesh.Trimesh(v[:, [0, 2, 1]] * [1, 1, 1], f[:, [0, 2, 1]], process=False).export(tmp_path / "b.ply")
    r = CliRunner().invoke(app, ["match", str(tmp_path / "a.ply"), str(tmp_path / "a.ply"), "--out",
                                 str(tmp_path / "c.npz"), "--model", str(tiny_model), "--png", str(tmp_path / "c.png"),
                                 "--device", "cpu"])
    assert r.exit_code == 0, r.output
    with np.load(tmp_path / "c.npz") as z:
        assert z["target_vertex"].shape == (len(v),) and z["target_vertex"].dtype == np.int64
        assert z["confidence"].dtype == np.float32
    assert (tmp_path / "c.png").stat().st_size > 1000
    r = CliRunner().invoke(app, ["match", str(tmp_path / "b.ply"), str(tmp_path / "a.ply"), "--out",
                                 str(tmp_path / "d.npz"), "--model", str(tiny_model), "--up", "y", "--refine", "--device", "cpu"])
    assert r.exit_code == 0, r.output


def test_cli_match_bad_inputs(tmp_path, tiny_model):
    import subprocess
    import sys

    (tmp_path / "empty.ply").write_text("")
    trimesh.creation.box().export(tmp_path / "box.ply")
    cases = [
        ([str(tmp_path / "nope.ply"), str(tmp_path / "box.ply")], "nope.ply"),
        ([str(tmp_path / "empty.ply"), str(tmp_path / "box.ply")], "empty.ply"),
        ([str(tmp_path / "box.ply"), str(tmp_path / "box.ply"), "--model", str(tmp_path / "m.safetensors")], "m.safetensors"),
    ]
    for args, needle in cases:
        out = tmp_path / "x.npz"
        p = subprocess.run([sys.executable, "-m", "pano4d.cli", "match", *args, "--out", str(out), "--device", "cpu"],
                           capture_output=True, text=True)
        assert p.returncode == 2, p.stderr
        lines = [ln for ln in p.stderr.strip().splitlines() if ln.startswith("pano4d: error")]
        assert len(lines) == 1 and needle in lines[0], p.stderr
        assert "Traceback" not in p.stderr
        assert not out.exists()
    # A box is not a human: it still gets an answer.
    p = subprocess.run([sys.executable, "-m", "pano4d.cli", "match", str(tmp_path / "box.ply"), str(tmp_path / "box.ply"),
                        "--out", str(tmp_path / "box.npz"), "--model", str(tiny_model), "--device", "cpu"],
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    box = np.load(tmp_path / "box.npz")
    n_box = len(trimesh.load(tmp_path / "box.ply").vertices)
    assert box["target_vertex"].shape == (n_box,) and 0 <= box["target_vertex"].min() <= box["target_vertex"].max() < n_box
    assert np.all(np.isfinite(box["confidence"]))


@pytest.mark.slow
def test_geodesic_refinement_removes_outliers(posed, body_model):
    from pano4d.match import Correspondence
    from pano4d.match.refine import geodesic_refine

    src, tgt, f = posed[0], posed[1], body_model.faces  # one subject, a-pose -> squat: truth is the identity
    V = len(src)
    rng = np.random.default_rng(0)
    target = np.arange(V)
    bad = rng.random(V) < 0.25
    target[bad] = rng.integers(0, V, bad.sum())  # a quarter of the map is wrong...
    conf = np.where(bad, 0.9, rng.uniform(0.3, 1.0, V)).astype(np.float32)  # ...and often confidently so
    c = Correspondence(target, conf, np.ones(V, bool))
    err0 = np.linalg.norm(tgt[c.target_vertex] - tgt, axis=1)
    r, rep = geodesic_refine(src, f, tgt, f, c)
    err1 = np.linalg.norm(tgt[r.target_vertex] - tgt, axis=1)
    assert len(rep.anchors) >= 12
    anchor_err = np.linalg.norm(tgt[rep.targets] - tgt[rep.anchors], axis=1)
    assert np.mean(anchor_err < 0.03) > 0.9  # wrong anchors rarely survive the consistency test
    assert rep.scale == pytest.approx(1.0, abs=0.05)  # same subject: geodesics are preserved
    assert err0.mean() > 0.1  # the corrupted map is off by 10+ cm on average
    assert err1.mean() < 0.3 * err0.mean() and np.median(err1) < 0.025


def test_laplacian_basis_is_mass_orthonormal_and_scale_free(blob):
    import robust_laplacian

    from pano4d.match.zoomout import laplacian_basis

    v, f = blob
    b = laplacian_basis(v, f, 12)
    assert b.vectors.shape == (len(v), 12) and np.all(np.diff(b.values) >= -1e-9)
    assert abs(b.values[0]) < 1e-6  # constants
    tri = v[f]
    area = 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1).sum()
    _, M = robust_laplacian.mesh_laplacian((v - v.mean(0)) / np.sqrt(area), f)
    np.testing.assert_allclose(b.vectors.T @ (M @ b.vectors), np.eye(12), atol=1e-6)
    b_mm = laplacian_basis(v * 1000.0, f, 12)  # another unit, the same spectrum
    np.testing.assert_allclose(b_mm.values, b.values, rtol=1e-5, atol=1e-8)


@pytest.mark.slow
def test_zoomout_repairs_local_errors(posed, body_model):
    from pano4d.match import Correspondence
    from pano4d.match.zoomout import zoomout_refine

    src, tgt, f = posed[0], posed[1], body_model.faces  # a-pose -> squat of one subject: truth is the identity
    V = len(src)
    rng = np.random.default_rng(1)
    # Local errors, as descriptors make them: every vertex shifted to one of its 300 nearest (median ~3 cm off).
    from scipy.spatial import cKDTree

    nbrs = cKDTree(tgt).query(tgt, k=300)[1]
    target = nbrs[np.arange(V), rng.integers(0, 300, V)]
    c = Correspondence(target.astype(np.int64), rng.uniform(0.2, 1.0, V).astype(np.float32), np.ones(V, bool))
    err0 = np.linalg.norm(tgt[c.target_vertex] - tgt, axis=1)
    r = zoomout_refine(src, f, tgt, f, c)
    err1 = np.linalg.norm(tgt[r.target_vertex] - tgt, axis=1)
    assert r.target_vertex.shape == (V,) and r.target_vertex.dtype == np.int64
    assert np.median(err0) > 0.02
    assert np.median(err1) < 0.5 * np.median(err0) and err1.mean() < err0.mean()


def test_reduced_basis_matches_the_full_one(posed, body_model):
    """Decimated eigenproblem, interpolated: the low spectrum and the functions agree."""
    import robust_laplacian

    from pano4d.match.zoomout import laplacian_basis

    v, f = posed[0], np.asarray(body_model.faces)
    full = laplacian_basis(v, f, 20)
    red = laplacian_basis(v, f, 20, resolution=3000)
    assert full.sample is None and red.sample is not None
    assert red.vectors.shape == (len(v), 20) and 2000 < len(red.sample) <= 3000
    assert len(np.unique(red.sample)) == len(red.sample) and red.sample.max() < len(v)
    np.testing.assert_allclose(red.values[1:], full.values[1:], rtol=0.1)
    # each reduced function lies (almost) in the span of the full functions of similar frequency
    tri = v[f]
    area = 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1).sum()
    _, M = robust_laplacian.mesh_laplacian((v - v.mean(0)) / np.sqrt(area), f)
    proj = full.vectors.T @ (M @ red.vectors[:, :10])  # (20, 10) coefficients in the full basis
    norms = np.sqrt(np.einsum("ij,ij->j", red.vectors[:, :10], M @ red.vectors[:, :10]))
    assert np.all(np.linalg.norm(proj, axis=0) / norms > 0.97)
    assert laplacian_basis(v, f, 20, resolution=len(v)).sample is None  # nothing to reduce: the full basis


def test_zoomout_keeps_an_exact_map(blob):
    from pano4d.match import Correspondence, ZoomOutSettings
    from pano4d.match.zoomout import zoomout_refine

    v, f = blob
    perm = np.random.default_rng(0).permutation(len(v))
    inv = np.argsort(perm)
    vt, ft = v[perm], inv[f]  # the same ellipsoid, vertices permuted: source i is target inv[i]
    c = Correspondence(inv.astype(np.int64), np.ones(len(v), np.float32), np.ones(len(v), bool))
    r = zoomout_refine(v, f, vt, ft, c, ZoomOutSettings(k=20))
    assert np.mean(r.target_vertex == inv) > 0.95
    # the local final step (used for large meshes) keeps it too
    from pano4d.match.zoomout import laplacian_basis, zoomout

    T = zoomout(laplacian_basis(v, f, 20), laplacian_basis(vt, ft, 20), inv, v, tgt_points=vt, exact_final_limit=0)
    assert np.mean(T == inv) > 0.95


def test_zoomout_schedule_and_settings():
    from pano4d.match import ZoomOutSettings
    from pano4d.match.zoomout import zoomout_schedule

    ks = zoomout_schedule(20, 160, 2, 80, 8)
    assert ks[:3] == [20, 22, 24] and ks[29:32] == [78, 80, 88] and ks[-2:] == [152, 160] and len(ks) == 41
    assert zoomout_schedule(20, 30, 4) == [20, 24, 28, 30]  # one step all the way, ends at K
    assert zoomout_schedule(50, 30, 2) == [30]  # k0 above K: just K
    with pytest.raises(ValueError):
        zoomout_schedule(20, 80, 0)
    with pytest.raises(ValueError):
        ZoomOutSettings(fine_step=0)
    with pytest.raises(ValueError):
        ZoomOutSettings(resolution=10)
    with pytest.raises(ValueError):
        ZoomOutSettings(samples=0)
    with pytest.raises(ValueError):
        ZoomOutSettings(jump_candidates=-1)


def test_zoomout_rows_grow_with_the_basis():
    from pano4d.match import ZoomOutSettings
    from pano4d.match.zoomout import _rows_per_iteration, zoomout_schedule

    ks = zoomout_schedule(20, 160, 2, 80, 8)
    assert _rows_per_iteration(ks, 3000, ZoomOutSettings(), None, 20) == [3000] * len(ks)  # the default: all rows
    st = ZoomOutSettings(samples_per_function=20, min_samples=500)
    rows = _rows_per_iteration(ks, 3000, st, None, 20)
    assert rows[:3] == [500, 500, 500] and rows[ks.index(40)] == 800 and rows[ks.index(144)] == 2880
    assert rows[-1] == 3000 and all(a <= b for a, b in zip(rows, rows[1:]))
    # the first fit reaches as far as it takes to hold 2 k0 weighted seed rows
    w = np.zeros(3000)
    w[::50] = 1.0  # rows 0, 50, ..., so the 40th weighted row is 1950
    assert _rows_per_iteration(ks, 3000, st, w, 20)[:2] == [1951, 1951]
    assert _rows_per_iteration(ks, 3000, st, np.zeros(3000), 20)[0] == 3000
    with pytest.raises(ValueError):
        ZoomOutSettings(samples_per_function=0)


def test_zoomout_with_growing_rows_keeps_a_map(posed, body_model):
    """On a posed body seeded with local noise, fitting the low frequencies on fewer rows
    gives a map as good as the full rows' (and the exact map stays exact)."""
    from pano4d.match.zoomout import ZoomOutSettings, laplacian_basis, zoomout

    src, tgt, f = posed[0], posed[1], np.asarray(body_model.faces)
    sb, tb = laplacian_basis(src, f, 40, 2000), laplacian_basis(tgt, f, 40, 2000)
    from scipy.spatial import cKDTree

    V = len(src)
    nbrs = cKDTree(tgt).query(tgt, k=60)[1]
    seed = nbrs[np.arange(V), np.random.default_rng(5).integers(0, 60, V)].astype(np.int64)
    base = ZoomOutSettings(k=40, resolution=2000, k0=10, fine_from=30, fine_step=5, samples=1500)
    grow = dataclasses.replace(base, samples_per_function=15, min_samples=200)
    errs = {}
    for name, st in (("all", base), ("grow", grow)):
        T = zoomout(sb, tb, seed, src, st, tgt_points=tgt)
        errs[name] = np.linalg.norm(tgt[T] - tgt, axis=1)
    assert np.median(errs["grow"]) < 0.03 and errs["grow"].mean() < 1.1 * errs["all"].mean() + 1e-3


def test_zoomout_with_growing_rows_keeps_an_exact_map(blob):
    from pano4d.match.zoomout import ZoomOutSettings, laplacian_basis, zoomout

    v, f = blob
    perm = np.random.default_rng(0).permutation(len(v))
    inv = np.argsort(perm)
    vt, ft = v[perm], inv[f]
    st = ZoomOutSettings(k=30, k0=6, step=2, samples=400, fine_from=16, fine_step=4, samples_per_function=8,
                         min_samples=60)
    T = zoomout(laplacian_basis(v, f, 30), laplacian_basis(vt, ft, 30), inv, v, st, tgt_points=vt,
                exact_final_limit=0)
    assert np.mean(T == inv) > 0.95


def test_cli_match_zoomout(tmp_path, tiny_model, blob):
    from typer.testing import CliRunner

    from pano4d.cli import app

    v, f = blob
    trimesh.Trimesh(v, f, process=False).export(tmp_path / "a.ply")
    r = CliRunner().invoke(app, ["match", str(tmp_path / "a.ply"), str(tmp_path / "a.ply"), "--out", str(tmp_path / "z.npz"),
                                 "--model", str(tiny_model), "--zoomout", "--device", "cpu"])
    assert r.exit_code == 0, r.output
    z = np.load(tmp_path / "z.npz")
    assert z["target_vertex"].shape == (len(v),) and z["target_vertex"].max() < len(v)
    r = CliRunner().invoke(app, ["match", str(tmp_path / "a.ply"), str(tmp_path / "a.ply"), "--out", str(tmp_path / "y.npz"),
                                 "--model", str(tiny_model), "--zoomout", "--refine", "--device", "cpu"])
    assert r.exit_code != 0 and "alternatives" in str(r.exception) and not (tmp_path / "y.npz").exists()


def test_voting_on_some_rows_gives_exactly_those_rows():
    Vs = 12
    vs, vt, ms, mt, ps, pt, fs, ft = _random_views(2, Vs, 9, 3, 4, 5, 6, 0.8)
    full = vote_matrix(_fake_stack(ps, ms), fs, vs, _fake_stack(pt, mt), ft, vt).toarray()
    rows = np.array([1, 4, 5, 10])
    part = vote_matrix(_fake_stack(ps, ms), fs, vs, _fake_stack(pt, mt), ft, vt, rows=rows).toarray()
    np.testing.assert_array_equal(part[rows], full[rows])
    others = np.setdiff1d(np.arange(Vs), rows)
    assert full[others].sum() > 0 and part[others].sum() == 0


def test_best_candidate_kernel_is_exact():
    from pano4d.match.zoomout import _best_candidate

    rng = np.random.default_rng(0)
    q, base = rng.standard_normal((500, 40)).astype(np.float32), rng.standard_normal((300, 40)).astype(np.float32)
    cand = rng.integers(0, 300, (500, 16))
    d = np.linalg.norm(q[:, None, :].astype(np.float64) - base[cand].astype(np.float64), axis=2)  # (500, 16)
    ref = cand[np.arange(500), d.argmin(1)]
    got = _best_candidate(q, base, (base * base).sum(1), cand)
    # float32 scores: only near-ties may differ, and then by a negligible distance
    gap = d[np.arange(500), (cand == got[:, None]).argmax(1)] - d.min(1)
    assert np.mean(got == ref) > 0.99 and gap.max() < 1e-4


def test_zoomout_local_phase_keeps_an_exact_map(blob):
    from pano4d.match.zoomout import ZoomOutSettings, laplacian_basis, zoomout

    v, f = blob
    perm = np.random.default_rng(0).permutation(len(v))
    inv = np.argsort(perm)
    vt, ft = v[perm], inv[f]
    sb, tb = laplacian_basis(v, f, 30), laplacian_basis(vt, ft, 30)
    st = ZoomOutSettings(k=30, k0=6, step=2, samples=400, fine_from=16, fine_step=4, local_from=12)
    T = zoomout(sb, tb, inv, v, st, tgt_points=vt, exact_final_limit=0)
    assert np.mean(T == inv) > 0.95
    T = zoomout(sb, tb, inv, v, dataclasses.replace(st, jump_candidates=50), tgt_points=vt, exact_final_limit=0)
    assert np.mean(T == inv) > 0.95


def test_zoomout_reads_the_seed_on_its_rows_only(posed, body_model):
    """A seed that agrees with the complete one on the sampling plan's rows (junk elsewhere) gives the very same map."""
    from pano4d.match import Correspondence, ZoomOutSettings
    from pano4d.match.zoomout import laplacian_basis, sampling_plan, zoomout_refine

    src, tgt, f = posed[0], posed[1], np.asarray(body_model.faces)
    st = ZoomOutSettings(k=40, resolution=2000, k0=10, fine_from=30, fine_step=5, samples=800,
                         local_from=20)  # every phase: full searches, local searches, local final
    sb, tb = laplacian_basis(src, f, 40, 2000), laplacian_basis(tgt, f, 40, 2000)
    V = len(src)
    rng = np.random.default_rng(3)
    from scipy.spatial import cKDTree

    nbrs = cKDTree(tgt).query(tgt, k=100)[1]
    seed = Correspondence(nbrs[np.arange(V), rng.integers(0, 100, V)].astype(np.int64),
                          rng.uniform(0.2, 1.0, V).astype(np.float32), rng.random(V) < 0.9)
    plan = sampling_plan(sb, src, st)
    rows = plan.rows
    assert len(rows) == 800 and len(np.unique(rows)) == 800
    keep = np.zeros(V, bool)
    keep[rows] = True
    junk = Correspondence(np.where(keep, seed.target_vertex, rng.integers(0, V, V)),
                          np.where(keep, seed.confidence, 0.0).astype(np.float32), seed.voted & keep)
    a = zoomout_refine(src, f, tgt, f, seed, st, sb, tb)
    b = zoomout_refine(src, f, tgt, f, junk, st, sb, tb, plan=plan)
    np.testing.assert_array_equal(a.target_vertex, b.target_vertex)
    assert np.median(np.linalg.norm(tgt[a.target_vertex] - tgt, axis=1)) < 0.03  # and it is a good map
    assert b.confidence.shape == (V,) and (b.confidence[~keep] > 0).mean() > 0.9  # propagated, not zero


def test_matcher_votes_only_zoomouts_rows(tiny_model, blob):
    from pano4d.match import ZoomOutSettings
    from pano4d.match.zoomout import zoomout_refine

    v, f = blob
    m = Matcher(tiny_model, device="cpu")
    a, b = m.describe(v, f), m.describe(v[::-1].copy(), len(v) - 1 - f)
    st = ZoomOutSettings(k=20, samples=200, fine_from=None)
    z = m.match(a, b, zoomout=st)
    assert z.voted.sum() <= 200  # only the sample voted
    full = m.match(a, b, zoomout=False)
    assert full.voted.sum() > 400
    ref = zoomout_refine(a.vertices, a.faces, b.vertices, b.faces, full, st, a.basis(st.k, st.resolution), b.basis(st.k, st.resolution))
    # not equal in general: an unvoted sample vertex takes its target from the nearest voted
    # *sample* vertex here, from the nearest voted vertex in full voting; the maps agree almost
    # everywhere (bench/zoomout_settings.py measures the error of both)
    assert np.mean(z.target_vertex == ref.target_vertex) > 0.9


def test_geodesic_refine_on_several_components():
    """Two disjoint shells (a scan with a stray blob): geodesics between them are infinite;
    the refinement still runs, keeps every vertex on its own shell and removes outliers."""
    from pano4d.match import Correspondence
    from pano4d.match.refine import geodesic_refine

    a = trimesh.creation.icosphere(3)
    a.vertices = a.vertices * [0.3, 0.2, 0.6]
    b = a.copy()
    b.vertices = b.vertices * 0.5 + [1.5, 0.0, 0.0]
    m = trimesh.util.concatenate([a, b])
    v, f = np.asarray(m.vertices), np.asarray(m.faces)
    V, first = len(v), len(a.vertices)
    rng = np.random.default_rng(0)
    target = np.arange(V)
    bad = rng.random(V) < 0.2
    target[bad] = np.where(np.arange(V)[bad] < first, rng.integers(0, first, bad.sum()),
                           rng.integers(first, V, bad.sum()))  # outliers within each shell
    c = Correspondence(target, np.where(bad, 0.4, 0.9).astype(np.float32), np.ones(V, bool))
    r, rep = geodesic_refine(v, f, v, f, c)
    assert r.target_vertex.shape == (V,) and np.isfinite(r.confidence).all()
    same_shell = (r.target_vertex < first) == (np.arange(V) < first)
    assert same_shell.mean() > 0.99
    err0 = np.linalg.norm(v[target] - v, axis=1).mean()
    err1 = np.linalg.norm(v[r.target_vertex] - v, axis=1).mean()
    assert err1 < 0.5 * err0


def test_reduced_basis_falls_back_to_the_full_one(blob, monkeypatch):
    """When the decimated copy cannot carry the basis (the decimator fails, or too few of
    its vertices remain for k functions), laplacian_basis solves on the full mesh."""
    import fast_simplification

    from pano4d.ops.spectral import _full_basis, laplacian_basis

    v, f = blob
    full = _full_basis(v, f, 20)
    few = laplacian_basis(v, f, 60, resolution=150)  # 150 vertices cannot carry 60 functions (3k needed)
    assert few.sample is None and few.vectors.shape == (len(v), 60)

    def refuse(*a, **k):
        raise RuntimeError("decimator refuses")

    monkeypatch.setattr(fast_simplification, "simplify", refuse)
    b = laplacian_basis(v, f, 20, resolution=len(v) // 3)
    assert b.sample is None
    np.testing.assert_allclose(b.values, full.values, rtol=1e-9, atol=1e-12)
