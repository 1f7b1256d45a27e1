"""The viewer's JavaScript decoder (viz/web/p4d.js, in the committed bundle) against Python's, in
headless Debian Chromium: streams the tests make at several settings (code sizes and widths that
are not multiples of the SIMD width, 8- and 16-bit weights, 1- to 4-byte code planes, Draco and
LZMA connectivity, one frame), an old-version file, and damaged streams (every one refused with
a message or decoded, none hanging). CI installs Chromium (PANO4D_REQUIRE_BROWSER=1)."""

from __future__ import annotations

import base64
import os
import struct
import sys
import zlib
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).parent))
import browser  # noqa: E402

from pano4d.codec import Animation, EncodeOptions, decode, decode_segments, encode, pack_segments  # noqa: E402
from pano4d.errors import InputError  # noqa: E402

pytestmark = pytest.mark.skipif(not browser.available() and not os.environ.get("PANO4D_REQUIRE_BROWSER"),
                                reason="needs Debian's chromium and chromium-driver")

# Decode base64 streams in the page; per stream {frames, vertices, faces, positions (all frames,
# base64 float32)} or {error}; each decode raced against a 30 s timer (a hang is an outcome too:
# a decode takes well under a second here).
DECODE_ALL = """
const [streams, done] = [arguments[0], arguments[arguments.length - 1]];
const b64 = (a) => { const u = new Uint8Array(a.buffer, a.byteOffset, a.byteLength); let s = "";
  for (let i = 0; i < u.length; i += 8192) s += String.fromCharCode.apply(null, u.subarray(i, i + 8192));
  return btoa(s); };
(async () => {
  const out = [];
  for (const s of streams) {
    const t = performance.now();
    let timer;
    const hang = new Promise((r) => { timer = setTimeout(() => r({ hang: true }), 30000); });
    const r = await Promise.race([hang, window.pano4d.decode(s).then((d) => {
      // every frame's positions one after another (a stream in segments: each its segment's size)
      const concat = (get) => {
        const parts = [];
        let total = 0;
        for (let n = 0; n < d.frames; n++) { const p = get(n).slice(); parts.push(p); total += p.length; }
        const all = new Float32Array(total);
        let o = 0;
        for (const p of parts) { all.set(p, o); o += p.length; }
        return b64(all);
      };
      return { frames: d.frames, vertices: d.vertices, faces: b64(d.faces), positions: concat(d.positions),
        colors: d.colors ? concat(d.colors) : null, segments: d.segments.map((x) => [x.start, x.frames, x.vertices]),
        segmentFaces: d.segments.map((x) => b64(x.faces)) };
    }, (e) => ({ error: String(e && e.message || e), kind: e && e.name }))]);
    clearTimeout(timer);
    r.ms = performance.now() - t;
    out.push(r);
  }
  return out;
})().then(done, (e) => done([{ error: "harness: " + e }]));
"""


@pytest.fixture(scope="module")
def anims(body_model, subjects):
    from pano4d.synth import motion_poses, pose_bodies

    p, h = motion_poses("wave", 12, fps=15, seed=1)
    tr = np.zeros((12, 3))
    tr[:, 2] = h
    v = pose_bodies(subjects[0], p, translation=tr, ground=True, model=body_model).astype(np.float32)
    base = Animation(body_model.faces, v, 15.0)
    # a vertex no triangle uses: Draco refuses the mesh, the stream takes the LZMA connectivity
    lonely = Animation(body_model.faces, np.concatenate([v, v[:, :1] + 0.3], axis=1), 15.0)
    one = Animation(body_model.faces, v[:1], 15.0)
    return base, lonely, one


def _colors(anim) -> np.ndarray:
    """A colour fixed to the body (a function of frame 0's position) under a per-frame gain."""
    p = anim.vertices[0].astype(np.float64)
    c = 0.5 + 0.3 * np.stack([np.sin(p[:, 2] / 0.05), np.cos(p[:, 0] / 0.04), np.sin(p[:, 1] / 0.06)], 1)
    gain = 1 + 0.03 * np.sin(np.arange(anim.n_frames))[:, None, None]
    return np.clip(c[None] * gain, 0, 1).astype(np.float32)


