"""The ``pano4d`` command line: a thin layer over the stages.

Bad input ends with one line ``pano4d: error: FILE: problem`` on stderr and exit status 2,
never a traceback.
"""

from __future__ import annotations

import os
import sys
import warnings
from enum import Enum
from pathlib import Path
from typing import Annotated, Optional

import numpy as np
import typer

from pano4d.errors import InputError, Pano4dError

app = typer.Typer(add_completion=False, no_args_is_help=True,
                  help="pano4d: temporally coherent 4D humans from uncorrelated mesh sequences.")
synth_app = typer.Typer(no_args_is_help=True, help="Synthetic 4D humans with exact ground truth (anny).")
app.add_typer(synth_app, name="synth")


class Method(str, Enum):
    mc = "mc"
    acvd = "acvd"
    fast = "fast"
    capture = "capture"


def _scan_options(method: Method, vmin: int, vmax: int, noise_mm: float, holes: int, merge: bool):
    from pano4d.synth.scan import ScanOptions

    try:
        return ScanOptions(method=method.value, vertices=(vmin, vmax), noise_mm=noise_mm, holes=holes, merge=merge)
    except ValueError as exc:
        raise InputError(str(exc)) from None


ScanMethod = Annotated[Method, typer.Option("--method", help="Re-meshing: mc (faithful, merges contacts), acvd (faithful, keeps topology), fast (training volume), capture (camera ring + screened Poisson, like a studio).")]
VMin = Annotated[int, typer.Option("--min-vertices", help="Fewest vertices per scan.")]
VMax = Annotated[int, typer.Option("--max-vertices", help="Most vertices per scan.")]
Noise = Annotated[float, typer.Option("--noise-mm", help="Normal noise std, millimetres.")]
Holes = Annotated[int, typer.Option("--holes", help="Small holes per scan.")]
Merge = Annotated[bool, typer.Option("--merge/--no-merge", help="Let touching limbs merge (mc).")]
Seed = Annotated[int, typer.Option("--seed", help="Random seed (results are deterministic given it).")]


@synth_app.command("motion")
def synth_motion(
    name: Annotated[str, typer.Argument(help="Motion: jumping_jacks, march, squat, boxing, yoga, dance, kick, wave, bend, run.")],
    out: Annotated[Path, typer.Option("--out", help="Output folder.")],
    frames: Annotated[int, typer.Option("--frames", min=1, help="Number of frames.")] = 20,
    fps: Annotated[float, typer.Option("--fps", min=1.0, help="Frames per second.")] = 30.0,
    method: ScanMethod = Method.mc,
    min_vertices: VMin = 10_000,
    max_vertices: VMax = 30_000,
    noise_mm: Noise = 0.0,
    holes: Holes = 0,
    merge: Merge = True,
    seed: Seed = 0,
    color: Annotated[bool, typer.Option("--color", help="Per-vertex colour (PLY): an albedo fixed to the body (stripes, checks, mottling) under a per-frame exposure / white-balance flicker and sensor noise.")] = False,
    textured: Annotated[bool, typer.Option("--textured", help="Textured scans (OBJ + MTL + PNG): a fresh UV atlas per frame and an image with detail finer than the vertex spacing.")] = False,
    texture_size: Annotated[int, typer.Option("--texture-size", min=64, max=8192, help="Side of each frame's texture image (--textured), texels.")] = 1024,
) -> None:
    """An uncorrelated scan sequence of a named motion, plus its ground truth."""
    from pano4d.synth import MOTIONS, make_motion

    if name not in MOTIONS:
        raise InputError(f"unknown motion {name!r}; known: {', '.join(MOTIONS)}")
    if color and textured:
        raise InputError("--color and --textured exclude each other (a textured scan has its colour in the texture)")
    gt = make_motion(out, name, frames, fps, options=_scan_options(method, min_vertices, max_vertices, noise_mm, holes, merge),
                     seed=seed, color="texture" if textured else "vertex" if color else None, texture_size=texture_size)
    m = gt.meta
    typer.echo(f"wrote {frames} frames to {out} ({m['vertices']['min']:.0f}-{m['vertices']['max']:.0f} vertices, "
               f"{m['seconds_per_scan']['mean']:.2f} s/scan, scan-to-body max {m['scan_to_body_mm']['max']:.1f} mm)")


@synth_app.command("faust")
def synth_faust(
    out: Annotated[Path, typer.Option("--out", help="Output folder.")],
    subjects: Annotated[int, typer.Option("--subjects", min=1, help="Evaluation subjects.")] = 10,
    poses: Annotated[int, typer.Option("--poses", min=1, max=10, help="Evaluation poses per subject.")] = 10,
    method: ScanMethod = Method.mc,
    min_vertices: VMin = 10_000,
    max_vertices: VMax = 30_000,
    noise_mm: Noise = 0.0,
    holes: Holes = 0,
    merge: Merge = True,
    seed: Seed = 0,
) -> None:
    """A FAUST-like set: subjects x poses scans with ground-truth correspondences."""
    from pano4d.synth import make_faust

    gt = make_faust(out, subjects, poses, _scan_options(method, min_vertices, max_vertices, noise_mm, holes, merge), seed)
    typer.echo(f"wrote {len(gt)} scans to {out}")


