"""Headless Debian Chromium driven by Selenium (chromium + chromium-driver from apt; .ci/run
installs them), for the viewer and report tests and for the screenshots in docs/run.md."""

from __future__ import annotations

import contextlib
import functools
import http.server
import io
import os
import shutil
import tempfile
import threading
import time
from collections.abc import Iterator
from pathlib import Path

import numpy as np

CHROMIUM = os.environ.get("PANO4D_CHROMIUM", "/usr/bin/chromium")
CHROMEDRIVER = os.environ.get("PANO4D_CHROMEDRIVER", "/usr/bin/chromedriver")

# No network (the machine has none; the pages need none) and WebGL through SwiftShader.
FLAGS = ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--window-size=1000,700")
#: a browser session longer than this is killed and its test fails (seconds): a Chromium that
#: stops answering must not hold CI for ever (one did, once, on 2026-12-22: its browser process
#: no longer answered DevTools while the renderer spun, 30 minutes into the texture-video test)
WATCHDOG_S = float(os.environ.get("PANO4D_BROWSER_WATCHDOG_S", "300"))


def available() -> bool:
    return Path(CHROMIUM).exists() and Path(CHROMEDRIVER).exists()


def require() -> None:
    """Skip the calling test without Chromium, unless ``PANO4D_REQUIRE_BROWSER`` is set (CI,
    which installs it): then its absence fails the test instead of skipping it."""
    import pytest

    if not available():
        if os.environ.get("PANO4D_REQUIRE_BROWSER"):
            raise AssertionError("Chromium is required here (PANO4D_REQUIRE_BROWSER)")
        pytest.skip("needs Debian's chromium and chromium-driver")


@contextlib.contextmanager
def chromium() -> Iterator:
    """A Selenium ``webdriver.Chrome`` on the system Chromium (never a downloaded browser)."""
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    opts = webdriver.ChromeOptions()
    opts.binary_location = CHROMIUM
    profile = tempfile.mkdtemp(prefix="pano4d-chromium-")
    for a in (*FLAGS, f"--user-data-dir={profile}"):
        opts.add_argument(a)
    opts.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    service = Service(CHROMEDRIVER)
    driver = webdriver.Chrome(service=service, options=opts)
    driver.set_page_load_timeout(120)
    driver.set_script_timeout(60)
    fired = threading.Event()

    def kill() -> None:
        import psutil

        fired.set()
        root = psutil.Process(service.process.pid)
        for p in [*root.children(recursive=True), root]:
            with contextlib.suppress(psutil.Error):
                p.kill()

    watchdog = threading.Timer(WATCHDOG_S, kill)
    watchdog.daemon = True
    watchdog.start()
    try:
        yield driver
    except Exception as e:
        if fired.is_set():
            raise AssertionError(f"Chromium did not finish within {WATCHDOG_S:.0f} s: killed by the test's watchdog "
                                 "(PANO4D_BROWSER_WATCHDOG_S)") from e
        raise
    finally:
        watchdog.cancel()
        with contextlib.suppress(Exception):
            driver.quit()
        shutil.rmtree(profile, ignore_errors=True)


@contextlib.contextmanager
def serve(folder: Path) -> Iterator[str]:
    """Serve ``folder`` on localhost; yields the base URL."""

    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args) -> None:
            pass

    srv = http.server.ThreadingHTTPServer(("127.0.0.1", 0), functools.partial(Quiet, directory=str(folder)))
    threading.Thread(target=srv.serve_forever, daemon=True).start()
    try:
        yield f"http://127.0.0.1:{srv.server_port}"
    finally:
        srv.shutdown()


def wait_for(driver, script: str, timeout: float = 30.0):
    """Poll ``return <script>`` until it is truthy; returns its value."""
    t = time.monotonic()
    while True:
        v = driver.execute_script(f"return {script}")
        if v:
            return v
        if time.monotonic() - t > timeout:
            raise TimeoutError(f"waited {timeout:.0f} s for {script}")
        time.sleep(0.1)


# window.pano4d.positions(n) out of the page: its Float32Array as base64 (a JSON list of 60k
# numbers would be slower to carry through WebDriver)
_POSITIONS = """const p = window.pano4d[arguments[1]](arguments[0]), u = new Uint8Array(p.buffer); let s = "";
for (let i = 0; i < u.length; i += 8192) s += String.fromCharCode.apply(null, u.subarray(i, i + 8192));
return btoa(s);"""


def page_positions(driver, n: int) -> np.ndarray:
    """``(V, 3) float32``: frame ``n`` as the viewer page decodes it (``window.pano4d.positions``)."""
    import base64

    return np.frombuffer(base64.b64decode(driver.execute_script(_POSITIONS, n, "positions")), np.float32).reshape(-1, 3)


def page_colors(driver, n: int) -> np.ndarray | None:
    """``(V, 3) float32`` sRGB in [0, 1]: frame ``n``'s colour as the viewer page decodes it
    (``window.pano4d.colors``), or ``None`` for a stream without colour."""
    import base64

    if driver.execute_script("return window.pano4d.colors === null"):
        return None
    return np.frombuffer(base64.b64decode(driver.execute_script(_POSITIONS, n, "colors")), np.float32).reshape(-1, 3)


def canvas_pixels(driver, element_id: str = "view") -> np.ndarray:
    """``(H, W, 3) uint8`` of what the element shows (a screenshot of it)."""
    from PIL import Image

    png = driver.find_element("id", element_id).screenshot_as_png
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB"))


def severe_console_messages(driver) -> list[str]:
    """Console errors of the page (Chromium's log), without the favicon 404 a file page gets."""
    return [m["message"] for m in driver.get_log("browser")
            if m.get("level") == "SEVERE" and "favicon" not in m["message"]]
