"""Codec: round trip, rate accounting, rate control, container validation, fuzzing, --frames."""

from __future__ import annotations

import struct
import zlib

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from pano4d.codec import Animation, EncodeOptions, decode, encode, load_animation, save_animation
from pano4d.codec.baselines import frame_pca, trajectory_pca
from pano4d.codec.container import read_container
from pano4d.errors import InputError
from pano4d.eval import bpvf, kg_error


@pytest.fixture(scope="module")
def small_anim(body_model, subjects):
    from pano4d.synth import motion_poses, pose_bodies

    p, h = motion_poses("wave", 24, fps=15, seed=0)
    tr = np.zeros((24, 3))
    tr[:, 2] = h
    v = pose_bodies(subjects[0], p, translation=tr, ground=True, model=body_model)
    return Animation(body_model.faces, v.astype(np.float32), 15.0)


@pytest.fixture(scope="module")
def encoded(small_anim):
    stream, rep = encode(small_anim, EncodeOptions(code_size=8, iterations=400, finetune_iterations=100))
    return stream, rep


def _face_set(f):
    return np.sort(np.sort(np.asarray(f), axis=1), axis=0)


def test_round_trip_and_rate(small_anim, encoded):
    stream, rep = encoded
    dec = decode(stream)
    a = dec.animation
    assert a.vertices.shape == small_anim.vertices.shape
    assert np.array_equal(_face_set(a.faces), _face_set(small_anim.faces))  # input vertex order
    kg = kg_error(small_anim.vertices, a.vertices)
    assert kg < 5.0
    err = np.linalg.norm(a.vertices - small_anim.vertices, axis=-1)
    assert np.median(err) < 0.005
    # exact rate accounting: every byte the decoder reads is in the stream
    assert rep.n_bytes == len(stream)
    assert rep.bpvf == pytest.approx(bpvf(len(stream), small_anim.n_vertices, small_anim.n_frames))
    from pano4d.codec.container import _HEADER

    hdr, secs = read_container(stream)
    overhead = 8 + _HEADER.size + 4 + 12 * len(secs)
    assert sum(len(p) for p in secs.values()) + overhead == len(stream)
    assert rep.sections == {k.decode(): len(v) for k, v in secs.items()}


def test_deterministic(small_anim, encoded):
    stream2, _ = encode(small_anim, EncodeOptions(code_size=8, iterations=400, finetune_iterations=100))
    assert stream2 == encoded[0]


def test_frames_equal_slice_of_full_decode(encoded):
    stream, _ = encoded
    full = decode(stream).animation.vertices
    part = decode(stream, frames=(5, 11))
    assert part.frames == (5, 11)
    assert np.allclose(part.animation.vertices, full[5:11], atol=1e-6)
    assert np.allclose(decode(stream, frames=slice(-3, None)).animation.vertices, full[-3:], atol=1e-6)
    with pytest.raises(InputError, match="frame range"):
        decode(stream, frames=(10, 100))


def test_rate_control_lands_at_most_its_target_and_within_1_percent(small_anim):
    """The stream never exceeds the budget asked for and lands within 1 % under it: the codes'
    precision is fractional (whole bits moved the stream by k / N bpvf, 2-5 % over the target
    on 48-frame runs); the header's q_code is the whole bits that precision needs, and the
    decoder reads the stream back to the encoder's own reconstruction."""
    from pano4d.codec.rate import modulus_bits

    for target in (1.5, 4.0):
        stream, rep = encode(small_anim, EncodeOptions(bpvf=target, iterations=200, finetune_iterations=50))
        assert 0.99 * target <= rep.bpvf <= target, (target, rep.bpvf)
        assert rep.q_code == modulus_bits(rep.code_bits) == decode(stream).header.q_code
        err = np.linalg.norm(decode(stream).animation.vertices - small_anim.vertices, axis=-1)
        assert np.median(err) < 0.005


