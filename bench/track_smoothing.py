"""Temporal smoothing of the registration, measured (an experiment for issue 24's jitter goal).

The registration fits every frame on its own (from the previous frame's graph), so the
tracked surface follows each scan's re-meshing and its tangential sliding from frame to
frame: jitter 3.8-6.1 mm against the 2 mm goal (``docs/benchmarks/track.md``). This bench
asks what a temporal low-pass would buy, and what it costs in the measures a person sees.

For each motion (the ``bench/track.py`` sequences and ground truth): ``pano4d track`` with
the registration's detail step and smoothing off (the graph alone, one pass; per-frame
results cached in ``WORK/w_<motion>``), then from those graph results, frame by frame:

- ``graph + detail``: the detail step on each frame's graph result (``pano4d track``'s
  steps, except that there the next frame's neighbour prior carries the detailed surface,
  here the graph's: hence figures a little off ``bench/track.py``'s);
- ``smoothed graph + detail``: the graph results low-passed in time first (a Gaussian of
  ``--sigma-ms``, in seconds so that it means the same at every frame rate), then the detail
  step (its rest shape the smoothed graph);
- ``smoothed graph + detail, stiffness 3``: the same, the detail step's ARAP three times
  stiffer;
- ``tangentially smoothed graph + detail``: only the low-pass's tangential part, against a
  smooth normal field (each frame's vertex normals averaged over 20 one-rings): the graph's
  fit to each scan's surface kept along the normal, its sliding along the surface smoothed;
- ``pano4d track, smooth_ms 0`` and ``pano4d track``: the whole registration without and
  with its temporal smoothing (``RegisterSettings.smooth_ms``: the smoothed graph is the
  only map of a second registration pass, then the detail step), from the same per-frame
  results.

Accuracy and visible failures as in ``bench/track.py`` (the same functions). Writes
``docs/benchmarks/track_smoothing.{json,md}``.

Usage::

    python bench/track_smoothing.py --motions dance,spin_kick
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import platform
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(Path(__file__).resolve().parent))

import track as bench_track  # noqa: E402  (bench/track.py: motions, ground truth, metrics)

COLUMNS = [("mean_cm", "mean (cm)", "{:.3f}"), ("worst_frame_cm", "worst frame (cm)", "{:.2f}"),
           ("jitter_mm", "jitter (mm)", "{:.2f}"), ("crumpled_max", "crumpled", "{:.2%}"),
           ("scan_farthest_mm_max", "scan farthest (mm)", "{:.1f}"), ("uncovered_5mm_max", "scan > 5 mm", "{:.2%}"),
           ("part_farthest_mm_max", "where the reference has the part: farthest (mm)", "{:.1f}"),
           ("s_per_frame", "s / frame (detail step; whole run from the per-frame results)", "{:.2f}"),
           ("register_s_per_frame", "registration s / frame", "{:.2f}")]


def _ring_average(faces: np.ndarray, n_vertices: int):
    """``(V, V)`` sparse: each vertex's value replaced by the mean over itself and its one-ring."""
    import scipy.sparse as sp

    from pano4d.track.register import mesh_edges

    e = mesh_edges(faces)
    A = sp.coo_matrix((np.ones(2 * len(e)), (np.r_[e[:, 0], e[:, 1]], np.r_[e[:, 1], e[:, 0]])),
                      shape=(n_vertices, n_vertices)).tocsr() + sp.eye(n_vertices, format="csr")
    return sp.diags(1.0 / np.asarray(A.sum(axis=1)).ravel()) @ A


