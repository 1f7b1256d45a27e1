"""``report.html``: one self-contained page (images inline as PNG data URIs) that shows how good
a ``pano4d run`` result is, for a person rather than a parser (``run.json`` has the numbers)."""

from __future__ import annotations

import base64
import html
import io
import json
import os
from pathlib import Path

import numpy as np

from pano4d._atomic import atomic_path
from pano4d.viz.render import image_grid, render_mesh
from pano4d.viz.track import track_strip


def _uri(png: bytes) -> str:
    return "data:image/png;base64," + base64.b64encode(png).decode("ascii")


def _fig_png(fig) -> bytes:
    import matplotlib.pyplot as plt

    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110, bbox_inches="tight")
    plt.close(fig)
    return buf.getvalue()


def _pil_png(im) -> bytes:
    buf = io.BytesIO()
    im.save(buf, format="PNG", optimize=True)
    return buf.getvalue()


def _flag_section(flagged: list[dict]) -> str:
    """The frames whose content does not belong or whose mesh has defects
    (:mod:`pano4d.track.checks`), one line each."""
    if not flagged:
        return ""
    items = "".join(f"<li>frame {r['frame']} ({html.escape(r['name'])}): "
                    + "; ".join(html.escape(d) for d in (r.get("flag_details") or r["flags"])) + "</li>" for r in flagged)
    return (f"<h2>Flagged frames</h2><p>{len(flagged)} frame(s) read fine but hold something the sequence does not: "
            f"they are tracked, and listed here so nothing is silently wrong.</p><ul>{items}</ul>")


def error_plot(per_frame: list[dict]) -> bytes:
    """Per-frame distances of the decoded and tracked frames to the input scans (mm), and the
    ground-truth correspondence error (cm) where there is one. PNG bytes."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    n = np.arange(len(per_frame))
    fig, ax = plt.subplots(figsize=(8, 3.2))
    lo = 1e-3  # log axis: the reference frame's tracked distance is 0
    ax.plot(n, [max(r["hausdorff_mm"], lo) for r in per_frame], "-o", ms=3, color="#c0392b",
            label="decoded: Hausdorff to scan")
    ax.plot(n, [max(r["mean_mm"], lo) for r in per_frame], "-o", ms=3, color="#2471a3",
            label="decoded: mean distance to scan")
    ax.plot(n, [max(r["tracked_mean_mm"], lo) for r in per_frame], "--", color="#7fb3d5",
            label="tracked: mean distance")
    ax.set_xlabel("frame")
    ax.set_ylabel("mm")
    ax.set_yscale("log")
    ax.grid(alpha=0.3, which="both")
    lines, labels = ax.get_legend_handles_labels()
    if "gt_error_cm" in per_frame[0]:
        ax2 = ax.twinx()
        ax2.plot(n, [r["gt_error_cm"] for r in per_frame], ":", color="#27ae60", label="tracked: error vs ground truth")
        ax2.set_ylabel("cm (ground truth)")
        ax2.set_ylim(bottom=0)
        l2, b2 = ax2.get_legend_handles_labels()
        lines, labels = lines + l2, labels + b2
    ax.legend(lines, labels, fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.2), ncol=4, frameon=False)
    ax.set_title("distance to the input scans per frame")
    return _fig_png(fig)


def confidence_plot(per_frame: list[dict]) -> bytes:
    """Tracking confidence, outlier share and genus of each input frame. PNG bytes."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    n = np.arange(len(per_frame))
    fig, ax = plt.subplots(figsize=(8, 2.8))
    ax.plot(n, [r["confidence"] for r in per_frame], "-", color="#2471a3", label="mean confidence")
    ax.plot(n, [r["outlier_share"] for r in per_frame], "-", color="#c0392b", label="outlier share")
    ax.set_ylim(0, 1.02)
    ax.set_xlabel("frame")
    ax.grid(alpha=0.3)
    ax2 = ax.twinx()
    ax2.step(n, [r["genus"] for r in per_frame], where="mid", color="#7d3c98", alpha=0.6, label="genus of the scan")
    ax2.set_ylabel("genus")
    ax2.set_ylim(bottom=0)
    l1, b1 = ax.get_legend_handles_labels()
    l2, b2 = ax2.get_legend_handles_labels()
    ax.legend(l1 + l2, b1 + b2, fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.22), ncol=3, frameon=False)
    ax.set_title("tracking confidence and input topology")
    return _fig_png(fig)


