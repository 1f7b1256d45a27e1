"""Where the descriptor's training budget goes on this machine (issue 17).

Measures images per second of one training step (forward + backward + AdamW, the real
objective of :mod:`pano4d.net.train`: both stacks, 8 classifiers of 500 labels, 2,048
pixels) for image sides 96 / 128 / 160 and widths 32 / 48 / 64, with 1 and 2 threads,
and the CPU options that might help: channels-last memory, bfloat16 autocast and
``torch.compile``. Inputs are real PDMs of a synthetic body (so the foreground share is
realistic), batch 8.

Run alone on the machine (nothing else running)::

    python bench/train_budget.py            # -> docs/benchmarks/train_budget.{json,md}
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
from pano4d.net.hourglass import DescriptorNet, NetConfig
from pano4d.net.inputs import input_of
from pano4d.net.train import _Objective, pixel_targets
from pano4d.pdm.views import render_views

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "docs" / "benchmarks"


def _batch(size: int, batch: int, n_vertices: int, rng: np.random.Generator) -> tuple[torch.Tensor, ...]:
    from pano4d.synth import get_body_model

    model = get_body_model()
    v = model.forward({}).vertices[0]
    stack = render_views(v, model.faces, "pdm", size)
    x = np.asarray(input_of(stack), np.float32)  # (6, 2, H, W)
    x = np.concatenate([x, x[: batch - len(x)]]) if batch > len(x) else x[:batch]
    tv = np.where(stack.mask, stack.vertex % n_vertices, -1).astype(np.int64)
    tv = np.concatenate([tv, tv[: batch - len(tv)]]) if batch > len(tv) else tv[:batch]
    segs = rng.integers(0, 500, size=(8, n_vertices))
    fg, sel, labels, reg_labels, image = pixel_targets(tv, segs, 2048, rng)
    return tuple(torch.from_numpy(a) for a in (x, fg, sel, labels, reg_labels, image))


def measure(size: int, width: int, threads: int, channels_last: bool = False, bf16: bool = False,
            compile_: bool = False, batch: int = 8, steps: int = 4, warm: int = 2) -> dict:
    """Seconds per training step and images per second for one configuration."""
    torch.set_num_threads(threads)
    torch.manual_seed(0)
    rng = np.random.default_rng(0)
    cfg = NetConfig(width=width)
    net = DescriptorNet(cfg)
    obj = _Objective(net, 0.0)
    x, *rest = _batch(size, batch, 13348, rng)
    if channels_last:
        net = net.to(memory_format=torch.channels_last)
        x = x.contiguous(memory_format=torch.channels_last)
    run = torch.compile(obj) if compile_ else obj
    opt = torch.optim.AdamW(net.parameters(), lr=1e-3)
    times = []
    t_first = None
    for i in range(warm + steps):
        t0 = time.perf_counter()
        with torch.autocast("cpu", dtype=torch.bfloat16, enabled=bf16):
            loss, _, _ = run(x, *rest)
        opt.zero_grad(set_to_none=True)
        loss.backward()
        opt.step()
        dt = time.perf_counter() - t0
        if i == 0:
            t_first = dt
        if i >= warm:
            times.append(dt)
    s = float(np.median(times))
    return {"size": size, "width": width, "threads": threads, "channels_last": channels_last, "bf16": bf16,
            "compile": compile_, "batch": batch, "params_M": sum(p.numel() for p in net.parameters()) / 1e6,
            "seconds_per_step": s, "images_per_second": batch / s, "first_step_seconds": t_first}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="only 96 px, widths 32/48 (a smoke run)")
    args = ap.parse_args()
    sizes = (96,) if args.quick else (96, 128, 160)
    widths = (32, 48) if args.quick else (32, 48, 64)
    rows = []
    for size in sizes:
        for width in widths:
            for threads in (1, 2):
                for cl in (False, True):
                    r = measure(size, width, threads, channels_last=cl, steps=3, warm=1)
                    rows.append(r)
                    print(json.dumps(r), flush=True)
    ref = dict(size=128, width=48, threads=2) if not args.quick else dict(size=96, width=48, threads=2)
    for extra in (dict(bf16=True), dict(compile_=True)):
        try:
            r = measure(**ref, **extra)
        except Exception as e:  # torch.compile needs a C++ toolchain; record why it could not run
            r = {**ref, **{k.rstrip("_"): v for k, v in extra.items()}, "error": f"{type(e).__name__}: {e}"[:300]}
        rows.append(r)
        print(json.dumps(r))
    res = {"machine": {"cpu": platform.processor() or platform.machine(), "torch": torch.__version__,
                       "cores": torch.get_num_threads()}, "rows": rows,
           "note": "one training step of the real objective (2 stacks, 8 x 500-way classifiers, 2,048 pixels), "
                   "batch 8, median of 4 steps after 2 warm-up steps"}
    OUT.mkdir(parents=True, exist_ok=True)
    write_text(OUT / "train_budget.json", json.dumps(res, indent=1))
    base = {(r["size"], r["width"], r["threads"]): r for r in rows
            if not (r.get("channels_last") or r.get("bf16") or r.get("compile")) and "error" not in r}
    clast = {(r["size"], r["width"], r["threads"]): r for r in rows
             if r.get("channels_last") and not r.get("bf16") and "error" not in r}
    lines = ["# Descriptor training throughput (`bench/train_budget.py`)", "",
             "One optimiser step of the real objective, batch 8, this 2-core CPU, nothing else running. "
             "`img/s` = images per second of forward + backward + AdamW.", "",
             "| side | width | params (M) | img/s, 1 thread | img/s, 2 threads | channels-last, 1 thread | channels-last, 2 threads | best cost per image vs 96² w32 (1 thread, plain) |",
             "|---|---|---|---|---|---|---|---|"]
    b0 = base.get((sizes[0], widths[0], 1))
    for size in sizes:
        for width in widths:
            r1, r2 = base.get((size, width, 1)), base.get((size, width, 2))
            c1, c2 = clast.get((size, width, 1)), clast.get((size, width, 2))
            if not (r1 and r2 and c1 and c2):
                continue
            best1 = max(r1["images_per_second"], c1["images_per_second"])
            lines.append(f"| {size} | {width} | {r2['params_M']:.2f} | {r1['images_per_second']:.1f} | "
                         f"{r2['images_per_second']:.1f} | {c1['images_per_second']:.1f} | {c2['images_per_second']:.1f} | "
                         f"{b0['images_per_second'] / best1:.2f}x |")
    lines += ["", f"Options at side {ref['size']}, width {ref['width']}, {ref['threads']} threads "
              "(ratio to the plain run of the same configuration in the same run):", "",
              "| option | img/s | vs plain |", "|---|---|---|"]
    plain = base[(ref["size"], ref["width"], ref["threads"])]
    for r in rows[len(rows) - 2:]:
        name = "bf16 autocast" if r.get("bf16") else "torch.compile"
        if "error" in r:
            lines.append(f"| {name} | failed: {r['error'][:80]} | - |")
        else:
            lines.append(f"| {name} | {r['images_per_second']:.1f} | "
                         f"{r['images_per_second'] / plain['images_per_second']:.2f}x |")
    write_text(OUT / "train_budget.md", "\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
