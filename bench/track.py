"""Tracking benchmark: pano4d track against three baselines on synthetic motions with ground truth.

For every motion (``pano4d synth motion``, ``mc`` scans: merged contacts and genus changes;
one with holes and noise), in one run:

- ``pano4d track``: the whole tracker (``pano4d.track.track``), timed end to end from a
  fresh matcher (model loading, reference set-up, every frame, refinement);
- ``per-frame stage``: the same run's points before the sequence refinement (surface
  points from the robust fit of the reference -> frame map);
- ``(a) match --zoomout``: the reference -> frame map of the matcher alone, vertex snapped
  (what ``pano4d match --zoomout`` gives), no refinement;
- ``(b) chained``: the same matcher frame to frame (n-1 -> n, n+1 -> n from the reference
  outwards), maps composed;
- ``(c) nricp``: ``trimesh.registration.nricp_amberg`` frame to frame from the reference
  outwards, each frame seeded by the previous result, on a 2,000-vertex decimation of the
  reference (the full reference is out of reach: minutes per frame), points projected to
  each frame's surface.

Errors: every tracked point of every frame against where the reference vertex's
anatomical point truly is on that frame's body (ground truth), cm; jitter: mean
``||D2 A - D2 A_true||`` over vertices and interior frames, mm. Writes
``docs/benchmarks/track.{json,md}`` and ``docs/img/track_error.png``.

Usage::

    python bench/track.py                       # the four benchmark motions, all methods
    python bench/track.py --motions kick --no-nricp
"""

from __future__ import annotations

import argparse
import json
import platform
import sys
import time
import warnings
from pathlib import Path

import numpy as np
import torch

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "docs" / "benchmarks"
IMG = ROOT / "docs" / "img"

#: name -> (motion, seed, holes, noise_mm); subjects differ by seed. The tracker's settings
#: were chosen on another motion (march, seed 3; docs/track.md), not on these.
MOTIONS = {
    "boxing": ("boxing", 11, 0, 0.0),
    "kick": ("kick", 12, 0, 0.0),
    "dance": ("dance", 13, 0, 0.0),
    "jumping_jacks_holes": ("jumping_jacks", 14, 3, 0.0),
}


def ensure_motion(folder: Path, motion: str, seed: int, holes: int, noise: float, frames: int) -> None:
    from pano4d.synth import make_motion
    from pano4d.synth.scan import ScanOptions

    if (folder / "groundtruth.npz").exists():
        return
    make_motion(folder, motion, frames, 30.0, options=ScanOptions(method="mc", vertices=(10_000, 20_000),
                                                                   holes=holes, noise_mm=noise), seed=seed)


def true_trajectories(gt, ref: int, face=None, bary=None) -> np.ndarray:
    """``(N, V, 3)``: where each reference-scan vertex (or given template points) truly is on every frame."""
    if face is None:
        face, bary = gt.scan(ref)
    return np.stack([gt.points_on(n, face, bary) for n in range(len(gt))]).astype(np.float64)


def metrics(P: np.ndarray, T: np.ndarray) -> dict:
    e = 100.0 * np.linalg.norm(P - T, axis=2)  # (N, V) cm
    d2p = P[2:] - 2 * P[1:-1] + P[:-2]
    d2t = T[2:] - 2 * T[1:-1] + T[:-2]
    per_frame = e.mean(1)
    return {"mean_cm": float(e.mean()), "median_cm": float(np.median(e)), "p95_cm": float(np.percentile(e, 95)),
            "share_over_5cm": float((e > 5).mean()), "worst_frame_cm": float(per_frame.max()),
            "jitter_mm": float(1000 * np.linalg.norm(d2p - d2t, axis=2).mean()),
            "per_frame_cm": [float(x) for x in per_frame]}


def chained(matcher, surfaces, ref: int, zoomout) -> np.ndarray:
    """Baseline (b): frame-to-frame maps composed from the reference outwards; ``(N, V) int64``."""
    N, V = len(surfaces), surfaces[ref].n_vertices
    idx = np.empty((N, V), np.int64)
    idx[ref] = np.arange(V)
    for step in (1, -1):
        prev = ref
        for n in range(ref + step, N if step > 0 else -1, step):
            c = matcher.match(surfaces[prev], surfaces[n], zoomout=zoomout)
            idx[n] = c.target_vertex[idx[prev]]
            surfaces[prev].drop_described()
            prev = n
    return idx