def visible_plot(per_frame: list[dict]) -> bytes:
    """What a person sees per frame: crumpled triangles and uncovered scan (% , left) and the
    scan's farthest point from the tracked surface (mm, right), with the goals dashed. PNG bytes."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    n = np.arange(len(per_frame))
    fig, ax = plt.subplots(figsize=(8, 3.0))
    ax.plot(n, [100 * r["crumpled"] for r in per_frame], "-o", ms=3, color="#c0392b", label="crumpled triangles")
    ax.plot(n, [100 * r["uncovered_5mm"] for r in per_frame], "-", color="#e67e22", label="scan > 5 mm from tracked")
    ax.plot(n, [100 * r["uncovered_10mm"] for r in per_frame], "--", color="#e67e22", label="scan > 1 cm from tracked")
    ax.axhline(0.1, color="#c0392b", lw=0.8, ls=":")
    ax.set_xlabel("frame")
    ax.set_ylabel("% (goal 0.1)")
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax2 = ax.twinx()
    ax2.plot(n, [r["scan_farthest_mm"] for r in per_frame], "-", color="#2471a3", label="scan's farthest point")
    ax2.axhline(10.0, color="#2471a3", lw=0.8, ls=":")
    ax2.set_ylabel("mm (goal 10)")
    ax2.set_ylim(bottom=0)
    l1, b1 = ax.get_legend_handles_labels()
    l2, b2 = ax2.get_legend_handles_labels()
    ax.legend(l1 + l2, b1 + b2, fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.22), ncol=4, frameon=False)
    ax.set_title("visible failures of the tracked mesh per frame")
    return _fig_png(fig)


def rate_plot(encode: dict, bpvf: float, draco_bpvf: float) -> bytes:
    """The stream's bytes by section and its rate beside Draco's on the input scans. PNG bytes."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    sec = encode.get("sections", {})
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(8, 2.6), gridspec_kw={"width_ratios": [3, 2]})
    keys = list(sec)
    a1.barh(keys, [sec[k] / 1024 for k in keys], color="#5dade2")
    a1.set_xlabel("KiB")
    a1.set_title("stream by section")
    a2.bar(["pano4d", "Draco 11-bit\n(input scans)"], [bpvf, draco_bpvf], color=["#2471a3", "#aab7b8"])
    a2.set_ylabel("bits / vertex / frame")
    for i, v in enumerate((bpvf, draco_bpvf)):
        a2.text(i, v, f"{v:.2f}", ha="center", va="bottom", fontsize=8)
    a2.set_title("rate")
    fig.tight_layout()
    return _fig_png(fig)


def worst_frame_image(scan, decoded: np.ndarray, faces: np.ndarray, up: str = "z", size: int = 240):
    """The worst frame, front and side: the input scan coloured by its distance to the decoded
    frame (where the Hausdorff distance usually comes from: scan parts the tracked mesh does
    not reach), the decoded frame, and the decoded frame coloured by its distance to the scan;
    0 to 5 mm, blue to red. A ``PIL.Image``."""
    import matplotlib

    from pano4d.ops.closest import ClosestPoint
    from pano4d.surface import Surface

    s = scan if isinstance(scan, Surface) else Surface(scan[0], scan[1], validate=False)
    d_dec = s.closest.query(np.asarray(decoded, np.float64))[3]
    d_scan = ClosestPoint(decoded, faces).query(s.vertices)[3]
    cmap = matplotlib.colormaps["turbo"]
    col_dec = cmap(np.clip(d_dec / 0.005, 0, 1))[:, :3]
    col_scan = cmap(np.clip(d_scan / 0.005, 0, 1))[:, :3]
    allv = np.concatenate([s.vertices, decoded])
    bounds = (allv.min(0), allv.max(0))
    h = int(size * 1.4)
    ims, labs = [], []
    for az, side in ((0.0, "front"), (90.0, "side")):
        ims.append(render_mesh(s.vertices, s.faces, size, h, azimuth_deg=az, up=up, bounds=bounds, colors=col_scan))
        labs.append(f"input scan: distance to decoded ({side})")
        ims.append(render_mesh(decoded, faces, size, h, azimuth_deg=az, up=up, bounds=bounds))
        labs.append(f"decoded ({side})")
        ims.append(render_mesh(decoded, faces, size, h, azimuth_deg=az, up=up, bounds=bounds, colors=col_dec))
        labs.append(f"decoded: distance to scan ({side})")
    return image_grid(ims, labs, columns=3, title="colour: distance 0 (blue) to 5 mm (red) and beyond")


