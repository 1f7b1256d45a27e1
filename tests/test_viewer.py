"""The viewer and the report in a real browser (headless Debian Chromium), and the glb in three.js'
GLTFLoader. CI (.ci/run) installs Chromium and sets PANO4D_REQUIRE_BROWSER=1, so there a missing
browser fails instead of skipping."""

from __future__ import annotations

import os
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).parent))
import browser  # noqa: E402

pytestmark = pytest.mark.skipif(not browser.available() and not os.environ.get("PANO4D_REQUIRE_BROWSER"),
                                reason="needs Debian's chromium and chromium-driver (apt-get install chromium "
                                       "chromium-driver)")

SHOTS = os.environ.get("PANO4D_SCREENSHOTS")  # folder: keep the screenshots (docs/run.md's pictures)


def test_bundle_is_vendored_with_its_licence():
    from importlib import resources

    assets = resources.files("pano4d.viz").joinpath("vendor")
    assert "MIT License" in assets.joinpath("THREE_LICENSE").read_text()
    assert "Apache License" in assets.joinpath("DRACO_LICENSE").read_text()
    assert "MIT License" in assets.joinpath("XZ_DECOMPRESS_LICENSE").read_text()
    js = assets.joinpath("viewer.bundle.js").read_text()
    assert len(js) > 300_000 and '"187"' in js  # three.js r187 itself, not a stub
    assert "pano4dCheckGLB" in js and "KHR_materials" in js  # the viewer and GLTFLoader are in it
    assert "DracoDecoderModule" in js and "xz-embedded" in js and "P4DError" in js  # and the decoders
    page = resources.files("pano4d.viz").joinpath("viewer.py").read_text()
    assert "<script src=" not in page  # the page inlines the bundle: nothing to fetch


@pytest.mark.slow
def test_viewer_plays_the_decoded_run_offline(finished_run):
    from pano4d.io.animation import load_animation

    out, info = finished_run
    page = (out / "viewer.html").read_text()
    assert "<script src=\"http" not in page and "import(" not in page.split("pano4d-data")[0]
    # the page carries the stream (base64), not decoded frames: stream * 4/3 + the constant bundle
    stream = (out / "sequence.p4d").stat().st_size
    assert len(page.encode()) < 4 / 3 * stream + 1.1e6
    decoded = load_animation(out / "decoded.npz")
    with browser.chromium() as d:
        d.get((out / "viewer.html").resolve().as_uri())  # file://, as a user double-clicks it
        browser.wait_for(d, "window.pano4dViewer && window.pano4dViewer.drawn > 2")
        assert d.execute_script("return window.pano4d.frames") == decoded.n_frames
        for n in range(decoded.n_frames):  # decoded in the page == `pano4d decompress`, within 0.1 mm
            err = np.abs(browser.page_positions(d, n) - decoded.vertices[n]).max()
            assert err < 1e-4, (n, err)
        first = browser.canvas_pixels(d).astype(np.int32)
        bg = np.array([0xF4, 0xF4, 0xF4])
        assert (np.abs(first - bg).sum(2) > 30).mean() > 0.02, "the canvas shows no body"
        assert first.std() > 5
        if SHOTS:
            d.save_screenshot(str(Path(SHOTS) / "viewer.png"))
        n = d.execute_script("return window.pano4dViewer.nFrames")
        assert n == info["figures"]["frames"]
        d.execute_script("const s = document.getElementById('frame'); s.value = String(s.max);"
                         "s.dispatchEvent(new Event('input'));")
        browser.wait_for(d, f"window.pano4dViewer.drawnFrame === {n - 1}")
        last = browser.canvas_pixels(d).astype(np.int32)
        assert np.abs(last - first).mean() > 0.05, "stepping the slider did not change the drawing"
        assert d.execute_script("return document.getElementById('label').textContent").startswith(f"frame {n} / {n}")
        # the input-scan toggle loads that frame's scan from viewer_scans/ (a classic script: works from file://)
        d.execute_script("document.getElementById('scan').click()")
        browser.wait_for(d, f"document.querySelectorAll('script[src*=\"frame_{n - 1:04d}\"]').length > 0")
        d.execute_script("document.getElementById('texture').click()")  # texture off
        d.execute_script("document.getElementById('play').click()")
        browser.wait_for(d, f"window.pano4dViewer.frame !== {n - 1}", timeout=10)
        assert d.execute_script("return window.pano4dErrors") == []
        assert browser.severe_console_messages(d) == []


@pytest.mark.slow
def test_viewer_plays_from_a_web_server(finished_run):
    out, info = finished_run
    with browser.serve(out) as url, browser.chromium() as d:
        d.get(f"{url}/viewer.html")
        browser.wait_for(d, "window.pano4dViewer && window.pano4dViewer.drawn > 2")
        assert d.execute_script("return window.pano4d.error") is None
        assert d.execute_script("return window.pano4d.frames") == info["figures"]["frames"]
        assert d.execute_script("return window.pano4dErrors") == []


@pytest.mark.slow
def test_glb_opens_in_threejs_gltfloader(finished_run):
    out, info = finished_run
    with browser.serve(out) as url, browser.chromium() as d:
        d.get(f"{url}/viewer.html")
        browser.wait_for(d, "window.pano4dCheckGLB !== undefined")
        r = d.execute_async_script("const done = arguments[arguments.length - 1];"
                                   "window.pano4dCheckGLB('sequence.glb').then(done, e => done({error: String(e)}));")
    assert "error" not in r, r
    f = info["figures"]
    assert r["meshes"] == 1 and r["vertices"] == f["vertices"] and r["morphTargets"] == f["frames"]
    assert r["animations"][0]["tracks"] == 1
    assert r["animations"][0]["duration"] == pytest.approx((f["frames"] - 1) / 10.0, rel=1e-5)