def test_rate_control_keeps_the_better_of_two_code_sizes(small_anim):
    """Rate control trains the PCA model's code size and a smaller one (the decoder's
    nonlinearity counted as AE_EXTRA_MODES more components) and keeps the stream nearer the
    input: the report lists both plans, both within the budget, the stream is the lesser
    error's, and that error is the decoded stream's own (in the stream's normalised units)."""
    stream, rep = encode(small_anim, EncodeOptions(bpvf=0.8, iterations=200, finetune_iterations=50))
    assert len(rep.plans) == 2 and rep.plans[1]["code_size"] < rep.plans[0]["code_size"]
    kept = min(rep.plans, key=lambda p: p["mse"])
    assert (rep.code_size, rep.n_bytes) == (kept["code_size"], kept["bytes"]) == (kept["code_size"], len(stream))
    assert all(p["bytes"] <= 0.8 * small_anim.n_vertices * small_anim.n_frames / 8 for p in rep.plans)
    _, secs = read_container(stream)
    scale = float(np.frombuffer(secs[b"NORM"], np.float32)[3])
    dec = decode(stream).animation.vertices.astype(np.float64)
    mse = float(np.mean((dec - small_anim.vertices) ** 2)) / scale**2
    assert mse == pytest.approx(kept["mse"], rel=0.02)
    # where the first plan's expected error is already small (the decoder's fit limits it),
    # the second is not trained
    from pano4d.codec.rate import SECOND_PLAN_MIN_KG

    stream8, rep8 = encode(small_anim, EncodeOptions(bpvf=8.0, iterations=50, finetune_iterations=10))
    assert len(rep8.plans) == 1
    assert kg_error(small_anim.vertices, decode(stream8).animation.vertices) < 5 * SECOND_PLAN_MIN_KG


def test_land_under_finds_the_finest_precision_within_the_budget():
    """On a known size curve (bytes growing with the bits): the search returns the largest
    precision whose size is not above the target, within the tolerance; over-budget at every
    precision gives the smallest stream; an exact start is kept without rebuilding."""
    from pano4d.codec.rate import MIN_Q_NUDGE, land_under

    calls = []

    def build(b: float):
        calls.append(b)
        return bytes(int(1000 * b)), {"CODE": int(1000 * b)}

    stream, _, bits = land_under(7321.0, 10.0, build)
    assert 7321 * 0.99 <= len(stream) <= 7321 and bits == pytest.approx(len(stream) / 1000, abs=1e-3)
    stream, _, bits = land_under(7321.0, 5.0, build)  # from below
    assert 7321 * 0.99 <= len(stream) <= 7321
    stream, _, bits = land_under(100.0, 9.0, build)  # nothing fits: the coarsest allowed
    assert bits == MIN_Q_NUDGE and len(stream) == 1000 * MIN_Q_NUDGE
    calls.clear()
    first = build(7.3)
    calls.clear()
    stream, _, bits = land_under(7321.0, 7.3, build, first)
    assert bits == 7.3 and calls == []


def test_weighted_pca_start_minimises_the_weighted_error():
    """The autoencoder's linear start under branch weights is the PCA of the weighted
    trajectories mapped back: its weighted error is at most the unweighted start's, the
    heavy branch comes out better, and equal weights give the unweighted start."""
    import torch

    from pano4d.codec.autoencoder import TrajectoryAE, channel_weights

    rng = np.random.default_rng(3)
    v, n, k = 600, 12, 4
    t = np.linspace(0, 1, n)
    # each branch moves along its own few directions, the first (small) one least
    x = np.stack([0.3 * rng.normal(size=(v, 3)) @ np.stack([np.sin(3 * t), t, t**2]),
                  rng.normal(size=(v, 3)) @ np.stack([np.cos(2 * t), 1 - t, np.sin(7 * t)]),
                  rng.normal(size=(v, 3)) @ np.stack([t**3, np.cos(5 * t), np.sin(t)])], 1).astype(np.float32)
    data = torch.from_numpy(x)

    def start_error(weights):
        m = TrajectoryAE(n, k, (8, 8))
        m.init_from_pca(data, weights)
        with torch.no_grad():
            m.merge.weight.zero_()  # the linear paths alone
            err = ((m(data) - data) ** 2).mean(dim=(0, 2))  # (3,) per branch
        return err.numpy()

    w = (8.0, 1.0, 1.0)
    ww = channel_weights(w).view(3).numpy()
    plain, weighted = start_error(None), start_error(w)
    assert (ww * weighted).sum() < (ww * plain).sum() * 0.95
    assert weighted[0] < plain[0] * 0.5
    np.testing.assert_allclose(start_error((2.0, 2.0, 2.0)), plain, rtol=1e-4, atol=1e-7)
    with pytest.raises(ValueError):
        channel_weights((1.0, 0.0, 1.0))


def test_beats_pca_at_equal_byte_budget(small_anim, encoded):
    """The stream against trajectory PCA given at least as many bytes (the smallest PCA
    stream that is no smaller than ours), and against per-frame PCA likewise."""
    stream, rep = encoded
    kg_ours = kg_error(small_anim.vertices, decode(stream).animation.vertices)
    for baseline in (lambda c: trajectory_pca(small_anim.vertices, small_anim.faces, components=c, clusters=1),
                     lambda c: frame_pca(small_anim.vertices, small_anim.faces, components=c)):
        for c in range(1, 24):
            n_bytes, rec = baseline(c)
            if n_bytes >= len(stream):
                break
        assert n_bytes >= len(stream) and rec.shape == small_anim.vertices.shape
        assert kg_ours < kg_error(small_anim.vertices, rec)