@synth_app.command("train")
def synth_train(
    out: Annotated[Path, typer.Option("--out", help="Output folder (re-running resumes).")],
    subjects: Annotated[int, typer.Option("--subjects", min=1, help="Training subjects.")] = 200,
    poses: Annotated[int, typer.Option("--poses", min=1, help="Random poses per subject.")] = 10,
    method: Annotated[Optional[list[Method]], typer.Option("--method", help="Re-meshing (repeat for a mixed set: each sample draws one).")] = None,
    min_vertices: VMin = 10_000,
    max_vertices: VMax = 30_000,
    noise_mm: Noise = 0.0,
    holes: Holes = 0,
    vary: Annotated[bool, typer.Option("--vary", help="Per sample: noise uniform in [0, --noise-mm], holes in 0..--holes.")] = False,
    seed: Annotated[int, typer.Option("--seed", help="Random seed.")] = 1,
) -> None:
    """A training set for the descriptor network (resumable)."""
    from pano4d.synth import make_training_set

    opts = [_scan_options(m, min_vertices, max_vertices, noise_mm, holes, True) for m in (method or [Method.fast])]
    paths = make_training_set(out, subjects, poses, opts if len(opts) > 1 else opts[0], seed, vary=vary)
    typer.echo(f"{len(paths)} samples in {out}")


@synth_app.command("list")
def synth_list() -> None:
    """List the named motions and poses."""
    from pano4d.synth import MOTIONS, POSE_LIBRARY

    typer.echo("motions:")
    for m in MOTIONS.values():
        typer.echo(f"  {m.name:14s} {m.description}")
    typer.echo("poses:")
    for p in POSE_LIBRARY:
        typer.echo(f"  {p.name:18s} ({p.split})")


class Backend(str, Enum):
    raycast = "raycast"
    raster = "raster"
    composing = "composing"


class Up(str, Enum):
    z = "z"
    y = "y"


def _floats(text: str | None, name: str, n: int | None = None) -> list[float] | None:
    if text is None:
        return None
    try:
        vals = [float(x) for x in text.split(",") if x.strip()]
    except ValueError:
        raise InputError(f"--{name} expects comma-separated numbers, got {text!r}") from None
    if n is not None and len(vals) != n:
        raise InputError(f"--{name} expects {n} comma-separated numbers, got {text!r}")
    return vals


@app.command("pdm")
def pdm_cmd(
    mesh: Annotated[Path, typer.Argument(help="Mesh file (.ply, .obj, .off, .glb).")],
    out: Annotated[Path, typer.Option("--out", help="Output .npz.")],
    width: Annotated[int, typer.Option("--width", help="Columns (azimuths).")] = 512,
    height: Annotated[int, typer.Option("--height", help="Rows.")] = 512,
    latitudes: Annotated[str, typer.Option("--latitudes", help="Degrees, comma-separated.")] = "10,20,30,40,50,60",
    radius: Annotated[Optional[float], typer.Option("--radius", help="Camera circle radius (default 2 r_b).")] = None,
    fov: Annotated[Optional[float], typer.Option("--fov", help="Vertical field of view, degrees (default 2 asin(r_b/R)).")] = None,
    center: Annotated[Optional[str], typer.Option("--center", help="x,y,z (default: bounding-box centre).")] = None,
    up: Annotated[Up, typer.Option("--up", help="Up axis.")] = Up.z,
    backend: Annotated[Backend, typer.Option("--backend", help="raycast (exact), raster (CM rasteriser), composing (slow reference).")] = Backend.raycast,
    png: Annotated[Optional[Path], typer.Option("--png", help="Also draw the PDMs into this PNG.")] = None,
) -> None:
    """Render the panoramic depth maps of a mesh."""
    from pano4d.io import load_mesh
    from pano4d.pdm import render_pdms, save_stack

    m = load_mesh(mesh)
    try:
        st = render_pdms(m.vertices, m.faces, latitudes=_floats(latitudes, "latitudes"), width=width, height=height,
                         radius=radius, fov=fov, center=_floats(center, "center", 3), up=up.value, backend=backend.value)
    except InputError as exc:
        raise InputError(exc.message, mesh) from None
    cam = st.camera
    save_stack(out, st)
    if png is not None:
        from pano4d.viz.pdm import save_pdm_figure

        save_pdm_figure(png, st, title=f"{mesh.name}: {cam.n_views} PDMs {cam.width}x{cam.height}")
    cov = float((st.face >= 0).mean())
    typer.echo(f"wrote {out}: {cam.n_views} PDMs of {cam.height}x{cam.width} ({backend.value}), "
               f"R = {cam.radius:.3f} m, fov = {cam.fov_deg:.1f} deg, {cov:.0%} of pixels hit")


class Device(str, Enum):
    auto = "auto"
    cpu = "cpu"
    cuda = "cuda"


