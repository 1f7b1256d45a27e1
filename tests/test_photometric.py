"""Colour-guided refinement of tracked points (pano4d.track.photometric), on small spheres
whose colour is fixed to the surface, and its shape-guided twin on a lobed sphere."""

from dataclasses import replace

import numpy as np
import pytest
import trimesh

from pano4d.eval.visible import crumpling
from pano4d.io.mesh import Mesh
from pano4d.ops.closest import ClosestPoint
from pano4d.track import PhotometricSettings, Tracked, refine_with_colors
from pano4d.track.photometric import (
    local_linear_weights,
    shape_signal,
    smoothed_colors,
    temporal_kernel,
    vertex_gradients,
)
from pano4d.track.settings import shape_settings


def _albedo(p: np.ndarray) -> np.ndarray:
    """Soft 3 cm checks and a 5 cm stripe in three channels, fixed to the body (metres)."""
    q = np.sin(np.pi * p / 0.03).prod(1)
    chk = 0.5 + 0.5 * np.tanh(q / 0.3)
    stripe = 0.5 + 0.5 * np.sin(2 * np.pi * p[:, 2] / 0.05)
    return np.stack([0.2 + 0.6 * chk, 0.3 + 0.4 * stripe, 0.5 + 0.3 * chk * stripe], 1).astype(np.float32)


def _rot(deg: float) -> np.ndarray:
    a = np.radians(deg)
    return np.array([[np.cos(a), -np.sin(a), 0.0], [np.sin(a), np.cos(a), 0.0], [0.0, 0.0, 1.0]])


def _case(turns_deg=(0.0, 1.0, 2.0, 3.0), colors=_albedo, reference=0):
    """A sphere (r = 0.1 m) turning about z by ``turns_deg`` (frame ``reference`` the
    reference, turned by 0), each frame another tessellation with its colours turned with it,
    tracked as if it had not turned (the tracker's drift along the surface: 5.2 mm at the
    equator at 3 degrees)."""
    ref = trimesh.creation.icosphere(4, radius=0.1)
    rv, rf = np.asarray(ref.vertices), np.asarray(ref.faces)
    meshes, truth, faces, barys = [], [], [], []
    for n, turn in enumerate(turns_deg):
        if n == reference:
            fv, ff = rv, rf
        else:
            tilt = trimesh.transformations.rotation_matrix(0.3 * n, [1, 0, 0])[:3, :3]
            fv = np.asarray(ref.vertices) @ tilt.T  # another triangulation of the same sphere
            fv = fv / np.linalg.norm(fv, axis=1, keepdims=True) * 0.1
            ff = rf
        R = _rot(turn)
        meshes.append(Mesh(fv, ff, f"frame_{n}", colors=colors(fv @ R)))  # the material at R^T x is now at x
        truth.append(rv @ R.T)  # where each reference point truly is
        f, b, _, _ = ClosestPoint(fv, ff).query(rv)
        faces.append(f)
        barys.append(b)
    n, v = len(turns_deg), len(rv)
    tr = Tracked(faces=rf, vertices=np.repeat(rv[None], n, 0).astype(np.float32), reference=reference,
                 frame_face=np.stack(faces), frame_bary=np.stack(barys).astype(np.float32),
                 confidence=np.ones((n, v), np.float32), outlier=np.zeros((n, v), bool),
                 frames=[m.name for m in meshes])
    return tr, meshes, np.stack(truth)


def test_gradient_of_a_linear_field_is_exact():
    m = trimesh.creation.icosphere(3, radius=0.1)
    v, f = np.asarray(m.vertices), np.asarray(m.faces)
    g = vertex_gradients(v, f, v[:, :1] * 2.0)  # 2 x: gradient (2, 0, 0) minus its normal part
    n = v / np.linalg.norm(v, axis=1, keepdims=True)
    want = np.array([2.0, 0, 0]) - 2.0 * n[:, :1] * n
    assert np.abs(g[:, 0] - want).max() < 0.15  # averaged face gradients on a curved mesh
    assert np.abs(np.einsum("vd,vd->v", g[:, 0], n)).max() < 0.1  # tangent


def test_smoothing_keeps_a_constant_and_damps_detail():
    m = trimesh.creation.icosphere(4, radius=0.1)
    v, f = np.asarray(m.vertices), np.asarray(m.faces)
    c = _albedo(v).astype(np.float64)
    sharp, soft = smoothed_colors(v, f, np.c_[c, np.ones(len(v))], [0.0, 0.01])
    assert np.allclose(sharp[:, :3], c)
    assert np.allclose(soft[:, 3], 1.0, atol=1e-6)
    assert soft[:, 0].std() < 0.8 * c[:, 0].std()


