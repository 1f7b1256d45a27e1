"""Whole-job functions on top of the stages (the command line calls these)."""

from __future__ import annotations

import os
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from pano4d.surface import SurfaceFiles


def run_demo(out: str | os.PathLike[str], motion: str = "jumping_jacks", frames: int = 8, seed: int = 0,
             progress: bool = True, client=None) -> dict:
    """The built-in default: synthesise an uncorrelated sequence, draw it and its PDMs, then
    run the main job on it (:func:`run_sequence`: track, compress, decode, evaluate, report,
    viewer, exports).

    Writes into ``out``: ``sequence/`` (scans + ``groundtruth.npz``), ``sequence.png``,
    ``pdm_frame0.png``, ``track.png`` (the tracked strip) and everything
    :func:`run_sequence` writes (:data:`RUN_OUTPUTS`). The scans are coloured (``synth
    --color``: the subject's albedo under a camera's flicker and noise), so the run carries
    colour through every stage. The stream is asked for 8 bpvf of geometry and 4 of colour: a
    sequence of 8 frames cannot be coded at 1 bpvf (the connectivity and the decoders alone
    cost more; the codec warns when a budget cannot be met).

    Returns
    -------
    ``run.json``'s content plus the demo's own paths (``sequence``, ``sequence_png``,
    ``pdm_png``, ``track_png``).
    """
    from pano4d.io import load_mesh
    from pano4d.pdm import render_pdms
    from pano4d.synth import make_motion
    from pano4d.synth.scan import ScanOptions
    from pano4d.track import load_segments
    from pano4d.viz import image_grid, render_mesh, save_png
    from pano4d.viz.pdm import save_pdm_figure
    from pano4d.viz.track import save_track_strip

    out = Path(out)
    seq = out / "sequence"
    gt = make_motion(seq, motion, frames, fps=10.0, options=ScanOptions(method="mc", vertices=(10_000, 20_000)),
                     seed=seed, progress=progress, color="vertex")
    scans = [load_mesh(seq / n) for n in gt.names]
    allv = np.concatenate([s.vertices for s in scans])
    bounds = (allv.min(0), allv.max(0))
    ims = [render_mesh(s.vertices, s.faces, 200, 300, azimuth_deg=20, bounds=bounds, colors=s.colors) for s in scans]
    labels = [f"{s.name}: {s.n_vertices} v" for s in scans]
    save_png(out / "sequence.png", image_grid(ims, labels, columns=min(8, frames),
                                              title=f"pano4d demo: uncorrelated '{motion}' scans"))
    st = render_pdms(scans[0].vertices, scans[0].faces, backend="raster")
    save_pdm_figure(out / "pdm_frame0.png", st, title=f"6 PDMs of {scans[0].name}")
    info = run_sequence(seq, out, bpvf=8.0, fps=10.0, client=client, seed=seed, progress=progress, color_bpvf=4.0)
    tr = max(load_segments(out / "anim.npz"), key=lambda sg: sg.tracked.n_frames).tracked
    save_track_strip(out / "track.png", tr.vertices, tr.faces, tr.reference, labels=tr.frames,
                     title=f"tracked '{motion}': fixed texture on the reference {tr.frames[tr.reference]}")
    info.update({"sequence": seq, "sequence_png": out / "sequence.png", "pdm_png": out / "pdm_frame0.png",
                 "track_png": out / "track.png"})
    return info


def batch_folders(listing: str | os.PathLike[str], out: str | os.PathLike[str]) -> list[tuple[Path, Path]]:
    """``(scan folder, output folder)`` per line of a batch list.

    Blank lines and ``#`` comments are skipped; relative paths are read from the list's
    folder. Output folders are ``out/<scan folder name>`` (``_2``, ``_3`` ... where two
    folders share a name).

    Raises
    ------
    InputError
        A missing list, an empty one, or a line that is not a folder (the message names the
        line).
    """
    from pano4d.errors import InputError

    p = Path(listing)
    if not p.is_file():
        raise InputError("no such batch list", p)
    jobs: list[tuple[Path, Path]] = []
    seen: dict[str, int] = {}
    for i, line in enumerate(p.read_text().splitlines(), 1):
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        src = Path(line) if Path(line).is_absolute() else p.parent / line
        if not src.is_dir():
            raise InputError(f"line {i}: {line!r} is not a folder", p)
        name = src.resolve().name
        seen[name] = seen.get(name, 0) + 1
        jobs.append((src, Path(out) / (name if seen[name] == 1 else f"{name}_{seen[name]}")))
    if not jobs:
        raise InputError("the batch list names no scan folder", p)
    return jobs


# ----------------------------------------------------------------------------- pano4d run

#: What ``pano4d run`` writes into its output folder.
RUN_OUTPUTS: tuple[str, ...] = ("anim.npz", "sequence.p4d", "decoded.npz", "report.html", "viewer.html",
                                "sequence.glb", "sequence.meshopt.glb", "sequence.pc2", "sequence.obj", "sequence.usdc",
                                "run.json")


def _versions() -> dict[str, str]:
    import platform
    from importlib.metadata import PackageNotFoundError, version

    out = {"python": platform.python_version()}
    for p in ("pano4d", "numpy", "scipy", "torch", "trimesh", "potpourri3d", "DracoPy", "dask", "distributed",
              "pygltflib"):
        try:
            out[p] = version(p)
        except PackageNotFoundError:
            out[p] = "absent"
    return out


