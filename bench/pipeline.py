"""End-to-end benchmark of ``pano4d run`` on synthetic motions, and rate-distortion on the tracked
animations against what a studio stores today.

For every motion (``pano4d synth motion``, 60 frames at 30 fps, ``mc`` scans of 15k-25k vertices:
merged contacts and genus changes; motions and subjects that the tracker was not tuned on):

- the whole run (:func:`pano4d.pipeline.run_sequence`, serial, ``--bpvf 1``) from scratch:
  seconds per frame of every stage, bpvf, KG against the tracked animation, mean and Hausdorff
  distance of the decoded frames to the **input scans**, the correspondence error against the
  ground truth;
- on the first motion (``--dask-motions`` to change): the tracking stage on a 2-worker Dask
  local cluster (:func:`pano4d.parallel.local_client`) from fresh surfaces, against the serial
  run's own tracking stage just before it (same frames, same benchmark run), and whether both
  give the same animation;
- on the first motion (``--rd-motions``): rate-distortion of the tracked animation, bpvf against
  the mean distance to the input scans: the pano4d codec at several rates, trajectory PCA
  (``pano4d.codec.baselines.trajectory_pca``), and Draco per frame of the input scans
  (what a studio stores today) at 8-14 bits.

Writes ``docs/benchmarks/pipeline.{json,md}`` and ``docs/img/pipeline_rd.png``. Run it with
nothing else on the machine: the times are the point.

Usage::

    python bench/pipeline.py
    python bench/pipeline.py --motions squat --frames 20 --no-dask --no-rd    # quick look
"""

from __future__ import annotations

import argparse
import json
import platform
import shutil
import sys
import time
import warnings
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "docs" / "benchmarks"
IMG = ROOT / "docs" / "img"
WORK = ROOT / "bench" / "work" / "pipeline"

#: name -> (motion, seed); none of these was used to choose the tracker's settings (march, seed 3)
MOTIONS = {"squat": ("squat", 21), "wave": ("wave", 22), "run": ("run", 23)}


def ensure(folder: Path, motion: str, seed: int, frames: int) -> None:
    from pano4d.synth import make_motion
    from pano4d.synth.scan import ScanOptions

    if (folder / "groundtruth.npz").exists():
        return
    make_motion(folder, motion, frames, fps=30.0, options=ScanOptions(method="mc", vertices=(15_000, 25_000)),
                seed=seed, progress=True)


def surfaces_of(folder: Path):
    from pano4d.pipeline import load_scans

    return load_scans(folder)[0]


def dask_vs_serial(folder: Path, run_dir: Path, serial_seconds: float) -> dict:
    """The tracking stage on a 2-worker Dask local cluster, from fresh surfaces, against the
    serial run's own tracking stage (``serial_seconds``, same benchmark run) and its animation."""
    from pano4d.match import Matcher
    from pano4d.parallel import close_client, local_client
    from pano4d.track import load_tracked, track

    a = load_tracked(run_dir / "anim.npz")
    m = Matcher(None, device="cpu")
    t = time.perf_counter()
    client = local_client(2)
    t_start = time.perf_counter() - t
    try:
        t = time.perf_counter()
        b = track(surfaces_of(folder), m, fps=30.0, progress=True, client=client)
        t_dask = time.perf_counter() - t
    finally:
        close_client(client)
    n = a.n_frames
    return {"frames": n, "serial_s": serial_seconds, "dask2_s": t_dask, "cluster_start_s": t_start,
            "serial_s_per_frame": serial_seconds / n, "dask2_s_per_frame": t_dask / n,
            "speedup": serial_seconds / t_dask, "speedup_with_start": serial_seconds / (t_dask + t_start),
            # the serial animation comes back from anim.npz: equal to float rounding (1 nm) counts as the same
            "same_vertices": bool(np.abs(a.vertices - b.vertices).max() <= 1e-9),
            "max_vertex_difference_m": float(np.abs(a.vertices - b.vertices).max())}


