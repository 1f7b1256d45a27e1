"""Colour benchmark: coloured and textured held-out motions through ``pano4d run``, against
what studios store today.

For each motion (``pano4d synth motion --color``: 15-20k-vertex ``mc`` scans, 30 fps, a held-out
subject; the albedo of :mod:`pano4d.synth.color` under a per-frame flicker and sensor noise):

* ``pano4d run`` at ``--bpvf`` for the geometry (default 1.2, on 48-frame clips) and
  ``--color-bpvf`` for the colour (default 0.8):
  Y/U/V-PSNR of the decoded colour at every scan vertex's closest decoded point against the
  scan's own colour (the worst frame too), bits by kind, Mbit/s, and the colour's share of the
  run's time (transfer + the colour's encoding + its evaluation, against the rest of the run);
* the rate-PSNR curve: the run's colour (fitted at the decoded vertices, as the run codes it,
  and point-sampled there, as it did before) uncoded (the ceiling) and coded at several colour
  rates onto the run's geometry;
* baselines, in the same run: **Draco per frame with colour** (each input scan with its
  vertex colours, positions at 11 bits, the colours requantised to the fewest bits that reach
  our Y-PSNR); **trajectory PCA** of the same colours (Y'CbCr, clustered, 12-bit
  coefficients) at several sizes, on the same decoded geometry.

For the textured motion (``--textured``, 1024² atlas per frame, 20 frames, geometry at
``--texture-bpvf``): the point-sampled Y-PSNR (100,000 points per scan with their texture
colour) of the stream, whose colour is a texture video (one 1024² atlas on the reference,
re-filled every frame, AV1 at ``--texture-kbps``), and the studio baseline **per-frame JPEG
texture + Draco geometry with UVs** at several JPEG qualities, point-sampled the same way.

Writes ``docs/benchmarks/color.{json,md}``. Runs resume (``bench/work/color``).

Usage::

    python bench/color.py        # dance (with the rate-PSNR curve), boxing, kick (48 frames), wave textured (20)
    python bench/color.py --motions dance --textured "" --frames 16 --bpvf 3
    python bench/color.py --motions "" --merge   # the textured motion alone, the other rows kept
    python bench/color.py --motions boxing --textured "" --curves boxing --merge --recode
        # boxing's coding again after a codec change (the tracking resumes; its seconds, for the
        # colour's share of the run's time, come from the run that tracked: run/run.tracked.json)
"""

from __future__ import annotations

import argparse
import io
import json
import os
import platform
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "docs" / "benchmarks"
SEEDS = {"dance": 11, "boxing": 12, "kick": 13, "wave": 14, "jumping_jacks": 15}


def _synth(folder: Path, motion: str, frames: int, color: str) -> None:
    from pano4d.synth import make_motion
    from pano4d.synth.scan import ScanOptions

    if (folder / "groundtruth.npz").exists():
        return
    make_motion(folder, motion, frames=frames, fps=30.0, options=ScanOptions(vertices=(15_000, 20_000)),
                seed=SEEDS.get(motion, 20), color=color, progress=True)


def _scans(folder: Path) -> list:
    from pano4d.io.mesh import list_mesh_files, load_mesh

    return [load_mesh(p, check_units=False) for p in list_mesh_files(folder)]


def _color_overhead(run: dict) -> dict:
    s = run["seconds"]
    enc = run["encode"].get("color") or {}
    tex = run["encode"].get("texture") or {}  # the atlas re-fill and the video's rate control
    col = (s.get("color", 0.0) + s.get("color_evaluate", 0.0) + float(enc.get("seconds", {}).get("total", 0.0))
           + float(tex.get("seconds", 0.0)) + s.get("track_color", 0.0))  # the colour alignment of the tracking
    rest = s["total"] - col
    return {"color_seconds": col, "rest_seconds": rest, "share_added": col / rest}


def _tracked_seconds(run: dict, prev: dict) -> dict:
    """``run`` (its coding rerun, its tracking resumed) with the tracking's seconds of ``prev``,
    the run that tracked."""
    s, p = dict(run["seconds"]), prev["seconds"]
    for k in ("track", "track_color"):
        s["total"] += p.get(k, 0.0) - s.get(k, 0.0)
        s[k] = p.get(k, 0.0)
    return {**run, "seconds": s}


def _fidelity_at_scans(dec_v: np.ndarray, faces: np.ndarray, colors: np.ndarray, scans: list) -> list[dict]:
    """Per frame, :func:`pano4d.eval.color.color_fidelity` (Y, U, V PSNR) of ``colors`` on the decoded frames."""
    from pano4d.eval.color import color_fidelity

    return [color_fidelity(dec_v[n], faces, colors[n], scans[n], seed=n) for n in range(len(scans))]


def _psnr_at_scans(dec_v: np.ndarray, faces: np.ndarray, colors: np.ndarray, scans: list) -> list[float]:
    return [f["y"] for f in _fidelity_at_scans(dec_v, faces, colors, scans)]


def rendered(run_dir: Path, scans: list) -> dict:
    """Rendered-view Y-PSNR of the run's decoded coloured frames against the scans
    (:func:`pano4d.eval.color.rendered_psnr`: 8 unlit views per frame, the same cameras)."""
    from pano4d.codec import decode
    from pano4d.eval.color import rendered_psnr
    from pano4d.io.mesh import Mesh

    d = decode((run_dir / "sequence.p4d").read_bytes())
    a = d.animation
    atlases = iter(d.texture.frames()) if d.texture is not None else None
    ys, both = [], []
    for n, s in enumerate(scans):
        m = (Mesh(a.vertices[n], a.faces, "decoded", uv=d.texture.uv, texture=next(atlases)) if atlases is not None
             else Mesh(a.vertices[n], a.faces, "decoded", colors=d.colors[n]))
        r = rendered_psnr(m, s)
        ys.append(r["y"])
        both.append(r["y_both"])
    return {"y_psnr_mean": float(np.mean(ys)), "y_psnr_min": float(np.min(ys)), "per_frame": ys,
            "y_both_mean": float(np.mean(both))}


def draco_with_color(scans: list, target_y: float) -> dict:
    """Each scan through Draco with its vertex colours requantised to ``b`` bits, for the
    fewest ``b`` whose Y-PSNR (at the scan's vertices) reaches ``target_y``."""
    import DracoPy

    from pano4d.ops.color import yuv_psnr

    rows = {}
    for b in range(2, 9):
        total, ys = 0, []
        for s in scans:
            q = _requantise(s.colors, b)
            total += len(DracoPy.encode(s.vertices, s.faces, quantization_bits=11, compression_level=10, colors=q))
            ys.append(yuv_psnr(q / 255.0, s.colors)["y"])
        rows[b] = {"bytes": total, "y_psnr_mean": float(np.mean(ys)), "y_psnr_min": float(np.min(ys))}
        if rows[b]["y_psnr_mean"] >= target_y:
            from pano4d.eval.color import rendered_psnr
            from pano4d.io.mesh import Mesh

            rend = [rendered_psnr(Mesh(sc.vertices, sc.faces, "draco", colors=_requantise(sc.colors, b) / 255.0), sc)["y"]
                    for sc in scans]
            return {"bits": b, **rows[b], "tried": rows, "rendered_y_psnr_mean": float(np.mean(rend))}
    return {"bits": 8, **rows[8], "tried": rows, "note": "8 bits do not reach the target"}


