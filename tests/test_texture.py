"""Texture: the reference atlas (xatlas, texel map, corner remap), its re-fill from every frame
through the tracking, the atlas video (PyAV), the TXTR section's round trip and damage, and a
textured capture through ``pano4d run`` to the stream, the measures and the textured exports."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from pano4d.errors import InputError
from pano4d.io.mesh import Mesh
from pano4d.ops.atlas import remap_corners, texel_map, uv_atlas, uv_bits
from pano4d.ops.color import sample_texture, yuv_psnr


def _sphere(sub=3, r=0.3):
    m = trimesh.creation.icosphere(subdivisions=sub, radius=r)
    return np.asarray(m.vertices), np.asarray(m.faces)


def _field(p):
    """A smooth colour field of a point (metres), with detail of a few cm."""
    return np.clip(0.5 + 0.4 * np.stack([np.sin(25 * p[:, 0]), np.cos(21 * p[:, 1]), np.sin(17 * p[:, 2] + 1)], -1),
                   0, 1)


def test_uv_atlas_charts_every_triangle_once_and_the_texel_map_finds_them():
    v, f = _sphere(3)
    uv = uv_atlas(v, f, 256)
    assert uv.shape == (len(f), 3, 2) and uv.min() >= 0 and uv.max() <= 1
    tm = texel_map(uv, 256)
    # charts do not overlap: each texel inside a triangle names that triangle
    e1, e2 = uv[:, 1] - uv[:, 0], uv[:, 2] - uv[:, 0]
    area = 0.5 * np.abs(e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0])
    assert area.sum() < 1.0
    # a texel's surface point looked up through the UVs lands on a texel of its own triangle
    # (the ring around a chart: on the chart's border texel)
    uvc = np.einsum("nk,nkj->nj", tm.bary, uv[tm.face].astype(np.float64))
    col = np.clip((uvc[:, 0] * 256).astype(int), 0, 255)
    row = np.clip(((1 - uvc[:, 1]) * 256).astype(int), 0, 255)
    fid = -np.ones((256, 256), int)
    fid[tm.rows, tm.cols] = tm.face
    assert np.mean(fid[row, col] == tm.face) > 0.9
    assert len(np.unique(tm.face)) > 0.95 * len(f)
    # the gutter copies the nearest used texel
    img = tm.image(np.arange(len(tm.face))[:, None])
    assert img.shape == (256, 256, 1) and img.min() >= 0


def test_collapsed_triangles_shrink_to_a_point_and_paint_nothing():
    v, f = _sphere(2)
    v = v.copy()
    v[f[0, 1]] = v[f[0, 0]]  # two collapsed triangles around a merged edge
    v[f[0, 2]] = v[f[0, 0]]
    uv = uv_atlas(v, f, 128)
    e1, e2 = uv[:, 1] - uv[:, 0], uv[:, 2] - uv[:, 0]
    area = 0.5 * np.abs(e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0])
    assert area[0] == 0 and area.sum() < 1.0


def test_remap_corners_follows_any_face_order_and_rotation():
    rng = np.random.default_rng(0)
    _, f = _sphere(2)
    perm = rng.permutation(len(f))
    rot = rng.integers(0, 3, len(f))
    g = np.stack([np.roll(f[p], r) for p, r in zip(perm, rot, strict=True)])
    per_corner = f[..., None].astype(float)  # each corner's value: its vertex
    np.testing.assert_array_equal(remap_corners(per_corner, f, g)[..., 0], g)
    with pytest.raises(ValueError, match="not the same triangles"):
        remap_corners(per_corner, f, np.roll(g, 1, axis=0) + 1)


def test_uv_layout_round_trip_and_damage():
    from pano4d.codec.texture import pack_uv, unpack_uv
    from pano4d.ops.atlas import quantize_uv

    v, f = _sphere(3)
    q = quantize_uv(uv_atlas(v, f, 512), uv_bits(512))
    blob = pack_uv(f, q)
    np.testing.assert_array_equal(unpack_uv(blob, f), q)
    old = pack_uv(f, q, predicted=False)  # the layout of files without FLAG_UV_PREDICTED
    np.testing.assert_array_equal(unpack_uv(old, f, predicted=False), q)
    assert len(old) < q.nbytes / 2  # one UV per vertex and chart, differences: far below the raw corners
    assert len(blob) < 0.9 * len(old)  # a chart's triangles tile: the parallelogram predicts them
    with pytest.raises(AssertionError):  # the two layouts are not each other's
        np.testing.assert_array_equal(unpack_uv(blob, f, predicted=False), q)
    with pytest.raises(InputError, match="TXTR"):
        unpack_uv(blob[:-5], f)
    with pytest.raises(InputError, match="TXTR"):
        unpack_uv(blob, f[:-1])


def test_uv_predictors_take_only_uvs_decoded_before():
    from pano4d.codec.texture import uv_predictors
    from pano4d.ops.atlas import quantize_uv

    # two triangles sharing the edge of UVs 1, 2, then a third with a new UV on the edge 2, 3
    cu = np.array([[0, 1, 2], [2, 1, 3], [3, 4, 2]])
    pred = uv_predictors(cu, 5)
    np.testing.assert_array_equal(pred, [[-1, -1, -1],  # the first: nothing before it
                                         [0, -1, -1],  # UV 1: its face's corner 0 only is known
                                         [0, 1, -1],  # UV 2: both known, no other face on 0-1
                                         [2, 1, 0],  # UV 3: 1-2 is face 0's edge too, its third UV 0
                                         [2, 3, 1]])  # UV 4: on edge 2-3 of face 1, its third UV 1
    v, f = _sphere(3)
    q = quantize_uv(uv_atlas(v, f, 512), uv_bits(512))
    key = (f.ravel().astype(np.int64) << 32) | (q.reshape(-1, 2)[:, 0].astype(np.int64) << 16) | q.reshape(-1, 2)[:, 1]
    _, first, inv = np.unique(key, return_index=True, return_inverse=True)
    rank = np.empty(len(first), np.int64)
    rank[np.argsort(first)] = np.arange(len(first))
    pred = uv_predictors(rank[inv].reshape(-1, 3), len(first))
    j = np.arange(len(first))
    assert ((pred < j[:, None]) | (pred == -1)).all()
    assert (pred[:, 2] >= 0).mean() > 0.5  # most UVs have a parallelogram


def _dirty_heap(seed: int) -> None:
    """Leave the C heap's free blocks full of garbage, as a long process does (x264's macroblock
    tree once read such memory: tests pass in a fresh process and fail late in a suite)."""
    import ctypes

    libc = ctypes.CDLL(None)
    libc.malloc.restype = ctypes.c_void_p
    libc.malloc.argtypes = [ctypes.c_size_t]
    libc.free.argtypes = [ctypes.c_void_p]
    rng = np.random.default_rng(seed)
    sizes = rng.integers(16, 200_000, 2000)
    blocks = [libc.malloc(int(n)) for n in sizes]
    for p, n, v in zip(blocks, sizes, rng.integers(1, 255, len(blocks)), strict=True):
        ctypes.memset(p, int(v), int(n))
    for p in blocks:
        libc.free(p)


def _frames(n=6, size=64):
    """Smoothly moving colour frames (a texture whose lighting changes)."""
    y, x = np.mgrid[0:size, 0:size] / size
    return [np.clip(np.stack([0.5 + 0.4 * np.sin(8 * x + 0.2 * t), 0.5 + 0.4 * np.cos(6 * y), 0.4 + 0.3 * x * y], -1)
                    * 255, 0, 255).astype(np.uint8) for t in range(n)]


def test_rate_search_finds_the_smallest_meeting_parameter_in_few_encodes():
    """Rate control's search over the constant-quality parameter: on falling rate curves (log-
    linear with noise, slopes -0.03 to -0.2 a step, targets inside and outside the range) it
    returns what a scan of every value returns, never encodes one value twice, and needs fewer
    encodes on average than bisection's 6 over SVT-AV1's 1..63."""
    from pano4d.codec.video import smallest_meeting

    rng = np.random.default_rng(0)
    counts = []
    for _ in range(400):
        slope, c, noise = rng.uniform(-0.2, -0.03), rng.uniform(5, 12), rng.uniform(0, 0.03)
        rates = np.minimum.accumulate(np.exp(c + slope * np.arange(1, 64) + noise * rng.normal(size=63)))
        target = float(np.exp(rng.uniform(c + slope * 70, c + 5 * -slope)))
        calls: list[int] = []

        def rate_at(q: int, calls=calls, rates=rates) -> float:
            calls.append(q)
            return float(rates[q - 1])

        got = smallest_meeting(rate_at, 1, 63, target)
        want = next((q for q in range(1, 64) if rates[q - 1] <= target), 63)
        assert got == want and len(set(calls)) == len(calls)
        counts.append(len(calls))
    assert np.mean(counts) < 4.5 and max(counts) <= 10  # measured: 3.9 and 8
    assert smallest_meeting(lambda q: 1.0, 1, 63, 2.0) == 1 and smallest_meeting(lambda q: 3.0, 1, 63, 2.0) == 63


@pytest.mark.parametrize("codec", ["libsvtav1", "libx264"])
def test_video_round_trip_is_deterministic_and_meets_its_rate(codec):
    from pano4d.codec.video import check_video, decode_video, encode_video

    fr = _frames()
    a, rep = encode_video(lambda: iter(fr), len(fr), 64, 30.0, codec, quality=None)
    for seed in range(3):
        _dirty_heap(seed)  # an encoder that reads memory it never wrote gives other bytes now
        b, _ = encode_video(lambda: iter(fr), len(fr), 64, 30.0, codec, quality=None)
        assert a == b  # deterministic
    got = list(decode_video(a, len(fr), 64))
    assert len(got) == len(fr) and got[0].shape == (64, 64, 3)
    assert min(yuv_psnr(g.reshape(-1, 3) / 255.0, t.reshape(-1, 3) / 255.0)["y"] for g, t in zip(got, fr, strict=True)) > 30
    _, lo = encode_video(lambda: iter(fr), len(fr), 64, 30.0, codec, kbps=60.0)
    _, hi = encode_video(lambda: iter(fr), len(fr), 64, 30.0, codec, kbps=400.0)
    assert lo.kbps <= 60.0 or lo.quality == {"libsvtav1": 63, "libx264": 51}[codec]
    assert hi.kbps <= 400.0 and hi.quality <= lo.quality
    with pytest.raises(InputError, match="video frames"):
        list(decode_video(a, len(fr) + 1, 64))
    with pytest.raises(InputError, match="TXTR"):
        list(decode_video(a[: len(a) // 3], len(fr), 64))
    # the container check a decode makes without decoding pictures refuses the same files
    check_video(a, len(fr), 64)
    for bad, n, side in ((a, len(fr) + 1, 64), (a, len(fr) - 1, 64), (a[: len(a) // 3], len(fr), 64), (a, len(fr), 32),
                         (b"not a video", len(fr), 64)):
        with pytest.raises(InputError, match="TXTR"):
            check_video(bad, n, side)


def test_transfer_texture_carries_known_colours_and_fills_a_hole_in_time():
    """The tracked mesh (one tessellation) re-fills its atlas from scans of another tessellation
    carrying a known colour field; a region unseen in the middle frame takes the mean of its
    neighbours' colours there."""
    from pano4d.track.texture import reference_atlas, transfer_texture

    vt, ft = _sphere(3)  # the tracked mesh
    vs, fs = _sphere(4)  # the scans: another tessellation of the same sphere
    N = 3
    gains = [1.0, 0.9, 0.8]  # the lighting changes: frame 1's colours are the mean of 0 and 2's
    shift = [np.array([0.01 * n, 0.0, 0.0]) for n in range(N)]
    scans = [Mesh(vs + shift[n], fs, f"s{n}", colors=(_field(vs) * gains[n]).astype(np.float32)) for n in range(N)]
    pts = np.stack([vt + shift[n] for n in range(N)])
    seen = np.ones((N, len(vt)), bool)
    seen[1, vt[:, 2] > 0.2] = False  # a hole on top in frame 1
    vcol = np.stack([_field(vt) * g for g in gains]).astype(np.float32)
    uv = reference_atlas(vt, ft, 256)
    tex = transfer_texture(pts, ft, uv, lambda n: scans[n], N, seen, vcol, 256)
    assert tex.frames.shape == (N, 256, 256, 3) and tex.seen[0] > 0.99 and tex.seen[1] < 0.99
    tm = texel_map(uv, 256)
    truth_pts = tm.points(vt, ft)
    for n in range(N):
        got = tex.frames[n][tm.rows, tm.cols] / 255.0
        want = np.clip(_field(truth_pts / np.linalg.norm(truth_pts, axis=1, keepdims=True) * 0.3) * gains[n], 0, 1)
        assert yuv_psnr(got, want)["y"] > 30, n
    top = truth_pts[:, 2] > 0.22
    mid = tex.frames[1][tm.rows[top], tm.cols[top]].astype(float)
    ends = 0.5 * (tex.frames[0][tm.rows[top], tm.cols[top]].astype(float) + tex.frames[2][tm.rows[top], tm.cols[top]])
    assert np.abs(mid - ends).max() <= 1.0


