"""The reference frame's choice, measured: the lowest genus (the paper) against the pose in the middle of the take.

The tracker's error grows with how far a frame's pose is from the reference's: on the
``bench/track.py`` motions the per-frame mean climbs from 0.1-0.4 cm next to the reference to
1-2.4 cm at the poses farthest from it (``docs/benchmarks/track.json``). The lowest genus
alone often picks a pose at one end of the take: on marching-cubes scans the genus also
counts sub-centimetre handles and varies from frame to frame by chance. This bench compares,
for each motion of ``bench/track.py`` (its scans and ground truth in ``--data``, made there
if missing):

- ``lowest genus``: ``pano4d track`` from the reference the genus alone gives
  (``choose_reference`` without distributions: the rule before 2026-12-23);
- ``middle pose``: ``pano4d track`` from the default reference
  (:func:`pano4d.track.reference.choose_reference` with the frames' D2 shape distributions:
  within two handles of the lowest genus on noisy scans, the pose nearest on average to all
  the others).

Where two rules pick the same frame the tracker runs once (the same computation). Accuracy
and visible failures as in ``bench/track.py`` (the same functions), plus each reference's
average D2 distance to the take (cm). Writes ``docs/benchmarks/track_reference.{json,md}``.

Usage::

    python bench/track_reference.py --motions demo,boxing,kick,dance,jumping_jacks_holes,spin_kick
"""

from __future__ import annotations

import argparse
import json
import platform
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(Path(__file__).resolve().parent))

import track as bench_track  # noqa: E402  (bench/track.py: motions, ground truth, metrics)

COLUMNS = [("reference", "reference", "{}"), ("genus", "its genus", "{}"), ("spread_cm", "its D2 distance to the take (cm)", "{:.2f}"),
           ("mean_cm", "mean (cm)", "{:.3f}"), ("p95_cm", "p95 (cm)", "{:.2f}"), ("share_over_5cm", "> 5 cm", "{:.1%}"),
           ("worst_frame_cm", "worst frame (cm)", "{:.2f}"), ("jitter_mm", "jitter (mm)", "{:.2f}"),
           ("crumpled_max", "crumpled", "{:.2%}"), ("scan_farthest_mm_max", "scan farthest (mm)", "{:.1f}"),
           ("part_farthest_mm_max", "where the reference has the part: farthest (mm)", "{:.1f}"),
           ("part_uncovered_5mm_max", "there > 5 mm", "{:.2%}")]


