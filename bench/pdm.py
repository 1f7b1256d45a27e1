"""Benchmark of the PDM renderers: speed (as ratios within this run), agreement, visibility.

Writes ``docs/benchmarks/pdm.json``, ``docs/benchmarks/pdm.md`` and the figure
``docs/img/pdm_body.png``.

Usage::

    python bench/pdm.py [--repeats 7]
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
from pano4d.ops.raycast import RayCaster
from pano4d.pdm import make_camera, render_pdms, visible_area_fraction
from pano4d.pdm.render import _ray_grid
from pano4d.synth import ScanOptions, get_body_model, get_pose, pose_bodies, sample_subjects, simulate_scan
from pano4d.viz.pdm import save_pdm_figure

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "docs" / "benchmarks"


def timed(fn, repeats: int) -> float:
    """Median wall time of ``repeats`` calls (after one warm-up call)."""
    fn()
    ts = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t)
    return float(np.median(ts))


def agreement(a, b) -> dict:
    ha, hb = a.face >= 0, b.face >= 0
    both = ha & hb
    dd = np.abs(a.depth[both] - b.depth[both])
    return {"hit_agreement": float(np.mean(ha == hb)), "same_face": float(np.mean(a.face[both] == b.face[both])),
            "median_abs_depth_mm": float(np.median(dd) * 1e3), "max_abs_depth_mm": float(dd.max() * 1e3)}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=7)
    args = ap.parse_args()
    import numba

    model = get_body_model()
    subject = sample_subjects(2, seed=0, namespace="eval", model=model)[1]
    poses = ["a_pose", "squat", "kick_front_right"]
    bodies = pose_bodies(subject, np.stack([get_pose(p).vector for p in poses]), ground=True, model=model)
    F = model.faces
    res: dict = {"machine": platform.processor() or platform.machine(), "cores_numba": numba.get_num_threads(),
                 "python": sys.version.split()[0], "subject": subject.name, "height_m": subject.height_m,
                 "triangles": int(len(F)), "repeats": args.repeats, "speed": {}, "agreement": {}, "visibility": {}}
    V = bodies[0]
    for size in (512, 256):
        cam = make_camera(V, width=size, height=size)
        o, d = _ray_grid(cam)
        o32 = np.ascontiguousarray(np.broadcast_to(o, d.shape).reshape(-1, 3), np.float32)
        d32 = np.ascontiguousarray(d.reshape(-1, 3), np.float32)
        rc = RayCaster(V, F)
        t_bare = timed(lambda: rc._scene.run(o32, d32, output=1), args.repeats)
        t_build = timed(lambda: RayCaster(V, F), args.repeats)
        t_ray = timed(lambda: render_pdms(V, F, width=size, height=size, backend="raycast"), args.repeats)
        t_ray_pre = timed(lambda: render_pdms(V, F, width=size, height=size, backend="raycast", caster=rc), args.repeats)
        t_ras = timed(lambda: render_pdms(V, F, width=size, height=size, backend="raster"), args.repeats)
        row = {"rays": int(len(o32)), "bare_embree_s": t_bare, "embree_scene_build_s": t_build,
               "raycast_s": t_ray, "raycast_prebuilt_scene_s": t_ray_pre, "raster_s": t_ras,
               "raycast_over_bare_embree": t_ray / (t_bare + t_build),
               "raycast_prebuilt_over_bare_embree": t_ray_pre / t_bare,
               "raycast_over_raster": t_ray / t_ras,
               "bare_embree_mrays_per_s": len(o32) / t_bare / 1e6}
        if size == 512:
            t0 = time.perf_counter()
            comp = render_pdms(V, F, width=size, height=size, backend="composing")
            row["composing_s"] = time.perf_counter() - t0
            row["composing_over_raycast"] = row["composing_s"] / t_ray
            row["composing_over_raster"] = row["composing_s"] / t_ras
            ref = render_pdms(V, F, width=size, height=size, backend="raycast")
            res["agreement"]["composing_vs_raycast_body"] = agreement(comp, ref)
        res["speed"][f"{size}x{size}"] = row
        print(size, {k: round(v, 4) if isinstance(v, float) else v for k, v in row.items()})
    # agreement raster vs raycast: the template body in 3 poses and a 25k-vertex scan
    for name, v in zip(poses, bodies):
        a = render_pdms(v, F, backend="raycast")
        b = render_pdms(v, F, backend="raster")
        res["agreement"][f"raster_vs_raycast_{name}"] = agreement(a, b)
        res["visibility"][name] = visible_area_fraction(a, v, F, samples=200_000)
        if name == "a_pose":
            (ROOT / "docs" / "img").mkdir(parents=True, exist_ok=True)
            save_pdm_figure(ROOT / "docs" / "img" / "pdm_body.png", a,
                            title=f"6 PDMs of {subject.name} ({subject.height_m:.2f} m, a_pose), 512x512")
    scan = simulate_scan(bodies[1], F, ScanOptions(method="mc"), rng=0, n_vertices=25_000)
    a = render_pdms(scan.vertices, scan.faces, backend="raycast")
    b = render_pdms(scan.vertices, scan.faces, backend="raster")
    res["agreement"]["raster_vs_raycast_scan_squat"] = {**agreement(a, b), "triangles": int(len(scan.faces))}
    t_ray = timed(lambda: render_pdms(scan.vertices, scan.faces, backend="raycast"), 3)
    t_ras = timed(lambda: render_pdms(scan.vertices, scan.faces, backend="raster"), 3)
    res["speed"]["scan_512x512"] = {"triangles": int(len(scan.faces)), "raycast_s": t_ray, "raster_s": t_ras,
                                    "raycast_over_raster": t_ray / t_ras}
    OUT.mkdir(parents=True, exist_ok=True)
    write_text(OUT / "pdm.json", json.dumps(res, indent=2))
    s5, s2 = res["speed"]["512x512"], res["speed"]["256x256"]
    lines = ["# Panoramic depth maps: renderers", "",
             f"Machine: {res['machine']}, {res['cores_numba']} threads, Python {res['python']}. Body: {subject.name} "
             f"({subject.height_m:.2f} m), template of {res['triangles']} triangles, 6 PDMs. Median of "
             f"{args.repeats} runs; every ratio is measured in this one run. Run `python bench/pdm.py`.", "",
             "| size | bare Embree (s) | raycast (s) | raycast / bare Embree | raster (s) | raycast / raster |",
             "|---|---|---|---|---|---|"]
    for key, r in (("512x512", s5), ("256x256", s2)):
        lines.append(f"| {key} | {r['bare_embree_s']:.3f} (+{r['embree_scene_build_s']:.3f} build) | {r['raycast_s']:.3f} | "
                     f"{r['raycast_over_bare_embree']:.2f} (prebuilt scene {r['raycast_prebuilt_over_bare_embree']:.2f}) | "
                     f"{r['raster_s']:.4f} | {r['raycast_over_raster']:.1f}x |")
    sc = res["speed"]["scan_512x512"]
    lines += ["", f"Scan of {sc['triangles']} triangles at 512x512: raycast {sc['raycast_s']:.3f} s, raster "
              f"{sc['raster_s']:.4f} s ({sc['raycast_over_raster']:.1f}x).",
              f"Composing construction (33-column pinhole image per azimuth, keep the middle column) at 512x512: "
              f"{s5['composing_s']:.1f} s = {s5['composing_over_raycast']:.0f}x raycast, {s5['composing_over_raster']:.0f}x raster.", "",
              "| agreement | identical hit/miss | same triangle | median abs depth diff (mm) | max (mm) |", "|---|---|---|---|---|"]
    for k, r in res["agreement"].items():
        lines.append(f"| {k} | {r['hit_agreement']:.5f} | {r['same_face']:.5f} | {r['median_abs_depth_mm']:.5f} | {r['max_abs_depth_mm']:.4f} |")
    lines += ["", "| pose | surface area seen by at least one PDM |", "|---|---|"]
    for k, v in res["visibility"].items():
        lines.append(f"| {k} | {v:.1%} |")
    write_text(OUT / "pdm.md", "\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
