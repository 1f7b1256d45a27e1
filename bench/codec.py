"""Rate-distortion benchmark of the codec against PCA, Draco and raw storage.

For each motion (ground-truth animations of ``pano4d.synth``: consistent connectivity,
13,348 vertices, natural cycle-to-cycle variation), every method is run at several
rates in the same process; KG error over all frames, mean symmetric Hausdorff distance
over 10 evenly spaced frames, max vertex error, bpvf of the whole stream. Also encode
and decode times, and the 300-frame x 25k-vertex speed test.

Writes ``docs/benchmarks/codec.json``, ``codec.md`` and ``docs/img/codec_rd.png``.

Usage::

    python bench/codec.py [--frames 150] [--motions jumping_jacks,dance,boxing,yoga] [--quick]
"""

from __future__ import annotations

import argparse
import json
import platform
import sys
import time
from pathlib import Path

import numpy as np

from pano4d._atomic import write_text
from pano4d.codec import Animation, EncodeOptions, decode, encode
from pano4d.codec.baselines import draco_per_frame, frame_pca, raw_float32, raw_lzma, trajectory_pca
from pano4d.eval import bpvf, kg_error, max_vertex_error, mean_hausdorff
from pano4d.synth import get_body_model, motion_poses, pose_bodies, sample_subjects

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "docs" / "benchmarks"


def make_animation(name: str, frames: int, fps: float = 30.0) -> Animation:
    model = get_body_model()
    sub = sample_subjects(1, seed=0, namespace="motion", model=model)[0]
    p, h = motion_poses(name, frames, fps, seed=0)
    tr = np.zeros((frames, 3))
    tr[:, 2] = h
    return Animation(model.faces, pose_bodies(sub, p, translation=tr, ground=True, model=model).astype(np.float32), fps)


def point(anim: Animation, dec: np.ndarray, n_bytes: int, faces_dec: np.ndarray | None = None, **extra) -> dict:
    idx = np.linspace(0, anim.n_frames - 1, 10).round().astype(int)
    fd = anim.faces if faces_dec is None else faces_dec
    hd = mean_hausdorff([(anim.vertices[i], anim.faces) for i in idx], [(dec[i], fd) for i in idx])
    return {"bytes": int(n_bytes), "bpvf": bpvf(n_bytes, anim.n_vertices, anim.n_frames),
            "kg": kg_error(anim.vertices, dec), "hausdorff_mm": hd * 1e3,
            "max_error_mm": max_vertex_error(anim.vertices, dec) * 1e3, **extra}


def decoded_crumpling(anim: Animation, dec: np.ndarray) -> dict:
    """What a person sees of the code's error: per frame, the share of the decoded triangles
    crumpled against the input frame's own (area outside [1/3, 3]x or the normal flipped:
    :func:`pano4d.eval.visible.crumpling`, as the tracker is measured); the mean and the worst
    frame, in per cent. Coarse codes put neighbouring vertices on one point (a collapsed
    triangle renders as a dark speck in flat shading)."""
    from pano4d.eval.visible import crumpling

    share = [crumpling(anim.vertices[i], anim.faces, dec[i]).share for i in range(anim.n_frames)]
    return {"crumpled_mean_pct": 100 * float(np.mean(share)), "crumpled_worst_pct": 100 * float(np.max(share))}