def main() -> int:
    from pano4d.match import Matcher
    from pano4d.ops.shape import d2_distance
    from pano4d.track import track
    from pano4d.track.reference import choose_reference

    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--data", type=Path, default=ROOT / "bench" / "work" / "track")
    ap.add_argument("--motions", default="demo,boxing,kick,dance,jumping_jacks_holes,spin_kick")
    ap.add_argument("--out", type=Path, default=ROOT / "docs" / "benchmarks")
    ap.add_argument("--lowest-genus-from", type=Path, default=None,
                    help="a bench/track.py results file (track.json) whose 'pano4d track' rows stand for the lowest "
                         "genus's where their reference is that pick (the tracker's code unchanged since: its "
                         "results are deterministic), instead of running them again")
    args = ap.parse_args()
    earlier = json.loads(args.lowest_genus_from.read_text())["motions"] if args.lowest_genus_from else {}

    res: dict = {"platform": {"python": platform.python_version()}, "commit": bench_track._commit(),
                 "date": time.strftime("%Y-%m-%d"), "motions": {}}
    for name in [m for m in args.motions.split(",") if m]:
        fps = bench_track.MOTIONS[name][-1]
        gt, seq, surfaces = bench_track.load_motion(args.data, name)
        topo = [s.topology for s in surfaces]
        dist = [s.shape_distribution for s in surfaces]
        H = np.stack(dist)
        picks = {"lowest genus": choose_reference(topo), "middle pose": choose_reference(topo, distributions=dist)}
        print(f"== {name}: {len(seq)} frames at {fps:g} fps, references {picks}", flush=True)
        head = {ref: {"reference": ref, "genus": topo[ref].genus,
                      "spread_cm": 100.0 * float(d2_distance(H, H[ref]).mean())} for ref in set(picks.values())}
        done: dict[int, dict] = {}
        rows = {}
        prev = earlier.get(name)
        for label, ref in picks.items():
            if ref not in done and label == "lowest genus" and prev is not None and prev["reference"] == ref:
                r = dict(prev["methods"]["pano4d track"])
                for k in ("per_frame_visible", "seconds", "s_per_frame"):
                    r.pop(k, None)
                done[ref] = {**head[ref], **r,
                             "from": f"{args.lowest_genus_from.name}, measured at {prev.get('measured', {}).get('commit', '?')}"}
            if ref not in done:
                with tempfile.TemporaryDirectory() as work:
                    tr = track(surfaces, Matcher(None, device="auto"), reference=ref, names=seq.names, progress=True,
                               fps=fps, work=work)
                T = bench_track.true_trajectories(gt, ref, kept=tr.scan_vertices())
                where = bench_track.part_masks(T, tr.faces, surfaces)
                r = bench_track.metrics(tr.vertices.astype(np.float64), T, tr.faces, ref, surfaces, where)
                r.pop("per_frame_visible", None)
                done[ref] = {**head[ref], **r}
            rows[label] = done[ref]
            print(label, {k: round(v, 4) for k, v in rows[label].items() if isinstance(v, float)}, flush=True)
        res["motions"][name] = {"frames": len(seq), "fps": fps, "rows": rows}

    args.out.mkdir(parents=True, exist_ok=True)
    md = ["# The reference frame's choice (`bench/track_reference.py`)", "",
          f"Measured at {res['commit']} on {res['date']}. `pano4d track` from the reference each rule picks; "
          "measures as in `bench/track.py` (visible ones: the worst frame, the reference left out). Rows marked * "
          "are `bench/track.py`'s own `pano4d track` rows (the same reference, the same tracker code: "
          "deterministic), not run again.", "",
          "| motion | rule | " + " | ".join(c[1] for c in COLUMNS) + " |", "|---" * (len(COLUMNS) + 2) + "|"]
    for name, m in res["motions"].items():
        for label, r in m["rows"].items():
            md.append(f"| {name} | {label}{' *' if 'from' in r else ''} | " + " | ".join(fmt.format(r[k]) if k in r else "" for k, _, fmt in COLUMNS) + " |")
    means = {}
    for label in ("lowest genus", "middle pose"):
        got = [m["rows"][label] for m in res["motions"].values() if label in m["rows"]]
        if got:
            means[label] = {k: float(np.mean([r[k] for r in got])) for k in ("mean_cm", "p95_cm", "worst_frame_cm", "jitter_mm")}
            means[label]["worst_frame_cm_max"] = float(max(r["worst_frame_cm"] for r in got))
            means[label]["part_farthest_mm_max"] = float(max(r.get("part_farthest_mm_max", 0.0) for r in got))
    res["overall"] = means
    md += ["", "Mean over the motions (worst frame and part farthest: also the worst of all):", "",
           "| rule | mean (cm) | p95 (cm) | worst frame (cm), mean / worst | jitter (mm) | part farthest (mm), worst |",
           "|---|---|---|---|---|---|"]
    for label, r in means.items():
        md.append(f"| {label} | {r['mean_cm']:.3f} | {r['p95_cm']:.2f} | {r['worst_frame_cm']:.2f} / "
                  f"{r['worst_frame_cm_max']:.2f} | {r['jitter_mm']:.2f} | {r['part_farthest_mm_max']:.1f} |")
    (args.out / "track_reference.json").write_text(json.dumps(res, indent=1))
    (args.out / "track_reference.md").write_text("\n".join(md) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