@app.command("train")
def train_cmd(
    data: Annotated[list[Path], typer.Option("--data", help="Training set folder (pano4d synth train) or a rendered cache .npz; repeat to join several.")],
    out: Annotated[Path, typer.Option("--out", help="Run folder (checkpoints, metrics, curves, model).")],
    config: Annotated[Optional[Path], typer.Option("--config", help="JSON file of TrainConfig fields (others keep defaults).")] = None,
    resume: Annotated[bool, typer.Option("--resume", help="Continue the run in --out from its checkpoint.")] = False,
    views: Annotated[Optional[str], typer.Option("--views", help="pdm or perspective (overrides the config).")] = None,
    steps: Annotated[Optional[int], typer.Option("--steps", min=1, help="Optimiser steps (overrides the config).")] = None,
    reg_weight: Annotated[Optional[float], typer.Option("--lambda", help="Weight of L_reg (overrides the config).")] = None,
    threads: Annotated[Optional[int], typer.Option("--threads", min=1, help="CPU threads for torch.")] = None,
    init: Annotated[Optional[Path], typer.Option("--init", help="Start from this model's weights (continued training).")] = None,
    device: Annotated[Device, typer.Option("--device", help="auto, cpu or cuda.")] = Device.auto,
) -> None:
    """Train the descriptor network (torchrun for several GPUs or nodes)."""
    import json as _json

    import torch

    from pano4d.net.train import TrainConfig, cache_for, train

    if threads:
        torch.set_num_threads(threads)
    cfg = TrainConfig()
    if config is not None:
        if not config.is_file():
            raise InputError("no such config file", config)
        try:
            raw = _json.loads(config.read_text())
        except ValueError as exc:
            raise InputError(f"not valid JSON ({exc})", config) from None
        cfg = TrainConfig.from_json(raw)
    if views is not None:
        if views not in ("pdm", "perspective"):
            raise InputError(f"--views must be pdm or perspective, got {views!r}")
        cfg.views = views
    if steps is not None:
        cfg.steps = steps
    if reg_weight is not None:
        cfg.reg_weight = reg_weight
    if init is not None:
        cfg.init = str(init.resolve())
    if resume and (out / "config.json").exists():
        cfg = TrainConfig.from_json(_json.loads((out / "config.json").read_text()))
    caches = [cache_for(d, cfg) for d in data]
    info = train(caches, out, cfg, device=device.value, resume=resume)
    if int(os.environ.get("RANK", "0")) != 0:
        return
    val = info.get("validation", {})
    typer.echo(f"{out}: {info['steps']} steps in {info['train_seconds'] / 60:.1f} min on {info['device']}, "
               f"validation accuracy {100 * val.get('mean_accuracy', float('nan')):.1f} %")


class MatchMethod(str, Enum):
    voting = "voting"
    vertex = "vertex"


@app.command("match")
def match_cmd(
    src: Annotated[Path, typer.Argument(help="Source mesh.")],
    tgt: Annotated[Path, typer.Argument(help="Target mesh.")],
    out: Annotated[Path, typer.Option("--out", help="Output .npz: target_vertex (V_src,) int64, confidence (V_src,) float32, voted (V_src,) bool.")],
    model: Annotated[Optional[str], typer.Option("--model", help="Model .safetensors or run folder; 'pdm' (default), 'pdm_v1' (the previous default) or 'perspective' for the shipped ones.")] = None,
    method: Annotated[MatchMethod, typer.Option("--method", help="voting (Algorithm 1) or vertex (averaged per-vertex features, the ablation).")] = MatchMethod.voting,
    up: Annotated[Up, typer.Option("--up", help="The meshes' up axis.")] = Up.z,
    refine: Annotated[bool, typer.Option("--refine/--no-refine", help="Geodesic-consistency refinement after voting (docs/match.md).")] = False,
    zoomout: Annotated[Optional[bool], typer.Option("--zoomout/--no-zoomout", help="ZoomOut (spectral refinement) seeded by the voting map: the default, the most accurate (docs/match.md); --no-zoomout: the paper's voting alone.")] = None,
    png: Annotated[Optional[Path], typer.Option("--png", help="Also draw source and target side by side, the target coloured through the map.")] = None,
    device: Annotated[Device, typer.Option("--device", help="auto, cpu or cuda.")] = Device.auto,
) -> None:
    """Dense correspondence from SRC to TGT (any unit: the descriptors are scale-free)."""
    import time as _time

    import numpy as np

    from pano4d._atomic import save_npz
    from pano4d.io import load_mesh
    from pano4d.match import Matcher

    if out.suffix != ".npz":
        raise InputError("output must end in .npz", out)
    if zoomout is None:
        zoomout = not refine  # the best measured configuration unless --refine asks for the other
    if refine and zoomout:
        raise InputError("--refine and --zoomout are alternatives; choose one")
    meshes = []
    for p in (src, tgt):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # units do not matter here
            meshes.append(load_mesh(p, check_units=False))
    t = _time.perf_counter()
    m = Matcher(model, device=device.value, up=up.value)
    corr = m.match((meshes[0].vertices, meshes[0].faces), (meshes[1].vertices, meshes[1].faces), method=method.value,
                   refine=refine, zoomout=zoomout)
    sec = _time.perf_counter() - t
    save_npz(out, target_vertex=corr.target_vertex.astype(np.int64), confidence=corr.confidence.astype(np.float32),
             voted=corr.voted)
    if png is not None:
        from pano4d.viz.match import save_match_figure

        save_match_figure(png, meshes[0].vertices, meshes[0].faces, meshes[1].vertices, meshes[1].faces,
                          corr.target_vertex, up=up.value, title=f"{src.name} -> {tgt.name}")
    seed = (f"ZoomOut from votes on {int(corr.voted.sum())} sample vertices" if zoomout
            else f"{corr.n_unvoted} without votes (propagated)")
    typer.echo(f"wrote {out}: {len(corr.target_vertex)} source vertices, {seed}, "
               f"median confidence {float(np.median(corr.confidence)):.2f}, {sec:.1f} s")


