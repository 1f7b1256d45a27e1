"""Which video codec for the texture: the encoders PyAV's wheels carry, on a real atlas video.

The atlas frames are rebuilt as ``pano4d run`` builds them (one atlas on the tracked reference,
re-filled every frame from the scans where the decoded surface lies:
:func:`pano4d.track.texture.transfer_texture`) from a finished textured run of
``bench/color.py`` (its ``run/`` and ``scans/`` folders), then coded by each encoder at
several constant-quality settings. Measured per setting: kbit/s at the clip's frame rate, the
Y-PSNR of the decoded atlas against the filled one over the used texels (BT.709 luma, 8-bit
scale; mean and worst frame), and the encoding seconds per frame. Then each codec's rate at
a common PSNR (linear in log-rate between its two nearest settings) as a ratio to AV1's, all
in the same run.

Writes ``docs/benchmarks/texture_codec.{json,md}``.

Usage::

    python bench/texture_codec.py                      # bench/work/color/wave_texture_20f_1.5bpvf (bench/color.py first)
    python bench/texture_codec.py --folder DIR --frames 10
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "docs" / "benchmarks"
SETTINGS = {"libsvtav1": [30, 38, 46, 54], "libx265": [22, 27, 32, 37], "libvpx-vp9": [30, 40, 50, 58],
            "libx264": [20, 25, 30, 35]}
NAMES = {"libsvtav1": "AV1 (SVT-AV1, preset 8)", "libx265": "HEVC (x265, medium)", "libvpx-vp9": "VP9 (libvpx, good, cpu-used 4)",
         "libx264": "H.264 (x264, medium)"}


NOTE = ("The stream's codec must also play in the viewer's `<video>`: AV1 and VP9 decode in every Chromium "
        "(dav1d, libvpx, in software), HEVC only where the platform has a hardware decoder (not headless Debian "
        "Chromium), H.264 only in builds with proprietary codecs. `pano4d run` uses AV1; `pano4d.codec.video` "
        "writes the others too.")


def atlas_frames(folder: Path, frames: int | None):
    """The atlas frames of a finished run (as ``pano4d run`` fills them), the texel map."""
    from pano4d._atomic import load_npz
    from pano4d.codec import decode
    from pano4d.io.mesh import list_mesh_files, load_mesh
    from pano4d.ops.atlas import remap_corners, texel_map
    from pano4d.track import load_segments
    from pano4d.track.texture import reference_atlas, transfer_texture

    run = folder / "run"
    tr = load_segments(run / "anim.npz")[0].tracked
    dec = decode((run / "sequence.p4d").read_bytes(), color=False).animation
    z = load_npz(run / "work" / "colors.npz")
    files = list_mesh_files(folder / "scans")
    n = min(frames or len(files), len(files))
    uv = remap_corners(reference_atlas(tr.vertices[tr.reference], tr.faces, 1024), tr.faces, dec.faces)
    tex = transfer_texture(dec.vertices[:n], dec.faces, uv, lambda i: load_mesh(files[i], check_units=False), n,
                           z["seen"][:n], z["colors"][:n], 1024, progress=True)
    return np.asarray(tex.frames), texel_map(uv, 1024), 30.0


def measure(frames: np.ndarray, tm, fps: float) -> list[dict]:
    from pano4d.codec.video import decode_video, encode_video
    from pano4d.ops.color import rgb_to_ycbcr

    n, size = len(frames), frames.shape[1]
    truth = [rgb_to_ycbcr(f[tm.rows, tm.cols].astype(np.float64) / 255)[:, 0] for f in frames]
    rows = []
    for codec, qs in SETTINGS.items():
        for q in qs:
            t = time.perf_counter()
            data, rep = encode_video(lambda: iter(frames), n, size, fps, codec, quality=q)
            enc = (time.perf_counter() - t) / n
            got = list(decode_video(data, n, size))
            ps = [10 * np.log10(1 / np.mean((rgb_to_ycbcr(g[tm.rows, tm.cols].astype(np.float64) / 255)[:, 0] - y) ** 2))
                  for g, y in zip(got, truth, strict=True)]
            rows.append({"codec": codec, "quality": q, "kbps": rep.kbps, "bytes": rep.n_bytes,
                         "y_psnr_mean": float(np.mean(ps)), "y_psnr_min": float(np.min(ps)), "encode_s_per_frame": enc})
            print(f"{codec} q={q}: {rep.kbps:.0f} kbit/s, Y {np.mean(ps):.2f} dB (worst {np.min(ps):.2f}), "
                  f"{enc:.3f} s/frame", flush=True)
    return rows


def rate_at(rows: list[dict], codec: str, psnr: float) -> float | None:
    """A codec's kbit/s at ``psnr`` dB (log-rate linear between its nearest settings)."""
    pts = sorted((r["y_psnr_mean"], np.log(r["kbps"])) for r in rows if r["codec"] == codec)
    for (p0, r0), (p1, r1) in zip(pts, pts[1:]):
        if p0 <= psnr <= p1 and p1 > p0:
            return float(np.exp(r0 + (r1 - r0) * (psnr - p0) / (p1 - p0)))
    return None


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--folder", type=Path, default=ROOT / "bench" / "work" / "color" / "wave_texture_20f_1.5bpvf")
    ap.add_argument("--frames", type=int, default=None)
    ap.add_argument("--out", type=Path, default=OUT)
    a = ap.parse_args()
    frames, tm, fps = atlas_frames(a.folder, a.frames)
    rows = measure(frames, tm, fps)
    # a PSNR every codec reaches: the highest of the codecs' lowest settings, rounded up
    common = float(np.ceil(max(min(r["y_psnr_mean"] for r in rows if r["codec"] == c) for c in SETTINGS) * 2) / 2)
    at = {c: rate_at(rows, c, common) for c in SETTINGS}
    ratio = {c: (None if at[c] is None or at["libsvtav1"] is None else at[c] / at["libsvtav1"]) for c in SETTINGS}
    res = {"machine": f"{platform.node()} ({os.cpu_count()} cores)", "date": time.strftime("%Y-%m-%d"),
           "folder": str(a.folder), "frames": int(len(frames)), "size": int(frames.shape[1]), "fps": fps,
           "used_texels": int(len(tm.face)), "rows": rows, "common_psnr": common, "kbps_at_common": at,
           "rate_over_av1": ratio}
    a.out.mkdir(parents=True, exist_ok=True)
    from pano4d._atomic import atomic_path

    with atomic_path(a.out / "texture_codec.json") as tmp:
        tmp.write_text(json.dumps(res, indent=1))
    lines = ["# Texture video codec", "",
             f"`python bench/texture_codec.py` on {res['machine']}, {res['date']}. The atlas frames of "
             f"`{a.folder.name}` ({res['frames']} frames, {res['size']}² atlas, {res['used_texels']} used texels, "
             f"{fps:g} fps) as `pano4d run` fills them; Y-PSNR of the decoded atlas against the filled one over "
             "the used texels (BT.709 luma, 8-bit scale). Encoders as PyAV's wheels carry them, each at four "
             "constant-quality settings; one run, so the ratios compare like with like.", "",
             "| codec | setting | kbit/s | Y-PSNR mean / worst dB | encode s/frame |", "|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {NAMES[r['codec']]} | {r['quality']} | {r['kbps']:.0f} | {r['y_psnr_mean']:.2f} / "
                     f"{r['y_psnr_min']:.2f} | {r['encode_s_per_frame']:.3f} |")
    lines += ["", f"Rate at {common:.1f} dB, against AV1's (log-rate interpolated between settings):", "",
              "| codec | kbit/s | x AV1 |", "|---|---|---|"]
    for c in SETTINGS:
        lines.append(f"| {NAMES[c]} | {'—' if at[c] is None else f'{at[c]:.0f}'} | "
                     f"{'—' if ratio[c] is None else f'{ratio[c]:.2f}'} |")
    lines += ["", NOTE]
    with atomic_path(a.out / "texture_codec.md") as tmp:
        tmp.write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
