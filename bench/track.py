"""Tracking benchmark: pano4d track against baselines on synthetic motions with ground truth,
measured as a person sees them (torn and crumpled limbs, uncovered scan) beside the accuracy.

For every motion (``pano4d synth motion``, ``mc`` scans: merged contacts and genus changes;
one with holes; the 10-fps demo of ``make demo``; a turn + kick + hand-on-thigh contact), in
one run:

- ``pano4d track``: the whole tracker (``pano4d.track.track``), timed end to end from a
  fresh matcher (model loading, reference set-up, every frame, refinement, registration);
- ``without the detail step``: the same tracker, the registration's detail step off
  (``RegisterSettings.cover_iterations = 0``), from the same per-frame results;
- ``per-frame stage``: the same run's points before the sequence stages (surface points
  from the robust fit of the reference -> frame map);
- ``(a) match --zoomout``: the reference -> frame map of the matcher alone, vertex snapped
  (what ``pano4d match --zoomout`` gives), no refinement;
- ``(b) chained``: the same matcher frame to frame (n-1 -> n, n+1 -> n from the reference
  outwards), maps composed;
- ``(c) nricp``: ``trimesh.registration.nricp_amberg`` frame to frame from the reference
  outwards, each frame seeded by the previous result, on a 2,000-vertex decimation of the
  reference, points projected to each frame's surface;
- ``ground truth``: the reference's vertices where they truly are on every frame (error 0
  by definition): the floor of the visible measures, since even a perfect correspondence
  leaves the reference's own re-meshing (fingers, face) off the frame's scan and the body's
  skin squashed at the armpits;
- with ``--before REV``: the tracker of an earlier commit (run from a git worktree of REV
  through its own ``pano4d track``, timed in the same run: its seconds per frame include
  its process's start-up), and ``docs/img/track_before_after.png``, the worst frames of
  both.

Accuracy: every tracked point of every frame against where the reference vertex's
anatomical point truly is on that frame's body, cm; jitter ``mean ||D2 A - D2 A_true||``,
mm. Visible failures per frame (``pano4d.eval.visible``): crumpled triangles (area outside
``[1/3, 3]`` of the reference's or folded), the scan's farthest point from the tracked
surface and the shares of the scan beyond 5 mm and 1 cm (exact distances); the tables give
the worst frame. Writes ``docs/benchmarks/track.{json,md}`` and ``docs/img/track_error.png``.

Usage::

    python bench/track.py                       # every motion, all methods
    python bench/track.py --motions demo,kick --no-nricp --before 55bd23a
    python bench/track.py --motions kick --before 55bd23a   # redo one motion; the others from their caches
    python bench/track.py --motions "" --before 55bd23a     # rebuild the tables and figures from the caches

Every motion's results are cached in ``DATA/results/<motion>.json`` (with the commit and
date that measured them) and its tracked vertices beside them, so motions can be measured
in separate runs (or in parallel processes) and the tables rebuilt from all of them.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import platform
import sys
import tempfile
import time
import warnings
from pathlib import Path

import numpy as np
import torch

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "docs" / "benchmarks"
IMG = ROOT / "docs" / "img"

#: name -> (motion, seed, holes, noise_mm, frames, fps); subjects differ by seed. The
#: tracker's settings were chosen on other motions (march, run, yoga, a 10-fps jumping
#: jacks of another subject; docs/track.md), not on these, except the registration's detail
#: step (``RegisterSettings.cover_*``), whose variants were compared on ``demo`` and ``kick``.
#: ``demo`` is exactly the sequence ``make demo`` tracks.
MOTIONS = {
    "demo": ("jumping_jacks", 0, 0, 0.0, 8, 10.0),
    "boxing": ("boxing", 11, 0, 0.0, 40, 30.0),
    "kick": ("kick", 12, 0, 0.0, 40, 30.0),
    "dance": ("dance", 13, 0, 0.0, 40, 30.0),
    "jumping_jacks_holes": ("jumping_jacks", 14, 3, 0.0, 40, 30.0),
    "spin_kick": ("spin_kick", 15, 0, 0.0, 40, 25.0),
    # the colour benchmark's dance subject, found there (2026-12-24): the torso twists slowly
    # and the maps under-turn it (docs/track.md, step 6); added after that finding
    "dance_twist": ("dance", 11, 0, 0.0, 48, 30.0),
}


def ensure_motion(folder: Path, motion: str, seed: int, holes: int, noise: float, frames: int, fps: float) -> None:
    from pano4d.synth import make_motion
    from pano4d.synth.scan import ScanOptions

    if (folder / "groundtruth.npz").exists():
        return
    make_motion(folder, motion, frames, fps, options=ScanOptions(method="mc", vertices=(10_000, 20_000),
                                                                  holes=holes, noise_mm=noise), seed=seed)


def load_motion(data: Path, name: str):
    """Motion ``name`` of :data:`MOTIONS` from ``data / name`` (made there if missing):
    ``(ground truth, sequence, surfaces)``, the surfaces unvalidated (the generator's own scans)."""
    from pano4d.io import load_sequence
    from pano4d.surface import Surface
    from pano4d.synth import load_ground_truth

    folder = data / name
    ensure_motion(folder, *MOTIONS[name])
    seq = load_sequence(folder, check_units=False)
    return load_ground_truth(folder), seq, [Surface(m.vertices, m.faces, m.name, validate=False) for m in seq]


def true_trajectories(gt, ref: int, face=None, bary=None, kept=None) -> np.ndarray:
    """``(N, V, 3)``: where each reference-scan vertex (or given template points) truly is on every frame;
    ``kept``: only those scan vertices (a tracked result's ``scan_vertices()``: the reference's
    needle edges collapsed)."""
    if face is None:
        face, bary = gt.scan(ref)
        if kept is not None:
            face, bary = face[kept], bary[kept]
    return np.stack([gt.points_on(n, face, bary) for n in range(len(gt))]).astype(np.float64)


#: a scan vertex within this distance of the ground truth's tracked surface (the reference's
#: vertices where they truly are) is one the reference has a part for, metres
PART_M = 0.005


def part_masks(T: np.ndarray, faces: np.ndarray, surfaces) -> list[np.ndarray]:
    """Per frame ``(V_s,) bool``: the scan vertices the reference has a part for, those within
    :data:`PART_M` of the ground truth's tracked surface (``T (N, V, 3)`` with ``faces``). The
    others are surface the reference lacks (a merged contact's web, a re-meshed finger), which
    even a perfect correspondence leaves uncovered: the issue's goal for the scan's farthest
    point holds "wherever the reference has the part"."""
    from pano4d.eval.visible import coverage

    out = []
    for n, s in enumerate(surfaces):
        d = coverage(T[n], faces, s.vertices, s.faces).distance
        out.append(np.isfinite(d) & (d <= PART_M))
    return out


def metrics(P: np.ndarray, T: np.ndarray, faces: np.ndarray, ref: int, surfaces, where=None) -> dict:
    """Accuracy against the truth ``T`` and the visible failures of ``P (N, V, 3)`` (a mesh with
    ``faces``, rest shape frame ``ref``) on every frame's scan; with ``where`` (:func:`part_masks`)
    also over the scan the reference has a part for."""
    from pano4d.eval.visible import CrumpleMeter, visible_failures

    e = 100.0 * np.linalg.norm(P - T, axis=2)  # (N, V) cm
    d2p = P[2:] - 2 * P[1:-1] + P[:-2]
    d2t = T[2:] - 2 * T[1:-1] + T[:-2]
    per_frame = e.mean(1)
    meter = CrumpleMeter(P[ref], faces)
    vis = [visible_failures(meter, P[n], s.vertices, s.faces, None if where is None else where[n])
           for n, s in enumerate(surfaces)]
    for s in surfaces:
        s.drop_caches()
    others = [r for n, r in enumerate(vis) if n != ref] or vis
    part = {} if where is None else {"part_farthest_mm_max": max(r["part_farthest_mm"] for r in others),
                                     "part_uncovered_5mm_max": max(r["part_uncovered_5mm"] for r in others)}
    return {**part, "mean_cm": float(e.mean()), "median_cm": float(np.median(e)), "p95_cm": float(np.percentile(e, 95)),
            "share_over_5cm": float((e > 5).mean()), "worst_frame_cm": float(per_frame.max()),
            "jitter_mm": float(1000 * np.linalg.norm(d2p - d2t, axis=2).mean()) if len(P) > 2 else 0.0,
            "per_frame_cm": [float(x) for x in per_frame],
            "crumpled_max": max(r["crumpled"] for r in others),
            "scan_farthest_mm_max": max(r["scan_farthest_mm"] for r in others),
            "uncovered_5mm_max": max(r["uncovered_5mm"] for r in others),
            "uncovered_10mm_max": max(r["uncovered_10mm"] for r in others),
            "per_frame_visible": vis}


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


def nricp_track(surfaces, ref: int, gt, n_vertices: int = 2000) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    """Baseline (c): ``(N, S, 3)`` points of a decimated reference, their true trajectories,
    the decimation's faces, seconds."""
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
    return P, T, df, time.perf_counter() - t


def _commit() -> str:
    import subprocess

    r = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"], capture_output=True, text=True)
    dirty = subprocess.run(["git", "-C", str(ROOT), "status", "--porcelain", "--untracked-files=no", "src"],
                           capture_output=True, text=True).stdout.strip()
    return r.stdout.strip() + ("+changes" if dirty else "")


def run_before(rev: str, folder: Path, fps: float, work: Path):
    """The tracker of commit ``rev`` on one motion (its own ``pano4d track`` from a git
    worktree of ``rev``, cached in ``work``): :class:`Before` (its wall seconds: start-up
    included; ``None`` if the cache predates timing)."""
    import os
    import subprocess

    tree = work / f"before_{rev}"
    if not (tree / "src" / "pano4d").is_dir():
        subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", "--force", str(tree), rev], check=True,
                       capture_output=True)
    out = work / f"before_{rev}_{folder.name}.npz"
    timing = out.with_suffix(".seconds.json")
    if not out.exists():
        env = dict(os.environ, PYTHONPATH=str(tree / "src"))
        t = time.perf_counter()
        subprocess.run([sys.executable, "-c", "from pano4d.cli import main; main()", "track", str(folder), "--out",
                        str(out), "--fps", str(fps), "--work", str(out.with_suffix(".work")), "--device", "cpu"],
                       check=True, env=env, cwd=str(tree))
        timing.write_text(json.dumps({"seconds": time.perf_counter() - t}))
    z = np.load(out, allow_pickle=False)
    sec = json.loads(timing.read_text())["seconds"] if timing.exists() else None
    return Before(f"before ({rev})", z["vertices"].astype(np.float64), z["faces"].astype(np.int64), kept_of(z), sec)


