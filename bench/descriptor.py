"""Descriptor-network benchmark on subjects and poses never seen in training.

On the FAUST-like set (``pano4d synth faust``: 10 evaluation subjects x 10 evaluation
poses, ``mc`` scans; training used the disjoint ``train`` subject namespace and random
poses from the training pose split), for each model:

* per-pixel classification accuracy of every segmentation's classifier (labels through
  the scans' ground truth, as in training) on all views of the scans in the sample;
* descriptor quality: for a fixed seeded sample of inter-subject pairs (different
  subject, different pose), every sampled source foreground pixel is matched to its
  nearest target pixel in descriptor space (all views of the target pooled); the error
  is the 3D distance on the target between the matched pixel's point and the source
  pixel's true point (ground truth interpolated over the hit triangle), in cm:
  mean, median, fraction under 5 cm.

Models: the shipped PDM model (v2: v1 continued for 2,000 steps on varied data with coarse
heads), the previous one (``pdm_v1``, lambda = 0: the ``descriptor_pdm_lambda0`` run
continued for 2,000 more steps), the 1,000-step runs with lambda = 0 and lambda = 1
(``bench/models/descriptor_pdm_lambda0``, ``descriptor_pdm_lambda1``) and the shipped
perspective model (lambda = 1, the same network, data and 1,000-step budget as
``descriptor_pdm_lambda1`` on perspective depth maps: the like-for-like comparison). Writes
``docs/benchmarks/descriptor.json`` and ``descriptor.md``.

Usage::

    python bench/descriptor.py [--data DIR] [--pairs 20] [--pixels 4000]
"""

from __future__ import annotations

import argparse
import json
import platform
import time
from pathlib import Path

import numpy as np
import torch

from pano4d._atomic import write_text
from pano4d.io import load_mesh
from pano4d.match import nearest_features
from pano4d.net.data import pixel_template_vertices, scan_template_vertices
from pano4d.net.model import load_descriptor
from pano4d.synth import load_ground_truth, make_faust

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "docs" / "benchmarks"
MODELS = {
    "pdm v2 (shipped default: v1 continued on varied data, coarse heads)": "pdm",
    "pdm v1 (lambda=0, continued; the default before v2)": "pdm_v1",
    "pdm (lambda=0)": str(ROOT / "bench" / "models" / "descriptor_pdm_lambda0.safetensors"),
    "pdm (lambda=1)": str(ROOT / "bench" / "models" / "descriptor_pdm_lambda1.safetensors"),
    "perspective (lambda=1, shipped)": "perspective",
}


def faust_set(folder: Path) -> Path:
    if not (folder / "groundtruth.npz").exists():
        make_faust(folder, seed=0, progress=True)
    return folder


def inter_pairs(meta: dict, n: int, seed: int = 0) -> list[tuple[int, int]]:
    who, which = np.array(meta["scan_subject"]), np.array(meta["scan_pose"])
    all_pairs = [(a, b) for a in range(len(who)) for b in range(len(who)) if who[a] != who[b] and which[a] != which[b]]
    rng = np.random.default_rng(seed)
    return [all_pairs[i] for i in sorted(rng.choice(len(all_pairs), size=min(n, len(all_pairs)), replace=False))]


def pixel_true_points(stack, scan_faces: np.ndarray, gt, scan: int, body: int) -> np.ndarray:
    """``(n, 3)`` true location on ``body`` of every foreground pixel of scan ``scan``'s stack."""
    m = stack.mask
    gf, gb = gt.scan(scan)
    corners = scan_faces[stack.face[m]]  # (n, 3) scan vertices
    pts = np.zeros((corners.shape[0], 3))
    w = stack.bary[m].astype(np.float64)
    for k in range(3):
        pts += w[:, k:k + 1] * gt.points_on(body, gf[corners[:, k]], gb[corners[:, k]])
    return pts