def _digest_arrays(*arrays: np.ndarray) -> str:
    """Content hash of arrays (shape, dtype and bytes): a stage's input key."""
    import hashlib

    h = hashlib.sha256()
    for a in arrays:
        a = np.ascontiguousarray(a)
        h.update(f"{a.shape}{a.dtype}".encode())
        h.update(a.tobytes())
    return h.hexdigest()[:16]


class _Stages:
    """``DIR/work/stages.json``: the key (inputs + settings) each finished stage was run with,
    so that a rerun skips a stage whose key is unchanged (written atomically)."""

    def __init__(self, path: Path) -> None:
        import json

        self.path = path
        self.keys: dict = {}
        if path.exists():
            try:
                self.keys = json.loads(path.read_text())
            except ValueError:  # a damaged file: run every stage again
                self.keys = {}

    def fresh(self, stage: str, key: str, *outputs: Path) -> bool:
        return self.keys.get(stage, {}).get("key") == key and all(p.exists() for p in outputs)

    def done(self, stage: str, key: str, **info) -> None:
        import json

        from pano4d._atomic import atomic_path

        self.keys[stage] = {"key": key, **info}
        with atomic_path(self.path) as tmp:
            tmp.write_text(json.dumps(self.keys, indent=1))


def load_scans(folder: str | os.PathLike[str], progress: bool = False) -> tuple[SurfaceFiles, list[str]]:
    """The scans of a folder (natural order; ``groundtruth.npz`` and other non-mesh files are
    ignored) as a :class:`~pano4d.surface.SurfaceFiles` (read once now, then again as the
    stages need them: a long take is not held in memory), and their file names. Units are not
    checked per file: :func:`~pano4d.track.track` checks the whole sequence at once."""
    from pano4d.io.mesh import list_mesh_files

    files = list_mesh_files(folder)
    return SurfaceFiles(files).read_all(progress), [p.name for p in files]


def run_sequence(scans: str | os.PathLike[str], out: str | os.PathLike[str], bpvf: float = 1.0,
                 reference: int | None = None, up: str = "z", fps: float = 30.0, client=None,
                 model: str | None = None, device: str = "auto", force: bool = False, seed: int = 0,
                 progress: bool = True, iterations: int | None = None, track_settings=None,
                 color: bool = True, color_bpvf: float = 0.8, texture: TextureSettings | None = None) -> dict:
    """The main job: a folder of uncorrelated scans -> tracked animation, stream, evaluation,
    report, viewer and exports.

    Runs track -> compress (rate control at ``bpvf``) -> decode -> evaluate against the input
    scans (and against ``groundtruth.npz`` when ``pano4d synth`` left one beside them), then
    writes :data:`RUN_OUTPUTS` into ``out``.

    Parameters
    ----------
    scans
        Folder of per-frame meshes (natural sort), metres.
    out
        Output folder; ``out/work`` keeps the per-frame tracking results and the stage keys,
        so an interrupted run resumes and a finished one is not redone.
    bpvf
        Target rate of the stream, bits per vertex per frame.
    reference
        Reference frame (default: low genus, the pose in the middle of the take: :func:`pano4d.track.pick_reference`).
    up
        The scans' up axis.
    fps
        Frame rate of the sequence.
    client
        A ``distributed.Client`` for the per-frame tracking work, or ``None`` (in process).
    model, device
        Descriptor model (default: the shipped one) and ``"auto"`` / ``"cpu"`` / ``"cuda"``.
    force
        Start over (forget ``out/work``).
    seed
        Seed of the codec's training.
    progress
        Progress bars per stage.
    iterations
        Codec training iterations (default: the codec's).
    track_settings
        :class:`~pano4d.track.TrackSettings` (default: the defaults).
    color
        Carry the scans' colour (per-vertex or texture) when every frame has one
        (:mod:`pano4d.track.color`), code it in the stream and measure it; ``False``: grey.
    color_bpvf
        The colour's own rate, bits per vertex per frame (the stream's total is ``bpvf``
        plus about this).
    texture
        Textured input: its colour coded as a texture video on one atlas per segment
        (:class:`TextureSettings`; default the defaults); ``TextureSettings(size=0)``: as
        per-vertex colour (``color_bpvf``) instead.

    Returns
    -------
    The ``run.json`` content (figures, per-frame table, settings, versions, seconds per stage).
    """
    import json
    import shutil
    import time

    from pano4d._atomic import atomic_path
    from pano4d.errors import InputError
    from pano4d.track import TrackSettings
    from pano4d.track.photometric import aligns_colors

    t_all = time.perf_counter()
    texture = TextureSettings() if texture is None else texture if texture.size > 0 else None
    src, out = Path(scans), Path(out)
    if not src.is_dir():
        raise InputError("not a folder of scans", src)
    if out.resolve() == src.resolve():
        raise InputError("--out must differ from the scan folder", out)
    if force and (out / "work").exists():
        shutil.rmtree(out / "work")
    out.mkdir(parents=True, exist_ok=True)
    surfaces, names = load_scans(src, progress)
    if reference is not None and not 0 <= reference < len(surfaces):
        raise InputError(f"--reference {reference} out of range: {len(surfaces)} frames (0..{len(surfaces) - 1})")
    stages = _Stages(out / "work" / "stages.json")
    track_settings = track_settings if track_settings is not None else TrackSettings()
    seconds: dict[str, float] = {}

    t = time.perf_counter()
    segs = _track_stage(surfaces, names, out, reference, up, fps, client, model, device, progress, track_settings)
    seconds["track"] = time.perf_counter() - t
    many = len(segs) > 1

    use_color, color_note = _color_check(surfaces, names) if color else (False, None)
    if use_color and aligns_colors([s.color_kind for s in surfaces], track_settings.photometric):
        t = time.perf_counter()
        segs = _photometric_stage(src, names, segs, out, stages, progress, track_settings)
        seconds["track_color"] = time.perf_counter() - t

    t = time.perf_counter()
    streams, encs, seg_colors = [], [], []
    for k, sg in enumerate(segs):
        tag = f".seg{k}" if many else ""
        a, b = sg.start, sg.stop
        tc = time.perf_counter()
        colors = _color_stage(src, names[a:b], sg.tracked, out, stages, progress, tag) if use_color else None
        if colors is not None:
            seconds["color"] = seconds.get("color", 0.0) + time.perf_counter() - tc
        seg_colors.append(colors)
        st_k, enc_k = _compress_stage(sg.tracked.animation(), out, stages, bpvf, seed, device, progress, iterations,
                                      force, colors, color_bpvf, src, names[a:b], sg.tracked, tag, texture)
        streams.append(st_k)
        encs.append(enc_k)
    stream = _pack_stage(streams, encs, out, fps) if many else streams[0]
    enc = encs[0] if not many else _merged_report(encs, stream, segs)
    seconds["compress"] = time.perf_counter() - t - seconds.get("color", 0.0)

    t = time.perf_counter()
    decs = _decode_stage(stream, out / "sequence.p4d", out / "decoded.npz", fps)
    seconds["decode"] = time.perf_counter() - t

    t = time.perf_counter()
    with_colors = use_color and all(d.colors is not None for d in decs)
    per_frame, figures, scan_colors, color_seconds = _evaluate_stage(src, surfaces, names, segs, decs, stream, bpvf,
                                                                     progress, with_colors)
    if with_colors:
        _color_figures(decs, seg_colors, stream, fps, per_frame, figures)
        seconds["color_evaluate"] = color_seconds
    if color_note:
        figures["color_dropped"] = color_note
    seconds["evaluate"] = time.perf_counter() - t

    tr0 = segs[0].tracked
    info = {"input": str(src), "output": str(out), "figures": figures, "per_frame": per_frame,
            "encode": enc, "settings": {"track": tr0.stats.get("settings", {}), "bpvf": bpvf, "up": up, "fps": fps,
                                        "model": model or "descriptor_pdm", "device": device, "seed": seed,
                                        "scheduler": _scheduler_name(client)},
            "tracking_seconds": tr0.stats.get("seconds", {}) if not many else
            [sg.tracked.stats.get("seconds", {}) for sg in segs],
            "versions": _versions(), "outputs": {}}
    seconds.update(_write_outputs(out, src, names, surfaces, segs, decs, info, up, fps, scan_colors))
    info["outputs"] = {k: str(out / k) for k in _outputs(out, len(segs))}
    seconds["total"] = time.perf_counter() - t_all
    info["seconds"] = seconds
    info["seconds_per_frame"] = {k: v / len(surfaces) for k, v in seconds.items()}
    with atomic_path(out / "run.json") as tmp:
        tmp.write_text(json.dumps(info, indent=1, default=float))
    return info