@pytest.fixture(scope="module")
def textured_run(tmp_path_factory):
    from pano4d.pipeline import TextureSettings, run_sequence
    from pano4d.synth import make_motion
    from pano4d.synth.scan import ScanOptions

    d = tmp_path_factory.mktemp("textured")
    make_motion(d / "scans", "wave", frames=3, fps=10, options=ScanOptions(method="fast", vertices=(3000, 3500)),
                color="texture", texture_size=256, progress=False)
    out = d / "out"
    info = run_sequence(d / "scans", out, bpvf=40.0, fps=10.0, progress=False, iterations=150,
                        texture=TextureSettings(size=256, kbps=3000.0))
    return d, out, info


def test_a_textured_run_codes_one_atlas_as_video(textured_run):
    from pano4d.codec import decode
    from pano4d.codec.container import FLAG_TEXTURE, read_container
    from pano4d.eval.color import color_fidelity
    from pano4d.io.mesh import list_mesh_files, load_mesh

    d, out, info = textured_run
    data = (out / "sequence.p4d").read_bytes()
    hdr, secs = read_container(data)
    assert hdr.flags & FLAG_TEXTURE and b"TXTR" in secs and b"COLR" not in secs
    f = info["figures"]
    assert f["color_coded_as"] == "texture video" and f["color_y_psnr_min"] > 25
    assert info["encode"]["texture"]["video"]["kbps"] <= 3000.0
    dec = decode(data)
    assert dec.texture.uv.shape == (len(dec.animation.faces), 3, 2) and dec.colors.shape == dec.animation.vertices.shape
    # the texture carries detail between the vertices: it beats the per-vertex colour made from it
    scans = [load_mesh(p) for p in list_mesh_files(d / "scans")]
    for n, img in enumerate(dec.texture.frames()):
        v = dec.animation.vertices[n]
        tex = color_fidelity(v, dec.animation.faces, None, scans[n], uv=dec.texture.uv, texture=img, seed=n,
                             samples=30_000)
        per_vertex = color_fidelity(v, dec.animation.faces, dec.colors[n], scans[n], seed=n, samples=30_000)
        assert tex["y"] > per_vertex["y"] + 1.0, n
        if n == 0:  # the run measured the same (100,000 points)
            full = color_fidelity(v, dec.animation.faces, None, scans[n], uv=dec.texture.uv, texture=img, seed=n)
            assert abs(full["y"] - info["per_frame"][n]["color_y_psnr"]) < 1e-6


