"""Whole-job functions on top of the stages (the command line calls these)."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np


def run_demo(out: str | os.PathLike[str], motion: str = "jumping_jacks", frames: int = 8, seed: int = 0,
             progress: bool = True) -> dict:
    """The built-in default: synthesise an uncorrelated sequence, draw it, render its PDMs,
    track it and compress the tracked animation.

    Writes into ``out``: ``sequence/`` (scans + ``groundtruth.npz``), ``sequence.png``,
    ``pdm_frame0.png``, ``anim.npz`` (tracked), ``track.png`` (the strip), ``sequence.p4d``.

    Returns
    -------
    A dict of what was written and measured (paths, tracking error against the ground
    truth in cm, bpvf, KG error of the stream against the tracked animation).
    """
    from pano4d._atomic import atomic_path
    from pano4d.codec import EncodeOptions, decode, encode
    from pano4d.eval import kg_error
    from pano4d.io import load_mesh
    from pano4d.match import Matcher
    from pano4d.pdm import render_pdms
    from pano4d.synth import make_motion
    from pano4d.synth.scan import ScanOptions
    from pano4d.track import track
    from pano4d.viz import image_grid, render_mesh, save_png
    from pano4d.viz.pdm import save_pdm_figure
    from pano4d.viz.track import save_track_strip

    out = Path(out)
    seq = out / "sequence"
    gt = make_motion(seq, motion, frames, fps=10.0, options=ScanOptions(method="mc", vertices=(10_000, 20_000)),
                     seed=seed, progress=progress)
    scans = [load_mesh(seq / n) for n in gt.names]
    allv = np.concatenate([s.vertices for s in scans])
    bounds = (allv.min(0), allv.max(0))
    ims = [render_mesh(s.vertices, s.faces, 200, 300, azimuth_deg=20, bounds=bounds) for s in scans]
    labels = [f"{s.name}: {s.n_vertices} v" for s in scans]
    save_png(out / "sequence.png", image_grid(ims, labels, columns=min(8, frames),
                                              title=f"pano4d demo: uncorrelated '{motion}' scans"))
    st = render_pdms(scans[0].vertices, scans[0].faces, backend="raster")
    save_pdm_figure(out / "pdm_frame0.png", st, title=f"6 PDMs of {scans[0].name}")
    tr = track(scans, Matcher(None), names=gt.names, work=out / "work", progress=progress, fps=10.0)
    tr.save(out / "anim.npz")
    save_track_strip(out / "track.png", tr.vertices, tr.faces, tr.reference, labels=tr.frames,
                     title=f"tracked '{motion}': fixed texture on the reference {tr.frames[tr.reference]}")
    f, b = gt.scan(tr.reference)
    truth = np.stack([gt.points_on(n, f, b) for n in range(len(gt))])
    err_cm = 100.0 * np.linalg.norm(tr.vertices - truth, axis=2)
    anim = tr.animation()
    stream, rep = encode(anim, EncodeOptions(bpvf=8.0, seed=seed, progress=progress))  # few frames: few bits
    with atomic_path(out / "sequence.p4d") as tmp:
        tmp.write_bytes(stream)
    kg = kg_error(anim.vertices, decode(stream).animation.vertices)
    return {"sequence": seq, "sequence_png": out / "sequence.png", "pdm_png": out / "pdm_frame0.png",
            "anim": out / "anim.npz", "track_png": out / "track.png", "stream": out / "sequence.p4d",
            "frames": frames, "reference": tr.reference, "track_error_cm": float(err_cm.mean()),
            "bpvf": rep.bpvf, "kg": kg}