def _track_stage(surfaces, names, out: Path, reference, up, fps, client, model, device, progress, settings):
    """Track, in segments where one reference cannot serve (per-frame results resume from
    ``out/work/track``), and write ``anim.npz``; returns the
    :class:`~pano4d.track.Segment` list as the file holds it (float32)."""
    from pano4d.match import Matcher
    from pano4d.track import load_segments, save_segments, track_segments

    matcher = Matcher(model, device=device, up=up)
    segs = track_segments(surfaces, matcher, reference=reference, settings=settings, names=names,
                          work=out / "work" / "track", progress=progress, fps=fps, client=client)
    save_segments(out / "anim.npz", segs)
    return load_segments(out / "anim.npz")  # what the file holds (float32), as the codec will read it


def _photometric_stage(src: Path, names, segs, out: Path, stages: _Stages, progress: bool, settings):
    """The tracked points slid along each scan onto the reference's colours
    (:mod:`pano4d.track.photometric`), ``anim.npz`` written again; resumed when the tracking
    and the settings are unchanged (the tracker's own result is kept in
    ``out/work/anim_tracked.npz`` for comparisons)."""
    import json
    import shutil

    from pano4d._atomic import atomic_path
    from pano4d.track import load_segments, save_segments
    from pano4d.track.photometric import refine_segments

    plain, refined = out / "work" / "anim_tracked.npz", out / "work" / "anim_color.npz"
    arrays = [a for sg in segs for a in (sg.tracked.vertices, sg.tracked.frame_face, sg.tracked.frame_bary)]
    key = _digest_arrays(*arrays) + json.dumps(settings.photometric.__dict__, sort_keys=True, default=list)
    if not stages.fresh("track_color", key, plain, refined):
        with atomic_path(plain) as tmp:
            shutil.copyfile(out / "anim.npz", tmp)
        save_segments(refined, refine_segments(segs, [src / x for x in names], settings.photometric, progress))
        stages.done("track_color", key)
    with atomic_path(out / "anim.npz") as tmp:
        shutil.copyfile(refined, tmp)
    return load_segments(out / "anim.npz")