def _enc(anim, colors=None, color_kw=None, **kw):
    copt = None if colors is None else EncodeOptions(iterations=80, finetune_iterations=10, device="cpu", **(color_kw or {}))
    return encode(anim, EncodeOptions(iterations=80, finetune_iterations=10, device="cpu", **kw), colors=colors,
                  color_options=copt)[0]


@pytest.fixture(scope="module")
def streams(anims):
    base, lonely, one = anims
    return {
        "default": _enc(base, code_size=8),
        "odd widths, 16-bit weights, 20-bit codes": _enc(base, code_size=5, hidden=(6, 10), q_code=20, q_weight=12,
                                                        q_linear=16),
        "coarse: 3-bit codes, 2-bit weights": _enc(base, code_size=3, hidden=(4, 4), q_code=3, q_weight=2, q_linear=4),
        "rate-controlled 4 bpvf": _enc(base, bpvf=4.0),
        "lzma connectivity": _enc(lonely, code_size=6),
        "one frame": _enc(one, code_size=4),
        "colour (version 3)": _enc(base, _colors(base), {"code_size": 5, "hidden": (6, 10)}, code_size=8),
        "colour, rate-controlled": _enc(base, _colors(base), {"bpvf": 2.0}, bpvf=4.0),
    }


@pytest.fixture(scope="module")
def segmented(streams):
    """A version-4 stream: two segments of different meshes (V and V + 1 vertices), and one with colour."""
    a, b = streams["default"], streams["lzma connectivity"]
    c = streams["colour (version 3)"]
    return {"two segments (version 4)": pack_segments([a, b], 15.0),
            "three segments with colour": pack_segments([c, streams["colour, rate-controlled"], c], 15.0)}


@pytest.fixture(scope="module")
def page(tmp_path_factory, streams):
    from pano4d.viz.viewer import write_viewer

    d = tmp_path_factory.mktemp("webdec")
    return write_viewer(d / "viewer.html", streams["default"], title="decoder test")


def _run(page, payloads: list[bytes]) -> list[dict]:
    with browser.chromium() as d:
        d.set_script_timeout(600)
        d.get(page.resolve().as_uri())
        browser.wait_for(d, "window.pano4d.ready || window.pano4d.error")
        assert d.execute_script("return window.pano4d.error") is None
        out = d.execute_async_script(DECODE_ALL, [base64.b64encode(p).decode() for p in payloads])
        assert d.execute_script("return window.pano4dErrors") == []
    return out


def test_javascript_decoder_plays_segments_like_python(page, segmented):
    """A stream in segments decodes in the page to Python's segments: each its own faces, each
    frame its segment's positions and colours (within 0.1 mm, 1/40 of an 8-bit step)."""
    names = list(segmented)
    res = _run(page, [segmented[n] for n in names])
    for name, r in zip(names, res):
        assert "error" not in r and "hang" not in r, (name, r)
        ref = decode_segments(segmented[name])
        assert r["segments"] == [[d.frames[0], d.animation.n_frames, d.animation.n_vertices] for d in ref], name
        assert r["frames"] == ref[-1].frames[1]
        for d, fb in zip(ref, r["segmentFaces"]):
            np.testing.assert_array_equal(np.frombuffer(base64.b64decode(fb), np.uint32).reshape(-1, 3), d.animation.faces)
        pos = np.frombuffer(base64.b64decode(r["positions"]), np.float32)
        want = np.concatenate([d.animation.vertices.ravel() for d in ref])
        assert pos.shape == want.shape and np.abs(pos - want).max() < 1e-4, name
        if ref[0].colors is not None:
            col = np.frombuffer(base64.b64decode(r["colors"]), np.float32)
            assert np.abs(col - np.concatenate([d.colors.ravel() for d in ref])).max() < 1e-4, name


def _forged_table(stream: bytes, i: int, new: bytes) -> bytes:
    """A version-4 stream with bytes ``i..`` of its head or segment table replaced and both CRCs recomputed."""
    b = bytearray(stream)
    b[i : i + len(new)] = new
    b[18:22] = struct.pack("<I", zlib.crc32(bytes(b[:18])))
    t = 22 + 12 * struct.unpack_from("<H", stream, 8)[0]  # where the table's CRC was
    b[t : t + 4] = struct.pack("<I", zlib.crc32(bytes(b[22:t])))
    return bytes(b)