TrackSettingsFile = Annotated[Optional[Path], typer.Option("--track-settings", help="JSON file of tracking settings (any subset of TrackSettings: frame, refine, register; docs/track.md).")]


def _track_settings(path: Path | None):
    from pano4d.track import TrackSettings

    return TrackSettings() if path is None else TrackSettings.load(path)


def _echo_flags(names: list[str], details: list[list[str]]) -> None:
    """One line on stderr per flagged frame (pano4d.track.checks)."""
    for name, d in zip(names, details, strict=False):
        if d:
            typer.echo(f"flagged {name}: {'; '.join(d)}", err=True)


@app.command("track")
def track_cmd(
    frames: Annotated[list[Path], typer.Argument(help="A folder of per-frame meshes (natural sort) or the mesh files in order.")],
    out: Annotated[Path, typer.Option("--out", help="Output .npz: faces, vertices (N,V,3), reference, frame_face, frame_bary, confidence, outlier, frames.")],
    reference: Annotated[Optional[int], typer.Option("--reference", help="Reference frame index (default: low genus, the pose in the middle of the take).")] = None,
    frame_range: Annotated[Optional[str], typer.Option("--frames", help="Only frames a:b (Python slice of the sorted files).")] = None,
    up: Annotated[Up, typer.Option("--up", help="The meshes' up axis.")] = Up.z,
    png: Annotated[Optional[Path], typer.Option("--png", help="Also draw a strip of tracked frames coloured by a fixed texture on the reference.")] = None,
    work: Annotated[Optional[Path], typer.Option("--work", help="Folder for per-frame results (resumable; default: OUT's name + '.work').")] = None,
    model: Annotated[Optional[str], typer.Option("--model", help="Descriptor model (default: the shipped PDM model).")] = None,
    refine: Annotated[bool, typer.Option("--refine/--no-refine", help="Sequence stages (outlier re-solve, deformation-graph registration); --no-refine gives the per-frame maps' points.")] = True,
    fps: Annotated[float, typer.Option("--fps", min=0.001, help="Frame rate of the sequence (scales the temporal thresholds).")] = 30.0,
    device: Annotated[Device, typer.Option("--device", help="auto, cpu or cuda.")] = Device.auto,
    track_settings: TrackSettingsFile = None,
) -> None:
    """Track a sequence of uncorrelated scans: one mesh (the reference frame) moving through every frame."""
    from pano4d.io.mesh import list_mesh_files
    from pano4d.match import Matcher
    from pano4d.surface import SurfaceFiles
    from pano4d.track import Segment, save_segments, track, track_segments
    from pano4d.track.photometric import aligns_colors, refine_segments

    if out.suffix != ".npz":
        raise InputError("output must end in .npz", out)
    if len(frames) == 1 and frames[0].is_dir():
        files = list_mesh_files(frames[0])
    else:
        for p in frames:
            if p.is_dir():
                raise InputError("give one folder or a list of mesh files, not both", p)
        files = list(frames)
    fr = _frame_range(frame_range)
    if fr is not None:
        files = files[slice(*fr)]
    if not files:
        raise InputError(f"--frames {frame_range} selects no frame")
    # read as the stages need them, not all held (track refuses mixed units, for the whole sequence)
    meshes = SurfaceFiles(files).read_all()
    if reference is not None and not 0 <= reference < len(meshes):
        raise InputError(f"--reference {reference} out of range: {len(meshes)} frames (0..{len(meshes) - 1})")
    settings = _track_settings(track_settings)
    m = Matcher(model, device=device.value, up=up.value)
    wdir = work if work is not None else out.with_name(out.stem + ".work")
    if refine:
        segs = track_segments(meshes, m, reference=reference, settings=settings, names=[p.name for p in files],
                              work=wdir, progress=True, fps=fps)
    else:
        segs = [Segment(0, track(meshes, m, reference=reference, settings=settings, names=[p.name for p in files],
                                 work=wdir, progress=True, refine=False, fps=fps))]
    if refine and aligns_colors([s.color_kind for s in meshes], settings.photometric):
        # scans with vertex colours: the tracked points slid onto the reference's colours
        segs = refine_segments(segs, files, settings.photometric, progress=True)
    save_segments(out, segs)
    for k, sg in enumerate(segs if len(segs) > 1 else []):
        t = sg.tracked
        typer.echo(f"segment {k}: frames {sg.start}-{sg.stop - 1}, reference {sg.reference} "
                   f"({t.frames[t.reference]}), {t.n_vertices} vertices")
    tr = max(segs, key=lambda sg: sg.tracked.n_frames).tracked
    if png is not None:
        from pano4d.viz.track import save_track_strip

        save_track_strip(png, tr.vertices, tr.faces, tr.reference, up=up.value, labels=tr.frames,
                         title=f"tracked from {tr.frames[tr.reference]} (fixed texture on the reference)")
    _echo_flags(tr.frames, tr.stats.get("flag_details") or [])
    t = tr.topology
    genus = ", ".join(f"{n}:{x.genus}/{x.boundaries}/{x.components}" for n, x in enumerate(t))
    sec = tr.stats["seconds"]["total"]
    typer.echo(f"frames (genus/boundaries/components): {genus}")
    if len(segs) > 1:
        typer.echo(f"wrote {out}: {len(segs)} segments, {len(meshes)} frames")
        return
    typer.echo(f"wrote {out}: {tr.n_frames} frames x {tr.n_vertices} vertices, reference {tr.reference} "
               f"({tr.frames[tr.reference]}), outliers {100 * float(tr.outlier.mean()):.1f} %, "
               f"median confidence {float(np.median(tr.confidence)):.2f}, {sec / tr.n_frames:.2f} s/frame")