def _locate(segs, n: int) -> tuple[int, int]:
    """Frame ``n`` of the sequence -> (its segment, its index in the segment)."""
    for k, sg in enumerate(segs):
        if sg.start <= n < sg.stop:
            return k, n - sg.start
    raise IndexError(n)


def _outputs(out: Path, n_segments: int) -> list[str]:
    """The run's outputs that exist (several segments: per-segment pc2/obj, no meshopt glb)."""
    if n_segments == 1:
        return list(RUN_OUTPUTS)
    names = [x for x in RUN_OUTPUTS if x not in ("sequence.pc2", "sequence.obj", "sequence.meshopt.glb")]
    names += [f"sequence.seg{k}.{e}" for k in range(n_segments) for e in ("pc2", "obj")]
    return [x for x in names if (out / x).exists()]


def _pack_stage(streams: list[bytes], encs: list[dict], out: Path, fps: float) -> bytes:
    """The segments' streams as one ``sequence.p4d`` (version 4, ``docs/format.md``)."""
    from pano4d._atomic import atomic_path
    from pano4d.codec import pack_segments

    stream = pack_segments(streams, fps)
    path = out / "sequence.p4d"
    if not path.exists() or path.read_bytes() != stream:
        with atomic_path(path) as tmp:
            tmp.write_bytes(stream)
    return stream


def _merged_report(encs: list[dict], stream: bytes, segs) -> dict:
    """One encoder report for several segments: bytes and rate of the whole stream, sections
    summed, each segment's own report under ``segments``."""
    sections: dict[str, int] = {}
    for e in encs:
        for k, v in (e.get("sections") or {}).items():
            sections[k] = sections.get(k, 0) + int(v)
    vf = sum(sg.tracked.n_vertices * sg.tracked.n_frames for sg in segs)
    big = max(range(len(encs)), key=lambda k: segs[k].tracked.n_frames)
    return {**encs[big], "n_bytes": len(stream), "bpvf": 8.0 * len(stream) / vf, "sections": sections,
            "segments": encs}


def _color_check(surfaces, names) -> tuple[bool, str | None]:
    """Whether the run carries colour (every frame has one), and a one-line note when colour
    was dropped (some frames coloured, some not)."""
    kinds = [s.color_kind for s in surfaces]
    if all(k is None for k in kinds):
        return False, None
    grey = [names[n] for n, k in enumerate(kinds) if k is None]
    if grey:
        return False, (f"colour dropped: {len(grey)} of {len(names)} frames have none, or an unusable texture "
                       f"({', '.join(grey[:3])}{', ...' if len(grey) > 3 else ''})")
    return True, None


def _color_stage(src: Path, names, tr, out: Path, stages: _Stages, progress: bool, tag: str = ""):
    """The scans' colour carried by the tracked vertices of one segment
    (``out/work/colors{tag}.npz``, resumed when the tracking is unchanged)."""
    from pano4d._atomic import load_npz, save_npz
    from pano4d.track.color import TrackedColors, transfer_colors

    path = out / "work" / f"colors{tag}.npz"
    key = _digest_arrays(tr.vertices, tr.frame_face, tr.frame_bary, tr.confidence) + ",".join(names)
    if stages.fresh("color" + tag, key, path):
        z = load_npz(path)
        return TrackedColors(z["colors"], z["seen"], str(z["kind"]))
    skip = [n for n, fl in enumerate(tr.stats.get("flags") or []) if "decimated" in fl]
    got = transfer_colors(tr, [src / x for x in names], progress=progress, skip=skip)
    save_npz(path, colors=got.colors, seen=got.seen, kind=np.array(got.kind))
    stages.done("color" + tag, key)
    return got


def _color_figures(decs, colors, stream: bytes, fps: float, per_frame: list[dict], figures: dict) -> None:
    """The sequence's colour figures (from the per-frame ones) into ``figures`` (in place);
    ``decs`` and ``colors`` one per segment."""
    from pano4d.codec import segments_of
    from pano4d.codec.container import read_container

    vf = sum(d.animation.n_vertices * d.animation.n_frames for d in decs)
    n_frames = sum(d.animation.n_frames for d in decs)
    secs = [read_container(sg.data)[1] for sg in segments_of(stream)]
    color_bytes = sum(len(x.get(b"COLR", b"")) + len(x.get(b"TXTR", b"")) for x in secs)
    texture_bytes = sum(len(x.get(b"TXTR", b"")) for x in secs)
    seen = np.concatenate([c.seen.mean(axis=1) for c in colors])
    for n, r in enumerate(per_frame):
        r["color_seen"] = float(seen[n])
    ys = [r["color_y_psnr"] for r in per_frame if "color_y_psnr" in r]
    filled = sum(c.filled_share * c.seen.size for c in colors) / sum(c.seen.size for c in colors)
    figures.update({"color": colors[0].kind, "color_bpvf": 8.0 * color_bytes / vf,
                    "geometry_bpvf": 8.0 * (len(stream) - color_bytes) / vf,
                    "mbit_per_s": 8.0 * len(stream) / (n_frames / fps) / 1e6,
                    "color_mbit_per_s": 8.0 * color_bytes / (n_frames / fps) / 1e6,
                    "color_coded_as": "texture video" if texture_bytes else "per-vertex colour",
                    "color_y_psnr_mean": float(np.mean(ys)), "color_y_psnr_min": float(np.min(ys)),
                    "color_u_psnr_mean": float(np.mean([r["color_u_psnr"] for r in per_frame if "color_u_psnr" in r])),
                    "color_v_psnr_mean": float(np.mean([r["color_v_psnr"] for r in per_frame if "color_v_psnr" in r])),
                    "color_filled_share": float(filled),
                    "worst_color_frame": int(np.argmin([r.get("color_y_psnr", np.inf) for r in per_frame]))})


