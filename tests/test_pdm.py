"""Panoramic depth maps: the geometry contract, backends agreeing, helpers, bad input."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from pano4d.errors import InputError
from pano4d.ops.closest import ClosestPoint
from pano4d.pdm import (
    label_maps,
    make_camera,
    pixel_values_to_vertices,
    render_pdms,
    vertex_values_to_pixels,
    visible_area_fraction,
    visible_vertices,
)


@pytest.fixture(scope="module")
def fine_sphere():
    return trimesh.creation.icosphere(subdivisions=5, radius=0.5)


def test_analytic_sphere(fine_sphere):
    rho = 0.5
    st = render_pdms(fine_sphere.vertices, fine_sphere.faces, latitudes=(10, 40), width=64, height=96,
                     center=(0, 0, 0))
    cam = st.camera
    R = cam.radius
    assert np.isclose(R, 2 * rho, rtol=1e-6) and np.isclose(cam.fov_deg, 60.0, rtol=1e-5)
    beta = np.arctan(np.abs(cam.row_slopes()))
    inside = R * np.sin(beta) < 0.98 * rho
    expect = R * np.cos(beta) - np.sqrt(np.clip(rho**2 - R**2 * np.sin(beta) ** 2, 0, None))
    # the icosphere's faces lie up to `sag` (~0.14 mm) inside the true sphere; grazing rays
    # see that sag magnified by 1 / cos(incidence)
    sag = rho - np.linalg.norm(fine_sphere.triangles_center, axis=1).min()
    cos_inc = np.sqrt(np.clip(rho**2 - R**2 * np.sin(beta) ** 2, 0, None)) / rho
    tol = 1.05 * sag / np.maximum(cos_inc[inside], 1e-3) + 1e-5
    for p in range(2):
        d = st.depth[p][inside]  # (rows, W)
        e = np.broadcast_to(expect[inside][:, None], d.shape)
        assert np.all(st.face[p][inside] >= 0)
        assert np.all(np.abs(d - e) < tol[:, None])
        assert np.all(d >= e - 1e-5)  # an inscribed polyhedron is never hit before the sphere
    assert np.all(st.face[:, ~(R * np.sin(beta) < 1.02 * rho)] == -1)


@pytest.mark.parametrize("up,b_axis,u_axis", [("z", (1, 0, 0), (0, 0, 1)), ("y", (1, 0, 0), (0, 1, 0))])
def test_off_centre_object_pins_azimuth_and_rows(up, b_axis, u_axis):
    small = trimesh.creation.icosphere(subdivisions=3, radius=0.05)
    n_small = len(small.faces)
    pos = 0.6 * np.array(b_axis) + 0.3 * np.array(u_axis)
    anchor = trimesh.creation.icosphere(subdivisions=1, radius=0.01)  # keeps r_b fixed around the origin
    m = trimesh.util.concatenate([small.apply_translation(pos), anchor.apply_translation(-np.array(u_axis) * 0.9)])
    W, H = 128, 64
    st = render_pdms(m.vertices, m.faces, latitudes=(0.0001, 30), width=W, height=H, center=(0, 0, 0), up=up)
    cam = st.camera
    for p in range(2):
        near = np.where(st.face[p] >= 0, st.depth[p], np.inf)
        j, k = np.unravel_index(np.argmin(near), near.shape)
        # azimuth 90 degrees (toward b) is column W/4 - 0.5
        assert abs(k - (W / 4 - 0.5)) <= 1.0
        # row of the object's centre from the contract: t = (w.v)/(w.f), row = (t/tan + 1) H/2 - 1/2
        phi = np.deg2rad(cam.latitudes_deg[p])
        w = np.array([0.6 - cam.radius * np.cos(phi), 0.3 - cam.radius * np.sin(phi)])
        t = w @ [np.sin(phi), -np.cos(phi)] / (w @ [-np.cos(phi), -np.sin(phi)])
        row = (t / np.tan(np.deg2rad(cam.fov_deg) / 2) + 1) * H / 2 - 0.5
        assert abs(j - row) <= 1.5
        assert (p == 0) == (j < H / 2)  # seen from the equator the raised object is in the upper half
    # from azimuth 270 degrees (the -b side) the object is beyond the axis: depth ~ R + 0.6
    k3 = int(round(3 * W / 4 - 0.5))
    fz = st.face[0][:, k3 - 1 : k3 + 2]
    far = st.depth[0][:, k3 - 1 : k3 + 2][(fz >= 0) & (fz < n_small)]
    expect = np.hypot(cam.radius + 0.6, 0.3) - 0.05
    assert far.size and abs(far.min() - expect) < 0.005


def test_axes_and_camera_positions():
    v = np.array([[1.0, 0, 0], [0, 1, 0], [0, 0, 1], [-1, 0, 0], [0, -1, 0], [0, 0, -1]])
    cam = make_camera(v, latitudes=(30,), width=8, height=8, center=(0, 0, 0))
    o, f, vv = cam.column_frames(0)
    th = cam.azimuths()
    assert np.allclose(o[:, 2], cam.radius * np.sin(np.deg2rad(30)))  # latitude lifts along +Z
    # azimuth grows from -Y toward +X
    assert np.allclose(o[:, 1], -cam.radius * np.cos(np.deg2rad(30)) * np.cos(th))
    assert np.allclose(o[:, 0], cam.radius * np.cos(np.deg2rad(30)) * np.sin(th))
    assert np.allclose(np.einsum("ij,ij->i", f, vv), 0) and np.all(vv[:, 2] < 0)  # v is image-down
    oo, d = cam.rays(0)
    assert d.shape == (8, 8, 3) and np.allclose(np.linalg.norm(d, axis=-1), 1)
    assert np.all(d[0, :, 2] > d[-1, :, 2])  # row 0 at the top


def test_composing_equals_raycast(posed, body_model):
    kw = dict(latitudes=(10, 35, 60), width=40, height=32)
    a = render_pdms(posed[1], body_model.faces, backend="raycast", **kw)
    b = render_pdms(posed[1], body_model.faces, backend="composing", **kw)
    assert np.array_equal(a.face, b.face)
    assert np.array_equal(a.depth, b.depth)


def test_raster_matches_raycast_on_a_body(posed, body_model):
    v = posed[2]
    assert 1.5 < np.ptp(v[:, 2]) < 1.9
    a = render_pdms(v, body_model.faces, backend="raycast")
    b = render_pdms(v, body_model.faces, backend="raster")
    assert a.depth.shape == (6, 512, 512)
    same_hit = np.mean((a.face >= 0) == (b.face >= 0))
    both = (a.face >= 0) & (b.face >= 0)
    assert same_hit >= 0.99
    assert np.median(np.abs(a.depth[both] - b.depth[both])) < 5e-4
    assert np.mean(a.face[both] == b.face[both]) > 0.999


def test_raster_seam_and_pole():
    # a capped cylinder on the axis: cap triangles fan around the axis (all azimuths)
    cyl = trimesh.creation.cylinder(radius=0.3, height=1.2, sections=48)
    # a plate in front (azimuth 0 = the seam between column W-1 and column 0)
    plate = trimesh.creation.box(extents=(0.2, 0.02, 0.5)).apply_translation((0.0, -0.6, 0.1))
    # a thin rod crossing the axis above the cylinder
    rod = trimesh.creation.box(extents=(0.5, 0.03, 0.03)).apply_translation((0.05, 0.0, 0.75))
    m = trimesh.util.concatenate([cyl, plate, rod])
    for lat in ((10, 60), (-45, 80)):
        kw = dict(latitudes=lat, width=96, height=80, center=(0, 0, 0))
        a = render_pdms(m.vertices, m.faces, backend="raycast", **kw)
        b = render_pdms(m.vertices, m.faces, backend="raster", **kw)
        assert np.array_equal(a.face >= 0, b.face >= 0)
        both = a.face >= 0
        assert np.abs(a.depth[both] - b.depth[both]).max() < 1e-5
        assert (a.face[:, :, 0] >= 0).any() and (a.face[:, :, -1] >= 0).any()  # the plate spans the seam


def test_points_lie_on_the_surface(posed, body_model):
    st = render_pdms(posed[0], body_model.faces, width=96, height=96, backend="raster")
    pts = st.points[st.mask]
    d = ClosestPoint(posed[0], body_model.faces).query(pts)[3]
    assert d.max() < 2e-5
    # the depth is the distance from the camera of the column
    o, dirs = st.camera.rays()
    assert np.allclose(np.linalg.norm(st.points - o, axis=-1)[st.mask], st.depth[st.mask], atol=1e-4)
    assert np.all(st.points[~st.mask] == 0) and np.all(st.depth[~st.mask] == 0) and np.all(st.vertex[~st.mask] == -1)
    # nearest corner of the hit triangle
    tri = body_model.faces[st.face[st.mask]]
    assert np.all(np.any(tri == st.vertex[st.mask][:, None], axis=1))


def test_vertex_pixel_round_trip(posed, body_model):
    st = render_pdms(posed[0], body_model.faces, width=128, height=128)
    n = len(posed[0])
    labels = np.arange(n) % 500
    lm = label_maps(st, labels)
    assert lm.dtype == np.int32 and np.all(lm[~st.mask] == -1)
    back, count = pixel_values_to_vertices(st, lm, n)
    seen = visible_vertices(st, n)
    assert np.array_equal(count > 0, seen)
    assert np.array_equal(back[seen], labels[seen])
    feats = np.stack([posed[0][:, 0], posed[0][:, 2]], 1)
    fm = vertex_values_to_pixels(st, feats, body_model.faces, mode="interp", background=0)
    assert fm.shape == (6, 128, 128, 2)
    assert np.allclose(fm[st.mask][:, 0], st.points[st.mask][:, 0], atol=1e-4)  # x interpolates exactly


def test_visible_area_is_most_of_the_body(posed, body_model):
    st = render_pdms(posed[0], body_model.faces, width=64, height=64)
    frac = visible_area_fraction(st, posed[0], body_model.faces, samples=20_000)
    assert 0.8 < frac <= 1.0


def test_bad_inputs(sphere):
    v, f = sphere.vertices, sphere.faces
    with pytest.raises(InputError, match="triangular"):
        render_pdms(v, np.zeros((3, 4), int))
    with pytest.raises(InputError):
        render_pdms(np.zeros((0, 3)), f)
    with pytest.raises(InputError, match="degenerate"):
        render_pdms(np.zeros((3, 3)), np.array([[0, 1, 2]]))
    with pytest.raises(InputError, match="latitudes"):
        render_pdms(v, f, latitudes=(10, 90))
    with pytest.raises(InputError, match=">= 8"):
        render_pdms(v, f, width=4)
    bad = v.copy()
    bad[3] = np.nan
    with pytest.raises(InputError, match="NaN"):
        render_pdms(bad, f)
    with pytest.raises(InputError, match="radius"):
        render_pdms(v, f, radius=0.1)
    with pytest.raises(InputError, match="backend"):
        render_pdms(v, f, backend="opengl")


def test_cli_pdm(tmp_path, sphere):
    import subprocess
    import sys

    from pano4d.io import save_mesh

    save_mesh(tmp_path / "s.ply", sphere.vertices, sphere.faces)
    r = subprocess.run([sys.executable, "-m", "pano4d.cli", "pdm", str(tmp_path / "s.ply"), "--out",
                        str(tmp_path / "s.npz"), "--width", "32", "--height", "16", "--png", str(tmp_path / "s.png"),
                        "--backend", "raster"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    z = np.load(tmp_path / "s.npz")
    for k in ("depth", "face", "vertex", "points", "latitudes", "radius", "fov", "center", "up"):
        assert k in z.files
    assert z["depth"].shape == (6, 16, 32) and (tmp_path / "s.png").stat().st_size > 1000
    r = subprocess.run([sys.executable, "-m", "pano4d.cli", "pdm", str(tmp_path / "s.ply"), "--out",
                        str(tmp_path / "t.npz"), "--latitudes", "10,95"], capture_output=True, text=True)
    assert r.returncode == 2 and "s.ply: latitudes must lie in (-90, 90)" in r.stderr
    assert not (tmp_path / "t.npz").exists()
