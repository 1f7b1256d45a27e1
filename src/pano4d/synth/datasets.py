"""Data sets on disk: uncorrelated motion sequences, a FAUST-like set, a training set.

Layouts
-------
Motion (``make_motion``)::

    DIR/frame_0000.ply ...      uncorrelated scans, one per frame
    DIR/groundtruth.npz         GroundTruth: faces (F,3), vertices (N,V,3) = the consistent
                                animation, and per-scan-vertex (template face, bary)
    DIR/meta.json               subject, motion, fps, seeds, scan options, timings

FAUST-like (``make_faust``): ``tr_scan_000.ply`` ... (scan ``10*s + p`` is subject ``s``
in evaluation pose ``p``) plus ``groundtruth.npz`` and ``meta.json``.

Training (``make_training_set``): ``sample_00000.npz`` ... each with the scan
(``vertices``, ``faces``), its ground truth (``gt_face``, ``gt_bary``), the posed template
(``template``) and the pose; files are written atomically and existing ones are
skipped, so an interrupted run resumes where it stopped.

Evaluation bodies use the ``"eval"`` subject namespace and the library's ``eval`` poses;
training uses the ``"train"`` namespace and random poses built from ``train`` poses only,
so the two never share a subject or a pose.
"""

from __future__ import annotations

import json
import os
from collections.abc import Callable
from dataclasses import asdict, replace
from pathlib import Path

import numpy as np
from tqdm import tqdm

from pano4d._atomic import save_npz, write_text
from pano4d.errors import InputError
from pano4d.io.mesh import save_mesh, save_textured_obj
from pano4d.synth.body import get_body_model
from pano4d.synth.groundtruth import GroundTruth, scan_ground_truth
from pano4d.synth.humans import Subject, pose_bodies, sample_subjects, subject_rng
from pano4d.synth.motions import get_motion, motion_poses
from pano4d.synth.poses import DOFS, poses_in_split, random_poses
from pano4d.synth.scan import ScanOptions, simulate_scan


def _stats(values: list[float]) -> dict:
    a = np.asarray(values, np.float64)
    return {"min": float(a.min()), "mean": float(a.mean()), "max": float(a.max())}


def _scan_all(posed: np.ndarray, faces: np.ndarray, options: ScanOptions, seed: int, names: list[str],
              folder: Path, desc: str, progress: bool, paint: Callable | None = None) -> tuple[list[np.ndarray], dict]:
    """Scan every posed body and write it; ``paint(n, scan)`` writes a coloured scan instead."""
    scans_v, counts, secs = [], [], []
    it = range(len(posed))
    if progress:
        it = tqdm(it, desc=desc, unit="scan")
    for n in it:
        rng = np.random.default_rng(np.random.SeedSequence(entropy=seed, spawn_key=(7, n)))
        scan = simulate_scan(posed[n], faces, options, rng)
        if paint is None:
            save_mesh(folder / names[n], scan.vertices, scan.faces)
        else:
            paint(n, scan)
        scans_v.append(scan.vertices)
        counts.append(len(scan.vertices))
        secs.append(scan.seconds)
    return scans_v, {"vertices": _stats(counts), "seconds_per_scan": _stats(secs)}


def _write_ground_truth(folder: Path, faces: np.ndarray, posed: np.ndarray, scans_v: list[np.ndarray], names: list[str],
                        meta: dict, stats: dict, hide: tuple[str, ...] = ()) -> GroundTruth:
    """Ground truth of a scanned set to ``folder/groundtruth.npz`` and its ``meta.json``
    (with the scan-to-body distances and the scan statistics; ``hide``: keys kept out of
    the JSON, too long to read)."""
    gt, dists = GroundTruth.from_scans(faces, list(posed), scans_v, names, meta)
    meta["scan_to_body_mm"] = {"max": float(max(d.max() for d in dists) * 1e3),
                               "mean": float(np.mean([d.mean() for d in dists]) * 1e3)}
    meta.update(stats)
    gt.meta = meta
    gt.save(folder / "groundtruth.npz")
    write_text(folder / "meta.json", json.dumps({k: v for k, v in meta.items() if k not in hide}, indent=2))
    return gt


