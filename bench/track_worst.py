"""What the tracker's worst frames are made of, from `bench/track.py`'s tracked results.

Reads the tracked animations `bench/track.py` leaves in ``DATA/results/{motion}_tracked.npz``
(no tracking is run) with each motion's scans and ground truth, and measures, per motion:

- **slide or shape**: the error's mean component along the true surface's normal, against the
  mean error (a small share: the tracked surface lies on the scan and slides along it);
- **slivers**: the share of the reference's triangles whose quality ``4 sqrt(3) area / sum of
  squared edges`` is under 0.1, their share of the worst frame's crumpled triangles, and the
  worst frame's crumpled share without them, for the tracker and for the ground truth;
- **the part farthest**: the frame and the scan point farthest from the tracked surface where
  the reference has the part (as `bench/track.py`), shown in the figure.

Writes ``docs/benchmarks/track_worst.{json,md}`` and ``docs/img/track_worst_part.png`` (the
two motions with the farthest part: scan coloured by its distance to the tracked surface,
tracked frame by its error).

    python bench/track_worst.py [--data bench/work/track] [--motions demo,boxing,...]
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "bench"))
OUT = ROOT / "docs" / "benchmarks"
IMG = ROOT / "docs" / "img"
SLIVER_QUALITY = 0.1


def quality(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """``(F,)`` triangle quality ``4 sqrt(3) area / sum of squared edges``: 1 equilateral, 0 flat."""
    t = vertices[faces]
    e2 = sum(np.sum((t[:, i] - t[:, (i + 1) % 3]) ** 2, axis=1) for i in range(3))
    area = 0.5 * np.linalg.norm(np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0]), axis=1)
    return 4.0 * np.sqrt(3.0) * area / np.maximum(e2, 1e-300)


def crumple_split(X: np.ndarray, rest: np.ndarray, faces: np.ndarray, ref: int) -> dict:
    """The worst frame's crumpled share with and without the rest's slivers, and the slivers'
    mean share of each frame's crumpled triangles (the reference frame left out)."""
    from pano4d.eval.visible import CrumpleMeter

    meter = CrumpleMeter(rest, faces)
    valid = meter.area0 > 1e-14
    good = valid & (quality(rest, faces) >= SLIVER_QUALITY)
    worst = worst_good = 0.0
    share = []
    for n in range(len(X)):
        if n == ref:
            continue
        c = meter(X[n]).crumpled
        worst = max(worst, float(c[valid].mean()))
        worst_good = max(worst_good, float(c[good].mean()))
        if (c & valid).any():
            share.append(float((c & valid & ~good).sum() / (c & valid).sum()))
    return {"crumpled_max": worst, "crumpled_max_without_slivers": worst_good,
            "slivers_share_of_crumpled": float(np.mean(share)) if share else 0.0,
            "sliver_share_of_triangles": float((valid & ~good).sum() / valid.sum())}


def motion_figures(data: Path, name: str) -> tuple[dict, dict]:
    import track as B
    import trimesh

    from pano4d.eval.visible import coverage
    from pano4d.io import load_sequence
    from pano4d.surface import Surface
    from pano4d.synth import load_ground_truth

    z = np.load(data / "results" / f"{name}_tracked.npz")
    ref = int(z["reference"])
    P, F = z["vertices"].astype(np.float64), z["faces"].astype(np.int64)
    gt = load_ground_truth(data / name)
    seq = load_sequence(data / name, check_units=False)
    surfaces = [Surface(m.vertices, m.faces, m.name, validate=False) for m in seq]
    T = B.true_trajectories(gt, ref, kept=B.kept_of(z))
    err = nrm = 0.0
    for n in range(len(T)):
        normals = trimesh.Trimesh(T[n], F, process=False).vertex_normals
        d = P[n] - T[n]
        err += float(np.linalg.norm(d, axis=1).mean())
        nrm += float(np.abs(np.einsum("va,va->v", d, normals)).mean())
    err, nrm = err / len(T), nrm / len(T)
    where = B.part_masks(T, F, surfaces)
    best = (-1.0, 0, 0, None)
    for n, s in enumerate(surfaces):
        if n == ref:
            continue
        d = np.where(where[n], coverage(P[n], F, s.vertices, s.faces).distance, np.nan)
        if np.isfinite(d).any() and np.nanmax(d) > best[0]:
            best = (float(np.nanmax(d)), n, int(np.nanargmax(d)), d)
    far, n, i, part_d = best
    s = surfaces[n]
    row = {"reference": ref, "mean_cm": 100 * err, "normal_cm": 100 * nrm, "normal_share": nrm / err,
           "tracker": crumple_split(P, P[ref], F, ref), "ground_truth": crumple_split(T, T[ref], F, ref),
           "part_farthest_mm": 1000 * far, "part_farthest_frame": n,
           "part_farthest_point": s.vertices[i].tolist()}
    return row, {"P": P, "T": T, "F": F, "scan": s, "frame": n, "point": s.vertices[i], "part_distance": part_d}