def test_a_turned_sphere_is_slid_back_onto_its_colours():
    tr, frames, truth = _case()
    out = refine_with_colors(tr, frames)
    before = np.linalg.norm(tr.vertices - truth, axis=2).mean(1)
    after = np.linalg.norm(out.vertices - truth, axis=2).mean(1)
    assert before[-1] > 3.5e-3
    assert (after[1:] < 0.7 * before[1:]).all(), (before, after)  # the neighbour prior holds some back
    assert after[-1] < 0.6 * before[-1]
    # on the surface, no fold, the reference frame untouched, the figures recorded
    assert np.abs(np.linalg.norm(out.vertices, axis=2) - 0.1).max() < 1e-3
    assert max(crumpling(tr.vertices[0], tr.faces, x).share for x in out.vertices) == 0.0
    np.testing.assert_array_equal(out.vertices[0], tr.vertices[0])
    moved = np.linalg.norm(out.vertices[-1] - tr.vertices[-1], axis=1).mean()
    assert out.stats["photometric"]["mean_mm"][-1] == pytest.approx(1e3 * moved, rel=0.05)
    assert out.stats["visible"][-1]["crumpled"] == 0.0
    # the points it returns are the vertices' own on the frame
    last = frames[-1]
    p = np.einsum("vk,vkd->vd", out.frame_bary[-1], last.vertices[last.faces[out.frame_face[-1]]])
    assert np.linalg.norm(p - out.vertices[-1], axis=1).max() < 1e-3
    # deterministic
    again = refine_with_colors(tr, frames)
    np.testing.assert_array_equal(again.vertices, out.vertices)


def test_no_colour_detail_no_slide_and_flagged_points_follow_their_neighbours():
    tr, frames, _ = _case(colors=lambda p: np.full((len(p), 3), 0.5, np.float32))
    out = refine_with_colors(tr, frames)
    assert np.linalg.norm(out.vertices - tr.vertices, axis=2).max() < 1e-4
    tr, frames, truth = _case()
    low = tr.vertices[0, :, 2] > 0.05  # a cap of points without a colour term (a merged contact)
    tr.confidence[1:, low] = 0.0
    out = refine_with_colors(tr, frames)
    before = np.linalg.norm(tr.vertices[-1] - truth[-1], axis=1)
    after = np.linalg.norm(out.vertices[-1] - truth[-1], axis=1)
    assert after[~low].mean() < 0.6 * before[~low].mean()
    assert after[low].mean() < 0.8 * before[low].mean()  # carried by their neighbours' slide


def test_a_frame_without_colour_is_refused():
    tr, frames, _ = _case((0.0, 1.0))
    grey = Mesh(frames[1].vertices, frames[1].faces, "frame_1")
    with pytest.raises(ValueError, match="frame_1: no colour"):
        refine_with_colors(tr, [frames[0], grey])
    quick = PhotometricSettings(scales_m=(0.004,), iterations=1)
    assert refine_with_colors(tr, frames, quick).n_frames == 2
    np.testing.assert_array_equal(refine_with_colors(tr, frames, skip=[1]).vertices, tr.vertices)


def test_the_temporal_kernel():
    k = temporal_kernel(0.025, 30.0)  # 0.75 frames: out to 2 frames either side
    assert len(k) == 5 and k[2] == 1.0
    np.testing.assert_allclose(k, k[::-1])
    assert k[1] == pytest.approx(np.exp(-0.5 / 0.75**2))
    assert len(temporal_kernel(0.025, 10.0)) == 1  # a quarter of a frame: off
    assert len(temporal_kernel(0.0, 30.0)) == 1
    assert len(temporal_kernel(0.04, 60.0)) == 11  # 2.4 frames: 5 either side


def test_local_linear_weights():
    c = local_linear_weights(np.array([-2.0, -1, 0, 1, 2]), np.array([0.1, 0.5, 1, 0.5, 0.1]))
    np.testing.assert_allclose(c, np.array([0.1, 0.5, 1, 0.5, 0.1]) / 2.2)  # a whole window: the weighted mean
    c = local_linear_weights(np.array([-2.0, -1, 0]), np.array([0.1, 0.5, 1]))  # cut at the end
    assert c.sum() == pytest.approx(1.0)
    assert c @ (3.0 + 2.0 * np.array([-2.0, -1, 0])) == pytest.approx(3.0)  # a line's value, not pulled back
    np.testing.assert_allclose(local_linear_weights(np.array([0.0]), np.array([1.0])), [1.0])