def test_draco_fallback_connectivity_round_trips(small_anim):
    """A mesh Draco refuses (here: a vertex no triangle uses) goes into the LZMA fallback
    section, and decodes to the same triangles and positions."""
    from pano4d.codec.connectivity import decode_connectivity, encode_connectivity

    v = np.concatenate([small_anim.vertices, small_anim.vertices[:, :1] + 0.5], axis=1)  # vertex V unused
    anim = Animation(small_anim.faces, v, small_anim.fps)
    blob, order = encode_connectivity(anim)
    assert blob[:1] == b"L" and np.array_equal(order, np.arange(anim.n_vertices))
    faces, order2 = decode_connectivity(blob, anim.n_vertices, len(anim.faces), None)
    np.testing.assert_array_equal(faces, anim.faces)
    stream, _ = encode(anim, EncodeOptions(code_size=6, iterations=100, finetune_iterations=20))
    sections = read_container(stream)[1]
    assert sections[b"CONN"][:1] == b"L"
    d = decode(stream).animation
    np.testing.assert_array_equal(d.faces, anim.faces)
    assert kg_error(anim.vertices[:, :-1], d.vertices[:, :-1]) < 10.0
    with pytest.raises(InputError, match="CONN"):
        decode_connectivity(b"L" + blob[1:][:-5], anim.n_vertices, len(anim.faces), None)


def test_decoder_layout_is_shared_and_round_trips():
    from pano4d.codec.autoencoder import TrajectoryAE
    from pano4d.codec.layout import DecoderLayout, pack_weights, unpack_weights

    layout = DecoderLayout(6, (16, 12), 10, q_weight=8, q_linear=14)
    model = TrajectoryAE(10, 6, (16, 12))
    params = {n: p.detach().numpy() for n, p in model.decoder_tensors()}
    assert [t.name for t in layout.tensors] == list(params)  # the model's order is the stream's
    assert all(params[t.name].shape == t.shape for t in layout.tensors)
    raw = pack_weights(params, layout)
    assert len(raw) == layout.raw_bytes
    back = unpack_weights(raw, layout)
    for t in layout.tensors:
        tol = np.abs(params[t.name]).max() / (2 ** (t.bits - 1) - 1) if t.is_weight else 1e-7
        assert np.abs(back[t.name] - params[t.name]).max() <= tol * 0.51 + 1e-7
    assert layout.bits_of("lin.weight") == 14 and layout.bits_of("dec2.weight") == 8 and layout.bits_of("dec1.bias") == 0
    with pytest.raises(ValueError):
        unpack_weights(raw[:-1], layout)