def kept_of(z) -> np.ndarray | None:
    """A tracked ``.npz``'s ``reference_vertices`` (the reference scan's vertices kept), or ``None``
    for one written before the reference's needles were collapsed (all of them)."""
    return z["reference_vertices"].astype(np.int64) if "reference_vertices" in z else None


@dataclasses.dataclass
class Before:
    """An earlier tracker's result on one motion: its label, ``(N, V_b, 3)`` vertices, faces,
    the reference scan's vertices it kept (``None``: all) and seconds (``None``: unknown)."""

    label: str
    vertices: np.ndarray
    faces: np.ndarray
    kept: np.ndarray | None
    seconds: float | None
    row: dict | None = None  # its figures, where a cached run gives them


def cached_before(folder: Path, name: str) -> Before | None:
    """The tracked result an earlier ``bench/track.py`` run left in ``folder`` (its
    ``{name}_tracked.npz`` and ``{name}.json``: the ``--before-cache`` baseline, deterministic,
    so not run again), labelled with the commit that measured it; ``None`` where it has none."""
    f, j = folder / f"{name}_tracked.npz", folder / f"{name}.json"
    if not (f.exists() and j.exists()):
        return None
    z = np.load(f)
    m = json.loads(j.read_text())
    row = m["methods"]["pano4d track"]
    return Before(f"before ({m['measured']['commit']}, cached)", z["vertices"].astype(np.float64),
                  z["faces"].astype(np.int64), kept_of(z),
                  row.get("s_per_frame", 0.0) * m["frames"] if "s_per_frame" in row else None, row)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--data", type=Path, default=ROOT / "bench" / "work" / "track")
    ap.add_argument("--motions", default=",".join(MOTIONS))
    ap.add_argument("--no-chained", action="store_true")
    ap.add_argument("--no-nricp", action="store_true")
    ap.add_argument("--no-ablation", action="store_true", help="skip the row without the registration's detail step")
    ap.add_argument("--before", default=None, help="an earlier commit whose tracker runs beside this one")
    ap.add_argument("--before-cache", type=Path, default=None,
                    help="instead of --before: an earlier run's DATA/results folder (copied aside), whose tracked "
                         "results are the baseline (rows and before/after figure; its seconds are from its own run)")
    ap.add_argument("--out", type=Path, default=OUT)
    ap.add_argument("--fresh", action="store_true",
                    help="only the motions run now in the tables (default: motions not run now are taken from their "
                         "cached results in DATA/results, each marked with the commit and date that measured it)")
    args = ap.parse_args()

    from pano4d.io import load_sequence
    from pano4d.match import Matcher
    from pano4d.surface import Surface
    from pano4d.synth import load_ground_truth
    from pano4d.track import TrackSettings, track

    res: dict = {"platform": {"python": platform.python_version(), "torch": torch.__version__,
                              "threads": torch.get_num_threads()},
                 "settings": TrackSettings().to_json(), "before": args.before, "motions": {}}
    worst_pairs = {}
    cache = args.data / "results"
    cache.mkdir(parents=True, exist_ok=True)
    commit = _commit()
    run_now = [m for m in args.motions.split(",") if m]
    for name in run_now:
        motion, seed, holes, noise, frames, fps = MOTIONS[name]
        folder = args.data / name
        ensure_motion(folder, motion, seed, holes, noise, frames, fps)
        gt = load_ground_truth(folder)
        seq = load_sequence(folder, check_units=False)
        print(f"== {name}: {len(seq)} frames at {fps:g} fps, "
              f"{min(m.n_vertices for m in seq)}-{max(m.n_vertices for m in seq)} vertices", flush=True)
        t0 = time.perf_counter()
        matcher = Matcher(None, device="auto")
        surfaces = [Surface(m.vertices, m.faces, m.name, validate=False) for m in seq]
        frames_work = tempfile.TemporaryDirectory()  # the per-frame stage, shared with the ablation below
        tr = track(surfaces, matcher, names=seq.names, progress=True, fps=fps, work=frames_work.name)
        sec_track = time.perf_counter() - t0
        ref = tr.reference
        T = true_trajectories(gt, ref, kept=tr.scan_vertices())
        faces = tr.faces
        where = part_masks(T, faces, surfaces)

        def row(P):
            return metrics(np.asarray(P, np.float64), T, faces, ref, surfaces, where)

        rows = {
            "pano4d track": {**row(tr.vertices), "s_per_frame": sec_track / len(seq)},
            "per-frame stage (no sequence stages)": row(tr.raw),
            "(a) match --zoomout, vertex-snapped": row(np.stack([surfaces[n].vertices[tr.matched[n]]
                                                                 for n in range(len(seq))])),
        }
        rows["pano4d track"]["seconds"] = tr.stats["seconds"]
        if not args.no_ablation:  # the registration without its detail step, from the same per-frame results
            st0 = TrackSettings()
            st0 = dataclasses.replace(st0, register=dataclasses.replace(st0.register, cover_iterations=0))
            tr0 = track(surfaces, matcher, names=seq.names, progress=True, fps=fps, work=frames_work.name, settings=st0)
            rows["pano4d track without the detail step"] = row(tr0.vertices)
            del tr0
        frames_work.cleanup()
        rows["(a) match --zoomout, vertex-snapped"]["s_per_frame"] = (
            sum(f["seconds"].get("match", 0.0) for f in tr.stats["frames"]) / max(len(seq) - 1, 1))
        bf = (run_before(args.before, folder, fps, args.data) if args.before
              else cached_before(args.before_cache, name) if args.before_cache else None)
        if bf is not None:
            Tb = true_trajectories(gt, ref, kept=bf.kept)
            rows[bf.label] = metrics(bf.vertices, Tb, bf.faces, ref, surfaces, part_masks(Tb, bf.faces, surfaces))
            if bf.seconds is not None:  # its own process, start-up included (--before: the same machine, this run)
                rows[bf.label]["s_per_frame"] = bf.seconds / len(seq)
        if not args.no_chained:
            t = time.perf_counter()
            idx = chained(matcher, surfaces, ref, matcher.zoomout)
            P = np.stack([surfaces[n].vertices[idx[n]] for n in range(len(seq))])
            rows["(b) chained n-1 -> n (same matcher)"] = {**row(P), "s_per_frame": (time.perf_counter() - t) / len(seq)}
        if not args.no_nricp:
            P, Tn, df, sec = nricp_track(surfaces, ref, gt)
            rows["(c) nricp frame to frame (2k-vertex reference)"] = {**metrics(P, Tn, df, ref, surfaces, where),
                                                                      "s_per_frame": sec / len(seq)}
        rows["ground truth (the floor of the visible measures)"] = row(T)
        topo = [t.to_json() for t in tr.topology]
        res["motions"][name] = {"motion": motion, "seed": seed, "holes": holes, "noise_mm": noise, "fps": fps,
                                "frames": len(seq), "reference": ref, "tracked_vertices": tr.n_vertices, "topology": topo,
                                "vertices": [m.n_vertices for m in seq],
                                "true_acceleration_mm": float(1000 * np.linalg.norm(T[2:] - 2 * T[1:-1] + T[:-2],
                                                                                     axis=2).mean()),
                                "methods": rows, "measured": {"commit": commit, "date": time.strftime("%Y-%m-%d")}}
        # per-motion cache: a later run of other motions (or --motions "") rebuilds the tables from it
        (cache / f"{name}.json").write_text(json.dumps({"before": args.before, **res["motions"][name]}))
        np.savez_compressed(cache / f"{name}_tracked.npz", vertices=tr.vertices, faces=tr.faces,
                            reference=np.int64(ref), reference_vertices=tr.scan_vertices())
        for k, r in rows.items():
            print(f"  {k:50s} mean {r['mean_cm']:.2f} p95 {r['p95_cm']:.2f} worst {r['worst_frame_cm']:.2f} cm, "
                  f"jitter {r['jitter_mm']:.1f} mm | crumpled {100 * r['crumpled_max']:.2f} %, scan farthest "
                  f"{r['scan_farthest_mm_max']:.1f} mm, uncovered {100 * r['uncovered_5mm_max']:.2f} / "
                  f"{100 * r['uncovered_10mm_max']:.2f} %, {r.get('s_per_frame', float('nan')):.2f} s/frame", flush=True)
        if bf is not None:
            worst_pairs[name] = (rows[bf.label], tr, surfaces, bf)
        if name == run_now[0]:
            from pano4d.viz.track import reference_texture, track_strip

            strip = track_strip(tr.vertices, tr.faces, reference_texture(tr.vertices[ref]), labels=tr.frames,
                                title=f"{name}: pano4d track, fixed texture on the reference ({tr.frames[ref]})")
            res["strip_motion"] = name
            strip_img = strip
    if not args.fresh:  # motions not run now: their cached results, in the table's order
        from types import SimpleNamespace

        for name in MOTIONS:
            f = cache / f"{name}.json"
            if name in run_now or not f.exists():
                continue
            m = json.loads(f.read_text())
            before = m.pop("before", None)
            if "tracked_vertices" not in m and (cache / f"{name}_tracked.npz").exists():  # runs before it was kept
                m["tracked_vertices"] = int(np.load(cache / f"{name}_tracked.npz")["vertices"].shape[1])
            res["motions"][name] = m
            bf = None
            if args.before and before == args.before:
                bf = run_before(args.before, args.data / name, m["fps"], args.data)
                bf.row = m["methods"][bf.label]
            elif args.before_cache:
                bf = cached_before(args.before_cache, name)
                if bf is not None:
                    m["methods"][bf.label] = {**bf.row, **({} if bf.seconds is None else
                                                          {"s_per_frame": bf.seconds / m["frames"]})}
            if bf is not None and (cache / f"{name}_tracked.npz").exists():
                z = np.load(cache / f"{name}_tracked.npz")
                tr = SimpleNamespace(vertices=z["vertices"], faces=z["faces"], reference=int(z["reference"]))
                seq = load_sequence(args.data / name, check_units=False)
                surfaces = [Surface(x.vertices, x.faces, x.name, validate=False) for x in seq]
                worst_pairs[name] = (bf.row, tr, surfaces, bf)
        res["motions"] = {k: res["motions"][k] for k in MOTIONS if k in res["motions"]}
        worst_pairs = {k: worst_pairs[k] for k in MOTIONS if k in worst_pairs}
    # overall: every point of every motion
    methods = list(dict.fromkeys(k for m in res["motions"].values() for k in m["methods"]))
    res["overall"] = {}
    groups = []  # (label, method, motions): a method run on some motions only is averaged
    for k in methods:  # over those, beside the tracker on the same motions
        have = [nm for nm, m in res["motions"].items() if k in m["methods"]]
        if len(have) == len(res["motions"]):
            groups.append((k, k, have))
        else:
            groups.append((f"{k}, on {', '.join(have)} only", k, have))
            if "pano4d track" in methods:
                groups.append((f"pano4d track, on {', '.join(have)} only", "pano4d track", have))
    for label, k, have in groups:
        ms = [res["motions"][nm]["methods"][k] for nm in have if k in res["motions"][nm]["methods"]]
        res["overall"][label] = {q: float(np.mean([r[q] for r in ms])) for q in
                             ("mean_cm", "median_cm", "p95_cm", "share_over_5cm", "jitter_mm")}
        for q in ("worst_frame_cm", "crumpled_max", "scan_farthest_mm_max", "uncovered_5mm_max", "uncovered_10mm_max",
                  "part_farthest_mm_max", "part_uncovered_5mm_max"):
            if all(q in r for r in ms):
                res["overall"][label][q] = float(max(r[q] for r in ms))
        if all("s_per_frame" in r for r in ms):
            res["overall"][label]["s_per_frame"] = float(np.mean([r["s_per_frame"] for r in ms]))
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "track.json").write_text(json.dumps(res, indent=1))
    write_table(res, args.out / "track.md")
    figure(res, strip_img if "strip_motion" in res else None, IMG / "track_error.png")
    if worst_pairs:
        before_after(worst_pairs, IMG / "track_before_after.png")
    print(f"wrote {args.out / 'track.json'}, {args.out / 'track.md'}, {IMG / 'track_error.png'}")
    return 0