def rate_distortion(folder: Path, run_dir: Path, rates: list[float], run_bpvf: float) -> dict:
    """bpvf vs mean / Hausdorff distance to the input scans, on the tracked animation."""
    from pano4d.codec import EncodeOptions, decode, encode
    from pano4d.codec.baselines import trajectory_pca
    from pano4d.eval import scan_distances
    from pano4d.track import load_tracked

    scans = surfaces_of(folder)
    tr = load_tracked(run_dir / "anim.npz")
    anim = tr.animation()
    N, V = anim.n_frames, anim.n_vertices

    def dist(frames: np.ndarray, faces: np.ndarray) -> tuple[float, float]:
        d = [scan_distances(frames[n], faces, scans[n]) for n in range(N)]
        return 1000 * float(np.mean([x["mean"] for x in d])), 1000 * float(np.mean([x["hausdorff"] for x in d]))

    rows = {"tracked (uncompressed)": [], "pano4d": [], "trajectory PCA": [], "Draco per frame (input scans)": []}
    m, h = dist(anim.vertices, anim.faces)
    rows["tracked (uncompressed)"].append({"bpvf": 32 * 3.0, "mean_mm": m, "hausdorff_mm": h})
    for r in rates:
        if r == run_bpvf:  # the run's own stream
            stream = (run_dir / "sequence.p4d").read_bytes()
            rep = json.loads((run_dir / "run.json").read_text())["encode"]
            sec, got, met = rep["seconds"].get("total", float("nan")), rep["bpvf"], rep.get("rate_met", True)
        else:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                t = time.perf_counter()
                stream, rp = encode(anim, EncodeOptions(bpvf=r, seed=0, progress=False))
                sec = time.perf_counter() - t
            got, met = rp.bpvf, rp.rate_met
        dec = decode(stream).animation
        m, h = dist(dec.vertices, dec.faces)
        rows["pano4d"].append({"target": r, "bpvf": got, "mean_mm": m, "hausdorff_mm": h, "encode_s": sec,
                               "rate_met": met})
        print(f"  pano4d {r:g}: {got:.3f} bpvf, {m:.3f} mm mean, {h:.2f} mm Hausdorff ({sec:.0f} s)", flush=True)
    for c in (2, 4, 8, 16):
        nbytes, out = trajectory_pca(anim.vertices, anim.faces, c)
        m, h = dist(out.astype(np.float32), anim.faces)
        rows["trajectory PCA"].append({"components": c, "bpvf": 8 * nbytes / (N * V), "mean_mm": m, "hausdorff_mm": h})
    import DracoPy

    nv = sum(s.n_vertices for s in scans)
    for bits in (8, 9, 10, 11, 12, 14):
        total, ds = 0, []
        for s in scans:
            blob = DracoPy.encode(s.vertices, s.faces, quantization_bits=bits, compression_level=10)
            total += len(blob)
            mm = DracoPy.decode(blob)
            # the decoded scan against the input scan, both directions (as for the stream)
            ds.append(scan_distances(np.asarray(mm.points, np.float64), np.asarray(mm.faces, np.int64), s))
        rows["Draco per frame (input scans)"].append({"bits": bits, "bpvf": 8 * total / nv,
                                                      "mean_mm": 1000 * float(np.mean([x["mean"] for x in ds])),
                                                      "hausdorff_mm": 1000 * float(np.mean([x["hausdorff"] for x in ds]))})
    # Draco's rate at pano4d's 1-bpvf distance (log-linear interpolation in distance)
    d = rows["Draco per frame (input scans)"]
    one = min(rows["pano4d"], key=lambda x: abs(x["target"] - 1.0))
    xs = np.log([x["mean_mm"] for x in d])[::-1]
    ys = np.array([x["bpvf"] for x in d])[::-1]
    at = float(np.interp(np.log(one["mean_mm"]), xs, ys)) if xs[0] <= np.log(one["mean_mm"]) <= xs[-1] else None
    # bpvf counts each method's own vertices (the scans' for Draco, the tracked mesh's for pano4d):
    # the size ratio weighs them
    size_ratio = (at * nv) / (one["bpvf"] * N * V) if at else None
    return {"frames": N, "vertices": V, "input_vertices_mean": nv / N, "rows": rows,
            "draco_bpvf_at_pano4d_1bpvf_distance": at,
            "ratio_draco_to_pano4d_at_equal_distance": (at / one["bpvf"]) if at else None,
            "size_ratio_draco_to_pano4d_at_equal_distance": size_ratio, "pano4d_1bpvf": one}