def color_plot(per_frame: list[dict]) -> bytes:
    """Per-frame colour fidelity: Y, U and V PSNR (dB) of the decoded colour against the scan's own. PNG bytes."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8, 2.6))
    n = [r["frame"] for r in per_frame]
    for key, lab, col in (("color_y_psnr", "Y", "#222222"), ("color_u_psnr", "U (Cb)", "#2471a3"),
                          ("color_v_psnr", "V (Cr)", "#c0392b")):
        ax.plot(n, [r.get(key, np.nan) for r in per_frame], "-o", ms=3, color=col, label=lab)
    ax.set_xlabel("frame")
    ax.set_ylabel("PSNR, dB")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="lower right")
    fig.tight_layout()
    return _fig_png(fig)


def color_frame_image(scan_v: np.ndarray, scan_f: np.ndarray, scan_rgb: np.ndarray, decoded: np.ndarray,
                      faces: np.ndarray, decoded_rgb: np.ndarray, up: str = "z", size: int = 240):
    """One frame's colour, front and back: the input scan in its own colours beside the decoded
    frame in its decoded colours. A ``PIL.Image``."""
    allv = np.concatenate([scan_v, decoded])
    bounds = (allv.min(0), allv.max(0))
    h = int(size * 1.4)
    ims, labs = [], []
    for az, side in ((0.0, "front"), (180.0, "back")):
        ims.append(render_mesh(scan_v, scan_f, size, h, azimuth_deg=az, up=up, bounds=bounds, colors=scan_rgb))
        labs.append(f"input scan ({side})")
        ims.append(render_mesh(decoded, faces, size, h, azimuth_deg=az, up=up, bounds=bounds, colors=decoded_rgb))
        labs.append(f"decoded ({side})")
    return image_grid(ims, labs, columns=4, title="colour: the scan's own and the decoded stream's")


def _color_section(info: dict, frame, scans, scan_colors, up: str) -> str:
    f, pf = info["figures"], info["per_frame"]
    if "color_y_psnr_mean" not in f:
        note = f.get("color_dropped")
        return f"<h2>Colour</h2><p>{html.escape(note)}</p>" if note else ""
    w = f["worst_color_frame"]
    img = ""
    dv, dfaces, dcol = frame(w)
    if dcol is not None and scan_colors is not None and scan_colors[w] is not None:
        scan = scans[w]
        sv, sf = (scan.vertices, scan.faces) if hasattr(scan, "vertices") else scan
        if len(scan_colors[w]) == len(sv):
            im = color_frame_image(sv, sf, np.asarray(scan_colors[w]) / 255.0, dv, dfaces, dcol, up=up)
            img = f'<img alt="worst colour frame" src="{_uri(_pil_png(im))}">'
    rows = [("colour of the input", "per-vertex colour" if f["color"] == "vertex" else "texture (per frame atlas)"),
            ("Y-PSNR (BT.709, 8-bit)", f"{f['color_y_psnr_mean']:.2f} dB mean, {f['color_y_psnr_min']:.2f} dB worst "
                                        f"(frame {w}, {pf[w]['name']})"),
            ("U / V PSNR", f"{f['color_u_psnr_mean']:.2f} / {f['color_v_psnr_mean']:.2f} dB mean"),
            ("bits", f"geometry {f['geometry_bpvf']:.3f} + colour {f['color_bpvf']:.3f} = {f['bpvf']:.3f} bpvf; "
                     f"{f['mbit_per_s']:.3f} Mbit/s"),
            ("colour coded as", _coded_as(f, info)),
            ("colour filled from neighbouring frames", f"{100 * f['color_filled_share']:.2f} % of vertex-frames "
                                                        "(holes, merged regions, low confidence)")]
    measured = ("at every scan vertex" if f["color"] == "vertex"
                else "at 100,000 points sampled over each scan, with their texture colour")
    return f"""<h2>Colour</h2>{_table(rows)}