@app.command("compress")
def compress_cmd(
    anim: Annotated[Path, typer.Argument(help="Animation: .npz with faces (F,3) and vertices (N,V,3), or a folder of frames sharing one connectivity.")],
    out: Annotated[Path, typer.Option("--out", help="Output .p4d.")],
    bpvf: Annotated[Optional[float], typer.Option("--bpvf", help="Target bits per vertex per frame (rate control: at most this, within 1% under it).")] = None,
    code_size: Annotated[Optional[int], typer.Option("--code-size", help="Code entries per vertex (no rate control).")] = None,
    iterations: Annotated[int, typer.Option("--iterations", min=1, help="Training iterations.")] = 1500,
    seed: Seed = 0,
    device: Annotated[Device, typer.Option("--device", help="auto, cpu or cuda.")] = Device.auto,
) -> None:
    """Compress a mesh animation with the trajectory autoencoder."""
    from pano4d._atomic import atomic_path
    from pano4d.codec import EncodeOptions, encode, load_animation

    if bpvf is not None and code_size is not None:
        raise InputError("give --bpvf or --code-size, not both")
    a = load_animation(anim)
    opts = EncodeOptions(code_size=code_size or 16, bpvf=bpvf, iterations=iterations, seed=seed,
                         device=device.value, progress=True)
    stream, rep = encode(a, opts)
    with atomic_path(out) as tmp:
        tmp.write_bytes(stream)
    typer.echo(f"wrote {out}: {rep.n_bytes} bytes, {rep.bpvf:.3f} bpvf ({a.n_frames} frames x {a.n_vertices} vertices), "
               f"code {rep.code_size}, q {rep.q_code}/{rep.q_weight} bits, {rep.seconds['total']:.1f} s")


def _read_stream(path: Path) -> bytes:
    if not path.is_file():
        raise InputError("no such file", path)
    return path.read_bytes()


def _frame_range(text: str | None) -> tuple[int | None, int | None] | None:
    if text is None:
        return None
    parts = text.split(":")
    if len(parts) != 2:
        raise InputError(f"--frames expects a:b, got {text!r}")
    try:
        return tuple(int(p) if p.strip() else None for p in parts)  # type: ignore[return-value]
    except ValueError:
        raise InputError(f"--frames expects integers a:b, got {text!r}") from None


@app.command("decompress")
def decompress_cmd(
    stream: Annotated[Path, typer.Argument(help=".p4d file.")],
    out: Annotated[Path, typer.Option("--out", help="Output .npz (faces, vertices) or a folder (one mesh per frame).")],
    frames: Annotated[Optional[str], typer.Option("--frames", help="Only frames a:b (Python slice, end excluded).")] = None,
) -> None:
    """Decode a .p4d stream."""
    from pano4d.codec import decode_segments, save_animation, save_decoded, segments_of

    data = _read_stream(stream)
    fr = _frame_range(frames)
    try:
        decs = decode_segments(data, slice(*fr) if fr else None, source=str(stream))
    except InputError as exc:
        raise InputError(exc.message, stream) from None
    a, b = decs[0].frames[0], decs[-1].frames[1]
    last = segments_of(data)[-1]
    total = last.start + last.frames
    if len(decs) == 1:
        dec = decs[0]
        save_animation(out, dec.animation, first_frame=dec.frames[0], colors=dec.colors)
        typer.echo(f"wrote {out}: frames {a}:{b} of {total}, {dec.header.vertices} vertices"
                   + (", with colour" if dec.colors is not None else ""))
        return
    if out.suffix.lower() == ".npz":  # the layout of pano4d run's decoded.npz
        save_decoded(out, decs, decs[0].header.fps)
    else:
        for d in decs:
            save_animation(out, d.animation, first_frame=d.frames[0], colors=d.colors)
    typer.echo(f"wrote {out}: frames {a}:{b} in {len(decs)} segments ("
               + ", ".join(f"{d.frames[0]}:{d.frames[1]} x {d.header.vertices} vertices" for d in decs) + ")"
               + (", with colour" if decs[0].colors is not None else ""))