def run(data: Path, n_pairs: int, n_pixels: int, seed: int, models: dict[str, str] | None = None) -> dict:
    gt = load_ground_truth(data)
    meta = gt.meta
    pairs = inter_pairs(meta, n_pairs, seed)
    used = sorted({i for p in pairs for i in p})
    scans = {i: load_mesh(data / gt.names[i]) for i in used}
    res: dict = {"data": {"folder": str(data), "scans": len(scans), "pairs": pairs, "pixels_per_pair": n_pixels},
                 "platform": {"python": platform.python_version(), "torch": torch.__version__,
                              "cpu_threads": torch.get_num_threads()}, "models": {}}
    for name, path in (models or MODELS).items():
        if not (path in ("pdm", "perspective") or Path(path).exists()):
            print(f"skipping {name}: {path} missing")
            continue
        model = load_descriptor(path, device="auto")
        segs = model.segmentations[:model.net.config.n_segmentations]  # fine rows (coarse ones follow)
        t0 = time.perf_counter()
        stacks, feats = {}, {}
        for i, m in scans.items():
            stacks[i] = model.render(m.vertices, m.faces)
            feats[i] = model(stacks[i])
        sec_describe = (time.perf_counter() - t0) / len(scans)
        # Per-pixel accuracy of every classifier on all scans.
        correct = np.zeros(len(segs))
        total = 0
        with torch.no_grad():
            for n in used:
                st, f = stacks[n], feats[n]
                gf, gb = gt.scan(n)
                tv = pixel_template_vertices(st, scan_template_vertices(gf, gb, gt.faces))[st.mask]
                d = torch.from_numpy(f[st.mask]).to(model.device)
                pred = model.net.classify(d).argmax(-1).cpu().numpy()  # (M, n)
                correct += (pred == segs[:, tv]).sum(1)
                total += len(tv)
        acc = correct / total
        # Pixel nearest-neighbour matching between different bodies.
        errs = []
        rng = np.random.default_rng(seed)
        for a, b in pairs:
            sa, sb = stacks[a], stacks[b]
            true = pixel_true_points(sa, scans[a].faces, gt, a, b)
            fa, fb = feats[a][sa.mask], feats[b][sb.mask]
            pick = rng.choice(len(fa), size=min(n_pixels, len(fa)), replace=False)
            q = torch.from_numpy(fa[pick]).to(model.device)
            base = torch.from_numpy(fb).to(model.device)
            nn_idx = nearest_features(q, base).cpu().numpy()  # the matcher's exact chunked NN
            errs.append(100 * np.linalg.norm(sb.points[sb.mask][nn_idx] - true[pick], axis=1))
        e = np.concatenate(errs)
        res["models"][name] = {
            "path": path, "views": model.views, "size": model.size, "n_views": int(stacks[used[0]].depth.shape[0]),
            "train_seconds": (model.meta.get("train_seconds") or 0) + model.meta.get("init_train_seconds", 0),
            "steps": (model.meta.get("steps") or 0) + model.meta.get("init_steps", 0),
            "reg_weight": model.meta["train"]["reg_weight"], "validation": model.meta.get("validation"),
            "accuracy_per_segmentation": acc.tolist(), "accuracy_mean": float(acc.mean()),
            "pixel_nn_error_cm": {"mean": float(e.mean()), "median": float(np.median(e)),
                                  "under_5cm": float((e < 5).mean()), "under_10cm": float((e < 10).mean()),
                                  "n": len(e)},
            "seconds_per_scan_render_and_network": sec_describe}
        print(name, json.dumps(res["models"][name]["pixel_nn_error_cm"]), f"acc {acc.mean():.3f}")
    return res


def table(res: dict) -> str:
    lines = ["# Descriptor network benchmark", "",
             f"FAUST-like set (`mc` scans of 10 unseen subjects x 10 unseen poses; the {res['data']['scans']} scans of the sample); "
             f"pixel matching on {len(res['data']['pairs'])} inter-subject pairs, "
             f"{res['data']['pixels_per_pair']} source pixels each. Produced by `python bench/descriptor.py`.", "",
             "| model | views | training | per-pixel accuracy (mean of M) | NN error mean (cm) | median (cm) | < 5 cm | < 10 cm |",
             "|---|---|---|---|---|---|---|---|"]
    for name, m in res["models"].items():
        e = m["pixel_nn_error_cm"]
        tr = f"{m['steps']} steps, {m['train_seconds'] / 60:.0f} min" if m.get("train_seconds") else "?"
        lines.append(f"| {name} | {m['n_views']} x {m['size']}² | {tr} | {100 * m['accuracy_mean']:.1f} % | "
                     f"{e['mean']:.2f} | {e['median']:.2f} | {100 * e['under_5cm']:.1f} % | {100 * e['under_10cm']:.1f} % |")
    lines += ["", "Accuracy per segmentation (%):", ""]
    for name, m in res["models"].items():
        lines.append(f"- {name}: " + ", ".join(f"{100 * a:.1f}" for a in m["accuracy_per_segmentation"]))
    return "\n".join(lines) + "\n"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--data", type=Path, default=ROOT / "bench" / "work" / "faust")
    ap.add_argument("--pairs", type=int, default=12)
    ap.add_argument("--pixels", type=int, default=4000)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--model", action="append", default=[], metavar="NAME=PATH",
                    help="another model to run beside the listed ones (repeatable)")
    args = ap.parse_args()
    models = dict(MODELS)
    for item in args.model:
        name, _, path = item.partition("=")
        models[name] = path
    res = run(faust_set(args.data), args.pairs, args.pixels, args.seed, models)
    OUT.mkdir(parents=True, exist_ok=True)
    write_text(OUT / "descriptor.json", json.dumps(res, indent=1))
    write_text(OUT / "descriptor.md", table(res))
    print(table(res))


if __name__ == "__main__":
    main()