def speed_test(iterations: int) -> dict:
    """300 frames x ~25k vertices: a subdivided-and-decimated body, barycentrically animated."""
    import fast_simplification
    import trimesh

    from pano4d.ops.closest import ClosestPoint

    base = make_animation("dance", 300)
    sv, sf = trimesh.remesh.subdivide(base.vertices[0], base.faces)
    dv, df = fast_simplification.simplify(np.asarray(sv, np.float32), np.asarray(sf, np.int32), target_reduction=1 - 25_000 / len(sv))
    face, bary, _, _ = ClosestPoint(np.asarray(sv, np.float64), sf).query(np.asarray(dv, np.float64))
    frames = []
    for n in range(base.n_frames):
        s_v, _ = trimesh.remesh.subdivide(base.vertices[n], base.faces)
        frames.append(np.einsum("ij,ijk->ik", bary, s_v[sf[face]]))
    anim = Animation(np.asarray(df, np.int64), np.stack(frames).astype(np.float32), 30.0)
    t0 = time.perf_counter()
    stream, rep = encode(anim, EncodeOptions(bpvf=1.0, iterations=iterations))
    t_enc = time.perf_counter() - t0
    # first decode of the process (loads the numba-compiled code predictor from its cache),
    # then the median of 3 more: a player decoding many streams pays the first cost once
    t0 = time.perf_counter()
    dec = decode(stream)
    t_cold = time.perf_counter() - t0
    warm = []
    for _ in range(3):
        t0 = time.perf_counter()
        decode(stream)
        warm.append(time.perf_counter() - t0)
    t_dec = float(np.median(warm))
    return {"frames": anim.n_frames, "vertices": anim.n_vertices, "encode_s": t_enc, "decode_s": t_dec,
            "decode_fps": anim.n_frames / t_dec, "decode_first_s": t_cold, "bpvf": rep.bpvf,
            "kg": kg_error(anim.vertices, dec.animation.vertices), "seconds": rep.seconds}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--frames", type=int, default=150)
    ap.add_argument("--motions", default="jumping_jacks,dance,boxing,yoga")
    ap.add_argument("--rates", default="0.5,1,2,4,8")
    ap.add_argument("--iterations", type=int, default=1500)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--table-only", action="store_true", help="rewrite codec.md and the plot from codec.json")
    ap.add_argument("--note", default="", help="a remark printed with the table (e.g. what else ran)")
    ap.add_argument("--no-speed", dest="speed", action="store_false", help="skip the 300 x 25k speed test")
    ap.add_argument("--speed-only", action="store_true",
                    help="rerun only the speed test (on an otherwise idle machine) into codec.json")
    args = ap.parse_args()
    if args.speed_only:
        res = json.loads((OUT / "codec.json").read_text())
        res["speed_300x25k"] = speed_test(res["iterations"])
        res["speed_300x25k"]["measured_apart"] = True
        if args.note:
            res["note"] = args.note
        print("speed", res["speed_300x25k"])
        write_text(OUT / "codec.json", json.dumps(res, indent=2))
        write_text(OUT / "codec.md", table(res))
        return
    if args.table_only:
        res = json.loads((OUT / "codec.json").read_text())
        plot(res)
        write_text(OUT / "codec.md", table(res))
        print(table(res))
        return
    import torch

    res: dict = {"machine": platform.processor() or platform.machine(), "python": sys.version.split()[0],
                 "torch_threads": torch.get_num_threads(), "frames": args.frames, "iterations": args.iterations, "note": args.note,
                 "motions": {}}
    rates = [float(r) for r in args.rates.split(",")]
    for name in args.motions.split(","):
        anim = make_animation(name, args.frames)
        m: dict = {"vertices": anim.n_vertices, "frames": anim.n_frames, "pano4d": [], "trajectory_pca": [],
                   "frame_pca": [], "draco": [], "raw": {}}
        for r in rates:
            t0 = time.perf_counter()
            stream, rep = encode(anim, EncodeOptions(bpvf=r, iterations=args.iterations, seed=0))
            t_enc = time.perf_counter() - t0
            t0 = time.perf_counter()
            dec = decode(stream)
            t_dec = time.perf_counter() - t0
            m["pano4d"].append(point(anim, dec.animation.vertices, len(stream), dec.animation.faces, target_bpvf=r,
                                     code_size=rep.code_size, q_code=rep.q_code, hidden=list(rep.hidden),
                                     encode_s=t_enc, decode_s=t_dec, decode_fps=anim.n_frames / t_dec))
            print(name, "pano4d", {k: round(v, 3) if isinstance(v, float) else v for k, v in m["pano4d"][-1].items()})
        for comp in (2, 4, 8, 16, 32, 64):
            for bits in (10, 12):
                nb, rec = trajectory_pca(anim.vertices, anim.faces, comp, clusters=8, bits=bits)
                m["trajectory_pca"].append(point(anim, rec, nb, components=comp, bits=bits))
                nb, rec = frame_pca(anim.vertices, anim.faces, comp * 2, bits=bits)
                m["frame_pca"].append(point(anim, rec, nb, components=comp * 2, bits=bits))
        for bits in (11, 14):
            t0 = time.perf_counter()
            nb, rec = draco_per_frame(anim.vertices, anim.faces, bits)
            m["draco"].append(point(anim, rec, nb, bits=bits, seconds=time.perf_counter() - t0))
        m["raw"] = {"float32_bpvf": bpvf(raw_float32(anim.vertices, anim.faces), anim.n_vertices, anim.n_frames),
                    "lzma_bpvf": bpvf(raw_lzma(anim.vertices, anim.faces), anim.n_vertices, anim.n_frames)}
        res["motions"][name] = m
        print(name, "draco", m["draco"], "raw", m["raw"])
    if not args.quick and args.speed:
        res["speed_300x25k"] = speed_test(args.iterations)
        print("speed", res["speed_300x25k"])
    OUT.mkdir(parents=True, exist_ok=True)
    write_text(OUT / "codec.json", json.dumps(res, indent=2))
    plot(res)
    write_text(OUT / "codec.md", table(res))
    print(table(res))


