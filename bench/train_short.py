"""Short training runs at equal CPU budget: which image side x width learns most per CPU hour (issue 17).

Each configuration trains from scratch on the same data (the two varied training sets of
``docs/model.md``, jitter 2 cm / 3 deg, coarse heads, lambda 0, seed 2) for as many steps
as ``--minutes`` of one thread buy it at the speed that ``docs/benchmarks/train_budget.json``
measured for it (channels-last, 1 thread, batch 8), with a full cosine schedule over those
steps. The table gives the held-out validation accuracy at the end and the wall time each
run took. Two runs go at once, one thread each (``--parallel``), so the pair shares the
machine evenly; nothing else should run.

    python bench/train_short.py --data data/train_mix_s2 --data data/train_mix_s3
        # -> docs/benchmarks/train_short.{json,md}; runs in bench/work/short/
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "docs" / "benchmarks"
CONFIGS = [(96, 32), (96, 48), (128, 32), (128, 48)]


def img_per_s(budget: dict, size: int, width: int) -> float:
    for r in budget["rows"]:
        if (r["size"] == size and r["width"] == width and r["threads"] == 1 and r.get("channels_last")
                and not r.get("bf16") and not r.get("compile")):
            return float(r["images_per_second"])
    raise KeyError(f"train_budget.json has no 1-thread channels-last row for {size} px width {width}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--data", action="append", required=True)
    ap.add_argument("--minutes", type=float, default=12.0, help="one-thread CPU minutes per configuration")
    ap.add_argument("--parallel", type=int, default=2)
    ap.add_argument("--work", default=str(ROOT / "bench/work/short"))
    ap.add_argument("--note", default="", help="a remark kept with the table (e.g. what else ran)")
    args = ap.parse_args()
    budget = json.loads((OUT / "train_budget.json").read_text())
    work = Path(args.work)
    work.mkdir(parents=True, exist_ok=True)
    jobs = []
    for size, width in CONFIGS:
        rate = img_per_s(budget, size, width)
        steps = int(args.minutes * 60 * rate / 8)
        cfg = {"net": {"width": width, "n_coarse": 4, "coarse_labels": 24}, "views": "pdm", "size": size,
               "steps": steps, "batch": 8, "lr": 2e-3, "warmup": max(10, steps // 10), "reg_weight": 0.0,
               "jitter_cm": 2.0, "jitter_deg": 3.0, "channels_last": True, "val_every": max(10, steps // 6),
               "seed": 2}
        name = f"s{size}_w{width}"
        (work / f"{name}.json").write_text(json.dumps(cfg, indent=1))
        jobs.append((name, size, width, rate, steps))
    exe = Path(sys.executable).with_name("pano4d")

    def run_one(job: tuple) -> tuple:
        """Train one configuration (resumed if a checkpoint is there); its wall seconds."""
        name = job[0]
        run = work / name
        if (run / "model.json").exists():
            return (*job, 0.0)
        cmd = [str(exe), "train", "--config", str(work / f"{name}.json"), "--out", str(run), "--threads", "1",
               "--device", "cpu", *sum((["--data", d] for d in args.data), [])]
        if (run / "checkpoint.json").exists():
            cmd.append("--resume")
        t0 = time.time()
        with open(work / f"{name}.log", "w") as log:
            if subprocess.run(cmd, stdout=log, stderr=subprocess.STDOUT).returncode != 0:
                raise SystemExit(f"{name} failed; see {work / (name + '.log')}")
        return (*job, time.time() - t0)

    with ThreadPoolExecutor(args.parallel) as ex:  # --parallel runs at a time, in the order above
        results = list(ex.map(run_one, jobs))
    rows = []
    for name, size, width, rate, steps, wall in sorted(results, key=lambda r: (r[1], r[2])):
        meta = json.loads((work / name / "model.json").read_text())
        curve = [json.loads(ln) for ln in (work / name / "metrics.jsonl").read_text().splitlines() if ln.strip()]
        rows.append({"config": name, "size": size, "width": width, "budget_img_per_s": rate, "steps": steps,
                     "images": steps * 8, "train_seconds": meta["train_seconds"], "wall_seconds": wall,
                     "val_accuracy": meta["validation"]["mean_accuracy"],
                     "val_coarse_accuracy": meta["validation"].get("coarse_accuracy"),
                     "curve": [(r["step"], r["val"]["mean_accuracy"]) for r in curve]})
    res = {"minutes_per_config": args.minutes, "parallel": args.parallel, "data": args.data, "rows": rows,
           "note": args.note}
    from pano4d._atomic import write_text

    write_text(OUT / "train_short.json", json.dumps(res, indent=1))
    lines = ["# Short runs at equal CPU budget (`bench/train_short.py`)", "",
             f"From scratch, same data and validation subjects, {args.minutes:g} one-thread CPU minutes each "
             "(steps from the 1-thread channels-last speed of `train_budget.json`, batch 8, full cosine "
             f"schedule), {args.parallel} runs at a time with one thread each.", "",
             "| side | width | steps | images | train s (measured) | val accuracy | coarse accuracy |",
             "|---|---|---|---|---|---|---|"]
    for r in rows:
        ca = f"{100 * r['val_coarse_accuracy']:.1f} %" if r["val_coarse_accuracy"] is not None else "-"
        lines.append(f"| {r['size']} | {r['width']} | {r['steps']} | {r['images']} | {r['train_seconds']:.0f} | "
                     f"{100 * r['val_accuracy']:.1f} % | {ca} |")
    if args.note:
        lines += ["", f"Note: {args.note}"]
    write_text(OUT / "train_short.md", "\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