def nricp_track(surfaces, ref: int, gt, n_vertices: int = 2000) -> tuple[np.ndarray, np.ndarray, float]:
    """Baseline (c): ``(N, S, 3)`` points of a decimated reference, their true trajectories, seconds."""
    import fast_simplification
    import trimesh

    from pano4d.synth.groundtruth import scan_ground_truth

    R = surfaces[ref]
    dv, df = fast_simplification.simplify(R.vertices.astype(np.float32), R.faces.astype(np.int32),
                                          target_reduction=1.0 - n_vertices / R.n_vertices)
    dv, df = np.asarray(dv, np.float64), np.asarray(df, np.int64)
    f, b, _ = scan_ground_truth(dv, gt.vertices[ref], gt.faces)
    T = true_trajectories(gt, ref, f, b)
    N = len(surfaces)
    P = np.empty((N, len(dv), 3))
    P[ref] = R.closest.query(dv)[2]
    steps = [[0.02, 3, 0.5, 10], [0.007, 3, 0.5, 10], [0.002, 3, 1, 10]]
    t = time.perf_counter()
    for step in (1, -1):
        cur = dv.copy()
        for n in range(ref + step, N if step > 0 else -1, step):
            S = surfaces[n]
            src = trimesh.Trimesh(cur, df, process=False)
            tgt = trimesh.Trimesh(S.vertices, S.faces, process=False)
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                cur = np.asarray(trimesh.registration.nricp_amberg(src, tgt, steps=steps), np.float64)
            P[n] = S.closest.query(cur)[2]
    return P, T, time.perf_counter() - t


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--data", type=Path, default=ROOT / "bench" / "work" / "track")
    ap.add_argument("--motions", default=",".join(MOTIONS))
    ap.add_argument("--frames", type=int, default=40)
    ap.add_argument("--no-chained", action="store_true")
    ap.add_argument("--no-nricp", action="store_true")
    ap.add_argument("--out", type=Path, default=OUT)
    args = ap.parse_args()

    from pano4d.io import load_sequence
    from pano4d.match import Matcher
    from pano4d.surface import Surface
    from pano4d.synth import load_ground_truth
    from pano4d.track import TrackSettings, track

    res: dict = {"platform": {"python": platform.python_version(), "torch": torch.__version__,
                              "threads": torch.get_num_threads()},
                 "settings": TrackSettings().to_json(), "motions": {}}
    for name in args.motions.split(","):
        motion, seed, holes, noise = MOTIONS[name]
        folder = args.data / name
        ensure_motion(folder, motion, seed, holes, noise, args.frames)
        gt = load_ground_truth(folder)
        seq = load_sequence(folder, check_units=False)
        print(f"== {name}: {len(seq)} frames, {min(m.n_vertices for m in seq)}-{max(m.n_vertices for m in seq)} "
              "vertices", flush=True)
        t0 = time.perf_counter()
        matcher = Matcher(None, device="auto")
        surfaces = [Surface(m.vertices, m.faces, m.name, validate=False) for m in seq]
        tr = track(surfaces, matcher, names=seq.names, progress=True)
        sec_track = time.perf_counter() - t0
        ref = tr.reference
        T = true_trajectories(gt, ref)
        rows = {
            "pano4d track": {**metrics(tr.vertices.astype(np.float64), T), "s_per_frame": sec_track / len(seq)},
            "per-frame stage (no sequence refinement)": metrics(tr.raw.astype(np.float64), T),
            "(a) match --zoomout, vertex-snapped": metrics(
                np.stack([surfaces[n].vertices[tr.matched[n]] for n in range(len(seq))]), T),
        }
        rows["pano4d track"]["seconds"] = tr.stats["seconds"]
        rows["(a) match --zoomout, vertex-snapped"]["s_per_frame"] = (
            sum(f["seconds"].get("match", 0.0) for f in tr.stats["frames"]) / max(len(seq) - 1, 1))
        if not args.no_chained:
            t = time.perf_counter()
            idx = chained(matcher, surfaces, ref, matcher.zoomout)
            P = np.stack([surfaces[n].vertices[idx[n]] for n in range(len(seq))])
            rows["(b) chained n-1 -> n (same matcher)"] = {**metrics(P, T),
                                                           "s_per_frame": (time.perf_counter() - t) / len(seq)}
        if not args.no_nricp:
            P, Tn, sec = nricp_track(surfaces, ref, gt)
            rows["(c) nricp frame to frame (2k-vertex reference)"] = {**metrics(P, Tn), "s_per_frame": sec / len(seq)}
        topo = [t.to_json() for t in tr.topology]
        res["motions"][name] = {"motion": motion, "seed": seed, "holes": holes, "noise_mm": noise,
                                "frames": len(seq), "reference": ref, "topology": topo,
                                "vertices": [m.n_vertices for m in seq],
                                "true_acceleration_mm": float(1000 * np.linalg.norm(T[2:] - 2 * T[1:-1] + T[:-2],
                                                                                     axis=2).mean()),
                                "methods": rows}
        for k, r in rows.items():
            print(f"  {k:48s} mean {r['mean_cm']:.2f} med {r['median_cm']:.2f} p95 {r['p95_cm']:.2f} "
                  f"worst {r['worst_frame_cm']:.2f} cm, jitter {r['jitter_mm']:.1f} mm, "
                  f"{r.get('s_per_frame', float('nan')):.2f} s/frame", flush=True)
        if name == args.motions.split(",")[0]:
            from pano4d.viz.track import reference_texture, track_strip

            strip = track_strip(tr.vertices, tr.faces, reference_texture(tr.vertices[ref]), labels=tr.frames,
                                title=f"{name}: pano4d track, fixed texture on the reference ({tr.frames[ref]})")
            res["strip_motion"] = name
            strip_img = strip
    # overall: every point of every motion
    methods = sorted({k for m in res["motions"].values() for k in m["methods"]})
    res["overall"] = {}
    for k in methods:
        ms = [m["methods"][k] for m in res["motions"].values() if k in m["methods"]]
        res["overall"][k] = {q: float(np.mean([r[q] for r in ms])) for q in
                             ("mean_cm", "median_cm", "p95_cm", "share_over_5cm", "jitter_mm")}
        res["overall"][k]["worst_frame_cm"] = float(max(r["worst_frame_cm"] for r in ms))
        if all("s_per_frame" in r for r in ms):
            res["overall"][k]["s_per_frame"] = float(np.mean([r["s_per_frame"] for r in ms]))
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "track.json").write_text(json.dumps(res, indent=1))
    write_table(res, args.out / "track.md")
    figure(res, strip_img if "strip_motion" in res else None, IMG / "track_error.png")
    print(f"wrote {args.out / 'track.json'}, {args.out / 'track.md'}, {IMG / 'track_error.png'}")
    return 0