@app.command("info")
def info_cmd(stream: Annotated[Path, typer.Argument(help=".p4d file.")]) -> None:
    """Print the header, the sections and the rate of a .p4d stream."""
    from dataclasses import asdict

    from pano4d.codec.container import read_container, segments_of
    from pano4d.codec.decode import color_info

    data = _read_stream(stream)
    segs = segments_of(data, str(stream))
    version = int.from_bytes(data[4:6], "little")
    vf = cbytes = 0
    for k, sg in enumerate(segs):
        hdr, secs = read_container(sg.data, str(stream))
        if len(segs) > 1:
            typer.echo(f"segment {k}: frames {sg.start}-{sg.start + sg.frames - 1}, {len(sg.data)} bytes")
        for key, v in asdict(hdr).items():
            typer.echo(f"{key:12s} {v}")
        typer.echo(f"{'version':12s} {int.from_bytes(sg.data[4:6], 'little')}")
        for tag, payload in secs.items():
            typer.echo(f"section {tag.decode():4s} {len(payload):10d} bytes")
        col = color_info(sg.data, str(stream))
        if col:
            typer.echo(f"{'colour':12s} code size {col['code_size']}, widths {col['hidden'][0]}x{col['hidden'][1]}, "
                       f"{col['q_code']}-bit codes, BT.709 Y'CbCr, {col['bytes']} bytes")
        if b"TXTR" in secs:
            from pano4d.codec.texture import texture_info

            tx = texture_info(secs[b"TXTR"], str(stream))
            typer.echo(f"{'texture':12s} {tx['size']}x{tx['size']} atlas, {tx['codec']} video {tx['video_bytes']} bytes "
                       f"({8 * tx['video_bytes'] / (hdr.frames / hdr.fps) / 1e3:.0f} kbit/s), UV layout "
                       f"{tx['uv_bytes']} bytes")
        vf += hdr.vertices * hdr.frames
        cbytes += (col["bytes"] if col else 0) + len(secs.get(b"TXTR", b""))
    frames = segs[-1].start + segs[-1].frames
    if len(segs) > 1:
        typer.echo(f"{'stream':12s} version {version}, {len(segs)} segments, {frames} frames")
    typer.echo(f"{'size':12s} {len(data)} bytes")
    typer.echo(f"{'bpvf':12s} {8 * len(data) / vf:.4f}")
    typer.echo(f"{'geometry':12s} {8 * (len(data) - cbytes) / vf:.4f} bpvf")
    secs_ = frames / hdr.fps
    if cbytes:
        typer.echo(f"{'colour':12s} {8 * cbytes / vf:.4f} bpvf")
    typer.echo(f"{'Mbit/s':12s} {8 * len(data) / secs_ / 1e6:.4f} at {hdr.fps:g} fps"
               + (f" (geometry {8 * (len(data) - cbytes) / secs_ / 1e6:.4f}, colour {8 * cbytes / secs_ / 1e6:.4f})"
                  if cbytes else ""))


Scheduler = Annotated[str, typer.Option("--scheduler", help="Where the per-frame work runs: local (a Dask local cluster sized to this machine), serial (this process) or a scheduler address, e.g. tcp://host:8786.")]
Workers = Annotated[Optional[int], typer.Option("--workers", min=1, help="Workers of the local cluster (default: one per core).")]
CodecIterations = Annotated[Optional[int], typer.Option("--iterations", min=1, help="Codec training iterations (default: the codec's; fewer: faster, larger error at the same rate).")]


def _echo_run(r: dict) -> None:
    f = r["figures"]
    pf = r.get("per_frame", [])
    _echo_flags([x["name"] for x in pf], [x.get("flag_details", []) for x in pf])
    typer.echo(f"tracked {f['frames']} frames from {f['reference_name']} ({f['vertices']} vertices); "
               f"stream {f['bpvf']:.2f} bpvf (Draco 11-bit of the scans: {f['draco11_bpvf_of_scans']:.2f}), "
               f"KG {f['kg']:.2f}")
    typer.echo(f"decoded vs input scans: mean {f['mean_mm']:.2f} mm, Hausdorff {f['hausdorff_mm_mean']:.2f} mm "
               f"(worst {f['hausdorff_mm_max']:.2f} mm, frame {f['worst_frame']})"
               + (f"; vs ground truth {f['gt_error_cm']:.2f} cm" if "gt_error_cm" in f else ""))
    if f.get("segments", 1) > 1:
        typer.echo(f"{f['segments']} segments (one reference could not cover every frame): "
                   + ", ".join(f"frames {t['start']}-{t['stop'] - 1} from {t['reference_name']}"
                               for t in f["segment_table"]))
    if "color_y_psnr_mean" in f:
        typer.echo(f"colour ({f['color']}): Y-PSNR {f['color_y_psnr_mean']:.1f} dB (worst {f['color_y_psnr_min']:.1f} dB, "
                   f"frame {f['worst_color_frame']}); geometry {f['geometry_bpvf']:.2f} + colour {f['color_bpvf']:.2f} "
                   f"bpvf, {f['mbit_per_s']:.2f} Mbit/s")
    if "color_dropped" in f:
        typer.echo(f"pano4d: warning: {f['color_dropped']}", err=True)
    typer.echo(f"{r['seconds']['total']:.1f} s ({r['seconds']['total'] / f['frames']:.2f} s/frame)")
    out = Path(r["output"])
    typer.echo(f"report: {out / 'report.html'}")
    typer.echo(f"viewer: {out / 'viewer.html'}")


ColorOpt = Annotated[bool, typer.Option("--color/--no-color", help="Carry the scans' colour (per-vertex or texture) through tracking, stream, viewer and report when every frame has one.")]
ColorBpvf = Annotated[float, typer.Option("--color-bpvf", min=0.01, help="The colour's own rate, bits per vertex per frame (added to --bpvf's geometry).")]
TextureKbps = Annotated[float, typer.Option("--texture-kbps", min=1.0, help="Textured input: the texture video's rate, kbit/s at --fps (one atlas per segment, re-filled every frame, AV1).")]
TextureSize = Annotated[int, typer.Option("--texture-size", min=0, max=8192, help="Textured input: the atlas's side, texels (even); 0 codes the texture as per-vertex colour at --color-bpvf instead.")]


