"""``viewer.html``: a page that plays a ``.p4d`` stream in the browser, decoding it in the page.

The page inlines the committed bundle ``vendor/viewer.bundle.js`` and the stream itself
(base64). The bundle holds three.js 0.187.0, Draco's WebAssembly decoder (from three.js'
examples), xz-embedded's WebAssembly LZMA decoder (npm ``xz-decompress``) and pano4d's own
decoder (``viz/web/p4d.js``: the container, the code predictor, the weights and the
autoencoder's forward pass; the per-frame layer in WebAssembly SIMD, ``viz/web/frame.wat``);
licences in ``vendor/``; rebuilt by ``viz/web/build.sh``. The page is therefore the stream
(4/3 of it, base64) plus a constant of about 1 MB, whatever the number of frames
(``docs/benchmarks/viewer.md``). The input scans, for the comparison toggle, go into
``viewer_scans/`` beside the page as small classic scripts, loaded on demand: browsers let a
page opened from ``file://`` load scripts from its folder but not ``fetch`` files.
"""

from __future__ import annotations

import base64
import html
import json
import os
from collections.abc import Iterable, Sequence
from importlib import resources
from pathlib import Path

import numpy as np

from pano4d._atomic import atomic_path

SCAN_FOLDER = "viewer_scans"


def _b64(a: np.ndarray) -> str:
    return base64.b64encode(np.ascontiguousarray(a).tobytes()).decode("ascii")


def quantise16(points: np.ndarray) -> tuple[np.ndarray, list[float], list[float]]:
    """``points (..., 3)`` -> ``(q uint16 (..., 3), origin (3,), step (3,))`` with
    ``points ~ origin + q * step`` (error at most ``step / 2``)."""
    p = np.asarray(points, np.float64).reshape(-1, 3)
    lo, hi = p.min(0), p.max(0)
    step = np.maximum(hi - lo, 1e-9) / 65535.0
    q = np.rint((np.asarray(points, np.float64) - lo) / step).clip(0, 65535).astype("<u2")
    return q, lo.tolist(), step.tolist()


def _bundle() -> str:
    return resources.files("pano4d.viz").joinpath("vendor/viewer.bundle.js").read_text(encoding="utf-8")


PAGE = """<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>{title}</title>
<meta name="viewport" content="width=device-width, initial-scale=1">
<style>
 html, body {{ margin: 0; height: 100%; font: 14px system-ui, sans-serif; background: #f4f4f4; }}
 #bar {{ position: fixed; left: 0; right: 0; bottom: 0; padding: 8px 12px; background: rgba(255,255,255,.92);
        display: flex; gap: 14px; align-items: center; border-top: 1px solid #ddd; }}
 #frame {{ flex: 1; }} #fps {{ width: 4em; }}
 #view {{ width: 100%; height: calc(100% - 46px); display: block; }}
 #title {{ position: fixed; top: 8px; left: 12px; color: #333; }}
</style></head><body>
<canvas id="view"></canvas>
<div id="title">{title}</div>
<div id="bar">
 <button id="play">play</button>
 <input id="frame" type="range" min="0" max="0" value="0" step="1" aria-label="frame">
 <span id="label"></span>
 <label>fps <input id="fps" type="number" min="1" max="120" step="1"></label>
 <label id="captured-label" style="display:none"><input id="captured" type="checkbox" checked> captured colour</label>
 <label><input id="texture" type="checkbox" checked> correspondence texture</label>
 <label><input id="scan" type="checkbox"{scan_disabled}> input scan beside it</label>
</div>
<div id="message" role="alert" style="display:none; position:fixed; top:40px; left:12px; right:12px; padding:12px;
 background:#fde8e8; color:#8a1c1c; border:1px solid #e0a0a0"></div>
<script id="pano4d-data" type="application/json">{data}</script>
<script id="pano4d-stream" type="application/octet-stream">{stream}</script>
<script>{bundle}</script>
</body></html>
"""


def write_viewer(path: str | os.PathLike[str], stream: bytes, names: Sequence[str] | None = None,
                 scans: Iterable[tuple[np.ndarray, ...]] | None = None, up: str = "z",
                 title: str = "pano4d", reference: int = 0, references: Sequence[int] | None = None) -> Path:
    """Write ``viewer.html`` (and ``viewer_scans/`` when ``scans`` are given).

    Parameters
    ----------
    path
        The page to write.
    stream
        The ``.p4d`` file's bytes (``docs/format.md``); the page decodes it.
    names
        ``N`` frame names shown under the slider.
    scans
        ``N`` input scans ``(vertices (V_n, 3), faces (F_n, 3)[, colors (V_n, 3) in [0, 1]])``
        (any iterable: each is written to its file and not kept),
        metres, for the comparison toggle (shown in their own colours when given).
    up
        ``"z"`` or ``"y"``.
    title
        Page title.
    reference
        The reference frame: its positions colour the correspondence texture
        (:func:`~pano4d.viz.track.reference_texture`, computed in the page).
    references
        A stream in segments: each segment's reference frame (sequence index), whose positions
        colour that segment's correspondence texture.

    Returns
    -------
    The page's path. Everything it needs is inline or in ``viewer_scans/`` beside it.
    """
    p = Path(path)
    scan_files = None
    if scans is not None:
        d = p.parent / SCAN_FOLDER
        d.mkdir(parents=True, exist_ok=True)
        scan_files = []
        for n, scan in enumerate(scans):
            sv, sf = scan[0], scan[1]
            sq, so, ss = quantise16(sv)
            rel = f"{SCAN_FOLDER}/frame_{n:04d}.js"
            item = {"vertices": _b64(sq), "faces": _b64(np.asarray(sf, "<u4")), "origin": so, "step": ss}
            if len(scan) > 2 and scan[2] is not None:
                item["colors"] = _b64(np.clip(np.rint(np.asarray(scan[2]) * 255), 0, 255).astype(np.uint8))
            body = json.dumps(item)
            with atomic_path(p.parent / rel) as tmp:
                tmp.write_text(f"window.pano4dScan({n}, {body});\n", encoding="utf-8")
            scan_files.append(rel)
    data = {"title": title, "up": up, "reference": int(reference),
            "names": list(names) if names is not None else None, "scans": scan_files}
    if references is not None:
        data["references"] = [int(r) for r in references]
    page = PAGE.format(title=html.escape(title), data=json.dumps(data).replace("</", "<\\/"),
                       stream=base64.b64encode(bytes(stream)).decode("ascii"),
                       bundle=_bundle().replace("</script", "<\\/script"),
                       scan_disabled="" if scan_files else " disabled")
    with atomic_path(p) as tmp:
        tmp.write_text(page, encoding="utf-8")
    return p
