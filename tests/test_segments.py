"""Segments: where one reference cannot serve (an object appears half-way), the split rule,
the version-4 stream of several meshes, and the outputs that play across the boundary."""

from __future__ import annotations

import dataclasses
import struct
import zlib

import numpy as np
import pytest
import trimesh

from pano4d.codec import Animation, EncodeOptions, decode, decode_segments, encode, pack_segments, segments_of
from pano4d.errors import InputError
from pano4d.track import failing_runs

BALL_FROM = 3  # frames 3.. hold a ball the first frames lack
N_FRAMES = 6


def _anim(sub: int, n: int) -> Animation:
    m = trimesh.creation.icosphere(subdivisions=sub)
    v = np.asarray(m.vertices, np.float32)
    t = np.arange(n, dtype=np.float32)[:, None, None]
    return Animation(np.asarray(m.faces), v[None] * (1 + 0.1 * np.sin(t / 3.0 + v[None, :, :1])), 30.0)


@pytest.fixture(scope="module")
def two_streams():
    a1, a2 = _anim(2, 5), _anim(3, 7)
    s1, _ = encode(a1, EncodeOptions(code_size=4, iterations=60))
    s2, _ = encode(a2, EncodeOptions(code_size=4, iterations=60))
    return (a1, s1), (a2, s2), pack_segments([s1, s2], 30.0)


def test_failing_runs_join_short_gaps_and_drop_short_runs():
    f = np.zeros(30, bool)
    f[[2]] = True  # one frame alone: no split
    f[10:14] = True
    f[15:20] = True  # a one-frame gap inside a failure: one run
    f[26:28] = True  # too short
    assert failing_runs(f, 3) == [(10, 20)]
    assert failing_runs(f, 1) == [(2, 3), (10, 14), (15, 20), (26, 28)]
    assert failing_runs(np.zeros(5, bool), 3) == []


def test_a_stream_of_two_segments_decodes_each_with_its_own_mesh(two_streams):
    (a1, s1), (a2, s2), st = two_streams
    assert int.from_bytes(st[4:6], "little") == 4 and len(st) > len(s1) + len(s2)
    assert [(s.start, s.frames) for s in segments_of(st)] == [(0, 5), (5, 7)]
    assert segments_of(s1)[0].data == s1 and pack_segments([s1], 30.0) == s1  # one segment: version 3, as before
    ds = decode_segments(st)
    assert [(d.frames, d.segment, d.animation.n_vertices) for d in ds] == [((0, 5), 0, 162), ((5, 12), 1, 642)]
    np.testing.assert_array_equal(ds[1].animation.vertices, decode(s2).animation.vertices)
    np.testing.assert_array_equal(ds[0].animation.faces, decode(s1).animation.faces)
    # a range inside one segment decodes with decode(); one across the boundary asks for decode_segments
    d = decode(st, (6, 9))
    assert d.frames == (6, 9) and d.segment == 1
    np.testing.assert_array_equal(d.animation.vertices, decode(s2, (1, 4)).animation.vertices)
    with pytest.raises(InputError, match="span several"):
        decode(st)
    assert [d.frames for d in decode_segments(st, (3, 7))] == [(3, 5), (5, 7)]


def test_damaged_segment_tables_are_refused_with_their_own_error(two_streams):
    _, (_, s2), st = two_streams
    head = 8 + 10
    table = head + 4

    def with_table(entries) -> bytes:
        t = b"".join(struct.pack("<III", *e) for e in entries)
        body = st[table + 24 + 4:]
        return st[:table] + t + struct.pack("<I", zlib.crc32(t)) + body

    bad = {
        "truncated": st[: len(st) - 10],
        "trailing": st + b"\0",
        "table crc": st[:table] + bytes([st[table] ^ 1]) + st[table + 1:],
        "gap": with_table([(0, 5, len(segments_of(st)[0].data)), (6, 7, len(s2))]),
        "frame count": with_table([(0, 4, len(segments_of(st)[0].data)), (4, 7, len(s2))]),
        "length": with_table([(0, 5, len(segments_of(st)[0].data) + 3), (5, 7, len(s2) - 3)]),
        "one segment": st[:8] + struct.pack("<HIf", 1, 12, 30.0) + st[head:],
    }
    for name, data in bad.items():
        with pytest.raises(InputError):
            decode_segments(data)
        with pytest.raises(InputError):
            segments_of(data)
        assert name