def _texture(size: int, kbps: float):
    from pano4d.pipeline import TextureSettings

    if size % 2:
        raise InputError(f"--texture-size {size} must be even")
    return TextureSettings(size=size, kbps=kbps)


@app.command("run")
def run_cmd(
    scans: Annotated[Path, typer.Argument(help="Folder of per-frame scans (natural sort), metres.")],
    out: Annotated[Path, typer.Option("--out", help="Output folder (anim.npz, sequence.p4d, decoded.npz, report.html, viewer.html, sequence.glb, sequence.pc2 + sequence.obj, sequence.usdc, run.json; work/ to resume).")],
    bpvf: Annotated[float, typer.Option("--bpvf", min=0.01, help="Target rate of the stream, bits per vertex per frame.")] = 1.0,
    reference: Annotated[Optional[int], typer.Option("--reference", help="Reference frame index (default: low genus, the pose in the middle of the take).")] = None,
    up: Annotated[Up, typer.Option("--up", help="The scans' up axis.")] = Up.z,
    fps: Annotated[float, typer.Option("--fps", min=0.001, help="Frame rate of the sequence.")] = 30.0,
    scheduler: Scheduler = "local",
    workers: Workers = None,
    force: Annotated[bool, typer.Option("--force", help="Start over instead of resuming from OUT/work.")] = False,
    model: Annotated[Optional[str], typer.Option("--model", help="Descriptor model (default: the shipped PDM model).")] = None,
    seed: Seed = 0,
    device: Annotated[Device, typer.Option("--device", help="auto, cpu or cuda.")] = Device.auto,
    track_settings: TrackSettingsFile = None,
    iterations: CodecIterations = None,
    color: ColorOpt = True,
    color_bpvf: ColorBpvf = 0.8,
    texture_kbps: TextureKbps = 1500.0,
    texture_size: TextureSize = 1024,
) -> None:
    """The main job: scans -> tracked animation -> stream -> evaluation, report, viewer and exports."""
    from pano4d.parallel import scheduler_client
    from pano4d.pipeline import run_sequence

    settings = _track_settings(track_settings)
    with scheduler_client(scheduler, workers) as client:
        r = run_sequence(scans, out, bpvf=bpvf, reference=reference, up=up.value, fps=fps, client=client,
                         model=model, device=device.value, force=force, seed=seed, track_settings=settings,
                         iterations=iterations, color=color, color_bpvf=color_bpvf,
                         texture=_texture(texture_size, texture_kbps))
    _echo_run(r)


@app.command("batch")
def batch_cmd(
    listing: Annotated[Path, typer.Argument(help="Text file: one scan folder per line (# comments and blank lines skipped; relative paths from the file's folder).")],
    out: Annotated[Path, typer.Option("--out", help="Output folder: one sub-folder per sequence, named after its scan folder.")],
    bpvf: Annotated[float, typer.Option("--bpvf", min=0.01, help="Target rate, bits per vertex per frame.")] = 1.0,
    up: Annotated[Up, typer.Option("--up", help="The scans' up axis.")] = Up.z,
    fps: Annotated[float, typer.Option("--fps", min=0.001, help="Frame rate of the sequences.")] = 30.0,
    scheduler: Scheduler = "local",
    workers: Workers = None,
    force: Annotated[bool, typer.Option("--force", help="Redo finished sequences too.")] = False,
    model: Annotated[Optional[str], typer.Option("--model", help="Descriptor model.")] = None,
    device: Annotated[Device, typer.Option("--device", help="auto, cpu or cuda.")] = Device.auto,
    track_settings: TrackSettingsFile = None,
    iterations: CodecIterations = None,
    color: ColorOpt = True,
    color_bpvf: ColorBpvf = 0.8,
    texture_kbps: TextureKbps = 1500.0,
    texture_size: TextureSize = 1024,
) -> None:
    """Run many sequences on one scheduler, skipping those already finished (their run.json exists)."""
    from pano4d.parallel import scheduler_client
    from pano4d.pipeline import batch_folders, run_sequence

    settings = _track_settings(track_settings)
    jobs = batch_folders(listing, out)
    done = skipped = 0
    with scheduler_client(scheduler, workers) as client:
        for src, dst in jobs:
            if not force and (dst / "run.json").exists():
                typer.echo(f"skip {src} (finished: {dst / 'run.json'})")
                skipped += 1
                continue
            typer.echo(f"run {src} -> {dst}")
            r = run_sequence(src, dst, bpvf=bpvf, up=up.value, fps=fps, client=client, model=model,
                             device=device.value, force=force, track_settings=settings, iterations=iterations,
                             color=color, color_bpvf=color_bpvf, texture=_texture(texture_size, texture_kbps))
            _echo_run(r)
            done += 1
    typer.echo(f"{done} sequences run, {skipped} skipped, into {out}")


class ExportFormat(str, Enum):
    glb = "glb"
    meshopt_glb = "meshopt-glb"
    pc2 = "pc2"
    obj_seq = "obj-seq"
    ply_seq = "ply-seq"
    usd = "usd"


