"""Rate control: the stream's size against the ``--bpvf`` asked for, and what it costs.

For each motion (ground-truth animations of ``pano4d.synth``, 13,348 vertices, the same as
``bench/codec.py``) and each target rate, one ``encode`` at the default settings: the rate it
lands at (its ratio to the target, and whether it is over), the KG error, the mean symmetric
Hausdorff distance over 10 frames, the decoded triangles' crumpling against the input's (the
worst frame) and the encode seconds. ``--tracked`` adds held-out motions as ``pano4d run``
codes them: ``pano4d synth motion`` scans (15-20k vertices, a held-out subject) tracked by
``pano4d track`` (made once into ``--work``), whose trajectories carry the tracker's jitter
and slips, unlike the ground truth's. With ``--before REV`` the encoder
of commit ``REV`` runs the same points in the same run (this script in a process that
imports ``pano4d`` from a git worktree of ``REV``), so the ratios compare.

Writes ``docs/benchmarks/rate_control.{json,md}``.

Usage::

    python bench/rate_control.py --before 7dc083c
    python bench/rate_control.py --motions boxing --targets 1.2 --frames 24   # a quick look
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from codec import decoded_crumpling, make_animation, point  # noqa: E402  (bench/codec.py: the same animations and measures)

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "docs" / "benchmarks"


#: held-out seeds of the tracked motions (bench/color.py's, so a clip is the one it measures)
TRACKED_SEEDS = {"kick": 13, "boxing": 12, "dance": 11}


def tracked_clip(work: Path, motion: str, frames: int) -> Path:
    """``tracked.npz`` of a held-out ``motion``: synthesised scans tracked by ``pano4d track``
    (made once into ``work``)."""
    from pano4d.synth import make_motion
    from pano4d.synth.scan import ScanOptions

    folder = work / f"tracked_{motion}_{frames}f"
    out = folder / "tracked.npz"
    if not out.exists():
        if not (folder / "scans" / "groundtruth.npz").exists():
            make_motion(folder / "scans", motion, frames=frames, fps=30.0, options=ScanOptions(vertices=(15_000, 20_000)),
                        seed=TRACKED_SEEDS.get(motion, 20), color="vertex", progress=True)
        exe = Path(sys.executable).with_name("pano4d")
        subprocess.run([str(exe), "track", str(folder / "scans"), "--out", str(out), "--device", "cpu"], check=True)
    return out


def _clip(name: str, frames: int):
    """A ground-truth motion, or (a path ending in ``.npz``) a tracked clip."""
    from pano4d.codec import Animation

    if not name.endswith(".npz"):
        return name, make_animation(name, frames)
    z = np.load(name)
    return f"{Path(name).parent.name.split('_')[1]} (tracked)", Animation(z["faces"], z["vertices"].astype(np.float32),
                                                                          30.0)


def measure(motions: list[str], targets: list[float], frames: int) -> dict:
    """Every (motion, target) point with the ``pano4d`` this process imports (a motion ending in
    ``.npz`` is a tracked clip, :func:`tracked_clip`)."""
    import torch

    from pano4d.codec import EncodeOptions, decode, encode

    torch.set_num_threads(2)
    out: dict = {}
    for name in motions:
        m, anim = _clip(name, frames)
        rows = []
        for t in targets:
            t0 = time.perf_counter()
            stream, rep = encode(anim, EncodeOptions(bpvf=t, device="cpu"))
            sec = time.perf_counter() - t0
            dec = decode(stream).animation.vertices
            p = point(anim, dec, len(stream), target_bpvf=t, code_size=rep.code_size, q_code=rep.q_code,
                      code_bits=float(getattr(rep, "code_bits", rep.q_code)), encode_s=sec,
                      plans=[pl["code_size"] for pl in getattr(rep, "plans", [])] or [rep.code_size],
                      **decoded_crumpling(anim, dec))
            rows.append(p)
            print(f"  {m} at {t:g}: {p['bpvf']:.3f} bpvf ({p['bpvf'] / t:.3f}x), KG {p['kg']:.4f}, "
                  f"Hausdorff {p['hausdorff_mm']:.3f} mm, crumpled {p['crumpled_worst_pct']:.2f} % (worst frame), "
                  f"k {rep.code_size} of {p['plans']}, {sec:.0f} s", flush=True)
        out[m] = rows
    return out


def run_before(rev: str, motions: list[str], targets: list[float], frames: int, work: Path) -> dict:
    """:func:`measure` with the encoder of commit ``rev`` (a worktree in ``work``)."""
    tree = work / f"before_{rev}"
    if not (tree / "src" / "pano4d").is_dir():
        subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", "--force", str(tree), rev], check=True,
                       capture_output=True)
    with tempfile.TemporaryDirectory() as d:
        js = Path(d) / "before.json"
        subprocess.run([sys.executable, __file__, "--measure-only", str(js), "--motions", ",".join(motions),
                        "--targets", ",".join(f"{t:g}" for t in targets), "--frames", str(frames)],
                       check=True, env=dict(os.environ, PYTHONPATH=str(tree / "src")), cwd=str(tree))
        return json.loads(js.read_text())


def at_rate(rows: list[dict], rate: float, key: str = "kg") -> float | None:
    """``key`` of ``rows`` interpolated at ``rate`` (log-log between the two points around it;
    ``None`` outside their range): a measure compared at equal rate."""
    pts = sorted((p["bpvf"], p[key]) for p in rows)
    for (r0, k0), (r1, k1) in zip(pts, pts[1:]):
        if r0 <= rate <= r1 and k0 > 0 and k1 > 0:
            t = (np.log(rate) - np.log(r0)) / max(np.log(r1) - np.log(r0), 1e-12)
            return float(np.exp(np.log(k0) + t * (np.log(k1) - np.log(k0))))
    return None


def _pct(p: dict) -> str:
    return "—" if p.get("crumpled_worst_pct") is None else f"{p['crumpled_worst_pct']:.2f}"


def summary(rows: list[dict]) -> dict:
    r = np.array([p["bpvf"] / p["target_bpvf"] for p in rows])
    return {"max_ratio": float(r.max()), "mean_abs_miss": float(np.abs(r - 1).mean()), "over": int((r > 1).sum()),
            "points": len(rows)}


def table(res: dict) -> str:
    before = res.get("before")
    lines = ["# Rate control", "",
             f"`python bench/rate_control.py{' --before ' + before if before else ''}` on {res['machine']}, "
             f"{res['date']}, {res['frames']} frames at 30 fps per motion (ground-truth animations, 13,348 vertices, "
             "unless marked tracked), "
             "default encoder settings; rows marked tracked: a held-out subject's synthesised scans (15-20k "
             "vertices) through `pano4d track`, coded as `pano4d run` codes them. Got: the whole stream's bpvf (every byte the decoder reads) over the "
             "target; KG error over all frames; Hausdorff: mean symmetric distance over 10 frames; crumpled: the "
             "worst frame's share of decoded triangles whose area leaves [1/3, 3]x the input's or whose normal "
             "flips (what flat shading shows as specks); k: the code size kept, of the plans trained. "
             + (f"Before: commit {before}'s encoder, in the same run." if before else ""), ""]
    head = "| motion | target bpvf | got bpvf (x target) | KG | Hausdorff mm | code bits | encode s |"
    if before:
        head = ("| motion | target bpvf | before: got (x target) | before: KG / Hausdorff mm / crumpled % | "
                "now: got (x target) | now: KG / Hausdorff mm / crumpled % | before's KG at now's rate | "
                "before: k | now: k (plans) / code bits | encode s now / before |")
    lines += [head, "|" + "---|" * (head.count("|") - 1)]
    for m, rows in res["now"].items():
        for i, p in enumerate(rows):
            t = p["target_bpvf"]
            if before:
                b = res["before_points"][m][i]
                eq = at_rate(res["before_points"][m], p["bpvf"])
                plans = "/".join(str(k) for k in p.get("plans", [p["code_size"]]))
                lines.append(f"| {m} | {t:g} | {b['bpvf']:.3f} ({b['bpvf'] / t:.3f}) | {b['kg']:.4f} / "
                             f"{b['hausdorff_mm']:.3f} / {_pct(b)} | {p['bpvf']:.3f} ({p['bpvf'] / t:.3f}) | "
                             f"{p['kg']:.4f} / {p['hausdorff_mm']:.3f} / {_pct(p)} | "
                             f"{'—' if eq is None else f'{eq:.4f}'} | {b['code_size']} | {p['code_size']} ({plans}) / "
                             f"{p['code_bits']:.2f} | {p['encode_s'] / b['encode_s']:.2f} |")
            else:
                lines.append(f"| {m} | {t:g} | {p['bpvf']:.3f} ({p['bpvf'] / t:.3f}) | {p['kg']:.4f} | "
                             f"{p['hausdorff_mm']:.3f} | {p['code_bits']:.2f} | {p['encode_s']:.0f} |")
    lines.append("")
    for who in ("before", "now") if before else ("now",):
        s = res["summary"][who]
        lines.append(f"- {who}: {s['over']} of {s['points']} points over their target, at most "
                     f"{s['max_ratio']:.3f}x it; mean |got / target - 1| = {100 * s['mean_abs_miss']:.1f} %")
    if before:
        r = [p["kg"] / eq for m, rows in res["now"].items() for p in rows
             if (eq := at_rate(res["before_points"][m], p["bpvf"])) is not None]
        cb = [(res["before_points"][m][i].get("crumpled_worst_pct"), p.get("crumpled_worst_pct"))
              for m, rows in res["now"].items() for i, p in enumerate(rows)]
        cb = [(x, y) for x, y in cb if x is not None and y is not None]
        if cb:
            lines.append(f"- crumpled (worst frame): before at most {max(x for x, _ in cb):.2f} %, now at most "
                         f"{max(y for _, y in cb):.2f} %; now above before at {sum(y > x for x, y in cb)} of {len(cb)} "
                         "points")
        if r:
            lines.append(f"- KG now / before's at the same rate (log-log between before's points): geometric mean "
                         f"{float(np.exp(np.mean(np.log(r)))):.3f} over {len(r)} points (range {min(r):.2f}-{max(r):.2f})")
    return "\n".join(lines) + "\n"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--motions", default="jumping_jacks,boxing,dance")
    ap.add_argument("--targets", default="0.8,1.2,2,4")
    ap.add_argument("--frames", type=int, default=48)
    ap.add_argument("--tracked", default="kick", help="held-out motions added as tracked clips ('' for none)")
    ap.add_argument("--before", default=None, help="an earlier commit whose encoder runs beside this one")
    ap.add_argument("--work", type=Path, default=ROOT / "bench" / "work" / "rate_control")
    ap.add_argument("--out", type=Path, default=OUT)
    ap.add_argument("--measure-only", type=Path, default=None, help=argparse.SUPPRESS)
    ap.add_argument("--table-only", action="store_true", help="rebuild the Markdown table from --out's JSON")
    a = ap.parse_args()
    motions = [m for m in a.motions.split(",") if m]
    targets = [float(t) for t in a.targets.split(",") if t]
    if a.measure_only is None:
        motions += [str(tracked_clip(a.work, m, a.frames)) for m in a.tracked.split(",") if m]
    if a.measure_only is not None:  # the --before process
        a.measure_only.write_text(json.dumps(measure(motions, targets, a.frames)))
        return 0
    from pano4d._atomic import write_text

    if a.table_only:
        write_text(a.out / "rate_control.md", table(json.loads((a.out / "rate_control.json").read_text())))
        return 0
    res = {"machine": f"{platform.node() or 'vm'} ({os.cpu_count()} cores)", "date": time.strftime("%Y-%m-%d"),
           "python": platform.python_version(), "frames": a.frames, "targets": targets, "before": a.before}
    if a.before:
        a.work.mkdir(parents=True, exist_ok=True)
        print(f"before ({a.before}):", flush=True)
        res["before_points"] = run_before(a.before, motions, targets, a.frames, a.work)
    print("now:", flush=True)
    res["now"] = measure(motions, targets, a.frames)
    res["summary"] = {"now": summary([p for r in res["now"].values() for p in r])}
    if a.before:
        res["summary"]["before"] = summary([p for r in res["before_points"].values() for p in r])
    a.out.mkdir(parents=True, exist_ok=True)
    write_text(a.out / "rate_control.json", json.dumps(res, indent=1))
    write_text(a.out / "rate_control.md", table(res))
    print(table(res))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