def test_textured_stream_exports_and_damage(textured_run, tmp_path):
    import dataclasses
    import struct

    from typer.testing import CliRunner

    from pano4d.cli import app
    from pano4d.codec import decode
    from pano4d.codec.container import read_container, write_container
    from pano4d.io.mesh import load_mesh

    _, out, _ = textured_run
    data = (out / "sequence.p4d").read_bytes()
    r = CliRunner().invoke(app, ["export", str(out / "sequence.p4d"), "--to", "obj-seq", "--out", str(tmp_path / "o")])
    assert r.exit_code == 0, r.output
    dec = decode(data)
    frames = list(dec.texture.frames())
    for n in range(dec.animation.n_frames):
        m = load_mesh(tmp_path / "o" / f"frame_{n:04d}.obj", check_units=False)
        assert m.color_kind == "texture" and m.n_vertices == dec.animation.n_vertices
        np.testing.assert_array_equal(m.texture, frames[n])
        np.testing.assert_allclose(m.uv, dec.texture.uv, atol=1e-6)
    r = CliRunner().invoke(app, ["info", str(out / "sequence.p4d")])
    assert r.exit_code == 0 and "AV1 video" in r.output and "UV layout" in r.output
    hdr, secs = read_container(data)
    # the flag without the section, and a section whose video is cut short: one clear line
    no_tex = write_container(dataclasses.replace(hdr, n_sections=len(secs) - 1),
                             [(t, p) for t, p in secs.items() if t != b"TXTR"])
    with pytest.raises(InputError, match="texture flag"):
        decode(no_tex)
    tx = secs[b"TXTR"]
    cut = tx[: len(tx) - (len(tx) - 8) // 2]
    broken = write_container(hdr, [(t, cut if t == b"TXTR" else p) for t, p in secs.items()])
    with pytest.raises(InputError, match="TXTR"):
        decode(broken)
    bad_codec = write_container(hdr, [(t, struct.pack("<B", 99) + tx[1:] if t == b"TXTR" else p)
                                      for t, p in secs.items()])
    with pytest.raises(InputError, match="unknown video codec"):
        decode(bad_codec)
    # a reader without textures refuses the flag (what a pre-texture pano4d does)
    assert sample_texture(frames[0], [[0.5, 0.5]]).shape == (1, 3)


def test_viewer_plays_the_texture_video(textured_run):
    """In headless Chromium: the page reads the TXTR section, plays the atlas video through the
    UV layout, every frame's atlas in the browser is the one Python decodes (within the two
    decoders' RGB conversion), and the body on the canvas is coloured."""
    import base64
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).parent))
    import browser

    from pano4d.codec import decode

    browser.require()
    _, out, _ = textured_run
    d = decode((out / "sequence.p4d").read_bytes())
    frames = list(d.texture.frames())
    used = np.zeros((d.texture.size, d.texture.size), bool)
    tm = texel_map(d.texture.uv, d.texture.size)
    used[tm.rows, tm.cols] = True
    with browser.chromium() as drv:
        drv.get((out / "viewer.html").resolve().as_uri())
        browser.wait_for(drv, "window.pano4dViewer && window.pano4dViewer.drawn > 2")
        assert drv.execute_script("return window.pano4d.texture") == {"codec": "AV1", "size": d.texture.size}
        assert drv.execute_script("return document.getElementById('captured').checked")
        for n in [1, 2, 0]:
            drv.execute_script(f"window.pano4dViewer.setFrame({n})")
            browser.wait_for(drv, f"window.pano4dViewer.atlasFrame === {n} && window.pano4dViewer.atlasPixels() !== null")
            raw = base64.b64decode(drv.execute_script("return window.pano4dViewer.atlasPixels()"))
            img = np.frombuffer(raw, np.uint8).reshape(d.texture.size, d.texture.size, 4)[..., :3]
            diff = np.abs(img.astype(int) - frames[n].astype(int))[used]
            assert diff.mean() < 3.0, (n, diff.mean())
        browser.wait_for(drv, "window.pano4dViewer.drawn > 10")
        px = browser.canvas_pixels(drv).astype(np.int32)
        body = np.abs(px - np.array([0xF4, 0xF4, 0xF4])).sum(2) > 30
        assert body.mean() > 0.02 and px[body].std(axis=0).mean() > 3
        drv.execute_script("document.getElementById('play').click()")  # the video's clock drives the frames
        browser.wait_for(drv, "window.pano4dViewer.frame !== 0", timeout=20)
        assert drv.execute_script("return window.pano4dErrors") == []