def test_each_frames_correction_is_smoothed_over_its_neighbours_up_to_the_reference():
    turns = (-4.0, -1.0, -0.5, 0.0, 1.5, 2.0, 4.0)  # uneven: a line does not fit the corrections
    tr, frames, _ = _case(turns, reference=3)
    skip = [5]
    off = refine_with_colors(tr, frames, PhotometricSettings(smoothing_s=0.0), skip=skip)
    on = refine_with_colors(tr, frames, PhotometricSettings(smoothing_s=0.04), skip=skip)  # 1.2 frames at 30 fps
    kernel = temporal_kernel(0.04, tr.fps)
    r = len(kernel) // 2
    step = off.vertices.astype(np.float64) - tr.vertices  # each frame's own correction; zero at the reference
    for t in range(len(turns)):
        if t in (3, 5):  # the reference and the skipped frame are left as they are
            np.testing.assert_array_equal(on.vertices[t], tr.vertices[t])
            continue
        side = range(3, 7) if t > 3 else range(0, 4)  # a window ends at the reference
        near = [(k, w) for k, w in zip(range(-r, r + 1), kernel) if t + k in side and t + k not in skip]
        u, w = np.array([k for k, _ in near], float), np.array([w for _, w in near])
        # a line fitted to the corrections by weighted least squares, at the frame itself
        design = np.c_[np.ones_like(u), u] * np.sqrt(w)[:, None]
        rows = np.stack([step[t + k].ravel() for k, _ in near]) * np.sqrt(w)[:, None]
        mean = np.linalg.lstsq(design, rows, rcond=None)[0][0].reshape(-1, 3)
        f = frames[t]
        start = np.einsum("vk,vkd->vd", tr.frame_bary[t], f.vertices[f.faces[tr.frame_face[t]]])
        face, bary, p, _ = ClosestPoint(f.vertices, f.faces).query(start + mean)
        np.testing.assert_allclose(on.vertices[t], tr.vertices[t] + (p - start), atol=1e-6)
        np.testing.assert_array_equal(on.frame_face[t], face)
    assert np.abs(on.vertices - off.vertices).max() > 1e-4  # it did average


def test_which_frames_are_aligned():
    from pano4d.track.photometric import aligns_colors

    on = PhotometricSettings()
    assert aligns_colors(["vertex", "vertex"], on)
    assert not aligns_colors(["vertex", None], on)  # a frame without colour: none is aligned
    assert not aligns_colors(["texture", "texture"], on)  # textures only when asked
    assert aligns_colors(["texture"], PhotometricSettings(textured=True))
    assert not aligns_colors(["vertex"], PhotometricSettings(enabled=False))
    assert not aligns_colors([], on)


def test_the_fold_guard_scales_back_a_correction_that_crumples():
    """A node's correction that folds the triangles around it (5 cm along a flat sheet whose
    nodes are 2 cm apart) is scaled back until no new fold is left, the nodes far from it
    keep theirs, and the crumpling it returns is the final frame's."""
    from pano4d.eval.visible import CrumpleMeter
    from pano4d.track.photometric import _keep_folds_out, correction_basis

    g = np.linspace(0.0, 0.2, 41)
    xx, yy = np.meshgrid(g, g)
    v = np.c_[xx.ravel(), yy.ravel(), np.zeros(xx.size)]
    i = np.arange(40)[:, None] * 41 + np.arange(40)[None, :]
    f = np.concatenate([np.stack([i, i + 1, i + 42], -1).reshape(-1, 3), np.stack([i, i + 42, i + 41], -1).reshape(-1, 3)])
    weights, lap = correction_basis(v, f, 0.02)
    adjacency = lap.copy()
    adjacency.setdiag(0)
    adjacency.eliminate_zeros()
    scan = trimesh.Trimesh(v, f, process=False).subdivide()  # the same sheet, another tessellation
    cp = ClosestPoint(np.asarray(scan.vertices), np.asarray(scan.faces))
    start = cp.query(v)[2]
    centre = int(np.argmin(np.linalg.norm(v - [0.05, 0.05, 0.0], axis=1)))
    nodes = np.zeros((weights.shape[1], 3))
    hit = int(weights[centre].indices[np.argmax(weights[centre].data)])  # the node the centre follows most
    nodes[hit] = [0.05, 0.0, 0.0]
    # nodes all of whose vertices are over 10 cm from the fold: a gentle slide there
    dist = np.linalg.norm(v - v[centre], axis=1)
    reach = np.full(weights.shape[1], np.inf)
    np.minimum.at(reach, weights.tocoo().col, dist[weights.tocoo().row])
    far = np.flatnonzero(reach > 0.10)
    assert len(far) > 20
    nodes[far] = [0.0, 0.002, 0.0]
    x = cp.query(start + weights @ nodes)[2]
    meter = CrumpleMeter(v, f)
    assert meter(x).share > 0.002  # the correction as asked folds the sheet
    face, bary, corr, kept, back, last = _keep_folds_out(meter, weights, adjacency, cp, v.copy(), start, None, None,
                                                         x - start, nodes)
    assert np.linalg.norm(kept[hit]) < 0.5 * 0.05 and 0.0 < back < 1.0 - len(far) / weights.shape[1]
    np.testing.assert_allclose(kept[far], nodes[far])
    final = meter(v + corr)
    assert final.share == 0.0  # no new fold left within its passes ...
    assert last is not None  # ... so what it measured last is the frame it returns
    np.testing.assert_array_equal(last.crumpled, final.crumpled)
    np.testing.assert_allclose(last.area_ratio, final.area_ratio)