def _requantise(colors: np.ndarray, b: int) -> np.ndarray:
    """``(V, 3)`` colours in [0, 1] -> ``uint8`` on ``b`` bits (each bin's centre)."""
    c8 = np.rint(colors * 255).astype(np.int64)
    q = ((c8 >> (8 - b)) << (8 - b)) + ((1 << (8 - b)) >> 1 if b < 8 else 0)
    return np.clip(q, 0, 255).astype(np.uint8)


def pca_colors(colors: np.ndarray, faces: np.ndarray, components: int) -> tuple[int, np.ndarray]:
    """Clustered trajectory PCA of ``(N, V, 3)`` colours in Y'CbCr; bytes without the
    connectivity (the stream's geometry carries it)."""
    from pano4d.codec.baselines import connectivity_bytes, trajectory_pca
    from pano4d.ops.color import rgb_to_ycbcr, ycbcr_to_rgb

    ycc = rgb_to_ycbcr(colors).astype(np.float32)
    nbytes, rec = trajectory_pca(ycc, faces, components, clusters=8, bits=12)
    nbytes -= connectivity_bytes(faces, colors.shape[1])
    return nbytes, np.clip(ycbcr_to_rgb(rec), 0, 1).astype(np.float32)


def _colors_at_decoded(run_dir: Path, scans: list, fit: bool = True, prior_weight: float | None = None) -> np.ndarray:
    """The scans' colour at the run's decoded vertices (what the run codes, ``pano4d.pipeline``:
    fitted over each scan's area; ``fit=False``: point-sampled at each vertex, before 2026-12-22;
    ``prior_weight``: the fit's, default :data:`pano4d.ops.color.FIT_PRIOR_WEIGHT`)."""
    from pano4d._atomic import load_npz
    from pano4d.ops.color import FIT_PRIOR_WEIGHT
    from pano4d.pipeline import DECODED_COLOR_DISTANCE_M
    from pano4d.track import load_tracked
    from pano4d.track.color import transfer_colors

    tr = load_tracked(run_dir / "anim.npz")
    seen = load_npz(run_dir / "work" / "colors.npz")["seen"]
    dec = load_npz(run_dir / "decoded.npz")
    return transfer_colors(tr, scans, at=dec["vertices"], seen=seen, max_distance=DECODED_COLOR_DISTANCE_M, fit=fit,
                           fit_prior_weight=FIT_PRIOR_WEIGHT if prior_weight is None else prior_weight).colors


def rate_curve(run_dir: Path, scans: list, rates: list[float], color_bpvf: float,
               scans_dir: Path | None = None) -> list[dict]:
    """The run's colour coded again at several colour rates onto the run's geometry sections,
    measured on the run's decoded geometry; first, the colour uncoded (the ceiling the coder
    approaches), fitted (what the run codes) and point-sampled (before), and the point-sampled
    colour coded at the same rates; last, :func:`static_row`, :func:`subdivided_rows` (at the
    run's ``color_bpvf``) and, with the ground truth in ``scans_dir``, :func:`truth_rows`."""
    from pano4d._atomic import load_npz
    from pano4d.codec import EncodeOptions, add_colors, decode

    base = (run_dir / "sequence.p4d").read_bytes()
    dec = load_npz(run_dir / "decoded.npz")
    out = []
    fitted = None
    for fit in (True, False):
        col = _colors_at_decoded(run_dir, scans, fit=fit)
        fitted = col if fit else fitted
        vf = col.shape[0] * col.shape[1]
        sampling = "fitted" if fit else "point-sampled"
        ys = _psnr_at_scans(dec["vertices"], dec["faces"], col, scans)
        out.append({"sampling": sampling, "target_color_bpvf": None, "color_bpvf": None, "uncoded": True,
                    "y_psnr_mean": float(np.mean(ys)), "y_psnr_min": float(np.min(ys))})
        print(f"  colour uncoded ({sampling}): Y {out[-1]['y_psnr_mean']:.2f} dB", flush=True)
        for r in rates:
            stream, rep = add_colors(base, col, EncodeOptions(bpvf=r, device="cpu"))
            d = decode(stream)
            ys = _psnr_at_scans(dec["vertices"], dec["faces"], d.colors, scans)
            out.append({"sampling": sampling, "target_color_bpvf": r, "color_bpvf": 8.0 * rep.n_bytes / vf,
                        "y_psnr_mean": float(np.mean(ys)), "y_psnr_min": float(np.min(ys))})
            print(f"  colour ({sampling}) at {r} bpvf: {out[-1]['color_bpvf']:.3f} bpvf, Y {out[-1]['y_psnr_mean']:.2f} dB",
                  flush=True)
    out.append(static_row(run_dir, scans, fitted))
    out += subdivided_rows(run_dir, scans, color_bpvf)
    if scans_dir is not None and (scans_dir / "groundtruth.npz").exists():
        out += truth_rows(run_dir, scans, scans_dir, color_bpvf)
    return out


def _fixed_over_frames(col: np.ndarray) -> tuple[np.ndarray, float]:
    """``(N, V, 3)`` colours with each vertex's Y'CbCr fixed over the frames (its mean; the luma
    under each frame's mean luma gain, the camera's flicker), as sRGB in [0, 1]; and the spread
    of the luma over the frames at a vertex (its standard deviation, RMS over the vertices;
    8-bit units)."""
    from pano4d.ops.color import rgb_to_ycbcr, ycbcr_to_rgb

    ycc = rgb_to_ycbcr(col)
    gain = ycc[..., 0].mean(axis=1) / ycc[..., 0].mean()  # (N,)
    fixed = ycc.copy()
    fixed[..., 0] = (ycc[..., 0] / gain[:, None]).mean(axis=0)[None] * gain[:, None]
    fixed[..., 1:] = ycc[..., 1:].mean(axis=0)[None]
    spread = float(255 * np.sqrt((ycc[..., 0] / gain[:, None]).var(axis=0).mean()))
    return np.clip(ycbcr_to_rgb(fixed), 0, 1), spread


def _print_rows(rows: list[dict]) -> None:
    for r in rows:
        rate_txt = "" if r["color_bpvf"] is None else f"{r['color_bpvf']:.3f} bpvf, "
        print(f"  colour {r['sampling']}: {rate_txt}Y {r['y_psnr_mean']:.2f} dB", flush=True)