def _painter(folder: Path, names: list[str], posed: np.ndarray, faces: np.ndarray, rest: np.ndarray, color: str,
             texture_size: int, seed: int) -> Callable:
    """``paint(n, scan)``: write scan ``n`` with the subject's albedo as the camera saw it."""
    from pano4d.synth.color import albedo, camera_response, frame_gains, texture_atlas

    height = (float(rest[:, 2].min()), float(rest[:, 2].max()))
    gains = frame_gains(len(posed), seed)

    def paint(n: int, scan) -> None:
        gf, gb, _ = scan_ground_truth(scan.vertices, posed[n], faces)
        rest_pts = np.einsum("nk,nkj->nj", gb, rest[faces[gf]])
        rng = np.random.default_rng(np.random.SeedSequence(entropy=seed, spawn_key=(47, n)))
        if color == "texture":
            uv, img = texture_atlas(scan.vertices, scan.faces, rest_pts, height, gains[n], rng, texture_size, seed)
            save_textured_obj(folder / names[n], scan.vertices, scan.faces, uv, img)
        else:
            save_mesh(folder / names[n], scan.vertices, scan.faces,
                      colors=camera_response(albedo(rest_pts, height, seed), gains[n], rng))

    return paint


def color_truth(gt: GroundTruth, n: int, fine: bool = False) -> np.ndarray:
    """``(S_n, 3) float32`` ground-truth colour of scan ``n``'s vertices: the albedo at each
    vertex's ground-truth point, without the camera's flicker or noise (a coloured
    :func:`make_motion` sequence; ``fine``: the texture's albedo)."""
    from pano4d.synth.color import albedo

    c = gt.meta.get("color")
    if not c:
        raise InputError("the sequence was synthesised without colour (pano4d synth motion --color)")
    rest = _rest_body(Subject.from_json(gt.meta["subject"]))
    face, bary = gt.scan(n)
    pts = np.einsum("nk,nkj->nj", bary, rest[gt.faces[face]])
    return albedo(pts, (float(rest[:, 2].min()), float(rest[:, 2].max())), gt.meta["seed"], fine=fine)


def _rest_body(subject: Subject) -> np.ndarray:
    return pose_bodies(subject, {}, ground=True)[0]


def make_motion(out: str | os.PathLike[str], motion: str = "jumping_jacks", frames: int = 20, fps: float = 30.0,
                subject: Subject | None = None, options: ScanOptions | None = None, seed: int = 0,
                progress: bool = True, variation: float = 1.0, color: str | None = None,
                texture_size: int = 1024) -> GroundTruth:
    """Write an uncorrelated scan sequence of one subject doing a named motion.

    Parameters
    ----------
    out
        Output folder (created).
    motion
        Motion name (:data:`pano4d.synth.motions.MOTIONS`).
    frames, fps
        Length and rate of the clip.
    subject
        Who moves; by default subject ``seed`` of the ``"motion"`` namespace.
    options
        Scan simulation (faithful ``"mc"`` by default).
    seed
        Seeds the subject (when not given), the motion's natural variation and every scan.
    variation
        Cycle-to-cycle variation of the motion (0 = exactly periodic).
    color
        ``None`` (grey PLY scans), ``"vertex"`` (PLY with per-vertex colour) or
        ``"texture"`` (OBJ + MTL + PNG, a fresh atlas per frame): the subject's albedo under
        a per-frame exposure / white-balance flicker and sensor noise
        (:mod:`pano4d.synth.color`); :func:`color_truth` gives the albedo itself.
    texture_size
        Side of each frame's texture image, texels.

    Returns
    -------
    GroundTruth
        Also written to ``out/groundtruth.npz``.
    """
    get_motion(motion)
    options = options or ScanOptions()
    folder = Path(out)
    folder.mkdir(parents=True, exist_ok=True)
    model = get_body_model()
    subject = subject or sample_subjects(1, seed=seed, namespace="motion", model=model)[0]
    poses, heights = motion_poses(motion, frames, fps, variation=variation, seed=seed)
    trans = np.zeros((frames, 3))
    trans[:, 2] = heights
    posed = pose_bodies(subject, poses, translation=trans, ground=True, model=model)
    if color not in (None, "vertex", "texture"):
        raise ValueError(f"color must be None, 'vertex' or 'texture', got {color!r}")
    names = [f"frame_{k:04d}.{'obj' if color == 'texture' else 'ply'}" for k in range(frames)]
    paint = None if color is None else _painter(folder, names, posed, np.asarray(model.faces), _rest_body(subject),
                                                color, texture_size, seed)
    scans_v, stats = _scan_all(posed, model.faces, options, seed, names, folder, f"scanning {motion}", progress,
                               paint)
    meta = {"kind": "motion", "motion": motion, "frames": frames, "fps": fps, "seed": seed, "variation": variation,
            "color": color, **({"texture_size": texture_size} if color == "texture" else {}),
            "subject": subject.to_json(), "scan_options": asdict(options), "poses": poses.tolist(),
            "dofs": list(DOFS), "root_height_m": heights.tolist()}
    return _write_ground_truth(folder, model.faces, posed, scans_v, names, meta, stats, hide=("poses",))