def test_the_shape_signal_is_the_mean_curvature_whatever_the_winding():
    m = trimesh.creation.icosphere(4, radius=0.1)
    v, f = np.asarray(m.vertices), np.asarray(m.faces)
    h = shape_signal(v, f)
    assert h.shape == (len(v), 1)
    want = 0.5 + 0.5 * np.tanh(10.0 / 20.0)  # H = 1 / r
    assert np.abs(h - want).max() < 0.01
    np.testing.assert_allclose(shape_signal(v, f[:, ::-1]), h, atol=1e-9)  # wound inwards
    R = trimesh.transformations.rotation_matrix(0.7, [1, 2, 3])[:3, :3]
    np.testing.assert_allclose(shape_signal(v @ R.T + 0.3, f), h, atol=1e-6)


def _lobed(directions: np.ndarray) -> np.ndarray:
    """Points of a sphere (r = 0.1 m) with three lobes around its equator, at unit ``directions``
    of its own material frame."""
    phi = np.arctan2(directions[:, 1], directions[:, 0])
    r = 0.1 * (1.0 + 0.15 * np.cos(3 * phi) * (1.0 - directions[:, 2] ** 2))
    return directions * r[:, None]


def test_a_turned_grey_shape_is_slid_back_onto_its_curvature():
    ico = trimesh.creation.icosphere(4, radius=1.0)
    d0, rf = np.asarray(ico.vertices), np.asarray(ico.faces)
    rv = _lobed(d0)
    meshes, truth, faces, barys = [], [], [], []
    turns = (0.0, 2.0, 4.0, 6.0)
    for n, turn in enumerate(turns):
        R = _rot(turn)
        tilt = trimesh.transformations.rotation_matrix(0.3 * n, [1, 0, 0])[:3, :3]
        d = d0 @ tilt.T if n else d0  # another triangulation of the same shape
        fv = _lobed(d @ R) @ R.T if n else rv  # the material at R^T x is now at x
        meshes.append(Mesh(fv, rf, f"frame_{n}"))  # grey
        truth.append(rv @ R.T)
        f, b, _, _ = ClosestPoint(fv, rf).query(rv)  # tracked as if it had not turned
        faces.append(f)
        barys.append(b)
    v = len(rv)
    tr = Tracked(faces=rf, vertices=np.repeat(rv[None], len(turns), 0).astype(np.float32), reference=0,
                 frame_face=np.stack(faces), frame_bary=np.stack(barys).astype(np.float32),
                 confidence=np.ones((len(turns), v), np.float32), outlier=np.zeros((len(turns), v), bool),
                 frames=[m.name for m in meshes])
    with pytest.raises(ValueError, match="no colour"):
        refine_with_colors(tr, meshes)
    out = refine_with_colors(tr, meshes, signal="shape")
    truth = np.stack(truth)
    before = np.linalg.norm(tr.vertices - truth, axis=2).mean(1)
    after = np.linalg.norm(out.vertices - truth, axis=2).mean(1)
    assert before[-1] > 5e-3
    assert (after[1:] < 0.5 * before[1:]).all(), (before, after)
    assert max(crumpling(rv, rf, x).share for x in out.vertices) == 0.0
    np.testing.assert_array_equal(out.vertices[0], tr.vertices[0])
    assert len(out.stats["shape_alignment"]["mean_mm"]) == len(turns) and "photometric" not in out.stats
    # the maps' outlier flags: the shape alignment reads the tracked points' confidence only,
    # the colour's setting (skip_outliers) leaves every flagged vertex as tracked
    flagged = replace(tr, outlier=np.ones_like(tr.outlier))
    np.testing.assert_allclose(refine_with_colors(flagged, meshes, signal="shape").vertices, out.vertices, atol=1e-9)
    skipped = refine_with_colors(flagged, meshes, replace(shape_settings(), skip_outliers=True), signal="shape")
    np.testing.assert_allclose(skipped.vertices, tr.vertices, atol=1e-6)  # float32 vertices
    with pytest.raises(ValueError, match="signal must be one of"):
        refine_with_colors(tr, meshes, signal="depth")