def test_container_rejects_bad_files(encoded):
    stream, _ = encoded
    with pytest.raises(InputError, match="bad magic"):
        decode(b"PK\x03\x04" + stream[4:])
    with pytest.raises(InputError, match="truncated"):
        decode(stream[: len(stream) // 2])
    with pytest.raises(InputError):
        decode(stream[:10])
    bad = bytearray(stream)
    bad[-5] ^= 0xFF
    with pytest.raises(InputError, match="CRC"):
        decode(bytes(bad))
    bad = bytearray(stream)
    bad[9] ^= 0x01  # header byte
    with pytest.raises(InputError, match="header"):
        decode(bytes(bad))
    with pytest.raises(InputError, match="trailing"):
        decode(stream + b"x")
    with pytest.raises(InputError, match="version"):
        decode(stream[:4] + struct.pack("<H", 99) + stream[6:])


def _forge_header(stream: bytes, **fields) -> bytes:
    """Rewrite header fields and fix the header CRC (a hostile but well-formed file)."""
    from pano4d.codec.container import _HEADER, Header

    hdr = Header(*_HEADER.unpack_from(stream, 8))
    vals = {f: getattr(hdr, f) for f in hdr.__dataclass_fields__}
    vals.update(fields)
    head = _HEADER.pack(*vals.values())
    pre = stream[:8] + head
    return pre + struct.pack("<I", zlib.crc32(pre)) + stream[8 + len(head) + 4 :]


@pytest.mark.parametrize("field,value", [("frames", 0), ("vertices", 10**9), ("code_size", 5000), ("q_code", 40),
                                         ("flags", 4), ("faces", 12), ("n_sections", 2), ("hidden1", 9999)])
def test_every_header_field_is_validated(encoded, field, value):
    with pytest.raises(InputError):
        decode(_forge_header(encoded[0], **{field: value}))


def test_header_counts_checked_against_sections(encoded):
    # consistent CRCs but a frame count that disagrees with the stored decoder
    with pytest.raises(InputError):
        decode(_forge_header(encoded[0], frames=25))
    with pytest.raises(InputError):
        decode(_forge_header(encoded[0], vertices=1000))


@settings(max_examples=1500, deadline=None)
@given(data=st.data())
def test_fuzz_mutated_streams_never_crash(encoded, data):
    stream = bytearray(encoded[0])
    n = data.draw(st.integers(1, 8))
    for _ in range(n):
        op = data.draw(st.sampled_from(["flip", "cut", "insert"]))
        if op == "flip" and stream:
            i = data.draw(st.integers(0, len(stream) - 1))
            stream[i] ^= data.draw(st.integers(1, 255))
        elif op == "cut" and len(stream) > 1:
            i = data.draw(st.integers(0, len(stream) - 1))
            del stream[i : i + data.draw(st.integers(1, 64))]
        else:
            i = data.draw(st.integers(0, len(stream)))
            stream[i:i] = data.draw(st.binary(min_size=1, max_size=16))
    try:
        decode(bytes(stream))
    except InputError:
        pass


def test_animation_io(tmp_path, small_anim):
    save_animation(tmp_path / "a.npz", small_anim)
    b = load_animation(tmp_path / "a.npz")
    assert np.array_equal(b.vertices, small_anim.vertices) and b.fps == 15.0
    save_animation(tmp_path / "frames", Animation(small_anim.faces, small_anim.vertices[:3]))
    c = load_animation(tmp_path / "frames")
    assert c.n_frames == 3
    np.savez(tmp_path / "bad.npz", faces=small_anim.faces)
    with pytest.raises(InputError, match="vertices"):
        load_animation(tmp_path / "bad.npz")


def test_cli_compress_decompress_info(tmp_path, small_anim):
    import subprocess
    import sys

    save_animation(tmp_path / "a.npz", small_anim)
    run = lambda *a: subprocess.run([sys.executable, "-m", "pano4d.cli", *a], capture_output=True, text=True)  # noqa: E731
    r = run("compress", str(tmp_path / "a.npz"), "--out", str(tmp_path / "a.p4d"), "--code-size", "6",
            "--iterations", "100")
    assert r.returncode == 0, r.stderr
    r = run("info", str(tmp_path / "a.p4d"))
    assert r.returncode == 0 and "bpvf" in r.stdout and "frames       24" in r.stdout
    r = run("decompress", str(tmp_path / "a.p4d"), "--out", str(tmp_path / "b.npz"), "--frames", "2:5")
    assert r.returncode == 0, r.stderr
    assert np.load(tmp_path / "b.npz")["vertices"].shape[0] == 3
    (tmp_path / "junk.p4d").write_bytes(b"hello world")
    r = run("decompress", str(tmp_path / "junk.p4d"), "--out", str(tmp_path / "c.npz"))
    assert r.returncode == 2 and "junk.p4d: not a pano4d .p4d file" in r.stderr and "Traceback" not in r.stderr
    assert not (tmp_path / "c.npz").exists()


# ---------------------------------------------------------------- code prediction

def test_parallelogram_prediction_round_trip_and_linear_fields(small_anim):
    """Residuals invert exactly (also with unreferenced vertices and a non-manifold fan),
    and a field linear in position is predicted far better than by deltas along the order."""
    from pano4d.codec.predict import Predictor

    faces = np.asarray(small_anim.faces, np.int64)
    verts = small_anim.vertices[0].astype(np.float64)
    v = len(verts)
    # extra: two unreferenced vertices and a third face on an existing edge (non-manifold)
    faces_x = np.vstack([faces, [[faces[0, 0], faces[0, 1], v]]])
    pred = Predictor.from_faces(faces_x, v + 2)
    rng = np.random.default_rng(0)
    q = rng.integers(0, 2**12, size=(v + 2, 5))
    assert np.array_equal(pred.reconstruct(pred.residuals(q, 2**12), 2**12), q)
    # smooth field: quantised linear function of position
    lin = np.round((verts - verts.min(0)) @ np.array([[300.0, -120.0], [50.0, 400.0], [-80.0, 250.0]]) * 10).astype(np.int64)
    lin -= lin.min(0)
    pred = Predictor.from_faces(faces, v)
    hi = int(lin.max())
    r = pred.residuals(lin, hi)
    assert np.array_equal(pred.reconstruct(r, hi), lin)
    deltas = np.diff(lin, axis=0, prepend=0)
    assert np.abs(r).mean() < 0.5 * np.abs(deltas).mean()
    with pytest.raises(ValueError):
        pred.residuals(lin[:-1], hi)


def test_row_scales_isolate_a_spiky_row():
    import torch

    from pano4d.codec.autoencoder import fake_quant_sym
    from pano4d.codec.layout import row_scales

    w = np.full((2, 3, 50), 0.01)
    w[0, 0, 7] = 5.0  # one spike
    s = row_scales(w, 8)
    assert s.shape == (2, 3)
    assert np.isclose(s[0, 0], 5.0 / 127, rtol=1e-6) and np.isclose(s[1, 2], 0.01 / 127, rtol=1e-6)
    fq = fake_quant_sym(torch.from_numpy(w).float(), 8).numpy()
    assert np.allclose(fq[1], w[1], rtol=1e-2)  # other rows keep their precision


def test_planner_code_sizes_match_the_exact_entropy(small_anim):
    """The planner's per-column sizes equal the exact residual entropy (narrow columns) and
    grow by one bit per entry and step halving in the high-rate regime."""
    from pano4d.codec.predict import Predictor
    from pano4d.codec.rate import _CodeSizes, _column_bits
    from pano4d.codec.rate import entropy_bytes as _entropy_bytes

    rng = np.random.default_rng(0)
    r = rng.integers(-50, 50, size=(500, 4)) * np.array([1, 3, 100, 2000])
    ref = [-(c * np.log2(c / 500)).sum() for c in (np.unique(col, return_counts=True)[1] for col in r.T)]
    np.testing.assert_allclose(_column_bits(r), ref, rtol=1e-9)
    v = small_anim.n_vertices
    pred = Predictor.from_faces(small_anim.faces, v)
    x = small_anim.vertices.transpose(1, 0, 2).reshape(v, -1).astype(np.float64)
    proj = (x - x.mean(0)) @ np.linalg.svd(x - x.mean(0), full_matrices=False)[2][:6].T
    lo = proj.min(0)
    width = float((proj.max(0) - lo).max())
    sizes = _CodeSizes(proj, lo, pred)
    for q in (8, 12):
        step = width / (2**q - 1)
        exact = _entropy_bytes(np.round((proj[:, :6] - lo[:6]) / step).astype(np.int64), pred, 2**q)
        assert sizes.bits(width, q, 6).sum() / 8 == pytest.approx(exact, rel=1e-9)
    b20, b21 = sizes.bits(width, 20, 6), sizes.bits(width, 21, 6)
    wide = sizes.wide[(width, 20)]
    assert wide.any() and np.allclose(b21[wide] - b20[wide], v)


def test_forged_sections_with_valid_crcs_are_refused():
    """A section rewritten with its CRC recomputed (no checksum can tell) but holding a NaN
    offset, a zero scale or NaN code ranges is refused, not decoded to NaN positions."""
    import trimesh

    from pano4d.codec import EncodeOptions, encode
    from pano4d.codec.container import _HEADER, _SECTION

    m = trimesh.creation.icosphere(subdivisions=2)
    v = np.asarray(m.vertices)
    anim = Animation(np.asarray(m.faces), np.stack([v * (1 + 0.1 * t) for t in range(4)]).astype(np.float32), 30.0)
    stream, _ = encode(anim, EncodeOptions(code_size=4, iterations=20, finetune_iterations=5))
    decode(stream)
    pos = 8 + _HEADER.size + 4
    where = {}
    while pos < len(stream):
        tag, length, _ = _SECTION.unpack_from(stream, pos)
        where[tag] = pos
        pos += _SECTION.size + length

    def forge(tag: bytes, offset: int, value: bytes) -> bytes:
        a = where[tag]
        (length,) = struct.unpack_from("<I", stream, a + 4)
        buf = bytearray(stream)
        b = a + _SECTION.size
        buf[b + offset : b + offset + len(value)] = value
        struct.pack_into("<I", buf, a + 8, zlib.crc32(bytes(buf[b : b + length])))
        return bytes(buf)

    for bad in (forge(b"NORM", 0, struct.pack("<f", float("nan"))), forge(b"NORM", 12, struct.pack("<f", 0.0)),
                forge(b"CODE", 0, struct.pack("<f", float("inf")))):
        with pytest.raises(InputError, match="corrupt"):
            decode(bad)
