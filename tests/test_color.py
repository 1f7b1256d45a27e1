"""Colour: every reader (PLY colours, OBJ vertex colours, glTF COLOR_0, textured OBJ, textured
GLB), the bad-colour cases, the synthetic colour and textures, and the tracking's colour
transfer on a case with known colours."""

from __future__ import annotations

import json
import warnings

import numpy as np
import pytest
import trimesh

from pano4d.io.mesh import ColorWarning, load_mesh, save_mesh, save_textured_obj
from pano4d.ops.closest import ClosestPoint
from pano4d.ops.color import rgb_to_ycbcr, sample_texture, surface_colors, vertex_colors, ycbcr_to_rgb, yuv_psnr


def _sphere(level: int = 3) -> trimesh.Trimesh:
    m = trimesh.creation.icosphere(level, radius=0.3)
    m.apply_translation([0, 0, 1.0])
    return m


def _field(p: np.ndarray) -> np.ndarray:
    """A smooth known colour at points ``(N, 3)`` (metres): ``(N, 3)`` in [0.1, 0.9]."""
    p = np.asarray(p, np.float64)
    return np.clip(0.5 + 0.4 * np.stack([np.sin(4 * p[:, 0]), np.cos(3 * p[:, 1]), np.sin(5 * (p[:, 2] - 1))], 1),
                   0.1, 0.9)