def main() -> int:
    from pano4d.match import Matcher
    from pano4d.track import TrackSettings, track

    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--data", type=Path, default=ROOT / "bench" / "work" / "track")
    ap.add_argument("--work", type=Path, default=ROOT / "bench" / "work" / "track_smoothing")
    ap.add_argument("--motions", default="dance,spin_kick")
    ap.add_argument("--sigma-ms", type=float, default=33.0)
    ap.add_argument("--out", type=Path, default=ROOT / "docs" / "benchmarks")
    ap.add_argument("--track-smooth-ms", default=None,
                    help="comma-separated RegisterSettings.smooth_ms values for the pano4d track rows "
                         "(default: 0 and the shipped value)")
    ap.add_argument("--track-only", action="store_true",
                    help="only the pano4d track rows (no graph-alone and detail-step variants)")
    ap.add_argument("--name", default="track_smoothing", help="output file stem in --out")
    args = ap.parse_args()

    res: dict = {"platform": {"python": platform.python_version()}, "commit": bench_track._commit(),
                 "date": time.strftime("%Y-%m-%d"), "sigma_ms": args.sigma_ms, "motions": {}}
    base = TrackSettings()
    # the graph alone, one pass: no detail step and no smoothing
    st = dataclasses.replace(base, register=dataclasses.replace(base.register, cover_iterations=0, smooth_ms=0.0))
    for name in [m for m in args.motions.split(",") if m]:
        fps = bench_track.MOTIONS[name][-1]
        gt, seq, surfaces = bench_track.load_motion(args.data, name)
        print(f"== {name}: {len(seq)} frames at {fps:g} fps", flush=True)
        rows: dict = {}
        if not args.track_only:
            trs = track(surfaces, Matcher(None, device="auto"), names=seq.names, progress=True, fps=fps,
                        work=args.work / f"w_{name}", settings=st)
            rows, ref = _graph_variants(args, base, trs, gt, surfaces, fps)
        values = ([0.0, base.register.smooth_ms] if args.track_smooth_ms is None
                  else [float(v) for v in args.track_smooth_ms.split(",") if v])
        for smooth_ms in values:
            label = ("pano4d track" if smooth_ms == base.register.smooth_ms
                     else f"pano4d track, smooth_ms {smooth_ms:g}")
            stn = dataclasses.replace(base, register=dataclasses.replace(base.register, smooth_ms=smooth_ms))
            t = time.perf_counter()
            trn = track(surfaces, Matcher(None, device="auto"), names=seq.names, progress=True, fps=fps,
                        work=args.work / f"w_{name}", settings=stn)
            sec = time.perf_counter() - t
            ref = trn.reference
            T = bench_track.true_trajectories(gt, ref, kept=trn.scan_vertices())
            where = bench_track.part_masks(T, trn.faces, surfaces)
            rows[label] = {**bench_track.metrics(trn.vertices.astype(np.float64), T, trn.faces, ref, surfaces, where),
                           "register_s_per_frame": trn.stats["seconds"]["register"] / max(len(seq) - 1, 1),
                           "s_per_frame": sec / len(seq)}
            print(label, {k: round(v, 4) for k, v in rows[label].items() if isinstance(v, float)}, flush=True)
        for r in rows.values():
            r.pop("per_frame_visible", None)
        res["motions"][name] = {"frames": len(seq), "fps": fps, "reference": int(ref), "rows": rows}

    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / f"{args.name}.json").write_text(json.dumps(res, indent=1))
    md = ["# Temporal smoothing of the registration (`bench/track_smoothing.py`)", "",
          f"Measured at {res['commit']} on {res['date']}; " + (
              "`pano4d track` with `RegisterSettings.smooth_ms` at each row's value, from the same per-frame results."
              if args.track_only else
              f"a Gaussian of {args.sigma_ms:g} ms in time on the graph's results before the detail step.")
          + " Measures as in `bench/track.py` (worst frame for the visible ones).", ""]
    for name, m in res["motions"].items():
        md += [f"## {name} ({m['frames']} frames at {m['fps']:g} fps, reference {m['reference']})", "",
               "| variant | " + " | ".join(c[1] for c in COLUMNS) + " |", "|---" * (len(COLUMNS) + 1) + "|"]
        for label, r in m["rows"].items():
            md.append(f"| {label} | " + " | ".join(fmt.format(r[k]) if k in r else "" for k, _, fmt in COLUMNS) + " |")
        md.append("")
    (args.out / f"{args.name}.md").write_text("\n".join(md))
    return 0


def _graph_variants(args, base, tr, gt, surfaces, fps: float) -> tuple[dict, int]:
    """The graph-alone result ``tr`` and the detail step on it, plain and smoothed in time."""
    from scipy.ndimage import gaussian_filter1d

    from pano4d.track.register import boundary_faces, cover_detail, mesh_edges, mesh_normals

    G, F, ref = tr.vertices.astype(np.float64), tr.faces, tr.reference
    T = bench_track.true_trajectories(gt, ref, kept=tr.scan_vertices())
    where = bench_track.part_masks(T, F, surfaces)
    E = mesh_edges(F)
    rim_vertex = np.zeros(len(G[0]), bool)
    rim_vertex[F[boundary_faces(F, len(G[0]))].ravel()] = True
    smooth = gaussian_filter1d(G, args.sigma_ms / 1000.0 * fps, axis=0, mode="nearest")
    smooth[ref] = G[ref]
    tangential = G.copy()
    A = _ring_average(F, len(G[0]))
    for n in range(len(G)):
        nrm = mesh_normals(G[n], F)[1]
        for _ in range(20):
            nrm = A @ nrm
        nrm /= np.maximum(np.linalg.norm(nrm, axis=1, keepdims=True), 1e-12)
        d = smooth[n] - G[n]
        tangential[n] = G[n] + d - nrm * np.einsum("va,va->v", nrm, d)[:, None]
    variants = {"graph + detail (no smoothing)": (G, base.register),
                f"smoothed graph ({args.sigma_ms:g} ms) + detail": (smooth, base.register),
                f"smoothed graph ({args.sigma_ms:g} ms) + detail, stiffness 3":
                    (smooth, dataclasses.replace(base.register, cover_stiffness=3.0)),
                f"tangentially smoothed graph ({args.sigma_ms:g} ms) + detail": (tangential, base.register)}
    rows = {"graph alone (no detail step)": bench_track.metrics(G, T, F, ref, surfaces, where)}
    for label, (X, rs) in variants.items():
        Q = X.copy()
        t = time.perf_counter()
        for n in range(len(Q)):
            if n != ref:
                Q[n] = cover_detail(X[n], F, E, surfaces[n], rim_vertex, rs)[0]
            surfaces[n].drop_caches()
        sec = (time.perf_counter() - t) / max(len(Q) - 1, 1)
        rows[label] = {**bench_track.metrics(Q, T, F, ref, surfaces, where), "s_per_frame": sec}
        print(label, {k: round(v, 4) for k, v in rows[label].items() if isinstance(v, float)}, flush=True)
    return rows, ref


if __name__ == "__main__":
    sys.exit(main())