def subdivided_rows(run_dir: Path, scans: list, rate: float) -> list[dict]:
    """Colour on 4x the points: one colour per vertex of the decoded mesh subdivided once (its
    vertices and edge midpoints, :mod:`pano4d.ops.subdivide`), fitted to each scan's area as the
    run fits its own vertices (:func:`pano4d.track.color.transfer_colors` with ``subdivide``,
    unseen points filled from the neighbouring frames as the run's are); Y-PSNR at the scans'
    vertices on the subdivided mesh. Three rows: (i) uncoded, fitted frame by frame; (ii)
    uncoded, each midpoint's residual against the mean of its edge's ends replaced by its
    mean over the frames (what one static detail layer on top of the vertices' trajectories
    could carry); (iii) all ``V + E`` trajectories coded by the colour autoencoder at ``rate``
    bits per *coarse* vertex and frame (the same bytes as the run's colour). The stream does not
    do this; the rows say whether it should."""
    from pano4d._atomic import load_npz
    from pano4d.codec import EncodeOptions, add_colors, decode, encode
    from pano4d.eval.color import color_fidelity
    from pano4d.io.animation import Animation
    from pano4d.ops.color import rgb_to_ycbcr, ycbcr_to_rgb
    from pano4d.ops.subdivide import mesh_edges, subdivide_faces, subdivide_values
    from pano4d.pipeline import DECODED_COLOR_DISTANCE_M
    from pano4d.track import load_tracked
    from pano4d.track.color import transfer_colors

    dec = load_npz(run_dir / "decoded.npz")
    dv, faces = dec["vertices"], dec["faces"]
    n_frames, v = dv.shape[:2]
    edges, face_edges = mesh_edges(faces)
    sub_v, sub_f = subdivide_values(dv, edges), subdivide_faces(faces, v, face_edges)
    tr = load_tracked(run_dir / "anim.npz")
    seen = load_npz(run_dir / "work" / "colors.npz")["seen"]
    col = transfer_colors(tr, scans, at=dv, seen=seen, max_distance=DECODED_COLOR_DISTANCE_M, fit=True,
                          subdivide=True).colors

    def measure(c: np.ndarray) -> dict:
        ys = [color_fidelity(sub_v[n], sub_f, c[n], scans[n], seed=n)["y"] for n in range(n_frames)]
        return {"y_psnr_mean": float(np.mean(ys)), "y_psnr_min": float(np.min(ys))}

    label = f"fitted on the decoded mesh subdivided once ({v + len(edges)} points)"
    rows = [{"sampling": label + ", per frame", "target_color_bpvf": None, "color_bpvf": None, "uncoded": True,
             **measure(col)}]
    ycc = rgb_to_ycbcr(col)
    mean_ends = 0.5 * (ycc[:, edges[:, 0]] + ycc[:, edges[:, 1]])
    static = ycc.copy()
    static[:, v:] = mean_ends + (ycc[:, v:] - mean_ends).mean(axis=0, keepdims=True)
    rows.append({"sampling": label + ", midpoints' residual fixed over the frames", "target_color_bpvf": None,
                 "color_bpvf": None, "uncoded": True, **measure(np.clip(ycbcr_to_rgb(static), 0, 1))})
    # a stream of the subdivided mesh (its geometry barely trained: only its connectivity and
    # vertex order serve here), then its colour at the run's bytes
    geo, _ = encode(Animation(sub_f, sub_v.astype(np.float32), 30.0),
                    EncodeOptions(code_size=4, iterations=100, finetune_iterations=10, device="cpu"))
    stream, rep = add_colors(geo, col, EncodeOptions(bpvf=rate * v / (v + len(edges)), device="cpu"))
    rows.append({"sampling": label + ", all trajectories coded", "target_color_bpvf": rate,
                 "color_bpvf": 8.0 * rep.n_bytes / (v * n_frames), **measure(decode(stream).colors)})
    _print_rows(rows)
    return rows


def static_row(run_dir: Path, scans: list, col: np.ndarray) -> dict:
    """How much of the run's fitted colour (``col (N, V, 3)``, :func:`_colors_at_decoded`)
    changes from frame to frame at a decoded vertex: that colour fixed over the frames
    (:func:`_fixed_over_frames`), uncoded, against the scans, and the luma's spread over the
    frames at a vertex. A body's albedo is fixed to its surface, so what changes is where on
    the body each vertex's point lies, and how each scan samples the albedo there
    (:func:`truth_rows` tells the two apart)."""
    from pano4d._atomic import load_npz

    dec = load_npz(run_dir / "decoded.npz")
    fixed, spread = _fixed_over_frames(col)
    ys = _psnr_at_scans(dec["vertices"], dec["faces"], fixed, scans)
    print(f"  colour fixed over the frames per vertex (x the frame's gain): Y {np.mean(ys):.2f} dB; the fitted luma "
          f"moves {spread:.2f} / 255 at a vertex over the frames", flush=True)
    return {"sampling": "fitted, each vertex's colour fixed over the frames (x the frame's luma gain)",
            "target_color_bpvf": None, "color_bpvf": None, "uncoded": True, "luma_spread_8bit": spread,
            "y_psnr_mean": float(np.mean(ys)), "y_psnr_min": float(np.min(ys))}


def truth_rows(run_dir: Path, scans: list, scans_dir: Path, rate: float) -> list[dict]:
    """The colour with no drift: fitted as the run fits it, but at the ground truth's points of
    the reference's vertices in every frame (where the tracked vertices should be) instead of
    the decoded ones; uncoded, fixed over the frames (:func:`_fixed_over_frames`), and coded at
    ``rate`` onto the run's geometry sections. Measured at the scans' vertices on that true mesh.
    What perfect tracking (and a geometry coded without error) would give the colour."""
    sys.path.insert(0, str(ROOT / "bench"))
    from track import true_trajectories

    from pano4d._atomic import load_npz
    from pano4d.codec import EncodeOptions, add_colors, decode
    from pano4d.pipeline import DECODED_COLOR_DISTANCE_M
    from pano4d.synth import load_ground_truth
    from pano4d.track import load_tracked
    from pano4d.track.color import transfer_colors

    tr = load_tracked(run_dir / "anim.npz")
    truth = true_trajectories(load_ground_truth(scans_dir), tr.reference, kept=tr.scan_vertices()).astype(np.float32)
    seen = load_npz(run_dir / "work" / "colors.npz")["seen"]
    col = transfer_colors(tr, scans, at=truth, seen=seen, max_distance=DECODED_COLOR_DISTANCE_M, fit=True).colors

    def measure(c: np.ndarray) -> dict:
        ys = _psnr_at_scans(truth, tr.faces, c, scans)
        return {"y_psnr_mean": float(np.mean(ys)), "y_psnr_min": float(np.min(ys))}

    fixed, spread = _fixed_over_frames(col)
    stream, rep = add_colors((run_dir / "sequence.p4d").read_bytes(), col, EncodeOptions(bpvf=rate, device="cpu"))
    label = "fitted at the ground truth's points (no drift)"
    rows = [{"sampling": label, "target_color_bpvf": None, "color_bpvf": None, "uncoded": True, **measure(col)},
            {"sampling": label + ", each vertex's colour fixed over the frames (x the frame's luma gain)",
             "target_color_bpvf": None, "color_bpvf": None, "uncoded": True, "luma_spread_8bit": spread,
             **measure(fixed)},
            {"sampling": label, "target_color_bpvf": rate, "color_bpvf": 8.0 * rep.n_bytes / (col.shape[0] * col.shape[1]),
             **measure(decode(stream).colors)}]
    _print_rows(rows)
    return rows