@pytest.mark.slow
def test_meshopt_glb_is_smaller_and_opens_in_threejs_with_meshoptdecoder(finished_run):
    """``sequence.meshopt.glb`` (quantised, EXT_meshopt_compression) through GLTFLoader and
    MeshoptDecoder: the same mesh, targets and animation, every frame's positions within one
    quantisation step of the tracked animation, and much smaller than ``sequence.glb``."""
    import base64

    from pano4d.io.animation import load_animation
    from pano4d.io.export import MESHOPT_BITS, meshopt_vertex_order, to_y_up

    out, info = finished_run
    z = np.load(out / "anim.npz")
    anim, ref = load_animation(out / "anim.npz"), int(z["reference"])
    plain, small = (out / "sequence.glb").stat().st_size, (out / "sequence.meshopt.glb").stat().st_size
    assert small * 2.5 < plain, (plain, small)  # bench/exports.py measures the ratio on a 40-frame take
    V = to_y_up(anim.vertices, "z")
    order = meshopt_vertex_order(V[ref])
    step = (V.reshape(-1, 3).max(0) - V.reshape(-1, 3).min(0)).max() / (2 ** (MESHOPT_BITS - 1) - 1)
    with browser.serve(out) as url, browser.chromium() as d:
        d.get(f"{url}/viewer.html")
        browser.wait_for(d, "window.pano4dCheckGLB !== undefined")
        for n in (0, anim.n_frames - 1):
            r = d.execute_async_script("const done = arguments[arguments.length - 1];"
                                       f"window.pano4dCheckGLB('sequence.meshopt.glb', {n})"
                                       ".then(done, e => done({error: String(e)}));")
            assert "error" not in r, r
            assert r["meshes"] == 1 and r["vertices"] == anim.n_vertices and r["morphTargets"] == anim.n_frames
            assert r["animations"][0]["tracks"] == 1
            p = np.frombuffer(base64.b64decode(r["positions"]), np.float32).reshape(-1, 3)
            err = np.abs(p - V[n][order]).max()
            assert err <= 0.6 * step + 1e-6, (n, err, step)  # half a step: positions and deltas are rounded once


@pytest.mark.slow
def test_report_opens_offline_with_its_pictures(finished_run):
    out, _ = finished_run
    with browser.chromium() as d:
        d.get((out / "report.html").resolve().as_uri())
        browser.wait_for(d, "document.readyState === 'complete'")
        imgs = d.execute_script("return Array.from(document.images).map(i => [i.alt, i.naturalWidth])")
        assert len(imgs) >= 5 and all(w > 100 for _, w in imgs), imgs  # every image decoded, none missing
        text = d.execute_script("return document.body.innerText")
        assert "Hausdorff" in text and "bpvf" in text and "Worst frame" in text
        if SHOTS:
            d.set_window_size(1000, 2400)
            d.save_screenshot(str(Path(SHOTS) / "report.png"))
        assert browser.severe_console_messages(d) == []


def test_a_hung_browser_fails_its_test_instead_of_holding_ci(monkeypatch):
    """A page that never yields (a script spinning for ever): the watchdog kills Chromium and
    the session ends in one clear failure naming the watchdog (before WebDriver's own script
    timeout, 60 s, whose error would not)."""
    browser.require()
    monkeypatch.setattr(browser, "WATCHDOG_S", 3.0)
    with pytest.raises(AssertionError, match="watchdog"):
        with browser.chromium() as drv:
            drv.execute_script("while (true) {}")


def test_report_renderer_shades_smooth_like_the_viewer():
    """render_mesh shades with area-weighted vertex normals (three.js computeVertexNormals, what
    the viewer shows): on a coarse sphere the vertex normals are radial, and its picture is
    nearer a fine sphere's than the facets of face normals (smooth=False) are; a collapsed
    triangle changes no normal."""
    import trimesh

    from pano4d.ops.normals import mesh_normals
    from pano4d.viz.render import render_mesh

    s = trimesh.creation.icosphere(subdivisions=2, radius=0.5)
    vn = mesh_normals(s.vertices, s.faces)[1]
    radial = s.vertices / np.linalg.norm(s.vertices, axis=1, keepdims=True)
    assert np.allclose(np.linalg.norm(vn, axis=1), 1) and np.einsum("ij,ij->i", vn, radial).min() > 0.995

    box = (np.full(3, -0.5), np.full(3, 0.5))
    fine = trimesh.creation.icosphere(subdivisions=6, radius=0.5)  # the sphere itself, near enough
    truth = render_mesh(fine.vertices, fine.faces, 120, 120, bounds=box).astype(float)

    def off(smooth: bool) -> float:
        img = render_mesh(s.vertices, s.faces, 120, 120, bounds=box, smooth=smooth).astype(float)
        both = (truth.mean(-1) < 250) & (img.mean(-1) < 250)
        return float(np.abs(img - truth).mean(-1)[both].mean())

    assert off(True) < 0.5 * off(False)  # measured 2.2 against 5.6 grey levels
    faces = np.vstack([s.faces, [[0, 0, 1]]])  # a collapsed triangle, as coarse codes make
    assert np.array_equal(mesh_normals(s.vertices, faces)[1], vn)
