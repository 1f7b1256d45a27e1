"""The viewer plays the ``.p4d`` stream in the page: size, opening time, per-frame decoding,
fidelity, in headless Debian Chromium, against the earlier page that inlined decoded frames.

Sequences: the held-out 300-frame dance of ``bench/track_memory.py`` (``pano4d synth motion
dance``, 18-20k-vertex ``mc`` scans at 30 fps), as a coherent animation of its first scan's
vertices moved by the ground truth (what a perfect tracker gives; the codec and the page see an
animation of the same size and motion as ``pano4d run`` makes), cut to its first 40 and all 300
frames, each coded by ``pano4d compress`` at ``--bpvf`` (``pano4d run``'s default, 1).

Per sequence (each page opened ``--repeats`` times from ``file://`` in a fresh browser, medians):
- the page's bytes, the stream's, and the earlier page's (``--baseline``'s ``viz/viewer.py`` and
  bundle, 16-bit decoded frames inline) for the same decoded animation;
- the first decoded frame drawn, ms from navigation start and from the page's ``load`` event, and
  the decoder's stages (container, connectivity, LZMA, predictor, codes, weights, hidden layers);
- decoding per frame: ``window.pano4d.positions(n, out)`` over every frame several times (ms);
- fidelity: the largest difference to Python's decoder over every vertex of every frame (mm).

Writes ``docs/benchmarks/viewer.{json,md}``. Nothing else should run beside it (timings).

Usage::

    python bench/viewer.py                  # 40 and 300 frames
    python bench/viewer.py --frames 40 --repeats 3
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import platform
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "docs" / "benchmarks"
sys.path.insert(0, str(ROOT / "tests"))

PER_FRAME = """const [reps, done] = [arguments[0], arguments[arguments.length - 1]];
const api = window.pano4d, out = new Float32Array(api.vertices * 3), times = [];
for (let r = 0; r < reps; r++) {
  const t = performance.now();
  for (let n = 0; n < api.frames; n++) api.positions(n);
  times.push((performance.now() - t) / api.frames);
}
done(times);"""
# positions(n) allocates its Float32Array; the viewer's own loop passes one (positions(n, out)):
PER_FRAME_INTO = PER_FRAME.replace("api.positions(n);", "api.positions(n, out);")


def ensure_scans(folder: Path, frames: int) -> None:
    if (folder / "groundtruth.npz").exists():
        return
    from pano4d.synth import make_motion
    from pano4d.synth.scan import ScanOptions

    make_motion(folder, "dance", frames, 30.0, options=ScanOptions(method="mc", vertices=(18_000, 20_000)), seed=0)


def true_animation(folder: Path, frames: int):
    """The first scan's mesh moved by the ground truth over ``frames`` frames."""
    from pano4d.io.animation import Animation
    from pano4d.io.mesh import load_mesh
    from pano4d.synth import load_ground_truth

    gt = load_ground_truth(folder)
    m = load_mesh(sorted(folder.glob("frame_*.ply"))[0])
    face, bary = gt.scan(0)
    v = np.stack([gt.points_on(n, face, bary) for n in range(frames)]).astype(np.float32)
    return Animation(np.asarray(m.faces), v, 30.0)