def test_damaged_segment_tables_are_refused_as_python_refuses_them(page, segmented):
    rng = np.random.default_rng(1)
    good = segmented["two segments (version 4)"]
    cases = [good[:30], good[:-1], good + b"\0"]
    for _ in range(15):  # raw damage anywhere
        b = bytearray(good)
        b[int(rng.integers(len(b)))] ^= 1 << int(rng.integers(8))
        cases.append(bytes(b))
    for _ in range(40):  # forged heads and tables, CRCs recomputed
        i = int(rng.integers(8, 22 + 24))
        if 18 <= i < 22:
            continue
        cases.append(_forged_table(good, i, rng.integers(0, 256, int(rng.integers(1, 4)), dtype=np.uint8).tobytes()))
    res = _run(page, cases)
    refused = 0
    for i, (c, r) in enumerate(zip(cases, res)):
        assert "hang" not in r, f"case {i} hung"
        try:
            decode_segments(c)
            py_ok = True
        except InputError:
            py_ok = False
            refused += 1
        if "error" in r:
            assert r["kind"] == "P4DError", (i, r)
        assert ("error" in r) == (not py_ok), f"case {i}: Python {'decodes' if py_ok else 'refuses'} it, the page not"
    assert refused > 30


def test_javascript_decoder_matches_python(page, streams):
    """Every stream decodes in the page to Python's faces and, within 0.1 mm, its positions."""
    names = list(streams)
    res = _run(page, [streams[n] for n in names])
    for name, r in zip(names, res):
        assert "error" not in r and "hang" not in r, (name, r)
        ref = decode(streams[name]).animation
        n, v = ref.vertices.shape[:2]
        assert (r["frames"], r["vertices"]) == (n, v), name
        faces = np.frombuffer(base64.b64decode(r["faces"]), np.uint32).reshape(-1, 3)
        np.testing.assert_array_equal(faces, ref.faces, err_msg=name)
        pos = np.frombuffer(base64.b64decode(r["positions"]), np.float32).reshape(n, v, 3)
        err = np.abs(pos.astype(np.float64) - ref.vertices).max()
        assert err < 1e-4, f"{name}: {err * 1000:.4f} mm"
        ref_c = decode(streams[name]).colors
        assert (r["colors"] is None) == (ref_c is None), name
        if ref_c is not None:
            col = np.frombuffer(base64.b64decode(r["colors"]), np.float32).reshape(n, v, 3)
            assert np.abs(col - ref_c).max() < 1e-4, name  # 1/40 of an 8-bit step


def _crc_fixed(stream: bytes, pos: int, new: bytes) -> bytes:
    """``stream`` with ``new`` written at ``pos`` and the CRC of the section (or header) holding
    it recomputed: a well-formed file with wrong content, past the CRC checks."""
    b = bytearray(stream)
    b[pos : pos + len(new)] = new
    hl = struct.unpack_from("<H", b, 6)[0]
    if pos < 8 + hl:
        struct.pack_into("<I", b, 8 + hl, zlib.crc32(bytes(b[: 8 + hl])))
        return bytes(b)
    p = 8 + hl + 4
    while p < len(b):
        _, length, _ = struct.unpack_from("<4sII", b, p)
        if p + 12 <= pos < p + 12 + length:
            struct.pack_into("<I", b, p + 8, zlib.crc32(bytes(b[p + 12 : p + 12 + length])))
            break
        p += 12 + length
    return bytes(b)


def _payload_offset(stream: bytes, tag: bytes) -> int:
    hl = struct.unpack_from("<H", stream, 6)[0]
    p = 8 + hl + 4
    while p < len(stream):
        t, length, _ = struct.unpack_from("<4sII", stream, p)
        if t == tag:
            return p + 12
        p += 12 + length
    raise KeyError(tag)