def fit_weight_sweep(run_dir: Path, scans: list, weights: list[float], rate: float, every: int = 4) -> list[dict]:
    """The fit's prior weight (:data:`pano4d.ops.color.FIT_PRIOR_WEIGHT`) against the colour
    uncoded and coded at ``rate``: Y-PSNR at the scans' vertices (all frames) and in rendered
    views (every ``every``-th frame, inside both silhouettes). A weight ``< 0``: point-sampled."""
    from pano4d._atomic import load_npz
    from pano4d.codec import EncodeOptions, add_colors, decode
    from pano4d.eval.color import rendered_psnr
    from pano4d.io.mesh import Mesh

    dec = load_npz(run_dir / "decoded.npz")
    base = (run_dir / "sequence.p4d").read_bytes()
    picked = range(0, len(scans), every)

    def measure(c: np.ndarray) -> dict:
        ys = _psnr_at_scans(dec["vertices"], dec["faces"], c, scans)
        rend = [rendered_psnr(Mesh(dec["vertices"][n], dec["faces"], "decoded", colors=c[n]), scans[n])["y_both"]
                for n in picked]
        return {"y_psnr_mean": float(np.mean(ys)), "y_psnr_min": float(np.min(ys)), "rendered_y_both": float(np.mean(rend))}

    out = []
    for w in weights:
        col = _colors_at_decoded(run_dir, scans, fit=w >= 0, prior_weight=max(w, 0.0))
        stream, rep = add_colors(base, col, EncodeOptions(bpvf=rate, device="cpu"))
        row = {"prior_weight": w, "uncoded": measure(col), "coded": measure(decode(stream).colors),
               "color_bpvf": 8.0 * rep.n_bytes / (col.shape[0] * col.shape[1]), "code_size": rep.code_size}
        out.append(row)
        print(f"  fit weight {w}: uncoded Y {row['uncoded']['y_psnr_mean']:.2f}, coded {row['color_bpvf']:.3f} bpvf "
              f"Y {row['coded']['y_psnr_mean']:.2f}, rendered {row['coded']['rendered_y_both']:.2f} dB", flush=True)
    return out


def _coded_again(run_dir: Path, scans: list, rate: float, options: list[dict]):
    """The run's fitted colour coded again at ``rate`` once per entry of ``options`` (extra
    :class:`~pano4d.codec.EncodeOptions` fields): yields ``(row, y, u, v)``, the row holding the
    colour bpvf, Y mean / worst, U and V means and the coding seconds, ``y, u, v (N,)`` the
    per-frame PSNRs at the scans' vertices."""
    from pano4d._atomic import load_npz
    from pano4d.codec import EncodeOptions, add_colors, decode

    dec = load_npz(run_dir / "decoded.npz")
    base = (run_dir / "sequence.p4d").read_bytes()
    col = _colors_at_decoded(run_dir, scans)
    for extra in options:
        t = time.perf_counter()
        stream, rep = add_colors(base, col, EncodeOptions(bpvf=rate, device="cpu", **extra))
        sec = time.perf_counter() - t
        f = _fidelity_at_scans(dec["vertices"], dec["faces"], decode(stream).colors, scans)
        y, u, v = (np.array([q[c] for q in f]) for c in "yuv")
        yield ({"color_bpvf": 8.0 * rep.n_bytes / (col.shape[0] * col.shape[1]), "y_psnr_mean": float(y.mean()),
                "y_psnr_min": float(y.min()), "u_psnr_mean": float(u.mean()), "v_psnr_mean": float(v.mean()),
                "seconds": sec}, y, u, v)


def luma_weight_sweep(run_dir: Path, scans: list, weights: list[float], rate: float) -> list[dict]:
    """The run's fitted colour coded again at ``rate`` with the training's luma weight ``w``
    (branch weights ``(w, 1, 1)`` on Y', Cb, Cr; the run's own is
    :data:`pano4d.codec.encode.LUMA_WEIGHT`): Y, U, V and the 6:1:1 YUV PSNR (MPEG's weighting of
    luma over chroma) at the scans' vertices."""
    out = []
    for w, (row, y, u, v) in zip(weights, _coded_again(run_dir, scans, rate,
                                                       [{"channel_weight": (w, 1.0, 1.0)} for w in weights])):
        out.append({"luma_weight": w, **row, "yuv611_psnr_mean": float(((6 * y + u + v) / 8).mean())})
        print(f"  luma weight {w:g}: {row['color_bpvf']:.3f} bpvf, Y {y.mean():.2f} (worst {y.min():.2f}), "
              f"U {u.mean():.2f}, V {v.mean():.2f} dB", flush=True)
    return out


def iterations_sweep(run_dir: Path, scans: list, iterations: list[int], rate: float) -> list[dict]:
    """The run's fitted colour coded again at ``rate`` with ``iterations`` training steps of the
    colour's autoencoder (the default is :data:`pano4d.codec.encode.COLOR_ITERATIONS`): Y mean /
    worst and U / V dB at the scans' vertices, and the colour's coding seconds."""
    out = []
    for it, (row, y, u, v) in zip(iterations, _coded_again(run_dir, scans, rate,
                                                           [{"iterations": int(it)} for it in iterations])):
        out.append({"iterations": int(it), **row})
        print(f"  {it} colour iterations: {row['color_bpvf']:.3f} bpvf, Y {y.mean():.2f} (worst {y.min():.2f}), "
              f"U {u.mean():.2f}, V {v.mean():.2f} dB, {row['seconds']:.0f} s", flush=True)
    return out


def pca_curve(run_dir: Path, scans: list, components: list[int]) -> list[dict]:
    from pano4d._atomic import load_npz

    col = _colors_at_decoded(run_dir, scans)
    dec = load_npz(run_dir / "decoded.npz")
    vf = col.shape[0] * col.shape[1]
    out = []
    for k in components:
        nbytes, rec = pca_colors(col, dec["faces"], k)
        ys = _psnr_at_scans(dec["vertices"], dec["faces"], rec, scans)
        out.append({"components": k, "color_bpvf": 8.0 * nbytes / vf, "y_psnr_mean": float(np.mean(ys)),
                    "y_psnr_min": float(np.min(ys))})
    return out


def uv_layout_bytes(stream: Path) -> dict:
    """The stream's UV layouts (every segment's) as written, and the same UVs in the layout
    without prediction (differences from the previous new UV, files without
    ``FLAG_UV_PREDICTED``): bytes of each, measured on the same atlas in the same run."""
    from pano4d.codec import decode_segments
    from pano4d.codec.texture import pack_uv
    from pano4d.ops.atlas import uv_bits

    got = {"predicted": 0, "differences": 0}
    for d in decode_segments(stream.read_bytes()):
        if d.texture is None:
            continue
        q = np.rint(d.texture.uv * (2 ** uv_bits(d.texture.size) - 1)).astype(np.uint16)
        got["predicted"] += len(pack_uv(d.animation.faces, q, predicted=True))
        got["differences"] += len(pack_uv(d.animation.faces, q, predicted=False))
    return got