def _worst(vis: list[dict], ref: int) -> int:
    from pano4d.pipeline import worst_visible_frame

    v = [dict(r) for r in vis]
    v[ref] = {k: -1.0 for k in v[ref]}
    return worst_visible_frame(v)


def before_after(pairs: dict, path: Path) -> None:
    """Per motion, the earlier tracker's worst frame (by the visible measures) and the same
    frame tracked now, each beside its scan coloured by the distance to the tracked surface."""
    from PIL import Image, ImageDraw

    from pano4d.viz.failures import failure_views

    tiles = []
    for name, (before, tr, surfaces, bf) in pairs.items():
        ref = tr.reference
        n = _worst(before["per_frame_visible"], ref)
        s = surfaces[n]
        a = failure_views(bf.vertices[n], bf.faces, bf.vertices[ref], s.vertices, s.faces, size=150,
                          label=f"{name} {n} before")
        b = failure_views(tr.vertices[n], tr.faces, tr.vertices[ref], s.vertices, s.faces, size=150,
                          label=f"{name} {n} now")
        tiles.append((name, n, a, b, bf.label))
        s.drop_caches()
    W = max(t[2].width for t in tiles) * 2 + 12
    H = sum(max(t[2].height, t[3].height) + 22 for t in tiles)
    im = Image.new("RGB", (W, H), "white")
    d = ImageDraw.Draw(im)
    y = 0
    for name, n, a, b, label in tiles:
        d.text((4, y + 4), f"{name}, frame {n}: {label} | now", fill=(0, 0, 0))
        im.paste(a, (0, y + 20))
        im.paste(b, (a.width + 12, y + 20))
        y += max(a.height, b.height) + 22
    path.parent.mkdir(parents=True, exist_ok=True)
    im.save(path)