def test_exports_of_two_segments_play_across_the_boundary(two_streams, tmp_path):
    import pygltflib

    from pano4d.io import load_mesh
    from pano4d.io.export import export_segments, load_pc2

    ds = decode_segments(two_streams[2])
    parts = [(d.frames[0], d.animation, 0, None, None) for d in ds]
    glb = export_segments(parts, "glb", tmp_path / "s.glb")
    g = pygltflib.GLTF2().load(str(glb))
    assert len(g.nodes) == 2 and len(g.meshes) == 2 and g.nodes[1].scale == [0.0, 0.0, 0.0]
    a = g.animations[0]
    paths = sorted((c.target.node, c.target.path) for c in a.channels)
    assert paths == [(0, "scale"), (0, "weights"), (1, "scale"), (1, "weights")]
    blob = g.binary_blob()

    def acc(i: int) -> np.ndarray:
        x = g.accessors[i]
        v = g.bufferViews[x.bufferView]
        n = {"SCALAR": 1, "VEC3": 3}[x.type]
        return np.frombuffer(blob, np.float32, x.count * n, v.byteOffset).reshape(x.count, n)

    for c in a.channels:
        s = a.samplers[c.sampler]
        t = acc(s.input)[:, 0] * 30.0
        if c.target.path == "scale":  # node 1 appears at frame 5, node 0 leaves then
            assert s.interpolation == "STEP"
            shown = acc(s.output)[:, 0]
            assert (list(np.rint(t)), list(shown)) == (([0, 5], [1, 0]) if c.target.node == 0 else ([0, 5], [0, 1]))
        else:  # the weights' keys at the node's own frames
            assert list(np.rint(t)) == (list(range(5)) if c.target.node == 0 else list(range(5, 12)))
    export_segments(parts, "obj-seq", tmp_path / "obj")
    assert len(list((tmp_path / "obj").glob("*.obj"))) == 12
    assert len(load_mesh(tmp_path / "obj" / "frame_0004.obj").vertices) == 162
    assert len(load_mesh(tmp_path / "obj" / "frame_0005.obj").vertices) == 642
    export_segments(parts, "pc2", tmp_path / "s.pc2")
    (p0, start0, _), (p1, start1, _) = load_pc2(tmp_path / "s.seg0.pc2"), load_pc2(tmp_path / "s.seg1.pc2")
    assert (p0.shape, start0, p1.shape, start1) == ((5, 162, 3), 0.0, (7, 642, 3), 5.0)
    with pytest.raises(InputError, match="one mesh"):
        export_segments(parts, "meshopt-glb", tmp_path / "s.meshopt.glb")


# ----------------------------------------------------------------------------- tracking


def _rigid(v: np.ndarray, k: int) -> np.ndarray:
    from scipy.spatial.transform import Rotation

    R = Rotation.from_euler("z", 3.0 * k, degrees=True).as_matrix()
    c = v.mean(0)
    return (v - c) @ R.T + c + np.array([0.01 * k, 0.005 * k, 0.0])


@pytest.fixture(scope="module")
def ball_frames(small_body):
    """A small body moving rigidly; from frame 3 on, a 10 cm ball floats before it."""
    v, f = small_body
    ball = trimesh.creation.icosphere(subdivisions=3, radius=0.1)
    frames = []
    for k in range(N_FRAMES):
        vv = _rigid(v, k)
        if k >= BALL_FROM:
            bv = np.asarray(ball.vertices) + vv.mean(0) + np.array([0.0, -0.35, 0.1])
            frames.append((np.concatenate([vv, bv]), np.concatenate([f, np.asarray(ball.faces) + len(v)])))
        else:
            frames.append((vv, f))
    return frames