def figure(items: list[tuple[str, dict]], path: Path) -> None:
    from pano4d.viz.render import image_grid, render_mesh, save_png

    def red(x: np.ndarray, scale: float) -> np.ndarray:
        t = np.clip(np.nan_to_num(x) / scale, 0, 1)[:, None]
        return (1 - t) * np.array([0.85, 0.85, 0.85]) + t * np.array([0.9, 0.0, 0.0])

    tiles, labels = [], []
    for name, it in items:
        s, n, c = it["scan"], it["frame"], it["point"]
        d = np.nan_to_num(it["part_distance"])  # the scan's distance to the tracked surface, 0 off the part
        e = np.linalg.norm(it["P"][n] - it["T"][n], axis=1)
        box = (c - 0.1, c + 0.1)
        for az in (0, 180):
            tiles.append(render_mesh(s.vertices, s.faces, 260, 260, azimuth_deg=az, bounds=box, colors=red(d, 0.02)))
            labels.append(f"{name} {n} scan, az {az}: red = 2 cm off the tracked")
            tiles.append(render_mesh(it["P"][n], it["F"], 260, 260, azimuth_deg=az, bounds=box, colors=red(e, 0.02)))
            labels.append("tracked, red = 2 cm from the truth")
    save_png(path, image_grid(tiles, labels, columns=4))


def write_md(res: dict, path: Path) -> None:
    lines = ["# The tracker's worst frames (`bench/track_worst.py`)", "",
             f"From `bench/track.py`'s tracked results ({res['data']}); no tracking run. Normal part: the error's mean "
             "component along the true surface's normal. Slivers: reference triangles of quality under "
             f"{SLIVER_QUALITY} (4√3 area / sum of squared edges). Crumpled: the worst frame, the reference left out; "
             "the ground truth's rest shape is its own reference frame, as in `bench/track.py`.", "",
             "| motion | ref | mean cm | normal part cm (share) | slivers of the triangles | tracker crumpled: all / "
             "without slivers (slivers' share) | truth crumpled: all / without slivers | part farthest mm (frame) |",
             "|---|---|---|---|---|---|---|---|"]
    for name, r in res["motions"].items():
        t, g = r["tracker"], r["ground_truth"]
        lines.append(f"| {name} | {r['reference']} | {r['mean_cm']:.3f} | {r['normal_cm']:.3f} "
                     f"({100 * r['normal_share']:.0f} %) | {100 * t['sliver_share_of_triangles']:.1f} % | "
                     f"{100 * t['crumpled_max']:.2f} % / {100 * t['crumpled_max_without_slivers']:.2f} % "
                     f"({100 * t['slivers_share_of_crumpled']:.0f} %) | {100 * g['crumpled_max']:.2f} % / "
                     f"{100 * g['crumpled_max_without_slivers']:.2f} % | {r['part_farthest_mm']:.1f} "
                     f"({r['part_farthest_frame']}) |")
    path.write_text("\n".join(lines) + "\n")


def main() -> int:
    import track as B

    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--data", type=Path, default=ROOT / "bench" / "work" / "track")
    ap.add_argument("--motions", default=",".join(B.MOTIONS))
    ap.add_argument("--out", type=Path, default=OUT)
    ap.add_argument("--img", type=Path, default=IMG / "track_worst_part.png")
    a = ap.parse_args()
    res: dict = {"data": str(a.data), "motions": {}}
    keep = {}
    for name in [m for m in a.motions.split(",") if m]:
        if not (a.data / "results" / f"{name}_tracked.npz").exists():
            print(f"{name}: no tracked result in {a.data / 'results'} (run bench/track.py first)", file=sys.stderr)
            return 2
        row, it = motion_figures(a.data, name)
        res["motions"][name] = row
        keep[name] = it
        print(f"{name}: normal part {row['normal_cm']:.3f} of {row['mean_cm']:.3f} cm, crumpled "
              f"{100 * row['tracker']['crumpled_max']:.2f} % ({100 * row['tracker']['crumpled_max_without_slivers']:.2f}"
              f" % without slivers), part farthest {row['part_farthest_mm']:.1f} mm on frame "
              f"{row['part_farthest_frame']}", flush=True)
    a.out.mkdir(parents=True, exist_ok=True)
    (a.out / "track_worst.json").write_text(json.dumps(res, indent=1))
    write_md(res, a.out / "track_worst.md")
    worst = sorted(keep, key=lambda k: -res["motions"][k]["part_farthest_mm"])[:2]
    figure([(k, keep[k]) for k in worst], a.img)
    print(f"wrote {a.out / 'track_worst.json'}, {a.out / 'track_worst.md'}, {a.img}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