@app.command("export")
def export_cmd(
    source: Annotated[Path, typer.Argument(help="An animation (.npz from pano4d track / run, or decoded.npz) or a stream (.p4d).")],
    to: Annotated[ExportFormat, typer.Option("--to", help="glb (glTF 2.0, morph targets, +Y up; the reference frame's colour as COLOR_0), meshopt-glb (the same, 14-bit quantised and meshopt-compressed for the web: EXT_meshopt_compression, KHR_mesh_quantization), pc2 (Blender Point Cache 2, with an .obj beside it, +Y up), obj-seq (a folder of OBJ frames, +Y up, v x y z r g b with colour; a textured stream: OBJ + MTL + PNG per frame on one UV layout), ply-seq (a folder of PLY frames with vertex RGB) or usd (.usdc/.usda, time-sampled points, upAxis as --up).")],
    out: Annotated[Path, typer.Option("--out", help="Output file (glb, meshopt-glb, pc2, usd) or folder (obj-seq, ply-seq).")],
    up: Annotated[Up, typer.Option("--up", help="The animation's up axis (glb is written +Y up, as glTF requires).")] = Up.z,
) -> None:
    """Export an animation or a stream for other tools."""
    from pano4d.codec import decode_segments
    from pano4d.io.animation import load_animation_segments
    from pano4d.io.export import export_segments

    decs = []
    if source.suffix.lower() == ".p4d":
        if not source.is_file():
            raise InputError("no such file", source)
        decs = decode_segments(source.read_bytes(), source=str(source))
        parts = [(d.frames[0], d.animation, 0, None, d.colors) for d in decs]
    else:
        parts = load_animation_segments(source)
    if to == ExportFormat.obj_seq and any(d.texture is not None for d in decs):
        # a textured stream: per frame OBJ + MTL + its atlas frame (segments without: vertex colours)
        from pano4d.io.export import save_obj_sequence, save_textured_obj_sequence

        for d in decs:
            if d.texture is not None:
                save_textured_obj_sequence(out, d.animation, d.texture.uv, d.texture.frames(), up.value, d.frames[0])
            else:
                save_obj_sequence(out, d.animation, up=up.value, colors=d.colors, first=d.frames[0])
        p = out
    else:
        p = export_segments(parts, to.value, out, up=up.value)
    n = sum(an.n_frames for _, an, *_ in parts)
    typer.echo(f"wrote {p}: {n} frames x " + " / ".join(str(an.n_vertices) for _, an, *_ in parts) + " vertices "
               + (f"in {len(parts)} segments " if len(parts) > 1 else "") + f"({to.value})")


@app.command("demo")
def demo(
    out: Annotated[Path, typer.Option("--out", help="Output folder.")] = Path("demo_out"),
    motion: Annotated[str, typer.Option("--motion", help="Motion to synthesise.")] = "jumping_jacks",
    frames: Annotated[int, typer.Option("--frames", min=2, help="Frames.")] = 8,
    scheduler: Scheduler = "serial",
    seed: Seed = 0,
) -> None:
    """Built-in default: synthesise an uncorrelated sequence and run the main job on it
    (track, compress, decode, evaluate; report, viewer and exports)."""
    from pano4d.pipeline import run_demo
    from pano4d.synth import MOTIONS

    if motion not in MOTIONS:
        raise InputError(f"unknown motion {motion!r}; known: {', '.join(MOTIONS)}")
    from pano4d.parallel import scheduler_client

    with scheduler_client(scheduler) as client:
        r = run_demo(out, motion, frames, seed, client=client)
    typer.echo(f"wrote {r['sequence']}/ ({frames} scans + groundtruth.npz), {r['sequence_png']}, {r['pdm_png']}, "
               f"{r['track_png']}")
    _echo_run(r)


def main() -> None:
    """Console entry point: run the app, turning expected errors into one-line messages."""
    warnings.filterwarnings("ignore", category=UserWarning, module="warp")
    try:
        app(standalone_mode=False)
    except typer.Exit as e:
        sys.exit(e.exit_code)
    except (InputError, Pano4dError) as exc:
        typer.echo(f"pano4d: error: {exc}", err=True)
        sys.exit(2)
    except FileNotFoundError as exc:
        typer.echo(f"pano4d: error: {exc.filename}: no such file or folder", err=True)
        sys.exit(2)
    except KeyboardInterrupt:
        typer.echo("pano4d: interrupted", err=True)
        sys.exit(130)
    except OSError as exc:
        import errno

        if exc.errno not in (errno.ENOSPC, errno.EDQUOT):
            raise
        where = f"{exc.filename}: " if exc.filename else ""
        typer.echo(f"pano4d: error: {where}no space left on the device (every output written so far is whole; "
                   "rerun the same command once there is space, and it resumes)", err=True)
        sys.exit(2)
    except Exception as exc:  # click usage errors come through here in non-standalone mode
        try:  # typer >= 0.20 vendors click as typer._click
            from typer import _click as click
        except ImportError:  # pragma: no cover - older typer
            import click  # type: ignore[no-redef]

        if isinstance(exc, click.exceptions.ClickException):
            exc.show()
            sys.exit(exc.exit_code)
        abort = getattr(click.exceptions, "Abort", None) or getattr(click, "Abort", None)
        if abort is not None and isinstance(exc, abort):
            sys.exit(1)
        raise  # a bug: its traceback shows


if __name__ == "__main__":
    main()