def _interp_kg(points: list[dict], rate: float) -> float | None:
    """KG of the best baseline point at or below ``rate`` (lower envelope)."""
    ok = [p["kg"] for p in points if p["bpvf"] <= rate]
    return min(ok) if ok else None


def _rate_at_hausdorff(points: list[dict], h: float) -> float | None:
    """pano4d's rate reaching Hausdorff ``h``: log-log interpolation along its curve."""
    pts = sorted({p["bpvf"]: p for p in points}.values(), key=lambda p: p["bpvf"])
    best = []
    for p in pts:  # lower envelope: Hausdorff non-increasing with rate
        if not best or p["hausdorff_mm"] < best[-1]["hausdorff_mm"]:
            best.append(p)
    for a, b in zip(best, best[1:]):
        if a["hausdorff_mm"] >= h >= b["hausdorff_mm"]:
            t = (np.log(h) - np.log(a["hausdorff_mm"])) / (np.log(b["hausdorff_mm"]) - np.log(a["hausdorff_mm"]))
            return float(np.exp(np.log(a["bpvf"]) + t * (np.log(b["bpvf"]) - np.log(a["bpvf"]))))
    if best and best[0]["hausdorff_mm"] <= h:
        return best[0]["bpvf"]
    return None


def table(res: dict) -> str:
    lines = ["# Codec: rate-distortion", "",
             f"Machine: {res['machine']}, {res['torch_threads']} torch threads, Python {res['python']}; "
             f"{res['frames']} frames per motion, {res['iterations']} training iterations. All methods measured in "
             "the same run (`python bench/codec.py`). Baselines: best point of their sweep at or below pano4d's rate "
             "(lower envelope). Hausdorff: mean over 10 evenly spaced frames of the symmetric vertex-to-surface "
             "Hausdorff distance to the original frame.", ""]
    if res.get("note"):
        lines += [f"Note: {res['note']}", ""]
    for name, m in res["motions"].items():
        lines += [f"## {name} ({m['vertices']} vertices)", "",
                  "| target bpvf | pano4d bpvf | KG | Hausdorff (mm) | max err (mm) | best trajectory PCA KG at ≤ rate | best frame PCA KG at ≤ rate | encode (s) | decode (frames/s) |",
                  "|---|---|---|---|---|---|---|---|---|"]
        for p in m["pano4d"]:
            tp = _interp_kg(m["trajectory_pca"], p["bpvf"])
            fp = _interp_kg(m["frame_pca"], p["bpvf"])
            fmt = lambda x: "–" if x is None else f"{x:.3f}"  # noqa: E731
            lines.append(f"| {p['target_bpvf']:g} | {p['bpvf']:.3f} | {p['kg']:.3f} | {p['hausdorff_mm']:.2f} | "
                         f"{p['max_error_mm']:.1f} | {fmt(tp)} | {fmt(fp)} | {p['encode_s']:.1f} | {p['decode_fps']:.0f} |")
        wins = [p["kg"] < min(x for x in (_interp_kg(m["trajectory_pca"], p["bpvf"]),
                                          _interp_kg(m["frame_pca"], p["bpvf"]), float("inf")) if x is not None)
                for p in m["pano4d"]]
        landed = [abs(p["bpvf"] / p["target_bpvf"] - 1) <= 0.1 for p in m["pano4d"]]
        lines += ["", f"pano4d below both PCA baselines at {sum(wins)} of {len(wins)} rates; "
                  f"within 10 % of the target rate at {sum(landed)} of {len(landed)}."]
        lines += ["", "| Draco per frame | bpvf | Hausdorff (mm) | KG | pano4d bpvf at that Hausdorff | ratio |",
                  "|---|---|---|---|---|---|"]
        for d in m["draco"]:
            eq = _rate_at_hausdorff(m["pano4d"], d["hausdorff_mm"])
            eq_s = "–" if eq is None else f"{eq:.2f}"
            ratio = "–" if eq is None else f"{d['bpvf'] / eq:.1f}x"
            lines.append(f"| {d['bits']} bits | {d['bpvf']:.2f} | {d['hausdorff_mm']:.3f} | {d['kg']:.3f} | {eq_s} | {ratio} |")
        lines += ["", f"Raw float32: {m['raw']['float32_bpvf']:.1f} bpvf; LZMA of it: {m['raw']['lzma_bpvf']:.1f} bpvf.", ""]
    if "speed_300x25k" in res:
        s = res["speed_300x25k"]
        lines += ["## Speed", "", f"{s['frames']} frames x {s['vertices']} vertices at 1 bpvf: encode {s['encode_s']:.1f} s, "
                  f"decode {s['decode_s']:.2f} s = {s['decode_fps']:.0f} frames/s (KG {s['kg']:.3f}, {s['bpvf']:.3f} bpvf)."
                  + (f" Decode times: median of 3 after the first decode of the process, which took "
                     f"{s['decode_first_s']:.2f} s (it loads the compiled code predictor)." if "decode_first_s" in s else "")
                  + (" Encode stages: " + ", ".join(f"{k} {v:.1f} s" for k, v in s["seconds"].items()) + "."
                     if s.get("seconds") else "")
                  + (" Measured apart on the idle machine (`--speed-only`)." if s.get("measured_apart") else ""), ""]
    return "\n".join(lines) + "\n"


