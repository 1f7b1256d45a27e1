"""Sizes of the glTF exports: ``sequence.glb`` (float32 morph targets) against
``sequence.meshopt.glb`` (14-bit quantised, ``EXT_meshopt_compression``), with the Khronos
glTF-Validator's verdict on both and the meshopt file's largest position error.

Sequences: the decoded 40- and 300-frame held-out dance streams of ``bench/viewer.py`` (19k
vertices; run that first, it makes them). Writes ``docs/benchmarks/exports.{json,md}``.

Usage::

    python bench/exports.py
"""

from __future__ import annotations

import argparse
import json
import platform
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "docs" / "benchmarks"


def validate(path: Path) -> dict:
    r = subprocess.run(["node", str(ROOT / "tests" / "clients" / "validate_gltf.js"), str(path)],
                       capture_output=True, text=True, check=True)
    return json.loads(r.stdout)


def meshopt_errors(path: Path, V: np.ndarray, order: np.ndarray, frames: list[int]) -> float:
    """Largest difference (m) between ``V[n][order]`` and the positions three.js' GLTFLoader with
    its MeshoptDecoder reads from ``path`` (the viewer bundle's ``pano4dCheckGLB``, headless
    Chromium), over ``frames``. (The Python bindings' decoder is not used: it corrupts memory.)"""
    import base64

    sys.path.insert(0, str(ROOT / "tests"))
    import browser

    from pano4d.viz.viewer import write_viewer

    page = write_viewer(path.parent / "glb_check.html", b"", title="glb check")
    worst = 0.0
    with browser.serve(path.parent) as url, browser.chromium() as d:
        d.set_script_timeout(300)
        d.get(f"{url}/{page.name}")
        browser.wait_for(d, "window.pano4dCheckGLB !== undefined")
        for n in frames:
            r = d.execute_async_script("const done = arguments[arguments.length - 1];"
                                       f"window.pano4dCheckGLB('{path.name}', {n}).then(done, e => done({{error: String(e)}}));")
            assert "error" not in r, r
            p = np.frombuffer(base64.b64decode(r["positions"]), np.float32).reshape(-1, 3)
            worst = max(worst, float(np.abs(p - V[n][order]).max()))
    return worst


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--work", type=Path, default=ROOT / "bench" / "work" / "viewer")
    ap.add_argument("--out", type=Path, default=OUT)
    args = ap.parse_args()
    from pano4d.codec import decode
    from pano4d.io.export import MESHOPT_BITS, meshopt_vertex_order, save_glb, save_meshopt_glb, to_y_up

    rows = []
    for sp in sorted(args.work.glob("dance_*_1bpvf.p4d"), key=lambda p: int(p.name.split("_")[1])):
        anim = decode(sp.read_bytes()).animation
        plain, small = args.work / f"{sp.stem}.glb", args.work / f"{sp.stem}.meshopt.glb"
        t = time.perf_counter()
        save_glb(plain, anim)
        t_plain = time.perf_counter() - t
        t = time.perf_counter()
        save_meshopt_glb(small, anim)
        t_small = time.perf_counter() - t
        V = to_y_up(anim.vertices, "z")
        order = meshopt_vertex_order(V[0])
        checked = sorted(set(range(0, anim.n_frames, 10)) | {anim.n_frames - 1})
        err = meshopt_errors(small, V, order, checked)
        row = {"frames": anim.n_frames, "vertices": anim.n_vertices, "glb_bytes": plain.stat().st_size,
               "meshopt_glb_bytes": small.stat().st_size, "ratio": plain.stat().st_size / small.stat().st_size,
               "meshopt_max_error_mm": 1000 * err, "error_frames_checked": checked, "position_bits": MESHOPT_BITS,
               "seconds_glb": t_plain, "seconds_meshopt": t_small,
               "validator_glb": validate(plain), "validator_meshopt": validate(small)}
        rows.append(row)
        print(json.dumps(row))
    result = {"bench": "exports", "date": time.strftime("%Y-%m-%d"), "machine": platform.platform(), "rows": rows}
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "exports.json").write_text(json.dumps(result, indent=1) + "\n")
    lines = ["# glTF exports (`bench/exports.py`)", "",
             "Decoded held-out dance streams of `bench/viewer.py`. `sequence.glb`: float32 positions and morph "
             f"targets; `sequence.meshopt.glb`: {MESHOPT_BITS}-bit positions and targets (KHR_mesh_quantization), "
             "Morton vertex order, EXT_meshopt_compression (meshoptimizer's codecs). Position error: read back by "
             "three.js' GLTFLoader + MeshoptDecoder in headless Chromium, every 10th frame and the last, against the "
             "decoded animation. Validator: the Khronos "
             "glTF-Validator (npm gltf-validator), errors / warnings.", "",
             "| frames | vertices | sequence.glb | sequence.meshopt.glb | smaller by | largest position error | validator (glb / meshopt) |",
             "|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['frames']} | {r['vertices']} | {r['glb_bytes'] / 1e6:.2f} MB | "
                     f"{r['meshopt_glb_bytes'] / 1e6:.2f} MB | {r['ratio']:.2f}x | {r['meshopt_max_error_mm']:.3f} mm | "
                     f"{r['validator_glb']['errors']}/{r['validator_glb']['warnings']} / "
                     f"{r['validator_meshopt']['errors']}/{r['validator_meshopt']['warnings']} |")
    lines.append("")
    (args.out / "exports.md").write_text("\n".join(lines))
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