@pytest.mark.slow
def test_an_object_appearing_half_way_gets_its_own_segment_and_is_covered(ball_frames, tmp_path):
    from pano4d.eval.visible import coverage
    from pano4d.match import Matcher
    from pano4d.track import SegmentSettings, TrackSettings, load_segments, save_segments, track, track_segments

    m = Matcher(None, device="cpu")
    st = dataclasses.replace(TrackSettings(), segments=SegmentSettings(min_frames=2))
    segs = track_segments(ball_frames, m, settings=st, fps=10.0, work=tmp_path / "work")
    assert [(s.start, s.stop) for s in segs] == [(0, BALL_FROM), (BALL_FROM, N_FRAMES)]
    assert segs[0].reference < BALL_FROM <= segs[1].reference
    # the ball is in the new reference: its scan's vertices, the ball's last among them
    kept = segs[1].tracked.scan_vertices()
    assert kept[-1] == len(ball_frames[BALL_FROM][0]) - 1 and segs[1].tracked.n_vertices > segs[0].tracked.n_vertices
    why = segs[1].tracked.stats["segment"]
    assert why["run"] == [BALL_FROM, N_FRAMES] and why["failing_before"] == N_FRAMES - BALL_FROM
    assert why["failing_after"] == 0
    for s in segs:  # every scan covered by its segment's tracked surface (exact distances)
        for j in range(s.tracked.n_frames):
            v, f = ball_frames[s.start + j]
            far = coverage(s.tracked.vertices[j], s.tracked.faces, v, f).farthest
            assert far < 0.010, (s.start + j, far)
    # one reference for all: the ball is uncovered, ~0.3 m from the tracked body
    one = track(ball_frames, m, settings=st, fps=10.0, work=tmp_path / "work")
    assert min(r["scan_farthest_mm"] for r in one.stats["visible"][BALL_FROM:]) > 100
    # the frames that keep the first reference keep its tracking (the same work files, the same result)
    np.testing.assert_array_equal(segs[0].tracked.vertices, one.vertices[:BALL_FROM])
    save_segments(tmp_path / "t.npz", segs)
    back = load_segments(tmp_path / "t.npz")
    assert [(s.start, s.tracked.reference, s.tracked.n_vertices) for s in back] == [
        (s.start, s.tracked.reference, s.tracked.n_vertices) for s in segs]
    # without the split rule, one segment: exactly track()'s result
    off = dataclasses.replace(st, segments=SegmentSettings(enabled=False))
    (only,) = track_segments(ball_frames, m, settings=off, fps=10.0, work=tmp_path / "work")
    np.testing.assert_array_equal(only.tracked.vertices, one.vertices)


@pytest.mark.slow
def test_run_plays_a_sequence_of_two_segments_end_to_end(ball_frames, tmp_path):
    from typer.testing import CliRunner

    from pano4d.cli import app
    from pano4d.io import save_mesh
    from pano4d.io.animation import load_animation_segments
    from pano4d.pipeline import run_sequence
    from pano4d.track import SegmentSettings, TrackSettings

    scans = tmp_path / "scans"
    scans.mkdir()
    for k, (v, f) in enumerate(ball_frames):
        save_mesh(scans / f"frame_{k:04d}.ply", v, f)
    # no neighbour maps: half the per-frame stage (the split needs none; test_track.py tests them)
    st = TrackSettings()
    st = dataclasses.replace(st, frame=dataclasses.replace(st.frame, neighbour_map=False),
                             segments=SegmentSettings(min_frames=2))
    out = tmp_path / "out"
    info = run_sequence(scans, out, bpvf=40.0, fps=10.0, progress=False, iterations=200, track_settings=st)
    f = info["figures"]
    assert f["segments"] == 2 and [r["segment"] for r in info["per_frame"]] == [0] * BALL_FROM + [1] * (
        N_FRAMES - BALL_FROM)
    assert f["segment_table"][1]["start"] == BALL_FROM
    assert int.from_bytes((out / "sequence.p4d").read_bytes()[4:6], "little") == 4
    parts = load_animation_segments(out / "decoded.npz")
    assert [(a, an.n_frames) for a, an, *_ in parts] == [(0, BALL_FROM), (BALL_FROM, N_FRAMES - BALL_FROM)]
    for name in ("sequence.glb", "sequence.usdc", "sequence.seg0.pc2", "sequence.seg1.pc2", "viewer.html",
                 "report.html"):
        assert (out / name).exists(), name
    assert "Segments" in (out / "report.html").read_text()
    r = CliRunner().invoke(app, ["decompress", str(out / "sequence.p4d"), "--out", str(tmp_path / "frames")])
    assert r.exit_code == 0 and "2 segments" in r.output, r.output
    assert len(list((tmp_path / "frames").glob("*.ply"))) == N_FRAMES
    r = CliRunner().invoke(app, ["info", str(out / "sequence.p4d")])
    assert r.exit_code == 0 and "segment 1: frames 3-5" in r.output, r.output
    r = CliRunner().invoke(app, ["export", str(out / "anim.npz"), "--to", "glb", "--out", str(tmp_path / "a.glb")])
    assert r.exit_code == 0 and "in 2 segments" in r.output, r.output