def jpeg_draco(scans: list, qualities: list[int], samples: int = 100_000) -> list[dict]:
    """Per-frame JPEG atlas + Draco geometry with UVs (what studios ship), point-sampled."""
    import DracoPy
    from PIL import Image

    from pano4d.eval.color import scan_color_points
    from pano4d.io.mesh import Mesh
    from pano4d.ops.color import yuv_psnr

    out = []
    geo = 0
    for s in scans:  # Draco with per-corner UVs (its own seams: split vertices)
        flat_v = s.vertices[s.faces].reshape(-1, 3)
        geo += len(DracoPy.encode(flat_v, np.arange(len(flat_v)).reshape(-1, 3), quantization_bits=11,
                                  compression_level=10, tex_coord=s.uv.reshape(-1, 2).astype(np.float64), tex_coord_quantization_bits=12))
    rend: list[float] = []
    for q in qualities:
        tex, ys = 0, []
        for n, s in enumerate(scans):
            buf = io.BytesIO()
            Image.fromarray(s.texture).save(buf, format="JPEG", quality=q)
            tex += buf.tell()
            dec_img = np.asarray(Image.open(io.BytesIO(buf.getvalue())).convert("RGB"))
            _, truth = scan_color_points(s, samples, seed=n)
            pts_mesh = Mesh(s.vertices, s.faces, s.name, uv=s.uv, texture=dec_img)
            _, got = scan_color_points(pts_mesh, samples, seed=n)
            ys.append(yuv_psnr(got, truth)["y"])
            if q == qualities[0]:
                from pano4d.eval.color import rendered_psnr

                rend.append(rendered_psnr(pts_mesh, s)["y"])  # the scan's own geometry: only the colour differs
        out.append({"quality": q, "bytes": geo + tex, "texture_bytes": tex, "geometry_bytes": geo,
                    "y_psnr_mean": float(np.mean(ys)), "y_psnr_min": float(np.min(ys))})
        if q == qualities[0]:
            out[-1]["rendered_y_psnr_mean"] = float(np.mean(rend))
        print(f"  JPEG q{q}: {(geo + tex) / 1024:.0f} KiB, Y {out[-1]['y_psnr_mean']:.2f} dB", flush=True)
    return out


def tracking_accuracy(run_dir: Path, scans_dir: Path) -> dict:
    """The run's tracked vertices against the ground truth (``bench/track.py``'s measures:
    mean, 95th percentile and worst frame's mean error in cm, jitter in mm, worst frame's
    crumpled share), with the colour alignment (``anim.npz``) and without it (the tracker's
    own result, ``work/anim_tracked.npz``), one segment."""
    sys.path.insert(0, str(ROOT / "bench"))
    from track import true_trajectories

    from pano4d.eval.visible import CrumpleMeter
    from pano4d.synth import load_ground_truth
    from pano4d.track import load_tracked

    gt = load_ground_truth(scans_dir)
    out = {}
    plain = run_dir / "work" / "anim_tracked.npz"
    # without the colour alignment (the default on textures) the run keeps no copy: its
    # anim.npz is the tracker's own result
    runs = (("tracked", plain), ("color_aligned", run_dir / "anim.npz")) if plain.exists() else \
        (("tracked", run_dir / "anim.npz"),)
    for name, path in runs:
        tr = load_tracked(path)
        truth = true_trajectories(gt, tr.reference, kept=tr.scan_vertices())
        x = tr.vertices.astype(np.float64)
        e = np.linalg.norm(x - truth, axis=2)
        meter = CrumpleMeter(x[tr.reference], tr.faces)
        out[name] = {"mean_cm": 100 * float(e.mean()), "p95_cm": 100 * float(np.percentile(e, 95)),
                     "worst_frame_cm": 100 * float(e.mean(1).max()),
                     "jitter_mm": 1000 * float(np.linalg.norm(np.diff(x - truth, 2, axis=0), axis=2).mean()),
                     "crumpled_worst": float(max(meter(x[n]).share for n in range(len(x))))}
    return out