<img alt="colour PSNR per frame" src="{_uri(color_plot(pf))}">
<p class="note">The decoded colour at each scan point's closest point on the decoded surface against the scan's
own colour there ({measured}), as BT.709 Y'CbCr on the 8-bit scale.</p>
<h3>Worst colour frame: {w} ({html.escape(pf[w]['name'])})</h3>{img}"""


def _coded_as(f: dict, info: dict) -> str:
    """How the stream codes the colour (texture video: codec, kbit/s, the UV layout's bytes)."""
    t = (info.get("encode") or {}).get("texture")
    if not t:
        return f.get("color_coded_as", "per-vertex colour")
    v = t["video"]
    return (f"texture video: one atlas on the reference re-filled every frame, {v['codec']} at {v['kbps']:.0f} kbit/s "
            f"(CRF {v['quality']}), UV layout {t['uv_bytes'] / 1024:.0f} KiB")


def _segment_section(f: dict) -> str:
    """The segments (several references) and why each was split off."""
    table = f.get("segment_table") or []
    if len(table) <= 1:
        return ""
    rows = []
    for k, r in enumerate(table):
        why = r.get("why", "first")
        why = ("the first reference" if why == "first" else
               f"frames {why['run'][0]}-{why['run'][1] - 1} not covered by the previous reference "
               f"({why['failing_before']} failing frames there, {why['failing_after']} with this one)")
        rows.append((f"segment {k}: frames {r['start']}-{r['stop'] - 1}",
                     f"reference {r['reference']} ({r['reference_name']}), {r['vertices']} vertices; {why}"))
    return (f"<h2>Segments</h2><p>{len(table)} segments: where one reference could not cover the frames (a part it "
            "lacks), the sequence was split, each segment tracked from its own reference and coded with its own "
            "mesh (docs/track.md).</p>" + _table(rows))


def _table(rows: list[tuple[str, str]]) -> str:
    return "<table>" + "".join(f"<tr><th>{html.escape(k)}</th><td>{html.escape(v)}</td></tr>" for k, v in rows) + "</table>"


STYLE = """body{font:14px/1.45 system-ui,sans-serif;max-width:980px;margin:24px auto;padding:0 16px;color:#222}
h1{font-size:22px} h2{font-size:17px;margin-top:28px;border-bottom:1px solid #ddd}
table{border-collapse:collapse;margin:8px 0} th,td{padding:3px 10px;border-bottom:1px solid #eee;text-align:left}
th{font-weight:600;color:#444} td.n{text-align:right;font-variant-numeric:tabular-nums}
img{max-width:100%;border:1px solid #eee} .note{color:#666;font-size:12px} pre{background:#f6f6f6;padding:8px;overflow:auto;font-size:11px}"""


def write_report(path: str | os.PathLike[str], info: dict, tracked, decoded, scans, up: str = "z",
                 scan_colors: list | None = None) -> Path:
    """Write ``report.html`` for one run.

    Parameters
    ----------
    path
        The page.
    info
        The run's figures (what :func:`pano4d.pipeline.run_sequence` puts in ``run.json``:
        ``figures``, ``per_frame``, ``encode``, ``settings``, ``versions``).
    tracked
        One :class:`~pano4d.track.Tracked` per segment (frames in order; one for a sequence
        without segments), ``(N_k, V_k, 3)`` each.
    decoded
        One :class:`~pano4d.codec.Decoded` per segment: the stream's animation (and colour,
        sRGB in [0, 1], for the colour section).
    scans
        ``N`` input scans (:class:`~pano4d.surface.Surface` or ``(V_n, 3), (F_n, 3)``).
    up
        ``"z"`` or ``"y"``.
    scan_colors
        ``N`` per-vertex colours of the input scans (``uint8 (V_n, 3)`` or ``None``).
    """
    from pano4d.viz.track import reference_texture

    f = info["figures"]
    pf = info["per_frame"]
    names = [r["name"] for r in pf]
    starts = np.cumsum([0] + [t.n_frames for t in tracked])

    def where(n: int) -> tuple[int, int]:
        k = int(np.searchsorted(starts, n, side="right") - 1)
        return k, n - int(starts[k])

    def dec_frame(n: int):
        k, j = where(n)
        d = decoded[k]
        return d.animation.vertices[j], d.animation.faces, None if d.colors is None else d.colors[j]

    strips = []
    for k, t in enumerate(tracked):
        title = ("tracked frames: a fixed texture on the reference, carried by the correspondences" if len(tracked) == 1
                 else f"segment {k} (frames {starts[k]}-{starts[k + 1] - 1}, reference {starts[k] + t.reference}): "
                      "a fixed texture on its reference")
        strips.append(track_strip(t.vertices, t.faces, reference_texture(t.vertices[t.reference]), up=up,
                                  labels=names[starts[k]:starts[k + 1]], title=title))
    strip_html = "".join(f'<img alt="tracked strip" src="{_uri(_pil_png(im))}">' for im in strips)
    w = f["worst_frame"]
    wv_, wf_, _ = dec_frame(w)
    worst = worst_frame_image(scans[w], wv_, wf_, up=up)
    rows = [("input", f"{info['input']}: {f['frames']} scans, {f['input_vertices_mean']:.0f} vertices on average"),
            ("reference frame", f"{f['reference']} ({f['reference_name']}), {f['vertices']} vertices"),
            ("stream", f"{f['stream_bytes'] / 1024:.1f} KiB, {f['bpvf']:.3f} bpvf (target {f['target_bpvf']:g})"),
            ("Draco 11-bit of the input scans", f"{f['draco11_bpvf_of_scans']:.2f} bpvf "
                                                 f"({f['draco11_bpvf_of_scans'] / max(f['bpvf'], 1e-9):.1f}x the stream)"),
            ("decoded vs input scans: mean distance", f"{f['mean_mm']:.3f} mm (both directions, vertices to surface)"),
            ("decoded vs input scans: Hausdorff", f"{f['hausdorff_mm_mean']:.2f} mm per frame on average, "
                                                   f"{f['hausdorff_mm_max']:.2f} mm worst (frame {w}, {f['worst_frame_name']})"),
            ("tracked vs input scans: mean distance", f"{f['tracked_mean_mm']:.3f} mm"),
            ("KG error of the stream", f"{f['kg']:.3f} % against the tracked animation"),
            ("tracking confidence", f"{f['confidence_mean']:.3f} mean; outliers {100 * f['outlier_share']:.2f} %")]
    if "crumpled_max" in f:
        rows.append(("visible failures (worst frame)", f"{100 * f['crumpled_max']:.2f} % crumpled, "
                                                        f"{100 * f['uncovered_5mm_max']:.2f} % of the scan beyond 5 mm, "
                                                        f"farthest {f['scan_farthest_mm_max']:.1f} mm"))
    if "gt_error_cm" in f:
        rows.append(("correspondence error vs ground truth", f"{f['gt_error_cm']:.3f} cm tracked, "
                                                             f"{f['gt_error_decoded_cm']:.3f} cm decoded"))
    flagged = [r for r in pf if r.get("flags")]
    rows.append(("flagged frames", ", ".join(f"{r['frame']} ({', '.join(r['flags'])})" for r in flagged)
                 if flagged else "none"))
    if "seconds" in info:
        rows.append(("time", f"{info['seconds']['total']:.1f} s"))
    cols = ["frame", "name"] + (["segment"] if f.get("segments", 1) > 1 else []) + ["vertices", "genus", "boundaries", "components", "hausdorff_mm", "mean_mm", "confidence",
            "outlier_share"] + [k for k in ("crumpled", "uncovered_5mm", "scan_farthest_mm") if k in pf[0]] + (
            ["gt_error_cm"] if "gt_error_cm" in pf[0] else []) + (
            ["color_y_psnr", "color_seen"] if "color_y_psnr" in pf[0] else []) + ["flags"]

    def cell(v) -> str:
        if isinstance(v, list):
            return html.escape(", ".join(str(x) for x in v))
        return f"{v:.3f}" if isinstance(v, float) else html.escape(str(v))

    visible = ""
    if "crumpled" in pf[0]:
        from pano4d.viz.failures import failure_views

        wv = f.get("worst_visible_frame", 0)
        scan = scans[wv]
        sv, sf = (scan.vertices, scan.faces) if hasattr(scan, "vertices") else scan
        k, j = where(wv)
        t = tracked[k]
        views = failure_views(t.vertices[j], t.faces, t.vertices[t.reference], sv, sf, up=up, label=f"frame {wv}")
        r = pf[wv]
        visible = f"""<h2>Visible failures</h2>
<img alt="visible failures per frame" src="{_uri(visible_plot(pf))}">
<p>Worst frame for a viewer: {wv} ({html.escape(r['name'])}): {100 * r['crumpled']:.2f} % of the tracked triangles
crumpled, {100 * r['uncovered_5mm']:.2f} % of the scan farther than 5 mm from the tracked surface
({100 * r['uncovered_10mm']:.2f} % farther than 1 cm), the scan's farthest point {r['scan_farthest_mm']:.1f} mm away.</p>
<img alt="worst frame: tracked mesh beside its scan" src="{_uri(_pil_png(views))}">
<p class="note">Left of each pair, the tracked mesh with its crumpled triangles in red (area outside 1/3 to 3 times the
reference's, or folded over); right, the input scan coloured by each vertex's exact distance to the tracked surface
(grey 0, orange 1 cm, red 2 cm and beyond): a red part is one the tracked mesh does not cover.</p>"""
    frame_table = ("<table><tr>" + "".join(f"<th>{c}</th>" for c in cols) + "</tr>"
                   + "".join("<tr>" + "".join(f'<td class="n">{cell(r.get(c, []))}</td>' for c in cols) + "</tr>" for r in pf)
                   + "</table>")
    settings = json.dumps({"settings": info.get("settings"), "encode": info.get("encode"),
                           "versions": info.get("versions")}, indent=1, default=str)
    body = f"""<h1>pano4d run: {html.escape(Path(info['input']).name)}</h1>
<p class="note">Everything on this page is measured against the input scans the run was given (and against the
synthetic ground truth where the scan folder holds one). Open <a href="viewer.html">viewer.html</a> to play the
decoded animation.</p>
<h2>Figures</h2>{_table(rows)}
<h2>Distance to the input scans</h2>
<img alt="per-frame error" src="{_uri(error_plot(pf))}">
<p class="note">Hausdorff: the largest distance between the decoded frame and the scan of that frame, both ways
(vertices to surface). Mean: the average of the two directions' mean distances.</p>
{visible}
{_segment_section(f)}
{_color_section(info, dec_frame, scans, scan_colors, up)}
{_flag_section(flagged)}
<h2>Tracking confidence</h2>
<img alt="confidence" src="{_uri(confidence_plot(pf))}">
<h2>Rate</h2>
<img alt="rate" src="{_uri(rate_plot(info.get('encode', {}), f['bpvf'], f['draco11_bpvf_of_scans']))}">
<h2>Tracked frames</h2>
{strip_html}
<p class="note">A texture fixed on the reference frame: where it slides or tears across frames, the
correspondence is wrong there.</p>
<h2>Worst frame: {w} ({html.escape(f['worst_frame_name'])})</h2>
<img alt="worst frame" src="{_uri(_pil_png(worst))}">
<h2>Per frame</h2><details><summary>{len(pf)} frames</summary>{frame_table}</details>
<h2>Settings and versions</h2><details><summary>run settings</summary><pre>{html.escape(settings)}</pre></details>
"""
    page = (f'<!doctype html><html lang="en"><head><meta charset="utf-8"><title>pano4d report</title>'
            f"<style>{STYLE}</style></head><body>{body}</body></html>")
    with atomic_path(path) as tmp:
        Path(tmp).write_text(page, encoding="utf-8")
    return Path(path)