def _frame_color(src: Path, name: str, dist: dict, dec_v: np.ndarray, faces: np.ndarray, dec_rgb: np.ndarray, n: int,
                 uv: np.ndarray | None = None, atlas: np.ndarray | None = None) -> tuple[dict, np.ndarray | None]:
    """One frame's colour fidelity (the geometry's closest points of the scan's vertices reused
    for per-vertex colour; a textured stream's ``uv`` and decoded ``atlas`` looked up) and the
    scan's per-vertex colour (``uint8``, a texture's preview)."""
    from pano4d.eval.color import color_fidelity
    from pano4d.io.mesh import load_mesh
    from pano4d.ops.color import vertex_colors, yuv_psnr

    scan = load_mesh(src / name, check_units=False)
    if scan.color_kind is None:
        return {}, None
    if atlas is not None:
        q = color_fidelity(dec_v, faces, None, scan, seed=n, uv=uv, texture=atlas)
    elif scan.color_kind == "vertex" and len(scan.colors) == len(dist["scan_used"]):
        got = np.einsum("nk,nkj->nj", dist["closest_bary"], dec_rgb.astype(np.float64)[faces[dist["closest_face"]]])
        q = yuv_psnr(got, scan.colors[dist["scan_used"]])
    else:
        q = color_fidelity(dec_v, faces, dec_rgb, scan, seed=n)
    return ({"color_y_psnr": q["y"], "color_u_psnr": q["u"], "color_v_psnr": q["v"]},
            np.rint(vertex_colors(scan) * 255).astype(np.uint8))


def _compress_stage(anim, out: Path, stages: _Stages, bpvf, seed, device, progress, iterations, force,
                    colors=None, color_bpvf: float = 0.8, src: Path | None = None, names=None, tr=None, tag: str = "",
                    texture: TextureSettings | None = None) -> tuple[bytes, dict]:
    """Encode ``sequence.p4d`` at ``bpvf``, skipped when the tracked animation, the colours and
    the options are unchanged; returns the stream and the encoder's report.

    With ``colors`` (:class:`~pano4d.track.color.TrackedColors`), the geometry is coded first
    and decoded, the scans' colour is sampled again where the *decoded* vertices lie (each
    one's closest point on its scan; the tracked transfer's unseen points stay unseen), and
    that colour is added at ``color_bpvf`` (:func:`~pano4d.codec.add_colors`): a player then
    shows each colour where it puts the vertex. (Coding the tracked colour instead, the
    geometry's coding error moved the colours: 31.7 dB against 37.0 dB on the tracked
    geometry, held-out dance with a geometry far off its budget, ``docs/color.md``.)"""
    import dataclasses
    import json

    from pano4d._atomic import atomic_path
    from pano4d.codec import EncodeOptions, add_colors, decode, encode
    from pano4d.codec.encode import COLOR_ITERATIONS, GEOMETRY_ITERATIONS

    opts = EncodeOptions(bpvf=bpvf, seed=seed, device=device, progress=progress)
    if iterations is not None:
        opts.iterations = iterations
    key = _digest_arrays(anim.faces, anim.vertices, *(() if colors is None else (colors.colors, colors.seen))) + json.dumps(
        {k: v for k, v in vars(opts).items() if k != "progress"}, sort_keys=True, default=str) + (
        "" if colors is None else f"color_bpvf={color_bpvf},at-decoded,fit") + (
        "" if opts.iterations is not None else f",iterations={GEOMETRY_ITERATIONS}/{COLOR_ITERATIONS}") + (
        "" if colors is None or colors.kind != "texture" or texture is None else f",texture={texture}")
    # one segment: the run's stream itself; several: each segment's, packed after (_pack_stage)
    stream_path = out / "sequence.p4d" if not tag else out / "work" / f"sequence{tag}.p4d"
    if not force and stages.fresh("compress" + tag, key, stream_path):
        return stream_path.read_bytes(), stages.keys["compress" + tag]["report"]
    stream, rep = encode(anim, opts)
    if colors is not None:
        from pano4d.track.color import transfer_colors

        t0 = time.perf_counter()
        dec = decode(stream).animation
        skip = [n for n, fl in enumerate(tr.stats.get("flags") or []) if "decimated" in fl]
        if colors.kind == "texture" and texture is not None:
            stream, rep.texture = _texture_stage(stream, dec, tr, colors, src, names, out, tag, skip, texture, progress)
            rep.sections["TXTR"] = rep.texture.n_bytes
        else:
            # the decoded vertices lie off the scan by the geometry's coding error: a wider distance
            # test than the tracked transfer's (which decides what was seen, kept here)
            at = transfer_colors(tr, [src / x for x in names], progress=progress, skip=skip, at=dec.vertices,
                                 seen=colors.seen, max_distance=DECODED_COLOR_DISTANCE_M, fit=True)
            stream, rep.color = add_colors(stream, at.colors, dataclasses.replace(opts, bpvf=color_bpvf))
            rep.color.seconds["resample_at_decoded"] = time.perf_counter() - t0 - rep.color.seconds["total"]
            rep.color.seconds["total"] = time.perf_counter() - t0
            rep.sections["COLR"] = rep.color.n_bytes
        rep.n_bytes, rep.bpvf = len(stream), 8 * len(stream) / (anim.n_vertices * anim.n_frames)
    with atomic_path(stream_path) as tmp:
        tmp.write_bytes(stream)
    enc = dataclasses.asdict(rep)
    stages.done("compress" + tag, key, report=enc)
    return stream, enc