def plot_rd(rd: dict, path: Path, title: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.5, 4))
    style = {"pano4d": "-o", "trajectory PCA": "-s", "Draco per frame (input scans)": "-^"}
    for name, st in style.items():
        r = rd["rows"][name]
        ax.plot([x["bpvf"] for x in r], [x["mean_mm"] for x in r], st, label=name)
    t = rd["rows"]["tracked (uncompressed)"][0]
    ax.axhline(t["mean_mm"], color="gray", ls=":", label="tracked animation, uncompressed")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("bits per vertex per frame")
    ax.set_ylabel("mean distance to the input scans (mm)")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    ax.set_title(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


#: sequences where something appears half-way: name -> (motion, seed, what appears)
APPEARING = {"ball_picked_up": ("dance", 31, "ball"), "box_put_down": ("boxing", 32, "box")}


def appearing_sequence(folder: Path, motion: str, seed: int, what: str, frames: int, at: int) -> None:
    """``frames`` scans of a held-out subject doing ``motion`` at 30 fps; from frame ``at`` on,
    ``what`` is in the scene and in every scan: ``"ball"``, an 11 cm ball held against the
    right hand (scanned with the body: the surfaces merge where they touch), or ``"box"``, a
    40 x 40 x 45 cm box on the floor 0.45 m beside the actor (a separate piece). The scans are
    ``mc`` reconstructions of 15k-20k vertices (the pipeline benchmark's scanner)."""
    from pano4d.io import save_mesh
    from pano4d.synth import get_body_model, motion_poses, pose_bodies, sample_subjects
    from pano4d.synth.scan import ScanOptions, simulate_scan

    if (folder / "done").exists():
        return
    import trimesh

    folder.mkdir(parents=True, exist_ok=True)
    model = get_body_model()
    subject = sample_subjects(1, seed=seed, namespace="motion", model=model)[0]
    poses, heights = motion_poses(motion, frames, 30.0, seed=seed)
    trans = np.zeros((frames, 3))
    trans[:, 2] = heights
    posed = pose_bodies(subject, poses, translation=trans, ground=True, model=model)
    faces = np.asarray(model.faces)
    rest = pose_bodies(subject, np.zeros_like(poses[:1]), ground=True, model=model)[0]
    hand = int(np.argmin(rest[:, 0]))  # the fingertip farthest along -x: the right hand's side
    centre0 = posed[0].mean(0)
    opts = ScanOptions(method="mc", vertices=(15_000, 20_000))
    for n in range(frames):
        v, f = posed[n], faces
        if n >= at:
            if what == "ball":
                r = 0.11
                tip = v[hand]
                out = tip - v.mean(0)
                out[2] = 0.0
                c = tip + 0.8 * r * out / max(np.linalg.norm(out), 1e-9)
                m = trimesh.creation.icosphere(subdivisions=4, radius=r)
                m.apply_translation(c)
            else:
                m = trimesh.creation.box(extents=(0.40, 0.40, 0.45))
                m.apply_translation(centre0 * np.array([1, 1, 0]) + np.array([0.45 + 0.2, 0.0, 0.225]))
            v = np.concatenate([v, np.asarray(m.vertices)])
            f = np.concatenate([f, np.asarray(m.faces) + len(posed[n])])
        rng = np.random.default_rng(np.random.SeedSequence(entropy=seed, spawn_key=(7, n)))
        scan = simulate_scan(v, f, opts, rng)
        save_mesh(folder / f"frame_{n:04d}.ply", scan.vertices, scan.faces)
    (folder / "done").write_text("ok")


def segments_part(bpvf: float, frames: int, at: int) -> dict:
    """Each :data:`APPEARING` sequence through ``pano4d run`` twice: with segments (the
    default) and with one reference for the whole sequence (``segments.enabled = false``,
    today's code path; its tracking reuses the first pass's per-frame work files, the same
    computation). Per frame: the segment, the scan's farthest point from the decoded and
    from the tracked surface, the share of the scan beyond 1 cm; and the bits of both."""
    import dataclasses

    from pano4d.pipeline import run_sequence
    from pano4d.track import SegmentSettings, TrackSettings

    out: dict = {"frames": frames, "appears_at": at, "bpvf": bpvf, "sequences": {}}
    for name, (motion, seed, what) in APPEARING.items():
        folder = WORK / f"{name}_{frames}"
        appearing_sequence(folder, motion, seed, what, frames, at)
        runs = {}
        for mode in ("segments", "one_reference"):
            run_dir = WORK / f"{name}_{frames}_{mode}"
            # everything from scratch but the per-frame tracking files (keyed by what they depend on)
            stale = [*(run_dir.iterdir() if run_dir.exists() else ()),
                     *((run_dir / "work").iterdir() if (run_dir / "work").exists() else ())]
            for x in stale:
                if x.name not in ("work", "track"):
                    shutil.rmtree(x) if x.is_dir() else x.unlink()
            st = TrackSettings()
            if mode == "one_reference":
                st = dataclasses.replace(st, segments=SegmentSettings(enabled=False))
                shutil.copytree(WORK / f"{name}_{frames}_segments" / "work" / "track", run_dir / "work" / "track",
                                dirs_exist_ok=True)
            print(f"{name}: pano4d run ({mode})", flush=True)
            t = time.perf_counter()
            info = run_sequence(folder, run_dir, bpvf=bpvf, fps=30.0, progress=True, track_settings=st)
            f = info["figures"]
            runs[mode] = {"seconds": time.perf_counter() - t, "segments": f["segments"],
                          "segment_table": f["segment_table"], "bpvf": f["bpvf"], "stream_bytes": f["stream_bytes"],
                          "kg": f["kg"], "hausdorff_mm_mean": f["hausdorff_mm_mean"],
                          "per_frame": [{k: r.get(k) for k in ("segment", "scan_farthest_decoded_mm", "scan_farthest_mm",
                                                                  "uncovered_10mm", "crumpled", "hausdorff_mm")}
                                        for r in info["per_frame"]]}
            pf = runs[mode]["per_frame"]
            print(f"  {f['segments']} segments, {f['bpvf']:.3f} bpvf, scan farthest from decoded: max "
                  f"{max(r['scan_farthest_decoded_mm'] for r in pf):.1f} mm, frames over 10 mm: "
                  f"{sum(r['scan_farthest_decoded_mm'] > 10 for r in pf)}", flush=True)
        out["sequences"][name] = {"motion": motion, "seed": seed, "appears": what, **runs}
    return out


def segments_markdown(seg: dict) -> list[str]:
    L = ["", f"## Segments: something appears half-way ({seg['frames']} frames at 30 fps, from frame "
         f"{seg['appears_at']} on; target {seg['bpvf']:g} bpvf)", "",
         "`python bench/pipeline.py --segments`. Each sequence through `pano4d run` with segments (the default) and "
         "with one reference for the whole sequence. *Scan farthest*: the exact distance of the scan's farthest "
         "vertex from the **decoded** surface (the goal: at most 10 mm on every frame); *over 10 mm*: frames above it.",
         "", "| sequence | run | segments (frames) | scan farthest, before / after it appears (max mm) | frames over 10 mm "
         "| scan beyond 1 cm (worst, tracked) | bpvf | stream KiB | bits vs one reference |",
         "|---|---|---|---|---|---|---|---|---|"]
    for name, e in seg["sequences"].items():
        one = e["one_reference"]["stream_bytes"]
        for mode in ("one_reference", "segments"):
            r = e[mode]
            pf = r["per_frame"]
            a = seg["appears_at"]
            spans = ", ".join(f"{t['start']}-{t['stop'] - 1}" for t in r["segment_table"])
            L.append(f"| {name} ({e['appears']}) | {mode.replace('_', ' ')} | {r['segments']} ({spans}) | "
                     f"{max(x['scan_farthest_decoded_mm'] for x in pf[:a]):.1f} / "
                     f"{max(x['scan_farthest_decoded_mm'] for x in pf[a:]):.1f} | "
                     f"{sum(x['scan_farthest_decoded_mm'] > 10 for x in pf)} of {len(pf)} | "
                     f"{100 * max(x['uncovered_10mm'] or 0 for x in pf):.2f} % | {r['bpvf']:.3f} | "
                     f"{r['stream_bytes'] / 1024:.1f} | {r['stream_bytes'] / one:.2f}x |")
    return L


def throughput_part(frames: int) -> dict:
    """Frames per hour of ``pano4d run`` (CLI, from scratch, the whole job) on one
    held-out sequence: serial (one process) and on a local Dask cluster of 1 and of 2
    single-threaded worker processes. The same sequence, one after another in this run."""
    import subprocess

    folder = WORK / f"throughput_{frames}"
    ensure(folder, "squat", 21, frames)
    rows = {}
    for name, extra in (("serial", ["--scheduler", "serial"]), ("1 worker", ["--scheduler", "local", "--workers", "1"]),
                        ("2 workers", ["--scheduler", "local", "--workers", "2"])):
        out = WORK / f"throughput_{frames}_{name.replace(' ', '_')}"
        if out.exists():
            shutil.rmtree(out)
        t = time.perf_counter()
        r = subprocess.run([sys.executable, "-m", "pano4d.cli", "run", str(folder), "--out", str(out), "--bpvf", "1",
                            *extra], capture_output=True, text=True)
        sec = time.perf_counter() - t
        if r.returncode:
            raise RuntimeError(r.stderr[-2000:])
        info = json.loads((out / "run.json").read_text())
        rows[name] = {"seconds": sec, "frames": frames, "frames_per_hour": 3600.0 * frames / sec,
                      "track_seconds": info["seconds"]["track"], "rest_seconds": sec - info["seconds"]["track"]}
        print(f"{name}: {sec:.0f} s, {rows[name]['frames_per_hour']:.0f} frames/hour", flush=True)
    return {"frames": frames, "vertices_mean": info["figures"]["input_vertices_mean"], "rows": rows}


def throughput_markdown(tp: dict) -> list[str]:
    rows = tp["rows"]
    best = max(rows.values(), key=lambda r: r["frames_per_hour"])["frames_per_hour"]
    capture = 3600 * 30
    L = ["", f"## Throughput: `pano4d run` end to end ({tp['frames']} frames of `squat`, "
         f"{tp['vertices_mean']:.0f} vertices on average, this 2-core machine)", "",
         "`python bench/pipeline.py --throughput`: the CLI from scratch (tracking, codec at 1 bpvf, evaluation, "
         "report, viewer, exports), one configuration after another in one run.", "",
         "| workers | seconds | frames / hour | tracking stage (s) | the rest (s) |", "|---|---|---|---|---|"]
    for name, r in rows.items():
        L.append(f"| {name} | {r['seconds']:.0f} | {r['frames_per_hour']:.0f} | {r['track_seconds']:.0f} | "
                 f"{r['rest_seconds']:.0f} |")
    L += ["", f"A one-hour capture at 30 fps is {capture:,} frames: at the best rate above ({best:.0f} frames/hour "
          f"per 2-core machine) that is {capture / best:,.0f} machine-hours; cut into sequences and run as one "
          f"`pano4d batch` per machine (sequences are independent), N machines take about {capture / best:,.0f} / N "
          f"hours (N = 10: {capture / best / 10:,.0f} h; N = 100: {capture / best / 100:,.1f} h). One `pano4d run` "
          "on a larger cluster speeds only its per-frame stage: the sequence stages (refinement, registration, "
          "codec, evaluation) run on its client."]
    return L


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--motions", nargs="*", default=list(MOTIONS))
    ap.add_argument("--frames", type=int, default=60)
    ap.add_argument("--bpvf", type=float, default=1.0)
    ap.add_argument("--dask-motions", type=int, default=1, help="how many motions get the Dask comparison")
    ap.add_argument("--rd-motions", type=int, default=1, help="how many motions get the rate-distortion sweep")
    ap.add_argument("--rates", type=float, nargs="*", default=[0.5, 1.0, 2.0, 4.0])
    ap.add_argument("--no-dask", action="store_true")
    ap.add_argument("--no-rd", action="store_true")
    ap.add_argument("--out", type=Path, default=OUT)
    ap.add_argument("--segments", action="store_true",
                    help="only the segments part (sequences where something appears half-way), kept beside the rest")
    ap.add_argument("--segment-frames", type=int, default=24)
    ap.add_argument("--segment-bpvf", type=float, default=2.0)
    ap.add_argument("--throughput", action="store_true",
                    help="only the throughput part (frames per hour, serial and 1 / 2 Dask workers), kept beside the rest")
    ap.add_argument("--throughput-frames", type=int, default=12)
    a = ap.parse_args()
    if a.throughput:
        path = a.out / "pipeline.json"
        res = json.loads(path.read_text()) if path.exists() else {}
        res["throughput"] = throughput_part(a.throughput_frames)
        path.write_text(json.dumps(res, indent=1, default=float))
        (a.out / "pipeline.md").write_text(markdown(res))
        print("\n".join(throughput_markdown(res["throughput"])))
        return
    if a.segments:
        path = a.out / "pipeline.json"
        res = json.loads(path.read_text()) if path.exists() else {}
        res["segments"] = segments_part(a.segment_bpvf, a.segment_frames, a.segment_frames // 2)
        a.out.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(res, indent=1, default=float))
        (a.out / "pipeline.md").write_text(markdown(res))
        print("\n".join(segments_markdown(res["segments"])))
        return

    import torch

    from pano4d.pipeline import _versions, run_sequence

    res: dict = {"machine": {"cpu": platform.processor() or platform.machine(), "threads": torch.get_num_threads(),
                             "python": platform.python_version()},
                 "versions": _versions(), "frames": a.frames, "bpvf": a.bpvf, "motions": {}}
    for i, name in enumerate(a.motions):
        motion, seed = MOTIONS[name]
        folder = WORK / f"{name}_{a.frames}"
        ensure(folder, motion, seed, a.frames)
        run_dir = WORK / f"{name}_{a.frames}_run"
        if run_dir.exists():
            shutil.rmtree(run_dir)  # from scratch: the timings are the point
        print(f"{name}: pano4d run", flush=True)
        info = run_sequence(folder, run_dir, bpvf=a.bpvf, fps=30.0, client=None, progress=True)
        entry = {"figures": info["figures"], "seconds": info["seconds"], "seconds_per_frame": info["seconds_per_frame"],
                 "tracking_seconds": info["tracking_seconds"], "encode": info["encode"]}
        f = info["figures"]
        print(f"  {info['seconds_per_frame']['total']:.2f} s/frame, {f['bpvf']:.3f} bpvf, KG {f['kg']:.2f}, "
              f"mean {f['mean_mm']:.3f} mm, Hausdorff {f['hausdorff_mm_mean']:.2f} mm, "
              f"gt {f.get('gt_error_cm', float('nan')):.2f} cm", flush=True)
        if not a.no_dask and i < a.dask_motions:
            print(f"{name}: tracking serial vs 2 Dask workers", flush=True)
            entry["dask"] = dask_vs_serial(folder, run_dir, info["seconds"]["track"])
            print(f"  {entry['dask']}", flush=True)
        if not a.no_rd and i < a.rd_motions:
            print(f"{name}: rate-distortion", flush=True)
            entry["rd"] = rate_distortion(folder, run_dir, sorted(set(a.rates) | {a.bpvf}), a.bpvf)
            IMG.mkdir(parents=True, exist_ok=True)
            plot_rd(entry["rd"], IMG / "pipeline_rd.png",
                    f"'{name}', {a.frames} frames: tracked animation vs Draco on the input scans")
        res["motions"][name] = entry
        a.out.mkdir(parents=True, exist_ok=True)
        (a.out / "pipeline.json").write_text(json.dumps(res, indent=1, default=float))
    (a.out / "pipeline.md").write_text(markdown(res))
    print(markdown(res))


def markdown(res: dict) -> str:
    L = [f"# pano4d run end to end ({res['frames']} frames per motion, target {res['bpvf']:g} bpvf)", "",
         f"`python bench/pipeline.py` on {res['machine']['cpu']} ({res['machine']['threads']} threads), serial run. "
         "Distances: decoded frames vs the **input scans** (both directions, vertices to surface); KG against the "
         "tracked animation; ground truth: tracked points vs the true anatomical points.", "",
         "| motion | scans (vertices) | s/frame total | track | compress | evaluate | report+viewer+export | bpvf | KG | "
         "mean (mm) | Hausdorff (mm) | tracked mean (mm) | vs truth (cm) | Draco 11-bit (bpvf) |",
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for name, e in res["motions"].items():
        f, s = e["figures"], e["seconds_per_frame"]
        other = s.get("report", 0) + s.get("viewer", 0) + s.get("export", 0)
        L.append(f"| {name} | {f['frames']} ({f['input_vertices_mean']:.0f}) | {s['total']:.2f} | {s['track']:.2f} | "
                 f"{s['compress']:.2f} | {s['evaluate']:.2f} | {other:.2f} | {f['bpvf']:.3f} | {f['kg']:.2f} | "
                 f"{f['mean_mm']:.3f} | {f['hausdorff_mm_mean']:.2f} | {f['tracked_mean_mm']:.3f} | "
                 f"{f.get('gt_error_cm', float('nan')):.2f} | {f['draco11_bpvf_of_scans']:.2f} |")
    for name, e in res["motions"].items():
        if "dask" in e:
            d = e["dask"]
            L += ["", f"## Tracking stage: serial vs 2 Dask workers ('{name}', same run)", "",
                  "| serial (s/frame) | 2 workers (s/frame) | speed-up | with cluster start-up | same animation |",
                  "|---|---|---|---|---|",
                  f"| {d['serial_s_per_frame']:.2f} | {d['dask2_s_per_frame']:.2f} | {d['speedup']:.2f}x | "
                  f"{d['speedup_with_start']:.2f}x | {'yes' if d['same_vertices'] else 'no'} "
                  f"(largest vertex difference {d['max_vertex_difference_m']:.1e} m) |"]
        if "rd" in e:
            rd = e["rd"]
            L += ["", f"## Rate-distortion on the tracked '{name}' ({rd['frames']} frames, {rd['vertices']} vertices)",
                  "", "![rd](../img/pipeline_rd.png)", "", "| method | setting | bpvf | mean to scans (mm) | "
                  "Hausdorff to scans (mm) |", "|---|---|---|---|---|"]
            for meth, rows in rd["rows"].items():
                for r in rows:
                    setting = (f"target {r['target']:g}" if "target" in r else f"{r['components']} components"
                               if "components" in r else f"{r['bits']} bits" if "bits" in r else "float32")
                    L.append(f"| {meth} | {setting} | {r['bpvf']:.3f} | {r['mean_mm']:.3f} | {r['hausdorff_mm']:.2f} |")
            if rd.get("ratio_draco_to_pano4d_at_equal_distance"):
                L += ["", f"At the 1-bpvf stream's mean distance ({rd['pano4d_1bpvf']['mean_mm']:.3f} mm), Draco per "
                      f"frame of the input scans needs {rd['draco_bpvf_at_pano4d_1bpvf_distance']:.2f} bpvf "
                      f"(interpolated between its bit depths): "
                      f"{rd['ratio_draco_to_pano4d_at_equal_distance']:.1f}x the stream's bpvf; in bytes "
                      f"(the scans have {rd['input_vertices_mean']:.0f} vertices on average, the tracked mesh "
                      f"{rd['vertices']}) {rd['size_ratio_draco_to_pano4d_at_equal_distance']:.1f}x the stream."]
            else:
                L += ["", "Draco's distances do not bracket the 1-bpvf stream's mean distance: no equal-distance ratio."]
    if "segments" in res:
        L += segments_markdown(res["segments"])
    if "throughput" in res:
        L += throughput_markdown(res["throughput"])
    return "\n".join(L) + "\n"


if __name__ == "__main__":
    sys.exit(main())