def bench_motion(work: Path, motion: str, frames: int, color: str, color_bpvf: float, curves: bool,
                 bpvf: float = 3.0, texture_kbps: float | None = None, fit_weights: list[float] | None = None,
                 luma_weights: list[float] | None = None, recode: bool = False,
                 iterations: list[int] | None = None) -> dict:
    from pano4d.pipeline import TextureSettings, run_sequence

    folder = work / f"{motion}_{color}_{frames}f_{bpvf:g}bpvf"  # one per clip and geometry rate (runs resume)
    _synth(folder / "scans", motion, frames, color)
    run_dir = folder / "run"
    t = time.perf_counter()
    # --recode: the stages after the tracking run again, the tracking resumes from its work files,
    # so its seconds (for the colour's share of the run time) are those of the run that tracked,
    # kept as run.tracked.json (read for as long as it lies beside the recoded run.json)
    prev_path = run_dir / "run.tracked.json"
    if recode and (run_dir / "run.json").exists():
        if not prev_path.exists():
            os.replace(run_dir / "run.json", prev_path)
        (run_dir / "run.json").unlink(missing_ok=True)
    prev = json.loads(prev_path.read_text()) if prev_path.exists() else None
    ran = not (run_dir / "run.json").exists()
    if not ran:
        run = json.loads((run_dir / "run.json").read_text())
    else:
        run = run_sequence(folder / "scans", run_dir, bpvf=bpvf, fps=30.0, progress=True, color_bpvf=color_bpvf,
                           device="cpu", texture=None if texture_kbps is None else TextureSettings(kbps=texture_kbps))
    f = run["figures"]
    scans = _scans(folder / "scans")
    n, v = f["frames"], f["vertices"]
    row = {"motion": motion, "color": color, "frames": n, "vertices": v,
           "input_vertices_mean": f["input_vertices_mean"], "bpvf": f["bpvf"], "geometry_bpvf": f["geometry_bpvf"],
           "color_bpvf": f["color_bpvf"], "mbit_per_s": f["mbit_per_s"], "stream_bytes": f["stream_bytes"],
           "y_psnr_mean": f["color_y_psnr_mean"], "y_psnr_min": f["color_y_psnr_min"],
           "u_psnr_mean": f["color_u_psnr_mean"], "v_psnr_mean": f["color_v_psnr_mean"],
           "worst_color_frame": f["worst_color_frame"], "filled_share": f["color_filled_share"],
           "hausdorff_mm_max": f["hausdorff_mm_max"], "mean_mm": f["mean_mm"], "kg": f["kg"],
           "target_bpvf": bpvf, "overhead": _color_overhead(run if prev is None else _tracked_seconds(run, prev)),
           "run_seconds": time.perf_counter() - t}
    if ran:
        from pano4d.codec.encode import COLOR_ITERATIONS

        row["run_color_iterations"] = COLOR_ITERATIONS  # a run.json kept from before may have trained 1,500
    if prev is not None:
        row["overhead_note"] = "coding rerun (--recode); tracking seconds from the run that tracked"
    print(f"{motion} ({color}): {row['bpvf']:.2f} bpvf ({row['geometry_bpvf']:.2f} + {row['color_bpvf']:.2f}), "
          f"Y {row['y_psnr_mean']:.2f} dB (worst {row['y_psnr_min']:.2f}), {row['mbit_per_s']:.2f} Mbit/s, colour adds "
          f"{100 * row['overhead']['share_added']:.0f} %", flush=True)
    if (folder / "scans" / "groundtruth.npz").exists():
        row["tracking"] = tracking_accuracy(run_dir, folder / "scans")
        for k, m in row["tracking"].items():
            print(f"  {k}: mean {m['mean_cm']:.3f} cm, p95 {m['p95_cm']:.2f}, worst frame {m['worst_frame_cm']:.2f}, "
                  f"jitter {m['jitter_mm']:.2f} mm, crumpled {100 * m['crumpled_worst']:.2f} %", flush=True)
    row["rendered"] = rendered(run_dir, scans)
    print(f"  rendered views: Y {row['rendered']['y_psnr_mean']:.2f} dB (worst frame {row['rendered']['y_psnr_min']:.2f})",
          flush=True)
    if color == "vertex":
        d = draco_with_color(scans, row["y_psnr_mean"])
        row["draco"] = d
        row["draco_over_ours"] = d["bytes"] / row["stream_bytes"]
        print(f"  Draco with colour at {d['bits']} bits: {d['bytes'] / 1024:.0f} KiB, Y {d['y_psnr_mean']:.2f} dB: "
              f"{row['draco_over_ours']:.1f}x ours", flush=True)
    else:
        row["jpeg_draco"] = jpeg_draco(scans, [50, 75, 90])
        row["texture"] = run["encode"].get("texture")
        row["color_mbit_per_s"] = f.get("color_mbit_per_s")
        if row["texture"]:
            row["uv_layout"] = uv_layout_bytes(run_dir / "sequence.p4d")
            print(f"  UV layout {row['uv_layout']['predicted'] / 1024:.1f} KiB predicted, "
                  f"{row['uv_layout']['differences'] / 1024:.1f} KiB as differences", flush=True)
        row["texture_note"] = (f"{f.get('color_coded_as', 'per-vertex colour')}: one {row['texture']['video']['codec']} "
                               f"atlas video on the reference ({row['texture']['video']['kbps']:.0f} kbit/s) and its "
                               f"UV layout ({row['texture']['uv_bytes'] / 1024:.0f} KiB, once per segment)"
                               if row["texture"] else "per-vertex colour sampled from each frame's texture")
    if curves:
        cache = folder / "curves_fit.json"  # curves.json: before the fitted colour
        if cache.exists():  # kept: the curves take 10-15 minutes (delete the file to measure them again)
            row.update(json.loads(cache.read_text()))
            row.setdefault("color_iterations", 1500)  # caches from before COLOR_ITERATIONS
        else:
            from pano4d.codec.encode import COLOR_ITERATIONS

            cur = {"rate_curve": rate_curve(run_dir, scans, [0.4, 0.8, 1.6, 3.2], color_bpvf, folder / "scans"),
                   "pca": pca_curve(run_dir, scans, [3, 6, 12]), "color_iterations": COLOR_ITERATIONS}
            cache.write_text(json.dumps(cur))
            row.update(cur)
    if fit_weights:
        row["fit_sweep"] = _cached_sweep(folder / "fit_sweep.json", fit_weights, color_bpvf,
                                         lambda: fit_weight_sweep(run_dir, scans, fit_weights, color_bpvf), every=4)
    if iterations and color == "vertex":
        row["iterations_sweep"] = _cached_sweep(folder / "iterations_sweep.json", iterations, color_bpvf,
                                                lambda: iterations_sweep(run_dir, scans, iterations, color_bpvf))
    if luma_weights and color == "vertex":
        row["luma_sweep"] = _cached_sweep(folder / "luma_sweep.json", luma_weights, color_bpvf,
                                          lambda: luma_weight_sweep(run_dir, scans, luma_weights, color_bpvf))
    return row


def _cached_sweep(cache: Path, weights: list[float], rate: float, rows, **extra) -> dict:
    """``{"weights", "rate", "color_iterations", **extra, "rows": rows()}``, kept in ``cache`` and
    recomputed when the weights, the rate or the colour's training iterations differ from the
    cached ones."""
    from pano4d.codec.encode import COLOR_ITERATIONS

    sw = json.loads(cache.read_text()) if cache.exists() else {}
    if sw.get("weights") != weights or sw.get("rate") != rate or sw.get("color_iterations", 1500) != COLOR_ITERATIONS:
        sw = {"weights": weights, "rate": rate, "color_iterations": COLOR_ITERATIONS, **extra, "rows": rows()}
        cache.write_text(json.dumps(sw))
    return sw