@dataclass(frozen=True)
class TextureSettings:
    """How a textured capture's colour is coded: the reference atlas's side (texels), the
    video's rate (kbit/s at the sequence's frame rate) and encoder (:mod:`pano4d.codec.video`)."""

    size: int = 1024
    kbps: float = 1500.0
    codec: str = "libsvtav1"


def _texture_stage(stream: bytes, dec, tr, colors, src: Path, names, out: Path, tag: str, skip, texture: TextureSettings,
                   progress: bool):
    """The atlas of one segment filled and coded as video (``TXTR``); returns the stream and
    the :class:`~pano4d.codec.texture.TextureReport` (``seconds`` the whole stage's)."""
    from pano4d.codec.texture import add_texture
    from pano4d.io.mesh import load_mesh
    from pano4d.ops.atlas import remap_corners
    from pano4d.track.texture import reference_atlas, transfer_texture

    t0 = time.perf_counter()
    # charts of the tracked reference (the decoded one has the code quantisation's collapsed
    # triangles: 18 % on a 3-bpvf wave, which fragment the charts), per decoded face corner
    uv = remap_corners(reference_atlas(tr.vertices[tr.reference], tr.faces, texture.size), tr.faces, dec.faces)
    store = out / "work" / f"atlas{tag}.npy"
    tex = transfer_texture(dec.vertices, dec.faces, uv, lambda n: load_mesh(src / names[n], check_units=False),
                           dec.n_frames, colors.seen, colors.colors, texture.size, skip=skip, store=store,
                           progress=progress)
    atlases = tex.frames
    stream, rep = add_texture(stream, dec.faces, uv, lambda: iter(atlases), dec.n_frames, texture.size,
                              kbps=texture.kbps, codec=texture.codec)
    store.unlink(missing_ok=True)  # the stream holds it; a rerun rebuilds it
    rep.seconds = time.perf_counter() - t0
    return stream, rep


def _decode_stage(stream: bytes, stream_path: Path, decoded_path: Path, fps: float):
    """Decode the stream as a user would and write ``decoded.npz`` (``faces``, ``vertices``,
    ``fps``, and ``colors (N, V, 3) uint8`` when the stream has colour; several segments: each
    segment's keys prefixed ``s{k}.``, and ``segment_starts``); returns the
    :class:`~pano4d.codec.Decoded` of each segment."""
    from pano4d.codec import decode_segments, save_decoded

    decs = decode_segments(stream, source=str(stream_path))
    save_decoded(decoded_path, decs, fps)
    return decs


#: a decoded vertex takes the scan's colour at its closest scan point within this distance, metres
#: (farther, its colour comes from the neighbouring frames, as for a hole)
DECODED_COLOR_DISTANCE_M = 0.02

#: per-frame visible-failure figures copied from the tracker into ``run.json``
VISIBLE_KEYS: tuple[str, ...] = ("crumpled", "flipped", "scan_farthest_mm", "uncovered_5mm", "uncovered_10mm")