def baseline_writer(commit: str, work: Path):
    """``write_viewer`` of ``commit`` (its module and bundle, from git), the earlier page."""
    d = work / f"viewer_{commit}"
    (d / "vendor").mkdir(parents=True, exist_ok=True)
    for rel in ("viewer.py", "vendor/viewer.bundle.js"):
        blob = subprocess.run(["git", "show", f"{commit}:src/pano4d/viz/{rel}"], cwd=ROOT, check=True,
                              capture_output=True).stdout
        (d / rel).write_bytes(blob)
    src = (d / "viewer.py").read_text()
    bundle = (d / "vendor" / "viewer.bundle.js").read_text()
    src = src.replace("def _bundle() -> str:", f"def _bundle() -> str:\n    return open({str(d / 'vendor' / 'viewer.bundle.js')!r}).read()\n\ndef _unused() -> str:")
    (d / "viewer_old.py").write_text(src)
    spec = importlib.util.spec_from_file_location(f"viewer_{commit}", d / "viewer_old.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    assert len(bundle) > 300_000
    return mod.write_viewer


def measure_page(page: Path, reference: np.ndarray, repeats: int) -> dict:
    import browser

    opens, after_load, per_frame, per_frame_alloc, stages, err = [], [], [], [], [], 0.0
    heap = None
    for _ in range(repeats):
        with browser.chromium() as d:
            d.set_script_timeout(600)
            d.get(page.resolve().as_uri())
            browser.wait_for(d, "window.pano4d.ready || window.pano4d.error", timeout=120)
            assert d.execute_script("return window.pano4d.error") is None
            first = d.execute_script("return window.pano4d.firstFrameMs")
            load = d.execute_script("return performance.getEntriesByType('navigation')[0].loadEventStart")
            opens.append(first)
            after_load.append(first - load)
            stages.append(d.execute_script("return window.pano4d.timings"))
            per_frame_alloc.extend(d.execute_async_script(PER_FRAME, 3))
            per_frame.extend(d.execute_async_script(PER_FRAME_INTO, 3))
            heap = d.execute_script("return performance.memory ? performance.memory.usedJSHeapSize : null")
            if not err:  # fidelity once: every frame
                n, v = reference.shape[:2]
                for i in range(n):
                    p = browser.page_positions(d, i).reshape(v, 3)
                    err = max(err, float(np.abs(p.astype(np.float64) - reference[i]).max()))
            simd = d.execute_script("return window.pano4d.simd")
            assert d.execute_script("return window.pano4dErrors") == []
    med = statistics.median
    return {"first_frame_ms_from_navigation": med(opens), "first_frame_ms_after_load": med(after_load),
            "decode_stages_ms": {k: med(s[k] for s in stages) for k in stages[0]},
            "decode_total_ms": med(sum(s.values()) for s in stages),
            "ms_per_frame": med(per_frame), "ms_per_frame_new_array": med(per_frame_alloc),
            "max_error_mm": err * 1000.0, "js_heap_bytes": heap, "simd": simd, "repeats": repeats}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--data", type=Path, default=ROOT / "bench" / "work" / "track_memory" / "dance_300")
    ap.add_argument("--work", type=Path, default=ROOT / "bench" / "work" / "viewer")
    ap.add_argument("--frames", default="40,300")
    ap.add_argument("--bpvf", type=float, default=1.0)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--baseline", default="ff9d874", help="the commit whose page inlined decoded frames")
    ap.add_argument("--out", type=Path, default=OUT)
    args = ap.parse_args()
    from pano4d.codec import EncodeOptions, decode, encode
    from pano4d.viz.track import reference_texture
    from pano4d.viz.viewer import write_viewer

    counts = [int(x) for x in args.frames.split(",")]
    ensure_scans(args.data, max(counts))
    args.work.mkdir(parents=True, exist_ok=True)
    old_writer = baseline_writer(args.baseline, args.work)
    full = true_animation(args.data, max(counts))
    rows = []
    for n in counts:
        from pano4d.io.animation import Animation

        anim = Animation(full.faces, full.vertices[:n], 30.0)
        sp = args.work / f"dance_{n}_{args.bpvf:g}bpvf.p4d"
        if not sp.exists():
            t = time.perf_counter()
            stream, rep = encode(anim, EncodeOptions(bpvf=args.bpvf, progress=True))
            sp.write_bytes(stream)
            print(f"encoded {n} frames in {time.perf_counter() - t:.0f} s: {rep.bpvf:.2f} bpvf")
        stream = sp.read_bytes()
        dec = decode(stream).animation
        page = write_viewer(args.work / f"viewer_{n}.html", stream, title=f"dance {n}")
        old = old_writer(args.work / f"viewer_{n}_old.html", dec.faces, dec.vertices,
                         reference_texture(dec.vertices[0]), fps=30.0, title=f"dance {n}")
        m = measure_page(page, dec.vertices, args.repeats)
        row = {"frames": n, "vertices": int(anim.n_vertices), "faces": int(len(anim.faces)),
               "stream_bytes": len(stream), "bpvf": 8 * len(stream) / (n * anim.n_vertices),
               "page_bytes": page.stat().st_size, "earlier_page_bytes": old.stat().st_size,
               "page_minus_stream_bytes": page.stat().st_size - len(stream), **m}
        row["earlier_over_page"] = row["earlier_page_bytes"] / row["page_bytes"]
        rows.append(row)
        print(json.dumps(row, indent=1))
    chromium = subprocess.run(["/usr/bin/chromium", "--version"], capture_output=True, text=True).stdout.strip()
    result = {"bench": "viewer", "date": time.strftime("%Y-%m-%d"), "machine": platform.platform(),
              "cpus": __import__("os").cpu_count(), "browser": chromium + " (headless, SwiftShader WebGL)",
              "baseline_commit": args.baseline, "bpvf_asked": args.bpvf, "rows": rows}
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "viewer.json").write_text(json.dumps(result, indent=1) + "\n")
    lines = ["# The viewer plays the stream (`bench/viewer.py`)", "",
             f"{chromium}, headless (WebGL through SwiftShader), {result['cpus']} cores, {result['date']}. "
             f"Held-out dance, {rows[0]['vertices']} vertices, coded at {args.bpvf:g} bpvf asked; medians of "
             f"{args.repeats} page loads from `file://`. The earlier page (commit {args.baseline}) inlined the "
             "decoded frames at 16 bits per coordinate.", "",
             "| frames | stream | page | earlier page | earlier / page | first frame (from navigation / after load) "
             "| decoder stages | decoding per frame | max error vs Python |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['frames']} | {r['stream_bytes'] / 1e3:.0f} kB ({r['bpvf']:.2f} bpvf) | "
                     f"{r['page_bytes'] / 1e6:.2f} MB | {r['earlier_page_bytes'] / 1e6:.2f} MB | "
                     f"{r['earlier_over_page']:.1f}x | {r['first_frame_ms_from_navigation']:.0f} / "
                     f"{r['first_frame_ms_after_load']:.0f} ms | {r['decode_total_ms']:.0f} ms | "
                     f"{r['ms_per_frame']:.2f} ms | {r['max_error_mm']:.4f} mm |")
    lines += ["", "Decoder stages (ms, median): " + "; ".join(
        f"{r['frames']} frames: " + ", ".join(f"{k} {v:.0f}" for k, v in r["decode_stages_ms"].items()) for r in rows),
        "", "Decoding per frame is `window.pano4d.positions(n, out)` (the viewer's call, WebAssembly SIMD: "
        f"{rows[0]['simd']}); with a new array per call: "
        + ", ".join(f"{r['ms_per_frame_new_array']:.2f} ms ({r['frames']} frames)" for r in rows) + ".", ""]
    (args.out / "viewer.md").write_text("\n".join(lines))
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
