"""Benchmark of the synthetic-human stage: scan simulation speed and fidelity, ground truth.

Writes ``docs/benchmarks/synth.json`` and ``docs/benchmarks/synth.md``.

Usage::

    python bench/synth.py [--quick]

Measured on the machine it runs on; ratios are taken within this one run.
"""

from __future__ import annotations

import argparse
import json
import platform
import sys
import time
from pathlib import Path

import numpy as np
import trimesh

from pano4d._atomic import write_text
from pano4d.ops.closest import ClosestPoint
from pano4d.synth import (
    ScanOptions,
    get_body_model,
    get_pose,
    make_faust,
    make_motion,
    pose_bodies,
    sample_subjects,
    simulate_scan,
)

OUT = Path(__file__).resolve().parents[1] / "docs" / "benchmarks"


def fidelity(body_v: np.ndarray, faces: np.ndarray, scan) -> dict:
    d_sb = ClosestPoint(body_v, faces).query(scan.vertices)[3]
    d_bs = ClosestPoint(scan.vertices, scan.faces).query(body_v)[3]
    tm = trimesh.Trimesh(scan.vertices, scan.faces, process=False)
    return {
        "vertices": int(len(scan.vertices)),
        "seconds": scan.seconds,
        "scan_to_body_max_mm": float(d_sb.max() * 1e3),
        "scan_to_body_mean_mm": float(d_sb.mean() * 1e3),
        "body_to_scan_median_mm": float(np.median(d_bs) * 1e3),
        "body_to_scan_p95_mm": float(np.percentile(d_bs, 95) * 1e3),
        "body_to_scan_max_mm": float(d_bs.max() * 1e3),
        "genus": int((2 - tm.euler_number) // 2) if tm.is_watertight else None,
    }


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="fewer poses, no FAUST-like set")
    ap.add_argument("--work", default="/tmp/pano4d-bench-synth")
    args = ap.parse_args()
    model = get_body_model()
    subject = sample_subjects(1, seed=0, namespace="eval", model=model)[0]
    pose_names = ["a_pose", "squat", "kick_front_right", "tree_yoga"] if not args.quick else ["a_pose", "squat"]
    P = np.stack([get_pose(n).vector for n in pose_names])
    bodies = pose_bodies(subject, P, ground=True, model=model)
    res: dict = {"machine": platform.processor() or platform.machine(), "python": sys.version.split()[0],
                 "subject": subject.to_json(), "target_vertices": 20_000, "methods": {}}
    # --- scan methods at 20k vertices -------------------------------------------------
    for method in ("fast", "mc", "acvd"):
        rows = []
        for k, (name, v) in enumerate(zip(pose_names, bodies)):
            if method == "acvd" and k >= 2:
                break
            scan = simulate_scan(v, model.faces, ScanOptions(method=method), rng=k, n_vertices=20_000)
            r = fidelity(v, model.faces, scan)
            r["pose"] = name
            rows.append(r)
            print(method, name, {k2: (round(x, 2) if isinstance(x, float) else x) for k2, x in r.items()})
        res["methods"][method] = rows
    # reference: bare quadric decimation of the template to 20k (not a resampling: 13k -> 20k needs subdivision)
    import fast_simplification

    sv, sf = trimesh.remesh.subdivide(bodies[0], model.faces)
    t = time.perf_counter()
    fast_simplification.simplify(sv.astype(np.float32), sf.astype(np.int32), target_reduction=1 - 20_000 / len(sv))
    res["quadric_decimation_only_s"] = time.perf_counter() - t
    # --- ground truth: our closest-point kernel vs trimesh ----------------------------
    scan = simulate_scan(bodies[1], model.faces, ScanOptions(method="mc"), rng=0, n_vertices=20_000)
    t = time.perf_counter()
    ClosestPoint(bodies[1], model.faces).query(scan.vertices)
    ours = time.perf_counter() - t
    sub = scan.vertices[:: max(1, len(scan.vertices) // 2000)]
    tm = trimesh.Trimesh(bodies[1], model.faces, process=False)
    t = time.perf_counter()
    trimesh.proximity.closest_point(tm, sub)
    theirs = (time.perf_counter() - t) * len(scan.vertices) / len(sub)
    res["ground_truth"] = {"scan_vertices": int(len(scan.vertices)), "pano4d_closest_point_s": ours,
                           "trimesh_closest_point_s_extrapolated": theirs, "speedup": theirs / ours}
    # --- data sets ---------------------------------------------------------------------
    work = Path(args.work)
    t = time.perf_counter()
    gt = make_motion(work / "jumping_jacks", "jumping_jacks", frames=20, fps=30, seed=0, progress=False)
    res["motion_jumping_jacks_20"] = {"seconds_total": time.perf_counter() - t, **{k: gt.meta[k] for k in (
        "vertices", "seconds_per_scan", "scan_to_body_mm")}}
    if not args.quick:
        t = time.perf_counter()
        gt = make_faust(work / "faust", seed=0, progress=True)
        res["faust_100"] = {"seconds_total": time.perf_counter() - t, **{k: gt.meta[k] for k in (
            "vertices", "seconds_per_scan", "scan_to_body_mm")}}
    OUT.mkdir(parents=True, exist_ok=True)
    write_text(OUT / "synth.json", json.dumps(res, indent=2))
    lines = ["# Synthetic humans: scan simulation", "",
             f"Machine: {res['machine']}, Python {res['python']}. Target 20,000 vertices per scan; "
             f"subject {subject.name} ({subject.sex}, {subject.height_m:.2f} m). Run `python bench/synth.py`.", "",
             "| method | pose | vertices | s/scan | scan→body max (mm) | scan→body mean (mm) | body→scan median / p95 / max (mm) | genus |",
             "|---|---|---|---|---|---|---|---|"]
    for m, rows in res["methods"].items():
        for r in rows:
            lines.append(f"| {m} | {r['pose']} | {r['vertices']} | {r['seconds']:.2f} | {r['scan_to_body_max_mm']:.2f} | "
                         f"{r['scan_to_body_mean_mm']:.2f} | {r['body_to_scan_median_mm']:.2f} / "
                         f"{r['body_to_scan_p95_mm']:.2f} / {r['body_to_scan_max_mm']:.1f} | {r['genus']} |")
    g = res["ground_truth"]
    lines += ["", f"Bare quadric decimation (reference, not a resampling): {res['quadric_decimation_only_s']:.3f} s.", "",
              f"Ground truth of a {g['scan_vertices']}-vertex scan: pano4d closest-point kernel {g['pano4d_closest_point_s']:.2f} s, "
              f"trimesh `closest_point` {g['trimesh_closest_point_s_extrapolated']:.1f} s (extrapolated from a 2k subset) — "
              f"{g['speedup']:.0f}x.", ""]
    for key in ("motion_jumping_jacks_20", "faust_100"):
        if key in res:
            r = res[key]
            lines.append(f"- `{key}`: {r['vertices']['min']:.0f}–{r['vertices']['max']:.0f} vertices (mean {r['vertices']['mean']:.0f}), "
                         f"{r['seconds_per_scan']['mean']:.2f} s per scan, {r['seconds_total']:.0f} s in all with ground truth, "
                         f"scan→body max {r['scan_to_body_mm']['max']:.2f} mm, mean {r['scan_to_body_mm']['mean']:.2f} mm.")
    write_text(OUT / "synth.md", "\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