def _evaluate_stage(src: Path, surfaces, names, segs, decs, stream: bytes, bpvf: float, progress: bool,
                    with_colors: bool = False) -> tuple[list[dict], dict, list | None, float]:
    """Per-frame table and sequence figures: the decoded and the tracked frames against the
    input scans (exact distances), the tracker's visible-failure figures, the ground truth
    where ``pano4d synth`` left one; with ``with_colors``, each frame's colour fidelity in the
    same pass (the scan vertices' closest decoded points serve both). ``segs`` and ``decs``:
    one :class:`~pano4d.track.Segment` and one :class:`~pano4d.codec.Decoded` per segment.
    Also returns the scans' per-vertex colours (for the viewer and the report) and the
    seconds the colour took."""
    from pano4d.eval import kg_error, scan_distances

    N = len(surfaces)
    it = range(N)
    if progress:
        from tqdm import tqdm

        it = tqdm(it, desc="evaluating frames", unit="frame")
    dist_dec, dist_trk = [], []
    color_rows: list[dict] = [{} for _ in range(N)]
    scan_colors: list | None = [] if with_colors else None
    color_seconds = 0.0
    # a textured stream's atlas frames, decoded in order, one at a time
    atlases = [iter(d.texture.frames()) if with_colors and d.texture is not None else None for d in decs]
    for n in it:
        k, j = _locate(segs, n)
        dec, tr = decs[k].animation, segs[k].tracked
        d = scan_distances(dec.vertices[j], dec.faces, surfaces[n], keep_closest=with_colors)
        if with_colors:
            tc = time.perf_counter()
            tex = decs[k].texture
            color_rows[n], sc = _frame_color(src, names[n], d, dec.vertices[j], dec.faces, decs[k].colors[j], n,
                                             None if tex is None else tex.uv,
                                             None if atlases[k] is None else next(atlases[k]))
            scan_colors.append(sc)
            color_seconds += time.perf_counter() - tc
        dist_dec.append({x: y for x, y in d.items() if not isinstance(y, np.ndarray)})
        dist_trk.append(scan_distances(tr.vertices[j], tr.faces, surfaces[n]))
        surfaces[n].drop_caches()  # one frame's closest-point index at a time
    gt_err = gt_dec = None
    gt_file = src / "groundtruth.npz"
    if gt_file.exists():
        from pano4d.synth.groundtruth import GroundTruth

        gt = GroundTruth.load(gt_file)
        if len(gt) == N and list(gt.names) == names:
            gt_err = np.empty(N)
            gt_dec = np.empty(N)
            for k, sg in enumerate(segs):
                f, b = gt.scan(sg.reference)
                kept = sg.tracked.scan_vertices()  # the reference's needle edges are collapsed
                f, b = f[kept], b[kept]
                for j in range(sg.tracked.n_frames):
                    truth = gt.points_on(sg.start + j, f, b)
                    gt_err[sg.start + j] = 100.0 * np.linalg.norm(sg.tracked.vertices[j] - truth, axis=1).mean()
                    gt_dec[sg.start + j] = 100.0 * np.linalg.norm(decs[k].animation.vertices[j] - truth, axis=1).mean()

    def per_segment(key: str) -> list:
        got: list = []
        for sg in segs:
            got += sg.tracked.stats.get(key) or [({} if key == "visible" else []) for _ in range(sg.tracked.n_frames)]
        return got

    visible, flags, details = per_segment("visible"), per_segment("flags"), per_segment("flag_details")
    per_frame = []
    for n in range(N):
        k, j = _locate(segs, n)
        tr = segs[k].tracked
        tp = tr.topology[j]
        row = {"frame": n, "name": names[n], "segment": k, "vertices": surfaces[n].n_vertices, "genus": tp.genus,
               "boundaries": tp.boundaries, "components": tp.components,
               "hausdorff_mm": 1000 * dist_dec[n]["hausdorff"], "mean_mm": 1000 * dist_dec[n]["mean"],
               "to_scan_mean_mm": 1000 * dist_dec[n]["to_scan_mean"],
               "from_scan_mean_mm": 1000 * dist_dec[n]["from_scan_mean"],
               "scan_farthest_decoded_mm": 1000 * dist_dec[n]["from_scan_max"],
               "tracked_hausdorff_mm": 1000 * dist_trk[n]["hausdorff"], "tracked_mean_mm": 1000 * dist_trk[n]["mean"],
               "confidence": float(tr.confidence[j].mean()), "outlier_share": float(tr.outlier[j].mean()),
               **{x: float(visible[n][x]) for x in VISIBLE_KEYS if x in visible[n]},
               "flags": list(flags[n]), "flag_details": list(details[n]), **color_rows[n]}
        if gt_err is not None:
            row["gt_error_cm"] = float(gt_err[n])
            row["gt_error_decoded_cm"] = float(gt_dec[n])
        per_frame.append(row)
    worst = int(np.argmax([r["hausdorff_mm"] for r in per_frame]))
    vf = sum(sg.tracked.n_vertices * sg.tracked.n_frames for sg in segs)
    # KG over the whole sequence: each segment's squared errors and spreads summed
    num = sum(float(np.sum((d.animation.vertices.astype(np.float64) - sg.tracked.vertices) ** 2))
              for sg, d in zip(segs, decs, strict=True))
    den = sum(float(np.sum((sg.tracked.vertices - sg.tracked.vertices.mean(0, keepdims=True)) ** 2)) for sg in segs)
    kg = kg_error(segs[0].tracked.vertices, decs[0].animation.vertices) if len(segs) == 1 else (
        100.0 * np.sqrt(num) / max(np.sqrt(den), 1e-30))
    conf = np.concatenate([sg.tracked.confidence.ravel() for sg in segs])
    outl = np.concatenate([sg.tracked.outlier.ravel() for sg in segs])
    ref0 = segs[0].reference
    figures = {"frames": N, "vertices": segs[0].tracked.n_vertices if len(segs) == 1 else int(round(vf / N)),
               "reference": ref0, "reference_name": names[ref0], "bpvf": 8.0 * len(stream) / vf,
               "target_bpvf": bpvf, "stream_bytes": len(stream), "kg": float(kg),
               "segments": len(segs),
               "segment_table": [{"start": sg.start, "stop": sg.stop, "reference": sg.reference,
                                  "reference_name": names[sg.reference], "vertices": sg.tracked.n_vertices,
                                  "why": sg.tracked.stats.get("segment", "first")} for sg in segs],
               "hausdorff_mm_mean": float(np.mean([r["hausdorff_mm"] for r in per_frame])),
               "hausdorff_mm_max": float(np.max([r["hausdorff_mm"] for r in per_frame])),
               "scan_farthest_decoded_mm_max": float(np.max([r["scan_farthest_decoded_mm"] for r in per_frame])),
               "mean_mm": float(np.mean([r["mean_mm"] for r in per_frame])),
               "tracked_mean_mm": float(np.mean([r["tracked_mean_mm"] for r in per_frame])),
               "tracked_hausdorff_mm_mean": float(np.mean([r["tracked_hausdorff_mm"] for r in per_frame])),
               "confidence_mean": float(conf.mean()), "outlier_share": float(outl.mean()),
               "worst_frame": worst, "worst_frame_name": names[worst], "draco11_bpvf_of_scans": _draco_bpvf(surfaces),
               "input_vertices_mean": float(np.mean([s.n_vertices for s in surfaces])),
               "flagged_frames": [n for n in range(N) if flags[n]]}
    if all("crumpled" in r for r in per_frame):
        figures.update({"crumpled_max": max(r["crumpled"] for r in per_frame),
                        "scan_farthest_mm_max": max(r["scan_farthest_mm"] for r in per_frame),
                        "uncovered_5mm_max": max(r["uncovered_5mm"] for r in per_frame),
                        "uncovered_10mm_max": max(r["uncovered_10mm"] for r in per_frame),
                        "worst_visible_frame": worst_visible_frame(per_frame)})
    if gt_err is not None:
        figures["gt_error_cm"] = float(gt_err.mean())
        figures["gt_error_decoded_cm"] = float(gt_dec.mean())
    return per_frame, figures, scan_colors, color_seconds


