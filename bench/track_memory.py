"""Peak memory of ``pano4d track`` against the number of frames (10 / 40 / 300 by default).

One synthetic take of 20k-vertex ``mc`` scans (``pano4d synth motion``, 30 fps) is tracked
from its first 10, 40 and 300 frames, each run a fresh ``pano4d track`` process with its own
work folder (everything computed, nothing resumed), in order, nothing else running. The
peak is the process's maximum resident set (``getrusage(RUSAGE_CHILDREN).ru_maxrss`` in a
wrapper that runs only that process). Writes ``docs/benchmarks/track_memory.{json,md}``.

Usage::

    python bench/track_memory.py                      # 10, 40, 300 frames
    python bench/track_memory.py --frames 10,40
"""

from __future__ import annotations

import argparse
import json
import platform
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "docs" / "benchmarks"

WRAPPER = ("import json, resource, subprocess, sys; r = subprocess.run(sys.argv[1:]); "
           "print(json.dumps({'rc': r.returncode, 'maxrss_kb': resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss}))")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--data", type=Path, default=ROOT / "bench" / "work" / "track_memory")
    ap.add_argument("--frames", default="10,40,300")
    ap.add_argument("--motion", default="dance")
    ap.add_argument("--out", type=Path, default=OUT)
    args = ap.parse_args()
    counts = [int(x) for x in args.frames.split(",")]
    scans = args.data / f"{args.motion}_{max(counts)}"
    if not (scans / "groundtruth.npz").exists():
        sys.path.insert(0, str(ROOT / "src"))
        from pano4d.synth import make_motion
        from pano4d.synth.scan import ScanOptions

        make_motion(scans, args.motion, max(counts), 30.0, options=ScanOptions(method="mc", vertices=(18_000, 20_000)),
                    seed=21)
    path = args.out / "track_memory.json"
    old = json.loads(path.read_text()) if path.exists() else {}
    # rows measured earlier (other frame counts) are kept, so the table can be completed run by run
    rows = [r for r in old.get("rows", []) if r["frames"] not in counts] if old.get("motion") == args.motion else []
    for n in counts:
        out = args.data / f"run_{n}"
        subprocess.run(["rm", "-rf", str(out)], check=True)
        out.mkdir(parents=True)
        cmd = [sys.executable, "-c", "from pano4d.cli import main; main()", "track", str(scans), "--frames", f"0:{n}",
               "--out", str(out / "anim.npz"), "--work", str(out / "work"), "--device", "cpu"]
        t = time.perf_counter()
        r = subprocess.run([sys.executable, "-c", WRAPPER, *cmd], capture_output=True, text=True, check=True)
        sec = time.perf_counter() - t
        info = json.loads(r.stdout.strip().splitlines()[-1])
        if info["rc"] != 0:
            raise SystemExit(f"pano4d track failed on {n} frames:\n{r.stderr[-2000:]}")
        rows.append({"frames": n, "peak_mb": info["maxrss_kb"] / 1024.0, "seconds": sec, "s_per_frame": sec / n,
                     "date": time.strftime("%Y-%m-%d"), "commit": _commit()})
        print(f"{n} frames: peak {rows[-1]['peak_mb']:.0f} MB, {sec:.0f} s ({sec / n:.2f} s/frame)", flush=True)
        write(args, sorted(rows, key=lambda x: x["frames"]))  # after every row: a stopped run keeps what it measured
    return 0


def _commit() -> str:
    r = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"], capture_output=True, text=True)
    return r.stdout.strip() or "unknown"


def write(args, rows: list[dict]) -> None:
    for a, b in zip(rows, rows[1:]):
        b["mb_per_frame_since_previous"] = (b["peak_mb"] - a["peak_mb"]) / (b["frames"] - a["frames"])
    res = {"platform": {"python": platform.python_version()}, "motion": args.motion, "vertices": "18,000-20,000",
           "rows": rows}
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "track_memory.json").write_text(json.dumps(res, indent=1))
    lines = ["# Peak memory of `pano4d track` against frames (`bench/track_memory.py`)", "",
             f"One {args.motion} take of 18k-20k-vertex `mc` scans at 30 fps, the first N frames tracked by a fresh "
             "`pano4d track` process each (nothing resumed); peak resident memory of that process. Seconds per "
             "frame are wall time on a shared 2-core machine (other jobs ran beside these), not a speed figure.",
             "", "| frames | peak (MB) | MB per frame since the previous row | s / frame | measured |",
             "|---|---|---|---|---|"]
    for r in rows:
        d = r.get("mb_per_frame_since_previous")
        lines.append(f"| {r['frames']} | {r['peak_mb']:.0f} | {'' if d is None else f'{d:.2f}'} | "
                     f"{r['s_per_frame']:.2f} | {r.get('date', '')} {r.get('commit', '')} |")
    (args.out / "track_memory.md").write_text("\n".join(lines) + "\n")
    print(f"wrote {args.out / 'track_memory.json'}, {args.out / 'track_memory.md'}")


if __name__ == "__main__":
    sys.exit(main())
