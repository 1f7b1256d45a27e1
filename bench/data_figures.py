"""Pictures for ``docs/data.md``: subjects, the pose library, one uncorrelated motion.

Writes ``docs/img/subjects.png``, ``docs/img/poses.png``, ``docs/img/motion_jumping_jacks.png``.

Usage::

    python bench/data_figures.py
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from pano4d.synth import (
    POSE_LIBRARY,
    ScanOptions,
    get_body_model,
    get_pose,
    motion_poses,
    pose_bodies,
    sample_subjects,
    simulate_scan,
)
from pano4d.viz import image_grid, render_mesh, save_png

IMG = Path(__file__).resolve().parents[1] / "docs" / "img"


def main() -> None:
    IMG.mkdir(parents=True, exist_ok=True)
    model = get_body_model()
    F = model.faces
    subs = sample_subjects(10, seed=0, namespace="eval", model=model)
    V = pose_bodies(subs, np.stack([get_pose("a_pose").vector] * len(subs)), ground=True, model=model)
    lo, hi = V.reshape(-1, 3).min(0), V.reshape(-1, 3).max(0)
    ims = [render_mesh(v, F, 160, 260, azimuth_deg=20, bounds=(lo, hi)) for v in V]
    labels = [f"{s.sex[0]} {s.age_years:.0f}y {s.height_m:.2f}m w{s.phenotypes['weight']:.1f}" for s in subs]
    save_png(IMG / "subjects.png", image_grid(ims, labels, columns=10,
                                              title="10 evaluation subjects (pano4d synth faust), sex / age / height / weight"))
    P = np.stack([p.vector for p in POSE_LIBRARY])
    V = pose_bodies(subs[1], P, ground=True, model=model)
    ims = [render_mesh(v, F, 140, 200, azimuth_deg=25) for v in V]
    save_png(IMG / "poses.png", image_grid(ims, [f"{p.name} ({p.split})" for p in POSE_LIBRARY], columns=10,
                                           title=f"pose library ({len(POSE_LIBRARY)} poses) on {subs[1].name}"))
    poses, heights = motion_poses("jumping_jacks", 10, fps=9.0)
    tr = np.zeros((10, 3))
    tr[:, 2] = heights
    V = pose_bodies(subs[0], poses, translation=tr, ground=True, model=model)
    lo, hi = V.reshape(-1, 3).min(0), V.reshape(-1, 3).max(0)
    ims, labels = [], []
    for k, v in enumerate(V):
        scan = simulate_scan(v, F, ScanOptions(method="mc"), rng=k)
        ims.append(render_mesh(scan.vertices, scan.faces, 150, 240, azimuth_deg=20, bounds=(lo, hi)))
        labels.append(f"frame {k}: {len(scan.vertices)} v")
    save_png(IMG / "motion_jumping_jacks.png", image_grid(ims, labels, columns=10,
                                                         title="jumping_jacks at 9 fps, each frame an independent mc scan"))
    print("wrote", *(p.name for p in IMG.glob("*.png")))


if __name__ == "__main__":
    main()