def worst_visible_frame(per_frame: list[dict]) -> int:
    """The frame a person would look at first: the largest share of crumpled triangles or of
    uncovered scan (beyond 1 cm), whichever is worse, in units of the goals (0.1 % each),
    ties broken by the scan's farthest point."""
    return int(max(range(len(per_frame)),
                   key=lambda n: (max(per_frame[n].get("crumpled", 0.0), per_frame[n].get("uncovered_10mm", 0.0)),
                                  per_frame[n].get("scan_farthest_mm", 0.0))))


def _write_outputs(out: Path, src: Path, names, surfaces, segs, decs, info: dict, up: str, fps: float,
                   scan_colors: list | None = None) -> dict[str, float]:
    """Exports, viewer and report; returns the seconds each took. Several segments: one glb
    (a node per segment, shown in its frames), a pc2 + obj per segment, one USD with
    time-sampled topology; the meshopt glb holds one mesh and is left out."""
    import time

    from pano4d.io.export import save_glb, save_glb_segments, save_meshopt_glb, save_pc2, save_usd
    from pano4d.viz.report import write_report
    from pano4d.viz.viewer import write_viewer

    seconds = {}
    t = time.perf_counter()
    if len(segs) == 1:
        tr, anim, dec_colors = segs[0].tracked, segs[0].tracked.animation(), decs[0].colors
        # the glb's COLOR_0: the decoded colour of the reference frame (glTF animates positions, not colours)
        ref_rgb = None if dec_colors is None else dec_colors[tr.reference]
        save_glb(out / "sequence.glb", anim, base=tr.reference, names=names, up=up, colors=ref_rgb)
        save_meshopt_glb(out / "sequence.meshopt.glb", anim, base=tr.reference, names=names, up=up)  # for the web
        save_pc2(out / "sequence.pc2", anim, mesh_frame=tr.reference, up=up)  # + sequence.obj, the Mesh Cache modifier's mesh
        save_usd(out / "sequence.usdc", anim, up=up)
    else:
        parts = [(sg.start, sg.tracked.animation(), sg.tracked.reference, names[sg.start:sg.stop],
                  None if d.colors is None else d.colors[sg.tracked.reference]) for sg, d in zip(segs, decs, strict=True)]
        save_glb_segments(out / "sequence.glb", parts, up=up)
        for k, sg in enumerate(segs):  # Blender's Mesh Cache holds one mesh: an object per segment
            save_pc2(out / f"sequence.seg{k}.pc2", sg.tracked.animation(), start_frame=float(sg.start),
                     mesh_frame=sg.tracked.reference, up=up)
        save_usd(out / "sequence.usdc", [(sg.start, sg.tracked.animation()) for sg in segs], up=up)
    seconds["export"] = time.perf_counter() - t
    t = time.perf_counter()
    write_viewer(out / "viewer.html", (out / "sequence.p4d").read_bytes(), names=names,
                 # one scan at a time (read from its file, written, dropped): not every frame at once
                 scans=((s.vertices, s.faces, None if scan_colors is None or scan_colors[n] is None
                         or len(scan_colors[n]) != s.n_vertices else scan_colors[n] / 255.0)
                        for n, s in enumerate(surfaces)), up=up, title=f"pano4d: {src.name} (decoded)",
                 reference=segs[0].reference, references=[sg.reference for sg in segs] if len(segs) > 1 else None)
    seconds["viewer"] = time.perf_counter() - t
    t = time.perf_counter()
    write_report(out / "report.html", info, [sg.tracked for sg in segs], [d for d in decs], surfaces, up=up,
                 scan_colors=scan_colors)
    seconds["report"] = time.perf_counter() - t
    return seconds


def _scheduler_name(client) -> str:
    if client is None:
        return "serial"
    try:
        return str(client.scheduler.address)
    except AttributeError:
        return "dask"


def _draco_bpvf(surfaces) -> float:
    """Bits per vertex per frame of Draco (11-bit positions, level 10) on the input scans,
    each scan alone: what a studio stores today."""
    import DracoPy

    total = sum(len(DracoPy.encode(s.vertices, s.faces, quantization_bits=11, compression_level=10)) for s in surfaces)
    return 8.0 * total / sum(s.n_vertices for s in surfaces)