def make_faust(out: str | os.PathLike[str], subjects: int = 10, poses: int = 10, options: ScanOptions | None = None,
               seed: int = 0, progress: bool = True) -> GroundTruth:
    """Write a FAUST-like set: ``subjects`` evaluation subjects x ``poses`` evaluation poses.

    Scan ``10*s + p`` (file ``tr_scan_{n:03d}.ply``) is subject ``s`` in pose ``p``.
    """
    options = options or ScanOptions()
    eval_poses = poses_in_split("eval")
    if poses > len(eval_poses):
        raise ValueError(f"only {len(eval_poses)} evaluation poses exist, asked for {poses}")
    folder = Path(out)
    folder.mkdir(parents=True, exist_ok=True)
    model = get_body_model()
    subs = sample_subjects(subjects, seed=seed, namespace="eval", model=model)
    P = np.stack([p.vector for p in eval_poses[:poses]])
    posed, who, which = [], [], []
    for s in subs:
        posed.append(pose_bodies(s, P, ground=True, model=model))
        who += [s.name] * poses
        which += [p.name for p in eval_poses[:poses]]
    posed_a = np.concatenate(posed)
    names = [f"tr_scan_{n:03d}.ply" for n in range(len(posed_a))]
    scans_v, stats = _scan_all(posed_a, model.faces, options, seed, names, folder, "scanning FAUST-like set",
                               progress)
    meta = {"kind": "faust", "seed": seed, "subjects": [s.to_json() for s in subs],
            "scan_subject": who, "scan_pose": which, "scan_options": asdict(options)}
    return _write_ground_truth(folder, model.faces, posed_a, scans_v, names, meta, stats)


def make_training_set(out: str | os.PathLike[str], subjects: int = 200, poses_per_subject: int = 10,
                      options: ScanOptions | list[ScanOptions] | None = None, seed: int = 1, progress: bool = True,
                      vary: bool = False) -> list[Path]:
    """Write (or resume) a training set: many ``"train"`` subjects in random training poses.

    Parameters
    ----------
    options
        How to scan; a list gives a mixed set (each sample draws one of them uniformly:
        e.g. ``fast``, ``mc`` and ``capture`` tessellations side by side).
    vary
        Draw each sample's noise uniformly in ``[0, noise_mm]`` and its hole count in
        ``0 .. holes`` instead of using the options' values for all.

    Each sample ``k = s * poses_per_subject + j`` depends only on ``(seed, s, j)``, so a
    resumed or extended run produces the same files (with the same options). Returns the
    sample paths.
    """
    choices = list(options) if isinstance(options, (list, tuple)) else [options or ScanOptions(method="fast")]
    folder = Path(out)
    folder.mkdir(parents=True, exist_ok=True)
    model = get_body_model()
    paths = [folder / f"sample_{k:05d}.npz" for k in range(subjects * poses_per_subject)]
    todo_subjects = sorted({k // poses_per_subject for k, p in enumerate(paths) if not p.exists()})
    bar = tqdm(total=len(paths), initial=len(paths) - sum(not p.exists() for p in paths), desc="training set",
               unit="sample", disable=not progress)
    if todo_subjects:
        all_subs = sample_subjects(max(todo_subjects) + 1, seed=seed, namespace="train", model=model)
    for s in todo_subjects:
        sub = all_subs[s]
        prng = subject_rng(seed, "train-poses", s)
        P = random_poses(poses_per_subject, prng, split="train")
        posed = pose_bodies(sub, P, ground=True, model=model)
        for j in range(poses_per_subject):
            k = s * poses_per_subject + j
            if paths[k].exists():
                continue
            rng = np.random.default_rng(np.random.SeedSequence(entropy=seed, spawn_key=(11, s, j)))
            opt = choices[int(rng.integers(len(choices)))] if len(choices) > 1 else choices[0]
            if vary:
                opt = replace(opt, noise_mm=float(rng.uniform(0, opt.noise_mm)),
                              holes=int(rng.integers(0, opt.holes + 1)))
            scan = simulate_scan(posed[j], model.faces, opt, rng)
            f, b, d = scan_ground_truth(scan.vertices, posed[j], model.faces)
            save_npz(paths[k], vertices=scan.vertices.astype(np.float32), faces=scan.faces.astype(np.int32),
                     gt_face=f.astype(np.int32), gt_bary=b.astype(np.float32),
                     template=posed[j].astype(np.float32), pose=P[j].astype(np.float32),
                     subject=np.array(json.dumps(sub.to_json())),
                     scan=np.array(json.dumps({**asdict(opt), **scan.info})))
            bar.update(1)
    bar.close()
    write_text(folder / "meta.json", json.dumps({"kind": "train", "seed": seed, "subjects": subjects,
                                                 "poses_per_subject": poses_per_subject,
                                                 "scan_options": [asdict(o) for o in choices], "vary": vary,
                                                 "template_faces": "see pano4d.synth.get_body_model().faces"},
                                                indent=2))
    return paths