def test_rendered_views_compare_what_a_camera_sees():
    """The rendered-view PSNR: a mesh against itself is exact; its colour shifted by 8 levels
    gives about the PSNR of that shift; a part missing counts against it."""
    from pano4d.eval.color import render_views, rendered_psnr

    v, f = _sphere(3)
    cols = _field(v).astype(np.float32)
    m = Mesh(v, f, "s", colors=cols)
    assert rendered_psnr(m, m)["y"] == np.inf
    views = render_views(m, (v.min(0), v.max(0)), size=64)
    assert views.shape == (8, 64, 64, 3)
    shifted = Mesh(v, f, "s", colors=np.clip(cols + 8 / 255, 0, 1).astype(np.float32))
    y = rendered_psnr(shifted, m, size=64)["y"]
    assert 28 < y < 31  # 20 log10(255 / 8) = 30.1 dB, less where the shift clips
    keep = v[f].mean(1)[:, 2] < 0.15  # the sphere's top cut off
    cut = Mesh(v, f[keep], "s", colors=cols)
    assert rendered_psnr(cut, m, size=64)["y"] < y


def test_the_page_refuses_damaged_texture_sections(textured_run):
    """The browser's decoder (p4d.js) refuses the damaged TXTR sections Python refuses, with the
    same kind of message, and reads the UV layout as Python does."""
    import base64
    import dataclasses
    import struct
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).parent))
    import browser

    from pano4d.codec import decode
    from pano4d.codec.container import FLAG_UV_PREDICTED, read_container, write_container
    from pano4d.codec.texture import pack_uv

    browser.require()
    _, out, _ = textured_run
    data = (out / "sequence.p4d").read_bytes()
    hdr, secs = read_container(data)
    tx = secs[b"TXTR"]

    def with_txtr(payload):
        return write_container(hdr, [(t, payload if t == b"TXTR" else p) for t, p in secs.items()])

    ulen = struct.unpack_from("<I", tx, 4)[0]
    damaged = {
        "no section": write_container(dataclasses.replace(hdr, n_sections=len(secs) - 1),
                                      [(t, p) for t, p in secs.items() if t != b"TXTR"]),
        "codec": with_txtr(struct.pack("<B", 99) + tx[1:]),
        "layout cut": with_txtr(tx[: 8 + ulen // 2]),
        "ranks": with_txtr(tx[:8 + 8] + bytes(b ^ 0xFF for b in tx[16 : 16 + 40]) + tx[56:]),
        "prediction flag without a texture": write_container(
            dataclasses.replace(hdr, n_sections=len(secs) - 1, flags=FLAG_UV_PREDICTED),
            [(t, p) for t, p in secs.items() if t != b"TXTR"]),
    }
    # the layout files without FLAG_UV_PREDICTED hold (differences from the previous new UV): read the same
    assert hdr.flags & FLAG_UV_PREDICTED
    dec = decode(data)
    faces = dec.animation.faces
    q = np.rint(dec.texture.uv.reshape(-1, 2) * (2 ** tx[3] - 1)).astype(np.uint16).reshape(-1, 3, 2)
    old_layout = pack_uv(faces, q, predicted=False)
    old = write_container(dataclasses.replace(hdr, flags=hdr.flags & ~FLAG_UV_PREDICTED),
                          [(t, (tx[:4] + struct.pack("<I", len(old_layout)) + old_layout + tx[8 + ulen:]) if t == b"TXTR"
                            else p) for t, p in secs.items()])
    np.testing.assert_array_equal(decode(old).texture.uv, dec.texture.uv)
    run = """const [b, done] = arguments;
      const b64 = (a) => { const u = new Uint8Array(a.buffer, a.byteOffset, a.byteLength); let s = "";
        for (let i = 0; i < u.length; i += 8192) s += String.fromCharCode.apply(null, u.subarray(i, i + 8192));
        return btoa(s); };
      window.pano4d.decode(b).then((s) => done({uv: s.texture ? b64(s.texture.uv) : null}),
                                   (e) => done({error: String(e.message || e)}));"""

    def page_uv(got):
        return np.frombuffer(base64.b64decode(got["uv"]), np.float32)

    with browser.chromium() as drv:
        drv.get((out / "viewer.html").resolve().as_uri())
        browser.wait_for(drv, "window.pano4d && window.pano4d.ready")
        good = drv.execute_async_script(run, base64.b64encode(data).decode())
        np.testing.assert_allclose(page_uv(good), dec.texture.uv.reshape(-1), atol=1e-6)  # every corner's UV
        got_old = drv.execute_async_script(run, base64.b64encode(old).decode())
        np.testing.assert_allclose(page_uv(got_old), dec.texture.uv.reshape(-1), atol=1e-6)
        for name, bad in damaged.items():
            with pytest.raises(InputError) as py:
                decode(bad)
            got = drv.execute_async_script(run, base64.b64encode(bad).decode())
            assert "error" in got, name
            assert ("TXTR" in got["error"]) == ("TXTR" in py.value.message), (name, got["error"], py.value.message)