def _textured(tmp_path, name="t.obj", size=256):
    """A textured OBJ whose texture holds _field: one chart per triangle in a grid (seams everywhere)."""
    m = _sphere(2)
    v, f = np.asarray(m.vertices), np.asarray(m.faces)
    k = int(np.ceil(np.sqrt(len(f))))
    cell = 1.0 / k
    uv = np.zeros((len(f), 3, 2))
    img = np.zeros((size, size, 3))
    for n in range(len(f)):
        r, c = divmod(n, k)
        o = np.array([c * cell, r * cell]) + 0.1 * cell
        uv[n] = o + np.array([[0, 0], [0.8 * cell, 0], [0, 0.8 * cell]])
    # paint every texel of each cell from the barycentric point it maps to (extrapolated in the cell)
    ys, xs = np.mgrid[0:size, 0:size]
    tu, tv = (xs + 0.5) / size, 1.0 - (ys + 0.5) / size
    n = np.clip((tv // cell).astype(int) * k + (tu // cell).astype(int), 0, len(f) - 1)
    a = uv[n, 0]
    l1 = (tu - a[..., 0]) / (0.8 * cell)
    l2 = (tv - a[..., 1]) / (0.8 * cell)
    pts = v[f[n, 0]] * (1 - l1 - l2)[..., None] + v[f[n, 1]] * l1[..., None] + v[f[n, 2]] * l2[..., None]
    img = (_field(pts.reshape(-1, 3)).reshape(size, size, 3) * 255).round().astype(np.uint8)
    path = save_textured_obj(tmp_path / name, v, f, uv, img)
    return path, v, f, uv, img


def test_ply_obj_glb_vertex_colours_read_back(tmp_path):
    m = _sphere()
    v, f = np.asarray(m.vertices), np.asarray(m.faces)
    c = _field(v)
    for suffix in (".ply", ".obj", ".glb"):
        p = save_mesh(tmp_path / f"c{suffix}", v, f, colors=c)
        got = load_mesh(p)
        assert got.color_kind == "vertex", suffix
        np.testing.assert_array_equal(got.faces, f)
        np.testing.assert_allclose(got.vertices, v, atol=1e-6)
        np.testing.assert_allclose(got.colors, c, atol=0.5 / 255 + 1e-6)
        grey = load_mesh(p, color=False)
        assert grey.color_kind is None
        np.testing.assert_array_equal(grey.faces, got.faces)


def test_ply_float_colours(tmp_path):
    m = _sphere(1)
    v, f = np.asarray(m.vertices), np.asarray(m.faces)
    c = _field(v)
    head = (f"ply\nformat ascii 1.0\nelement vertex {len(v)}\nproperty float x\nproperty float y\nproperty float z\n"
            "property float red\nproperty float green\nproperty float blue\nproperty float alpha\n"
            f"element face {len(f)}\nproperty list uchar int vertex_indices\nend_header\n")
    body = "".join(f"{a:.6f} {b:.6f} {z:.6f} {r:.6f} {g:.6f} {bl:.6f} 1\n" for (a, b, z), (r, g, bl) in zip(v, c, strict=True))
    body += "".join(f"3 {a} {b} {z}\n" for a, b, z in f)
    (tmp_path / "f.ply").write_text(head + body)
    got = load_mesh(tmp_path / "f.ply")
    assert got.color_kind == "vertex"
    np.testing.assert_allclose(got.colors, c, atol=1 / 255 + 1e-6)


def test_textured_obj_keeps_positions_and_file_order(tmp_path):
    path, v, f, uv, img = _textured(tmp_path)
    m = load_mesh(path)
    assert m.color_kind == "texture"
    # every triangle is its own chart, so trimesh splits every vertex: they come back merged
    assert m.n_vertices == len(v)
    np.testing.assert_allclose(m.vertices, v, atol=1e-6)
    np.testing.assert_array_equal(m.faces, f)
    np.testing.assert_allclose(m.uv, uv, atol=1e-6)
    assert m.texture.shape == img.shape
    # colour at random surface points is the field there (texel quantisation and bilinear blur)
    rng = np.random.default_rng(0)
    face = rng.integers(0, len(f), 2000)
    bary = rng.dirichlet([2, 2, 2], 2000)
    pts = np.einsum("nk,nkj->nj", bary, v[f[face]])
    got = surface_colors(m, face, bary)
    assert np.abs(got - _field(pts)).max() < 0.02
    assert yuv_psnr(got, _field(pts))["y"] > 45
    grey = load_mesh(path, color=False)
    np.testing.assert_array_equal(grey.faces, m.faces)


def test_textured_glb_through_trimesh(tmp_path):
    path, v, f, uv, img = _textured(tmp_path)
    t = trimesh.load(path, process=False)  # split at the seams, as glTF stores it
    t.export(tmp_path / "t.glb")
    m = load_mesh(tmp_path / "t.glb")
    assert m.color_kind == "texture" and m.n_vertices == len(v) and m.n_faces == len(f)
    # the merged glb's vertices are the OBJ's (in another order): compare colour at each
    # triangle's centroid against the field
    pts = m.vertices[m.faces].mean(1)
    got = surface_colors(m, np.arange(m.n_faces), np.full((m.n_faces, 3), 1 / 3))
    assert np.abs(got - _field(pts)).max() < 0.02


def test_missing_or_broken_texture_drops_colour_with_a_warning(tmp_path):
    path, v, f, uv, img = _textured(tmp_path)
    (tmp_path / "t.png").unlink()
    with pytest.warns(ColorWarning, match="texture image missing or unreadable"):
        m = load_mesh(path)
    assert m.color_kind is None and m.n_vertices == len(v)
    (tmp_path / "t.png").write_text("not an image")
    with pytest.warns(ColorWarning, match="missing or unreadable"):
        assert load_mesh(path).color_kind is None


def test_uvs_out_of_range_drop_colour_with_a_warning(tmp_path):
    m = _sphere(1)
    v, f = np.asarray(m.vertices), np.asarray(m.faces)
    uv = np.random.default_rng(0).random((len(f), 3, 2)) * 3.0
    save_textured_obj(tmp_path / "o.obj", v, f, uv, np.zeros((8, 8, 3), np.uint8))
    with pytest.warns(ColorWarning, match=r"out of \[0, 1\]"):
        got = load_mesh(tmp_path / "o.obj")
    assert got.color_kind is None and got.n_vertices == len(v)


def test_texture_lookup_conventions():
    img = np.zeros((4, 2, 3), np.uint8)
    img[0] = 255  # top row white
    top = sample_texture(img, [[0.25, 0.99]])
    bottom = sample_texture(img, [[0.25, 0.01]])
    assert top.min() == pytest.approx(1.0) and bottom.max() == pytest.approx(0.0)
    rgb = np.random.default_rng(1).random((100, 3))
    np.testing.assert_allclose(ycbcr_to_rgb(rgb_to_ycbcr(rgb)), rgb, atol=1e-12)
    y = rgb_to_ycbcr(np.array([[1.0, 1.0, 1.0], [0.0, 0.0, 0.0]]))
    np.testing.assert_allclose(y, [[1, 0, 0], [0, 0, 0]], atol=1e-12)


def test_vertex_colors_of_a_textured_mesh(tmp_path):
    path, v, f, uv, img = _textured(tmp_path)
    m = load_mesh(path)
    np.testing.assert_allclose(vertex_colors(m), _field(v), atol=0.02)


# ----------------------------------------------------------------------------- synthetic colour

@pytest.fixture(scope="module")
def colored_motion(tmp_path_factory):
    from pano4d.synth import make_motion
    from pano4d.synth.scan import ScanOptions

    d = tmp_path_factory.mktemp("colored")
    opts = ScanOptions(method="fast", vertices=(3000, 3500))
    gv = make_motion(d / "vertex", "wave", frames=3, fps=10, options=opts, color="vertex", progress=False)
    gt = make_motion(d / "texture", "wave", frames=2, fps=10, options=opts, color="texture", texture_size=256,
                     progress=False)
    return d, gv, gt


def test_synthetic_vertex_colour_is_the_albedo_under_the_camera(colored_motion):
    from pano4d.synth import color_truth

    d, gv, _ = colored_motion
    ys = []
    for n, name in enumerate(gv.names):
        m = load_mesh(d / "vertex" / name)
        assert m.color_kind == "vertex" and name.endswith(".ply")
        truth = color_truth(gv, n)
        ys.append(yuv_psnr(m.colors, truth)["y"])
        # flicker of a few per cent and noise, not another colour: close but not equal
        assert 25.0 < ys[-1] < 60.0
        assert truth.std(0).max() > 0.05  # a pattern, not a flat colour
    assert gv.meta["color"] == "vertex"


def test_synthetic_texture_is_a_fresh_atlas_per_frame(colored_motion):
    from pano4d.synth import color_truth

    d, _, gt = colored_motion
    ms = [load_mesh(d / "texture" / n) for n in gt.names]
    assert all(m.color_kind == "texture" and m.texture.shape == (256, 256, 3) for m in ms)
    assert all((d / "texture" / n).with_suffix(".png").exists() for n in gt.names)
    for n, m in enumerate(ms):
        assert m.n_vertices == int(gt.scan_offsets[n + 1] - gt.scan_offsets[n])
        truth = color_truth(gt, n, fine=True)
        got = sample_texture(m.texture, m.uv[:, 0])
        assert yuv_psnr(got, truth[m.faces[:, 0]])["y"] > 22.0
    assert ms[0].n_faces != ms[1].n_faces or not np.allclose(ms[0].uv, ms[1].uv)


# ----------------------------------------------------------------------------- transfer

def _tracked_on(frames: list[trimesh.Trimesh], ref: trimesh.Trimesh, offsets: list[np.ndarray]):
    """A Tracked whose vertex i sits, in frame n, on the frame's surface at ref[i] + offset[n]."""
    from pano4d.track.tracker import Tracked

    N, V = len(frames), len(ref.vertices)
    verts = np.stack([np.asarray(ref.vertices) + o for o in offsets]).astype(np.float32)
    ff = np.zeros((N, V), np.int64)
    fb = np.zeros((N, V, 3), np.float32)
    for n, fr in enumerate(frames):
        face, bary, _, _ = ClosestPoint(np.asarray(fr.vertices), np.asarray(fr.faces)).query(verts[n])
        ff[n], fb[n] = face, bary
    return Tracked(np.asarray(ref.faces), verts, 0, ff, fb, np.ones((N, V), np.float32), np.zeros((N, V), bool),
                   [f"f{n}" for n in range(N)])


def test_transfer_carries_known_colours_and_fills_a_hole_from_the_neighbours():
    """The reference is one tessellation, each frame another (moving): every tracked vertex
    gets the frame's colour at its point. In frame 2, a patch is low-confidence and its scan
    colour is wrong (another surface): its colour comes from frames 1 and 3."""
    from pano4d.io.mesh import Mesh
    from pano4d.track.color import transfer_colors

    ref = _sphere(3)
    offsets = [np.array([0.05 * n, 0.0, 0.0]) for n in range(5)]
    frames, meshes = [], []
    for n, o in enumerate(offsets):
        fr = trimesh.creation.icosphere(4 if n % 2 else 3, radius=0.3)
        fr.apply_transform(trimesh.transformations.rotation_matrix(0.3 * n, [0, 0, 1]))
        fr.apply_translation(np.array([0, 0, 1.0]) + o)
        frames.append(fr)
        rest = np.asarray(fr.vertices) - o  # the colour is fixed to the body (its rest position)
        col = _field(rest)
        if n == 2:
            col[rest[:, 0] > 0.2] = [1.0, 0.0, 1.0]  # wrong surface there
        meshes.append(Mesh(np.asarray(fr.vertices), np.asarray(fr.faces), f"f{n}", colors=col.astype(np.float32)))
    tr = _tracked_on(frames, ref, offsets)
    patch = np.asarray(ref.vertices)[:, 0] > 0.12  # wider than the wrong area by two triangles
    tr.confidence[2, patch] = 0.1
    got = transfer_colors(tr, meshes)
    truth = _field(np.asarray(ref.vertices))
    assert got.kind == "vertex" and got.colors.shape == (5, len(ref.vertices), 3)
    assert got.seen[2, patch].sum() == 0 and got.seen[[0, 1, 3, 4]].all()
    for n in range(5):
        err = np.abs(got.colors[n] - truth).max()
        assert err < 0.03, (n, err)  # linear interpolation across each frame's own tessellation
    # the patch in frame 2: the mean of frames 1 and 3, not magenta
    np.testing.assert_allclose(got.colors[2, patch], 0.5 * (got.colors[1, patch] + got.colors[3, patch]), atol=1e-6)
    assert got.filled_share == pytest.approx(patch.sum() / (5 * len(ref.vertices)))


def test_transfer_onto_the_subdivided_mesh():
    """transfer_colors(subdivide=True): every vertex and edge midpoint of the mesh at ``at``
    takes the frame's colour at its closest scan point; a midpoint is unseen where one of its
    ends is (its colour then comes from the neighbouring frames)."""
    from pano4d.io.mesh import Mesh
    from pano4d.ops.subdivide import mesh_edges, subdivide_values
    from pano4d.track.color import transfer_colors

    def field(p):
        return np.clip(0.5 + 0.4 * np.stack([np.sin(9 * p[:, 0]), np.cos(7 * p[:, 1]), np.sin(8 * p[:, 2])], 1), 0, 1)

    ref = trimesh.creation.icosphere(3, radius=0.3)
    rv = np.asarray(ref.vertices)
    offsets = [np.array([0.04 * n, 0.0, 0.0]) for n in range(4)]
    frames, meshes = [], []
    for n, o in enumerate(offsets):
        fr = trimesh.creation.icosphere(4, radius=0.3)
        fr.apply_transform(trimesh.transformations.rotation_matrix(0.4 * n, [0, 0, 1]))
        fr.apply_translation(o)
        frames.append(fr)
        v = np.asarray(fr.vertices)
        meshes.append(Mesh(v, np.asarray(fr.faces), f"f{n}", colors=field(v - o).astype(np.float32)))
    tr = _tracked_on(frames, ref, offsets)
    patch = rv[:, 0] > 0.2
    tr.confidence[2, patch] = 0.1
    edges, _ = mesh_edges(np.asarray(ref.faces))
    got = transfer_colors(tr, meshes, at=tr.vertices, subdivide=True)
    assert got.colors.shape == (4, len(rv) + len(edges), 3) and got.seen.shape == got.colors.shape[:2]
    for n in (0, 1, 3):
        truth = field(subdivide_values(rv, edges))
        assert np.abs(got.colors[n] - truth).max() < 0.03, n
    mid_patch = patch[edges[:, 0]] | patch[edges[:, 1]]
    assert not got.seen[2, len(rv):][mid_patch].any() and got.seen[2, len(rv):][~mid_patch].all()
    np.testing.assert_allclose(got.colors[2, len(rv):][mid_patch],
                               0.5 * (got.colors[1, len(rv):][mid_patch] + got.colors[3, len(rv):][mid_patch]), atol=1e-6)
    with pytest.raises(ValueError, match="at="):
        transfer_colors(tr, meshes, subdivide=True)


def test_transfer_reads_paths_one_at_a_time_and_refuses_grey_frames(tmp_path):
    from pano4d.track.color import transfer_colors

    ref = _sphere(2)
    v, f = np.asarray(ref.vertices), np.asarray(ref.faces)
    save_mesh(tmp_path / "a.ply", v, f, colors=_field(v))
    save_mesh(tmp_path / "b.ply", v, f)
    tr = _tracked_on([ref, ref], ref, [np.zeros(3), np.zeros(3)])
    with pytest.raises(ValueError, match="b.ply: no colour"):
        transfer_colors(tr, [tmp_path / "a.ply", tmp_path / "b.ply"])
    got = transfer_colors(tr, [tmp_path / "a.ply", tmp_path / "a.ply"])
    np.testing.assert_allclose(got.colors[1], _field(v), atol=1 / 255)


def _stripes(p: np.ndarray) -> np.ndarray:
    """3-4.5 cm stripes and a check (a shirt's detail at a 10k-vertex sphere's spacing, ~1 cm)."""
    p = np.asarray(p, np.float64)
    return np.clip(0.5 + 0.3 * np.sin(2 * np.pi * p[:, 2] / 0.045)[:, None] * np.array([1.0, 0.8, 0.6])
                   + 0.1 * np.sin(2 * np.pi * p[:, 0] / 0.03)[:, None], 0.0, 1.0)


def test_fitted_vertex_colours_beat_point_sampling_everywhere_not_only_at_the_samples():
    """Two 10k-vertex spheres, each tessellation rotated at random: the source carries striped
    vertex colours with sensor noise, the target takes them (i) point-sampled at its vertices,
    (ii) fitted to area samples of the source. The fit is closer to the source's colour at the
    source's vertices (the MPEG-style measure), at 100k other points of its surface, and to the
    noise-free pattern; and, fitted to area samples, it does not overfit the measure's points."""
    from scipy.spatial.transform import Rotation

    from pano4d.io.mesh import Mesh
    from pano4d.ops.color import fit_vertex_colors, surface_samples

    rng = np.random.default_rng(0)
    src = trimesh.creation.icosphere(5, radius=0.15)
    src.vertices = Rotation.random(random_state=1).apply(src.vertices)
    dst = trimesh.creation.icosphere(5, radius=0.1503)
    dst.vertices = Rotation.random(random_state=2).apply(dst.vertices)
    sv, sf, dv, df = (np.asarray(x) for x in (src.vertices, src.faces, dst.vertices, dst.faces))
    scol = np.clip(_stripes(sv) + rng.normal(0, 1.5 / 255, sv.shape), 0, 1).astype(np.float32)
    source = Mesh(sv, sf, "source", colors=scol)
    f, b, _, _ = ClosestPoint(sv, sf).query(dv)
    point = surface_colors(source, f, b)
    pts, cols = surface_samples(source, 4 * len(sv), seed=5)
    fitted = fit_vertex_colors(dv, df, pts, cols, point)
    far = fit_vertex_colors(dv, df, pts + 0.05 * pts / np.linalg.norm(pts, axis=1, keepdims=True), cols, point,
                            max_distance=0.01)
    np.testing.assert_allclose(far, point, atol=1e-6)  # every sample 5 cm off: ignored, the prior kept

    def measure(c, at, truth):
        f2, b2, _, _ = ClosestPoint(dv, df).query(at)
        return yuv_psnr(np.einsum("nk,nkj->nj", b2, c[df[f2]]), truth)["y"]

    other, other_col = surface_samples(source, 100_000, seed=9)
    at_vertices = [measure(c, sv, scol) for c in (point, fitted)]
    between = [measure(c, other, other_col) for c in (point, fitted)]
    pattern = [measure(c, other, _stripes(other)) for c in (point, fitted)]
    assert at_vertices[1] > at_vertices[0] + 3.0, at_vertices  # measured: 36.9 -> 41.2 dB
    assert between[1] > between[0] + 2.5, between  # 41.7 -> 45.8
    assert pattern[1] > pattern[0] + 3.0, pattern  # 37.1 -> 41.2
    assert at_vertices[1] < between[1] + 1.0  # not tuned to the measure's points
    # fitted to the source's vertices themselves, the same mesh overfits them
    overfit = fit_vertex_colors(dv, df, sv, scol, point, prior_weight=0.01)
    assert measure(overfit, sv, scol) > measure(overfit, other, other_col) + 10.0


def test_fill_unseen_at_the_ends_and_never_seen():
    from pano4d.track.color import fill_unseen

    c = np.zeros((4, 3, 1), np.float32)
    c[:, 0, 0] = [9, 2, 9, 4]
    c[:, 1, 0] = [1, 2, 3, 9]
    seen = np.array([[0, 1, 0], [1, 1, 0], [0, 1, 0], [1, 0, 0]], bool)
    pts = np.zeros((4, 3, 3))
    pts[:, 2, 0] = 0.1  # vertex 2, never seen, lies nearest vertex 0 (vertex 1 is at 0.5)
    pts[:, 1, 0] = 0.5
    got = fill_unseen(c, seen, pts)
    np.testing.assert_allclose(got[:, 0, 0], [2, 2, 3, 4])  # start: nearest; middle: linear
    np.testing.assert_allclose(got[:, 1, 0], [1, 2, 3, 3])  # end: the last seen
    np.testing.assert_allclose(got[:, 2, 0], got[:, 0, 0])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        fill_unseen(c, np.zeros((4, 3), bool))


# ----------------------------------------------------------------------------- the stream

@pytest.fixture(scope="module")
def colored_anim():
    """A small moving body (a wobbling sphere) whose colour is _field on its rest surface,
    under a per-frame gain (exposure flicker)."""
    from pano4d.io.animation import Animation

    m = _sphere(3)
    v = np.asarray(m.vertices)
    N = 10
    t = np.arange(N)[:, None, None]
    verts = v[None] + np.stack([0.02 * np.sin(t[..., 0] * 0.5 + 4 * v[None, :, 2]), 0.01 * t[..., 0] * np.ones(len(v))[None],
                                np.zeros((N, len(v)))], -1)
    gain = 1 + 0.03 * np.sin(np.arange(N))[:, None, None]
    cols = np.clip(_field(v)[None] * gain, 0, 1).astype(np.float32)
    return Animation(np.asarray(m.faces), verts.astype(np.float32), 10.0), cols


def _enc(anim, colors=None, **kw):
    from pano4d.codec import EncodeOptions, encode

    opts = EncodeOptions(iterations=300, finetune_iterations=40, device="cpu", **kw)
    return encode(anim, opts, colors=colors, color_options=None if colors is None else
                  EncodeOptions(iterations=300, finetune_iterations=40, device="cpu", code_size=4))


@pytest.fixture(scope="module")
def coded(colored_anim):
    """``(grey stream, coloured stream, its report)`` of :func:`colored_anim`, encoded once."""
    anim, cols = colored_anim
    grey, _ = _enc(anim, code_size=6)
    stream, rep = _enc(anim, cols, code_size=6)
    return grey, stream, rep


def test_stream_round_trip_carries_colour_and_leaves_geometry_alone(colored_anim, coded):
    from pano4d.codec import decode

    anim, cols = colored_anim
    grey, stream, rep = coded
    assert rep.color is not None and rep.sections["COLR"] == rep.color.n_bytes
    d = decode(stream)
    assert d.colors is not None and d.colors.shape == cols.shape
    assert yuv_psnr(d.colors.reshape(-1, 3), cols.reshape(-1, 3))["y"] > 35.0
    # the geometry sections and the decoded positions are those of the stream without colour
    np.testing.assert_array_equal(d.animation.vertices, decode(grey).animation.vertices)
    assert decode(grey).colors is None
    assert decode(stream, color=False).colors is None
    # a frame range decodes the same colours
    part = decode(stream, (3, 7))
    np.testing.assert_allclose(part.colors, d.colors[3:7], atol=1e-6)


def test_colour_rate_control_lands_at_most_its_own_target(colored_anim):
    """Geometry and colour each land at most their own rate and within 1 % under it, so the
    whole stream keeps within the sum of the two (a 2-bpvf budget is not 2.04)."""
    from pano4d.codec import EncodeOptions, decode, encode

    anim, cols = colored_anim
    v, n = anim.n_vertices, anim.n_frames
    stream, rep = encode(anim, EncodeOptions(bpvf=24.0, iterations=200, finetune_iterations=30, device="cpu"),
                         colors=cols,
                         color_options=EncodeOptions(bpvf=8.0, iterations=200, finetune_iterations=30, device="cpu"))
    assert rep.color is not None and rep.color.rate_met
    color_bpvf = 8 * rep.color.n_bytes / (v * n)
    assert 0.99 * 8.0 <= color_bpvf <= 8.0, color_bpvf
    assert 0.99 * 24.0 <= rep.bpvf - color_bpvf <= 24.0, rep.bpvf - color_bpvf
    d = decode(stream)
    assert yuv_psnr(d.colors.reshape(-1, 3), cols.reshape(-1, 3))["y"] > 35.0


def test_colour_weighs_luma_above_chroma(colored_anim, coded):
    """By default the colour's training weighs Y' above Cb and Cr (:data:`LUMA_WEIGHT`): at
    the same code size its luma comes out better than with equal weights."""
    from pano4d.codec import EncodeOptions, add_colors, decode
    from pano4d.codec.encode import LUMA_WEIGHT

    _, cols = colored_anim
    grey = coded[0]
    assert LUMA_WEIGHT[0] > LUMA_WEIGHT[1] == LUMA_WEIGHT[2]
    got = {}
    for w in (None, (1.0, 1.0, 1.0)):
        stream, _ = add_colors(grey, cols, EncodeOptions(code_size=3, iterations=300, finetune_iterations=40,
                                                         device="cpu", channel_weight=w))
        got[w] = yuv_psnr(decode(stream).colors.reshape(-1, 3), cols.reshape(-1, 3))
    assert got[None]["y"] > got[(1.0, 1.0, 1.0)]["y"] + 0.3, got


def test_colour_trains_longer_than_the_geometry_by_default(colored_anim, monkeypatch):
    """``iterations=None``: the geometry trains :data:`GEOMETRY_ITERATIONS` steps, the colour
    :data:`COLOR_ITERATIONS` (more: it gains from them); a number given is used for both."""
    import pano4d.codec.autoencoder as ae
    from pano4d.codec import EncodeOptions, encode
    from pano4d.codec.encode import COLOR_ITERATIONS, GEOMETRY_ITERATIONS

    anim, cols = colored_anim
    asked: list[int] = []
    train = ae.train_autoencoder

    def short(x, k, hidden, iterations, *a, **kw):  # records the steps asked for, trains a few
        asked.append(iterations)
        return train(x, k, hidden, 20, *a, **kw)

    monkeypatch.setattr(ae, "train_autoencoder", short)
    opts = EncodeOptions(code_size=4, finetune_iterations=5, device="cpu")
    _, rep = encode(anim, opts, colors=cols)
    assert COLOR_ITERATIONS > GEOMETRY_ITERATIONS and asked == [GEOMETRY_ITERATIONS, COLOR_ITERATIONS]
    assert opts.iterations is None and rep.color is not None  # the caller's options are left alone
    asked.clear()
    encode(anim, EncodeOptions(code_size=4, iterations=77, finetune_iterations=5, device="cpu"), colors=cols)
    assert asked == [77, 77]


def test_version_2_files_still_read_and_cannot_hold_colour(coded):
    import struct
    import zlib

    from pano4d.codec import decode
    from pano4d.errors import InputError

    def as_version(stream: bytes, version: int) -> bytes:
        b = bytearray(stream)
        b[4:6] = struct.pack("<H", version)
        hl = struct.unpack_from("<H", b, 6)[0]
        struct.pack_into("<I", b, 8 + hl, zlib.crc32(bytes(b[: 8 + hl])))
        return bytes(b)

    grey, colored, _ = coded
    assert grey[4:6] == b"\x03\x00"
    old = decode(as_version(grey, 2))
    np.testing.assert_array_equal(old.animation.vertices, decode(grey).animation.vertices)
    with pytest.raises(InputError, match="version 2 file cannot hold a COLR"):
        decode(as_version(colored, 2))


def test_damaged_colour_sections_are_refused(coded):
    import struct
    import zlib

    from pano4d.codec import decode
    from pano4d.errors import InputError

    _, stream, _ = coded
    hl = struct.unpack_from("<H", stream, 6)[0]
    p = 8 + hl + 4
    while True:
        tag, length, _ = struct.unpack_from("<4sII", stream, p)
        if tag == b"COLR":
            break
        p += 12 + length
    start = p + 12

    def forged(offset: int, new: bytes) -> bytes:
        b = bytearray(stream)
        b[start + offset : start + offset + len(new)] = new
        struct.pack_into("<I", b, p + 8, zlib.crc32(bytes(b[start : start + length])))
        return bytes(b)

    cases = {"colour space": forged(9, b"\x07"), "code_size": forged(0, struct.pack("<H", 0)),
             "scale": forged(22, struct.pack("<f", float("nan"))), "codes claim": forged(26, struct.pack("<I", 10**8)),
             "overflow": forged(22, struct.pack("<f", 3e38))}
    for what, bad in cases.items():
        with pytest.raises(InputError, match="COLR") as e:
            decode(bad)
        assert "\n" not in str(e.value), what
    rng = np.random.default_rng(0)
    refused = 0
    for _ in range(60):  # random bytes anywhere in the section, CRC recomputed: refused or decoded, no crash
        bad = forged(int(rng.integers(0, length - 4)), rng.integers(0, 256, 3, dtype=np.uint8).tobytes())
        try:
            d = decode(bad)
            assert d.colors is not None and np.isfinite(d.colors).all()
        except InputError:
            refused += 1
    assert refused > 10


def test_exports_carry_the_colour(colored_anim, coded, tmp_path):
    import json
    import struct

    from pano4d.codec import decode
    from pano4d.io.export import export_animation, srgb_to_linear

    anim, _ = colored_anim
    d = decode(coded[1])
    export_animation(d.animation, "ply-seq", tmp_path / "ply", colors=d.colors)
    export_animation(d.animation, "obj-seq", tmp_path / "obj", colors=d.colors)
    for folder, suffix in (("ply", ".ply"), ("obj", ".obj")):
        m = load_mesh(tmp_path / folder / f"frame_0004{suffix}")
        assert m.color_kind == "vertex" and m.n_vertices == anim.n_vertices
        np.testing.assert_allclose(m.colors, d.colors[4], atol=0.5 / 255 + 1e-6)
    glb = export_animation(d.animation, "glb", tmp_path / "s.glb", base=2, colors=d.colors)
    raw = glb.read_bytes()
    jlen = struct.unpack_from("<I", raw, 12)[0]
    gl = json.loads(raw[20 : 20 + jlen])
    prim = gl["meshes"][0]["primitives"][0]
    assert "COLOR_0" in prim["attributes"]
    acc = gl["accessors"][prim["attributes"]["COLOR_0"]]
    view = gl["bufferViews"][acc["bufferView"]]
    binoff = 20 + jlen + 8
    c = np.frombuffer(raw[binoff + view["byteOffset"] : binoff + view["byteOffset"] + view["byteLength"]],
                      np.float32).reshape(-1, 3)
    np.testing.assert_allclose(c, srgb_to_linear(d.colors[2]), atol=1e-6)  # glTF's colours are linear


# ----------------------------------------------------------------------------- the run

@pytest.fixture(scope="module")
def colored_run(colored_motion, tmp_path_factory):
    from pano4d.pipeline import run_sequence

    d, _, _ = colored_motion
    out = tmp_path_factory.mktemp("colored_run") / "out"
    info = run_sequence(d / "vertex", out, bpvf=40.0, fps=10.0, progress=False, iterations=150, color_bpvf=8.0)
    return out, info


def test_a_run_carries_colour_to_the_stream_the_report_and_the_exports(colored_run):
    from pano4d._atomic import load_npz
    from pano4d.codec import decode

    out, info = colored_run
    f = info["figures"]
    assert f["color"] == "vertex"
    assert f["color_bpvf"] > 0 and f["geometry_bpvf"] > 0
    assert f["bpvf"] == pytest.approx(f["color_bpvf"] + f["geometry_bpvf"])
    assert f["mbit_per_s"] == pytest.approx(f["bpvf"] * f["vertices"] * 10.0 / 1e6)
    for r in info["per_frame"]:
        assert 15.0 < r["color_y_psnr"] < 80.0 and 0.5 < r["color_seen"] <= 1.0
    assert f["color_y_psnr_min"] == min(r["color_y_psnr"] for r in info["per_frame"])
    z = load_npz(out / "decoded.npz")
    d = decode((out / "sequence.p4d").read_bytes())
    assert z["colors"].dtype == np.uint8 and z["colors"].shape == d.animation.vertices.shape
    np.testing.assert_array_equal(z["colors"], np.rint(d.colors * 255).astype(np.uint8))
    scan0 = (out / "viewer_scans" / "frame_0000.js").read_text()
    assert '"colors"' in scan0
    assert "colour" in (out / "report.html").read_text()
    # the tracked points were slid onto the reference's colours (pano4d.track.photometric):
    # the tracker's own result is kept beside, the refined one is what was coded
    from pano4d.track import load_tracked

    plain, aligned = load_tracked(out / "work" / "anim_tracked.npz"), load_tracked(out / "anim.npz")
    assert info["settings"]["track"] and "track_color" in json.loads((out / "run.json").read_text())["seconds"]
    moved = np.linalg.norm(aligned.vertices - plain.vertices, axis=2)
    assert moved[aligned.reference].max() == 0.0 and 0.0 < moved.mean() < 0.01
    assert len(aligned.stats["photometric"]["mean_mm"]) == aligned.n_frames


def test_cli_info_decompress_and_export_with_colour(colored_run, tmp_path):
    from typer.testing import CliRunner

    from pano4d.cli import app

    out, info = colored_run
    r = CliRunner().invoke(app, ["info", str(out / "sequence.p4d")])
    assert r.exit_code == 0 and "section COLR" in r.output and "colour" in r.output and "Mbit/s" in r.output
    r = CliRunner().invoke(app, ["decompress", str(out / "sequence.p4d"), "--out", str(tmp_path / "frames")])
    assert r.exit_code == 0 and "with colour" in r.output
    assert load_mesh(tmp_path / "frames" / "frame_0001.ply").color_kind == "vertex"
    r = CliRunner().invoke(app, ["export", str(out / "sequence.p4d"), "--to", "ply-seq", "--out", str(tmp_path / "ply")])
    assert r.exit_code == 0, r.output
    assert load_mesh(tmp_path / "ply" / "frame_0000.ply").color_kind == "vertex"


def test_frames_with_and_without_colour_drop_it_with_a_note():
    from pano4d.pipeline import _color_check
    from pano4d.surface import Surface

    m = _sphere(1)
    v, f = np.asarray(m.vertices), np.asarray(m.faces)
    surfaces = [Surface(v, f, f"f{n}.ply", color_kind="vertex" if n != 1 else None) for n in range(3)]
    use, note = _color_check(surfaces, [s.name for s in surfaces])
    assert not use and "colour dropped" in note and "f1.ply" in note and "1 of 3" in note
    grey = [Surface(v, f, "g.ply") for _ in range(2)]
    assert _color_check(grey, ["a", "b"]) == (False, None)
    coloured = [Surface(v, f, "c.ply", color_kind="vertex") for _ in range(2)]
    assert _color_check(coloured, ["a", "b"]) == (True, None)


def test_viewer_plays_the_decoded_colour(colored_run):
    """In headless Chromium: the page's decoded colour of every frame is the stream's (Python's)
    within 1/40 of an 8-bit step, the captured-colour toggle shows and switches to the
    correspondence texture and back, the canvas is coloured, and the scan beside it comes in its
    own colours."""
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).parent))
    import browser

    from pano4d.codec import decode

    browser.require()
    out, info = colored_run
    d = decode((out / "sequence.p4d").read_bytes())
    with browser.chromium() as drv:
        drv.get((out / "viewer.html").resolve().as_uri())
        browser.wait_for(drv, "window.pano4dViewer && window.pano4dViewer.drawn > 2")
        for n in range(d.animation.n_frames):
            c = browser.page_colors(drv, n)
            assert np.abs(c - d.colors[n]).max() < 1e-4, n
        assert drv.execute_script("return getComputedStyle(document.getElementById('captured-label')).display") != "none"
        assert drv.execute_script("return document.getElementById('captured').checked")
        assert not drv.execute_script("return document.getElementById('texture').checked")
        px = browser.canvas_pixels(drv).astype(np.int32)
        body = np.abs(px - np.array([0xF4, 0xF4, 0xF4])).sum(2) > 30
        assert body.mean() > 0.02
        hue = px[body].std(axis=0).mean()
        drv.execute_script("document.getElementById('texture').click()")  # the correspondence texture instead
        assert not drv.execute_script("return document.getElementById('captured').checked")
        drv.execute_script("document.getElementById('captured').click()")  # and back
        assert not drv.execute_script("return document.getElementById('texture').checked")
        drv.execute_script("document.getElementById('scan').click()")
        browser.wait_for(drv, "document.querySelectorAll('script[src*=\"frame_0000\"]').length > 0")
        assert hue > 3  # coloured, not one grey
        assert drv.execute_script("return window.pano4dErrors") == []


def test_coloured_glb_passes_the_khronos_validator(colored_run):
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).parent))
    from test_clients import validate_glb

    out, _ = colored_run
    rep = validate_glb(out / "sequence.glb")
    assert (rep["errors"], rep["warnings"]) == (0, 0), rep["messages"]