def _md(res: dict) -> str:
    lines = ["# Colour", "", f"`python bench/color.py` on {res['machine']}, {res['date']}. Held-out coloured motions "
             "(`pano4d synth motion --color` / `--textured`), 15-20k-vertex scans at 30 fps; `pano4d run` with the "
             "geometry at each row's rate (its stream column: clips of 10-16 frames need about 3 bpvf, the "
             f"connectivity alone is about 1.2 bpvf at 16 frames) and {res['color_bpvf']} bpvf for the colour. Y-PSNR: BT.709 luma on the 8-bit scale, "
             "the decoded colour at each scan point's closest decoded point against the scan's own colour. "
             "Rendered: Y-PSNR of 8 unlit views of the decoded coloured frame against the scan's, same cameras "
             "(`pano4d.eval.color.rendered_psnr`). Rows marked with a date were kept from an earlier run (`--merge`).", "",
             "| motion | input | frames | stream bpvf (geometry + colour) | decoded vs scans mean mm | Mbit/s | "
             "Y-PSNR mean / worst dB | U / V dB | rendered Y-PSNR mean / worst dB | Draco + colour, same Y | "
             "colour adds to run time |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in res["motions"]:
        dr = (f"{r['draco']['bits']}-bit colour, {r['draco_over_ours']:.1f}x our bytes" if "draco" in r else "—")
        rd = (f"{r['rendered']['y_psnr_mean']:.2f} / {r['rendered']['y_psnr_min']:.2f} "
              f"({r['rendered']['y_both_mean']:.2f} inside both silhouettes)" if "rendered" in r else "not measured")
        when = f" ({r['measured']})" if r.get("measured") else ""
        lines.append(f"| {r['motion']}{when} | {r['color']} | {r['frames']} | {r['bpvf']:.2f} ({r['geometry_bpvf']:.2f} + "
                     f"{r['color_bpvf']:.2f}) | {r.get('mean_mm', float('nan')):.2f} | {r['mbit_per_s']:.2f} | {r['y_psnr_mean']:.2f} / {r['y_psnr_min']:.2f} | "
                     f"{r['u_psnr_mean']:.1f} / {r['v_psnr_mean']:.1f} | {rd} | {dr} | "
                     f"{100 * r['overhead']['share_added']:.0f} % |")
    lines.append("")
    tracked = [r for r in res["motions"] if r.get("tracking")]
    if tracked:
        lines += ["## Tracking on coloured scans: the tracker alone, and with the colour alignment", "",
                  "Tracked vertices against the ground truth (`bench/track.py`'s measures): mean, 95th percentile and "
                  "worst frame's mean error (cm), jitter (mm), worst frame's crumpled triangles. The tracker's own "
                  "result is the run's `work/anim_tracked.npz`; the colour alignment (`pano4d.track.photometric`) "
                  "gives `anim.npz`.", "",
                  "| motion | tracker: mean / p95 / worst frame cm | jitter mm | crumpled | colour-aligned: mean / p95 / "
                  "worst frame cm | jitter mm | crumpled |", "|---|---|---|---|---|---|---|"]
        for r in tracked:
            cells = []
            for k in ("tracked", "color_aligned"):
                m = r["tracking"].get(k)
                cells += (["—"] * 3 if m is None else
                          [f"{m['mean_cm']:.3f} / {m['p95_cm']:.2f} / {m['worst_frame_cm']:.2f}", f"{m['jitter_mm']:.2f}",
                           f"{100 * m['crumpled_worst']:.2f} %"])
            note = f" ({r['tracking_note']})" if r.get("tracking_note") else ""
            lines.append(f"| {r['motion']}{note} | " + " | ".join(cells) + " |")
        lines.append("")
    for r in res["motions"]:
        if "rate_curve" in r:
            its = r.get("color_iterations", 1500)
            lines += [f"## Rate-PSNR, {r['motion']} ({r['color']})", "",
                      f"The colour autoencoder's rows trained {its:,} iterations"
                      + ("." if its == r.get("run_color_iterations", its) else
                         f" (measured before the default became {r['run_color_iterations']:,}: the run's row above "
                         "used that; delete the motion's `curves_fit.json` to measure the curve again)."), "",
                      "| coder | colour bpvf | Y-PSNR mean / worst dB |", "|---|---|---|"]
            for c in r["rate_curve"]:
                how = c.get("sampling", "point-sampled")
                if c.get("uncoded"):
                    what = " (the ceiling)" if how in ("fitted", "point-sampled") else ""
                    if "luma_spread_8bit" in c:
                        what = f" (the fitted luma moves {c['luma_spread_8bit']:.1f} / 255 RMS at a vertex over the frames)"
                    lines.append(f"| uncoded colour, {how}{what} | — | "
                                 f"{c['y_psnr_mean']:.2f} / {c['y_psnr_min']:.2f} |")
                    continue
                lines.append(f"| pano4d colour AE, {how} (target {c['target_color_bpvf']}) | {c['color_bpvf']:.3f} | "
                             f"{c['y_psnr_mean']:.2f} / {c['y_psnr_min']:.2f} |")
            for c in r.get("pca", []):
                lines.append(f"| trajectory PCA, {c['components']} components | {c['color_bpvf']:.3f} | "
                             f"{c['y_psnr_mean']:.2f} / {c['y_psnr_min']:.2f} |")
            if "draco" in r:
                for b, d in r["draco"]["tried"].items():
                    vf = r["frames"] * r["input_vertices_mean"]
                    lines.append(f"| Draco per frame, {b}-bit colour (whole file, geometry included) | "
                                 f"{8 * d['bytes'] / vf:.3f} per input vertex | {d['y_psnr_mean']:.2f} / "
                                 f"{d['y_psnr_min']:.2f} |")
            lines.append("")
            if r.get("fit_sweep"):
                sw = r["fit_sweep"]
                lines += [f"Fit prior weight (`FIT_PRIOR_WEIGHT`), colour coded at {sw['rate']} bpvf; rendered: "
                          f"inside both silhouettes, every {sw['every']}th frame:", "",
                          "| prior weight | uncoded Y / rendered dB | coded bpvf (code size) | coded Y mean / worst dB | coded rendered dB |",
                          "|---|---|---|---|---|"]
                for w in sw["rows"]:
                    name = "point-sampled" if w["prior_weight"] < 0 else f"{w['prior_weight']:g}"
                    lines.append(f"| {name} | {w['uncoded']['y_psnr_mean']:.2f} / {w['uncoded']['rendered_y_both']:.2f} | "
                                 f"{w['color_bpvf']:.3f} ({w['code_size']}) | {w['coded']['y_psnr_mean']:.2f} / "
                                 f"{w['coded']['y_psnr_min']:.2f} | {w['coded']['rendered_y_both']:.2f} |")
                lines.append("")
    lines += _sweep_table(
        res, "luma_sweep", "Luma weight of the colour's training",
        "The run's fitted colour coded again with branch weights (w, 1, 1) on Y', Cb, Cr "
        "(`EncodeOptions.channel_weight`; the default, `LUMA_WEIGHT`, is what the rows above ran). "
        "YUV 6:1:1: MPEG's weighted PSNR.", "luma weight", "YUV 6:1:1 dB",
        lambda w: (f"{w['luma_weight']:g}", f"{w['yuv611_psnr_mean']:.2f}"))
    lines += _sweep_table(
        res, "iterations_sweep", "Training iterations of the colour's autoencoder",
        "The run's fitted colour coded again with each number of training steps "
        "(`EncodeOptions.iterations`; the colour's default, `COLOR_ITERATIONS`, is what the rows above ran "
        "where they say so; the geometry keeps `GEOMETRY_ITERATIONS`). Seconds: the colour's coding alone.",
        "iterations", "s", lambda w: (f"{w['iterations']:,}", f"{w['seconds']:.0f}"))
    for r in res["motions"]:
        if "jpeg_draco" in r:
            lines += [f"## Textured: {r['motion']}", "", f"Stream: {r['bpvf']:.2f} bpvf, {r['mbit_per_s']:.2f} Mbit/s, "
                      f"point-sampled Y-PSNR {r['y_psnr_mean']:.2f} dB ({r['texture_note']})."
                      + (f" UV layout predicted (the stream's): {r['uv_layout']['predicted'] / 1024:.1f} KiB; the same "
                         f"UVs as differences from the previous new UV: {r['uv_layout']['differences'] / 1024:.1f} KiB."
                         if "uv_layout" in r else ""), "",
                      "| per-frame JPEG atlas + Draco (UVs) | Mbit/s at 30 fps | Y-PSNR mean / worst dB | rendered Y dB (input geometry) |",
                      "|---|---|---|---|"]
            for j in r["jpeg_draco"]:
                lines.append(f"| JPEG quality {j['quality']} | {8 * j['bytes'] / (r['frames'] / 30.0) / 1e6:.2f} | "
                             f"{j['y_psnr_mean']:.2f} / {j['y_psnr_min']:.2f} | "
                             f"{j['rendered_y_psnr_mean']:.2f} |" if "rendered_y_psnr_mean" in j else
                             f"| JPEG quality {j['quality']} | {8 * j['bytes'] / (r['frames'] / 30.0) / 1e6:.2f} | "
                             f"{j['y_psnr_mean']:.2f} / {j['y_psnr_min']:.2f} | — |")
            lines.append("")
    g = res.get("goals", {})
    if g:
        lines += ["## Goals", ""] + [f"- {k}: {v}" for k, v in g.items()] + [""]
    return "\n".join(lines)


def _sweep_table(res: dict, key: str, title: str, intro: str, what: str, last: str, cells) -> list[str]:
    """The Markdown section of the sweep ``key`` over every motion that has one: one row per
    variant, ``cells(row) -> (variant, last column)`` around the bpvf, Y, U and V columns."""
    runs = [r for r in res["motions"] if r.get(key)]
    if not runs:
        return []
    lines = [f"## {title}, colour coded at {runs[0][key]['rate']} bpvf", "", intro, "",
             f"| motion | {what} | colour bpvf | Y mean / worst dB | U / V dB | {last} |", "|---|---|---|---|---|---|"]
    for r in runs:
        for w in r[key]["rows"]:
            name, end = cells(w)
            lines.append(f"| {r['motion']} | {name} | {w['color_bpvf']:.3f} | {w['y_psnr_mean']:.2f} / "
                         f"{w['y_psnr_min']:.2f} | {w['u_psnr_mean']:.2f} / {w['v_psnr_mean']:.2f} | {end} |")
    return lines + [""]


def _goals(res: dict) -> dict:
    vc = [r for r in res["motions"] if r["color"] == "vertex"]
    tx = [r for r in res["motions"] if r["color"] == "texture"]
    g = {}
    if vc:
        g["vertex colour: Y-PSNR >= 38 dB with the whole stream <= 2 bpvf"] = ", ".join(
            f"{r['motion']} ({r['frames']} frames) {r['y_psnr_mean']:.2f} dB (worst frame {r['y_psnr_min']:.2f}) at {r['bpvf']:.2f} bpvf" for r in vc)
        g[">= 10x fewer bytes than Draco with colour at equal Y-PSNR"] = ", ".join(
            f"{r['motion']} ({r['frames']} frames) {r['draco_over_ours']:.1f}x" for r in vc)
    if tx:
        g["texture: <= 3 Mbit/s at point-sampled Y-PSNR >= 34 dB"] = ", ".join(
            f"{r['motion']} ({r['frames']} frames) {r['mbit_per_s']:.2f} Mbit/s at {r['y_psnr_mean']:.1f} dB" for r in tx)
    g["colour adds <= 30 % to the run's time"] = ", ".join(
        f"{r['motion']} ({r['frames']} frames) {100 * r['overhead']['share_added']:.0f} %" for r in res["motions"])
    return g


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--motions", default="dance,boxing,kick")
    ap.add_argument("--textured", default="wave")
    ap.add_argument("--frames", default="48", help="frames of each coloured motion (one number: all)")
    ap.add_argument("--texture-frames", type=int, default=20)
    ap.add_argument("--texture-kbps", type=float, default=1500.0, help="the texture video's rate (pano4d run's default)")
    ap.add_argument("--texture-bpvf", type=float, default=1.5, help="the textured motion's geometry rate")
    ap.add_argument("--merge", action="store_true", help="keep the rows of docs/benchmarks/color.json not run now "
                    "(a row is a motion, its input kind and its frame count)")
    ap.add_argument("--curves", default="dance", help="motions that get the rate-PSNR curve")
    ap.add_argument("--color-bpvf", type=float, default=0.8)
    ap.add_argument("--bpvf", type=float, default=1.2, help="the geometry's rate: clips of 10-16 frames cannot be "
                    "coded at 1.2 bpvf (the connectivity alone costs 1.2 at 16 frames): give them 3")
    ap.add_argument("--no-curves", action="store_true")
    ap.add_argument("--recode", action="store_true", help="vertex-colour motions with a finished run: run its stages "
                    "after the tracking again (the tracking resumes; its seconds come from the run that tracked)")
    ap.add_argument("--fit-weights", default="", help="motions with curves also get a sweep of the colour fit's prior "
                    "weight at --color-bpvf (e.g. -1,0.05,0.3,1,2,4; -1: point-sampled)")
    ap.add_argument("--luma-weights", default="1,4", help="every vertex-colour motion also gets its colour coded "
                    "again at --color-bpvf with these luma weights (Y' against Cb, Cr: 1 is equal; '' for none)")
    ap.add_argument("--color-iterations", default="1500,3000,6000", help="every vertex-colour motion also gets its "
                    "colour coded again at --color-bpvf with these training iterations ('' for none)")
    ap.add_argument("--work", type=Path, default=ROOT / "bench" / "work" / "color")
    ap.add_argument("--out", type=Path, default=OUT)
    a = ap.parse_args()
    a.work.mkdir(parents=True, exist_ok=True)
    res = {"machine": f"{platform.node()} ({os.cpu_count()} cores)", "date": time.strftime("%Y-%m-%d"),
           "color_bpvf": a.color_bpvf, "bpvf": a.bpvf, "motions": []}
    motions = [x for x in a.motions.split(",") if x]
    fr = [int(x) for x in str(a.frames).split(",")]
    fr = fr + [fr[-1]] * (len(motions) - len(fr))
    for m, nf in zip(motions, fr):
        curves = not a.no_curves and m in a.curves.split(",")
        res["motions"].append(bench_motion(a.work, m, nf, "vertex", a.color_bpvf, curves, a.bpvf,
                                           fit_weights=[float(w) for w in a.fit_weights.split(",") if w] if curves else None,
                                           luma_weights=[float(w) for w in a.luma_weights.split(",") if w],
                                           recode=a.recode,
                                           iterations=[int(x) for x in a.color_iterations.split(",") if x]))
    for m in [x for x in a.textured.split(",") if x]:
        res["motions"].append(bench_motion(a.work, m, a.texture_frames, "texture", a.color_bpvf, False, a.texture_bpvf,
                                           a.texture_kbps))
    if a.merge and (a.out / "color.json").exists():
        old = json.loads((a.out / "color.json").read_text())
        ran = {(r["motion"], r["color"], r["frames"]) for r in res["motions"]}
        kept = [dict(r, measured=r.get("measured", old.get("date"))) for r in old["motions"]
                if (r["motion"], r["color"], r["frames"]) not in ran]
        res["motions"] = kept + res["motions"]
    res["goals"] = _goals(res)
    from pano4d._atomic import atomic_path

    a.out.mkdir(parents=True, exist_ok=True)
    with atomic_path(a.out / "color.json") as tmp:
        tmp.write_text(json.dumps(res, indent=1, default=float))
    with atomic_path(a.out / "color.md") as tmp:
        tmp.write_text(_md(res))
    print(_md(res))
    return 0


if __name__ == "__main__":
    sys.exit(main())