def _overflowing(stream: bytes) -> bytes:
    """A well-formed stream whose scale (NORM) makes every position overflow float32."""
    return _crc_fixed(stream, _payload_offset(stream, b"NORM") + 12, struct.pack("<f", 3e38))


def test_old_and_damaged_streams_are_refused_never_hang(page, streams):
    """An old-version file, cut, flipped and forged streams: the page's decoder refuses each with
    its own error (P4DError, a message) or decodes it, never hangs, and refuses exactly the
    streams Python refuses."""
    rng = np.random.default_rng(0)
    good = streams["coarse: 3-bit codes, 2-bit weights"]
    v1 = bytearray(good)
    v1[4:6] = struct.pack("<H", 1)
    cases = [bytes(v1), b"", b"P4D\x1a", good[:40], good[:-1], good + b"\0", b"not a stream at all",
             _overflowing(good)]
    for _ in range(30):  # raw damage: bit flips and cuts (the CRCs catch them)
        b = bytearray(good)
        i = int(rng.integers(len(b)))
        b[i] ^= 1 << int(rng.integers(8))
        cases.append(bytes(b) if rng.random() < 0.7 else bytes(b[: int(rng.integers(len(b)))]))
    for _ in range(40):  # forged: random bytes at random places, CRCs recomputed
        i = int(rng.integers(8, len(good) - 4))
        cases.append(_crc_fixed(good, i, rng.integers(0, 256, int(rng.integers(1, 5)), dtype=np.uint8).tobytes()))
    colored = streams["colour (version 3)"]
    c0 = _payload_offset(colored, b"COLR")
    v2 = bytearray(colored)
    v2[4:6] = struct.pack("<H", 2)
    cases.append(_crc_fixed(bytes(v2), 4, bytes(v2[4:6])))  # a version 2 file cannot hold colour
    cases.append(_crc_fixed(colored, c0 + 22, struct.pack("<f", 3e38)))  # the colour overflows
    for _ in range(30):  # forged colour sections
        i = int(rng.integers(c0, len(colored) - 4))
        cases.append(_crc_fixed(colored, i, rng.integers(0, 256, int(rng.integers(1, 5)), dtype=np.uint8).tobytes()))
    res = _run(page, cases)
    assert len(res) == len(cases)
    assert "1" in res[0]["error"] and "version" in res[0]["error"]
    assert "overflow" in res[7]["error"]
    assert "version 2" in res[78]["error"] and "COLR" in res[78]["error"]
    assert "COLR" in res[79]["error"] and "overflow" in res[79]["error"]
    refused_py = refused_js = 0
    for i, (c, r) in enumerate(zip(cases, res)):
        assert "hang" not in r, f"case {i} hung"
        try:
            decode_segments(c)
            py_ok = True
        except InputError:
            py_ok = False
            refused_py += 1
        if "error" in r:
            refused_js += 1
            assert r["kind"] == "P4DError", (i, r)  # the decoder's own error, not a crash
        assert ("error" in r) == (not py_ok), f"case {i}: Python {'decodes' if py_ok else 'refuses'} it, the page not"
    assert refused_js == refused_py > 40


@pytest.mark.slow
def test_damaged_stream_in_the_viewer_shows_a_message(tmp_path, streams):
    """A viewer page whose stream is damaged says so on the page, and does not hang."""
    from pano4d.viz.viewer import write_viewer

    bad = bytearray(streams["default"])
    bad[len(bad) // 2] ^= 0x10
    # a cut stream is refused before any drawing; an overflowing one after its first frame (the
    # viewer draws first and checks then)
    for name, data, word in (("damaged", bytes(bad), "CRC"), ("overflow", _overflowing(streams["default"]), "overflow")):
        p = write_viewer(tmp_path / f"{name}.html", data, title=name)
        with browser.chromium() as d:
            d.get(p.resolve().as_uri())
            msg = browser.wait_for(d, "window.pano4d.error", timeout=20)
            assert word in msg
            shown = d.execute_script("const m = document.getElementById('message');"
                                     "return getComputedStyle(m).display !== 'none' ? m.textContent : ''")
            assert "cannot play this stream" in shown and word in shown
            assert d.execute_script("return window.pano4d.ready") is False