HEADER = ("| method | mean | p95 | > 5 cm | worst frame | jitter (mm) | crumpled | scan farthest (mm) | "
          "scan > 5 mm | scan > 1 cm | where the reference has the part: farthest (mm) | there > 5 mm | s / frame |")
COLUMNS = 13


def _row(name: str, r: dict) -> str:
    """One method's line of the Markdown tables (visible measures: the worst frame)."""
    sp = r.get("s_per_frame")
    return (f"| {name} | {r['mean_cm']:.2f} | {r['p95_cm']:.2f} | "
            f"{100 * r['share_over_5cm']:.1f} % | {r['worst_frame_cm']:.2f} | {r['jitter_mm']:.1f} | "
            f"{100 * r['crumpled_max']:.2f} % | {r['scan_farthest_mm_max']:.1f} | {100 * r['uncovered_5mm_max']:.2f} % | "
            f"{100 * r['uncovered_10mm_max']:.2f} % | "
            + (f"{r['part_farthest_mm_max']:.1f} | {100 * r['part_uncovered_5mm_max']:.2f} % | "
               if "part_farthest_mm_max" in r else "— | — | ")
            + f"{'' if sp is None else f'{sp:.2f}'} |")


def write_table(res: dict, path: Path) -> None:
    intro = ("Errors of every tracked point in every frame against the ground truth (cm), jitter "
             "`mean ||D2 A - D2 A_true||` (mm); visible failures in the worst frame (the reference frame left out): "
             "crumpled triangles, the scan's farthest point from the tracked surface and the shares of the scan "
             "farther than 5 mm and 1 cm, and the same over the scan the reference has a part for (its vertices "
             "within 5 mm of the ground truth's tracked surface: the rest is surface the reference lacks, a merged "
             "contact's web or a re-meshed finger, which no correspondence can cover; the ground truth's own "
             "figure there is below 5 mm by definition); seconds per frame on this machine "
             f"({res['platform']['threads']} torch threads). Goals: crumpled and scan > 5 mm at most 0.1 %, scan "
             "farthest at most 10 mm wherever the reference has the part, on every frame. Averages over motions in the last table (visible measures and "
             "worst frame: the worst of all).")
    lines = ["# Tracking benchmark (`bench/track.py`)", "", intro, ""]
    for name, m in res["motions"].items():
        g = [t["genus"] for t in m["topology"]]
        head = (f"## {name} ({m['motion']}, seed {m['seed']}, holes {m['holes']}, {m['frames']} frames at {m['fps']:g} fps, "
                f"{min(m['vertices'])}-{max(m['vertices'])} vertices, genus {min(g)}-{max(g)}, "
                f"reference {m['reference']}"
                + (f" ({m['tracked_vertices']} tracked vertices)" if "tracked_vertices" in m else "")
                + f", true acceleration {m['true_acceleration_mm']:.1f} mm"
                + (f"; measured at {m['measured']['commit']}, {m['measured']['date']}" if "measured" in m else "") + ")")
        lines += [head, "", HEADER, "|---" * COLUMNS + "|"]
        for k, r in m["methods"].items():
            lines.append(_row(k, r))
        lines.append("")
    lines += ["## Overall (mean over motions; worst frame and visible measures: the worst of all)", "",
              HEADER, "|---" * COLUMNS + "|"]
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
            if k.startswith("ground truth"):
                continue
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