def plot(res: dict) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = list(res["motions"])
    fig, axes = plt.subplots(2, len(names), figsize=(4.2 * len(names), 7), squeeze=False)
    for j, name in enumerate(names):
        m = res["motions"][name]
        for key, label, style in (("pano4d", "pano4d AE", "o-"), ("trajectory_pca", "trajectory PCA (Sattler)", "s"),
                                  ("frame_pca", "frame PCA (Alexa-Müller)", "^"), ("draco", "Draco per frame", "x")):
            pts = sorted(m[key], key=lambda p: p["bpvf"])
            x = [p["bpvf"] for p in pts]
            axes[0][j].plot(x, [max(p["kg"], 1e-3) for p in pts], style, label=label, ms=4)
            axes[1][j].plot(x, [max(p["hausdorff_mm"], 1e-3) for p in pts], style, label=label, ms=4)
        for i, yl in enumerate(("KG error", "mean Hausdorff (mm)")):
            ax = axes[i][j]
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_xlabel("bpvf")
            ax.set_ylabel(yl)
            ax.set_title(name)
            ax.grid(True, which="both", alpha=0.3)
    axes[0][0].legend(fontsize=7)
    fig.tight_layout()
    (ROOT / "docs" / "img").mkdir(parents=True, exist_ok=True)
    fig.savefig(ROOT / "docs" / "img" / "codec_rd.png", dpi=90)
    plt.close(fig)


if __name__ == "__main__":
    main()
