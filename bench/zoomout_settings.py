"""ZoomOut settings ablation: basis size, schedule and decimation, on voting seeds.

FAUST-like pairs of the same kinds as ``bench/correspondence.py``'s but *disjoint from
them* (``--pairs`` of each kind drawn with ``--seed``, skipping the 30 + 30 evaluation
pairs), so that choosing settings here does not tune on the evaluation; the shipped PDM
model's voting maps as seeds, voted on ZoomOut's sample rows only as
:meth:`pano4d.match.Matcher.match` does (one row compares a seed from full voting), then
ZoomOut with each setting. Reports the mean and median error (cm), the mean error of
each pair, and the ZoomOut seconds per pair (bases and voting apart; bases per scan). This is the evidence
behind the defaults of :class:`pano4d.match.ZoomOutSettings`.

Writes ``docs/benchmarks/zoomout_settings.json`` and ``.md``.

Usage::

    python bench/zoomout_settings.py [--data DIR] [--pairs 12]
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import platform
import time
from pathlib import Path

import numpy as np
import torch
from tqdm import tqdm

from pano4d._atomic import write_text
from pano4d.io import load_mesh
from pano4d.match import (
    Matcher,
    ZoomOutSettings,
    laplacian_basis,
    match_by_voting,
    zoomout_refine,
)
from pano4d.match.zoomout import sampling_plan
from pano4d.synth import correspondence_error, load_ground_truth

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "docs" / "benchmarks"

FULL_SEED = "default, seed from full voting"  # every vertex voted, not just ZoomOut's sample rows
SETTINGS = {  # full searches in every iteration unless local_from is set
    "k80 (step 2)": ZoomOutSettings(k=80, fine_from=None),
    "k120 (step 2)": ZoomOutSettings(k=120, fine_from=None),
    "k120 (step 4)": ZoomOutSettings(k=120, step=4, fine_from=None),
    "k160 (2 to 80, then 8) = default": ZoomOutSettings(),
    FULL_SEED: ZoomOutSettings(),
    "k200 (2 to 80, then 10)": ZoomOutSettings(k=200, fine_step=10),
    "k160, 3,000-vertex bases": ZoomOutSettings(resolution=3000),
    "k160, local searches from 80": ZoomOutSettings(local_from=80),
    "k160, local searches from 60": ZoomOutSettings(local_from=60),
    "k160, local searches from 40": ZoomOutSettings(local_from=40),
    "k160, local searches from 30": ZoomOutSettings(local_from=30),
    "k160, local from 40 + 500 jump candidates": ZoomOutSettings(local_from=40, jump_candidates=500),
    "k160, local from 40 + 1,500 jump candidates": ZoomOutSettings(local_from=40, jump_candidates=1500),
}


def main() -> None:
    import sys

    sys.path.insert(0, str(Path(__file__).resolve().parent))
    from correspondence import sample_pairs

    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--data", type=Path, default=ROOT / "bench" / "work" / "faust")
    ap.add_argument("--pairs", type=int, default=12)
    ap.add_argument("--seed", type=int, default=100, help="seed of the tuning sample")
    ap.add_argument("--only", default="", help="setting names to run, separated by \";\" (default: all)")
    args = ap.parse_args()
    gt = load_ground_truth(args.data)
    pairs = {}
    for kind in ("intra", "inter"):
        held_out = set(sample_pairs(gt.meta, kind, 30, 0))  # bench/correspondence.py's evaluation pairs
        pairs[kind] = [p for p in sample_pairs(gt.meta, kind, 10**6, args.seed) if p not in held_out][:args.pairs]
    used = sorted({i for p in pairs.values() for ab in p for i in ab})
    m = Matcher("pdm", device="auto")
    described = {}
    for i in tqdm(used, desc="describe"):
        s = load_mesh(args.data / gt.names[i])
        described[i] = m.describe(s.vertices, s.faces)
    full_seeds: dict = {}  # pair -> seed from full voting (only the FULL_SEED row needs it)
    row_seeds: dict = {}  # (pair, resolution, samples) -> (rows, seed voted on them alone)
    names = [n for n in SETTINGS if not args.only or n in args.only.split(";")]
    res: dict = {"data": {"folder": str(args.data), "pairs": pairs},
                 "platform": {"python": platform.python_version(), "torch": torch.__version__,
                              "threads": torch.get_num_threads()}, "settings": {}}
    basis_cache: dict = {}  # (k, resolution) -> (bases by scan, mean seconds per scan)
    for name in names:
        st = SETTINGS[name]
        if (st.k, st.resolution) not in basis_cache:
            bases, basis_s = {}, []
            for i in used:
                d = described[i]
                t = time.perf_counter()
                bases[i] = laplacian_basis(d.vertices, d.faces, st.k, resolution=st.resolution)
                basis_s.append(time.perf_counter() - t)
            basis_cache[(st.k, st.resolution)] = (bases, float(np.mean(basis_s)))
        bases, basis_mean = basis_cache[(st.k, st.resolution)]
        row: dict = {"settings": dataclasses.asdict(st), "basis_seconds_per_scan": basis_mean}
        for kind, prs in pairs.items():
            errs, secs, voted = [], [], []
            for a, b in tqdm(prs, desc=f"{name} {kind}", leave=False):
                da, db = described[a], described[b]
                if name == FULL_SEED:
                    if (a, b) not in full_seeds:
                        full_seeds[(a, b)] = m.match(da, db, zoomout=False)
                    plan, seed = None, full_seeds[(a, b)]
                else:
                    key = ((a, b), st.resolution, st.samples)
                    if key not in row_seeds:
                        p = sampling_plan(bases[a], da.vertices, st)
                        row_seeds[key] = (p, match_by_voting(da.stack, da.features, da.vertices, da.faces, db.stack,
                                                             db.features, db.vertices, device=m.descriptor.device,
                                                             rows=p.rows))
                    plan, seed = row_seeds[key]
                t = time.perf_counter()
                c = zoomout_refine(da.vertices, da.faces, db.vertices, db.faces, seed, st,
                                   src_basis=bases[a], tgt_basis=bases[b], plan=plan)
                secs.append(time.perf_counter() - t)
                if plan is not None:
                    voted.append(float(seed.voted[plan.rows].mean()))
                errs.append(correspondence_error(c.target_vertex, gt.true_targets(a, b), db.vertices))
            e = np.concatenate(errs)
            row[kind] = {"mean_cm": float(e.mean()), "median_cm": float(np.median(e)),
                         "zoomout_seconds_per_pair": float(np.mean(secs)),
                         "per_pair_mean_cm": [round(float(x.mean()), 3) for x in errs],
                         "sample_voted_fraction": [round(x, 3) for x in voted]}
        res["settings"][name] = row
        print(f"{name}: intra {row['intra']['mean_cm']:.2f} / {row['intra']['median_cm']:.2f}, inter "
              f"{row['inter']['mean_cm']:.2f} / {row['inter']['median_cm']:.2f} cm, "
              f"{row['intra']['zoomout_seconds_per_pair']:.1f} s/pair", flush=True)
    write_text(OUT / "zoomout_settings.json", json.dumps(res, indent=1))
    L = ["# ZoomOut settings (FAUST-like set, voting seeds of the shipped model)", "",
         (f"{args.pairs} intra- and {args.pairs} inter-subject pairs (seed {args.seed}) disjoint from "
          "`bench/correspondence.py`'s evaluation pairs. Produced by `python bench/zoomout_settings.py`."), "",
         "| setting | intra mean / median (cm) | inter mean / median (cm) | ZoomOut s / pair | basis s / scan |",
         "|---|---|---|---|---|"]
    for name, r in res["settings"].items():
        L.append(f"| {name} | {r['intra']['mean_cm']:.2f} / {r['intra']['median_cm']:.2f} | "
                 f"{r['inter']['mean_cm']:.2f} / {r['inter']['median_cm']:.2f} | "
                 f"{np.mean([r['intra']['zoomout_seconds_per_pair'], r['inter']['zoomout_seconds_per_pair']]):.1f} | "
                 f"{r['basis_seconds_per_scan']:.2f} |")
    fr = [x for r in res["settings"].values() for kind in ("intra", "inter") for x in r[kind]["sample_voted_fraction"]]
    if fr:
        L += ["", (f"Seeds voted on ZoomOut's sample rows only (as the Matcher does): {100 * min(fr):.0f}–"
                   f"{100 * max(fr):.0f} % of the sample vertices got votes (mean {100 * np.mean(fr):.0f} %); "
                   "the others take the target of the nearest voted sample vertex. "
                   f"The row \"{FULL_SEED}\" seeds from full voting instead.")]
    write_text(OUT / "zoomout_settings.md", "\n".join(L) + "\n")
    print("\n".join(L))


if __name__ == "__main__":
    main()