def _row(name: str, r: dict) -> str:
    """One method's line of the Markdown tables."""
    sp = r.get("s_per_frame")
    return (f"| {name} | {r['mean_cm']:.2f} | {r['median_cm']:.2f} | {r['p95_cm']:.2f} | "
            f"{100 * r['share_over_5cm']:.1f} % | {r['worst_frame_cm']:.2f} | {r['jitter_mm']:.1f} | "
            f"{'' if sp is None else f'{sp:.2f}'} |")


def write_table(res: dict, path: Path) -> None:
    intro = ("Errors of every tracked point in every frame against the ground truth (cm), jitter "
             "`mean ||D2 A - D2 A_true||` (mm), seconds per frame on this machine "
             f"({res['platform']['threads']} torch threads). Averages over motions in the last table.")
    lines = ["# Tracking benchmark (`bench/track.py`)", "", intro, ""]
    for name, m in res["motions"].items():
        g = [t["genus"] for t in m["topology"]]
        head = (f"## {name} ({m['motion']}, seed {m['seed']}, holes {m['holes']}, {m['frames']} frames, "
                f"{min(m['vertices'])}-{max(m['vertices'])} vertices, genus {min(g)}-{max(g)}, "
                f"reference {m['reference']}, true acceleration {m['true_acceleration_mm']:.1f} mm)")
        lines += [head, "",
                  "| method | mean | median | p95 | > 5 cm | worst frame | jitter (mm) | s / frame |",
                  "|---|---|---|---|---|---|---|---|"]
        for k, r in m["methods"].items():
            lines.append(_row(k, r))
        lines.append("")
    lines += ["## Overall (mean over motions; worst frame: the worst of all)", "",
              "| method | mean | median | p95 | > 5 cm | worst frame | jitter (mm) | s / frame |",
              "|---|---|---|---|---|---|---|---|"]
    for k, r in res["overall"].items():
        lines.append(_row(k, r))
    path.write_text("\n".join(lines) + "\n")


def figure(res: dict, strip, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = list(res["motions"])
    rows = 2 if strip is not None else 1
    fig = plt.figure(figsize=(4.2 * len(names), 3.6 * rows + (2.5 if strip is not None else 0)))
    gs = fig.add_gridspec(rows, len(names), height_ratios=[1, 1.6][:rows])
    for j, name in enumerate(names):
        ax = fig.add_subplot(gs[0, j])
        m = res["motions"][name]
        for k, r in m["methods"].items():
            ax.plot(r["per_frame_cm"], label=k, lw=2.0 if k == "pano4d track" else 1.0)
        ax.axvline(m["reference"], color="k", lw=0.5, ls=":")
        ax.set_title(name)
        ax.set_xlabel("frame")
        ax.set_yscale("log")
        if j == 0:
            ax.set_ylabel("mean error (cm)")
    fig.axes[0].legend(fontsize=7, loc="upper left")
    if strip is not None:
        ax = fig.add_subplot(gs[1, :])
        ax.imshow(np.asarray(strip))
        ax.axis("off")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=90)


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT / "src"))
    sys.exit(main())
