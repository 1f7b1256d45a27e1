"""What each map contributes to the tracker's error: registration variants on the same per-frame results.

For each motion of ``bench/track.py`` (its scans and ground truth in ``bench/work/track/<motion>``,
made there if missing), the tracker's per-frame stage runs once (cached in ``--work``) and the
sequence stages (outlier re-solve, registration, smoothing) run once per variant of
:class:`~pano4d.track.register.RegisterSettings`:

- ``default``: the shipped settings;
- the reference map's weight at 0.1 and 1.0 (default 0.3), and at 0 (the neighbour map's chain
  alone, anchored only by the start at the reference);
- the neighbour map's weight at 0 (the reference map alone, with the closest points);
- the agreement gate (``agree_cm``): the reference map's points dropped where they are over
  5 cm from the carried neighbour's, alone and with the reference weight at 1.0;
- re-anchoring (``reanchor_share``) without the default's releasing (``release_cm``),
  releasing without re-anchoring, and neither (the tracker before 2026-12-22); the default
  does both.

Beside them, the two maps themselves against the truth, per frame:

- the reference map (the per-frame stage's points): mean error and the share beyond 5 cm;
- the neighbour map's *step*: frame ``n - 1``'s true surface carried to frame ``n`` through
  the neighbour map (:func:`~pano4d.track.register.carry_points`, as the registration carries
  its previous result), its mean error and its *coherent* part: the length of the mean error
  vector over each of 60 patches of the reference (nearest of 60 random reference vertices),
  averaged over the patches. A coherent error is what a chain of steps accumulates, as a
  random walk, where no anchor holds it.

Accuracy as in ``bench/track.py`` (every tracked point against the truth, cm; jitter mm; the
visible failures of the worst frame, the reference left out).
Writes ``docs/benchmarks/track_register.{json,md}``.

Usage::

    python bench/track_register.py --motions spin_kick,kick
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "bench"))

VARIANTS = {
    "default": {},
    "reference weight 0.1": {"reference_weight": 0.1},
    "reference weight 1.0": {"reference_weight": 1.0},
    "neighbour chain alone (reference weight 0)": {"reference_weight": 0.0},
    "reference map alone (neighbour weight 0)": {"neighbour_weight": 0.0},
    "agreement gate 5 cm": {"agree_cm": 5.0},
    "agreement gate 5 cm and reference weight 1.0": {"agree_cm": 5.0, "reference_weight": 1.0},
    "re-anchored, not released": {"release_cm": 0.0},
    "released, not re-anchored": {"reanchor_share": 0.0},
    "neither (before 2026-12-22)": {"release_cm": 0.0, "reanchor_share": 0.0},
}
PATCHES = 60


def map_errors(surfaces, T: np.ndarray, store_files: dict[int, Path], ref: int) -> list[dict]:
    """Per frame: the reference map's and the neighbour step's errors against the truth ``T (N, V, 3)``."""
    from scipy.spatial import cKDTree

    from pano4d.track.register import carry_points

    rng = np.random.default_rng(0)
    lab = cKDTree(T[ref][rng.choice(len(T[ref]), PATCHES, replace=False)]).query(T[ref])[1]
    out = []
    for n in range(len(surfaces)):
        row: dict = {"frame": n}
        f = store_files.get(n)
        if f is not None and n != ref:
            z = np.load(f)
            e = 100 * np.linalg.norm(z["points"] - T[n], axis=1)
            row.update(reference_map_cm=float(e.mean()), reference_map_over_5cm=float((e > 5).mean()))
            nb = int(z["neighbour"])
            if nb >= 0:
                c, _ = carry_points(T[nb], surfaces[nb], z["neighbour_map"], surfaces[n])
                d = c - T[n]
                coherent = [np.linalg.norm(d[lab == k].mean(0)) for k in range(PATCHES) if (lab == k).any()]
                row.update(step_cm=float(100 * np.linalg.norm(d, axis=1).mean()),
                           step_coherent_cm=float(100 * np.mean(coherent)))
                surfaces[nb].drop_caches()
        out.append(row)
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--motions", default="spin_kick")
    ap.add_argument("--variants", default=",".join(VARIANTS), help="names from VARIANTS, comma-separated")
    ap.add_argument("--fresh", action="store_true", help="recompute the variants cached in --work")
    ap.add_argument("--data", type=Path, default=ROOT / "bench" / "work" / "track")
    ap.add_argument("--work", type=Path, default=ROOT / "bench" / "work" / "track_register",
                    help="per-frame results, one folder per motion (reruns reuse them)")
    ap.add_argument("--out", type=Path, default=ROOT / "docs" / "benchmarks")
    args = ap.parse_args()

    import track as B  # bench/track.py: motions, truth, measures

    from pano4d.match import Matcher
    from pano4d.track import TrackSettings, track

    res: dict = {"date": time.strftime("%Y-%m-%d"), "commit": B._commit(), "motions": {}}
    variants = [v for v in args.variants.split(",") if v]
    for name in [m for m in args.motions.split(",") if m]:
        motion, seed, _, _, _, fps = B.MOTIONS[name]
        gt, seq, surfaces = B.load_motion(args.data, name)
        matcher = Matcher(None, device="auto")
        work = args.work / name
        rows, T, ref, where = {}, None, None, None
        for v in variants:
            if v not in VARIANTS:
                raise SystemExit(f"unknown variant {v!r}: one of {', '.join(VARIANTS)}")
            base = TrackSettings()
            st = dataclasses.replace(base, register=dataclasses.replace(base.register, **VARIANTS[v]))
            # each variant's figures cached beside the per-frame results (keyed by the commit and its settings)
            key = res["commit"] + json.dumps(st.register.to_json(), sort_keys=True)
            done = work / "variants" / ("".join(c if c.isalnum() else "_" for c in v) + ".json")
            if not args.fresh and done.exists() and json.loads(done.read_text()).get("key") == key:
                rows[v] = json.loads(done.read_text())["figures"]
                print(f"  {name} / {v}: from {done}", flush=True)
                continue
            t0 = time.perf_counter()
            tr = track(surfaces, matcher, names=seq.names, progress=True, fps=fps, work=work, settings=st)
            sec = time.perf_counter() - t0
            if T is None:
                ref, kept = tr.reference, tr.scan_vertices()
                T = B.true_trajectories(gt, ref, kept=kept)
                where = B.part_masks(T, tr.faces, surfaces)
            m = B.metrics(np.asarray(tr.vertices, np.float64), T, tr.faces, ref, surfaces, where)
            m["seconds"] = sec
            m["per_frame_part_farthest_mm"] = [r["part_farthest_mm"] for r in m.pop("per_frame_visible")]
            rows[v] = m
            done.parent.mkdir(parents=True, exist_ok=True)
            done.write_text(json.dumps({"key": key, "figures": m}))
            print(f"  {name} / {v}: mean {m['mean_cm']:.3f} p95 {m['p95_cm']:.2f} worst {m['worst_frame_cm']:.2f} cm, "
                  f"jitter {m['jitter_mm']:.2f} mm, crumpled {100 * m['crumpled_max']:.2f} %, part farthest "
                  f"{m['part_farthest_mm_max']:.1f} mm ({sec:.0f} s)", flush=True)
        if T is None:  # every variant from its cache: the reference and the truth for the maps' errors
            head = json.loads((work / "variants" / "reference.json").read_text())
            ref, kept = int(head["reference"]), head.get("reference_vertices")
            T = B.true_trajectories(gt, ref, kept=None if kept is None else np.asarray(kept, np.int64))
        (work / "variants").mkdir(parents=True, exist_ok=True)
        (work / "variants" / "reference.json").write_text(json.dumps({"reference": ref, "reference_vertices":
                                                                      np.asarray(kept).tolist()}))
        files = {}
        for f in work.glob("frame_*.npz"):
            files[int(f.name.split("_")[1])] = f
        maps = map_errors(surfaces, T, files, ref)
        res["motions"][name] = {"motion": motion, "seed": seed, "frames": len(seq), "fps": fps, "reference": ref,
                                "variants": rows, "maps": maps}
    args.out.mkdir(parents=True, exist_ok=True)
    out = args.out / "track_register.json"
    old = json.loads(out.read_text()) if out.exists() else {"motions": {}}
    for k, v in res["motions"].items():
        v["measured"] = {"commit": res["commit"], "date": res["date"]}
        old["motions"][k] = v
    out.write_text(json.dumps(old, indent=1))
    write_table(old, args.out / "track_register.md")
    print(f"wrote {out}")
    return 0


def write_table(res: dict, path: Path) -> None:
    lines = ["# Registration variants on the same per-frame results (`bench/track_register.py`)", "",
             "Each motion's per-frame stage run once; the sequence stages once per variant of `RegisterSettings`. "
             "Errors of every tracked point against the truth (cm), jitter (mm), the worst frame's crumpled share and "
             "the scan's farthest point where the reference has the part (mm), as in `bench/track.py`. Below each "
             "motion: the maps themselves against the truth per frame (reference map: mean and share beyond 5 cm; "
             "the neighbour map's step, the true previous surface carried to the frame: mean error and its part "
             "coherent over patches of about 1/60 of the body), and the default tracker's error. s: the variant's "
             "seconds (the first variant run also computes the per-frame stage).", ""]
    for name, m in res["motions"].items():
        meas = m.get("measured", {})
        lines += [f"## {name} ({m['frames']} frames at {m['fps']:g} fps, reference {m['reference']}; measured at "
                  f"{meas.get('commit', '?')}, {meas.get('date', '?')})", "",
                  "| variant | mean | p95 | worst frame | jitter (mm) | crumpled | part farthest (mm) | s |",
                  "|---|---|---|---|---|---|---|---|"]
        for v, r in m["variants"].items():
            lines.append(f"| {v} | {r['mean_cm']:.3f} | {r['p95_cm']:.2f} | {r['worst_frame_cm']:.2f} | "
                         f"{r['jitter_mm']:.2f} | {100 * r['crumpled_max']:.2f} % | {r['part_farthest_mm_max']:.1f} | "
                         f"{r['seconds']:.0f} |")
        d = m["variants"].get("default")
        lines += ["", "| frame | reference map mean | ref. map > 5 cm | step mean | step coherent | tracked (default) |",
                  "|---|---|---|---|---|---|"]
        for row in m["maps"]:
            n = row["frame"]
            if "reference_map_cm" not in row:
                continue
            tr = f"{d['per_frame_cm'][n]:.2f}" if d else ""
            lines.append(f"| {n} | {row['reference_map_cm']:.2f} | {100 * row['reference_map_over_5cm']:.1f} % | "
                         f"{row.get('step_cm', float('nan')):.2f} | {row.get('step_coherent_cm', float('nan')):.2f} | "
                         f"{tr} |")
        lines.append("")
    path.write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    raise SystemExit(main())
